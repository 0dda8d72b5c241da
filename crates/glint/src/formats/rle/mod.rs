//! The Utah Raster Toolkit's run-length encoded images (`.rle`), read and
//! written by hand from the format's manual page, rle(5), and checked
//! against netpbm's `rletopnm` and `pnmtorle`.
//!
//! A file is a 15-byte little-endian header (magic 0xCC52; the lower-left
//! corner xpos, ypos; the size xlen, ylen; flags: clear first, no
//! background, alpha, comments; ncolors; pixelbits; ncmap; cmaplen), the
//! background colour (ncolors bytes, padded to an even length; one filler
//! byte when there is none), the colour map (ncmap channels of 2^cmaplen
//! 16-bit words, the value in the high byte), the comments (a 16-bit
//! length, NUL-terminated strings, padded to an even length), then
//! two-byte instructions: an opcode and a one-byte operand, or, with the
//! opcode's LONG bit, a filler byte and a 16-bit operand. They draw the
//! scanlines from the bottom up: SkipLines, SetColor (channel 255 is the
//! alpha channel), SkipPixels, ByteData (the count minus one, then the
//! bytes, padded to even), RunData (the count minus one, then the value in
//! a 16-bit word) and EOF.
//!
//! What the toolkit's readers do that the manual leaves open, as netpbm's
//! `rletopnm` does it: pixels no instruction draws are the background
//! colour when the clear-first flag is set and a background is given, and
//! 0 otherwise (alpha 0). A colour map maps each channel's value through
//! its own map channel (one map channel for a grey image: `rletopnm`
//! refuses that; three for a grey image: a palette). `rletopnm` reads the
//! map as if every channel had 256 entries whatever cmaplen says, which
//! differs from the manual for maps shorter than 256; glint follows the
//! manual, and the two agree on the usual 256-entry maps.

mod read;
mod write;

pub use read::decode;
pub use write::encode;

/// An 8-bit raster as an RLE file holds it, rows from the top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Raster {
    pub width: u32,
    pub height: u32,
    /// 1 (grey) or 3 (red, green, blue), after any colour map.
    pub channels: u8,
    /// `width × height × channels` values, channels interleaved.
    pub samples: Vec<u8>,
    /// One value a pixel, when the file has an alpha channel.
    pub alpha: Option<Vec<u8>>,
    /// One value a channel; the writer skips pixels of this colour (and
    /// alpha 0) and sets the clear-first flag.
    pub background: Option<Vec<u8>>,
    /// The comments, each usually `NAME=VALUE`.
    pub comments: Vec<String>,
}

impl Raster {
    /// A raster of no alpha, background or comments whose sample of
    /// channel `c` at pixel `(x, y)` (rows from the top) is `f(x, y, c)`.
    pub fn from_fn(
        width: u32,
        height: u32,
        channels: u8,
        f: impl Fn(u32, u32, u8) -> u8,
    ) -> Raster {
        let mut samples = Vec::with_capacity(width as usize * height as usize * channels as usize);
        for y in 0..height {
            for x in 0..width {
                samples.extend((0..channels).map(|c| f(x, y, c)));
            }
        }
        Raster {
            width,
            height,
            channels,
            samples,
            alpha: None,
            background: None,
            comments: Vec::new(),
        }
    }
}

const MAGIC: u16 = 0xCC52;
const HEADER_LEN: usize = 15;

const FLAG_CLEAR_FIRST: u8 = 0x1;
const FLAG_NO_BACKGROUND: u8 = 0x2;
const FLAG_ALPHA: u8 = 0x4;
const FLAG_COMMENT: u8 = 0x8;

/// With this bit an instruction's operand is the 16-bit word after it.
const LONG: u8 = 0x40;
const SKIP_LINES: u8 = 1;
const SET_COLOR: u8 = 2;
const SKIP_PIXELS: u8 = 3;
const BYTE_DATA: u8 = 5;
const RUN_DATA: u8 = 6;
const EOF: u8 = 7;

/// The channel number of alpha in SetColor (−1 as a byte).
const ALPHA_CHANNEL: u8 = 255;

/// The toolkit reads xlen and ylen as signed shorts (`rletopnm` turns
/// 40000 into −25536), so nothing larger is written.
pub const MAX_SIDE: u32 = i16::MAX as u32;

#[cfg(test)]
mod tests;
