//! A rendered image: linear colour per pixel, rows from the top. Values are
//! kept unclamped; writers clamp to [0, 1] and quantise (`to_rgb8`), or
//! keep them as they are (the float formats, `samples`). Greyscale is the
//! luminance of each pixel, with the weights the Utah Raster Toolkit uses
//! (its `rlestereo` and `rletogray`: 0.30 R + 0.59 G + 0.11 B, NTSC's Y
//! rounded to two digits), so that glint's grey pictures and anaglyphs
//! match the toolkit's.

use crate::math::Color;

#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Color>,
}

impl Image {
    pub fn new(width: u32, height: u32) -> Image {
        Image {
            width,
            height,
            pixels: vec![Color::ZERO; width as usize * height as usize],
        }
    }

    #[inline]
    pub fn get(&self, x: u32, y: u32) -> Color {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// 8-bit RGB, rows from the top: each channel clamped to [0, 1] and
    /// written as `round(255 · v)`, with no gamma curve, as the classic
    /// tracers did (nff.md, "Pixels").
    pub fn to_rgb8(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 3);
        for p in &self.pixels {
            for v in p.to_array() {
                out.push(quantize(v));
            }
        }
        out
    }

    /// The linear values of every pixel, rows from the top, as
    /// `channels` (3: red, green, blue; 1: luminance) interleaved.
    pub fn samples(&self, channels: Channels) -> Vec<f32> {
        match channels {
            Channels::Rgb => self.pixels.iter().flat_map(|p| p.to_array()).collect(),
            Channels::Grey => self.pixels.iter().map(|&p| luminance(p)).collect(),
        }
    }

    /// An image from interleaved samples, rows from the top: one value a
    /// pixel is grey (copied to red, green and blue), three are RGB.
    /// `None` when the count does not fit.
    pub fn from_samples(
        width: u32,
        height: u32,
        channels: Channels,
        samples: &[f32],
    ) -> Option<Image> {
        Image::from_samples_with(width, height, channels, samples, |v| v)
    }

    /// As `from_samples`, each sample made a value by `value` on the way
    /// (an 8-bit file's bytes, say): no list of values as long as the
    /// image is made in between.
    pub fn from_samples_with<T: Copy>(
        width: u32,
        height: u32,
        channels: Channels,
        samples: &[T],
        value: impl Fn(T) -> f32,
    ) -> Option<Image> {
        let n = width as usize * height as usize;
        if samples.len() != n * channels.count() {
            return None;
        }
        let pixels = match channels {
            Channels::Grey => samples.iter().map(|&v| Color::splat(value(v))).collect(),
            Channels::Rgb => samples
                .chunks_exact(3)
                .map(|c| Color::new(value(c[0]), value(c[1]), value(c[2])))
                .collect(),
        };
        Some(Image {
            width,
            height,
            pixels,
        })
    }
}

/// How many values a pixel of a file has: colour, or grey.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channels {
    Rgb,
    Grey,
}

impl Channels {
    pub fn count(self) -> usize {
        match self {
            Channels::Rgb => 3,
            Channels::Grey => 1,
        }
    }
}

/// The grey value of a colour: URT's weights (see the file's comment).
#[inline]
pub fn luminance(c: Color) -> f32 {
    0.30 * c.x + 0.59 * c.y + 0.11 * c.z
}

/// `round(65535 · clamp(v, 0, 1))`; NaN becomes 0 (16-bit PNG and PPM).
#[inline]
pub fn quantize16(v: f32) -> u16 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (v * 65535.0 + 0.5) as u16
}

/// `round(255 · clamp(v, 0, 1))`; NaN becomes 0.
#[inline]
pub fn quantize(v: f32) -> u8 {
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (v * 255.0 + 0.5) as u8
}

/// An 8-bit file's sample as a value in [0, 1] (`quantize` undone).
#[inline]
pub fn unit8(k: u8) -> f32 {
    k as f32 / 255.0
}

/// A 16-bit file's sample as a value in [0, 1] (`quantize16` undone).
#[inline]
pub fn unit16(k: u16) -> f32 {
    k as f32 / 65535.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantisation_clamps_and_rounds() {
        assert_eq!(quantize(-1.0), 0);
        assert_eq!(quantize(0.0), 0);
        assert_eq!(quantize(0.5), 128);
        assert_eq!(quantize(1.0 / 255.0 * 3.49), 3);
        assert_eq!(quantize(1.0), 255);
        assert_eq!(quantize(7.0), 255);
        assert_eq!(quantize(f32::NAN), 0);
        assert_eq!(quantize16(0.5), 32768);
        assert_eq!(quantize16(1.0 / 65535.0 * 7.49), 7);
        assert_eq!(quantize16(2.0), 65535);
        assert_eq!(quantize16(f32::NAN), 0);
    }

    #[test]
    fn grey_is_urt_luminance_and_samples_round_trip() {
        let mut img = Image::new(2, 1);
        img.pixels[0] = Color::new(1.0, 0.0, 0.0);
        img.pixels[1] = Color::new(0.0, 2.0, 1.0);
        let grey = img.samples(Channels::Grey);
        assert_eq!(grey, vec![0.30, 0.59 * 2.0 + 0.11]);
        let rgb = img.samples(Channels::Rgb);
        assert_eq!(Image::from_samples(2, 1, Channels::Rgb, &rgb), Some(img));
        let back = Image::from_samples(2, 1, Channels::Grey, &grey).unwrap();
        assert_eq!(back.pixels[0], Color::splat(0.30));
        assert_eq!(Image::from_samples(2, 2, Channels::Grey, &grey), None);
    }
}
