//! Hyperboloid of one sheet of revolution between two parallel end circles,
//! open (no caps): a glint extension to Rayshade's primitives, from Real3d's
//! list of primitives. With `s` the distance along the axis from the bottom
//! end, its radius is ρ(s)² = w² + k·(s − s0)², narrowest (the waist, radius
//! w) at s0.
//!
//! Given both end radii and the waist radius, the end conditions ρ(0) = r_b
//! and ρ(L) = r_t leave two solutions: √k·L = A + B with the waist between
//! the ends, or √k·L = |A − B| with it beyond the narrower end, where
//! A = √(r_b² − w²) and B = √(r_t² − w²). glint always takes the first: the
//! waist radius is the narrowest radius of the piece drawn, as the word
//! says, at s0 = L·A/(A + B), and it reaches an end exactly when w equals
//! that end's radius. With w = r_b = r_t the piece is the cylinder of that
//! radius (k = 0), the limit of the family as the waist widens.
//!
//! The ray is substituted into the quadric in f64, from the point of the ray
//! nearest the middle of the piece (as in `cone.rs`), and the near root is
//! taken as c/q with q = −(b + sign(b)·√disc)/2 (the precision-preserving
//! form used by `sphere.rs`), so that neither root loses its digits to
//! cancellation. u is the angle around the axis in Rayshade's frame
//! (`axis_frame`, as the cylinder measures it), v = s/L.

use super::axis_frame::{axis_frame, turn_around};
use super::extent::Extent;
use super::primitive::{PrimHit, Primitive, SurfaceInteraction};
use crate::math::{Aabb, Ray, Vec3};
use glam::{DVec3, Vec2};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hyperboloid {
    pub bottom: Vec3,
    pub bottom_radius: f32,
    pub top: Vec3,
    pub top_radius: f32,
    pub waist_radius: f32,
    /// Unit axis from bottom to top.
    axis: Vec3,
    /// Rayshade's frame for u around the axis.
    frame: (Vec3, Vec3),
    /// The same in f64 for the intersection.
    bottom64: DVec3,
    axis64: DVec3,
    length: f64,
    /// ρ(s)² = w² + k·(s − s0)².
    k: f64,
    s0: f64,
}

impl Hyperboloid {
    /// The piece with radius `bottom_radius` at `bottom`, `top_radius` at
    /// `top` and `waist_radius` at its narrowest, between the ends. `None`
    /// unless every value is finite, the ends differ, and
    /// 0 < waist_radius ≤ min(bottom_radius, top_radius). Equal radii all
    /// round give a cylinder.
    pub fn new(
        bottom_radius: f32,
        bottom: Vec3,
        top_radius: f32,
        top: Vec3,
        waist_radius: f32,
    ) -> Option<Hyperboloid> {
        let finite = bottom.is_finite()
            && top.is_finite()
            && [bottom_radius, top_radius, waist_radius]
                .iter()
                .all(|r| r.is_finite());
        if !finite {
            return None;
        }
        let (rb, rt, w) = (bottom_radius as f64, top_radius as f64, waist_radius as f64);
        if !(w > 0.0 && w <= rb.min(rt)) {
            return None;
        }
        let (bottom64, top64) = (bottom.as_dvec3(), top.as_dvec3());
        let length = (top64 - bottom64).length();
        if !(length > 0.0 && length.is_finite()) {
            return None;
        }
        let axis64 = (top64 - bottom64) / length;
        let axis = axis64.as_vec3();
        if !axis.is_finite() || axis == Vec3::ZERO {
            return None;
        }
        // Squares of f32 values are exact in f64, so w ≤ r gives r² − w² ≥ 0.
        let a = (rb * rb - w * w).sqrt();
        let b = (rt * rt - w * w).sqrt();
        let (k, s0) = if a + b > 0.0 {
            let root_k = (a + b) / length;
            (root_k * root_k, a / root_k)
        } else {
            (0.0, 0.5 * length)
        };
        if !(k.is_finite() && s0.is_finite()) {
            return None;
        }
        Some(Hyperboloid {
            bottom,
            bottom_radius,
            top,
            top_radius,
            waist_radius,
            axis,
            frame: axis_frame(axis),
            bottom64,
            axis64,
            length,
            k,
            s0,
        })
    }

