//! Axis-aligned box (Rayshade `box`, spec 11.2): a closed solid between two
//! opposite corners, found by the slab test (Kay & Kajiya, SIGGRAPH 1986).
//! The slab that decides the hit also names the face, so the normal is
//! known from the intersection alone. Rayshade gives boxes no uv: (0, 0)
//! everywhere. In CSG the box answers the inside test by containment of a
//! point (spec 11.4).

use super::extent::Extent;
use super::primitive::{InsideTest, PrimHit, Primitive, SurfaceInteraction};
use crate::math::{Aabb, Ray, Vec3};

/// Rayshade's degeneracy tolerance (spec: EPS).
const EPS: f32 = 1e-5;

/// A box with `min < max` on every axis. Faces are numbered `2·axis + side`,
/// side 0 the face at `min` (normal −axis), side 1 the face at `max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisBox {
    min: Vec3,
    max: Vec3,
}

impl AxisBox {
    /// The box with any two opposite corners, in any order. `None` when a
    /// corner is not finite or the box is thinner than EPS along an axis
    /// (Rayshade drops such boxes with a warning).
    pub fn new(corner1: Vec3, corner2: Vec3) -> Option<AxisBox> {
        if !(corner1.is_finite() && corner2.is_finite()) {
            return None;
        }
        let min = corner1.min(corner2);
        let max = corner1.max(corner2);
        let extent = max - min;
        // The extent itself can overflow for corners near f32::MAX.
        if !extent.is_finite() || extent.min_element() < EPS {
            return None;
        }
        Some(AxisBox { min, max })
    }

    pub fn min(&self) -> Vec3 {
        self.min
    }

    pub fn max(&self) -> Vec3 {
        self.max
    }

    /// The extent along unit `n`: a box reaches its extremes at corners.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        let corners: [Vec3; 8] = std::array::from_fn(|i| {
            Vec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            )
        });
        Extent::of_points(&corners, n)
    }

    /// The outward unit normal of face `face` (see the type); out-of-range
    /// numbers are taken as the last face rather than trusted blindly.
    fn face_normal(face: u32) -> Vec3 {
        let axis = (face / 2).min(2) as usize;
        let mut n = Vec3::ZERO;
        n[axis] = if face & 1 == 0 { -1.0 } else { 1.0 };
        n
    }
}

impl Primitive for AxisBox {
    fn bounds(&self) -> Aabb {
        Aabb::new(self.min, self.max)
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        let mut near = f32::NEG_INFINITY;
        let mut near_face = 0u32;
        let mut far = f32::INFINITY;
        let mut far_face = 0u32;
        for axis in 0..3 {
            let o = ray.origin[axis];
            let d = ray.dir[axis];
            let (lo, hi) = (self.min[axis], self.max[axis]);
            if d == 0.0 {
                // Parallel to this slab: it constrains nothing if the ray
                // runs within it (its planes included, as `contains` has
                // them), and excludes everything otherwise. Dividing would
                // give 0/0 = NaN for a ray lying in a face plane. Written
                // so that a NaN origin misses.
                if !(o >= lo && o <= hi) {
                    return None;
                }
                continue;
            }
            let t_lo = (lo - o) / d;
            let t_hi = (hi - o) / d;
            if t_lo.is_nan() || t_hi.is_nan() {
                return None;
            }
            // Travelling up the axis the ray enters at `min` and leaves at
            // `max`; travelling down, the other way round.
            let (t_in, in_face, t_out, out_face) = if d > 0.0 {
                (t_lo, 2 * axis as u32, t_hi, 2 * axis as u32 + 1)
            } else {
                (t_hi, 2 * axis as u32 + 1, t_lo, 2 * axis as u32)
            };
            // Strict comparisons: through an edge or corner the first axis
            // wins, so ties are deterministic.
            if t_in > near {
                near = t_in;
                near_face = in_face;
            }
            if t_out < far {
                far = t_out;
                far_face = out_face;
            }
        }
        if near > far {
            return None;
        }
        // From outside the entry counts; from inside (or on the surface
        // with the ray leaving) the exit.
        let (t, face) = if near > 0.0 {
            (near, near_face)
        } else {
            (far, far_face)
        };
        // Also rejects a ray parallel to all three axes (a zero direction),
        // which leaves `far` infinite.
        if t > 0.0 && t < t_max {
            Some(PrimHit {
                t,
                face,
                ..PrimHit::default()
            })
        } else {
            None
        }
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let n = AxisBox::face_normal(hit.face);
        let axis = (hit.face / 2).min(2) as usize;
        // On the face plane exactly, and within the face: rounding in
        // `origin + t·dir` would leave the point a little off the box.
        let mut p = ray.at(hit.t).clamp(self.min, self.max);
        p[axis] = if hit.face & 1 == 0 {
            self.min[axis]
        } else {
            self.max[axis]
        };
        SurfaceInteraction::flat(p, n)
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn inside_test(&self) -> InsideTest {
        InsideTest::Point
    }

    /// Inside or on the surface (NaN is in no box).
    fn contains(&self, p: Vec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> AxisBox {
        AxisBox::new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, -2.0, -3.0)).unwrap()
    }

