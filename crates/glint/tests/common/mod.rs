//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The reference SPD scenes (`$GLINT_SHARED/spd`, else `shared/spd` beside
/// the checkout), or `None` when absent: tests that need them then skip.
pub fn spd_dir() -> Option<PathBuf> {
    let base = std::env::var_os("GLINT_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared")));
    let dir = base.join("spd");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("note: {} not found, skipping", dir.display());
        None
    }
}

/// Reads a reference SPD scene by name (`balls`, `gears-s1`, ...).
pub fn spd_scene(name: &str) -> Option<glint::Scene> {
    let path = spd_dir()?.join(format!("{name}.nff"));
    let parsed = glint::formats::nff::read_path(&path, &Default::default()).unwrap();
    Some(parsed.scene)
}
