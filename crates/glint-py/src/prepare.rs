//! `glint.render` and `glint.prepare`: a scene read (or taken from a
//! `Scene`), compiled and its accelerator built — a `glint.Prepared` —
//! then traced. `render` does both at once; `prepare` keeps the prepared
//! scene, so that many renders of it (the tiles of a frame on a Dask
//! worker, windows of a big image) pay for reading and building once.
//!
//! Both go through the same `PreparedScene::render` as the command line,
//! with the same defaults, so an image from Python is the CLI's image. The
//! GIL is released while reading, building and tracing.

use std::time::Instant;

use glint::render::stereo::{eye_camera, Eye};
use glint::render::RenderSettings;
use glint::Window;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::errors::to_py;
use crate::options::{
    bounded, compile_options, contrast_of, filter_of, grid_resolution, length, load_options, named,
    TraceOptions,
};
use crate::progress::PyProgress;
use crate::scene::PyScene;
use crate::{image_array, read};

/// The default scene of `glint render`: glint's showcase.
const DEFAULT_SCENE: &str = glint::formats::showcase::NAME;

/// A scene ready to trace with fixed options: `render` it as often as
/// wanted, whole or a window at a time, from any thread.
#[pyclass(name = "Prepared", module = "glint", frozen)]
pub struct PyPrepared {
    prepared: glint::PreparedScene,
    settings: RenderSettings,
    parse_seconds: f64,
}

/// The tracing options of the keywords `render` and `prepare` share.
#[allow(clippy::too_many_arguments)]
fn trace_options(
    spd: bool,
    threads: Option<u32>,
    width: Option<u32>,
    height: Option<u32>,
    samples: Option<u32>,
    max_depth: Option<u32>,
    seed: u64,
    accel: &str,
    shadow_cache: &str,
    grid_res: Option<&Bound<'_, PyAny>>,
    grid_density: Option<f32>,
    two_sided: bool,
    polygons: &str,
    triangle_test: &str,
    mode: &str,
) -> PyResult<TraceOptions> {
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
            mode: named("mode", mode)?,
            ..Default::default()
        },
        accel: named("accel", accel)?,
        accel_options: glint::accel::AccelOptions {
            grid_resolution: grid_resolution(grid_res)?,
            grid_density,
        },
        compile: compile_options(polygons, triangle_test)?,
    };
    trace.check()?;
    Ok(trace)
}

/// Where the scene is seen from and when: `frame`, `camera` (the CLI's
/// `--camera EYE:LOOK[:UP[:FOV]]`), `eye` ("left" or "right", one eye of a
/// stereo pair `eye_separation` apart, else the scene's eyesep).
/// `aperture` and `focal_distance` give the camera a lens (the CLI's
/// `--aperture` and `--focal-distance`).
pub struct View {
    pub frame: Option<u32>,
    pub camera: Option<String>,
    pub eye: Option<String>,
    pub eye_separation: Option<f32>,
    pub aperture: Option<f32>,
    pub focal_distance: Option<f32>,
}

impl View {
    fn apply(&self, scene: &mut glint::Scene) -> PyResult<()> {
        if let Some(text) = &self.camera {
            let camera = glint::scene::CameraOverride::parse(text)
                .map_err(|e| PyValueError::new_err(format!("camera: {e}")))?;
            camera.apply(&mut scene.camera);
        }
        if let Some(a) = self.aperture {
            scene.camera.aperture = a;
        }
        if let Some(f) = self.focal_distance {
            scene.camera.focal_distance = Some(f);
        }
        let eye = match self.eye.as_deref() {
            None => {
                if self.eye_separation.is_some() {
                    return Err(PyValueError::new_err("eye_separation: applies with eye="));
                }
                return Ok(());
            }
            Some("left") => Eye::Left,
            Some("right") => Eye::Right,
            Some(other) => {
                return Err(PyValueError::new_err(format!(
                    "eye: {other:?} is not 'left' or 'right'"
                )))
            }
        };
        let separation = match self.eye_separation.or(scene.camera.eye_separation) {
            Some(d) if d.is_finite() && d > 0.0 => d,
            Some(d) => {
                return Err(PyValueError::new_err(format!(
                    "eye_separation: {d} is not a positive distance"
                )))
            }
            None => {
                return Err(PyValueError::new_err(
                    "eye: needs an eye separation, the scene's eyesep or eye_separation=",
                ))
            }
        };
        scene.camera = eye_camera(&scene.camera, eye, separation);
        Ok(())
    }
}

