//! The image formats: what each writes, and that reading gives it back.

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

/// Values that 8 bits keep exactly, plus one above 1 and one below 0.
fn hdr_sample() -> Image {
    let mut img = Image::new(3, 2);
    img.pixels[0] = Color::new(3.5, 0.25, -0.5);
    img.pixels[1] = Color::new(1.0, 0.5, 0.0);
    img.pixels[4] = Color::new(1e-3, 7.0, 0.125);
    img
}

fn round_trip(image: &Image, format: ImageFormat, options: WriteOptions) -> Image {
    let bytes = encode_with(image, format, &options).unwrap();
    decode(&bytes, format, Path::new("t")).unwrap()
}

#[test]
fn float_formats_keep_the_unclamped_values() {
    for format in [ImageFormat::Pfm, ImageFormat::Exr] {
        let back = round_trip(&hdr_sample(), format, WriteOptions::default());
        assert_eq!(back, hdr_sample(), "{format:?}");
        let grey = round_trip(
            &hdr_sample(),
            format,
            WriteOptions {
                grey: true,
                ..WriteOptions::default()
            },
        );
        let want = hdr_sample().samples(Channels::Grey);
        let got: Vec<f32> = grey.pixels.iter().map(|p| p.x).collect();
        assert_eq!(got, want, "{format:?}");
    }
}

#[test]
fn integer_formats_give_back_their_quantised_values() {
    let quantised = |img: &Image, levels: f32| {
        let mut q = img.clone();
        for p in &mut q.pixels {
            *p = Color::from_array(
                p.to_array()
                    .map(|v| (v.clamp(0.0, 1.0) * levels).round() / levels),
            );
        }
        q
    };
    for format in [ImageFormat::Png, ImageFormat::Ppm, ImageFormat::Rle] {
        let back = round_trip(&hdr_sample(), format, WriteOptions::default());
        assert_eq!(back.to_rgb8(), hdr_sample().to_rgb8(), "{format:?}");
        assert_eq!(back, quantised(&hdr_sample(), 255.0), "{format:?}");
    }
    let sixteen = WriteOptions {
        bit_depth: BitDepth::Sixteen,
        ..WriteOptions::default()
    };
    for format in [ImageFormat::Png, ImageFormat::Ppm] {
        let back = round_trip(&hdr_sample(), format, sixteen);
        assert_eq!(back, quantised(&hdr_sample(), 65535.0), "{format:?}");
    }
}

#[test]
fn grey_files_have_one_channel_of_luminance() {
    let img = hdr_sample();
    let grey = WriteOptions {
        grey: true,
        ..WriteOptions::default()
    };
    let want: Vec<u8> = img
        .samples(Channels::Grey)
        .into_iter()
        .map(crate::render::quantize)
        .collect();
    let pgm = encode(&img, ImageFormat::Pgm).unwrap();
    assert!(pgm.starts_with(b"P5\n3 2\n255\n"));
    assert_eq!(&pgm[11..], &want[..]);
    let png = encode_with(&img, ImageFormat::Png, &grey).unwrap();
    let back = ::image::load_from_memory(&png).unwrap();
    assert_eq!(back.color(), ::image::ColorType::L8);
    assert_eq!(back.to_luma8().into_raw(), want);
    let rle = encode_with(&img, ImageFormat::Rle, &grey).unwrap();
    assert_eq!(rle[11], 1, "one colour channel");
    let back = decode(&rle, ImageFormat::Rle, Path::new("g.rle")).unwrap();
    assert_eq!(
        back.pixels
            .iter()
            .map(|p| crate::render::quantize(p.y))
            .collect::<Vec<_>>(),
        want
    );
}

#[test]
fn sixteen_bits_only_where_the_format_has_them() {
    let sixteen = WriteOptions {
        bit_depth: BitDepth::Sixteen,
        ..WriteOptions::default()
    };
    for format in [ImageFormat::Rle, ImageFormat::Pfm, ImageFormat::Exr] {
        let err = encode_with(&sample(), format, &sixteen)
            .unwrap_err()
            .to_string();
        assert!(err.contains("--bit-depth 16"), "{err}");
    }
    let png = encode_with(&sample(), ImageFormat::Png, &sixteen).unwrap();
    let back = ::image::load_from_memory(&png).unwrap();
    assert_eq!(back.color(), ::image::ColorType::Rgb16);
    assert_eq!(back.to_rgb16().as_raw()[..3], [65535, 32768, 0]);
}

#[test]
fn plain_netpbm_files_are_read() {
    let p3 = b"P3\n# a comment\n2 1\n15\n15 0 3  0 15 0\n";
    let img = decode(p3, ImageFormat::Ppm, Path::new("p3.ppm")).unwrap();
    assert_eq!(
        img.pixels,
        vec![Color::new(1.0, 0.0, 0.2), Color::new(0.0, 1.0, 0.0)]
    );
    let p2 = b"P2 2 1 255 0 51";
    let img = decode(p2, ImageFormat::Pgm, Path::new("p2.pgm")).unwrap();
    assert_eq!(img.pixels[1], Color::splat(0.2));
}

#[test]
fn damaged_files_are_refused_naming_the_file() {
    let img = sample();
    let cases: Vec<(ImageFormat, Vec<u8>)> = vec![
        (ImageFormat::Ppm, b"P6\n3 2\n255\n\x01\x02".to_vec()),
        (ImageFormat::Ppm, b"P6\n3 2\n".to_vec()),
        (ImageFormat::Ppm, b"P6\n100000 100000\n255\n".to_vec()),
        (ImageFormat::Ppm, b"P3\n2 1\n255\n1 2 3 4\n".to_vec()),
        (ImageFormat::Ppm, b"P3\n1 1\n255\n1 2 300\n".to_vec()),
        (ImageFormat::Pgm, b"P5\n2 2\n0\n\x00\x00\x00\x00".to_vec()),
        (ImageFormat::Pfm, b"PF\n2 2\n-1.0\n\x00\x00".to_vec()),
        (ImageFormat::Pfm, b"PF\n2 2\n".to_vec()),
        (ImageFormat::Pfm, b"PF\n99999 99999\n-1.0\n".to_vec()),
        (
            ImageFormat::Png,
            encode(&img, ImageFormat::Png).unwrap()[..40].to_vec(),
        ),
        (
            ImageFormat::Exr,
            encode(&img, ImageFormat::Exr).unwrap()[..60].to_vec(),
        ),
        (ImageFormat::Exr, b"not an exr".to_vec()),
        (
            ImageFormat::Rle,
            encode(&img, ImageFormat::Rle).unwrap()[..20].to_vec(),
        ),
    ];
    for (format, bytes) in cases {
        let err = decode(&bytes, format, Path::new("bad.file"))
            .expect_err(&format!("{format:?} {bytes:?}"))
            .to_string();
        assert!(err.starts_with("bad.file: "), "{err}");
    }
}

#[test]
fn every_format_is_read_back_from_its_file() {
    let dir = tempfile::tempdir().unwrap();
    for ext in ["png", "ppm", "pgm", "pfm", "exr", "rle"] {
        let path = dir.path().join(format!("x.{ext}"));
        write_image(&sample(), &path).unwrap();
        let back = read_image(&path).unwrap();
        assert_eq!((back.width, back.height), (3, 2), "{ext}");
    }
    let err = read_image(&dir.path().join("missing.png"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("missing.png"), "{err}");
}
