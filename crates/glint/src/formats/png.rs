//! PNG through the `image` crate: written as 8- or 16-bit RGB or grey,
//! read from any PNG (8 or 16 bits, grey or colour; alpha dropped).

use std::io::Cursor;
use std::path::Path;

use ::image::codecs::png::{PngDecoder, PngEncoder};
use ::image::{DynamicImage, ExtendedColorType, ImageDecoder, ImageEncoder};

use super::image::{check_size, image_error};
use crate::render::{quantize, quantize16, unit16, unit8, Channels, Image};
use crate::{Error, Result};

pub fn encode(image: &Image, channels: Channels, sixteen: bool) -> Result<Vec<u8>> {
    let samples = image.samples(channels);
    let (bytes, color): (Vec<u8>, _) = if sixteen {
        // The encoder takes 16-bit samples in the machine's byte order.
        let bytes = samples
            .iter()
            .flat_map(|&v| quantize16(v).to_ne_bytes())
            .collect();
        let color = match channels {
            Channels::Rgb => ExtendedColorType::Rgb16,
            Channels::Grey => ExtendedColorType::L16,
        };
        (bytes, color)
    } else {
        let bytes = samples.iter().map(|&v| quantize(v)).collect();
        let color = match channels {
            Channels::Rgb => ExtendedColorType::Rgb8,
            Channels::Grey => ExtendedColorType::L8,
        };
        (bytes, color)
    };
    let mut out = Vec::new();
    PngEncoder::new(&mut out)
        .write_image(&bytes, image.width, image.height, color)
        .map_err(|e| Error::Invalid(format!("PNG encoding failed: {e}")))?;
    Ok(out)
}

pub fn decode(bytes: &[u8], name: &Path) -> Result<Image> {
    let bad = |e: ::image::ImageError| image_error(name, format!("not a readable PNG file: {e}"));
    let decoder = PngDecoder::new(Cursor::new(bytes)).map_err(bad)?;
    let (width, height) = decoder.dimensions();
    check_size(name, width, height)?;
    let color = decoder.color_type();
    let image = DynamicImage::from_decoder(decoder).map_err(bad)?;
    let sixteen = color.bytes_per_pixel() / color.channel_count() > 1;
    let grey = !color.has_color();
    let channels = if grey { Channels::Grey } else { Channels::Rgb };
    if sixteen {
        let raw = if grey {
            image.into_luma16().into_raw()
        } else {
            image.into_rgb16().into_raw()
        };
        Image::from_samples_with(width, height, channels, &raw, unit16)
    } else {
        let raw = if grey {
            image.into_luma8().into_raw()
        } else {
            image.into_rgb8().into_raw()
        };
        Image::from_samples_with(width, height, channels, &raw, unit8)
    }
    .ok_or_else(|| image_error(name, "the decoded samples do not fill the image"))
}

/// The alpha channel of a PNG (rows from the top, 0…1), `None` when it
/// has none.
pub(crate) fn decode_alpha(bytes: &[u8], name: &Path) -> Result<Option<Vec<f32>>> {
    let bad = |e: ::image::ImageError| image_error(name, format!("not a readable PNG file: {e}"));
    let decoder = PngDecoder::new(Cursor::new(bytes)).map_err(bad)?;
    let color = decoder.color_type();
    if !color.has_alpha() {
        return Ok(None);
    }
    let (width, height) = decoder.dimensions();
    check_size(name, width, height)?;
    let image = DynamicImage::from_decoder(decoder).map_err(bad)?;
    let sixteen = color.bytes_per_pixel() / color.channel_count() > 1;
    Ok(Some(if sixteen {
        let rgba = image.to_rgba16();
        rgba.as_raw()
            .chunks_exact(4)
            .map(|p| unit16(p[3]))
            .collect()
    } else {
        let rgba = image.to_rgba8();
        rgba.as_raw().chunks_exact(4).map(|p| unit8(p[3])).collect()
    }))
}
