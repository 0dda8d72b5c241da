//! `glint.Scene`: a scene tree kept in Rust, read by `glint.load` or built
//! from Python (`build_world.rs`, `build_shapes.rs`, `build_tree.rs`),
//! rendered with `glint.render(scene)` as often as wanted.
//!
//! Built nodes are kept in the order they were made, each marked whether
//! it is still in the world: using a node as an operand, a member or a
//! definition takes it out, as writing it inside a block does in a
//! Rayshade file. The `glint::Scene` is assembled when it is needed, the
//! way the Rayshade reader assembles it at the end of a file (lights in
//! reverse order, the default light when there is none), so that a scene
//! built here equals the one read from its file form.

use std::sync::atomic::{AtomicU64, Ordering};

use glint::formats::rayshade::MAX_NESTING;
use glint::scene::{Camera, Light, Node, ObjectId, ShadingRules, SurfaceId};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::handles::{foreign, PyNode, PyObjectDef, PySurface};

/// Tells scenes apart, so that a handle cannot be used in another scene.
static NEXT_SERIAL: AtomicU64 = AtomicU64::new(1);

#[pyclass(name = "Scene", module = "glint")]
pub struct PyScene {
    pub serial: u64,
    /// Everything but the world and the lights added from Python.
    pub base: glint::Scene,
    /// Every node made (a loaded scene's world first), and whether it is
    /// still at the top level.
    nodes: Vec<Node>,
    in_world: Vec<bool>,
    /// How deeply each node nests (a primitive is 1), and each definition:
    /// kept within the reader's limit, so no tree is too deep to trace.
    depths: Vec<u32>,
    pub object_depths: Vec<u32>,
    /// Lights added from Python, in the order given.
    pub lights: Vec<Light>,
    warnings: Vec<String>,
}

impl PyScene {
    fn with_base(mut base: glint::Scene, warnings: Vec<String>) -> PyScene {
        let nodes = std::mem::take(&mut base.world);
        let mut object_depths = Vec::with_capacity(base.objects.len());
        for def in &base.objects {
            let d = depth(&def.root, &object_depths);
            object_depths.push(d);
        }
        PyScene {
            serial: NEXT_SERIAL.fetch_add(1, Ordering::Relaxed),
            in_world: vec![true; nodes.len()],
            depths: nodes.iter().map(|n| depth(n, &object_depths)).collect(),
            object_depths,
            nodes,
            base,
            lights: Vec::new(),
            warnings,
        }
    }

    /// A scene read from a file.
    pub fn loaded(scene: glint::Scene, warnings: Vec<String>) -> PyScene {
        PyScene::with_base(scene, warnings)
    }

    /// The scene to render: the world's nodes in order, the lights as a
    /// Rayshade file lists them (7.1: the last one first), Rayshade's
    /// default light if there is none at all (7.8).
    pub fn to_scene(&self) -> glint::Scene {
        let mut scene = self.base.clone();
        scene.world = self
            .nodes
            .iter()
            .zip(&self.in_world)
            .filter(|(_, &keep)| keep)
            .map(|(n, _)| n.clone())
            .collect();
        let mut lights: Vec<Light> = self.lights.iter().rev().copied().collect();
        lights.extend(scene.lights);
        if lights.is_empty() && scene.rules == ShadingRules::Rayshade {
            lights.push(Light::rayshade_default());
        }
        scene.lights = lights;
        scene
    }

    /// Adds a node nesting `depth` deep to the world; its handle.
    pub fn push(&mut self, node: Node, kind: &'static str, depth: u32) -> PyResult<PyNode> {
        self.building()?;
        if depth > MAX_NESTING {
            return Err(PyValueError::new_err(format!(
                "{kind}: objects nested more than {MAX_NESTING} deep"
            )));
        }
        self.nodes.push(node);
        self.in_world.push(true);
        self.depths.push(depth);
        Ok(PyNode {
            scene: self.serial,
            index: self.nodes.len() - 1,
            kind,
        })
    }

    /// The node behind a handle and its depth, taken out of the world (it
    /// becomes part of something else). A node used twice is copied.
    pub fn take(&mut self, what: &str, node: &PyNode) -> PyResult<(Node, u32)> {
        if node.scene != self.serial {
            return Err(foreign(what));
        }
        self.in_world[node.index] = false;
        Ok((self.nodes[node.index].clone(), self.depths[node.index]))
    }

    /// Building is for Rayshade-rules scenes: a scene read from NFF keeps
    /// NFF's materials and shading, which the builder does not speak.
    pub fn building(&self) -> PyResult<()> {
        if self.base.rules != ShadingRules::Rayshade {
            return Err(PyValueError::new_err(format!(
                "{}: a scene read from NFF cannot be built on; start from glint.Scene() or a .ray file",
                self.base.name
            )));
        }
        Ok(())
    }

