//! The tree from Python: CSG (`union`, `intersect`, `difference`),
//! aggregates (`list`, `grid`), named definitions (`define`) and their
//! instances with transforms. Operands and members leave the world, as
//! they do when written inside a Rayshade block; a definition is not in
//! the world at all (11.5).
//!
//! Transforms by keyword apply in a fixed order, `scale`, then each
//! `rotate`, then `translate`, so that each keyword means what it says
//! whatever order the call lists them in; `transform=[...]` gives any
//! order explicitly, as Rayshade applies its transformations in the order
//! written (12).

use glam::{DAffine3, DMat3, DVec3};
use glint::formats::rayshade::MAX_GRID_CELLS;
use glint::scene::transform::{self as xf, Transform};
use glint::scene::{Aggregate, AggregateKind, Csg, CsgOp, Instance, Node, ObjectDef};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::handles::{PyNode, PyObjectDef, PySurface};
use crate::scene::PyScene;
use crate::values::numbers;

type Any<'py> = Bound<'py, PyAny>;

fn bad(message: String) -> PyErr {
    PyValueError::new_err(message)
}

impl PyScene {
    /// Nodes given as `*args`, taken out of the world, with the deepest
    /// depth among them. `surface` goes to each that has none of its own,
    /// as `applysurf` at the start of a Rayshade block gives it to what
    /// follows (8.5).
    fn members(
        &mut self,
        what: &str,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<glint::scene::SurfaceId>,
    ) -> PyResult<(Vec<Node>, u32)> {
        let mut out = Vec::with_capacity(nodes.len());
        let mut deepest = 0;
        for (i, n) in nodes.iter().enumerate() {
            let handle = n.cast::<PyNode>().map_err(|_| {
                PyTypeError::new_err(format!("{what}: argument {} is not a glint.Node", i + 1))
            })?;
            let (mut node, depth) = self.take(what, handle.get())?;
            if node.surface().is_none() && surface.is_some() {
                node.set_surface(surface);
            }
            deepest = deepest.max(depth);
            out.push(node);
        }
        Ok((out, deepest))
    }

    /// A CSG operation on two or more operands, folded from the left
    /// (`difference(a, b, c)` is (a − b) − c); glint's CSG is binary, as
    /// Rayshade's is.
    fn csg(
        &mut self,
        op: CsgOp,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        let what = op.name();
        if nodes.len() < 2 {
            return Err(bad(format!(
                "{what}: needs at least two objects, got {}",
                nodes.len()
            )));
        }
        let surface = self.surface_id("surface", surface)?;
        let (operands, deepest) = self.members(what, nodes, surface)?;
        let mut operands = operands.into_iter();
        let (Some(mut acc), mut depth) = (operands.next(), deepest) else {
            unreachable!("two operands were checked");
        };
        for b in operands {
            acc = Node::Csg(Box::new(Csg {
                op,
                operands: [acc, b],
                surface: None,
            }));
            depth += 1;
        }
        self.push(acc, what, depth)
    }
}

#[pymethods]
impl PyScene {
    #[pyo3(signature = (*nodes, surface = None))]
    fn union(
        &mut self,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        self.csg(CsgOp::Union, nodes, surface)
    }

    #[pyo3(signature = (*nodes, surface = None))]
    fn intersect(
        &mut self,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        self.csg(CsgOp::Intersection, nodes, surface)
    }

    /// The first node less every other.
    #[pyo3(signature = (*nodes, surface = None))]
    fn difference(
        &mut self,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        self.csg(CsgOp::Difference, nodes, surface)
    }

    /// A list of nodes (Rayshade's `list ... end`); `surface` goes to the
    /// members without one of their own (as `applysurf` first in the
    /// block). The same holds for `grid` and the CSG operations.
    #[pyo3(signature = (*nodes, surface = None))]
    fn list(
        &mut self,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        self.aggregate(AggregateKind::List, "list", nodes, surface)
    }

    /// A grid of `resolution=(nx, ny, nz)` voxels over its members
    /// (Rayshade's `grid nx ny nz ... end`).
    #[pyo3(signature = (resolution, *nodes, surface = None))]
    fn grid(
        &mut self,
        resolution: (u32, u32, u32),
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        let (nx, ny, nz) = resolution;
        let cells = nx as i64 * ny as i64 * nz as i64;
        if nx == 0 || ny == 0 || nz == 0 || cells > MAX_GRID_CELLS {
            return Err(bad(format!(
                "resolution: ({nx}, {ny}, {nz}) must be at least 1 each and at most {MAX_GRID_CELLS} voxels"
            )));
        }
        self.aggregate(AggregateKind::Grid([nx, ny, nz]), "grid", nodes, surface)
    }

