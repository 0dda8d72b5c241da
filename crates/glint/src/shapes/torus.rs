//! Torus (Rayshade `torus`, spec 11.2): a circle of radius r (the tube)
//! swept around an axis at distance R. In the torus's own frame (axis as
//! z) the surface is `(|p|² + R² − r²)² = 4R²(x² + y²)`, and a ray turns it
//! into a quartic in the distance, solved in `f64` by `polynomial`.
//!
//! The quartic's terms grow with the fourth power of the origin's distance
//! and then nearly cancel, so (as for the sphere and cone) it is formed from
//! the point of the ray nearest the centre, in units of R + r: that point is
//! inside the torus's bounding sphere whenever the ray can hit, and the
//! coefficients stay of order one for grazing and far-away rays alike.

use super::axis_frame::{axis_frame, turn_around};
use super::polynomial::quartic_roots;
use super::primitive::{InsideTest, PrimHit, Primitive, SurfaceInteraction};
use crate::math::{Aabb, Ray, Vec3};
use glam::{DVec3, Vec2};
use std::f64::consts::TAU;

/// Rayshade's EPS: smaller radii make the torus degenerate.
const MIN_RADIUS: f32 = 1e-5;

/// A circle of radius `tube_radius` swept around the axis through `centre`
/// at distance `swept_radius`; a closed solid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus {
    centre: Vec3,
    /// Unit axis.
    axis: Vec3,
    /// The axis as given: `local` is worked out from it in f64, so a scene
    /// writer needs it (not the rounded unit axis) to make the same torus.
    given_axis: Vec3,
    swept_radius: f32,
    tube_radius: f32,
    /// Where u = 0 and u = ¼ (`axis_frame`), for `turn_around`.
    frame: (Vec3, Vec3),
    /// The frame again, made orthonormal in `f64`: the local coordinates
    /// the quartic is formed in.
    local: [DVec3; 3],
}

impl Torus {
    /// `None` when a radius is below Rayshade's EPS, the axis is zero, or
    /// anything is not finite (Rayshade drops such a torus).
    pub fn new(centre: Vec3, axis: Vec3, swept_radius: f32, tube_radius: f32) -> Option<Torus> {
        if !(centre.is_finite() && axis.is_finite()) {
            return None;
        }
        // Written so that NaN fails too.
        let sized = swept_radius >= MIN_RADIUS && tube_radius >= MIN_RADIUS;
        if !(sized && (swept_radius + tube_radius).is_finite()) {
            return None;
        }
        // Normalised in f64 so that tiny axes do not underflow.
        let a = axis.as_dvec3();
        let len = a.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let a = a / len;
        let unit = a.as_vec3();
        let frame = axis_frame(unit);
        let x = frame.0.as_dvec3();
        let x = (x - a * x.dot(a)).normalize();
        let y = a.cross(x);
        Some(Torus {
            centre,
            axis: unit,
            given_axis: axis,
            swept_radius,
            tube_radius,
            frame,
            local: [x, y, a],
        })
    }

    pub fn centre(&self) -> Vec3 {
        self.centre
    }

    pub fn axis(&self) -> Vec3 {
        self.axis
    }

    /// The axis exactly as passed to `new` (any length).
    pub fn given_axis(&self) -> Vec3 {
        self.given_axis
    }

    pub fn swept_radius(&self) -> f32 {
        self.swept_radius
    }

    pub fn tube_radius(&self) -> f32 {
        self.tube_radius
    }

    fn local_of(&self, v: DVec3) -> DVec3 {
        let [x, y, a] = self.local;
        DVec3::new(v.dot(x), v.dot(y), v.dot(a))
    }

    fn world_of(&self, v: DVec3) -> DVec3 {
        let [x, y, a] = self.local;
        x * v.x + y * v.y + a * v.z
    }

