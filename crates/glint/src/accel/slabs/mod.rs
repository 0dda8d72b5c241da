//! Kay–Kajiya slab hierarchy (`--accel slabs`), after Kay & Kajiya, "Ray
//! Tracing Complex Scenes" (SIGGRAPH 1986). Every bounding volume is the
//! intersection of seven slab pairs, along the three axes and the four cube
//! diagonals, so that it hugs slanted and round objects closer than a box.
//! Leaf volumes come from each primitive's own extents along the normals
//! (`Geometry::compile_along`), not from its box.
//!
//! This file holds the volumes and the hierarchy's layout: nodes are 68
//! bytes, seven pairs of `f32`, then where their child nodes and primitives
//! start, and how many. The hierarchy is built by Goldsmith–Salmon insertion
//! (`build`) and walked by rays prepared for slab tests (`traverse`).

mod build;
mod traverse;

pub use traverse::SlabRay;

use crate::geometry::PrimId;
use crate::math::{Aabb, Vec3};
use crate::shapes::Extent;

/// Slab pairs per volume.
pub const SLABS: usize = 7;

/// 1/√3, the component of a unit cube diagonal.
const D: f32 = 0.577_350_26;

/// The slab normals: the axes, then the four cube diagonals (one of each
/// opposite pair), as in Kay & Kajiya.
pub const NORMALS: [Vec3; SLABS] = [
    Vec3::X,
    Vec3::Y,
    Vec3::Z,
    Vec3::new(D, D, D),
    Vec3::new(D, D, -D),
    Vec3::new(D, -D, D),
    Vec3::new(-D, D, D),
];

/// A bounding volume: the least and greatest `n·x` along each slab normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlabVolume {
    pub min: [f32; SLABS],
    pub max: [f32; SLABS],
}

impl SlabVolume {
    pub const EMPTY: SlabVolume = SlabVolume {
        min: [f32::INFINITY; SLABS],
        max: [f32::NEG_INFINITY; SLABS],
    };

    /// From a primitive's extents along `NORMALS`, in that order.
    pub fn from_extents(e: &[Extent; SLABS]) -> SlabVolume {
        SlabVolume {
            min: e.map(|e| e.min),
            max: e.map(|e| e.max),
        }
    }

    /// The volume of a box: its projections on the normals, exact for the
    /// box (and so a bound, looser than the primitive's own extents, for
    /// what the box holds).
    pub fn from_box(b: &Aabb) -> SlabVolume {
        let mut v = SlabVolume::EMPTY;
        for (i, n) in NORMALS.iter().enumerate() {
            let (mut lo, mut hi) = (0f64, 0f64);
            for a in 0..3 {
                let (p, q) = (n[a] as f64 * b.min[a] as f64, n[a] as f64 * b.max[a] as f64);
                lo += p.min(q);
                hi += p.max(q);
            }
            let e = Extent::outward(lo, hi);
            v.min[i] = e.min;
            v.max[i] = e.max;
        }
        v
    }

    #[inline]
    pub fn union(&self, o: &SlabVolume) -> SlabVolume {
        let mut v = *self;
        for i in 0..SLABS {
            v.min[i] = v.min[i].min(o.min[i]);
            v.max[i] = v.max[i].max(o.max[i]);
        }
        v
    }

    /// Whether `o` lies inside this volume.
    pub fn contains(&self, o: &SlabVolume) -> bool {
        (0..SLABS).all(|i| self.min[i] <= o.min[i] && o.max[i] <= self.max[i])
    }

    /// Surface area of the box made by the axis slabs: the build's cost
    /// proxy for the volume's own area. In `f64`, so that no cost of a
    /// finite scene overflows.
    #[inline]
    pub fn box_area(&self) -> f64 {
        let e = |a: usize| (self.max[a] as f64 - self.min[a] as f64).max(0.0);
        let (x, y, z) = (e(0), e(1), e(2));
        2.0 * (x * y + y * z + z * x)
    }

    /// `box_area` of the union with `o`, without forming the union.
    #[inline]
    fn union_box_area(&self, o: &SlabVolume) -> f64 {
        let e = |a: usize| {
            (self.max[a].max(o.max[a]) as f64 - self.min[a].min(o.min[a]) as f64).max(0.0)
        };
        let (x, y, z) = (e(0), e(1), e(2));
        2.0 * (x * y + y * z + z * x)
    }

    /// Widened by `pad` on every side, within the finite `f32`s: planes at
    /// infinity or NaN (from input that no finite scene has) open to the
    /// largest `f32`, so that the build's costs stay numbers.
    fn padded(&self, pad: f32) -> SlabVolume {
        let clean = |x: f32, open: f32| if x.is_finite() { x } else { open };
        let mut v = *self;
        for i in 0..SLABS {
            v.min[i] = (clean(v.min[i], -f32::MAX) - pad).max(-f32::MAX);
            v.max[i] = (clean(v.max[i], f32::MAX) + pad).min(f32::MAX);
        }
        v
    }
}

