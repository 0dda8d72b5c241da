//! Animations as one file: GIF (through the `image` crate, its colours cut
//! to 256 per frame by NeuQuant) and APNG (through the `png` crate,
//! lossless 8-bit RGB, read as a still PNG of the first frame by viewers
//! that do not animate). Frames are glint images, quantised as the PNG
//! writer does; all must have the first one's size.

use std::io::Cursor;
use std::path::Path;

use ::image::codecs::gif::{GifEncoder, Repeat};
use ::image::{Delay, Frame, RgbaImage};

use crate::render::Image;
use crate::{Error, Result};

/// Which animated format, chosen by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnimationFormat {
    Gif,
    Apng,
}

impl AnimationFormat {
    /// `.gif`, or `.png`/`.apng` for APNG.
    pub fn from_path(path: &Path) -> Result<AnimationFormat> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("gif") => Ok(AnimationFormat::Gif),
            Some("png" | "apng") => Ok(AnimationFormat::Apng),
            _ => Err(Error::Invalid(format!(
                "{}: an animation is written as .gif or .png (APNG)",
                path.display()
            ))),
        }
    }
}

/// The file's bytes: `frames` in order, each shown 1/`fps` s, looping for
/// ever.
pub fn encode_animation(frames: &[&Image], fps: f64, format: AnimationFormat) -> Result<Vec<u8>> {
    let Some(first) = frames.first() else {
        return Err(Error::Invalid(
            "an animation needs at least one frame".into(),
        ));
    };
    if let Some((k, f)) = frames
        .iter()
        .enumerate()
        .find(|(_, f)| (f.width, f.height) != (first.width, first.height))
    {
        return Err(Error::Invalid(format!(
            "frame {k} is {} x {}, the first {} x {}: every frame needs the same size",
            f.width, f.height, first.width, first.height
        )));
    }
    if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
        return Err(Error::Invalid(format!(
            "{fps} frames per second is not in (0, 1000]"
        )));
    }
    // The delay as a fraction of a second with a 1/1000 s denominator
    // (GIF stores hundredths; it rounds).
    let millis = (1000.0 / fps).round().clamp(1.0, 65535.0) as u16;
    match format {
        AnimationFormat::Gif => gif(frames, millis),
        AnimationFormat::Apng => apng(frames, millis),
    }
}

fn gif(frames: &[&Image], millis: u16) -> Result<Vec<u8>> {
    let fail = |e: ::image::ImageError| Error::Invalid(format!("cannot encode the GIF: {e}"));
    let mut out = Vec::new();
    {
        let mut encoder = GifEncoder::new_with_speed(&mut out, 10);
        encoder.set_repeat(Repeat::Infinite).map_err(fail)?;
        for f in frames {
            let rgba: Vec<u8> = f
                .to_rgb8()
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1], p[2], 255])
                .collect();
            let buffer = RgbaImage::from_raw(f.width, f.height, rgba)
                .ok_or_else(|| Error::Invalid("a frame's pixels do not fill it".into()))?;
            let delay = Delay::from_numer_denom_ms(u32::from(millis), 1);
            encoder
                .encode_frame(Frame::from_parts(buffer, 0, 0, delay))
                .map_err(fail)?;
        }
    }
    Ok(out)
}

fn apng(frames: &[&Image], millis: u16) -> Result<Vec<u8>> {
    let fail = |e: png::EncodingError| Error::Invalid(format!("cannot encode the APNG: {e}"));
    let first = frames[0];
    let mut out = Cursor::new(Vec::new());
    {
        let mut encoder = png::Encoder::new(&mut out, first.width, first.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_animated(frames.len() as u32, 0).map_err(fail)?;
        encoder.set_frame_delay(millis, 1000).map_err(fail)?;
        let mut writer = encoder.write_header().map_err(fail)?;
        for f in frames {
            writer.write_image_data(&f.to_rgb8()).map_err(fail)?;
        }
        writer.finish().map_err(fail)?;
    }
    Ok(out.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Color;

    fn flat(w: u32, h: u32, c: f32) -> Image {
        let mut i = Image::new(w, h);
        i.pixels.iter_mut().for_each(|p| *p = Color::splat(c));
        i
    }

    #[test]
    fn apng_frames_decode_to_their_pixels_with_their_delay() {
        let (a, b) = (flat(4, 3, 0.2), flat(4, 3, 0.9));
        let bytes = encode_animation(&[&a, &b, &a], 25.0, AnimationFormat::Apng).unwrap();
        let mut reader = png::Decoder::new(Cursor::new(bytes)).read_info().unwrap();
        let info = reader.info();
        let control = info.animation_control.expect("an animation");
        assert_eq!((control.num_frames, control.num_plays), (3, 0));
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let mut seen = Vec::new();
        for _ in 0..3 {
            reader.next_frame(&mut buf).unwrap();
            let fc = reader.info().frame_control.unwrap();
            assert_eq!((fc.delay_num, fc.delay_den), (40, 1000));
            seen.push(buf[0]);
        }
        assert_eq!(seen, [a.to_rgb8()[0], b.to_rgb8()[0], a.to_rgb8()[0]]);
    }

    #[test]
    fn gif_holds_every_frame() {
        use ::image::AnimationDecoder;
        let (a, b) = (flat(5, 2, 0.0), flat(5, 2, 1.0));
        let bytes = encode_animation(&[&a, &b], 10.0, AnimationFormat::Gif).unwrap();
        let decoder = ::image::codecs::gif::GifDecoder::new(Cursor::new(bytes)).unwrap();
        let frames = decoder.into_frames().collect_frames().unwrap();
        assert_eq!(frames.len(), 2);
        assert_eq!(frames[1].buffer().get_pixel(0, 0).0, [255, 255, 255, 255]);
        assert_eq!(frames[0].delay().numer_denom_ms(), (100, 1));
    }

    #[test]
    fn frames_of_other_sizes_and_bad_rates_are_refused() {
        let (a, b) = (flat(4, 3, 0.0), flat(3, 4, 0.0));
        let e = encode_animation(&[&a, &b], 10.0, AnimationFormat::Gif).unwrap_err();
        assert!(e.to_string().contains("frame 1 is 3 x 4"), "{e}");
        assert!(encode_animation(&[&a], 0.0, AnimationFormat::Apng).is_err());
        assert!(encode_animation(&[], 10.0, AnimationFormat::Apng).is_err());
        assert!(AnimationFormat::from_path(Path::new("x.mp4")).is_err());
    }
}
