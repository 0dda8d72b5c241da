//! What the builder's methods return: handles to a node, a surface or an
//! object definition of one `glint.Scene`. A handle is only an index; the
//! scene checks that it is its own before using it.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A node of a scene under construction: a primitive, a CSG operation, a
/// list or grid, or an instance. It is in the world until it is used as
/// an operand, a member or a definition.
#[pyclass(name = "Node", module = "glint", frozen)]
pub struct PyNode {
    pub scene: u64,
    pub index: usize,
    pub kind: &'static str,
}

/// A surface of a scene (Rayshade's `surface NAME ...`).
#[pyclass(name = "Surface", module = "glint", frozen)]
pub struct PySurface {
    pub scene: u64,
    pub id: glint::scene::SurfaceId,
    #[pyo3(get)]
    pub name: String,
}

/// A named object definition (Rayshade's `name NAME ...`), placed with
/// `Scene.instance`.
#[pyclass(name = "Object", module = "glint", frozen)]
pub struct PyObjectDef {
    pub scene: u64,
    pub id: glint::scene::ObjectId,
    #[pyo3(get)]
    pub name: String,
}

#[pymethods]
impl PyNode {
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind
    }

    fn __repr__(&self) -> String {
        format!("<glint.Node {} #{}>", self.kind, self.index)
    }
}

#[pymethods]
impl PySurface {
    fn __repr__(&self) -> String {
        format!("<glint.Surface {:?}>", self.name)
    }
}

#[pymethods]
impl PyObjectDef {
    fn __repr__(&self) -> String {
        format!("<glint.Object {:?}>", self.name)
    }
}

/// The error for a handle from another scene.
pub fn foreign(what: &str) -> PyErr {
    PyValueError::new_err(format!("{what}: it belongs to another glint.Scene"))
}