    fn hit(b: &AxisBox, r: &Ray, t_max: f32) -> Option<(f32, SurfaceInteraction)> {
        b.intersect(r, t_max).map(|h| (h.t, b.surface(r, &h)))
    }

    #[test]
    fn corners_in_any_order_and_degenerate_boxes() {
        let b = cube();
        assert_eq!(b.min(), Vec3::new(-1.0, -2.0, -3.0));
        assert_eq!(b.max(), Vec3::new(1.0, 2.0, 3.0));
        let mixed = AxisBox::new(Vec3::new(-1.0, 2.0, -3.0), Vec3::new(1.0, -2.0, 3.0)).unwrap();
        assert_eq!(mixed, b);
        assert_eq!(b.bounds(), Aabb::new(b.min(), b.max()));
        assert!(AxisBox::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.5e-5)).is_none());
        assert!(AxisBox::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 1.0)).is_none());
        assert!(AxisBox::new(Vec3::ZERO, Vec3::new(f32::NAN, 1.0, 1.0)).is_none());
        assert!(AxisBox::new(Vec3::ZERO, Vec3::new(f32::INFINITY, 1.0, 1.0)).is_none());
        assert!(AxisBox::new(Vec3::splat(-f32::MAX), Vec3::splat(f32::MAX)).is_none());
        assert!(AxisBox::new(Vec3::ZERO, Vec3::splat(1e-5)).is_some());
    }

    #[test]
    fn each_face_from_outside_at_its_exact_distance_and_normal() {
        let b = cube();
        // From 10 units out along each axis, aimed off-centre so that the
        // other coordinates are not all zero.
        let cases = [
            (Vec3::new(-10.0, 0.5, 0.25), Vec3::X, 9.0, -Vec3::X),
            (Vec3::new(10.0, 0.5, 0.25), -Vec3::X, 9.0, Vec3::X),
            (Vec3::new(0.5, -10.0, 0.25), Vec3::Y, 8.0, -Vec3::Y),
            (Vec3::new(0.5, 10.0, 0.25), -Vec3::Y, 8.0, Vec3::Y),
            (Vec3::new(0.5, 0.25, -10.0), Vec3::Z, 7.0, -Vec3::Z),
            (Vec3::new(0.5, 0.25, 10.0), -Vec3::Z, 7.0, Vec3::Z),
        ];
        for (o, d, t, n) in cases {
            let r = Ray::new(o, d);
            let (dist, s) = hit(&b, &r, f32::INFINITY).unwrap();
            assert_eq!(dist, t, "{o:?}");
            assert_eq!(s.geometric_normal, n, "{o:?}");
            assert_eq!(s.shading_normal, n);
            assert_eq!(s.point, o + d * t);
            assert_eq!(s.uv, glam::Vec2::ZERO);
            assert_eq!((s.dpdu, s.dpdv), (Vec3::ZERO, Vec3::ZERO));
        }
    }

    #[test]
    fn oblique_hit_is_projected_onto_its_face() {
        let b = cube();
        let target = Vec3::new(0.3, -0.7, 3.0);
        let o = Vec3::new(5.0, 4.0, 11.0);
        let r = Ray::new(o, target - o);
        let (t, s) = hit(&b, &r, f32::INFINITY).unwrap();
        assert!((t - (target - o).length()).abs() < 1e-5);
        assert_eq!(s.geometric_normal, Vec3::Z);
        assert_eq!(s.point.z, 3.0);
        assert!((s.point - target).length() < 1e-5);
    }

    #[test]
    fn from_inside_the_exit_face_with_its_outward_normal() {
        let b = cube();
        let r = Ray::new(Vec3::new(0.5, 0.5, 0.5), -Vec3::Y);
        let (t, s) = hit(&b, &r, f32::INFINITY).unwrap();
        assert_eq!(t, 2.5);
        assert_eq!(s.geometric_normal, -Vec3::Y);
        let diag = Ray::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 1.0));
        let (t, s) = hit(&b, &diag, f32::INFINITY).unwrap();
        // The x slab is left first, at x = 1.
        assert!((t - 3f32.sqrt()).abs() < 1e-6);
        assert_eq!(s.geometric_normal, Vec3::X);
        // Starting on a face and leaving through it: no hit at t = 0.
        let leaving = Ray::new(Vec3::new(1.0, 0.0, 0.0), Vec3::X);
        assert!(b.intersect(&leaving, f32::INFINITY).is_none());
        // Starting on a face and going in: the opposite face.
        let entering = Ray::new(Vec3::new(1.0, 0.0, 0.0), -Vec3::X);
        let (t, s) = hit(&b, &entering, f32::INFINITY).unwrap();
        assert_eq!((t, s.geometric_normal), (2.0, -Vec3::X));
    }

    #[test]
    fn rays_in_a_face_plane_or_along_an_edge() {
        let b = cube();
        // In the plane x = 1, crossing the face: the face plane counts as
        // part of the box, so the ray meets the edge with the y = -2 face.
        let in_plane = Ray::new(Vec3::new(1.0, -5.0, 0.0), Vec3::Y);
        let (t, s) = hit(&b, &in_plane, f32::INFINITY).unwrap();
        assert_eq!((t, s.geometric_normal), (3.0, -Vec3::Y));
        assert!(s.point.is_finite());
        // In the same plane but beside the face: a miss.
        let beside = Ray::new(Vec3::new(1.0, -5.0, 4.0), Vec3::Y);
        assert!(b.intersect(&beside, f32::INFINITY).is_none());
        // Along the edge x = 1, y = 2, from below: the corner of the bottom.
        let edge = Ray::new(Vec3::new(1.0, 2.0, -8.0), Vec3::Z);
        let (t, s) = hit(&b, &edge, f32::INFINITY).unwrap();
        assert_eq!((t, s.geometric_normal), (5.0, -Vec3::Z));
        assert_eq!(s.point, Vec3::new(1.0, 2.0, -3.0));
        // Along the same edge from inside its span: leaves at the top.
        let on_edge = Ray::new(Vec3::new(1.0, 2.0, 0.0), Vec3::Z);
        let (t, s) = hit(&b, &on_edge, f32::INFINITY).unwrap();
        assert_eq!((t, s.geometric_normal), (3.0, Vec3::Z));
        // In a face plane, diagonally across the face.
        let across = Ray::new(Vec3::new(-2.0, -3.0, 3.0), Vec3::new(1.0, 1.0, 0.0));
        let (t, s) = hit(&b, &across, f32::INFINITY).unwrap();
        assert!(t.is_finite() && s.point.is_finite() && s.geometric_normal.is_finite());
    }

    #[test]
    fn through_an_edge_the_first_axis_decides() {
        let b = AxisBox::new(Vec3::ZERO, Vec3::ONE).unwrap();
        let r = Ray::new(Vec3::new(-1.0, -1.0, 0.5), Vec3::new(1.0, 1.0, 0.0));
        let (t, s) = hit(&b, &r, f32::INFINITY).unwrap();
        assert!((t - 2f32.sqrt()).abs() < 1e-6);
        assert_eq!(s.geometric_normal, -Vec3::X);
        // Leaving through an edge, from inside: the x face too.
        let out = Ray::new(Vec3::new(0.5, 0.5, 0.5), Vec3::new(1.0, 1.0, 0.0));
        let (t, s) = hit(&b, &out, f32::INFINITY).unwrap();
        assert!((t - 0.5 * 2f32.sqrt()).abs() < 1e-6, "{t}");
        assert_eq!(s.geometric_normal, Vec3::X);
    }

    #[test]
    fn misses_t_max_and_bad_rays() {
        let b = cube();
        let beside = Ray::new(Vec3::new(-10.0, 2.5, 0.0), Vec3::X);
        assert!(b.intersect(&beside, f32::INFINITY).is_none());
        let away = Ray::new(Vec3::new(-10.0, 0.0, 0.0), -Vec3::X);
        assert!(b.intersect(&away, f32::INFINITY).is_none());
        let skew = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0));
        assert!(b.intersect(&skew, f32::INFINITY).is_none());
        let toward = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
        assert!(b.intersect(&toward, 9.0).is_none());
        assert!(b.intersect(&toward, 9.0001).is_some());
        // From inside, t_max cuts off the exit too.
        let inside = Ray::new(Vec3::ZERO, Vec3::X);
        assert!(b.intersect(&inside, 0.5).is_none());
        for r in [
            Ray {
                origin: Vec3::new(f32::NAN, 0.0, 0.0),
                dir: Vec3::X,
            },
            Ray {
                origin: Vec3::new(0.0, f32::NAN, 0.0),
                dir: Vec3::X,
            },
            Ray {
                origin: Vec3::new(-10.0, 0.0, 0.0),
                dir: Vec3::new(f32::NAN, 0.0, 0.0),
            },
            Ray {
                origin: Vec3::ZERO,
                dir: Vec3::ZERO,
            },
        ] {
            assert!(b.intersect(&r, f32::INFINITY).is_none(), "{r:?}");
        }
        assert!(b.intersect(&toward, f32::NAN).is_none());
    }

    #[test]
    fn surface_never_panics_on_a_stray_face_number() {
        let b = cube();
        let r = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
        let s = b.surface(
            &r,
            &PrimHit {
                face: 99,
                ..PrimHit::at(9.0)
            },
        );
        assert!(s.geometric_normal.is_normalized());
    }

    #[test]
    fn point_inside_test_for_csg() {
        let b = cube();
        assert!(b.is_closed());
        assert_eq!(b.inside_test(), InsideTest::Point);
        assert!(b.contains(Vec3::ZERO));
        assert!(b.contains(Vec3::new(1.0, 2.0, 3.0)));
        assert!(b.contains(Vec3::new(-1.0, 0.0, 0.0)));
        assert!(!b.contains(Vec3::new(1.0001, 0.0, 0.0)));
        assert!(!b.contains(Vec3::new(0.0, 0.0, -3.5)));
        assert!(!b.contains(Vec3::new(f32::NAN, 0.0, 0.0)));
    }

    #[test]
    fn extent_along_a_diagonal() {
        let b = AxisBox::new(Vec3::ZERO, Vec3::ONE).unwrap();
        let e = b.extent_along(Vec3::ONE.normalize());
        assert!(e.min <= 0.0 && e.min > -1e-6);
        assert!(e.max >= 3f32.sqrt() && e.max < 3f32.sqrt() + 1e-6);
    }
}
