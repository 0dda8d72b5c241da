//! Writing an RLE file (the layout is in mod.rs). With a background
//! colour the header asks readers to clear to it first, and pixels of that
//! colour are skipped (whole scanlines with SkipLines); the rest of each
//! scanline is written channel by channel, as runs where a run is shorter
//! than its bytes would be, and as byte data otherwise.

use super::*;
use crate::{Error, Result};

/// A run this long inside byte data is written as RunData: it costs 4
/// bytes, plus the 2 of the ByteData instruction that resumes after it,
/// so shorter runs cost more than their bytes (plus padding).
const RUN_INSIDE: usize = 8;
/// A run at either end of a drawn stretch needs no second ByteData.
const RUN_AT_END: usize = 5;

/// The file's bytes for `raster`.
pub fn encode(raster: &Raster) -> Result<Vec<u8>> {
    let (w, h) = (raster.width as usize, raster.height as usize);
    let nc = raster.channels as usize;
    if !matches!(nc, 1 | 3) || raster.samples.len() != w * h * nc {
        return Err(Error::Invalid(format!(
            "an RLE raster needs 1 or 3 channels and width x height x channels samples, not {nc} channels and {} samples",
            raster.samples.len()
        )));
    }
    if raster.width == 0
        || raster.height == 0
        || raster.width > MAX_SIDE
        || raster.height > MAX_SIDE
    {
        return Err(Error::Invalid(format!(
            "an RLE image is 1 to {MAX_SIDE} pixels a side, not {w}x{h}"
        )));
    }
    let alpha = raster.alpha.as_deref().filter(|a| a.len() == w * h);
    if raster.alpha.is_some() && alpha.is_none() {
        return Err(Error::Invalid(
            "the alpha plane must have one value a pixel".into(),
        ));
    }
    let background = raster.background.as_deref().filter(|b| b.len() == nc);
    if raster.background.is_some() && background.is_none() {
        return Err(Error::Invalid(
            "the background needs one value a channel".into(),
        ));
    }
    let mut out = header(raster, background, alpha.is_some());
    let mut line_at = 0usize; // the scanline the reader is on
    for y in 0..h {
        let row = h - 1 - y; // scanlines count from the bottom
        let pixel = |x: usize| &raster.samples[(row * w + x) * nc..(row * w + x + 1) * nc];
        let alpha_of = |x: usize| alpha.map(|a| a[row * w + x]);
        let is_background =
            |x: usize| background.is_some_and(|bg| pixel(x) == bg && alpha_of(x).unwrap_or(0) == 0);
        let spans = drawn_spans(w, is_background);
        if spans.is_empty() {
            continue;
        }
        instruction(&mut out, SKIP_LINES, y - line_at);
        line_at = y;
        let mut channels: Vec<(u8, Vec<u8>)> = Vec::new();
        if let Some(a) = alpha {
            channels.push((ALPHA_CHANNEL, a[row * w..(row + 1) * w].to_vec()));
        }
        for c in 0..nc {
            channels.push((c as u8, (0..w).map(|x| pixel(x)[c]).collect()));
        }
        for (c, values) in channels {
            instruction(&mut out, SET_COLOR, c as usize);
            let mut x = 0;
            for &(start, end) in &spans {
                instruction(&mut out, SKIP_PIXELS, start - x);
                stretch(&mut out, &values[start..end]);
                x = end;
            }
        }
    }
    instruction(&mut out, EOF, 0);
    Ok(out)
}

fn header(raster: &Raster, background: Option<&[u8]>, alpha: bool) -> Vec<u8> {
    let nc = raster.channels;
    let mut flags = if background.is_some() {
        FLAG_CLEAR_FIRST
    } else {
        FLAG_NO_BACKGROUND
    };
    if alpha {
        flags |= FLAG_ALPHA;
    }
    if !raster.comments.is_empty() {
        flags |= FLAG_COMMENT;
    }
    let mut out = Vec::new();
    for word in [MAGIC, 0, 0, raster.width as u16, raster.height as u16] {
        out.extend_from_slice(&word.to_le_bytes());
    }
    // 8 bits a pixel, no colour map (its length, as pnmtorle writes, 8).
    out.extend_from_slice(&[flags, nc, 8, 0, 8]);
    match background {
        Some(bg) => {
            out.extend_from_slice(bg);
            if nc % 2 == 0 {
                out.push(0);
            }
        }
        None => out.push(0),
    }
    if !raster.comments.is_empty() {
        let mut text = Vec::new();
        for c in &raster.comments {
            // A NUL inside a comment would split it in two when read.
            text.extend(c.bytes().filter(|&b| b != 0));
            text.push(0);
        }
        let text = &text[..text.len().min(u16::MAX as usize)];
        out.extend_from_slice(&(text.len() as u16).to_le_bytes());
        out.extend_from_slice(text);
        if text.len() % 2 == 1 {
            out.push(0);
        }
    }
    out
}

/// The stretches `[start, end)` of a scanline that are not background.
fn drawn_spans(width: usize, is_background: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut x = 0;
    while x < width {
        if is_background(x) {
            x += 1;
            continue;
        }
        let start = x;
        while x < width && !is_background(x) {
            x += 1;
        }
        spans.push((start, x));
    }
    spans
}

/// Writes one drawn stretch of a channel as runs and byte data.
fn stretch(out: &mut Vec<u8>, values: &[u8]) {
    let n = values.len();
    let mut literal_from = 0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && values[j] == values[i] {
            j += 1;
        }
        let at_end = i == literal_from || j == n;
        if j - i >= if at_end { RUN_AT_END } else { RUN_INSIDE } {
            byte_data(out, &values[literal_from..i]);
            run_data(out, values[i], j - i);
            literal_from = j;
        }
        i = j;
    }
    byte_data(out, &values[literal_from..]);
}

fn byte_data(out: &mut Vec<u8>, values: &[u8]) {
    for chunk in values.chunks(1 << 16) {
        instruction(out, BYTE_DATA, chunk.len() - 1);
        out.extend_from_slice(chunk);
        if chunk.len() % 2 == 1 {
            out.push(0);
        }
    }
}

fn run_data(out: &mut Vec<u8>, value: u8, count: usize) {
    let mut left = count;
    while left > 0 {
        let n = left.min(1 << 16);
        instruction(out, RUN_DATA, n - 1);
        out.extend_from_slice(&[value, 0]);
        left -= n;
    }
}

/// An instruction, in its long form when the operand needs it; a zero skip
/// is left out.
fn instruction(out: &mut Vec<u8>, code: u8, operand: usize) {
    if matches!(code, SKIP_LINES | SKIP_PIXELS) && operand == 0 {
        return;
    }
    if operand > 255 {
        out.extend_from_slice(&[code | LONG, 0]);
        out.extend_from_slice(&(operand as u16).to_le_bytes());
    } else {
        out.extend_from_slice(&[code, operand as u8]);
    }
}
