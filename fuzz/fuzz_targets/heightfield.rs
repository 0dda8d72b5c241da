//! The heightfield file reader on arbitrary bytes, and the shape built
//! from what it accepts.
#![no_main]

use glint::formats::heightfield::parse_heightfield;
use glint::shapes::Heightfield;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(samples) = parse_heightfield(data, "fuzz.hf") {
        assert_eq!(samples.heights.len(), (samples.size as usize).pow(2));
        let _ = Heightfield::new(samples);
    }
});