    /// Where the waist lies along the axis, as a fraction of the length
    /// from the bottom (0 ..= 1).
    pub fn waist_position(&self) -> f32 {
        (self.s0 / self.length) as f32
    }

    /// The radius at distance `s` along the axis from the bottom.
    fn radius_at(&self, s: f64) -> f64 {
        let w = self.waist_radius as f64;
        (w * w + self.k * (s - self.s0) * (s - self.s0)).sqrt()
    }

    /// The extent along unit `n`. The radius is convex in s, so it never
    /// exceeds the straight line between the end radii: the piece lies in
    /// the convex hull of its end discs, whose extremes are on the rims,
    /// which are on the piece. Exact.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        Extent::of_disc(self.bottom, self.axis, self.bottom_radius, n).union(Extent::of_disc(
            self.top,
            self.axis,
            self.top_radius,
            n,
        ))
    }

    /// The nearest distance in `(0, t_max)` at which the ray meets the piece.
    pub fn hit_distance(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let origin = ray.origin.as_dvec3();
        let d = ray.dir.as_dvec3();
        if !(origin.is_finite() && d.is_finite()) {
            return None;
        }
        let w = self.axis64;
        let middle = self.bottom64 + w * (0.5 * self.length);
        // Distances are `shift + t`: from a distant origin the quadratic's
        // terms would be large and nearly cancel.
        let shift = (middle - origin).dot(d);
        let waist = self.bottom64 + w * self.s0;
        let o = origin + d * shift - waist;
        let os = o.dot(w);
        let ds = d.dot(w);
        let o_perp = o - w * os;
        let d_perp = d - w * ds;
        let k = self.k;
        let r2 = self.waist_radius as f64 * self.waist_radius as f64;
        let a = d_perp.length_squared() - k * ds * ds;
        let b = 2.0 * (o_perp.dot(d_perp) - k * os * ds);
        let c = o_perp.length_squared() - k * os * os - r2;
        let disc = b * b - 4.0 * a * c;
        if disc.is_nan() || disc < 0.0 {
            return None;
        }
        // A ray along an asymptote (a = 0) leaves one finite root, c/q; a
        // ray parallel to a cylinder's axis (a = b = 0) none: the infinite
        // and NaN roots fail the checks below.
        let q = -0.5 * (b + disc.sqrt().copysign(b));
        let (mut t0, mut t1) = (q / a, c / q);
        if t1 < t0 {
            std::mem::swap(&mut t0, &mut t1);
        }
        let t_max64 = t_max as f64;
        [t0, t1].into_iter().find_map(|t| {
            let s = os + t * ds + self.s0;
            let total = shift + t;
            let total32 = total as f32;
            ((0.0..=self.length).contains(&s)
                && total > 0.0
                && total < t_max64
                && total32 > 0.0
                && total32 < t_max)
                .then_some(total32)
        })
    }
}

