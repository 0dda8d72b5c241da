//! A scene as text and back: `Scene.save(path)` and `Scene.to_rayshade()`
//! write what glint reads back into an equal scene (the Rayshade writer
//! for Rayshade-rules scenes, the NFF writer for NFF ones), and pickling
//! goes through the same text, so a scene built in Python travels to Dask
//! workers as a few kilobytes and is read there into the same tree.

use std::path::{Path, PathBuf};

use glint::formats::load::LoadOptions;
use glint::formats::{nff, nff_write, rayshade, rayshade_write};
use glint::scene::ShadingRules;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::errors::to_py;
use crate::scene::PyScene;

/// Which language a pickled scene's text is in.
const RAYSHADE: &str = "rayshade";
const NFF: &str = "nff";

#[pymethods]
impl PyScene {
    /// Writes the scene to `path` as text glint reads back into an equal
    /// scene: Rayshade (`.ray`) for a scene built here or read from a
    /// `.ray` file, NFF (`.nff`) for one read from NFF or `spd:`. A
    /// heightfield's samples go to `STEM-K.hf` beside a `.ray` file. What
    /// the format cannot hold raises `ValueError` naming the part; nothing
    /// is written then.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let scene = self.to_scene();
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        let result = match (ext.as_deref(), scene.rules) {
            (Some("ray"), ShadingRules::Rayshade) => {
                py.detach(|| rayshade_write::write_rayshade_file(&scene, &path))
            }
            (Some("nff"), ShadingRules::Nff) => {
                let text = py.detach(|| nff_write::to_string(&scene));
                glint::formats::atomic::write_atomically(&path, text.as_bytes())
            }
            (Some("ray"), ShadingRules::Nff) => {
                return Err(wrong_format(&path, "an NFF scene", ".nff"))
            }
            (Some("nff"), ShadingRules::Rayshade) => {
                return Err(wrong_format(&path, "a Rayshade scene", ".ray"))
            }
            _ => {
                return Err(PyValueError::new_err(format!(
                    "path: {}: a scene is saved as .ray (Rayshade) or .nff (NFF)",
                    path.display()
                )))
            }
        };
        result.map_err(|e| to_py(py, e))
    }

    /// The scene as Rayshade text that reads back into an equal scene (a
    /// heightfield needs a file of its own: use `save`).
    fn to_rayshade(&self, py: Python<'_>) -> PyResult<String> {
        let scene = self.to_scene();
        py.detach(|| rayshade_write::to_rayshade_string(&scene))
            .map_err(|e| to_py(py, e))
    }

    /// Pickling: the scene's text and name, read back by `_scene_from_text`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let scene = self.to_scene();
        let (language, text) = match scene.rules {
            ShadingRules::Rayshade => (
                RAYSHADE,
                py.detach(|| rayshade_write::to_rayshade_string(&scene))
                    .map_err(|e| PyTypeError::new_err(format!("cannot pickle the scene: {e}")))?,
            ),
            ShadingRules::Nff => (NFF, py.detach(|| nff_write::to_string(&scene))),
        };
        let rebuild = py.import("glint._native")?.getattr("_scene_from_text")?;
        let args = (language, text, scene.name.clone()).into_pyobject(py)?;
        PyTuple::new(py, [rebuild, args.into_any()])
    }
}

fn wrong_format(path: &Path, what: &str, ext: &str) -> PyErr {
    PyValueError::new_err(format!(
        "path: {}: {what} is saved as {ext}",
        path.display()
    ))
}

/// A pickled scene read back: its text in `language`, named `name`.
#[pyfunction]
pub fn _scene_from_text(
    py: Python<'_>,
    language: &str,
    text: &str,
    name: &str,
) -> PyResult<PyScene> {
    let options = LoadOptions::default();
    let scene = match language {
        RAYSHADE => py
            .detach(|| rayshade::read_text(text, name, Path::new("."), &options))
            .map(|r| r.scene),
        NFF => py
            .detach(|| nff::parse(text, name, &options.nff))
            .map(|r| r.scene),
        other => {
            return Err(PyValueError::new_err(format!(
                "a pickled scene in {other:?}: expected {RAYSHADE:?} or {NFF:?}"
            )))
        }
    }
    .map_err(|e| to_py(py, e))?;
    Ok(PyScene::loaded(scene, Vec::new()))
}