/// A node: its volume, then its child nodes (`nodes` of them from
/// `first_node`, contiguous) and its primitives (`prims` from `first_prim`).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
struct Node {
    volume: SlabVolume,
    first_node: u32,
    first_prim: u32,
    nodes: u16,
    prims: u16,
}

#[derive(Clone, Debug, Default)]
pub struct SlabHierarchy {
    nodes: Vec<Node>,
    prims: Vec<PrimId>,
}

impl SlabHierarchy {
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.prims.capacity() * std::mem::size_of::<PrimId>()
    }

    #[inline(always)]
    fn prims_of(&self, n: &Node) -> &[PrimId] {
        &self.prims[n.first_prim as usize..n.first_prim as usize + n.prims as usize]
    }

    #[inline(always)]
    fn children_of(n: &Node) -> std::ops::Range<usize> {
        n.first_node as usize..n.first_node as usize + n.nodes as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::{Accelerator, Scratch};
    use crate::geometry::{Geometry, PolygonMode, PrimBox};
    use crate::math::Ray;
    use crate::scene::{Node, Scene};
    use crate::shapes::{Polygon, Shape, Sphere};

    pub(super) const SQRT_3: f32 = 1.732_050_8;

    #[test]
    fn box_volumes_are_the_box() {
        let b = Aabb::new(Vec3::new(0.0, 1.0, 2.0), Vec3::new(1.0, 3.0, 4.0));
        let v = SlabVolume::from_box(&b);
        // Along (1,1,1)/√3 the corners reach 3/√3 and 8/√3.
        assert!(v.min[3] <= 3.0 / SQRT_3 && v.min[3] > 3.0 / SQRT_3 - 1e-6);
        assert!(v.max[3] >= 8.0 / SQRT_3 && v.max[3] < 8.0 / SQRT_3 + 1e-6);
        // A ray just inside the corner (1, 3, 4) meets it; one just outside
        // does not.
        let toward = |p: Vec3| Ray::new(p + Vec3::ONE, -Vec3::ONE);
        let near_corner = toward(Vec3::new(0.999, 2.999, 3.999));
        assert!(SlabRay::new(&near_corner)
            .interval(&v, f32::INFINITY)
            .is_some());
        let past = Ray::new(Vec3::new(1.001, 3.0, 4.0), Vec3::Y);
        assert_eq!(SlabRay::new(&past).interval(&v, f32::INFINITY), None);
    }

    /// A deterministic cloud of spheres and slanted triangles.
    pub(super) fn cloud(n: usize) -> Scene {
        let mut state = 2024u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let objects = (0..n)
            .map(|i| {
                let c = Vec3::new(next(), next(), next()) * 10.0;
                let shape = if i % 3 == 0 {
                    let (a, b) = (
                        Vec3::new(next(), next(), next()),
                        Vec3::new(next(), 0.5, 1.0),
                    );
                    Shape::Polygon(Polygon::new(vec![c, c + a, c + b]))
                } else {
                    Shape::Sphere(Sphere::new(c, 0.05 + 0.3 * next(), false))
                };
                Node::primitive(shape, 0)
            })
            .collect();
        Scene {
            world: objects,
            ..Scene::default()
        }
    }

    pub(super) fn slabs_of(scene: &Scene) -> (Geometry, SlabHierarchy, Vec<PrimBox>) {
        let (geom, boxes, extents) =
            Geometry::compile_along(scene, PolygonMode::Triangulate, &NORMALS);
        let slabs = SlabHierarchy::build(boxes.clone(), &extents);
        (geom, slabs, boxes)
    }

    #[test]
    fn tight_volumes_spare_tests_that_boxes_cannot() {
        // A triangle across the diagonal of its box, seen along z through
        // the empty corner of the box: the box volume lets the ray reach the
        // triangle test, the triangle's own extents do not.
        let scene = Scene {
            world: vec![Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    Vec3::new(0.0, 0.0, 0.0),
                    Vec3::new(1.0, 0.0, 1.0),
                    Vec3::new(0.0, 1.0, 1.0),
                ])),
                0,
            )],
            ..Scene::default()
        };
        let (geom, boxes, extents) =
            Geometry::compile_along(&scene, PolygonMode::Triangulate, &NORMALS);
        let ray = Ray::new(Vec3::new(0.9, 0.9, 5.0), -Vec3::Z);
        let mut s = Scratch::new();
        let tight = SlabHierarchy::build(boxes.clone(), &extents);
        assert_eq!(tight.nearest(&geom, &ray, f32::INFINITY, &mut s), None);
        assert_eq!(s.counters.triangle_tests, 0);
        assert_eq!(s.counters.volume_tests, 1);
        let loose = SlabHierarchy::build(boxes, &[]);
        assert_eq!(loose.nearest(&geom, &ray, f32::INFINITY, &mut s), None);
        assert_eq!(s.counters.triangle_tests, 1);
    }
}
