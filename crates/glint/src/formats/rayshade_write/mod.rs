//! Rayshade writer: prints a Rayshade-rules `Scene` as Rayshade 4 text
//! (spec/rayshade.md, with glint's extensions where the scene uses them:
//! `hyperboloid`, `capped`, quoted file names) that `formats::rayshade`
//! reads back into an equal scene — every number exact, surfaces and
//! definitions under the same ids, lights in the same order.
//!
//! What no statement gives back is refused with an error naming the part
//! and the reason, never written differently: an NFF-rules scene (use
//! `formats::nff_write`), animated transforms, polyhedra, patches of more
//! than three vertices, inside-only spheres and cones, cones wider at the
//! base, trees whose surfaces no order of `applysurf` binds, and values the
//! reader would refuse or change. Heightfields keep their samples, not
//! their file: `write_rayshade_file` writes each to a file beside the scene,
//! and the in-memory writers refuse them.
//!
//! Layout: the view, options, lights, atmosphere, one `surface sK` per
//! surface, then the definitions (`name …`) and world nodes.

mod lights;
mod names;
mod nodes;
mod numbers;
mod shapes;
mod surfaces;
mod textures;
mod view;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_refusals;

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::formats::atomic::write_atomically;
use crate::formats::heightfield::{write_heightfield, HeightSamples};
use crate::scene::{Scene, ShadingRules};
use crate::shapes::Heightfield;
use crate::{Error, Result};
pub use names::object_names;
use nodes::{refuse, TreeWriter};

/// The Rayshade text of `scene`, each heightfield's samples handed to
/// `heightfields`, which gives the file name to refer to it by.
fn text_with(scene: &Scene, heightfields: &mut shapes::HeightfieldSink) -> Result<String> {
    match scene.rules {
        ShadingRules::Rayshade => {}
        ShadingRules::Nff => {
            return Err(refuse(
                "the scene",
                "it follows NFF's shading rules, which Rayshade cannot express: write it with formats::nff_write",
            ))
        }
    }
    if !scene.materials.is_empty() {
        return Err(refuse(
            "the scene",
            "it has NFF materials, which a Rayshade scene does not read",
        ));
    }
    let mut out = String::from("/* Rayshade scene written by glint */\n");
    let mut lines = |place: &str, r: std::result::Result<Vec<String>, String>| -> Result<()> {
        for l in r.map_err(|m| refuse(place, m))? {
            out.push_str(&l);
            out.push('\n');
        }
        Ok(())
    };
    lines(
        "the camera",
        view::camera_lines(&scene.camera, scene.options.window),
    )?;
    lines("the options", view::option_lines(scene))?;
    lines("the lights", lights::light_lines(&scene.lights))?;
    let atmosphere = view::atmosphere_line(&scene.atmosphere).map(|a| a.into_iter().collect());
    lines("the atmosphere", atmosphere)?;
    for (k, s) in scene.surfaces.iter().enumerate() {
        let line = surfaces::surface_statement(k, s).map(|l| vec![l]);
        lines(&format!("surface {k}"), line)?;
    }
    let names = object_names(scene);
    let mut tree = TreeWriter::new(scene, &names, heightfields);
    tree.top_level()?;
    out.push_str(&tree.out);
    Ok(out)
}

/// The Rayshade text of `scene`. A scene with heightfields is refused
/// (their samples need files of their own: see `write_rayshade_file`).
pub fn to_rayshade_string(scene: &Scene) -> Result<String> {
    text_with(scene, &mut |_: &Heightfield| {
        Err(
            "a heightfield needs a file for its samples: write the scene with write_rayshade_file"
                .into(),
        )
    })
}

/// Writes `scene` as Rayshade text to `out`; nothing is written when the
/// scene is refused.
pub fn write_rayshade(scene: &Scene, out: &mut dyn Write) -> Result<()> {
    let text = to_rayshade_string(scene)?;
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| Error::Invalid(format!("cannot write the Rayshade text: {e}")))
}

/// Writes `scene` to the file `path` atomically, with each heightfield's
/// samples in a file beside it (`STEM-K.hf`, little-endian, spec 15), named
/// relative to the scene's directory (the reader looks in the working
/// directory first, then beside the scene). When anything is refused or
/// fails, no file is left.
pub fn write_rayshade_file(scene: &Scene, path: &Path) -> Result<()> {
    let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    let mut samples: Vec<(String, HeightSamples)> = Vec::new();
    let text = text_with(scene, &mut |h: &Heightfield| {
        let name = format!("{stem}-{}.hf", samples.len());
        let written = names::file_name(Path::new(&name))?;
        samples.push((name, h.samples()));
        Ok(written)
    })?;
    let mut done: Vec<PathBuf> = Vec::new();
    let result = (|| {
        for (name, s) in &samples {
            let file = dir.join(name);
            write_atomically(&file, &write_heightfield(s, true))?;
            done.push(file);
        }
        write_atomically(path, text.as_bytes())
    })();
    if result.is_err() {
        for f in &done {
            let _ = std::fs::remove_file(f);
        }
    }
    result
}