    /// The hit moved onto the tube, and its normal; what uv is made from.
    fn tube_point(&self, ray: &Ray, hit: &PrimHit) -> TubePoint {
        let big = self.swept_radius as f64;
        let small = self.tube_radius as f64;
        let p = ray.origin.as_dvec3() + ray.dir.as_dvec3() * hit.t as f64 - self.centre.as_dvec3();
        let local = self.local_of(p);
        let rho = local.x.hypot(local.y);
        // The direction from the axis towards the point; on the axis itself
        // (a tube wider than the hole) every direction is nearest, take u = 0.
        let radial = if rho > 0.0 {
            DVec3::new(local.x / rho, local.y / rho, 0.0)
        } else {
            DVec3::X
        };
        let from_circle = local - radial * big;
        let n = from_circle.try_normalize().unwrap_or(radial);
        // Projected onto the tube, so that secondary rays start on it.
        let on_tube = radial * big + n * small;
        TubePoint {
            radial,
            n,
            on_tube,
            point: (self.world_of(on_tube) + self.centre.as_dvec3()).as_vec3(),
            normal: self.world_of(n).normalize_or(DVec3::Z).as_vec3(),
        }
    }
}

/// A hit on the torus in its own frame (radial direction, unit normal,
/// point on the tube) and in the world's.
struct TubePoint {
    radial: DVec3,
    n: DVec3,
    on_tube: DVec3,
    point: Vec3,
    normal: Vec3,
}

impl Primitive for Torus {
    /// The torus is the tube's centre circle grown by r in every direction,
    /// so along world axis i it reaches R·sqrt(1 − aᵢ²) + r from the centre
    /// (the circle's own reach, plus r): exact, and never more than the
    /// looser disc-slab bound (R + r)·sqrt(1 − aᵢ²) + r·|aᵢ|.
    fn bounds(&self) -> Aabb {
        let a = self.axis.as_dvec3();
        let (big, small) = (self.swept_radius as f64, self.tube_radius as f64);
        let reach = (DVec3::ONE - a * a).max(DVec3::ZERO).powf(0.5) * big + DVec3::splat(small);
        // A little slack so that rounding to f32 never cuts the surface.
        let c = self.centre.as_dvec3();
        let pad = (c.abs() + reach) * 1e-6;
        Aabb::new((c - reach - pad).as_vec3(), (c + reach + pad).as_vec3())
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        let big = self.swept_radius as f64;
        let small = self.tube_radius as f64;
        let unit = big + small;
        let dir = ray.dir.as_dvec3();
        let dd = dir.length_squared();
        if !(dd > 0.0 && dd.is_finite()) {
            return None;
        }
        let o = ray.origin.as_dvec3() - self.centre.as_dvec3();
        let shift = -o.dot(dir) / dd;
        // In units of R + r from here on, so that R' + r' = 1.
        let near = self.local_of(o + dir * shift) / unit;
        let in_reach = near.length_squared() <= 1.0;
        if !in_reach {
            // Outside the bounding sphere (or NaN): no hit.
            return None;
        }
        let d = self.local_of(dir);
        let (big, small) = (big / unit, small / unit);
        // Substituting p = near + τ·d into (|p|² + R² − r²)² − 4R²(x² + y²):
        let dd = d.length_squared();
        let od = near.dot(d);
        let k = near.length_squared() + big * big - small * small;
        let r4 = 4.0 * big * big;
        let d_xy = d.x * d.x + d.y * d.y;
        let od_xy = near.x * d.x + near.y * d.y;
        let o_xy = near.x * near.x + near.y * near.y;
        let roots = quartic_roots(
            dd * dd,
            4.0 * dd * od,
            2.0 * dd * k + 4.0 * od * od - r4 * d_xy,
            4.0 * od * k - 2.0 * r4 * od_xy,
            k * k - r4 * o_xy,
        );
        // The quartic is the product of (ρ − R)² + z² − r², the tube, and
        // (ρ + R)² + z² − r², which vanishes only when r > R: on the lemon
        // that the tube's far side sweeps inside the solid. Those roots are
        // not the solid's surface.
        let spindle = small > big;
        let on_tube = |tau: f64| {
            let p = near + d * tau;
            let rho = p.x.hypot(p.y);
            let rest = p.z * p.z - small * small;
            ((rho - big).powi(2) + rest).abs() <= ((rho + big).powi(2) + rest).abs()
        };
        let first = roots.iter().find_map(|tau| {
            let t = (shift + tau * unit) as f32;
            (t > 0.0 && t < t_max && (!spindle || on_tube(tau))).then(|| PrimHit::at(t))
        });
        first
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let small = self.tube_radius as f64;
        let TubePoint {
            radial,
            n,
            on_tube,
            point,
            normal,
        } = self.tube_point(ray, hit);

        let u = turn_around(self.world_of(on_tube).as_vec3(), self.frame);
        // With α = 2πv the tube is ρ = R − r·cos α, z = −r·sin α, so the
        // normal is (−cos α along the radial, −sin α along the axis).
        let (n_rad, n_ax) = (n.x * radial.x + n.y * radial.y, n.z);
        let below = (-n_rad).clamp(-1.0, 1.0).acos() / TAU;
        let v = if n_ax > 0.0 { 1.0 - below } else { below };
        let around = DVec3::new(-radial.y, radial.x, 0.0);
        let dpdu = around * (TAU * on_tube.x.hypot(on_tube.y));
        let dpdv = (radial * -n_ax + DVec3::Z * n_rad) * (TAU * small);
        SurfaceInteraction {
            point,
            geometric_normal: normal,
            shading_normal: normal,
            uv: Vec2::new(u, v as f32),
            dpdu: self.world_of(dpdu).as_vec3(),
            dpdv: self.world_of(dpdv).as_vec3(),
        }
    }

