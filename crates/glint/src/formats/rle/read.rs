//! Reading an RLE file (the layout is in mod.rs). Every count is checked
//! against what the file holds and what the image can take before it is
//! used, so no input panics or makes the reader allocate more than the
//! image's own size, which is capped (`image::check_size`) before anything
//! is allocated.

use std::path::Path;

use super::*;
use crate::formats::image::{check_size, image_error};
use crate::Result;

/// Bytes taken from the front of the file, each read naming what was
/// expected when the file ends first.
struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
    name: &'a Path,
}

impl<'a> Bytes<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        let rest = &self.data[self.at..];
        if rest.len() < n {
            return Err(image_error(
                self.name,
                format!(
                    "the file ends at byte {}, in {what} (truncated?)",
                    self.data.len()
                ),
            ));
        }
        self.at += n;
        Ok(&rest[..n])
    }

    fn byte(&mut self, what: &str) -> Result<u8> {
        Ok(self.take(1, what)?[0])
    }

    fn word(&mut self, what: &str) -> Result<u16> {
        let b = self.take(2, what)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }
}

/// The header's fields that decoding needs.
struct Header {
    width: u32,
    height: u32,
    flags: u8,
    ncolors: u8,
    background: Option<Vec<u8>>,
    /// `ncmap` channels of `1 << cmaplen` entries, each its 8-bit value.
    colormap: Vec<Vec<u8>>,
    comments: Vec<String>,
}

/// Decodes an RLE file's bytes; `name` is the file, for messages.
pub fn decode(data: &[u8], name: &Path) -> Result<Raster> {
    let mut bytes = Bytes { data, at: 0, name };
    let header = read_header(&mut bytes)?;
    let bad = |what: String| image_error(name, what);
    let (w, h) = (header.width as usize, header.height as usize);
    let nc = header.ncolors as usize;
    let fill = match (&header.background, header.flags & FLAG_CLEAR_FIRST != 0) {
        (Some(bg), true) => bg.clone(),
        _ => vec![0; nc],
    };
    // One plane a channel while drawing, since instructions address one
    // channel at a time; interleaved at the end.
    let mut planes: Vec<Vec<u8>> = fill.iter().map(|&v| vec![v; w * h]).collect();
    let mut alpha = (header.flags & FLAG_ALPHA != 0).then(|| vec![0u8; w * h]);
    let (mut y, mut x) = (0usize, 0usize);
    let mut channel: Option<u8> = None;
    loop {
        let at = bytes.at;
        let code = bytes.byte("the instructions, before their EOF")?;
        let short = bytes.byte("an instruction's operand")?;
        let operand = if code & LONG != 0 {
            bytes.word("a long instruction's operand")? as usize
        } else {
            short as usize
        };
        match code & !LONG {
            SKIP_LINES => {
                y += operand;
                x = 0;
            }
            SET_COLOR => {
                let c = operand as u8;
                if operand > 255 || (c != ALPHA_CHANNEL && c >= header.ncolors) {
                    return Err(bad(format!(
                        "instruction at byte {at} selects channel {operand}, but the image has {} colour channels",
                        header.ncolors
                    )));
                }
                if c == ALPHA_CHANNEL && alpha.is_none() {
                    return Err(bad(format!(
                        "instruction at byte {at} selects the alpha channel, but the header has no alpha flag"
                    )));
                }
                channel = Some(c);
                x = 0;
            }
            SKIP_PIXELS => x += operand,
            op @ (BYTE_DATA | RUN_DATA) => {
                let count = operand + 1;
                let values: Vec<u8> = if op == BYTE_DATA {
                    let v = bytes.take(count, "pixel data")?.to_vec();
                    if count % 2 == 1 {
                        bytes.take(1, "pixel data's padding")?;
                    }
                    v
                } else {
                    vec![(bytes.word("a run's value")? & 0xff) as u8; count]
                };
                let Some(c) = channel else {
                    return Err(bad(format!(
                        "pixel data at byte {at} before any channel is selected"
                    )));
                };
                if y >= h || x + count > w {
                    return Err(bad(format!(
                        "pixel data at byte {at} falls outside the {w}x{h} image (scanline {y}, pixels {x} to {})",
                        x + count - 1
                    )));
                }
                let plane = if c == ALPHA_CHANNEL {
                    alpha.as_deref_mut()
                } else {
                    planes.get_mut(c as usize).map(|p| p.as_mut_slice())
                };
                // Scanlines count from the bottom; rows from the top.
                let start = (h - 1 - y) * w + x;
                if let Some(p) = plane {
                    p[start..start + count].copy_from_slice(&values);
                }
                x += count;
            }
            EOF => break,
            other => return Err(bad(format!("unknown instruction {other} at byte {at}"))),
        }
    }
    let planes = apply_colormap(planes, &header.colormap, name)?;
    // The background is a pixel value too: through the map with the rest,
    // so that it has a value for every channel the image ends up with.
    let background = match header.background {
        Some(bg) => {
            let one_pixel = bg.into_iter().map(|v| vec![v]).collect();
            let mapped = apply_colormap(one_pixel, &header.colormap, name)?;
            Some(mapped.into_iter().map(|p| p[0]).collect())
        }
        None => None,
    };
    let channels = planes.len();
    let mut samples = Vec::with_capacity(w * h * channels);
    for i in 0..w * h {
        samples.extend(planes.iter().map(|p| p[i]));
    }
    Ok(Raster {
        width: header.width,
        height: header.height,
        channels: channels as u8,
        samples,
        alpha,
        background,
        comments: header.comments,
    })
}

