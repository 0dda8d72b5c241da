//! Where a scene comes from: an NFF file, `-` for standard input, or
//! `spd:NAME` / `spd:NAME:SIZE` for a Standard Procedural Database generated
//! in memory. With no scene named, `spd:balls` (the sphereflake).

use std::io::Read;
use std::path::Path;
use std::time::Instant;

use glint::formats::nff::{self, NffOptions};
use glint::{Error, Scene};

/// What `render` and `info` use when no scene is named.
pub const DEFAULT_SCENE: &str = "spd:balls";

pub struct Loaded {
    pub scene: Scene,
    pub warnings: Vec<String>,
    /// Seconds spent reading and parsing, or generating.
    pub seconds: f64,
}

pub fn load(source: Option<&str>, options: &NffOptions) -> Result<Loaded, Error> {
    let start = Instant::now();
    let source = source.unwrap_or(DEFAULT_SCENE);
    let parsed = if let Some(spec) = source.strip_prefix("spd:") {
        nff::NffScene {
            scene: generate(spec)?,
            warnings: Vec::new(),
        }
    } else if source == "-" {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| Error::io("<stdin>", e))?;
        nff::parse(&text, "<stdin>", options)?
    } else {
        nff::read_path(Path::new(source), options)?
    };
    Ok(Loaded {
        scene: parsed.scene,
        warnings: parsed.warnings,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Parses `NAME[:SIZE]`, or for a seeded generator (jitter)
/// `NAME[:SIZE[:SCALE[:SEED]]]`, and finds the generator.
pub fn generator(
    spec: &str,
) -> Result<(&'static glint::spd::Generator, glint::spd::GenOptions), Error> {
    let mut parts = spec.split(':');
    let name = parts.next().unwrap_or_default();
    let generator = glint::spd::find(name).ok_or_else(|| {
        let names: Vec<_> = glint::spd::generators()
            .iter()
            .chain(glint::spd::extras())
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

fn generate(spec: &str) -> Result<Scene, Error> {
    let (generator, options) = generator(spec)?;
    generator.generate(&options)
}
