//! The scene model: plain data that readers and generators produce and the
//! renderer consumes. It knows nothing of rendering: a camera, a background,
//! point lights, a table of materials, and a flat list of objects, each a
//! shape with an index into the material table.

mod camera;
mod light;
mod material;

pub use camera::Camera;
pub use light::Light;
pub use material::Material;

use crate::math::{Aabb, Color};
use crate::shapes::Shape;

/// One renderable object: its shape and the material it was declared with.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub shape: Shape,
    /// Index into `Scene::materials`.
    pub material: u32,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// A short name for reports (file name or `spd:NAME`).
    pub name: String,
    pub camera: Camera,
    pub background: Color,
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
    pub objects: Vec<Object>,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            name: String::new(),
            camera: Camera::default(),
            background: Color::ZERO,
            lights: Vec::new(),
            materials: Vec::new(),
            objects: Vec::new(),
        }
    }
}

/// How many objects of each kind a scene holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct PrimitiveCounts {
    pub sphere: u64,
    pub polygon: u64,
    pub patch: u64,
    pub cone: u64,
    pub polyhedron: u64,
    pub total: u64,
}

impl Scene {
    pub fn primitive_counts(&self) -> PrimitiveCounts {
        let mut c = PrimitiveCounts::default();
        for o in &self.objects {
            match o.shape {
                Shape::Sphere(_) => c.sphere += 1,
                Shape::Polygon(_) => c.polygon += 1,
                Shape::Patch(_) => c.patch += 1,
                Shape::Cone(_) => c.cone += 1,
                Shape::Polyhedron(_) => c.polyhedron += 1,
            }
        }
        c.total = self.objects.len() as u64;
        c
    }

    /// The box around every object (empty for an empty scene).
    pub fn bounds(&self) -> Aabb {
        self.objects
            .iter()
            .fold(Aabb::EMPTY, |b, o| b.union(&o.shape.bounds()))
    }

    /// The SPD light and ambient intensity `sqrt(L) / (2 L)` for `L` lights
    /// (nff.md); 1 when there is no light, so ambient still shows.
    pub fn light_intensity(&self) -> f32 {
        let l = self.lights.len() as f32;
        if l == 0.0 {
            1.0
        } else {
            l.sqrt() / (2.0 * l)
        }
    }
}
