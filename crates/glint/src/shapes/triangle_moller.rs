//! Möller and Trumbore's ray/triangle test ("Fast, Minimum Storage
//! Ray/Triangle Intersection", Journal of Graphics Tools, 1997): no plane is
//! stored; the ray is solved against the triangle's two edges directly with
//! Cramer's rule, `o + t·d = a + β·e1 + γ·e2`, using one cross product with
//! the ray direction and one with the origin offset. β is known (and tested)
//! before γ and t are computed, so most misses cost half a test.
//!
//! Selected with `--triangle-test moller`. It returns what Badouel's test
//! (`triangle.rs`) returns — distance in `(0, t_max)` and the barycentric
//! coordinates (β, γ) of the second and third vertex, edges included — so
//! patches interpolate their normals the same way whichever test is used.

use crate::math::{Ray, Vec3};

/// A triangle prepared for the Möller–Trumbore test: 48 bytes, of which the
/// test reads the first 36.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MollerTriangle {
    a: Vec3,
    /// `b − a` and `c − a`.
    e1: Vec3,
    e2: Vec3,
    /// Unit normal on the front side, for shading only.
    front: Vec3,
}

impl MollerTriangle {
    /// Prepares triangle `a b c` facing along the unit normal `front`, which
    /// `normal` returns as given (the geometry passes the normal of Badouel's
    /// preparation, so that shading does not depend on the test). `None`
    /// when the triangle has no area in `f32`.
    pub fn with_normal(a: Vec3, b: Vec3, c: Vec3, front: Vec3) -> Option<MollerTriangle> {
        let e1 = b - a;
        let e2 = c - a;
        let area = e1.cross(e2).length_squared();
        if !(area > 0.0 && area.is_finite() && front.is_finite()) {
            return None;
        }
        Some(MollerTriangle { a, e1, e2, front })
    }

    /// Distance in `(0, t_max)` and barycentric coordinates (β, γ) of the
    /// second and third vertex.
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, f32, f32)> {
        let p = ray.dir.cross(self.e2);
        let det = self.e1.dot(p);
        // Zero for a ray parallel to the plane. No epsilon: Badouel's test
        // rejects only exact parallels too, and the two must agree.
        if det == 0.0 {
            return None;
        }
        let inv = 1.0 / det;
        let s = ray.origin - self.a;
        let beta = s.dot(p) * inv;
        // Written to be false for NaN as well (from an overflowing `inv`).
        if !(0.0..=1.0).contains(&beta) {
            return None;
        }
        let q = s.cross(self.e1);
        let gamma = ray.dir.dot(q) * inv;
        if !(gamma >= 0.0 && beta + gamma <= 1.0) {
            return None;
        }
        let t = self.e2.dot(q) * inv;
        if !(t > 0.0 && t < t_max) {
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

    fn tri() -> MollerTriangle {
        MollerTriangle::with_normal(Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z).unwrap()
    }

    #[test]
    fn the_shared_cases() {
        let t = tri();
        let hit = |r: &Ray, t_max: f32| t.intersect(r, t_max);
        crate::shapes::triangle_cases::all(&hit);
        assert_eq!(t.normal(), Vec3::Z);
    }

    #[test]
    fn degenerate_is_refused() {
        let z = Vec3::Z;
        assert!(MollerTriangle::with_normal(Vec3::ZERO, Vec3::X, Vec3::X * 2.0, z).is_none());
        assert!(MollerTriangle::with_normal(Vec3::ZERO, Vec3::ZERO, Vec3::Y, z).is_none());
    }
}
