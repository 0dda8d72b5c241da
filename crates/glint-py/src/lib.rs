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
mod progress;
mod scene;
mod values;

use std::time::Instant;

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use errors::{to_py, SceneError};
use options::{bounded, compile_options, grid_resolution, load_options, named, TraceOptions};
use progress::PyProgress;
use scene::PyScene;

/// The default scene of `glint render`: the sphereflake.
const DEFAULT_SCENE: &str = "spd:balls";

/// Renders a scene (a path, `spd:NAME[:SIZE]`, or a `Scene` from `load`)
/// into a float32 array of height × width × 3, linear and unclamped.
#[pyfunction]
#[pyo3(signature = (
    scene = None, *, spd = false, threads = None, width = None, height = None,
    samples = None, max_depth = None, seed = 0, accel = "bvh", shadow_cache = "off",
    grid_res = None, grid_density = None, two_sided = false, polygons = "triangulate",
    triangle_test = "badouel", window = None, progress = None, stats = false,
    defines = None, include = None, strict = false, lenient = false
))]
#[allow(clippy::too_many_arguments)]
fn render<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    spd: bool,
    threads: Option<u32>,
    width: Option<u32>,
    height: Option<u32>,
    samples: Option<u32>,
    max_depth: Option<u32>,
    seed: u64,
    accel: &str,
    shadow_cache: &str,
    grid_res: Option<&Bound<'py, PyAny>>,
    grid_density: Option<f32>,
    two_sided: bool,
    polygons: &str,
    triangle_test: &str,
    window: Option<(u32, u32, u32, u32)>,
    progress: Option<Py<PyAny>>,
    stats: bool,
    defines: Option<&Bound<'py, PyAny>>,
    include: Option<Vec<std::path::PathBuf>>,
    strict: bool,
    lenient: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let start = Instant::now();
    if let Some(p) = &progress {
        if !p.bind(py).is_callable() {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "progress: expected a callable taking (tiles_done, tiles_total)",
            ));
        }
    }
    let trace = TraceOptions {
        overrides: glint::render::SettingsOverrides {
            width: bounded("width", width, 1..=65536)?,
            height: bounded("height", height, 1..=65536)?,
            spd,
            max_depth: bounded("max_depth", max_depth, 1..=64)?,
            samples: bounded("samples", samples, 1..=4096)?,
            seed,
            two_sided,
            threads: bounded("threads", threads, 1..=1024)?,
            shadow_cache: named("shadow_cache", shadow_cache)?,
            // Python takes the modes later; the default renders as before.
            mode: glint::render::RenderMode::Full,
        },
        accel: named("accel", accel)?,
        accel_options: glint::accel::AccelOptions {
            grid_resolution: grid_resolution(grid_res)?,
            grid_density,
        },
        compile: compile_options(polygons, triangle_test)?,
        window: window.map(|(x0, y0, x1, y1)| [x0, y0, x1, y1]),
    };
    trace.check()?;
    let reading = load_options(defines, include, strict, lenient)?;
    // The scene: read here, or one `load` read.
    let (scene, parse_seconds) = match scene {
        None => read(py, DEFAULT_SCENE, &reading)?,
        Some(s) => {
            if let Ok(held) = s.cast::<PyScene>() {
                (held.borrow().to_scene(), 0.0)
            } else if let Ok(name) = s.extract::<std::path::PathBuf>() {
                read(py, &name.to_string_lossy(), &reading)?
            } else {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "scene: expected a path, 'spd:NAME[:SIZE]' or a glint.Scene",
                ));
            }
        }
    };
    let settings = trace.settings(&scene);
    let window = trace.window();
    let watcher = PyProgress::new(progress);
    let (prepared, out, trace_seconds) = py
        .detach(|| -> glint::Result<_> {
            let prepared =
                glint::PreparedScene::new(scene, trace.accel, trace.compile, &trace.accel_options)?;
            let begun = Instant::now();
            let out = prepared.render(&settings, window, &watcher)?;
            Ok((prepared, out, begun.elapsed().as_secs_f64()))
        })
        .map_err(|e| to_py(py, e))?;
    if let Some(e) = watcher.take_failure() {
        return Err(e);
    }
    let image = image_array(py, &out.image)?;
    if !stats {
        return Ok(image.into_any());
    }
    let report = prepared.stats_report(
        &settings,
        &out.counters,
        glint::stats::Times {
            parse: parse_seconds,
            build: prepared.build_seconds,
            trace: trace_seconds,
            write: 0.0,
            total: start.elapsed().as_secs_f64(),
        },
    );
    let json = serde_json::to_string(&report)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let dict = py.import("json")?.call_method1("loads", (json,))?;
    Ok((image, dict).into_pyobject(py)?.into_any())
}

/// Reads a scene by name, with the GIL released; its warnings go to
/// Python's `warnings` module.
fn read(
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
fn image_array<'py>(py: Python<'py>, image: &glint::Image) -> PyResult<Bound<'py, PyAny>> {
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
    m.add_function(wrap_pyfunction!(render, m)?)?;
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