    /// A named object definition, not itself in the world: place it with
    /// `instance`. Names are Rayshade identifiers (so the scene can be
    /// saved); a later definition of the same name is another object.
    fn define(&mut self, name: &str, node: &PyNode) -> PyResult<PyObjectDef> {
        self.building()?;
        let mut chars = name.chars();
        let ok = chars
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok {
            return Err(bad(format!(
                "name: '{name}' is not an identifier (a letter or _, then letters, digits or _)"
            )));
        }
        let (root, depth) = self.take("define", node)?;
        let id = self.define_node(Some(name), root, depth);
        Ok(PyObjectDef {
            scene: self.serial,
            id,
            name: name.to_string(),
        })
    }

    /// An instance of a definition (or of a node, which then becomes an
    /// unnamed definition), transformed: `scale` (three factors, or one),
    /// then `rotate` (`(axis, degrees)` or a list of them), then
    /// `translate`; or `transform=[("rotate", (axis, deg)), ("translate",
    /// v), ("scale", v), ("matrix", m), ...]` applied in the order given
    /// (`m`: 3 × 4 or 4 × 4 rows, x' = m · x). `surface` overrides the
    /// surface of the definition's nodes that have none.
    #[pyo3(signature = (object, *, translate = None, rotate = None, scale = None,
        transform = None, surface = None))]
    fn instance(
        &mut self,
        object: &Any,
        translate: Option<&Any>,
        rotate: Option<&Any>,
        scale: Option<&Any>,
        transform: Option<&Any>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        self.building()?;
        let surface = self.surface_id("surface", surface)?;
        let keywords = translate.is_some() || rotate.is_some() || scale.is_some();
        let steps =
            match transform {
                Some(_) if keywords => return Err(PyTypeError::new_err(
                    "transform: give either transform=[...] or translate/rotate/scale, not both",
                )),
                Some(list) => steps_from_list(list)?,
                None => steps_from_keywords(translate, rotate, scale)?,
            };
        let mut total = DAffine3::IDENTITY;
        for (what, step) in steps {
            let m = step.map_err(|e| bad(format!("{what}: {e}")))?;
            total = m * total;
        }
        let transform = Transform::from_matrix(total)
            .map_err(|e| bad(format!("transform: these transformations compose to {e}")))?;
        if let Ok(def) = object.cast::<PyObjectDef>() {
            let id = self.object_id("object", def.get())?;
            let depth = self.object_depths[id.0 as usize] + 1;
            let node = Node::Instance(Box::new(Instance {
                object: id,
                transform,
                surface,
                textures: Vec::new(),
            }));
            return self.push(node, "instance", depth);
        }
        let Ok(node) = object.cast::<PyNode>() else {
            return Err(PyTypeError::new_err(
                "object: expected a glint.Object (from define) or a glint.Node",
            ));
        };
        let (mut root, depth) = self.take("instance", node.get())?;
        if transform.is_identity() {
            // As a Rayshade file: an object without transformations is
            // itself, not an instance.
            if surface.is_some() {
                root.set_surface(surface);
            }
            return self.push(root, node.get().kind, depth);
        }
        // The reader's rule for a transformed object written in place: its
        // own surface moves to the instance.
        let own = root.surface();
        root.set_surface(None);
        let id = self.define_node(None, root, depth);
        let node = Node::Instance(Box::new(Instance {
            object: id,
            transform,
            surface: surface.or(own),
            textures: Vec::new(),
        }));
        self.push(node, "instance", depth + 1)
    }
}

impl PyScene {
    fn aggregate(
        &mut self,
        kind: AggregateKind,
        what: &'static str,
        nodes: &Bound<'_, PyTuple>,
        surface: Option<&PySurface>,
    ) -> PyResult<PyNode> {
        if nodes.is_empty() {
            return Err(bad(format!("{what}: needs at least one object")));
        }
        let surface = self.surface_id("surface", surface)?;
        let (children, deepest) = self.members(what, nodes, surface)?;
        let node = Node::Aggregate(Box::new(Aggregate {
            kind,
            children,
            surface: None,
        }));
        self.push(node, what, deepest + 1)
    }

    fn define_node(
        &mut self,
        name: Option<&str>,
        root: Node,
        depth: u32,
    ) -> glint::scene::ObjectId {
        self.base.objects.push(ObjectDef {
            name: name.map(str::to_string),
            root,
        });
        self.object_depths.push(depth);
        glint::scene::ObjectId((self.base.objects.len() - 1) as u32)
    }
}

