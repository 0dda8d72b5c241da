//! Open truncated cone or cylinder (NFF `c`), without end caps. The surface
//! is `|q⊥| = r_base + k·s`, where `s` is the distance along the axis from
//! the base, `q⊥` the offset from the axis and `k` the change of radius per
//! unit length. Substituting the ray gives a quadratic in `t`; roots outside
//! `0 ≤ s ≤ length` are off the finite piece.

use super::extent::Extent;
use crate::math::{Aabb, Ray, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    pub base: Vec3,
    pub base_radius: f32,
    pub apex: Vec3,
    pub apex_radius: f32,
    /// Both NFF radii negative: only the inside is visible.
    pub inside_only: bool,
    /// Unit axis from base to apex.
    axis: Vec3,
    length: f32,
    /// Radius change per unit of axis length.
    slope: f32,
}

impl Cone {
    /// `base != apex` and radii `>= 0`, not both 0 (the reader checks).
    pub fn new(
        base: Vec3,
        base_radius: f32,
        apex: Vec3,
        apex_radius: f32,
        inside_only: bool,
    ) -> Cone {
        let d = apex - base;
        let length = d.length();
        Cone {
            base,
            base_radius,
            apex,
            apex_radius,
            inside_only,
            axis: d / length,
            length,
            slope: (apex_radius - base_radius) / length,
        }
    }

    /// The box around both end discs: each disc of radius r around axis `w`
    /// extends `r·sqrt(1 − w_i²)` along axis i.
    pub fn bounds(&self) -> Aabb {
        let w = self.axis;
        let spread = (Vec3::ONE - w * w).max(Vec3::ZERO).powf(0.5);
        let a = Aabb::new(
            self.base - spread * self.base_radius,
            self.base + spread * self.base_radius,
        );
        let b = Aabb::new(
            self.apex - spread * self.apex_radius,
            self.apex + spread * self.apex_radius,
        );
        a.union(&b)
    }

    /// The extent along unit `n`: the open cone lies in the convex hull of
    /// its two end discs (its radius is linear along the axis), and reaches
    /// the extremes of that hull on their rims, so this is exact.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        Extent::of_disc(self.base, self.axis, self.base_radius, n).union(Extent::of_disc(
            self.apex,
            self.axis,
            self.apex_radius,
            n,
        ))
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        // In f64: a long thin cone seen near one end (fuzzing found one
        // 31 000 long and 0.05 wide) needs more digits than f32 has, from
        // any reference point, to tell its surface from a point 1 off.
        let w = self.axis.as_dvec3();
        let (origin, dir) = (ray.origin.as_dvec3(), ray.dir.as_dvec3());
        let base = self.base.as_dvec3();
        let length = f64::from(self.length);
        // Solve from the point of the ray nearest the cone's middle: from a
        // distant origin the quadratic's terms are large and nearly cancel,
        // and the roots lose digits (then reflected rays find the surface
        // they leave). Distances are `shift + t`.
        let middle = base + w * (0.5 * length);
        let shift = (middle - origin).dot(dir);
        let o = origin + dir * shift - base;
        let os = o.dot(w);
        let ds = dir.dot(w);
        let o_perp = o - w * os;
        let d_perp = dir - w * ds;
        let (k, r0) = (f64::from(self.slope), f64::from(self.base_radius));
        let r_at_origin = r0 + k * os;
        let a = d_perp.length_squared() - k * k * ds * ds;
        let b = 2.0 * (o_perp.dot(d_perp) - k * r_at_origin * ds);
        let c = o_perp.length_squared() - r_at_origin * r_at_origin;
        let t_max = f64::from(t_max);
        let on_piece = |t: f64| -> bool {
            let s = os + t * ds;
            t + shift > 0.0 && t + shift < t_max && (0.0..=length).contains(&s) && r0 + k * s >= 0.0
        };
        let hit = |t: f64| Some((t + shift) as f32).filter(|&t| t > 0.0);
        if a.abs() < 1e-12 {
            // The ray runs parallel to a line of the surface: one root.
            if b == 0.0 {
                return None;
            }
            let t = -c / b;
            return if on_piece(t) { hit(t) } else { None };
        }
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            return None;
        }
        let q = -0.5 * (b + disc.sqrt().copysign(b));
        let (mut t0, mut t1) = (q / a, c / q);
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        if on_piece(t0) {
            hit(t0)
        } else if on_piece(t1) {
            hit(t1)
        } else {
            None
        }
    }

    /// Geometric normal at surface point `p`: outward, or inward when
    /// inside-only. It tilts against the axis where the cone widens.
    #[inline]
    pub fn normal(&self, p: Vec3) -> Vec3 {
        let q = p - self.base;
        let radial = q - self.axis * q.dot(self.axis);
        let n = (radial.normalize_or_zero() - self.axis * self.slope).normalize();
        if self.inside_only {
            -n
        } else {
            n
        }
    }
}

