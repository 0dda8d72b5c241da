//! The OFF reader on arbitrary bytes; what it reads is written back as OFF.
#![no_main]

use glint::formats::{mesh_write, off};
use glint_fuzz::{check_error, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    match off::parse(&text(data), "fuzz.off", "fuzz") {
        Ok(read) => {
            let mesh = mesh_write::collect(&read.scene).expect("a mesh scene is a mesh");
            mesh_write::write_off(&mesh, &mut Vec::new()).expect("written to memory");
        }
        Err(e) => check_error(&e),
    }
});
