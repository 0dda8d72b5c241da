//! What the fuzz targets share: the sandbox directory that Rayshade input
//! may read files from (and nothing else), and the readers called the way
//! the targets call them.

use std::path::{Path, PathBuf};

use glint::formats::file_access::FileAccess;
use glint::formats::load::LoadOptions;
use glint::formats::nff::{self, NffOptions};
use glint::formats::rayshade::{self, preprocess::PreprocessOptions};
use glint::Scene;

/// `fuzz/sandbox`: a few files an input may `#include` or name
/// (`inc.ray`, `hf.bin`, `c.map`). The readers are confined to it
/// (`FileAccess::Within`), so no input can make them read any other file
/// of the machine, and a crash reproduces anywhere the repository is.
pub fn sandbox() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("sandbox")
}

pub fn preprocess_options() -> PreprocessOptions {
    PreprocessOptions {
        file_access: FileAccess::Within(sandbox()),
        ..PreprocessOptions::default()
    }
}

pub fn load_options() -> LoadOptions {
    LoadOptions {
        file_access: FileAccess::Within(sandbox()),
        ..LoadOptions::default()
    }
}

/// Bytes as the readers see a file's text (they read files lossily too).
pub fn text(data: &[u8]) -> String {
    String::from_utf8_lossy(data).into_owned()
}

/// The Rayshade reader on `text`, as if it were `fuzz.ray` in the sandbox.
pub fn read_rayshade(text: &str) -> glint::Result<Scene> {
    let read = rayshade::read_text(text, "fuzz.ray", &sandbox(), &load_options())?;
    Ok(read.scene)
}

pub fn read_nff(text: &str, options: &NffOptions) -> glint::Result<Scene> {
    Ok(nff::parse(text, "fuzz.nff", options)?.scene)
}

/// Every error must name file, line and column (DESIGN.md): a parse
/// error names a file. (Its line may be 0: after a line marker `# 0`,
/// which gcc -E writes, the next line is line 0.)
pub fn check_error(error: &glint::Error) {
    if let glint::Error::Parse { file, .. } = error {
        assert!(!file.is_empty(), "{error}");
    }
}
