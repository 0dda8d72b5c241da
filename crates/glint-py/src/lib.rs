//! `glint._native`: the library behind the `glint` Python package. The
//! package (`python/glint/`) documents and re-exports what is here.
//!
//! Rendering goes through the same `PreparedScene::render` as the command
//! line, with the same defaults, so an image from Python is the CLI's
//! image: `to_uint8` of it is byte for byte the PNG's pixels. The GIL is
//! released while the render runs.

mod build_shapes;
mod build_tree;
mod build_world;
mod errors;
mod handles;
mod images;
mod options;
mod persist;
mod prepare;
mod progress;
mod scene;
mod values;

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use errors::{to_py, SceneError};
use options::load_options;
use scene::PyScene;

/// Reads a scene by name, with the GIL released; its warnings go to
/// Python's `warnings` module.
pub fn read(
    py: Python<'_>,
    name: &str,
    options: &glint::formats::load::LoadOptions,
) -> PyResult<(glint::Scene, f64)> {
    let loaded = py
        .detach(|| glint::formats::load::load(name, options))
        .map_err(|e| to_py(py, e))?;
    scene::warn_all(py, &loaded.warnings)?;
    Ok((loaded.scene, loaded.seconds))
}

/// The image as a float32 array, height × width × 3.
pub fn image_array<'py>(py: Python<'py>, image: &glint::Image) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f32> = image.pixels.iter().flat_map(|p| p.to_array()).collect();
    let array = PyArray1::from_vec(py, flat);
    Ok(array
        .reshape([image.height as usize, image.width as usize, 3])?
        .into_any())
}

/// The 8-bit encoding of the command line's PNG and PPM files: each value
/// clamped to [0, 1] and rounded from 255·v, no gamma curve.
#[pyfunction]
fn to_uint8<'py>(
    py: Python<'py>,
    image: PyReadonlyArrayDyn<'py, f32>,
) -> PyResult<Bound<'py, PyAny>> {
    let shape = image.shape().to_vec();
    let values: Vec<u8> = image
        .as_array()
        .iter()
        .map(|&v| glint::render::quantize(v))
        .collect();
    Ok(PyArray1::from_vec(py, values).reshape(shape)?.into_any())
}

/// Reads a scene: a path (NFF, `.ray`) or `spd:NAME[:SIZE]`.
#[pyfunction]
#[pyo3(signature = (path, *, defines = None, include = None, strict = false, lenient = false))]
fn load(
    py: Python<'_>,
    path: std::path::PathBuf,
    defines: Option<&Bound<'_, PyAny>>,
    include: Option<Vec<std::path::PathBuf>>,
    strict: bool,
    lenient: bool,
) -> PyResult<PyScene> {
    let options = load_options(defines, include, strict, lenient)?;
    let name = path.to_string_lossy().into_owned();
    let loaded = py
        .detach(|| glint::formats::load::load(&name, &options))
        .map_err(|e| to_py(py, e))?;
    scene::warn_all(py, &loaded.warnings)?;
    Ok(PyScene::loaded(loaded.scene, loaded.warnings))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(prepare::render, m)?)?;
    m.add_function(wrap_pyfunction!(prepare::prepare, m)?)?;
    m.add_class::<prepare::PyPrepared>()?;
    m.add_function(wrap_pyfunction!(to_uint8, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(persist::_scene_from_text, m)?)?;
    m.add_function(wrap_pyfunction!(images::write_image, m)?)?;
    m.add_function(wrap_pyfunction!(images::read_image, m)?)?;
    m.add_class::<PyScene>()?;
    m.add_class::<handles::PyNode>()?;
    m.add_class::<handles::PySurface>()?;
    m.add_class::<handles::PyObjectDef>()?;
    m.add("SceneError", m.py().get_type::<SceneError>())?;
    Ok(())
}
