//! `glint.Scene`: a scene read by `glint.load`, kept in Rust, rendered
//! with `glint.render(scene)` as often as wanted without reading it again.

use pyo3::prelude::*;

#[pyclass(name = "Scene", module = "glint", frozen)]
pub struct PyScene {
    pub scene: glint::Scene,
    warnings: Vec<String>,
}

impl PyScene {
    pub fn new(scene: glint::Scene, warnings: Vec<String>) -> PyScene {
        PyScene { scene, warnings }
    }
}

#[pymethods]
impl PyScene {
    /// What `glint info` prints about the scene.
    fn info(&self) -> String {
        glint::scene::describe(&self.scene)
    }

    #[getter]
    fn name(&self) -> String {
        self.scene.name.clone()
    }

    /// The scene's own image size, (width, height).
    #[getter]
    fn resolution(&self) -> (u32, u32) {
        (self.scene.camera.width, self.scene.camera.height)
    }

    /// The reader's warnings (`FILE:LINE:COLUMN: warning: ...`).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    fn __repr__(&self) -> String {
        let p = self.scene.primitive_counts();
        format!(
            "<glint.Scene {:?}: {} primitives>",
            self.scene.name, p.total
        )
    }
}

/// Hands the reader's warnings to Python's `warnings.warn`.
pub fn warn_all(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    if warnings.is_empty() {
        return Ok(());
    }
    let module = py.import("warnings")?;
    for w in warnings {
        module.call_method1("warn", (w.as_str(),))?;
    }
    Ok(())
}
