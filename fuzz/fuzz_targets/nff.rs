//! The NFF reader on arbitrary bytes, in its default and lenient modes.
#![no_main]

use glint::formats::nff::NffOptions;
use glint_fuzz::{check_error, read_nff, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = text(data);
    for lenient in [false, true] {
        let options = NffOptions {
            lenient,
            ..NffOptions::default()
        };
        if let Err(e) = read_nff(&text, &options) {
            check_error(&e);
        }
    }
});