type Step = (&'static str, Result<DAffine3, String>);

fn steps_from_keywords(
    translate: Option<&Any>,
    rotate: Option<&Any>,
    scale: Option<&Any>,
) -> PyResult<Vec<Step>> {
    let mut steps = Vec::new();
    if let Some(s) = scale {
        steps.push(("scale", scale_step(s)?));
    }
    if let Some(r) = rotate {
        // One (axis, degrees), or a list of them.
        if let Ok(one) = rotation(r) {
            steps.push(("rotate", one));
        } else {
            let list: Vec<Any> = r.extract().map_err(|_| rotate_type_error())?;
            for item in &list {
                steps.push(("rotate", rotation(item)?));
            }
        }
    }
    if let Some(t) = translate {
        let [x, y, z] = numbers::<3>("translate", t)?;
        steps.push(("translate", Ok(xf::translate(DVec3::new(x, y, z)))));
    }
    Ok(steps)
}

fn steps_from_list(list: &Any) -> PyResult<Vec<Step>> {
    let items: Vec<(String, Any)> = list
        .extract()
        .map_err(|_| PyTypeError::new_err("transform: expected a list of (kind, value) pairs"))?;
    let mut steps = Vec::with_capacity(items.len());
    for (i, (kind, value)) in items.iter().enumerate() {
        let step = match kind.as_str() {
            "translate" => {
                let [x, y, z] = numbers::<3>(&format!("transform[{i}] translate"), value)?;
                ("translate", Ok(xf::translate(DVec3::new(x, y, z))))
            }
            "scale" => ("scale", scale_step(value)?),
            "rotate" => ("rotate", rotation(value)?),
            "matrix" => (
                "matrix",
                Ok(matrix(&format!("transform[{i}] matrix"), value)?),
            ),
            other => {
                return Err(bad(format!(
                    "transform[{i}]: '{other}' is not translate, rotate, scale or matrix"
                )))
            }
        };
        steps.push(step);
    }
    Ok(steps)
}

fn scale_step(value: &Any) -> PyResult<Result<DAffine3, String>> {
    let s = match value.extract::<f64>() {
        Ok(k) => [k; 3],
        Err(_) => numbers::<3>("scale", value)?,
    };
    if s.iter().any(|k| !k.is_finite()) {
        return Err(bad("scale: factors must be finite".into()));
    }
    Ok(xf::scale(DVec3::from_array(s)).map_err(|e| e.to_string()))
}

fn rotate_type_error() -> PyErr {
    PyTypeError::new_err("rotate: expected (axis, degrees) or a list of them")
}

/// `(axis, degrees)`: a turn about the axis through the origin.
fn rotation(value: &Any) -> PyResult<Result<DAffine3, String>> {
    let (axis, degrees): (Any, f64) = value.extract().map_err(|_| rotate_type_error())?;
    let [x, y, z] = numbers::<3>("rotate axis", &axis)?;
    if !degrees.is_finite() {
        return Err(bad(format!("rotate: {degrees} degrees is not finite")));
    }
    if x == 0.0 && y == 0.0 && z == 0.0 {
        return Ok(Err("rotation about a zero axis".into()));
    }
    Ok(Ok(xf::rotate(DVec3::new(x, y, z), degrees)))
}

/// A 3 × 4 or 4 × 4 matrix of rows acting on column vectors.
fn matrix(what: &str, value: &Any) -> PyResult<DAffine3> {
    let rows: Vec<Any> = value
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("{what}: expected 3 or 4 rows of 4 numbers")))?;
    if rows.len() != 3 && rows.len() != 4 {
        return Err(bad(format!(
            "{what}: expected 3 or 4 rows, got {}",
            rows.len()
        )));
    }
    let mut m = [[0.0; 4]; 3];
    for (r, row) in rows.iter().take(3).enumerate() {
        m[r] = numbers::<4>(&format!("{what} row {r}"), row)?;
    }
    if rows.len() == 4 && numbers::<4>(&format!("{what} row 3"), &rows[3])? != [0.0, 0.0, 0.0, 1.0]
    {
        return Err(bad(format!(
            "{what}: the last row of an affine matrix is 0 0 0 1"
        )));
    }
    let col = |j: usize| DVec3::new(m[0][j], m[1][j], m[2][j]);
    Ok(DAffine3 {
        matrix3: DMat3::from_cols(col(0), col(1), col(2)),
        translation: col(3),
    })
}