impl Primitive for Hyperboloid {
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
        self.hit_distance(ray, t_max).map(PrimHit::at)
    }

    /// The hit projected back onto the surface; the outward normal is the
    /// quadric's gradient, tilting against the axis where the piece widens.
    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let p = ray.origin.as_dvec3() + ray.dir.as_dvec3() * hit.t as f64;
        let w = self.axis64;
        let q = p - self.bottom64;
        let s = q.dot(w).clamp(0.0, self.length);
        // Off the axis wherever the surface is (ρ ≥ w > 0); the fallback
        // only keeps garbage hits finite.
        let e = (q - w * q.dot(w))
            .try_normalize()
            .unwrap_or(self.frame.0.as_dvec3());
        let rho = self.radius_at(s);
        let slope = self.k * (s - self.s0) / rho;
        let normal = (e - w * slope).normalize().as_vec3();
        let point = (self.bottom64 + w * s + e * rho).as_vec3();
        let e32 = e.as_vec3();
        SurfaceInteraction {
            point,
            geometric_normal: normal,
            shading_normal: normal,
            uv: Vec2::new(turn_around(e32, self.frame), (s / self.length) as f32),
            dpdu: (w.cross(e) * (std::f64::consts::TAU * rho)).as_vec3(),
            dpdv: ((w + e * slope) * self.length).as_vec3(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Radius 2 at z = 0, 3 at z = 4, waist 1.
    fn vase() -> Hyperboloid {
        Hyperboloid::new(2.0, Vec3::ZERO, 3.0, Vec3::new(0.0, 0.0, 4.0), 1.0).unwrap()
    }

    /// A ray from `far` outside, straight at the axis at height `s` of an
    /// axis-aligned (+z, from the origin) piece, from direction angle `a`.
    fn radial(s: f32, a: f32, far: f32) -> Ray {
        let out = Vec3::new(a.cos(), a.sin(), 0.0);
        Ray::new(out * far + Vec3::Z * s, -out)
    }

    fn hit(h: &Hyperboloid, r: &Ray) -> Option<(f32, SurfaceInteraction)> {
        let hit = h.intersect(r, f32::INFINITY)?;
        Some((hit.t, h.surface(r, &hit)))
    }

    #[test]
    fn waist_and_end_circles_lie_where_specified() {
        let h = vase();
        // s0 = L·A/(A + B) with A = √3, B = √8.
        let s0 = 4.0 * 3f32.sqrt() / (3f32.sqrt() + 8f32.sqrt());
        assert!((h.waist_position() * 4.0 - s0).abs() < 1e-6);
        for a in [0.0, 0.7, 2.0, 4.0] {
            for (s, r) in [(s0, 1.0), (0.0, 2.0), (4.0, 3.0)] {
                let (t, surf) = hit(&h, &radial(s, a, 10.0)).unwrap();
                assert!((t - (10.0 - r)).abs() < 2e-6, "s {s}, angle {a}: {t}");
                let radius = Vec2::new(surf.point.x, surf.point.y).length();
                assert!((radius - r).abs() < 1e-6 && (surf.point.z - s).abs() < 1e-6);
            }
        }
        // The waist is the narrowest: radii between grow away from it.
        let mut last = 1.0;
        for i in 1..=20 {
            let s = s0 + (4.0 - s0) * i as f32 / 20.0;
            let (t, _) = hit(&h, &radial(s, 0.3, 10.0)).unwrap();
            assert!(10.0 - t > last - 1e-6, "{s}");
            last = 10.0 - t;
        }
        // Just past either end: the open piece is not there.
        assert!(hit(&h, &radial(-1e-3, 0.0, 10.0)).is_none());
        assert!(hit(&h, &radial(4.001, 0.0, 10.0)).is_none());
    }

    #[test]
    fn a_waist_at_an_end_and_tilted_axes() {
        // w = r_bottom: the waist is the bottom circle, the radius grows.
        let h = Hyperboloid::new(1.0, Vec3::ZERO, 2.0, Vec3::Z, 1.0).unwrap();
        assert_eq!(h.waist_position(), 0.0);
        let (t, s) = hit(&h, &radial(0.0, 0.0, 5.0)).unwrap();
        assert!((t - 4.0).abs() < 1e-6);
        // At the waist the surface is parallel to the axis.
        assert!((s.geometric_normal - Vec3::X).length() < 1e-6);
        // A tilted piece: every hit satisfies the radius law and lies on the
        // piece.
        let (b, top) = (Vec3::new(1.0, -2.0, 0.5), Vec3::new(-1.0, 1.0, 3.0));
        let h = Hyperboloid::new(1.5, b, 0.8, top, 0.5).unwrap();
        let axis = (top - b).normalize();
        let length = (top - b).length();
        let box_ = h.bounds();
        for i in 0..200 {
            let f = i as f32 / 199.0;
            let target = b.lerp(top, f);
            let origin = target + Vec3::new(3.0, 2.0 + f, -1.0 + 2.0 * f);
            let r = Ray::new(origin, target - origin);
            let (_, s) = hit(&h, &r).unwrap();
            let q = s.point - b;
            let along = q.dot(axis);
            let rho = (q - axis * along).length();
            let expected = h.radius_at(along as f64) as f32;
            assert!((rho - expected).abs() < 2e-5, "{i}: {rho} vs {expected}");
            assert!((-1e-5..=length + 1e-5).contains(&along));
            assert!(s.point.cmpge(box_.min).all() && s.point.cmple(box_.max).all());
        }
    }

    /// The first crossing of the piece's surface along `r` in (0, 40),
    /// found by stepping and bisecting the radius law (the vase's axis is
    /// +z from the origin): a reference independent of the quadratic.
    fn crossing(h: &Hyperboloid, r: &Ray) -> Option<f64> {
        let (o, d) = (r.origin.as_dvec3(), r.dir.as_dvec3());
        let outside = |t: f64| {
            let p = o + d * t;
            p.x * p.x + p.y * p.y > h.radius_at(p.z).powi(2)
        };
        let on_piece = |t: f64| (0.0..=4.0).contains(&(o.z + d.z * t));
        let step = 1e-3;
        let mut t = 0.0;
        while t < 40.0 {
            let next = t + step;
            if outside(t) != outside(next) {
                let (mut lo, mut hi) = (t, next);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if outside(mid) == outside(lo) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                if on_piece(lo) {
                    return Some(lo);
                }
            }
            t = next;
        }
        None
    }

    #[test]
    fn slanting_rays_meet_the_piece_where_its_surface_is() {
        // Rays from all around at random points near the piece, many
        // crossing the infinite surface beyond an end first: the hit is
        // the first crossing that lies on the piece, or none.
        let h = vase();
        let mut state = 99u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let (mut hits, mut misses) = (0, 0);
        for i in 0..300 {
            let a = next() * std::f32::consts::TAU;
            let origin = Vec3::new(8.0 * a.cos(), 8.0 * a.sin(), 12.0 * next() - 4.0);
            let target = Vec3::new(4.0 * next() - 2.0, 4.0 * next() - 2.0, 8.0 * next() - 2.0);
            let r = Ray::new(origin, target - origin);
            let got = h.intersect(&r, f32::INFINITY).map(|hit| hit.t as f64);
            match (got, crossing(&h, &r)) {
                (Some(g), Some(w)) => {
                    assert!((g - w).abs() < 1e-4, "ray {i}: {g} vs {w}");
                    hits += 1;
                }
                (None, None) => misses += 1,
                (g, w) => panic!("ray {i}: {g:?} vs {w:?}"),
            }
        }
        assert!(hits > 50 && misses > 50, "{hits} hits, {misses} misses");
    }

    #[test]
    fn equal_radii_make_a_cylinder() {
        let h = Hyperboloid::new(1.0, Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 2.0), 1.0).unwrap();
        for s in [0.0, 0.3, 1.0, 2.0] {
            let (t, surf) = hit(&h, &radial(s, 1.0, 5.0)).unwrap();
            assert!((t - 4.0).abs() < 1e-6, "{s}: {t}");
            let out = Vec3::new(1f32.cos(), 1f32.sin(), 0.0);
            assert!((surf.geometric_normal - out).length() < 1e-6);
        }
        // Rays parallel to the axis, inside or outside, never meet it.
        for x in [0.0, 0.5, 2.0] {
            let r = Ray::new(Vec3::new(x, 0.0, -3.0), Vec3::Z);
            assert!(h.intersect(&r, f32::INFINITY).is_none());
        }
    }

    #[test]
    fn refused_inputs() {
        let (b, t) = (Vec3::ZERO, Vec3::Z);
        assert!(Hyperboloid::new(1.0, b, 2.0, t, 1.5).is_none()); // w > r_bottom
        assert!(Hyperboloid::new(2.0, b, 1.0, t, 1.5).is_none()); // w > r_top
        assert!(Hyperboloid::new(1.0, b, 1.0, t, 0.0).is_none());
        assert!(Hyperboloid::new(1.0, b, 1.0, t, -0.5).is_none());
        assert!(Hyperboloid::new(-1.0, b, -1.0, t, -1.0).is_none());
        assert!(Hyperboloid::new(1.0, b, 1.0, b, 0.5).is_none()); // no axis
        assert!(Hyperboloid::new(f32::NAN, b, 1.0, t, 0.5).is_none());
        assert!(Hyperboloid::new(1.0, b, f32::INFINITY, t, 0.5).is_none());
        assert!(Hyperboloid::new(1.0, Vec3::splat(f32::NAN), 1.0, t, 0.5).is_none());
        assert!(Hyperboloid::new(1.0, b, 1.0, Vec3::splat(f32::INFINITY), 0.5).is_none());
        // Far-apart ends whose difference overflows f32 are still fine in f64.
        let far = Vec3::splat(3e38);
        assert!(Hyperboloid::new(1.0, -far, 1.0, far, 0.5).is_some());
    }

    #[test]
    fn ray_along_the_axis_misses() {
        let h = vase();
        for (o, d) in [
            (Vec3::new(0.0, 0.0, -5.0), Vec3::Z),
            (Vec3::new(0.0, 0.0, 9.0), -Vec3::Z),
            (Vec3::new(0.0, 0.0, 2.0), Vec3::Z),
        ] {
            assert!(h.intersect(&Ray::new(o, d), f32::INFINITY).is_none());
        }
        // Nor does a ray behind its origin, or beyond t_max.
        let r = radial(2.0, 0.0, 10.0);
        let t = h.intersect(&r, f32::INFINITY).unwrap().t;
        assert!(h.intersect(&r, t).is_none());
        let away = Ray::new(r.origin, -r.dir);
        assert!(h.intersect(&away, f32::INFINITY).is_none());
        let bad = Ray {
            origin: Vec3::new(f32::NAN, 0.0, 0.0),
            dir: Vec3::X,
        };
        assert!(h.intersect(&bad, f32::INFINITY).is_none());
    }

    #[test]
    fn rays_along_an_asymptote_have_one_crossing() {
        // Directions on the asymptotic cone make the quadratic linear.
        let h = vase();
        let s0 = (h.waist_position() * 4.0) as f64;
        let slope = h.k.sqrt() as f32;
        let d = Vec3::new(slope, 0.0, 1.0);
        // From off the axis at the waist: out through the wall once.
        let r = Ray::new(Vec3::new(0.5, 0.0, s0 as f32), d);
        let (t, s) = hit(&h, &r).unwrap();
        let q = s.point.as_dvec3();
        assert!(
            (q.x.hypot(q.y) - h.radius_at(q.z)).abs() < 1e-5,
            "{t} {q:?}"
        );
        assert!((r.at(t) - s.point).length() < 1e-5);
        // From the waist's centre the ray only nears the surface.
        let centre = Ray::new(Vec3::new(0.0, 0.0, s0 as f32), d);
        if let Some(hit) = h.intersect(&centre, f32::INFINITY) {
            // Rounding may turn "never" into "far away": then off the piece
            // or on the surface.
            let p = centre.at(hit.t).as_dvec3();
            assert!((p.x.hypot(p.y) - h.radius_at(p.z)).abs() < 1e-3);
        }
    }

    #[test]
    fn from_inside_the_outward_normal_points_along_the_ray() {
        let h = vase();
        let s0 = h.waist_position() * 4.0;
        for d in [
            Vec3::X,
            Vec3::new(0.3, -1.0, 0.2),
            Vec3::new(-1.0, 0.5, -0.4),
            Vec3::new(1.0, 0.5, 0.8),
        ] {
            let r = Ray::new(Vec3::new(0.1, -0.2, s0), d);
            let (t, s) = hit(&h, &r).unwrap();
            assert!(t > 0.0);
            assert!(s.geometric_normal.dot(r.dir) > 0.0, "{d:?}");
        }
        // Straight out from the axis at the waist: distance w.
        let r = Ray::new(Vec3::new(0.0, 0.0, s0), Vec3::Y);
        let (t, s) = hit(&h, &r).unwrap();
        assert!((t - 1.0).abs() < 1e-6 && (s.geometric_normal - Vec3::Y).length() < 1e-5);
        // Through the open bottom, to the far wall inside.
        let r = Ray::new(Vec3::new(0.0, 0.0, -1.0), Vec3::new(0.5, 0.0, 1.0));
        let (_, s) = hit(&h, &r).unwrap();
        assert!(s.geometric_normal.dot(r.dir) > 0.0);
    }

    #[test]
    fn normals_are_unit_outward_gradients() {
        let h = vase();
        let eval = |p: Vec3| -> f64 {
            let p = p.as_dvec3();
            let rho2 = p.x * p.x + p.y * p.y;
            rho2 - h.radius_at(p.z).powi(2)
        };
        for i in 0..500 {
            let a = i as f32 * 0.7;
            // Aimed at the axis, slanting at most 1 in 8: every ray meets the
            // outside of the wall before it could reach an open end.
            let s = 0.5 + 3.0 * ((i * 37) % 100) as f32 / 100.0;
            let target = Vec3::new(0.0, 0.0, s);
            let origin = Vec3::new(8.0 * a.cos(), 8.0 * a.sin(), s + a.sin());
            let r = Ray::new(origin, target - origin);
            let (_, surf) = hit(&h, &r).unwrap();
            let n = surf.geometric_normal;
            assert!((n.length() - 1.0).abs() < 1e-6);
            assert_eq!(n, surf.shading_normal);
            // Outward: the radius law grows along n, and n points off the
            // axis.
            let eps = 1e-3;
            assert!(eval(surf.point + n * eps) > 0.0 && eval(surf.point - n * eps) < 0.0);
            assert!(Vec2::new(n.x, n.y).dot(Vec2::new(surf.point.x, surf.point.y)) > 0.0);
            // Perpendicular to both tangents.
            assert!(n.dot(surf.dpdu).abs() < 1e-4 * surf.dpdu.length());
            assert!(n.dot(surf.dpdv).abs() < 1e-4 * surf.dpdv.length());
            // Seen from outside, it faces the ray.
            assert!(n.dot(r.dir) < 0.0);
        }
    }

    #[test]
    fn uv_landmarks() {
        let h = vase();
        let s0 = h.waist_position() * 4.0;
        let uv = |s: f32, a: f32| hit(&h, &radial(s, a, 10.0)).unwrap().1.uv;
        let close = |a: Vec2, b: Vec2| (a - b).length() < 1e-5;
        use std::f32::consts::{FRAC_PI_2, PI};
        assert!(close(uv(0.0, 0.0), Vec2::new(0.0, 0.0)));
        assert!(close(uv(4.0, FRAC_PI_2), Vec2::new(0.25, 1.0)));
        assert!(close(uv(s0, PI), Vec2::new(0.5, s0 / 4.0)));
        assert!(close(uv(2.0, -FRAC_PI_2), Vec2::new(0.75, 0.5)));
        // dp/du runs a full turn's length around (2πρ), towards +y at +x;
        // dp/dv the length of the piece along the axis.
        let r = radial(s0, 0.0, 10.0);
        let (_, s) = hit(&h, &r).unwrap();
        assert!((s.dpdu - Vec3::Y * std::f32::consts::TAU).length() < 1e-4);
        assert!((s.dpdv - Vec3::Z * 4.0).length() < 1e-4);
        // An axis along −z: Rayshade's half turn about x, so u = ¼ at −y.
        let down = Hyperboloid::new(1.0, Vec3::ZERO, 1.0, -Vec3::Z, 0.5).unwrap();
        let r = Ray::new(Vec3::new(0.0, -5.0, -0.5), Vec3::Y);
        let s = down.surface(&r, &down.intersect(&r, f32::INFINITY).unwrap());
        assert!(close(s.uv, Vec2::new(0.25, 0.5)), "{:?}", s.uv);
    }

    #[test]
    fn far_origin_keeps_precision_and_bounds_are_tight() {
        let h = Hyperboloid::new(
            0.08,
            Vec3::new(-4.0, 18.0, 6.8),
            0.1,
            Vec3::new(-3.0, 18.0, 6.8),
            0.05,
        )
        .unwrap();
        let origin = Vec3::new(-1000.0, -2600.0, 500.0);
        let target = Vec3::new(-3.5, 18.0, 6.8 + 0.04);
        let r = Ray::new(origin, target - origin);
        let (_, s) = hit(&h, &r).unwrap();
        let q = s.point - h.bottom;
        let along = q.x;
        let rho = Vec2::new(q.y, q.z).length();
        assert!((rho as f64 - h.radius_at(along as f64)).abs() < 1e-5);
        // Bounds hold both rims and reach them.
        let b = h.bounds();
        assert!((b.min.y - (18.0 - 0.1)).abs() < 1e-5 && (b.max.z - (6.8 + 0.1)).abs() < 1e-5);
        assert!((b.min.x + 4.0).abs() < 1e-6 && (b.max.x + 3.0).abs() < 1e-6);
        assert!(!h.is_closed());
    }
}
