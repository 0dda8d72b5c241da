//! The image readers (image textures, `glint compare`) on arbitrary bytes,
//! the first byte choosing the format: each must refuse or decode, never
//! panic, and what it decodes must hold as many pixels as its size says.
//! PFM keeps floats as they are: what decodes must survive glint's writer
//! to the bit.
#![no_main]

use std::path::Path;

use glint::formats::image::{decode, encode, ImageFormat};
use glint::formats::jpeg;
use libfuzzer_sys::fuzz_target;

const FORMATS: [ImageFormat; 6] = [
    ImageFormat::Ppm,
    ImageFormat::Pgm,
    ImageFormat::Pfm,
    ImageFormat::Png,
    ImageFormat::Exr,
    ImageFormat::Rle,
];

fuzz_target!(|data: &[u8]| {
    let Some((&which, bytes)) = data.split_first() else {
        return;
    };
    let name = Path::new("fuzz.image");
    let which = which as usize % (FORMATS.len() + 1);
    let decoded = match FORMATS.get(which) {
        Some(&format) => decode(bytes, format, name),
        None => jpeg::decode(bytes, name),
    };
    let Ok(image) = decoded else {
        return;
    };
    assert_eq!(
        image.pixels.len(),
        image.width as usize * image.height as usize
    );
    if FORMATS.get(which) == Some(&ImageFormat::Pfm) {
        let again = decode(
            &encode(&image, ImageFormat::Pfm).unwrap(),
            ImageFormat::Pfm,
            name,
        )
        .unwrap();
        let bits = |i: &glint::render::Image| {
            i.pixels
                .iter()
                .flat_map(|c| c.to_array().map(f32::to_bits))
                .collect::<Vec<_>>()
        };
        assert_eq!((again.width, again.height), (image.width, image.height));
        assert_eq!(bits(&again), bits(&image));
    }
});
