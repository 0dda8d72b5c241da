//! Infinite plane (Rayshade `plane`, spec 11.2): one crossing per ray, no
//! bounds (accelerators keep it apart), not closed. Its uv is the position
//! in a frame (a, b) laid in the plane by Rayshade's rule: a =
//! normalise(−n_y, n_x, 0), or normalise(n_z, 0, −n_x) when that is zero,
//! and b = n × a, with u = (p − point)·a and v = (p − point)·b.
//!
//! Rayshade's quirk, kept (spec 22: it affects images): the n in that rule
//! is the normal turned towards the viewer, not the plane's own. Turning n
//! round turns a round and leaves b as it is, so a plane seen from the back
//! has its u axis reversed; v is the same from both sides.

use super::primitive::{PrimHit, Primitive, SurfaceInteraction, UNBOUNDED};
use crate::math::{Aabb, Ray, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InfinitePlane {
    point: Vec3,
    /// Unit length.
    normal: Vec3,
    /// The uv frame of the front side (see the module text).
    u_axis: Vec3,
    v_axis: Vec3,
}

impl InfinitePlane {
    /// The plane through `point` with normal `normal` (normalised here).
    /// `None` for a zero or non-finite normal or a non-finite point.
    pub fn new(point: Vec3, normal: Vec3) -> Option<InfinitePlane> {
        if !point.is_finite() {
            return None;
        }
        let n = normal.try_normalize()?;
        let u_axis = Vec3::new(-n.y, n.x, 0.0)
            .try_normalize()
            .or_else(|| Vec3::new(n.z, 0.0, -n.x).try_normalize())?;
        let v_axis = n.cross(u_axis);
        Some(InfinitePlane {
            point,
            normal: n,
            u_axis,
            v_axis,
        })
    }

    pub fn point(&self) -> Vec3 {
        self.point
    }

    /// The unit normal of the front side.
    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    /// The uv at `p` (a point in the plane) and the directions in which u
    /// and v increase, seen from the front (`from_back` false) or from the
    /// back.
    pub fn uv_at(&self, p: Vec3, from_back: bool) -> (glam::Vec2, Vec3, Vec3) {
        let a = if from_back { -self.u_axis } else { self.u_axis };
        let q = p - self.point;
        (
            glam::Vec2::new(q.dot(a), q.dot(self.v_axis)),
            a,
            self.v_axis,
        )
    }
}

impl Primitive for InfinitePlane {
    fn bounds(&self) -> Aabb {
        UNBOUNDED
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        let dn = ray.dir.dot(self.normal);
        // Parallel rays miss, also one lying in the plane.
        if dn == 0.0 || dn.is_nan() {
            return None;
        }
        // `point − origin` first: the difference of nearby points is exact,
        // the difference of their dot products with n is not.
        let t = (self.point - ray.origin).dot(self.normal) / dn;
        (t > 0.0 && t < t_max).then(|| PrimHit::at(t))
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let p = ray.at(hit.t);
        // Back onto the plane, which `origin + t·dir` misses by rounding.
        let p = p - self.normal * (p - self.point).dot(self.normal);
        let from_back = ray.dir.dot(self.normal) > 0.0;
        let (uv, dpdu, dpdv) = self.uv_at(p, from_back);
        SurfaceInteraction {
            point: p,
            geometric_normal: self.normal,
            shading_normal: self.normal,
            uv,
            dpdu,
            dpdv,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    fn shade(pl: &InfinitePlane, r: &Ray) -> Option<(f32, SurfaceInteraction)> {
        pl.intersect(r, f32::INFINITY)
            .map(|h| (h.t, pl.surface(r, &h)))
    }

    #[test]
    fn construction() {
        let pl = InfinitePlane::new(Vec3::ONE, Vec3::new(0.0, 0.0, 3.0)).unwrap();
        assert_eq!(pl.normal(), Vec3::Z);
        assert_eq!(pl.point(), Vec3::ONE);
        assert_eq!(pl.bounds(), UNBOUNDED);
        assert!(!pl.is_closed());
        assert!(InfinitePlane::new(Vec3::ZERO, Vec3::ZERO).is_none());
        assert!(InfinitePlane::new(Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 1.0)).is_none());
        assert!(InfinitePlane::new(Vec3::new(0.0, f32::INFINITY, 0.0), Vec3::Z).is_none());
    }

    #[test]
    fn distance_from_both_sides() {
        let pl = InfinitePlane::new(Vec3::new(0.0, 0.0, 2.0), Vec3::Z).unwrap();
        let above = Ray::new(Vec3::new(1.0, 1.0, 7.0), -Vec3::Z);
        let (t, s) = shade(&pl, &above).unwrap();
        assert_eq!(t, 5.0);
        assert_eq!(s.point, Vec3::new(1.0, 1.0, 2.0));
        assert_eq!(s.geometric_normal, Vec3::Z);
        let below = Ray::new(Vec3::new(1.0, 1.0, -1.0), Vec3::Z);
        let (t, s) = shade(&pl, &below).unwrap();
        assert_eq!(t, 3.0);
        // The plane's own normal, not turned towards the ray.
        assert_eq!(s.geometric_normal, Vec3::Z);
        assert_eq!(s.shading_normal, Vec3::Z);
        let slant = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::new(3.0, 0.0, -4.0));
        let (t, s) = shade(&pl, &slant).unwrap();
        assert!((t - 3.75).abs() < 1e-6);
        assert_eq!(s.point.z, 2.0);
    }

    #[test]
    fn parallel_away_t_max_and_nan_miss() {
        let pl = InfinitePlane::new(Vec3::ZERO, Vec3::Y).unwrap();
        let parallel = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::X);
        assert!(pl.intersect(&parallel, f32::INFINITY).is_none());
        let in_plane = Ray::new(Vec3::ZERO, Vec3::Z);
        assert!(pl.intersect(&in_plane, f32::INFINITY).is_none());
        let away = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::Y);
        assert!(pl.intersect(&away, f32::INFINITY).is_none());
        let toward = Ray::new(Vec3::new(0.0, 1.0, 0.0), -Vec3::Y);
        assert!(pl.intersect(&toward, 1.0).is_none());
        assert!(pl.intersect(&toward, 1.5).is_some());
        let nan = Ray {
            origin: Vec3::new(f32::NAN, 1.0, 0.0),
            dir: -Vec3::Y,
        };
        assert!(pl.intersect(&nan, f32::INFINITY).is_none());
        let nan_dir = Ray {
            origin: Vec3::Y,
            dir: Vec3::NAN,
        };
        assert!(pl.intersect(&nan_dir, f32::INFINITY).is_none());
        // Starting on the plane: no hit at t = 0.
        let on = Ray::new(Vec3::ZERO, -Vec3::Y);
        assert!(pl.intersect(&on, f32::INFINITY).is_none());
    }

    #[test]
    fn uv_of_a_plane_facing_z_seen_from_the_front() {
        // Spec: u = x − point_x, v = y − point_y.
        let pl = InfinitePlane::new(Vec3::new(0.5, -1.0, 2.0), Vec3::Z).unwrap();
        let r = Ray::new(Vec3::new(3.0, 4.0, 9.0), -Vec3::Z);
        let (_, s) = shade(&pl, &r).unwrap();
        assert_eq!(s.uv, Vec2::new(2.5, 5.0));
        assert_eq!((s.dpdu, s.dpdv), (Vec3::X, Vec3::Y));
    }

    #[test]
    fn seen_from_the_back_u_is_reversed() {
        let pl = InfinitePlane::new(Vec3::new(0.5, -1.0, 2.0), Vec3::Z).unwrap();
        let r = Ray::new(Vec3::new(3.0, 4.0, -9.0), Vec3::Z);
        let (_, s) = shade(&pl, &r).unwrap();
        assert_eq!(s.uv, Vec2::new(-2.5, 5.0));
        assert_eq!((s.dpdu, s.dpdv), (-Vec3::X, Vec3::Y));
    }

    #[test]
    fn uv_frame_of_other_normals() {
        // n = +x: a = normalise(0, 1, 0) = +y, b = x × y = +z.
        let pl = InfinitePlane::new(Vec3::ZERO, Vec3::X).unwrap();
        let (uv, a, b) = pl.uv_at(Vec3::new(0.0, 2.0, 3.0), false);
        assert_eq!((uv, a, b), (Vec2::new(2.0, 3.0), Vec3::Y, Vec3::Z));
        // n = −z takes the second rule: a = normalise(−1, 0, 0).
        let down = InfinitePlane::new(Vec3::ZERO, -Vec3::Z).unwrap();
        let (uv, a, b) = down.uv_at(Vec3::new(2.0, 3.0, 0.0), false);
        assert_eq!((uv, a, b), (Vec2::new(-2.0, 3.0), -Vec3::X, Vec3::Y));
        // A tilted normal: the frame is orthonormal, in the plane, and
        // right-handed with n, and the back frame is that of −n.
        let n = Vec3::new(1.0, -2.0, 2.0).normalize();
        let tilted = InfinitePlane::new(Vec3::ONE, n).unwrap();
        let (_, a, b) = tilted.uv_at(Vec3::ONE, false);
        assert!(a.dot(n).abs() < 1e-6 && b.dot(n).abs() < 1e-6 && a.dot(b).abs() < 1e-6);
        assert!(close(a.cross(b), n));
        assert!(close(a, Vec3::new(2.0, 1.0, 0.0).normalize()));
        let flipped = InfinitePlane::new(Vec3::ONE, -n).unwrap();
        let (_, fa, fb) = flipped.uv_at(Vec3::ONE, false);
        let (_, ba, bb) = tilted.uv_at(Vec3::ONE, true);
        assert!(close(fa, ba) && close(fb, bb));
    }
}
