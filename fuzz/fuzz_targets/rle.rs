//! The Utah RLE reader on arbitrary bytes: it must refuse or decode, never
//! panic, and what it decodes must be whole and survive glint's writer.
#![no_main]

use std::path::Path;

use glint::formats::rle::{decode, encode, MAX_SIDE};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(r) = decode(data, Path::new("fuzz.rle")) else {
        return;
    };
    let pixels = r.width as usize * r.height as usize;
    assert_eq!(r.samples.len(), pixels * r.channels as usize);
    assert!(r.alpha.as_ref().is_none_or(|a| a.len() == pixels));
    if r.width <= MAX_SIDE && r.height <= MAX_SIDE {
        let again = decode(&encode(&r).unwrap(), Path::new("again.rle")).unwrap();
        assert_eq!((again.samples, again.alpha), (r.samples, r.alpha));
    }
});
