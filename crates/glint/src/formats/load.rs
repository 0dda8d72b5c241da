//! The one entry point for reading a scene: `load` picks the reader from
//! the name — `spd:NAME[:SIZE]` for a Standard Procedural Database
//! generated in memory, `glint:showcase` for glint's own built-in scene,
//! `-` for NFF on standard input, a file by its
//! extension (`.ray` Rayshade, `.off`, `.obj` and `.ply` meshes, anything
//! else NFF) — and times it. Front ends only call this.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::time::Instant;

use super::file_access::FileAccess;
use super::nff::{self, NffOptions};
use crate::error::Error;
use crate::scene::Scene;

/// How scenes are read.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    pub nff: NffOptions,
    /// Preprocessor macros (`-D NAME[=VALUE]`) and include directories
    /// (`-I DIR`) for Rayshade scenes.
    pub defines: Vec<(String, String)>,
    pub include_dirs: Vec<PathBuf>,
    /// Refuse glint's extensions to the formats.
    pub strict: bool,
    /// Which files a Rayshade scene may have the reader open (`#include`,
    /// heightfields, colour maps, images).
    pub file_access: FileAccess,
}

/// A `-D` argument, `NAME` or `NAME=VALUE`, as cpp reads it: a bare name
/// is defined as 1.
pub fn parse_define(arg: &str) -> (String, String) {
    match arg.split_once('=') {
        Some((name, value)) => (name.to_string(), value.to_string()),
        None => (arg.to_string(), "1".to_string()),
    }
}

pub struct Loaded {
    pub scene: Scene,
    /// `FILE:LINE:COLUMN: warning: ...` lines for what was skipped or
    /// ignored.
    pub warnings: Vec<String>,
    /// Seconds spent reading and parsing, or generating.
    pub seconds: f64,
}

/// Which reader a scene name selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneFormat {
    Spd,
    Showcase,
    Nff,
    Rayshade,
    Off,
    Obj,
    Ply,
}

impl SceneFormat {
    pub fn of(source: &str) -> SceneFormat {
        if source.starts_with("spd:") {
            return SceneFormat::Spd;
        }
        if source == super::showcase::NAME {
            return SceneFormat::Showcase;
        }
        let extension = Path::new(source)
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match extension.as_deref() {
            Some("ray") => SceneFormat::Rayshade,
            Some("off") => SceneFormat::Off,
            Some("obj") => SceneFormat::Obj,
            Some("ply") => SceneFormat::Ply,
            _ => SceneFormat::Nff,
        }
    }
}

/// Reads (or generates) the scene `source` names.
pub fn load(source: &str, options: &LoadOptions) -> crate::Result<Loaded> {
    let start = Instant::now();
    let (scene, warnings) = match SceneFormat::of(source) {
        SceneFormat::Spd => (generate(&source["spd:".len()..])?, Vec::new()),
        SceneFormat::Showcase => {
            let read = super::showcase::read(options)?;
            (read.scene, read.warnings)
        }
        SceneFormat::Rayshade => {
            let read = super::rayshade::read_path(Path::new(source), options)?;
            (read.scene, read.warnings)
        }
        SceneFormat::Off => {
            let read = super::off::read_path(Path::new(source))?;
            (read.scene, read.warnings)
        }
        SceneFormat::Obj => {
            let read = super::obj::read_path(Path::new(source))?;
            (read.scene, read.warnings)
        }
        SceneFormat::Ply => {
            let read = super::ply::read_path(Path::new(source))?;
            (read.scene, read.warnings)
        }
        SceneFormat::Nff if source == "-" => {
            let mut text = String::new();
            std::io::stdin()
                .read_to_string(&mut text)
                .map_err(|e| Error::io("<stdin>", e))?;
            let read = nff::parse(&text, "<stdin>", &options.nff)?;
            (read.scene, read.warnings)
        }
        SceneFormat::Nff => {
            let read = nff::read_path(Path::new(source), &options.nff)?;
            (read.scene, read.warnings)
        }
    };
    Ok(Loaded {
        scene,
        warnings,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Parses `NAME[:SIZE]`, or for a seeded generator (jitter)
/// `NAME[:SIZE[:SCALE[:SEED]]]`, and finds the generator.
pub fn generator(
    spec: &str,
) -> crate::Result<(&'static crate::spd::Generator, crate::spd::GenOptions)> {
    let mut parts = spec.split(':');
    let name = parts.next().unwrap_or_default();
    let generator = crate::spd::find(name).ok_or_else(|| {
        let names: Vec<_> = crate::spd::generators()
            .iter()
            .chain(crate::spd::extras())
            .map(|g| g.name)
            .collect();
        Error::Invalid(format!(
            "unknown SPD database '{name}' (expected one of: {})",
            names.join(", ")
        ))
    })?;
    let mut options = generator.default_options();
    let number = |what: &str, text: &str| {
        Error::Invalid(format!("spd:{name}: {what} '{text}' is not a number"))
    };
    if let Some(size) = parts.next() {
        options.size = size.parse().map_err(|_| number("size", size))?;
    }
    let extra: Vec<&str> = parts.collect();
    if !extra.is_empty() && !generator.seeded {
        return Err(Error::Invalid(format!(
            "spd:{name} takes only a size (spd:{name}:SIZE), not '{}'",
            extra.join(":")
        )));
    }
    match extra.as_slice() {
        [] => {}
        [scale] | [scale, _] => {
            options.scale = scale.parse().map_err(|_| number("scale", scale))?;
            if let [_, seed] = extra.as_slice() {
                options.seed = seed.parse().map_err(|_| number("seed", seed))?;
            }
        }
        _ => {
            return Err(Error::Invalid(format!(
                "spd:{name}: expected NAME:SIZE:SCALE:SEED at most"
            )))
        }
    }
    Ok((generator, options))
}

fn generate(spec: &str) -> crate::Result<Scene> {
    let (generator, options) = generator(spec)?;
    generator.generate(&options)
}
