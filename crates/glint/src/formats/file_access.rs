//! Which files a scene may make its reader open. A Rayshade scene names
//! files (`#include`, heightfields, colour maps, images) that are looked
//! up on disk, by absolute path or relative to the working directory; a
//! scene from an untrusted source, or a fuzzer's made-up input, must not be
//! able to make the reader open any file of the machine. `Within(DIR)`
//! confines every such file to DIR: a file outside it (after symbolic links
//! and `..` are resolved) is treated as not found.

use std::path::{Path, PathBuf};

#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum FileAccess {
    /// Any file the process can read (the command line's scenes).
    #[default]
    Any,
    /// Only files inside this directory.
    Within(PathBuf),
}

impl FileAccess {
    /// Whether the scene may have the reader open `path`.
    pub fn allows(&self, path: &Path) -> bool {
        match self {
            FileAccess::Any => true,
            // Canonical forms on both sides, so that neither `..` nor a
            // link can lead out; a path that cannot be resolved (it does
            // not exist) is refused too, as it could not be read anyway.
            FileAccess::Within(dir) => match (dir.canonicalize(), path.canonicalize()) {
                (Ok(dir), Ok(path)) => path.starts_with(dir),
                _ => false,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_refuses_files_outside_the_directory_however_named() {
        let root = tempfile::tempdir().unwrap();
        let inner = root.path().join("inner");
        std::fs::create_dir(&inner).unwrap();
        std::fs::write(inner.join("a.ray"), "").unwrap();
        std::fs::write(root.path().join("outside.ray"), "").unwrap();
        let access = FileAccess::Within(inner.clone());
        assert!(access.allows(&inner.join("a.ray")));
        assert!(!access.allows(&inner.join("../outside.ray")));
        assert!(!access.allows(&root.path().join("outside.ray")));
        assert!(!access.allows(&inner.join("missing.ray")));
        assert!(FileAccess::Any.allows(&root.path().join("outside.ray")));
    }
}
