//! The netpbm formats: PPM (colour) and PGM (grey), written binary (P6,
//! P5) with 8 or 16 bits a sample (big-endian, maxval 65535, as netpbm
//! writes them), read binary or plain text (P3, P2) with any maxval from 1
//! to 65535. Header: the magic, width, height and maxval separated by
//! whitespace, `#` comments to the end of a line, then one whitespace
//! byte before binary samples, rows from the top.

use std::path::Path;

use super::image::{check_size, image_error};
use crate::render::{quantize, quantize16, Channels, Image};
use crate::Result;

pub fn encode(image: &Image, channels: Channels, sixteen: bool) -> Vec<u8> {
    let magic = if channels == Channels::Grey {
        "P5"
    } else {
        "P6"
    };
    let maxval = if sixteen { 65535 } else { 255 };
    let mut out = format!("{magic}\n{} {}\n{maxval}\n", image.width, image.height).into_bytes();
    for v in image.samples(channels) {
        if sixteen {
            out.extend_from_slice(&quantize16(v).to_be_bytes());
        } else {
            out.push(quantize(v));
        }
    }
    out
}

/// Reads the header's next number, skipping whitespace and comments.
fn header_number(bytes: &[u8], at: &mut usize, what: &str, name: &Path) -> Result<u32> {
    loop {
        match bytes.get(*at) {
            Some(b) if b.is_ascii_whitespace() => *at += 1,
            Some(b'#') => {
                while bytes.get(*at).is_some_and(|&b| b != b'\n') {
                    *at += 1;
                }
            }
            _ => break,
        }
    }
    let start = *at;
    while bytes.get(*at).is_some_and(u8::is_ascii_digit) {
        *at += 1;
    }
    std::str::from_utf8(&bytes[start..*at])
        .ok()
        .and_then(|s| s.parse::<u32>().ok())
        .ok_or_else(|| image_error(name, format!("the header's {what} is not a number")))
}

pub fn decode(bytes: &[u8], name: &Path) -> Result<Image> {
    let (channels, plain) = match bytes.get(..2) {
        Some(b"P6") => (Channels::Rgb, false),
        Some(b"P5") => (Channels::Grey, false),
        Some(b"P3") => (Channels::Rgb, true),
        Some(b"P2") => (Channels::Grey, true),
        _ => {
            return Err(image_error(
                name,
                "not a PPM or PGM file: it does not start with P2, P3, P5 or P6",
            ))
        }
    };
    let mut at = 2;
    let width = header_number(bytes, &mut at, "width", name)?;
    let height = header_number(bytes, &mut at, "height", name)?;
    let maxval = header_number(bytes, &mut at, "maxval", name)?;
    if !(1..=65535).contains(&maxval) {
        return Err(image_error(
            name,
            format!("maxval {maxval} is outside 1 to 65535"),
        ));
    }
    check_size(name, width, height)?;
    let count = width as usize * height as usize * channels.count();
    let samples: Vec<f32> = if plain {
        plain_samples(&bytes[at..], count, maxval, name)?
    } else {
        // Exactly one whitespace byte ends the header.
        if !bytes.get(at).is_some_and(u8::is_ascii_whitespace) {
            return Err(image_error(name, "no whitespace after the header's maxval"));
        }
        let data = &bytes[at + 1..];
        let size = if maxval > 255 { 2 } else { 1 };
        if data.len() < count * size {
            return Err(image_error(
                name,
                format!(
                    "the header promises {width}x{height} pixels, {} bytes, but the file holds {} (truncated?)",
                    count * size,
                    data.len()
                ),
            ));
        }
        let value = |i: usize| {
            if size == 2 {
                u16::from_be_bytes([data[2 * i], data[2 * i + 1]]) as u32
            } else {
                data[i] as u32
            }
        };
        let mut out = Vec::with_capacity(count);
        for i in 0..count {
            let v = value(i);
            if v > maxval {
                return Err(image_error(
                    name,
                    format!("sample {i} is {v}, above the maxval {maxval}"),
                ));
            }
            out.push(v as f32 / maxval as f32);
        }
        out
    };
    Image::from_samples(width, height, channels, &samples)
        .ok_or_else(|| image_error(name, "the samples do not fill the image"))
}

/// P2 and P3: the samples as decimal numbers separated by whitespace.
fn plain_samples(text: &[u8], count: usize, maxval: u32, name: &Path) -> Result<Vec<f32>> {
    let mut out = Vec::with_capacity(count.min(text.len() / 2 + 1));
    let mut words = text
        .split(|b| b.is_ascii_whitespace())
        .filter(|w| !w.is_empty());
    for i in 0..count {
        let word = words.next().ok_or_else(|| {
            image_error(
                name,
                format!("the file holds {i} samples, the header promises {count} (truncated?)"),
            )
        })?;
        let v = std::str::from_utf8(word)
            .ok()
            .and_then(|s| s.parse::<u32>().ok())
            .filter(|&v| v <= maxval)
            .ok_or_else(|| {
                image_error(
                    name,
                    format!(
                        "sample {i} '{}' is not a number from 0 to {maxval}",
                        String::from_utf8_lossy(word)
                    ),
                )
            })?;
        out.push(v as f32 / maxval as f32);
    }
    Ok(out)
}
