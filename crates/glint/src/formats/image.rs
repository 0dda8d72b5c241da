//! Images in and out, the format chosen by the file's extension: PNG (8 or
//! 16 bits, through the `image` crate), the netpbm formats PPM and PGM,
//! PFM and OpenEXR (32-bit float, the linear values unclamped), and the
//! Utah Raster Toolkit's RLE. Integer formats are quantised by clamping to
//! [0, 1] and rounding (`round(255 v)`, `round(65535 v)`), with no gamma;
//! greyscale files hold each pixel's luminance (`render::luminance`).
//! Reading gives the linear values back: an integer sample `k` of maximum
//! `m` is `k / m`, so an 8-bit file read and written again is unchanged.

use std::path::Path;

use super::atomic::write_atomically;
use super::{exr, netpbm, pfm, png, rle};
use crate::render::{unit8, Channels, Image};
use crate::{Error, Result};

/// The most pixels an image read from a file may have: 8192 × 8192. A
/// header is checked against it before anything is allocated, so a
/// corrupt or hostile size costs nothing.
pub const MAX_PIXELS: u64 = 1 << 26;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Png,
    /// Binary PPM (P6) when written; P3 and P6 read.
    Ppm,
    /// Binary PGM (P5) when written, always grey; P2 and P5 read.
    Pgm,
    Pfm,
    Exr,
    Rle,
}

/// Bits per sample of the integer formats.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BitDepth {
    #[default]
    Eight,
    Sixteen,
}

/// How an image is written, beyond its format.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WriteOptions {
    /// Luminance in one channel instead of colour.
    pub grey: bool,
    pub bit_depth: BitDepth,
}

impl ImageFormat {
    /// The format named by `path`'s extension (case-insensitive).
    pub fn from_path(path: &Path) -> Result<ImageFormat> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "png" => Ok(ImageFormat::Png),
            "ppm" | "pnm" => Ok(ImageFormat::Ppm),
            "pgm" => Ok(ImageFormat::Pgm),
            "pfm" => Ok(ImageFormat::Pfm),
            "exr" => Ok(ImageFormat::Exr),
            "rle" => Ok(ImageFormat::Rle),
            _ => Err(Error::Invalid(format!(
                "{}: unknown image format '{}' (expected .png, .ppm, .pgm, .pfm, .exr or .rle)",
                path.display(),
                ext
            ))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            ImageFormat::Png => "PNG",
            ImageFormat::Ppm => "PPM",
            ImageFormat::Pgm => "PGM",
            ImageFormat::Pfm => "PFM",
            ImageFormat::Exr => "OpenEXR",
            ImageFormat::Rle => "Utah RLE",
        }
    }

    /// Refuses what the format cannot hold: 16 bits in RLE (8 only) or
    /// in the float formats.
    pub fn check(self, options: &WriteOptions) -> Result<()> {
        let sixteen = matches!(self, ImageFormat::Png | ImageFormat::Ppm | ImageFormat::Pgm);
        if options.bit_depth == BitDepth::Sixteen && !sixteen {
            let why = match self {
                ImageFormat::Rle => "8 bits a channel only",
                _ => "32-bit floating point, keeping the unclamped values",
            };
            return Err(Error::Invalid(format!(
                "--bit-depth 16 needs .png, .ppm or .pgm: {} is {why}",
                self.name()
            )));
        }
        Ok(())
    }

    fn channels(self, options: &WriteOptions) -> Channels {
        if options.grey || self == ImageFormat::Pgm {
            Channels::Grey
        } else {
            Channels::Rgb
        }
    }
}

/// The file's bytes in `format`, 8-bit colour.
pub fn encode(image: &Image, format: ImageFormat) -> Result<Vec<u8>> {
    encode_with(image, format, &WriteOptions::default())
}

