//! Where a scene comes from: the library's `formats::load` reads any scene
//! name; with none named, `render` and `info` use glint's own showcase
//! (`glint:showcase`, built in).

use glint::formats::load::{LoadOptions, Loaded};

/// What `render` and `info` use when no scene is named.
pub const DEFAULT_SCENE: &str = glint::formats::showcase::NAME;

pub fn load(source: Option<&str>, options: &LoadOptions) -> glint::Result<Loaded> {
    glint::formats::load::load(source.unwrap_or(DEFAULT_SCENE), options)
}

/// Prints a reader's warning on standard error, marked as one once: the
/// Rayshade reader's already say `FILE:LINE:COLUMN: warning: …`.
pub fn print_warning(w: &str) {
    if w.contains(": warning: ") {
        eprintln!("{w}");
    } else {
        eprintln!("warning: {w}");
    }
}