    fn surface_without_uv(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let t = self.tube_point(ray, hit);
        SurfaceInteraction::flat(t.point, t.normal)
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn inside_test(&self) -> InsideTest {
        InsideTest::Normal
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R = 2, r = 0.5 around +z through the origin.
    fn ring() -> Torus {
        Torus::new(Vec3::ZERO, Vec3::Z, 2.0, 0.5).unwrap()
    }

    /// Signed distance from `p` to the torus's surface, in f64.
    fn distance(t: &Torus, p: DVec3) -> f64 {
        let q = t.local_of(p - t.centre.as_dvec3());
        let rho = q.x.hypot(q.y);
        (rho - t.swept_radius as f64).hypot(q.z) - t.tube_radius as f64
    }

    /// The nearest point of the tube's centre circle to `p`.
    fn circle_point(t: &Torus, p: Vec3) -> Vec3 {
        let q = p - t.centre;
        let flat = q - t.axis * q.dot(t.axis);
        t.centre + flat.normalize() * t.swept_radius
    }

    fn hit(t: &Torus, r: &Ray) -> Option<(f32, SurfaceInteraction)> {
        let h = t.intersect(r, f32::INFINITY)?;
        Some((h.t, t.surface(r, &h)))
    }

    /// Distance to the first surface crossing by sphere tracing in f64: an
    /// independent reference (it never steps past the surface), refined by
    /// bisection once close.
    fn traced(t: &Torus, r: &Ray, t_max: f64) -> Option<f64> {
        let o = r.origin.as_dvec3();
        let d = r.dir.as_dvec3();
        let mut s = 0.0;
        let inside = distance(t, o) < 0.0;
        for _ in 0..100_000 {
            let dist = distance(t, o + d * s);
            if (dist < 0.0) != inside {
                break;
            }
            if dist.abs() < 1e-9 {
                break;
            }
            s += dist.abs().max(1e-7);
            if s > t_max {
                return None;
            }
        }
        let (mut lo, mut hi) = ((s - 1e-6).max(0.0), s + 1e-6);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if (distance(t, o + d * mid) < 0.0) == inside {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    #[test]
    fn degenerate_parameters_are_refused() {
        assert!(Torus::new(Vec3::ZERO, Vec3::ZERO, 2.0, 0.5).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::Z, 2.0, 1e-6).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::Z, 0.0, 0.5).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::Z, -2.0, 0.5).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::Z, f32::NAN, 0.5).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::Z, f32::INFINITY, 0.5).is_none());
        assert!(Torus::new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::Z, 2.0, 0.5).is_none());
        assert!(Torus::new(Vec3::ZERO, Vec3::new(0.0, f32::INFINITY, 0.0), 2.0, 0.5).is_none());
        // A tiny but nonzero axis is only a direction.
        let t = Torus::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1e-30), 2.0, 0.5).unwrap();
        assert_eq!(t.axis(), Vec3::Z);
        assert!(t.is_closed() && t.inside_test() == InsideTest::Normal);
    }

    #[test]
    fn ray_along_the_axis_passes_through_the_hole() {
        let t = ring();
        assert!(t
            .intersect(&Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z), f32::INFINITY)
            .is_none());
        assert!(t
            .intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z), f32::INFINITY)
            .is_none());
    }

    #[test]
    fn ray_through_both_tubes_gives_the_nearest_of_four_crossings() {
        let t = ring();
        // Crossings at x = −2.5, −1.5, 1.5, 2.5.
        let r = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        let (d, s) = hit(&t, &r).unwrap();
        assert!((d - 2.5).abs() < 1e-6, "{d}");
        assert!((s.point - Vec3::new(-2.5, 0.0, 0.0)).length() < 1e-6);
        assert!((s.geometric_normal + Vec3::X).length() < 1e-6);
        // From the hole: the inner wall of the far tube.
        let r = Ray::new(Vec3::new(-1.0, 0.0, 0.0), Vec3::X);
        assert!((t.intersect(&r, f32::INFINITY).unwrap().t - 2.5).abs() < 1e-6);
        // t_max between crossings cuts the later ones off.
        let r = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        assert!(t.intersect(&r, 2.4).is_none());
        assert!(t.intersect(&r, 2.6).is_some());
        // Pointing away.
        assert!(t
            .intersect(
                &Ray::new(Vec3::new(-5.0, 0.0, 0.0), -Vec3::X),
                f32::INFINITY
            )
            .is_none());
    }

    #[test]
    fn from_inside_the_tube_the_far_wall_faces_along_the_ray() {
        let t = ring();
        let r = Ray::new(Vec3::new(2.0, 0.0, 0.0), Vec3::X);
        let (d, s) = hit(&t, &r).unwrap();
        assert!((d - 0.5).abs() < 1e-6, "{d}");
        assert!((s.geometric_normal - Vec3::X).length() < 1e-6);
        // Slanting up and out: leaves at distance r from the circle.
        let dir = Vec3::new(0.6, 0.0, 0.8);
        let r = Ray::new(Vec3::new(2.0, 0.0, 0.0), dir);
        let (d, s) = hit(&t, &r).unwrap();
        assert!((d - 0.5).abs() < 1e-6, "{d}");
        assert!((s.geometric_normal - dir).length() < 1e-6);
        assert!(s.geometric_normal.dot(r.dir) > 0.0);
    }

    #[test]
    fn grazing_the_top_of_the_tube() {
        let t = ring();
        for delta in [1e-3f32, 1e-4] {
            // Just below the tangent line z = r: two close crossings near
            // x = −R ∓ sqrt(r² − z²).
            let z = 0.5 - delta;
            let r = Ray::new(Vec3::new(-5.0, 0.0, z), Vec3::X);
            let (d, s) = hit(&t, &r).unwrap();
            let half = (0.25 - (z as f64).powi(2)).sqrt();
            let want = 5.0 - 2.0 - half;
            assert!((d as f64 - want).abs() < 1e-4, "{delta}: {d} vs {want}");
            assert!(s.geometric_normal.z > 0.9);
            // Just above: nothing.
            let r = Ray::new(Vec3::new(-5.0, 0.0, 0.5 + delta), Vec3::X);
            assert!(t.intersect(&r, f32::INFINITY).is_none(), "{delta}");
        }
        // Tangent to the top circle off the plane of the axis.
        let r = Ray::new(Vec3::new(-5.0, 2.0, 0.5 - 1e-4), Vec3::X);
        let d = t.intersect(&r, f32::INFINITY).unwrap().t as f64;
        let want = traced(&t, &r, 10.0).unwrap();
        assert!((d - want).abs() < 1e-4, "{d} vs {want}");
        assert!(t
            .intersect(
                &Ray::new(Vec3::new(-5.0, 2.0, 0.5 + 1e-4), Vec3::X),
                f32::INFINITY
            )
            .is_none());
    }

    #[test]
    fn a_ray_from_far_away_keeps_its_digits() {
        let t = Torus::new(
            Vec3::new(1.0, -2.0, 0.5),
            Vec3::new(0.2, 0.3, 1.0),
            2.0,
            0.25,
        )
        .unwrap();
        let (x, y) = t.frame;
        let a = t.axis();
        // Points on the tube (angle around the axis, angle around the tube)
        // seen from far away on their outward side.
        for (around, tube, from) in [
            (0.3f32, 0.2f32, Vec3::new(1e4, 3e3, 2e3)),
            (2.0, 1.4, Vec3::new(-7e3, 1e2, 7e3)),
            (4.0, -1.2, Vec3::new(0.0, -3e3, -1e4)),
        ] {
            let e = x * around.cos() + y * around.sin();
            let n = e * tube.cos() + a * tube.sin();
            let aim = t.centre() + e * 2.0 + n * 0.25;
            assert!((from - aim).dot(n) > 0.0);
            let r = Ray::new(from, aim - from);
            let d = t.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
            let want = traced(&t, &r, 2e4);
            let (Some(d), Some(want)) = (d, want) else {
                panic!("{from:?}: {d:?} vs {want:?}");
            };
            assert!(((d - want) / want).abs() < 1e-5, "{d} vs {want}");
            let s = t.surface(&r, &t.intersect(&r, f32::INFINITY).unwrap());
            assert!(distance(&t, s.point.as_dvec3()).abs() < 1e-5);
        }
        // A tilted torus grazed from 10⁷ away: the rays run along x, which
        // is perpendicular to the axis, at height r ∓ 10⁻³ above the
        // mid-plane and R from the axis (tangent to the top circle).
        let (sin, cos) = (0.6f64, 0.8f64);
        let a = Vec3::new(0.0, sin as f32, cos as f32);
        let t = Torus::new(Vec3::ZERO, a, 2.0, 0.5).unwrap();
        for (height, hits) in [(0.5 - 1e-3, true), (0.5 + 1e-3, false)] {
            let (y, z) = (height * sin + 2.0 * cos, height * cos - 2.0 * sin);
            let r = Ray::new(Vec3::new(-1e7, y as f32, z as f32), Vec3::X);
            let got = t.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
            // From the f32 origin actually used.
            let o = r.origin.as_dvec3();
            let a = a.as_dvec3().normalize();
            let h = o.dot(a);
            let q = (o - a * h - DVec3::X * o.x).length();
            let w = (0.25 - h * h).sqrt();
            let want = -o.x - ((2.0 + w).powi(2) - q * q).sqrt();
            if hits {
                let d = got.unwrap();
                assert!((d - want).abs() <= 1e-7 * want, "{d} vs {want}");
            } else {
                assert!(got.is_none() && want.is_nan(), "{got:?}");
            }
        }
        // Farther, in general directions: an f32 origin there cannot aim
        // exactly, so a fat tube is aimed at and the reference follows the
        // ray actually given.
        let t = Torus::new(
            Vec3::new(0.5, 1.0, -0.5),
            Vec3::new(-0.4, 0.2, 1.0),
            2.0,
            1.0,
        )
        .unwrap();
        let (x, y) = t.frame;
        let mut hits = 0;
        for far in [1e5f32, 1e7] {
            for k in 0..6 {
                let a = k as f32 * 1.1;
                let aim = t.centre() + (x * a.cos() + y * a.sin()) * 2.0;
                let away = Vec3::new(a.sin(), 0.7 * a.cos(), 0.5 - 0.2 * k as f32).normalize();
                let r = Ray::new(aim + away * far, -away);
                let got = t.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
                match (got, traced(&t, &r, 2.0 * far as f64)) {
                    (Some(d), Some(w)) => {
                        assert!(((d - w) / w).abs() < 1e-7, "{far} {k}: {d} vs {w}");
                        hits += 1;
                    }
                    (None, None) => {}
                    (d, w) => panic!("{far} {k}: {d:?} vs {w:?}"),
                }
            }
        }
        assert!(hits >= 8, "{hits}");
    }

    #[test]
    fn grazing_from_far_away() {
        // The ray's quartic about its own origin would have terms of order
        // (10⁶)⁴ cancelling down to the tube's size.
        let t = ring();
        for far in [1e4f32, 1e6] {
            for (y, z) in [(0.0f32, 0.5 - 1e-3), (1.0, 0.5 - 1e-3), (0.0, 0.5 - 1e-4)] {
                let r = Ray::new(Vec3::new(-far, y, z), Vec3::X);
                let d = t.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
                let rho = 2.0 + (0.25 - (z as f64).powi(2)).sqrt();
                let want = far as f64 - (rho * rho - (y as f64).powi(2)).sqrt();
                let d = d.unwrap_or_else(|| panic!("{far} {y} {z}: missed"));
                assert!(
                    (d - want).abs() <= 1e-7 * want,
                    "{far} {y} {z}: {d} vs {want}"
                );
                let above = Ray::new(Vec3::new(-far, y, 0.5 + (0.5 - z)), Vec3::X);
                assert!(
                    t.intersect(&above, f32::INFINITY).is_none(),
                    "{far} {y} {z}"
                );
            }
        }
    }

    #[test]
    fn torus_about_x() {
        let c = Vec3::new(1.0, 2.0, 3.0);
        let t = Torus::new(c, Vec3::X, 2.0, 0.5).unwrap();
        // The ring lies in the plane x = 1: the axis runs through the hole.
        assert!(t
            .intersect(&Ray::new(c - Vec3::X * 5.0, Vec3::X), f32::INFINITY)
            .is_none());
        let r = Ray::new(c + Vec3::Z * 10.0, -Vec3::Z);
        let (d, s) = hit(&t, &r).unwrap();
        assert!((d - 7.5).abs() < 1e-5, "{d}");
        assert!((s.geometric_normal - Vec3::Z).length() < 1e-5);
        // Rayshade's frame for +x puts u = 0 along −z: this is u = ½, on
        // the outermost circle (v = ½).
        assert!((s.uv - Vec2::new(0.5, 0.5)).length() < 1e-5, "{:?}", s.uv);
        // Hitting the tube's top (the +x side) from beyond.
        let r = Ray::new(c + Vec3::new(5.0, 2.0, 0.0), -Vec3::X);
        let (d, s) = hit(&t, &r).unwrap();
        assert!((d - 4.5).abs() < 1e-5, "{d}");
        assert!((s.uv - Vec2::new(0.25, 0.75)).length() < 1e-5, "{:?}", s.uv);
    }

    #[test]
    fn uv_landmarks() {
        let t = ring();
        let cases = [
            // (origin, direction, u, v)
            (Vec3::ZERO, Vec3::X, 0.0, 0.0), // innermost
            (Vec3::new(2.0, 0.0, -5.0), Vec3::Z, 0.0, 0.25), // underneath
            (Vec3::new(5.0, 0.0, 0.0), -Vec3::X, 0.0, 0.5), // outermost
            (Vec3::new(2.0, 0.0, 5.0), -Vec3::Z, 0.0, 0.75), // on top
            (Vec3::new(0.0, 5.0, 0.0), -Vec3::Y, 0.25, 0.5),
            (Vec3::new(-5.0, 0.0, 0.0), Vec3::X, 0.5, 0.5),
            (Vec3::new(0.0, -2.0, 5.0), -Vec3::Z, 0.75, 0.75),
        ];
        for (o, dir, u, v) in cases {
            let r = Ray::new(o, dir);
            let (_, s) = hit(&t, &r).unwrap();
            assert!(
                (s.uv - Vec2::new(u, v)).length() < 1e-6,
                "{o:?}: {:?}",
                s.uv
            );
        }
    }

    #[test]
    fn uv_derivatives_follow_the_surface() {
        let t = Torus::new(
            Vec3::new(0.5, 0.0, -1.0),
            Vec3::new(1.0, -1.0, 2.0),
            1.5,
            0.4,
        )
        .unwrap();
        // Finite differences of the point's (u, v) along dpdu and dpdv:
        // moving by ε·dpdu changes u by ε and v by nothing.
        let eps = 1e-4f32;
        let mut checked = 0;
        for i in 0..40 {
            let a = i as f32 * 0.37;
            let o = Vec3::new(5.0 * a.cos(), 5.0 * a.sin(), 2.0 * (a * 1.7).sin());
            let r = Ray::new(o, t.centre() + Vec3::new(0.3 * a.sin(), 0.1, 0.2) - o);
            let Some((_, s)) = hit(&t, &r) else { continue };
            let n = s.geometric_normal;
            assert!(s.dpdu.dot(n).abs() < 1e-4 && s.dpdv.dot(n).abs() < 1e-4);
            // Right-handed with the outward normal.
            assert!(s.dpdu.cross(s.dpdv).normalize().dot(n) > 0.999);
            for (step, du, dv) in [(s.dpdu, eps, 0.0), (s.dpdv, 0.0, eps)] {
                // Back onto the surface along the normal, then read its uv.
                let q = s.point + step * eps;
                let probe = Ray::new(q + n * 0.01, -n);
                let Some((_, s2)) = hit(&t, &probe) else {
                    continue;
                };
                let wrap = |x: f32| x - x.round();
                assert!(
                    (wrap(s2.uv.x - s.uv.x) - du).abs() < 2e-5,
                    "{:?} {:?}",
                    s.uv,
                    s2.uv
                );
                assert!(
                    (wrap(s2.uv.y - s.uv.y) - dv).abs() < 2e-5,
                    "{:?} {:?}",
                    s.uv,
                    s2.uv
                );
            }
            checked += 1;
        }
        assert!(checked >= 15, "{checked}");
    }

    #[test]
    fn normals_are_unit_and_outward_and_hits_are_the_first_crossing() {
        let tori = [
            ring(),
            Torus::new(
                Vec3::new(-1.0, 0.5, 2.0),
                Vec3::new(0.3, -0.8, 0.5),
                1.0,
                0.3,
            )
            .unwrap(),
            // A tube wider than the hole (self-intersecting).
            Torus::new(Vec3::ZERO, Vec3::Y, 0.5, 0.8).unwrap(),
        ];
        let mut state = 12345u32;
        let mut next = move || {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (state >> 8) as f32 / (1u32 << 24) as f32
        };
        for t in &tori {
            let mut hits = 0;
            for _ in 0..300 {
                let o = t.centre() + (Vec3::new(next(), next(), next()) - 0.5) * 8.0;
                let aim = t.centre() + (Vec3::new(next(), next(), next()) - 0.5) * 3.0;
                let r = Ray::new(o, aim - o);
                let got = t.intersect(&r, f32::INFINITY);
                let want = traced(t, &r, 20.0);
                match (got, want) {
                    (Some(h), Some(w)) => {
                        assert!((h.t as f64 - w).abs() < 1e-5, "{r:?}: {} vs {w}", h.t);
                        let s = t.surface(&r, &h);
                        let n = s.geometric_normal;
                        assert!((n.length() - 1.0).abs() < 1e-6);
                        assert!(n.dot(s.point - circle_point(t, s.point)) > 0.0);
                        assert!(distance(t, s.point.as_dvec3()).abs() < 1e-5);
                        hits += 1;
                    }
                    (None, None) => {}
                    // Sphere tracing can stall on a near-tangent ray; only a
                    // clear disagreement counts.
                    (g, w) => panic!("{r:?}: {g:?} vs {w:?}"),
                }
            }
            assert!(hits > 50, "{hits}");
        }
    }

    #[test]
    fn bounds_are_tight_around_the_tube() {
        let t = Torus::new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(1.0, 2.0, 2.0), 2.0, 0.5).unwrap();
        let b = t.bounds();
        let (x, y) = t.frame;
        let a = t.axis();
        const TAU32: f32 = std::f32::consts::TAU;
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for i in 0..360 {
            for j in 0..90 {
                let (th, ph) = (i as f32 / 360.0 * TAU32, j as f32 / 90.0 * TAU32);
                let e = x * th.cos() + y * th.sin();
                let p = t.centre() + e * (2.0 + 0.5 * ph.cos()) + a * (0.5 * ph.sin());
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        assert!(
            lo.cmpge(b.min).all() && hi.cmple(b.max).all(),
            "{b:?} {lo:?} {hi:?}"
        );
        assert!((lo - b.min).abs().max_element() < 2e-3, "{b:?} {lo:?}");
        assert!((hi - b.max).abs().max_element() < 2e-3, "{b:?} {hi:?}");
        // Axis along z: the extremes are exact and must be inside.
        let b = ring().bounds();
        assert!(b.max.cmpge(Vec3::new(2.5, 2.5, 0.5)).all(), "{b:?}");
        assert!(b.min.cmple(Vec3::new(-2.5, -2.5, -0.5)).all(), "{b:?}");
        assert!(
            (b.max - Vec3::new(2.5, 2.5, 0.5)).max_element() < 1e-5,
            "{b:?}"
        );
    }

    #[test]
    fn odd_rays_miss_without_panicking() {
        let t = ring();
        let nan = Ray {
            origin: Vec3::new(f32::NAN, 0.0, 0.0),
            dir: Vec3::X,
        };
        assert!(t.intersect(&nan, f32::INFINITY).is_none());
        let zero = Ray {
            origin: Vec3::new(-5.0, 0.0, 0.0),
            dir: Vec3::ZERO,
        };
        assert!(t.intersect(&zero, f32::INFINITY).is_none());
        let r = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        assert!(t.intersect(&r, f32::NAN).is_none());
        assert!(t.intersect(&r, 0.0).is_none());
    }
}
