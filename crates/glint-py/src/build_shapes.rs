//! The primitives from Python, named and ordered as Rayshade's (11.2):
//! `sphere(surf, radius, centre)`, `box(surf, corner1, corner2)`, ... Each
//! takes the surface first (`None` for whatever an enclosing node gives,
//! as in a Rayshade file), applies the reader's own rules
//! (`glint::scene::primitive_rules`), and adds its node to the world. A
//! degenerate primitive, which the reader drops with a warning, is a
//! `ValueError` here.

use glam::Vec2;
use glint::formats::heightfield::read_heightfield;
use glint::scene::primitive_rules::{self as rules, Degenerate, Made};
use glint::shapes::{Heightfield, Metaball, Shape};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::handles::{PyNode, PySurface};
use crate::scene::PyScene;
use crate::values::{numbers, points, real, vec3};

type Any<'py> = Bound<'py, PyAny>;

impl PyScene {
    /// Adds what the rules made, or says why they made nothing.
    fn made(
        &mut self,
        kind: &'static str,
        surface: Option<&PySurface>,
        made: Result<Made, Degenerate>,
    ) -> PyResult<PyNode> {
        let surface = self.surface_id("surface", surface)?;
        match made {
            Ok(m) => {
                let depth = if matches!(m, Made::Capped(_)) { 2 } else { 1 };
                self.push(m.into_node(surface), kind, depth)
            }
            Err(d) => Err(PyValueError::new_err(format!(
                "{kind}: degenerate ({})",
                d.why
            ))),
        }
    }
}

#[pymethods]
impl PyScene {
    #[pyo3(signature = (surface, radius, centre))]
    fn sphere(
        &mut self,
        surface: Option<&PySurface>,
        radius: f64,
        centre: &Any,
    ) -> PyResult<PyNode> {
        let made = rules::sphere(real("radius", radius)?, vec3("centre", centre)?);
        self.made("sphere", surface, made)
    }

    /// An axis-aligned box between two opposite corners.
    #[pyo3(name = "box", signature = (surface, corner1, corner2))]
    fn axis_box(
        &mut self,
        surface: Option<&PySurface>,
        corner1: &Any,
        corner2: &Any,
    ) -> PyResult<PyNode> {
        let made = rules::axis_box(vec3("corner1", corner1)?, vec3("corner2", corner2)?);
        self.made("box", surface, made)
    }

    #[pyo3(signature = (surface, point, normal))]
    fn plane(
        &mut self,
        surface: Option<&PySurface>,
        point: &Any,
        normal: &Any,
    ) -> PyResult<PyNode> {
        let made = rules::plane(vec3("point", point)?, vec3("normal", normal)?);
        self.made("plane", surface, made)
    }

    #[pyo3(signature = (surface, radius, centre, normal))]
    fn disc(
        &mut self,
        surface: Option<&PySurface>,
        radius: f64,
        centre: &Any,
        normal: &Any,
    ) -> PyResult<PyNode> {
        let made = rules::disc(
            real("radius", radius)?,
            vec3("centre", centre)?,
            vec3("normal", normal)?,
        );
        self.made("disc", surface, made)
    }

    /// An open cylinder from `bottom` to `top`; `capped=True` closes it
    /// with discs (glint's extension `capped`).
    #[pyo3(signature = (surface, radius, bottom, top, *, capped = false))]
    fn cylinder(
        &mut self,
        surface: Option<&PySurface>,
        radius: f64,
        bottom: &Any,
        top: &Any,
        capped: bool,
    ) -> PyResult<PyNode> {
        let made = rules::cylinder(
            real("radius", radius)?,
            vec3("bottom", bottom)?,
            vec3("top", top)?,
            capped,
        );
        self.made("cylinder", surface, made)
    }

    #[pyo3(signature = (surface, bottom_radius, bottom, top_radius, top, *, capped = false))]
    fn cone(
        &mut self,
        surface: Option<&PySurface>,
        bottom_radius: f64,
        bottom: &Any,
        top_radius: f64,
        top: &Any,
        capped: bool,
    ) -> PyResult<PyNode> {
        let made = rules::cone(
            real("bottom_radius", bottom_radius)?,
            vec3("bottom", bottom)?,
            real("top_radius", top_radius)?,
            vec3("top", top)?,
            capped,
        );
        self.made("cone", surface, made)
    }

    /// glint's extension: a hyperboloid of one sheet with a waist.
    #[pyo3(signature = (surface, bottom_radius, bottom, top_radius, top, waist, *, capped = false))]
    #[allow(clippy::too_many_arguments)]
    fn hyperboloid(
        &mut self,
        surface: Option<&PySurface>,
        bottom_radius: f64,
        bottom: &Any,
        top_radius: f64,
        top: &Any,
        waist: f64,
        capped: bool,
    ) -> PyResult<PyNode> {
        let made = rules::hyperboloid(
            real("bottom_radius", bottom_radius)?,
            vec3("bottom", bottom)?,
            real("top_radius", top_radius)?,
            vec3("top", top)?,
            real("waist", waist)?,
            capped,
        );
        self.made("hyperboloid", surface, made)
    }

