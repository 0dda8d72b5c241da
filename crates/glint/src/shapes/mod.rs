//! The primitives, a closed set: one file each, with bounds, intersection,
//! normal and tests. `Shape` is the scene model's form (what the file said);
//! `crate::geometry` compiles shapes into the forms the intersection loop
//! uses (spheres and cones as they are, polygons and patches as Badouel
//! triangles or crossing-test polygons).

mod cone;
mod extent;
mod patch;
mod polygon;
mod sphere;
mod triangle;

pub use cone::Cone;
pub use extent::Extent;
pub use patch::{interpolate_normal, Patch};
pub use polygon::{FlatPolygon, Polygon};
pub use sphere::Sphere;
pub use triangle::{triangle_bounds, Triangle};

use crate::math::{Aabb, Vec3};

#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Polygon(Polygon),
    Patch(Patch),
    Cone(Cone),
}

impl Shape {
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Sphere(s) => s.bounds(),
            Shape::Polygon(p) => p.bounds(),
            Shape::Patch(p) => p.bounds(),
            Shape::Cone(c) => c.bounds(),
        }
    }

    /// The least and greatest `n·x` over the shape, for a unit `n`.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        match self {
            Shape::Sphere(s) => s.extent_along(n),
            Shape::Polygon(p) => p.extent_along(n),
            Shape::Patch(p) => p.extent_along(n),
            Shape::Cone(c) => c.extent_along(n),
        }
    }

    /// The NFF keyword of this kind of shape.
    pub fn keyword(&self) -> &'static str {
        match self {
            Shape::Sphere(_) => "s",
            Shape::Polygon(_) => "p",
            Shape::Patch(_) => "pp",
            Shape::Cone(_) => "c",
        }
    }
}