    /// The id behind a surface handle; `None` for no surface of its own.
    pub fn surface_id(&self, what: &str, s: Option<&PySurface>) -> PyResult<Option<SurfaceId>> {
        match s {
            None => Ok(None),
            Some(s) if s.scene != self.serial => Err(foreign(what)),
            Some(s) => Ok(Some(s.id)),
        }
    }

    pub fn object_id(&self, what: &str, o: &PyObjectDef) -> PyResult<ObjectId> {
        if o.scene != self.serial {
            return Err(foreign(what));
        }
        Ok(o.id)
    }
}

#[pymethods]
impl PyScene {
    /// An empty scene to build, with Rayshade's defaults: its camera
    /// (eye at (0, -10, 0) looking at the origin, z up, 45 degrees,
    /// 512 × 512), a black background, white ambient light.
    #[new]
    #[pyo3(signature = (name = "python"))]
    fn new(name: &str) -> PyScene {
        let base = glint::Scene {
            name: name.to_string(),
            camera: Camera::rayshade_default(),
            rules: ShadingRules::Rayshade,
            ..glint::Scene::default()
        };
        PyScene::with_base(base, Vec::new())
    }

    /// What `glint info` prints about the scene.
    fn info(&self) -> String {
        glint::scene::describe(&self.to_scene())
    }

    #[getter]
    fn name(&self) -> String {
        self.base.name.clone()
    }

    /// The scene's own image size, (width, height).
    #[getter]
    fn resolution(&self) -> (u32, u32) {
        (self.base.camera.width, self.base.camera.height)
    }

    /// The rectangle ``(x0, y0, x1, y1)`` of a ``width × height`` image
    /// (default: the scene's own size) that a render of the scene gives:
    /// the part its file's ``window`` and ``crop`` select, else all of it.
    #[pyo3(signature = (width = None, height = None))]
    fn region(
        &self,
        py: Python<'_>,
        width: Option<u32>,
        height: Option<u32>,
    ) -> PyResult<(u32, u32, u32, u32)> {
        let width = width.unwrap_or(self.base.camera.width);
        let height = height.unwrap_or(self.base.camera.height);
        let w = glint::Window::of_scene(&self.base.options, width, height)
            .map_err(|e| crate::errors::to_py(py, e))?
            .unwrap_or(glint::Window::full(width, height));
        Ok((w.x0, w.y0, w.x1, w.y1))
    }

    /// How many frames the scene asks for (Rayshade's `frames`, 1 for a
    /// still scene); `glint.render(scene, frame=N)` renders frame N.
    #[getter]
    fn frames(&self) -> u32 {
        self.base.frame_count()
    }

    /// The reader's warnings (`FILE:LINE:COLUMN: warning: ...`).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// Whether two scenes hold the same tree, camera, lights, surfaces
    /// and options (their names and their definitions' names aside, which
    /// only reports show): a scene built here equals the scene read from
    /// its Rayshade file, and a saved scene the scene it reads back as.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        let Ok(other) = other.cast::<PyScene>() else {
            return false;
        };
        unnamed(self.to_scene()) == unnamed(other.borrow().to_scene())
    }

    /// The whole tree as Rust's debug text (for finding where two scenes
    /// differ; the format is not stable).
    fn _tree(&self) -> String {
        let mut s = self.to_scene();
        s.name.clear();
        format!("{s:#?}")
    }

    fn __repr__(&self) -> String {
        let p = self.to_scene().primitive_counts();
        format!("<glint.Scene {:?}: {} primitives>", self.base.name, p.total)
    }
}

/// `scene` without its name and its definitions' names.
fn unnamed(mut scene: glint::Scene) -> glint::Scene {
    scene.name.clear();
    for o in &mut scene.objects {
        o.name = None;
    }
    scene
}

/// How deeply `node` nests, with the definitions' depths known.
fn depth(node: &Node, object_depths: &[u32]) -> u32 {
    match node {
        Node::Primitive(_) => 1,
        Node::Aggregate(a) => {
            1 + a
                .children
                .iter()
                .map(|c| depth(c, object_depths))
                .max()
                .unwrap_or(0)
        }
        Node::Csg(c) => {
            1 + c
                .operands
                .iter()
                .map(|o| depth(o, object_depths))
                .max()
                .unwrap_or(0)
        }
        Node::Instance(i) => 1 + object_depths.get(i.object.0 as usize).copied().unwrap_or(0),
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
