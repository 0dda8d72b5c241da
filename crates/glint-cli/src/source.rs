//! Where a scene comes from: a path, `-` for standard input, or the built-in
//! scene when none is named.

use std::io::Read;
use std::path::Path;
use std::time::Instant;

use glint::formats::nff::{self, NffOptions};
use glint::{Error, Scene};

/// The built-in scene, `scenes/glint.nff`, embedded in the binary.
pub const BUILTIN_NAME: &str = "glint.nff (built-in)";
const BUILTIN: &str = include_str!("../../../scenes/glint.nff");

pub struct Loaded {
    pub scene: Scene,
    pub warnings: Vec<String>,
    /// Seconds spent reading and parsing.
    pub seconds: f64,
}

pub fn load(source: Option<&str>, options: &NffOptions) -> Result<Loaded, Error> {
    let start = Instant::now();
    let parsed = match source {
        None => nff::parse(BUILTIN, BUILTIN_NAME, options)?,
        Some("-") => {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| Error::io("<stdin>", e))?;
            nff::parse(&text, "<stdin>", options)?
        }
        Some(path) => nff::read_path(Path::new(path), options)?,
    };
    Ok(Loaded {
        scene: parsed.scene,
        warnings: parsed.warnings,
        seconds: start.elapsed().as_secs_f64(),
    })
}
