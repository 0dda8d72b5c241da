//! Sphere (NFF `s`). The intersection follows the precision-preserving form
//! of the quadratic (Haines et al., "Precision Improvements for Ray/Sphere
//! Intersection", Ray Tracing Gems ch. 7): the discriminant is taken from the
//! closest-approach vector rather than `b² − c`, and the near root as `c / q`,
//! so that small spheres far from the ray origin stay exact in `f32`.

use super::extent::{dot64, Extent};
use crate::math::{Aabb, Ray, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub center: Vec3,
    /// Always positive; a negative NFF radius sets `inside_only`.
    pub radius: f32,
    /// Only the inside is visible: the normal points to the centre.
    pub inside_only: bool,
}

impl Sphere {
    pub fn new(center: Vec3, radius: f32, inside_only: bool) -> Sphere {
        Sphere {
            center,
            radius,
            inside_only,
        }
    }

    pub fn bounds(&self) -> Aabb {
        Aabb::new(
            self.center - Vec3::splat(self.radius),
            self.center + Vec3::splat(self.radius),
        )
    }

    /// The extent along unit `n`: `centre·n ± r` (`± r·|n|`, so that an
    /// `f32` normal a rounding away from unit length is still exact).
    pub fn extent_along(&self, n: Vec3) -> Extent {
        let c = dot64(self.center, n);
        let r = self.radius.abs() as f64 * dot64(n, n).sqrt();
        Extent::outward(c - r, c + r)
    }

    /// The nearest distance in `(0, t_max)` at which the ray meets the sphere.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let oc = ray.origin - self.center;
        let b = -oc.dot(ray.dir);
        let closest = oc + ray.dir * b;
        let r2 = self.radius * self.radius;
        let disc = r2 - closest.length_squared();
        if disc < 0.0 {
            return None;
        }
        let c = oc.length_squared() - r2;
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = if b >= 0.0 { (c / q, q) } else { (q, c / q) };
        if t0 > 0.0 && t0 < t_max {
            Some(t0)
        } else if t1 > 0.0 && t1 < t_max {
            Some(t1)
        } else {
            None
        }
    }

    /// The surface point nearest `p` and the geometric normal there
    /// (outward, or inward for an inside-only sphere). Projecting the hit
    /// back onto the sphere keeps secondary-ray origins exact.
    #[inline]
    pub fn surface(&self, p: Vec3) -> (Vec3, Vec3) {
        let n = (p - self.center).normalize();
        let point = self.center + n * self.radius;
        (point, if self.inside_only { -n } else { n })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Sphere {
        Sphere::new(Vec3::ZERO, 1.0, false)
    }

    #[test]
    fn hit_from_outside_gives_near_distance_and_outward_normal() {
        let s = unit();
        let r = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        let t = s.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 4.0).abs() < 1e-6);
        let (p, n) = s.surface(r.at(t));
        assert!((p - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-6);
        assert!((n - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-6);
    }

    #[test]
    fn from_exactly_on_the_surface_the_start_is_no_hit() {
        // Distances are open at 0: a ray starting on the sphere and going
        // in meets its far side, not its own starting point.
        let s = unit();
        let inward = Ray::new(Vec3::X, -Vec3::X);
        assert_eq!(s.intersect(&inward, f32::INFINITY), Some(2.0));
        let outward = Ray::new(Vec3::X, Vec3::X);
        assert_eq!(s.intersect(&outward, f32::INFINITY), None);
    }

    #[test]
    fn miss_behind_and_beyond_t_max() {
        let s = unit();
        let away = Ray::new(Vec3::new(0.0, 0.0, -5.0), -Vec3::Z);
        assert_eq!(s.intersect(&away, f32::INFINITY), None);
        let beside = Ray::new(Vec3::new(0.0, 1.5, -5.0), Vec3::Z);
        assert_eq!(s.intersect(&beside, f32::INFINITY), None);
        let toward = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        assert_eq!(s.intersect(&toward, 3.9), None);
    }

    #[test]
    fn from_inside_gives_far_distance() {
        let s = Sphere::new(Vec3::new(1.0, 2.0, 3.0), 2.0, true);
        let r = Ray::new(Vec3::new(1.0, 2.0, 3.0), Vec3::X);
        let t = s.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 2.0).abs() < 1e-6);
        // Inside-only: the normal faces the centre.
        let (_, n) = s.surface(r.at(t));
        assert!((n + Vec3::X).length() < 1e-6);
    }

    #[test]
    fn grazing_ray_touches_or_just_misses() {
        let s = unit();
        let graze = Ray::new(Vec3::new(-5.0, 0.999_99, 0.0), Vec3::X);
        let t = s.intersect(&graze, f32::INFINITY).unwrap();
        assert!((t - 5.0).abs() < 0.01);
        let past = Ray::new(Vec3::new(-5.0, 1.000_01, 0.0), Vec3::X);
        assert_eq!(s.intersect(&past, f32::INFINITY), None);
    }

    #[test]
    fn tiny_far_sphere_is_exact() {
        // The textbook b² − c form loses all digits here in f32.
        let s = Sphere::new(Vec3::new(0.0, 0.0, 10_000.0), 0.001, false);
        let r = Ray::new(Vec3::ZERO, Vec3::Z);
        let t = s.intersect(&r, f32::INFINITY).unwrap();
        assert!((t - 9_999.999).abs() < 2e-3, "{t}");
    }

    #[test]
    fn a_hit_exactly_at_t_max_is_not_taken() {
        // Hits lie in the open interval (0, t_max), for the near root and,
        // from inside, the far one. Every number here is exact in f32.
        let s = Sphere::new(Vec3::new(0.5, 0.0, 0.0), 1.0, false);
        let inside = Ray::new(Vec3::ZERO, Vec3::X);
        assert_eq!(s.intersect(&inside, 1.5), None);
        assert_eq!(s.intersect(&inside, 1.75), Some(1.5));
        let outside = Ray::new(Vec3::new(-2.5, 0.0, 0.0), Vec3::X);
        assert_eq!(s.intersect(&outside, 2.0), None);
        assert_eq!(s.intersect(&outside, 2.25), Some(2.0));
    }

    #[test]
    fn extent_along_a_diagonal() {
        let s = Sphere::new(Vec3::new(1.0, 1.0, 1.0), 0.5, false);
        let e = s.extent_along(Vec3::ONE.normalize());
        let c = 3f32.sqrt();
        assert!(e.min <= c - 0.5 && e.min > c - 0.5 - 1e-6);
        assert!(e.max >= c + 0.5 && e.max < c + 0.5 + 1e-6);
    }

    #[test]
    fn bounds_are_tight() {
        let b = Sphere::new(Vec3::new(1.0, 0.0, 0.0), 0.5, false).bounds();
        assert_eq!(b.min, Vec3::new(0.5, -0.5, -0.5));
        assert_eq!(b.max, Vec3::new(1.5, 0.5, 0.5));
    }
}