/// The file's bytes in `format` as `options` say.
pub fn encode_with(image: &Image, format: ImageFormat, options: &WriteOptions) -> Result<Vec<u8>> {
    format.check(options)?;
    let channels = format.channels(options);
    let sixteen = options.bit_depth == BitDepth::Sixteen;
    match format {
        ImageFormat::Png => png::encode(image, channels, sixteen),
        ImageFormat::Ppm | ImageFormat::Pgm => Ok(netpbm::encode(image, channels, sixteen)),
        ImageFormat::Pfm => Ok(pfm::encode(image, channels)),
        ImageFormat::Exr => exr::encode(image, channels),
        ImageFormat::Rle => rle::encode(&rle_raster(image, channels)),
    }
}

/// Writes `image` to `path` in the format its extension names, 8-bit
/// colour, atomically.
pub fn write_image(image: &Image, path: &Path) -> Result<()> {
    write_image_with(image, path, &WriteOptions::default())
}

/// Writes `image` to `path` as `options` say, atomically: a failure leaves
/// no file.
pub fn write_image_with(image: &Image, path: &Path, options: &WriteOptions) -> Result<()> {
    let format = ImageFormat::from_path(path)?;
    let bytes = encode_with(image, format, options).map_err(|e| Error::Image {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    write_atomically(path, &bytes)
}

/// Reads an image of any format glint writes, chosen by the extension.
/// Grey files give grey colours; alpha is dropped (as `rletopnm` drops it).
pub fn read_image(path: &Path) -> Result<Image> {
    let format = ImageFormat::from_path(path)?;
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    decode(&bytes, format, path)
}

/// Decodes a file's bytes; `name` is the file, for messages.
pub fn decode(bytes: &[u8], format: ImageFormat, name: &Path) -> Result<Image> {
    match format {
        ImageFormat::Png => png::decode(bytes, name),
        ImageFormat::Ppm | ImageFormat::Pgm => netpbm::decode(bytes, name),
        ImageFormat::Pfm => pfm::decode(bytes, name),
        ImageFormat::Exr => exr::decode(bytes, name),
        ImageFormat::Rle => {
            let raster = rle::decode(bytes, name)?;
            let channels = if raster.channels == 1 {
                Channels::Grey
            } else {
                Channels::Rgb
            };
            Image::from_samples_with(
                raster.width,
                raster.height,
                channels,
                &raster.samples,
                unit8,
            )
            .ok_or_else(|| image_error(name, "the decoded samples do not fill the image"))
        }
    }
}

/// The 8-bit raster of `image` for the RLE writer. Its background is the
/// commonest colour, so that the writer skips most pixels of a render.
fn rle_raster(image: &Image, channels: Channels) -> rle::Raster {
    let samples: Vec<u8> = image
        .samples(channels)
        .into_iter()
        .map(crate::render::quantize)
        .collect();
    let n = channels.count();
    let mut counts = std::collections::HashMap::new();
    for p in samples.chunks_exact(n) {
        *counts.entry(p).or_insert(0usize) += 1;
    }
    let background = counts
        .into_iter()
        .max_by_key(|&(p, count)| (count, std::cmp::Reverse(p)))
        .map(|(p, _)| p.to_vec());
    rle::Raster {
        width: image.width,
        height: image.height,
        channels: n as u8,
        samples,
        alpha: None,
        background,
        comments: Vec::new(),
    }
}

/// A decoding error naming the file.
pub(crate) fn image_error(name: &Path, message: impl Into<String>) -> Error {
    Error::Image {
        path: name.to_path_buf(),
        message: message.into(),
    }
}

/// Refuses an image of no pixels or of more than `MAX_PIXELS`, before its
/// pixels are allocated.
pub(crate) fn check_size(name: &Path, width: u32, height: u32) -> Result<()> {
    let pixels = width as u64 * height as u64;
    if pixels == 0 {
        return Err(image_error(
            name,
            format!("the image is {width}x{height}: no pixels"),
        ));
    }
    if pixels > MAX_PIXELS {
        return Err(image_error(
            name,
            format!("the image is {width}x{height}, more than the {MAX_PIXELS} pixels glint reads"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests;