/// Reads (or takes) the scene and prepares it.
fn prepare_scene(
    py: Python<'_>,
    scene: Option<&Bound<'_, PyAny>>,
    trace: &TraceOptions,
    reading: &glint::formats::load::LoadOptions,
    view: &View,
) -> PyResult<PyPrepared> {
    let frame = view.frame;
    let (scene, parse_seconds) = match scene {
        None => read(py, DEFAULT_SCENE, reading)?,
        Some(s) => {
            if let Ok(held) = s.cast::<PyScene>() {
                (held.borrow().to_scene(), 0.0)
            } else if let Ok(name) = s.extract::<std::path::PathBuf>() {
                read(py, &name.to_string_lossy(), reading)?
            } else {
                return Err(PyTypeError::new_err(
                    "scene: expected a path, 'spd:NAME[:SIZE]' or a glint.Scene",
                ));
            }
        }
    };
    // Frame 0 unless asked: the scene with its transforms at that time.
    if let Some(f) = frame.filter(|&f| f >= scene.frame_count()) {
        return Err(PyValueError::new_err(format!(
            "frame: {f} is past the frames of {} (0..{})",
            scene.name,
            scene.frame_count() - 1
        )));
    }
    let scene = if scene.is_animated() || frame.is_some_and(|f| f > 0) {
        scene
            .at_frame(frame.unwrap_or(0))
            .map_err(|e| PyValueError::new_err(format!("frame: {}: {e}", scene.name)))?
    } else {
        scene
    };
    let mut scene = scene;
    view.apply(&mut scene)?;
    let settings = trace.settings(&scene);
    // Only the wireframe draws the tree: the others release it.
    let prepare = if settings.mode == glint::render::RenderMode::Wireframe {
        glint::PreparedScene::new_keeping_tree
    } else {
        glint::PreparedScene::new
    };
    let prepared = py
        .detach(|| prepare(scene, trace.accel, trace.compile, &trace.accel_options))
        .map_err(|e| to_py(py, e))?;
    Ok(PyPrepared {
        prepared,
        settings,
        parse_seconds,
    })
}

impl PyPrepared {
    /// Traces `window` (all of the image for `None`); the image, or with
    /// `stats` the image and the statistics as a dict.
    fn trace<'py>(
        &self,
        py: Python<'py>,
        window: Option<Window>,
        progress: Option<Py<PyAny>>,
        stats: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        check_progress(py, &progress)?;
        let watcher = PyProgress::new(progress);
        let begun = Instant::now();
        let out = py
            .detach(|| self.prepared.render(&self.settings, window, &watcher))
            .map_err(|e| to_py(py, e))?;
        let trace_seconds = begun.elapsed().as_secs_f64();
        if let Some(e) = watcher.take_failure() {
            return Err(e);
        }
        let image = image_array(py, &out.image)?;
        if !stats {
            return Ok(image.into_any());
        }
        let report = self.prepared.stats_report(
            &self.settings,
            &out.counters,
            glint::stats::Times {
                parse: self.parse_seconds,
                build: self.prepared.build_seconds,
                trace: trace_seconds,
                write: 0.0,
                total: self.parse_seconds + self.prepared.build_seconds + trace_seconds,
            },
        );
        let json = serde_json::to_string(&report)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        let dict = py.import("json")?.call_method1("loads", (json,))?;
        Ok((image, dict).into_pyobject(py)?.into_any())
    }
}

fn check_progress(py: Python<'_>, progress: &Option<Py<PyAny>>) -> PyResult<()> {
    match progress {
        Some(p) if !p.bind(py).is_callable() => Err(PyTypeError::new_err(
            "progress: expected a callable taking (tiles_done, tiles_total)",
        )),
        _ => Ok(()),
    }
}

fn window_of(window: Option<(u32, u32, u32, u32)>) -> Option<Window> {
    window.map(|(x0, y0, x1, y1)| Window { x0, y0, x1, y1 })
}

#[pymethods]
impl PyPrepared {
    /// Traces the prepared scene, or the window `(x0, y0, x1, y1)` of its
    /// image: the same pixels as `glint.render` with the same options.
    #[pyo3(signature = (*, window = None, progress = None, stats = false))]
    fn render<'py>(
        &self,
        py: Python<'py>,
        window: Option<(u32, u32, u32, u32)>,
        progress: Option<Py<PyAny>>,
        stats: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.trace(py, window_of(window), progress, stats)
    }

    /// The image size a render gives, (width, height).
    #[getter]
    fn resolution(&self) -> (u32, u32) {
        (self.settings.width, self.settings.height)
    }

    fn __repr__(&self) -> String {
        format!(
            "<glint.Prepared {:?}: {} x {}>",
            self.prepared.scene.name, self.settings.width, self.settings.height
        )
    }
}

