//! `FileAccess::Within`: a scene confined to a directory cannot make the
//! reader open a file outside it, whether it names the file by an
//! absolute path, by `..`, or relative to the working directory.

use std::path::Path;

use super::read_text;
use crate::formats::file_access::FileAccess;
use crate::formats::heightfield::{write_heightfield, HeightSamples};
use crate::formats::load::LoadOptions;

/// `root/outside.ray`, `root/hf.bin` and the confinement `root/box/`
/// holding `inside.ray` and `hf.bin`.
fn layout() -> (tempfile::TempDir, LoadOptions) {
    let root = tempfile::tempdir().unwrap();
    let inner = root.path().join("box");
    std::fs::create_dir(&inner).unwrap();
    let field = write_heightfield(
        &HeightSamples {
            size: 2,
            heights: vec![0.0, 1.0, 0.5, 0.25],
        },
        true,
    );
    for dir in [root.path(), &inner] {
        std::fs::write(dir.join("hf.bin"), &field).unwrap();
    }
    std::fs::write(root.path().join("outside.ray"), "sphere 1 0 0 0\n").unwrap();
    std::fs::write(inner.join("inside.ray"), "sphere 1 0 0 0\n").unwrap();
    let options = LoadOptions {
        file_access: FileAccess::Within(inner),
        ..LoadOptions::default()
    };
    (root, options)
}

fn read(text: &str, root: &Path, options: &LoadOptions) -> Result<usize, String> {
    read_text(text, "t.ray", &root.join("box"), options)
        .map(|r| r.scene.world.len())
        .map_err(|e| e.to_string())
}

#[test]
fn includes_outside_the_confinement_are_not_found() {
    let (root, options) = layout();
    let root = root.path();
    assert_eq!(read("#include \"inside.ray\"\n", root, &options), Ok(1));
    let outside = root.join("outside.ray").display().to_string();
    for name in ["../outside.ray", outside.as_str()] {
        let text = format!("#include \"{name}\"\n");
        let e = read(&text, root, &options).unwrap_err();
        assert!(e.starts_with("t.ray:1:10: cannot find include file"), "{e}");
        // Without the confinement the same file is read.
        assert_eq!(read(&text, root, &LoadOptions::default()), Ok(1));
    }
}

#[test]
fn heightfields_outside_the_confinement_are_not_found() {
    let (root, options) = layout();
    let root = root.path();
    assert_eq!(read("heightfield hf.bin\n", root, &options), Ok(1));
    let outside = root.join("hf.bin").display().to_string();
    for name in ["../hf.bin", outside.as_str()] {
        let text = format!("heightfield \"{name}\"\n");
        let e = read(&text, root, &options).unwrap_err();
        assert!(e.contains("cannot open heightfield file"), "{e}");
        assert_eq!(read(&text, root, &LoadOptions::default()), Ok(1));
    }
}