impl Cone {
    /// Rayshade's uv at surface point `p` (11.2, cylinder and cone), with
    /// its directions: v from the base (a Rayshade reader puts the narrow
    /// end there) to the apex, u around the axis.
    pub fn uv(&self, p: Vec3) -> (glam::Vec2, Vec3, Vec3) {
        super::uv::cone_uv(self.base, self.base_radius, self.apex, self.apex_radius, p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cylinder() -> Cone {
        Cone::new(Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 2.0), 1.0, false)
    }

    #[test]
    fn cylinder_hit_distance_and_normal() {
        let c = cylinder();
        let r = Ray::new(Vec3::new(-5.0, 0.0, 1.0), Vec3::X);
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 4.0).abs() < 1e-5);
        assert!((c.normal(r.at(t)) + Vec3::X).length() < 1e-5);
    }

    #[test]
    fn a_ray_parallel_to_a_line_of_the_surface_meets_it_once() {
        // Radius 1 at z = 0 to a point at z = 1: the lines of the surface
        // slope at 45 degrees. Parallel to the one through (1, 0, 0), the
        // ray meets only the far side, at z = 0.75 (radius 0.25).
        let c = Cone::new(Vec3::ZERO, 1.0, Vec3::Z, 0.0, false);
        let r = Ray::new(Vec3::new(1.5, 0.0, -1.0), Vec3::new(-1.0, 0.0, 1.0));
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        assert!(
            (r.at(t) - Vec3::new(-0.25, 0.0, 0.75)).length() < 1e-5,
            "{:?}",
            r.at(t)
        );
        // There is no second crossing: from just past the hit it misses.
        let past = Ray::new(r.at(t + 0.1), r.dir);
        assert_eq!(c.intersect(&past, f32::INFINITY), None);
    }

    #[test]
    fn open_ends_let_axial_rays_through() {
        let c = cylinder();
        let r = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        assert_eq!(c.intersect(&r, f32::INFINITY), None);
        // Above the top: misses the finite piece.
        let high = Ray::new(Vec3::new(-5.0, 0.0, 2.5), Vec3::X);
        assert_eq!(c.intersect(&high, f32::INFINITY), None);
    }

    #[test]
    fn through_an_open_end_hits_the_inside_wall() {
        let c = cylinder();
        // Enters through the open top, slanting down: meets the far wall.
        let r = Ray::new(Vec3::new(0.0, 0.0, 3.0), Vec3::new(1.0, 0.0, -1.0));
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        let p = r.at(t);
        assert!((p - Vec3::new(1.0, 0.0, 2.0)).length() < 1e-4, "{p:?}");
        // Outward normal, facing away from the ray.
        assert!(c.normal(p).dot(r.dir) > 0.0);
    }

    #[test]
    fn cone_normal_tilts_and_distance_is_right() {
        // Radius 1 at z=0 down to 0.5 at z=1: at z=0.5 the radius is 0.75.
        let c = Cone::new(Vec3::ZERO, 1.0, Vec3::Z, 0.5, false);
        let r = Ray::new(Vec3::new(-5.0, 0.0, 0.5), Vec3::X);
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 4.25).abs() < 1e-5);
        let n = c.normal(r.at(t));
        let expected = Vec3::new(-1.0, 0.0, 0.5).normalize();
        assert!((n - expected).length() < 1e-5, "{n:?}");
    }

    #[test]
    fn from_inside_and_inside_only() {
        let c = Cone::new(Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 2.0), 1.0, true);
        let r = Ray::new(Vec3::new(0.0, 0.0, 1.0), Vec3::Y);
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 1.0).abs() < 1e-5);
        assert!((c.normal(r.at(t)) + Vec3::Y).length() < 1e-5);
    }

    #[test]
    fn behind_origin_and_grazing() {
        let c = cylinder();
        let away = Ray::new(Vec3::new(-5.0, 0.0, 1.0), -Vec3::X);
        assert_eq!(c.intersect(&away, f32::INFINITY), None);
        let graze = Ray::new(Vec3::new(-5.0, 1.000_1, 1.0), Vec3::X);
        assert_eq!(c.intersect(&graze, f32::INFINITY), None);
        let touch = Ray::new(Vec3::new(-5.0, 0.999, 1.0), Vec3::X);
        assert!(c.intersect(&touch, f32::INFINITY).is_some());
    }

    #[test]
    fn thin_cylinder_seen_from_afar_is_hit_precisely() {
        // Far away, the plain quadratic loses the digits of the
        // discriminant; a ray reflected off the hit then re-hits the surface.
        let c = Cone::new(
            Vec3::new(-4.0, 18.0, 6.8),
            0.074,
            Vec3::new(-3.0, 18.0, 6.8),
            0.074,
            false,
        );
        let origin = Vec3::new(-1.0, -2.6, 0.5);
        let target = Vec3::new(-3.5, 18.0 - 0.05, 6.8 + 0.04);
        let r = Ray::new(origin, target - origin);
        let t = c.intersect(&r, f32::INFINITY).unwrap();
        let p = r.at(t);
        let radial = Vec3::new(0.0, p.y - 18.0, p.z - 6.8).length();
        assert!((radial - 0.074).abs() < 2e-6, "{radial}");
    }

    #[test]
    fn extent_along_diagonals_is_reached_by_the_rims_and_holds_them() {
        let c = Cone::new(Vec3::ZERO, 0.5, Vec3::new(1.0, 1.0, 0.0), 0.25, false);
        let u = Vec3::new(1.0, -1.0, 0.0).normalize();
        for n in [
            Vec3::ONE,
            Vec3::new(1.0, 1.0, -1.0),
            Vec3::new(1.0, -1.0, 1.0),
            Vec3::new(-1.0, 1.0, 1.0),
            Vec3::Z,
        ] {
            let n = n.normalize();
            let e = c.extent_along(n);
            let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
            for i in 0..4096 {
                let a = i as f32 * std::f32::consts::TAU / 4096.0;
                for (centre, r) in [(c.base, 0.5), (c.apex, 0.25)] {
                    let d = (centre + (u * a.cos() + Vec3::Z * a.sin()) * r).dot(n);
                    lo = lo.min(d);
                    hi = hi.max(d);
                }
            }
            // Holds every rim point, and the rims come within sampling error
            // of its ends: the extent is exact, not just a bound.
            assert!(
                e.min <= lo + 1e-6 && e.max >= hi - 1e-6,
                "{n:?}: {e:?} vs {lo} {hi}"
            );
            assert!(
                lo - e.min < 1e-5 && e.max - hi < 1e-5,
                "{n:?}: {e:?} vs {lo} {hi}"
            );
        }
    }

    #[test]
    fn bounds_of_tilted_cylinder_hold_its_rims() {
        // Held, and tight: every side of the box is touched by a rim (the
        // cone lies in the hull of its two end discs). Both ends are tried
        // as the wider one.
        for (r_base, r_apex) in [(0.5, 0.25), (0.25, 0.5)] {
            let c = Cone::new(Vec3::ZERO, r_base, Vec3::new(1.0, 1.0, 0.0), r_apex, false);
            let b = c.bounds();
            let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
            for i in 0..1024 {
                let a = i as f32 * std::f32::consts::TAU / 1024.0;
                let u = Vec3::new(1.0, -1.0, 0.0).normalize();
                let v = Vec3::Z;
                for (centre, r) in [(c.base, r_base), (c.apex, r_apex)] {
                    let p = centre + (u * a.cos() + v * a.sin()) * r;
                    assert!(p.cmpge(b.min - 1e-6).all() && p.cmple(b.max + 1e-6).all());
                    (lo, hi) = (lo.min(p), hi.max(p));
                }
            }
            assert!((b.min - lo).abs().max_element() < 1e-4, "{b:?} {lo}");
            assert!((b.max - hi).abs().max_element() < 1e-4, "{b:?} {hi}");
        }
    }

    #[test]
    fn a_long_thin_cone_is_hit_only_on_its_surface() {
        // Found by fuzzing (render_tiny): 31 000 long, 0.05 wide, seen near
        // its base, where the ray's point nearest the cone's middle is
        // 1 500 units away and f32 roots from there land off the surface.
        let c = Cone::new(
            Vec3::new(0.417812, 0.0, 1.49793),
            0.067335,
            Vec3::new(0.588193, -0.14, 31074.893),
            0.0451145,
            false,
        );
        let eye = Vec3::new(4.5, 0.4, 2.0);
        let mut hits = 0;
        for j in 0..96 {
            for i in 0..96 {
                let target = Vec3::new(0.418, 0.0, 1.5)
                    + Vec3::new(
                        -0.3 + 0.6 * i as f32 / 95.0,
                        0.0,
                        -0.4 + 0.8 * j as f32 / 95.0,
                    );
                let ray = Ray::new(eye, target - eye);
                let Some(t) = c.intersect(&ray, f32::INFINITY) else {
                    continue;
                };
                hits += 1;
                let p = ray.at(t).as_dvec3();
                let (base, axis) = (c.base.as_dvec3(), c.axis.as_dvec3());
                let s = (p - base).dot(axis);
                let radius = c.base_radius as f64 + c.slope as f64 * s;
                let off = ((p - base - axis * s).length() - radius).abs();
                assert!(
                    off < 1e-4,
                    "pixel ({i}, {j}): {off} off the surface at s = {s}"
                );
            }
        }
        assert!(hits > 100, "the cone is in view: {hits} hits");
    }
}
