//! JPEG, read only (for image textures, spec 13.6), through the `image`
//! crate's decoder: grey or colour, 8 bits. glint writes no JPEG: its
//! renders are kept lossless.

use std::io::Cursor;
use std::path::Path;

use ::image::codecs::jpeg::JpegDecoder;
use ::image::{DynamicImage, ImageDecoder};

use super::image::{check_size, image_error};
use crate::render::{unit8, Channels, Image};
use crate::Result;

/// Whether `path` names a JPEG file (`.jpg`, `.jpeg`, any case).
pub fn is_jpeg(path: &Path) -> bool {
    path.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .is_some_and(|e| e == "jpg" || e == "jpeg")
}

pub fn read(path: &Path) -> Result<Image> {
    let bytes = std::fs::read(path).map_err(|e| crate::Error::io(path, e))?;
    decode(&bytes, path)
}

pub fn decode(bytes: &[u8], name: &Path) -> Result<Image> {
    let bad = |e: ::image::ImageError| image_error(name, format!("not a readable JPEG file: {e}"));
    let decoder = JpegDecoder::new(Cursor::new(bytes)).map_err(bad)?;
    let (width, height) = decoder.dimensions();
    check_size(name, width, height)?;
    let grey = !decoder.color_type().has_color();
    let image = DynamicImage::from_decoder(decoder).map_err(bad)?;
    let (channels, raw) = if grey {
        (Channels::Grey, image.to_luma8().into_raw())
    } else {
        (Channels::Rgb, image.to_rgb8().into_raw())
    };
    Image::from_samples_with(width, height, channels, &raw, unit8)
        .ok_or_else(|| image_error(name, "the decoded samples do not fill the image"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ::image::codecs::jpeg::JpegEncoder;
    use ::image::ExtendedColorType;

    fn jpeg(width: u32, height: u32, rgb: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        JpegEncoder::new_with_quality(&mut out, 100)
            .encode(rgb, width, height, ExtendedColorType::Rgb8)
            .unwrap();
        out
    }

    #[test]
    fn a_jpeg_decodes_to_its_colours_rows_from_the_top() {
        // 16 × 16: top half red, bottom half blue (JPEG is lossy: near).
        let mut rgb = Vec::new();
        for y in 0..16 {
            for _ in 0..16 {
                rgb.extend_from_slice(if y < 8 {
                    &[250, 10, 10]
                } else {
                    &[10, 10, 250]
                });
            }
        }
        let image = decode(&jpeg(16, 16, &rgb), Path::new("t.jpg")).unwrap();
        assert_eq!((image.width, image.height), (16, 16));
        let top = image.get(4, 2);
        let bottom = image.get(4, 13);
        assert!(top.x > 0.9 && top.z < 0.1, "{top}");
        assert!(bottom.z > 0.9 && bottom.x < 0.1, "{bottom}");
    }

    #[test]
    fn an_image_texture_reads_a_jpeg_file_with_row_zero_at_the_bottom() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.jpeg");
        let mut rgb = Vec::new();
        for y in 0..16 {
            for _ in 0..16 {
                rgb.extend_from_slice(if y < 8 {
                    &[250, 10, 10]
                } else {
                    &[10, 10, 250]
                });
            }
        }
        std::fs::write(&path, jpeg(16, 16, &rgb)).unwrap();
        let t = crate::texture::image_texture::TextureImage::read(&path).unwrap();
        // Row 0 is the bottom of the picture: blue.
        assert!(t.pixels[0].z > 0.9 && t.pixels[0].x < 0.1);
        assert!(t.pixels[15 * 16].x > 0.9);
    }

    #[test]
    fn names_and_garbage() {
        assert!(is_jpeg(Path::new("a/B.JPG")) && is_jpeg(Path::new("c.jpeg")));
        assert!(!is_jpeg(Path::new("c.png")));
        let e = decode(b"not a jpeg", Path::new("x.jpg"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("x.jpg") && e.contains("not a readable JPEG"),
            "{e}"
        );
    }
}
