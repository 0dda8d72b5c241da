//! The Rayshade preprocessor alone; `#include` finds only the files of
//! the sandbox (see glint_fuzz::sandbox).
#![no_main]

use glint::formats::rayshade::preprocess::preprocess_text;
use glint_fuzz::{check_error, preprocess_options, sandbox, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = text(data);
    match preprocess_text(&text, "fuzz.ray", &sandbox(), &preprocess_options()) {
        Ok(pre) => {
            // Every output byte maps back to a place in the sources. (Not
            // necessarily to a line >= 1: after a line marker `# 0`, which
            // gcc -E writes, the next line is line 0.)
            for offset in [0, pre.text.len() / 2, pre.text.len()] {
                let _ = pre.locate(offset);
            }
        }
        Err(e) => check_error(&e),
    }
});