    #[pyo3(signature = (surface, swept_radius, tube_radius, centre, axis))]
    fn torus(
        &mut self,
        surface: Option<&PySurface>,
        swept_radius: f64,
        tube_radius: f64,
        centre: &Any,
        axis: &Any,
    ) -> PyResult<PyNode> {
        let made = rules::torus(
            real("swept_radius", swept_radius)?,
            real("tube_radius", tube_radius)?,
            vec3("centre", centre)?,
            vec3("axis", axis)?,
        );
        self.made("torus", surface, made)
    }

    /// Metaballs: `balls` is a sequence of (strength, radius, centre).
    #[pyo3(signature = (surface, threshold, balls))]
    fn blob(
        &mut self,
        surface: Option<&PySurface>,
        threshold: f64,
        balls: &Any,
    ) -> PyResult<PyNode> {
        let items: Vec<(f64, f64, Any)> = balls.extract().map_err(|_| {
            PyTypeError::new_err("balls: expected a sequence of (strength, radius, centre)")
        })?;
        let mut metaballs = Vec::with_capacity(items.len());
        for (i, (strength, radius, centre)) in items.iter().enumerate() {
            metaballs.push(Metaball {
                strength: real(&format!("balls[{i}] strength"), *strength)?,
                radius: real(&format!("balls[{i}] radius"), *radius)?,
                centre: vec3(&format!("balls[{i}] centre"), centre)?,
            });
        }
        let made = rules::blob(real("threshold", threshold)?, metaballs);
        self.made("blob", surface, made)
    }

    /// A triangle: flat, or Phong-shaded with `normals=(n1, n2, n3)`
    /// (vertex normals are trusted over the vertex order, as Rayshade
    /// does), with `uvs=((u1, v1), (u2, v2), (u3, v3))` Rayshade's
    /// `triangleuv`.
    #[pyo3(signature = (surface, p1, p2, p3, *, normals = None, uvs = None))]
    fn triangle(
        &mut self,
        surface: Option<&PySurface>,
        p1: &Any,
        p2: &Any,
        p3: &Any,
        normals: Option<&Any>,
        uvs: Option<&Any>,
    ) -> PyResult<PyNode> {
        let p = [vec3("p1", p1)?, vec3("p2", p2)?, vec3("p3", p3)?];
        let normals = match normals {
            None => None,
            Some(n) => {
                let n = points("normals", n)?;
                Some(<[glint::Vec3; 3]>::try_from(n.as_slice()).map_err(|_| {
                    PyValueError::new_err(format!("normals: expected 3, got {}", n.len()))
                })?)
            }
        };
        let uvs = match uvs {
            None => None,
            Some(u) => {
                if normals.is_none() {
                    return Err(PyValueError::new_err(
                        "uvs: need normals too (Rayshade's triangleuv)",
                    ));
                }
                let items: Vec<Any> = u
                    .extract()
                    .map_err(|_| PyTypeError::new_err("uvs: expected three (u, v) pairs"))?;
                if items.len() != 3 {
                    return Err(PyValueError::new_err(format!(
                        "uvs: expected 3, got {}",
                        items.len()
                    )));
                }
                let mut out = [Vec2::ZERO; 3];
                for (i, item) in items.iter().enumerate() {
                    let [u, v] = numbers::<2>(&format!("uvs[{i}]"), item)?;
                    out[i] = Vec2::new(u as f32, v as f32);
                }
                Some(out)
            }
        };
        let made = rules::triangle(p, normals, uvs).map(|t| t.made);
        self.made("triangle", surface, made)
    }

    /// A flat polygon through `vertices` (three or more points, an N × 3
    /// array too): Rayshade's `poly`.
    #[pyo3(signature = (surface, vertices))]
    fn polygon(&mut self, surface: Option<&PySurface>, vertices: &Any) -> PyResult<PyNode> {
        let made = rules::polygon(points("vertices", vertices)?);
        self.made("polygon", surface, made)
    }

    /// A heightfield read from `path` (Rayshade 15's file format).
    #[pyo3(signature = (surface, path))]
    fn heightfield(
        &mut self,
        py: Python<'_>,
        surface: Option<&PySurface>,
        path: std::path::PathBuf,
    ) -> PyResult<PyNode> {
        let samples = read_heightfield(&path).map_err(|e| crate::errors::to_py(py, e))?;
        let made = match Heightfield::new(samples) {
            Some(h) => Ok(Made::One(Shape::Heightfield(Box::new(h)))),
            None => Err(Degenerate {
                why: "every triangle is a hole".into(),
                advisory: false,
            }),
        };
        self.made("heightfield", surface, made)
    }
}
