//! Flat disc (Rayshade `disc`, spec 11.2): the part of a plane within a
//! radius of a centre, open (it caps cylinders and cones), seen from both
//! sides.
//!
//! Its uv follows Rayshade, quirk included (spec 22 keeps it): v is the
//! distance from the centre over the radius, but u is the angle of the hit
//! point's **absolute** x and y, u = acos(x/dist)/2π (1 − u where y < 0),
//! divided by the distance from the disc's centre rather than from the z
//! axis. Only for a disc centred at the origin in the xy plane is that an
//! angle around the disc; elsewhere u is what the formula gives (½ where
//! |x/dist| > 1), as Rayshade renders it.

use super::extent::Extent;
use super::primitive::{PrimHit, Primitive, SurfaceInteraction};
use crate::math::{perpendicular, Aabb, Ray, Vec3};
use glam::Vec2;
use std::f32::consts::TAU;

/// Rayshade's degeneracy tolerance (spec: EPS).
const EPS: f32 = 1e-5;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    centre: Vec3,
    /// Unit length: the side the disc calls its front.
    normal: Vec3,
    radius: f32,
}

impl Disc {
    /// `None` when the radius is below EPS (or not finite), the normal is
    /// zero or not finite, or the centre is not finite: Rayshade drops such
    /// discs with a warning.
    pub fn new(radius: f32, centre: Vec3, normal: Vec3) -> Option<Disc> {
        if !(radius >= EPS && radius.is_finite() && centre.is_finite()) {
            return None;
        }
        Some(Disc {
            centre,
            normal: normal.try_normalize()?,
            radius,
        })
    }

    pub fn centre(&self) -> Vec3 {
        self.centre
    }

    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// The extent along unit `n`, exact (see `Extent::of_disc`).
    pub fn extent_along(&self, n: Vec3) -> Extent {
        Extent::of_disc(self.centre, self.normal, self.radius, n)
    }

    /// Rayshade's uv at `p`, a point of the disc, and the directions in
    /// which u and v increase. Those are exact for a disc centred on the z
    /// axis and parallel to the xy plane (u then turns counter-clockwise
    /// seen from +z, whichever way the disc faces); elsewhere, where u is
    /// Rayshade's quirk, they are the same construction: round the centre
    /// and away from it.
    pub fn uv_at(&self, p: Vec3) -> (Vec2, Vec3, Vec3) {
        let q = p - self.centre;
        let dist = q.length();
        if dist == 0.0 {
            // The centre: Rayshade's (0, 0); any frame in the disc's plane.
            let e = perpendicular(self.normal);
            return (Vec2::ZERO, self.normal.cross(e), e * self.radius);
        }
        let v = dist / self.radius;
        let c = p.x / dist;
        let mut u = if c.abs() > 1.0 { 0.5 } else { c.acos() / TAU };
        if p.y < 0.0 {
            u = 1.0 - u;
        }
        let around = if self.normal.z < 0.0 {
            -self.normal
        } else {
            self.normal
        };
        let dpdu = around.cross(q) * TAU;
        let dpdv = q * (self.radius / dist);
        (Vec2::new(u, v), dpdu, dpdv)
    }

    fn point_of(&self, ray: &Ray, hit: &PrimHit) -> Vec3 {
        let p = ray.at(hit.t);
        // Back onto the disc's plane, which `origin + t·dir` misses by
        // rounding.
        p - self.normal * (p - self.centre).dot(self.normal)
    }
}

impl Primitive for Disc {
    /// Tight: along axis i the disc reaches `r·sqrt(1 − n_i²)` either side
    /// of its centre.
    fn bounds(&self) -> Aabb {
        let x = self.extent_along(Vec3::X);
        let y = self.extent_along(Vec3::Y);
        let z = self.extent_along(Vec3::Z);
        Aabb::new(
            Vec3::new(x.min, y.min, z.min),
            Vec3::new(x.max, y.max, z.max),
        )
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        let dn = ray.dir.dot(self.normal);
        if dn == 0.0 || dn.is_nan() {
            return None;
        }
        let to_centre = self.centre - ray.origin;
        let t = to_centre.dot(self.normal) / dn;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        // The rim belongs to the disc; NaN misses.
        let q = ray.dir * t - to_centre;
        (q.length_squared() <= self.radius * self.radius).then(|| PrimHit::at(t))
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let p = self.point_of(ray, hit);
        let (uv, dpdu, dpdv) = self.uv_at(p);
        SurfaceInteraction {
            point: p,
            geometric_normal: self.normal,
            shading_normal: self.normal,
            uv,
            dpdu,
            dpdv,
        }
    }

