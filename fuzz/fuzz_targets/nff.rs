//! The NFF reader on arbitrary bytes, in its default and lenient modes;
//! and its reading in pieces (which big files take) held to the whole
//! read: the same scene, or the same error.
#![no_main]

use glint::formats::nff::{self, NffOptions};
use glint_fuzz::{check_error, read_nff, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = text(data);
    for lenient in [false, true] {
        let options = NffOptions {
            lenient,
            ..NffOptions::default()
        };
        let whole = read_nff(&text, &options);
        if let Err(e) = &whole {
            check_error(e);
        }
        // Pieces of a line or two.
        let pieces = nff::parse_in_pieces_of(&text, 16, "fuzz.nff", &options).map(|s| s.scene);
        match (&whole, &pieces) {
            (Ok(a), Ok(b)) => assert!(a == b, "the pieces read another scene"),
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
            _ => panic!("whole {whole:?}, in pieces {pieces:?}"),
        }
    }
});
