//! Snyder and Barr's barycentric ray/triangle test ("Ray Tracing Complex
//! Models Containing Surface Tessellations", SIGGRAPH 1987), the method
//! Pearce compares Badouel's against in the source text: intersect the
//! triangle's plane, then find the barycentric coordinates of the hit point
//! in 3D, as ratios of the areas (cross products) of the sub-triangles it
//! makes with the edges to the area of the whole triangle. No axis is
//! dropped, unlike Badouel's.
//!
//! With `n = e1 × e2` and `r = p − a`, the area ratios are
//! `β = n·(r × e2) / |n|²` and `γ = n·(e1 × r) / |n|²`. By the scalar triple
//! product these equal `r·(e2 × n) / |n|²` and `r·(n × e1) / |n|²`, so the
//! two cross products with the normal, divided by `|n|²`, are precomputed
//! per triangle and a test costs one division and three dot products.
//!
//! Selected with `--triangle-test snyder-barr`. It returns what Badouel's
//! test returns — distance in `(0, t_max)` and (β, γ) of the second and third
//! vertex, edges included — so patches interpolate normals the same way.

use crate::math::{Ray, Vec3};

/// A triangle prepared for the barycentric test: 48 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnyderBarrTriangle {
    /// Unit normal on the front side: the plane's normal, and for shading.
    front: Vec3,
    /// The first vertex, a point of the plane and the origin of `r`.
    a: Vec3,
    /// `(e2 × n) / |n|²` and `(n × e1) / |n|²`.
    beta_axis: Vec3,
    gamma_axis: Vec3,
}

impl SnyderBarrTriangle {
    /// Prepares triangle `a b c` facing along the unit normal `front`, the
    /// normal of its plane (the geometry passes the normal of Badouel's
    /// preparation, so that shading does not depend on the test). `None`
    /// when the triangle has no area in `f32`.
    pub fn with_normal(a: Vec3, b: Vec3, c: Vec3, front: Vec3) -> Option<SnyderBarrTriangle> {
        let e1 = b - a;
        let e2 = c - a;
        let n = e1.cross(e2);
        let area2 = n.length_squared();
        if !(area2 > 0.0 && area2.is_finite() && front.is_finite()) {
            return None;
        }
        let inv = 1.0 / area2;
        let beta_axis = e2.cross(n) * inv;
        let gamma_axis = n.cross(e1) * inv;
        if !(beta_axis.is_finite() && gamma_axis.is_finite()) {
            return None;
        }
        Some(SnyderBarrTriangle {
            front,
            a,
            beta_axis,
            gamma_axis,
        })
    }

    /// Distance in `(0, t_max)` and barycentric coordinates (β, γ) of the
    /// second and third vertex.
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, f32, f32)> {
        let t = self.front.dot(self.a - ray.origin) / self.front.dot(ray.dir);
        // Also rejects NaN and infinity from rays in or parallel to the plane.
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let r = ray.origin + ray.dir * t - self.a;
        let beta = r.dot(self.beta_axis);
        if beta < 0.0 {
            return None;
        }
        let gamma = r.dot(self.gamma_axis);
        if gamma < 0.0 || beta + gamma > 1.0 {
            return None;
        }
        Some((t, beta, gamma))
    }

    /// The unit normal on the front side.
    #[inline]
    pub fn normal(&self) -> Vec3 {
        self.front
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> SnyderBarrTriangle {
        SnyderBarrTriangle::with_normal(Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z).unwrap()
    }

    #[test]
    fn the_shared_cases() {
        let t = tri();
        let hit = |r: &Ray, t_max: f32| t.intersect(r, t_max);
        crate::shapes::triangle_cases::all(&hit);
        assert_eq!(t.normal(), Vec3::Z);
    }

    #[test]
    fn barycentrics_of_a_tilted_triangle_are_area_ratios() {
        let (a, b, c) = (
            Vec3::new(1.0, 0.0, 3.0),
            Vec3::new(0.1, 0.0, 1.0),
            Vec3::new(0.9, 2.2, 0.0),
        );
        let n = (b - a).cross(c - a).normalize();
        let t = SnyderBarrTriangle::with_normal(a, b, c, n).unwrap();
        let target = a * 0.5 + b * 0.2 + c * 0.3;
        let origin = target + Vec3::new(0.7, -1.9, 2.3);
        let r = Ray::new(origin, target - origin);
        let (dist, beta, gamma) = t.intersect(&r, f32::INFINITY).unwrap();
        assert!((dist - (target - origin).length()).abs() < 1e-4);
        assert!((beta - 0.2).abs() < 1e-5 && (gamma - 0.3).abs() < 1e-5);
    }

    #[test]
    fn degenerate_is_refused() {
        let z = Vec3::Z;
        assert!(SnyderBarrTriangle::with_normal(Vec3::ZERO, Vec3::X, Vec3::X * 2.0, z).is_none());
        assert!(SnyderBarrTriangle::with_normal(Vec3::ZERO, Vec3::ZERO, Vec3::Y, z).is_none());
    }
}