    fn surface_without_uv(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        SurfaceInteraction::flat(self.point_of(ray, hit), self.normal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close2(a: Vec2, b: Vec2) -> bool {
        (a - b).length() < 1e-5
    }

    fn at_origin() -> Disc {
        Disc::new(2.0, Vec3::ZERO, Vec3::Z).unwrap()
    }

    /// The uv where a ray straight down the z axis at (x, y) meets `d`.
    fn uv_below(d: &Disc, x: f32, y: f32) -> Vec2 {
        let r = Ray::new(Vec3::new(x, y, d.centre().z + 5.0), -Vec3::Z);
        let h = d.intersect(&r, f32::INFINITY).unwrap();
        d.surface(&r, &h).uv
    }

    #[test]
    fn construction_and_degenerate_discs() {
        let d = Disc::new(1.5, Vec3::ONE, Vec3::new(0.0, 2.0, 0.0)).unwrap();
        assert_eq!(
            (d.radius(), d.centre(), d.normal()),
            (1.5, Vec3::ONE, Vec3::Y)
        );
        assert!(!d.is_closed());
        assert!(Disc::new(0.5e-5, Vec3::ZERO, Vec3::Z).is_none());
        assert!(Disc::new(-1.0, Vec3::ZERO, Vec3::Z).is_none());
        assert!(Disc::new(f32::NAN, Vec3::ZERO, Vec3::Z).is_none());
        assert!(Disc::new(1.0, Vec3::ZERO, Vec3::ZERO).is_none());
        assert!(Disc::new(1.0, Vec3::ZERO, Vec3::new(0.0, f32::NAN, 1.0)).is_none());
        assert!(Disc::new(1.0, Vec3::splat(f32::INFINITY), Vec3::Z).is_none());
    }

    #[test]
    fn hits_both_sides_within_the_radius() {
        let d = Disc::new(1.0, Vec3::new(0.0, 0.0, 1.0), Vec3::Z).unwrap();
        let from_above = Ray::new(Vec3::new(0.5, 0.5, 4.0), -Vec3::Z);
        let h = d.intersect(&from_above, f32::INFINITY).unwrap();
        assert_eq!(h.t, 3.0);
        let s = d.surface(&from_above, &h);
        assert_eq!(s.point, Vec3::new(0.5, 0.5, 1.0));
        assert_eq!(s.geometric_normal, Vec3::Z);
        let from_below = Ray::new(Vec3::new(0.5, 0.5, -1.0), Vec3::Z);
        let h = d.intersect(&from_below, f32::INFINITY).unwrap();
        assert_eq!(h.t, 2.0);
        assert_eq!(d.surface(&from_below, &h).geometric_normal, Vec3::Z);
        // The rim belongs to the disc; just beyond it does not.
        let rim = Ray::new(Vec3::new(1.0, 0.0, 4.0), -Vec3::Z);
        assert!(d.intersect(&rim, f32::INFINITY).is_some());
        let outside = Ray::new(Vec3::new(1.0001, 0.0, 4.0), -Vec3::Z);
        assert!(d.intersect(&outside, f32::INFINITY).is_none());
        let corner = Ray::new(Vec3::new(0.8, 0.8, 4.0), -Vec3::Z);
        assert!(d.intersect(&corner, f32::INFINITY).is_none());
    }

    #[test]
    fn parallel_away_t_max_and_nan_miss() {
        let d = at_origin();
        let in_plane = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        assert!(d.intersect(&in_plane, f32::INFINITY).is_none());
        let away = Ray::new(Vec3::new(0.0, 0.0, 1.0), Vec3::Z);
        assert!(d.intersect(&away, f32::INFINITY).is_none());
        let toward = Ray::new(Vec3::new(0.0, 0.0, 1.0), -Vec3::Z);
        assert!(d.intersect(&toward, 1.0).is_none());
        assert!(d.intersect(&toward, 1.01).is_some());
        let nan = Ray {
            origin: Vec3::new(f32::NAN, 0.0, 1.0),
            dir: -Vec3::Z,
        };
        assert!(d.intersect(&nan, f32::INFINITY).is_none());
        assert!(d.intersect(&toward, f32::NAN).is_none());
    }

    #[test]
    fn tilted_disc_distance_and_radius() {
        let n = Vec3::new(1.0, 1.0, 0.0).normalize();
        let d = Disc::new(1.0, Vec3::new(3.0, 3.0, 0.0), n).unwrap();
        // Meets the plane x + y = 6 at (3, 3, 0.9): 0.9 from the centre.
        let dir = Vec3::new(1.0, 1.0, 0.3);
        let r = Ray::new(Vec3::ZERO, dir);
        let h = d.intersect(&r, f32::INFINITY).unwrap();
        let target = Vec3::new(3.0, 3.0, 0.9);
        assert!((h.t - target.length()).abs() < 1e-5);
        let s = d.surface(&r, &h);
        assert!((s.point - target).length() < 1e-5);
        assert!((s.geometric_normal - n).length() < 1e-6);
        // Along the diagonal it meets the plane at (3, 3, 3): 3 away.
        let wide = Ray::new(Vec3::ZERO, Vec3::ONE);
        assert!(d.intersect(&wide, f32::INFINITY).is_none());
    }

    #[test]
    fn uv_of_a_disc_at_the_origin() {
        let d = at_origin();
        // v: distance over radius; u: a quarter turn per quadrant from +x
        // towards +y.
        assert!(close2(uv_below(&d, 1.0, 0.0), Vec2::new(0.0, 0.5)));
        assert!(close2(uv_below(&d, 0.0, 2.0), Vec2::new(0.25, 1.0)));
        assert!(close2(uv_below(&d, -1.0, 0.0), Vec2::new(0.5, 0.5)));
        assert!(close2(uv_below(&d, 0.0, -1.5), Vec2::new(0.75, 0.75)));
        assert!(close2(
            uv_below(&d, 1.0, -1.0),
            Vec2::new(0.875, 2f32.sqrt() / 2.0)
        ));
        // The centre: (0, 0).
        assert_eq!(uv_below(&d, 0.0, 0.0), Vec2::ZERO);
    }

    #[test]
    fn uv_directions_follow_u_and_v() {
        let d = at_origin();
        let p = Vec3::new(1.0, 1.0, 0.0);
        let (uv, dpdu, dpdv) = d.uv_at(p);
        let h = 1e-3;
        let (uv_u, _, _) = d.uv_at(p + dpdu * h);
        let (uv_v, _, _) = d.uv_at(p + dpdv * h);
        // Moving along dpdu changes u by about h, v hardly; and vice versa.
        assert!(((uv_u.x - uv.x) / h - 1.0).abs() < 1e-2 && (uv_u.y - uv.y).abs() < 1e-4);
        assert!(((uv_v.y - uv.y) / h - 1.0).abs() < 1e-2 && (uv_v.x - uv.x).abs() < 1e-4);
        // Facing down, u still turns counter-clockwise seen from +z.
        let down = Disc::new(2.0, Vec3::ZERO, -Vec3::Z).unwrap();
        let (_, dpdu_down, _) = down.uv_at(p);
        assert!((dpdu_down - dpdu).length() < 1e-6);
        // At the centre the frame is finite and in the plane.
        let (_, cu, cv) = d.uv_at(Vec3::ZERO);
        assert!(cu.is_finite() && cv.is_finite() && cu.z == 0.0 && cv.z == 0.0);
        assert!(cu.length() > 0.0 && cv.length() > 0.0);
    }

    #[test]
    fn uv_of_an_off_centre_disc_uses_absolute_coordinates() {
        // Rayshade's quirk (checked by rendering): x and y are the point's
        // own, dist is from the disc's centre.
        let d = Disc::new(1.0, Vec3::new(5.0, 0.0, 0.0), Vec3::Z).unwrap();
        // x/dist = 5.5/0.5 > 1: u = ½.
        assert!(close2(uv_below(&d, 5.5, 0.0), Vec2::new(0.5, 0.5)));
        assert!(close2(uv_below(&d, 5.5, -0.0001), Vec2::new(0.5, 0.5)));
        // x/dist = 5/1 > 1 at the rim straight up from the centre.
        assert!(close2(uv_below(&d, 5.0, 1.0), Vec2::new(0.5, 1.0)));
        // A disc centred off the origin in z only is still a true angle.
        let lifted = Disc::new(1.0, Vec3::new(0.0, 0.0, 3.0), Vec3::Z).unwrap();
        assert!(close2(uv_below(&lifted, 0.0, 0.5), Vec2::new(0.25, 0.5)));
        // Within range of acos the formula is used as it stands: at
        // (0.1, 0.1) on a disc centred at (0.1, 0.6), dist = 0.5 and
        // x/dist = 0.2, with y > 0.
        let near = Disc::new(1.0, Vec3::new(0.1, 0.6, 0.0), Vec3::Z).unwrap();
        let uv = uv_below(&near, 0.1, 0.1);
        assert!(close2(uv, Vec2::new(0.2f32.acos() / TAU, 0.5)), "{uv:?}");
        let below_axis = Disc::new(1.0, Vec3::new(0.1, -0.6, 0.0), Vec3::Z).unwrap();
        let uv = uv_below(&below_axis, 0.1, -0.1);
        assert!(
            close2(uv, Vec2::new(1.0 - 0.2f32.acos() / TAU, 0.5)),
            "{uv:?}"
        );
    }

    #[test]
    fn bounds_are_tight() {
        let d = Disc::new(2.0, Vec3::new(1.0, 2.0, 3.0), Vec3::Z).unwrap();
        let b = d.bounds();
        assert_eq!(b.min, Vec3::new(-1.0, 0.0, 3.0));
        assert_eq!(b.max, Vec3::new(3.0, 4.0, 3.0));
        let n = Vec3::new(1.0, 0.0, 1.0).normalize();
        let tilted = Disc::new(1.0, Vec3::ZERO, n).unwrap();
        let b = tilted.bounds();
        let s = std::f32::consts::FRAC_1_SQRT_2;
        assert!((b.max - Vec3::new(s, 1.0, s)).abs().max_element() < 1e-6);
        assert!((b.min + Vec3::new(s, 1.0, s)).abs().max_element() < 1e-6);
        // And it holds the rim.
        let e1 = Vec3::Y;
        let e2 = n.cross(e1);
        for i in 0..64 {
            let a = i as f32 * TAU / 64.0;
            let p = (e1 * a.cos() + e2 * a.sin()) * tilted.radius();
            assert!(
                p.cmpge(b.min - 1e-6).all() && p.cmple(b.max + 1e-6).all(),
                "{p:?}"
            );
        }
    }
}
