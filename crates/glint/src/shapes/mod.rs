//! The primitives, a closed set: one file each, with bounds, intersection,
//! normal and tests. `Shape` is the scene model's form (what the file said);
//! `crate::geometry` compiles shapes into the forms the intersection loop
//! uses (spheres and cones as they are, polygons and patches as triangles
//! for one of three tests or as crossing-test polygons, polyhedra as plane
//! sets).

mod axis_frame;
mod blob;
mod cone;
mod extent;
mod patch;
mod polygon;
mod polyhedron;
mod polynomial;
mod primitive;
mod sphere;
mod torus;
mod triangle;
#[cfg(test)]
mod triangle_cases;
mod triangle_moller;
mod triangle_snyder_barr;

pub use axis_frame::{axis_frame, turn_around};
pub use blob::{Blob, Metaball};
pub use cone::Cone;
pub use extent::Extent;
pub use patch::{interpolate_normal, Patch};
pub use polygon::{FlatPolygon, Polygon};
pub use primitive::{is_unbounded, InsideTest, PrimHit, Primitive, SurfaceInteraction, UNBOUNDED};
pub use polyhedron::{intersect_planes, Plane, PlaneSet, Polyhedron, PolyhedronError};
pub use polynomial::{cubic_roots, quadratic_roots, quartic_roots, Roots};
pub use sphere::Sphere;
pub use torus::Torus;
pub use triangle::{triangle_bounds, Triangle};
pub use triangle_moller::MollerTriangle;
pub use triangle_snyder_barr::SnyderBarrTriangle;

use crate::math::{Aabb, Vec3};

#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Polygon(Polygon),
    Patch(Patch),
    Cone(Cone),
    /// A convex polyhedron as planes: glint's NFF extension `ph`.
    Polyhedron(Polyhedron),
}

impl Shape {
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Sphere(s) => s.bounds(),
            Shape::Polygon(p) => p.bounds(),
            Shape::Patch(p) => p.bounds(),
            Shape::Cone(c) => c.bounds(),
            Shape::Polyhedron(p) => p.bounds(),
        }
    }

    /// The least and greatest `n·x` over the shape, for a unit `n`.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        match self {
            Shape::Sphere(s) => s.extent_along(n),
            Shape::Polygon(p) => p.extent_along(n),
            Shape::Patch(p) => p.extent_along(n),
            Shape::Cone(c) => c.extent_along(n),
            // Through its box: exact enough for a bounding volume.
            Shape::Polyhedron(p) => {
                let b = p.bounds();
                let corners: [Vec3; 8] = std::array::from_fn(|i| {
                    Vec3::new(
                        if i & 1 == 0 { b.min.x } else { b.max.x },
                        if i & 2 == 0 { b.min.y } else { b.max.y },
                        if i & 4 == 0 { b.min.z } else { b.max.z },
                    )
                });
                Extent::of_points(&corners, n)
            }
        }
    }

    /// The NFF keyword of this kind of shape.
    pub fn keyword(&self) -> &'static str {
        match self {
            Shape::Sphere(_) => "s",
            Shape::Polygon(_) => "p",
            Shape::Patch(_) => "pp",
            Shape::Cone(_) => "c",
            Shape::Polyhedron(_) => "ph",
        }
    }
}
