//! The Portable Float Map: `PF` (colour) or `Pf` (grey), the width and
//! height, and a scale whose sign gives the byte order (negative: little-
//! endian), each on its own line, then 32-bit floats with the rows from
//! the bottom up. glint writes little-endian with scale −1 and reads both
//! orders; the values are the linear, unclamped ones (the scale's
//! magnitude is a hint for viewers, not applied).

use std::path::Path;

use super::image::{check_size, image_error};
use crate::render::{Channels, Image};
use crate::Result;

pub fn encode(image: &Image, channels: Channels) -> Vec<u8> {
    let magic = if channels == Channels::Grey {
        "Pf"
    } else {
        "PF"
    };
    let mut out = format!("{magic}\n{} {}\n-1.0\n", image.width, image.height).into_bytes();
    let samples = image.samples(channels);
    let row = image.width as usize * channels.count();
    for line in samples.chunks_exact(row.max(1)).rev() {
        for v in line {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    out
}

/// The header's three lines: magic, size, scale (whitespace-separated
/// words, as readers accept them).
fn header_words(bytes: &[u8]) -> Option<([&[u8]; 4], usize)> {
    let mut words = [&bytes[..0]; 4];
    let mut at = 0;
    for word in &mut words {
        while bytes.get(at)?.is_ascii_whitespace() {
            at += 1;
        }
        let start = at;
        while !bytes.get(at)?.is_ascii_whitespace() {
            at += 1;
        }
        *word = &bytes[start..at];
    }
    // One whitespace byte ends the header.
    Some((words, at + 1))
}

pub fn decode(bytes: &[u8], name: &Path) -> Result<Image> {
    let (words, data_at) = header_words(bytes)
        .ok_or_else(|| image_error(name, "not a PFM file: its header is incomplete"))?;
    let channels = match words[0] {
        b"PF" => Channels::Rgb,
        b"Pf" => Channels::Grey,
        _ => {
            return Err(image_error(
                name,
                "not a PFM file: it does not start with PF or Pf",
            ))
        }
    };
    let number = |w: &[u8], what: &str| {
        std::str::from_utf8(w)
            .ok()
            .and_then(|s| s.parse::<f64>().ok())
            .ok_or_else(|| image_error(name, format!("the header's {what} is not a number")))
    };
    let side = |w: &[u8], what: &str| {
        std::str::from_utf8(w)
            .ok()
            .and_then(|s| s.parse::<u32>().ok())
            .ok_or_else(|| image_error(name, format!("the header's {what} is not a whole number")))
    };
    let width = side(words[1], "width")?;
    let height = side(words[2], "height")?;
    let scale = number(words[3], "scale")?;
    if scale == 0.0 || !scale.is_finite() {
        return Err(image_error(
            name,
            "the header's scale must be a non-zero number",
        ));
    }
    check_size(name, width, height)?;
    let row = width as usize * channels.count();
    let count = row * height as usize;
    let data = bytes.get(data_at..).unwrap_or_default();
    if data.len() < count * 4 {
        return Err(image_error(
            name,
            format!(
                "the header promises {width}x{height} pixels, {} bytes, but the file holds {} (truncated?)",
                count * 4,
                data.len()
            ),
        ));
    }
    let little = scale < 0.0;
    let mut samples = Vec::with_capacity(count);
    // Rows are stored bottom first.
    for line in data[..count * 4].chunks_exact(row * 4).rev() {
        samples.extend(line.chunks_exact(4).map(|b| {
            let b = [b[0], b[1], b[2], b[3]];
            if little {
                f32::from_le_bytes(b)
            } else {
                f32::from_be_bytes(b)
            }
        }));
    }
    Image::from_samples(width, height, channels, &samples)
        .ok_or_else(|| image_error(name, "the samples do not fill the image"))
}