fn read_header(bytes: &mut Bytes) -> Result<Header> {
    let name = bytes.name;
    let bad = |what: String| image_error(name, what);
    let fixed = bytes
        .take(HEADER_LEN, "the header")
        .map_err(|_| bad("not a Utah RLE file: shorter than its 15-byte header".into()))?;
    let word = |i: usize| u16::from_le_bytes([fixed[i], fixed[i + 1]]);
    if word(0) != MAGIC {
        return Err(bad(format!(
            "not a Utah RLE file: it starts with {:#06x}, not the magic number 0xcc52",
            word(0)
        )));
    }
    let (width, height) = (word(6) as u32, word(8) as u32);
    let (flags, ncolors, pixelbits, ncmap, cmaplen) =
        (fixed[10], fixed[11], fixed[12], fixed[13], fixed[14]);
    if pixelbits != 8 {
        return Err(bad(format!(
            "{pixelbits} bits a pixel: only 8 are supported (as by the toolkit)"
        )));
    }
    if !matches!((ncolors, ncmap), (1, 0) | (1, 3) | (3, 0) | (3, 3)) {
        return Err(bad(format!(
            "{ncolors} colour channels with {ncmap} colour map channels: only grey or RGB, with no map or a 3-channel map, are supported (as by rletopnm)"
        )));
    }
    if cmaplen > 8 && ncmap > 0 {
        return Err(bad(format!(
            "a colour map of 2^{cmaplen} entries: 8-bit pixels index at most 256"
        )));
    }
    check_size(name, width, height)?;
    let background = if flags & FLAG_NO_BACKGROUND == 0 {
        let bg = bytes
            .take(ncolors as usize, "the background colour")?
            .to_vec();
        if ncolors % 2 == 0 {
            bytes.take(1, "the background colour's padding")?;
        }
        Some(bg)
    } else {
        bytes.take(1, "the filler byte after the header")?;
        None
    };
    // cmaplen means nothing without a map (pnmtorle writes 8 there).
    let entries = if ncmap > 0 { 1usize << cmaplen } else { 0 };
    let mut colormap = Vec::with_capacity(ncmap as usize);
    for _ in 0..ncmap {
        let words = bytes.take(2 * entries, "the colour map")?;
        // Left-justified 16-bit values: the 8-bit value is the high byte.
        colormap.push(words.chunks_exact(2).map(|w| w[1]).collect());
    }
    let mut comments = Vec::new();
    if flags & FLAG_COMMENT != 0 {
        let len = bytes.word("the comments' length")? as usize;
        let text = bytes.take(len, "the comments")?;
        if len % 2 == 1 {
            bytes.take(1, "the comments' padding")?;
        }
        comments = text
            .split(|&b| b == 0)
            .filter(|s| !s.is_empty())
            .map(|s| String::from_utf8_lossy(s).into_owned())
            .collect();
    }
    Ok(Header {
        width,
        height,
        flags,
        ncolors,
        background,
        colormap,
        comments,
    })
}

/// Maps the drawn values through the colour map: three map channels on a
/// grey image make a palette (three planes from one), on an RGB image
/// each channel has its own. A value past the map's end is refused.
fn apply_colormap(planes: Vec<Vec<u8>>, map: &[Vec<u8>], name: &Path) -> Result<Vec<Vec<u8>>> {
    if map.is_empty() {
        return Ok(planes);
    }
    let sources: Vec<&Vec<u8>> = if planes.len() == 1 {
        vec![&planes[0]; map.len()]
    } else {
        planes.iter().collect()
    };
    sources
        .into_iter()
        .zip(map)
        .map(|(plane, entries)| {
            plane
                .iter()
                .map(|&v| {
                    entries.get(v as usize).copied().ok_or_else(|| {
                        image_error(
                            name,
                            format!(
                                "pixel value {v} is past the end of the {}-entry colour map",
                                entries.len()
                            ),
                        )
                    })
                })
                .collect()
        })
        .collect()
}
