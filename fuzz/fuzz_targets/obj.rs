//! The OBJ reader (our checks, then tobj) on arbitrary bytes, with no
//! material library read; what it reads is written back as OBJ.
#![no_main]

use glint::formats::{mesh_write, obj};
use glint_fuzz::{check_error, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    match obj::parse(&text(data), "fuzz.obj", "fuzz", None) {
        Ok(read) => {
            let mesh = mesh_write::collect(&read.scene).expect("a mesh scene is a mesh");
            mesh_write::write_obj(&mesh, "fuzz.mtl", &mut Vec::new()).expect("written to memory");
        }
        Err(e) => check_error(&e),
    }
});
