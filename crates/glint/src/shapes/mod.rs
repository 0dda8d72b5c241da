//! The primitives: one file each, with bounds, intersection, surface and
//! tests. `Shape` is the scene model's form (what the file said);
//! `crate::geometry` compiles shapes into the forms the intersection loop
//! uses (spheres and cones as they are, polygons and patches as triangles
//! for one of three tests or as crossing-test polygons, polyhedra as plane
//! sets, and every primitive of `simple_primitives!` as it is, through the
//! `Primitive` interface).
//!
//! Adding a primitive: its file, implementing `Primitive`, and one line in
//! `simple_primitives!` below; the shape enum, the compiled tables, the
//! intersection dispatch and the statistics follow from that line.

mod axis_box;
mod axis_frame;
mod blob;
mod cone;
mod disc;
mod extent;
mod heightfield;
mod hyperboloid;
mod infinite_plane;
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
pub mod uv;

pub use axis_box::AxisBox;
pub use axis_frame::{axis_frame, turn_around};
pub use blob::{Blob, Metaball};
pub use cone::Cone;
pub use disc::Disc;
pub use extent::Extent;
pub use heightfield::Heightfield;
pub use hyperboloid::Hyperboloid;
pub use infinite_plane::InfinitePlane;
pub use patch::{interpolate_normal, Patch};
pub use polygon::{FlatPolygon, Polygon};
pub use polyhedron::{intersect_planes, Plane, PlaneSet, Polyhedron, PolyhedronError};
pub use polynomial::{cubic_roots, quadratic_roots, quartic_roots, Roots};
pub use primitive::{is_unbounded, InsideTest, PrimHit, Primitive, SurfaceInteraction, UNBOUNDED};
pub use sphere::Sphere;
pub use torus::Torus;
pub use triangle::{triangle_bounds, Triangle};
pub use triangle_moller::MollerTriangle;
pub use triangle_snyder_barr::SnyderBarrTriangle;

use crate::math::{Aabb, Vec3};

/// Calls `$then!` with the list of primitives that implement `Primitive`
/// and are compiled as they are: `Variant(Type) = "name"`, the name being
/// the Rayshade keyword and the statistics key. At most 16.
#[macro_export]
#[doc(hidden)]
macro_rules! simple_primitives {
    ($then:ident) => {
        $then! {
            AxisBox(AxisBox) = "box",
            InfinitePlane(Box<InfinitePlane>) = "plane",
            Disc(Disc) = "disc",
            Heightfield(Box<Heightfield>) = "heightfield",
            Hyperboloid(Box<Hyperboloid>) = "hyperboloid",
            Torus(Box<Torus>) = "torus",
            Blob(Box<Blob>) = "blob",
        }
    };
}

macro_rules! shape_enum {
    ($($variant:ident($ty:ty) = $name:literal),* $(,)?) => {
        #[derive(Clone, Debug, PartialEq)]
        pub enum Shape {
            Sphere(Sphere),
            Polygon(Polygon),
            Patch(Box<Patch>),
            Cone(Box<Cone>),
            /// A convex polyhedron as planes: glint's NFF extension `ph`.
            Polyhedron(Box<Polyhedron>),
            $($variant($ty),)*
        }

        impl Shape {
            /// The kind's name in reports (the Rayshade keyword where
            /// there is one).
            pub fn name(&self) -> &'static str {
                match self {
                    Shape::Sphere(_) => "sphere",
                    Shape::Polygon(_) => "polygon",
                    Shape::Patch(_) => "patch",
                    Shape::Cone(_) => "cone",
                    Shape::Polyhedron(_) => "polyhedron",
                    $(Shape::$variant(_) => $name,)*
                }
            }

            pub fn bounds(&self) -> Aabb {
                match self {
                    Shape::Sphere(s) => s.bounds(),
                    Shape::Polygon(p) => p.bounds(),
                    Shape::Patch(p) => p.bounds(),
                    Shape::Cone(c) => c.bounds(),
                    Shape::Polyhedron(p) => p.bounds(),
                    $(Shape::$variant(p) => Primitive::bounds(p),)*
                }
            }

            /// Whether the shape bounds a solid: a CSG operand that needs
            /// no advisory (Rayshade 11.4). Cones and cylinders are open
            /// tubes, polygons and triangles single faces.
            pub fn is_closed(&self) -> bool {
                match self {
                    Shape::Sphere(_) | Shape::Polyhedron(_) => true,
                    Shape::Polygon(_) | Shape::Patch(_) | Shape::Cone(_) => false,
                    $(Shape::$variant(p) => Primitive::is_closed(p),)*
                }
            }

            /// The NFF keyword of this kind of shape; `None` for kinds NFF
            /// cannot express.
            pub fn keyword(&self) -> Option<&'static str> {
                match self {
                    Shape::Sphere(_) => Some("s"),
                    Shape::Polygon(_) => Some("p"),
                    Shape::Patch(_) => Some("pp"),
                    Shape::Cone(_) => Some("c"),
                    Shape::Polyhedron(_) => Some("ph"),
                    #[allow(unreachable_patterns)]
                    _ => None,
                }
            }
        }
    };
}