/// Renders a scene (a path, `spd:NAME[:SIZE]`, or a `Scene`) into a
/// float32 array of height × width × 3, linear and unclamped.
#[pyfunction]
#[pyo3(signature = (
    scene = None, *, spd = false, threads = None, width = None, height = None,
    samples = None, max_depth = None, seed = 0, accel = "bvh", shadow_cache = "off",
    grid_res = None, grid_density = None, two_sided = false, polygons = "triangulate",
    triangle_test = "badouel", mode = "full", window = None, progress = None, stats = false,
    defines = None, include = None, strict = false, lenient = false, frame = None,
    camera = None, eye = None, eye_separation = None, contrast = None, filter = None,
    jitter = None, aperture = None, focal_distance = None, rayshade_sampling = false
))]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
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
    mode: &str,
    window: Option<(u32, u32, u32, u32)>,
    progress: Option<Py<PyAny>>,
    stats: bool,
    defines: Option<&Bound<'py, PyAny>>,
    include: Option<Vec<std::path::PathBuf>>,
    strict: bool,
    lenient: bool,
    frame: Option<u32>,
    camera: Option<String>,
    eye: Option<String>,
    eye_separation: Option<f32>,
    contrast: Option<&Bound<'py, PyAny>>,
    filter: Option<&Bound<'py, PyAny>>,
    jitter: Option<bool>,
    aperture: Option<f32>,
    focal_distance: Option<f32>,
    rayshade_sampling: bool,
) -> PyResult<Bound<'py, PyAny>> {
    check_progress(py, &progress)?;
    // One way in: render is prepare, then one trace.
    let prepared = prepare(
        py,
        scene,
        spd,
        threads,
        width,
        height,
        samples,
        max_depth,
        seed,
        accel,
        shadow_cache,
        grid_res,
        grid_density,
        two_sided,
        polygons,
        triangle_test,
        mode,
        defines,
        include,
        strict,
        lenient,
        frame,
        camera,
        eye,
        eye_separation,
        contrast,
        filter,
        jitter,
        aperture,
        focal_distance,
        rayshade_sampling,
    )?;
    prepared.trace(py, window_of(window), progress, stats)
}

/// Reads and prepares a scene with the options of `render` (but the
/// window, progress and stats, which are `Prepared.render`'s).
#[pyfunction]
#[pyo3(signature = (
    scene = None, *, spd = false, threads = None, width = None, height = None,
    samples = None, max_depth = None, seed = 0, accel = "bvh", shadow_cache = "off",
    grid_res = None, grid_density = None, two_sided = false, polygons = "triangulate",
    triangle_test = "badouel", mode = "full", defines = None, include = None, strict = false, lenient = false,
    frame = None, camera = None, eye = None, eye_separation = None, contrast = None,
    filter = None, jitter = None, aperture = None, focal_distance = None,
    rayshade_sampling = false
))]
#[allow(clippy::too_many_arguments)]
pub fn prepare(
    py: Python<'_>,
    scene: Option<&Bound<'_, PyAny>>,
    spd: bool,
    threads: Option<u32>,
    width: Option<u32>,
    height: Option<u32>,
    samples: Option<u32>,
    max_depth: Option<u32>,
    seed: u64,
    accel: &str,
    shadow_cache: &str,
    grid_res: Option<&Bound<'_, PyAny>>,
    grid_density: Option<f32>,
    two_sided: bool,
    polygons: &str,
    triangle_test: &str,
    mode: &str,
    defines: Option<&Bound<'_, PyAny>>,
    include: Option<Vec<std::path::PathBuf>>,
    strict: bool,
    lenient: bool,
    frame: Option<u32>,
    camera: Option<String>,
    eye: Option<String>,
    eye_separation: Option<f32>,
    contrast: Option<&Bound<'_, PyAny>>,
    filter: Option<&Bound<'_, PyAny>>,
    jitter: Option<bool>,
    aperture: Option<f32>,
    focal_distance: Option<f32>,
    rayshade_sampling: bool,
) -> PyResult<PyPrepared> {
    let mut trace = trace_options(
        spd,
        threads,
        width,
        height,
        samples,
        max_depth,
        seed,
        accel,
        shadow_cache,
        grid_res,
        grid_density,
        two_sided,
        polygons,
        triangle_test,
        mode,
    )?;
    trace.overrides.contrast = contrast.map(contrast_of).transpose()?;
    trace.overrides.filter = filter.map(filter_of).transpose()?;
    trace.overrides.jitter = jitter;
    trace.overrides.rayshade_sampling = rayshade_sampling;
    let reading = load_options(defines, include, strict, lenient)?;
    let view = View {
        frame,
        camera,
        eye,
        eye_separation,
        aperture: length("aperture", aperture)?,
        focal_distance: length("focal_distance", focal_distance)?,
    };
    prepare_scene(py, scene, &trace, &reading, &view)
}
