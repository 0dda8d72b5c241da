//! The Rayshade reader: preprocessor and parser into a scene.
#![no_main]

use glint_fuzz::{check_error, read_rayshade, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(e) = read_rayshade(&text(data)) {
        check_error(&e);
    }
});