simple_primitives!(shape_enum);

impl Shape {
    /// The least and greatest `n·x` over the shape, for a unit `n`.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        match self {
            Shape::Sphere(s) => s.extent_along(n),
            Shape::Polygon(p) => p.extent_along(n),
            Shape::Patch(p) => p.extent_along(n),
            Shape::Cone(c) => c.extent_along(n),
            // Through the box: exact enough for a bounding volume.
            _ => box_extent(&self.bounds(), n),
        }
    }
}

/// The extent of a box along unit `n`, from its corners.
pub fn box_extent(b: &Aabb, n: Vec3) -> Extent {
    if b.is_empty() || is_unbounded(b) {
        return if b.is_empty() {
            Extent::EMPTY
        } else {
            Extent {
                min: f32::NEG_INFINITY,
                max: f32::INFINITY,
            }
        };
    }
    let corners: [Vec3; 8] = std::array::from_fn(|i| {
        Vec3::new(
            if i & 1 == 0 { b.min.x } else { b.max.x },
            if i & 2 == 0 { b.min.y } else { b.max.y },
            if i & 4 == 0 { b.min.z } else { b.max.z },
        )
    });
    Extent::of_points(&corners, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shape_with_its_own_extent_is_measured_by_it_not_by_its_box() {
        // Along a diagonal a box reaches past a round or slanted shape:
        // each kind's own extent is what `Shape` must give (the slabs are
        // made from it).
        let n = Vec3::new(1.0, 1.0, 1.0).normalize();
        let tri = vec![Vec3::ZERO, Vec3::X, Vec3::Y];
        let shapes = [
            Shape::Sphere(Sphere::new(Vec3::new(1.0, 2.0, 3.0), 2.0, false)),
            Shape::Polygon(Polygon::new(tri.clone())),
            Shape::Patch(Box::new(Patch::new(tri, vec![Vec3::Z; 3]))),
            Shape::Cone(Box::new(Cone::new(Vec3::ZERO, 1.0, Vec3::Z, 0.5, false))),
        ];
        let own = [
            Extent {
                min: 6.0 / 3f32.sqrt() - 2.0,
                max: 6.0 / 3f32.sqrt() + 2.0,
            },
            // The triangle's corners: 0, 1/√3, 1/√3.
            Extent {
                min: 0.0,
                max: 1.0 / 3f32.sqrt(),
            },
            Extent {
                min: 0.0,
                max: 1.0 / 3f32.sqrt(),
            },
        ];
        for (shape, own) in shapes.iter().zip(&own) {
            let e = shape.extent_along(n);
            assert!((e.min - own.min).abs() < 1e-5, "{}: {e:?}", shape.name());
            assert!((e.max - own.max).abs() < 1e-5, "{}: {e:?}", shape.name());
        }
        let Shape::Cone(cone) = &shapes[3] else {
            unreachable!()
        };
        let (e, by_box) = (
            shapes[3].extent_along(n),
            box_extent(&shapes[3].bounds(), n),
        );
        assert_eq!(e, cone.extent_along(n));
        assert!(
            e.min > by_box.min + 0.1 && e.max < by_box.max - 0.1,
            "{e:?} {by_box:?}"
        );
    }
}
