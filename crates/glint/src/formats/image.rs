//! Image writers, chosen by the output's extension: PNG (through the
//! `image` crate) and binary PPM (P6, written here). Both are 8 bits per
//! channel, quantised by `Image::to_rgb8` (clamp, `round(255 v)`, no gamma).

use std::path::Path;

use super::atomic::write_atomically;
use crate::render::Image;
use crate::{Error, Result};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Png,
    Ppm,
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
            _ => Err(Error::Invalid(format!(
                "{}: unknown image format '{}' (expected .png or .ppm)",
                path.display(),
                ext
            ))),
        }
    }
}

/// The file's bytes in `format`.
pub fn encode(image: &Image, format: ImageFormat) -> Result<Vec<u8>> {
    let rgb = image.to_rgb8();
    match format {
        ImageFormat::Ppm => {
            let mut out = format!("P6\n{} {}\n255\n", image.width, image.height).into_bytes();
            out.extend_from_slice(&rgb);
            Ok(out)
        }
        ImageFormat::Png => {
            let mut out = Vec::new();
            let encoder = ::image::codecs::png::PngEncoder::new(&mut out);
            ::image::ImageEncoder::write_image(
                encoder,
                &rgb,
                image.width,
                image.height,
                ::image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| Error::Invalid(format!("PNG encoding failed: {e}")))?;
            Ok(out)
        }
    }
}

/// Writes `image` to `path` in the format its extension names, atomically.
pub fn write_image(image: &Image, path: &Path) -> Result<()> {
    let format = ImageFormat::from_path(path)?;
    let bytes = encode(image, format).map_err(|e| Error::Image {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    write_atomically(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Color;

    fn sample() -> Image {
        let mut img = Image::new(3, 2);
        img.pixels[0] = Color::new(1.0, 0.5, 0.0);
        img.pixels[5] = Color::new(2.0, -1.0, 0.2);
        img
    }

    #[test]
    fn ppm_header_and_bytes() {
        let bytes = encode(&sample(), ImageFormat::Ppm).unwrap();
        let header = b"P6\n3 2\n255\n";
        assert_eq!(&bytes[..header.len()], header);
        let body = &bytes[header.len()..];
        assert_eq!(body.len(), 18);
        assert_eq!(&body[..3], &[255, 128, 0]);
        assert_eq!(&body[15..], &[255, 0, 51]);
    }

    #[test]
    fn png_decodes_to_the_same_pixels() {
        let bytes = encode(&sample(), ImageFormat::Png).unwrap();
        let back = ::image::load_from_memory(&bytes).unwrap().to_rgb8();
        assert_eq!(back.dimensions(), (3, 2));
        assert_eq!(back.into_raw(), sample().to_rgb8());
    }

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a/b.PNG")).unwrap(),
            ImageFormat::Png
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("b.ppm")).unwrap(),
            ImageFormat::Ppm
        );
        assert!(ImageFormat::from_path(Path::new("b.gif")).is_err());
        assert!(ImageFormat::from_path(Path::new("noext")).is_err());
    }
}
