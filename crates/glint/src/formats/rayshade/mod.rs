//! The Rayshade 4 scene language (spec/rayshade.md): preprocessor, lexer,
//! expressions and parser, feeding a `SceneBuilder`.

use std::path::Path;

use super::load::LoadOptions;
use crate::scene::Scene;

pub struct RayshadeScene {
    pub scene: Scene,
    pub warnings: Vec<String>,
}

/// Reads the Rayshade scene at `path`.
pub fn read_path(path: &Path, _options: &LoadOptions) -> crate::Result<RayshadeScene> {
    Err(crate::Error::Invalid(format!(
        "{}: the Rayshade reader is being written",
        path.display()
    )))
}
