//! Rayshade 4.0's example scenes of tests/data/rayshade, read as the
//! command line reads them (`formats::load`), with ashtray's IMAGEFILE set
//! to the committed stand-in texture (`make-stand-in.py` there), the one
//! Rayshade's reference pictures were made with.

use std::path::{Path, PathBuf};

use glint::formats::load::{load, LoadOptions};
use glint::Scene;

/// The examples that render as they are (the `.def.ray` files are parts).
pub const EXAMPLES: [&str; 8] = [
    "ashtray", "balls", "blob", "boxball", "csg", "glass", "mtv", "planet",
];

pub fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/rayshade")
}

/// The stand-in for ashtray's IMAGEFILE.
pub fn stand_in() -> PathBuf {
    data().join("stand-in.ppm")
}

/// `-D IMAGEFILE=…/stand-in.ppm`, as the references were made.
pub fn load_options() -> LoadOptions {
    LoadOptions {
        defines: vec![("IMAGEFILE".into(), stand_in().display().to_string())],
        ..LoadOptions::default()
    }
}

/// An example by name, at its file's own settings.
pub fn example(name: &str) -> Scene {
    let path = data().join(format!("{name}.ray"));
    load(path.to_str().unwrap(), &load_options())
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .scene
}
