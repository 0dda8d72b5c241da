//! The PLY reader (ply-rs-bw, element by element) on arbitrary bytes,
//! ASCII or binary; what it reads is written back as binary PLY.
#![no_main]

use glint::formats::{mesh_write, ply};
use glint_fuzz::check_error;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    match ply::parse(data, "fuzz.ply", "fuzz") {
        Ok(read) => {
            let mesh = mesh_write::collect(&read.scene).expect("a mesh scene is a mesh");
            mesh_write::write_ply(&mesh, true, &mut Vec::new()).expect("written to memory");
        }
        Err(e) => check_error(&e),
    }
});
