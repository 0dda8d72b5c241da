//! Badouel's ray/triangle test ("An Efficient Ray-Polygon Intersection",
//! Graphics Gems, 1990), with per-triangle precomputation in the manner of
//! Wald's projection method: intersect the plane, then drop the axis along
//! which the normal is largest and solve for the barycentric coordinates in
//! the remaining 2D plane. The plane is stored divided by its dominant normal
//! component and the inverse of the projected edge matrix is stored, so that
//! a test costs one division and a handful of multiply-adds.
//!
//! Every triangle in glint — NFF `p 3`, the pieces of triangulated polygons
//! and smooth patches — is one of these: 40 bytes.

use crate::math::{Aabb, Ray, Vec3};

/// A triangle prepared for Badouel's test. Vertices are not kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// Plane `n·x = d` divided by `n[k]`: `x_k + n_u x_u + n_v x_v = n_d`.
    n_u: f32,
    n_v: f32,
    n_d: f32,
    /// The first vertex projected to (u, v).
    a_u: f32,
    a_v: f32,
    /// Rows of the inverse of the projected edge matrix: β and γ.
    beta_u: f32,
    beta_v: f32,
    gamma_u: f32,
    gamma_v: f32,
    /// Dominant axis `k` in bits 0..2, sign of `n[k]` in bit 2.
    axis_and_sign: u32,
}

const NEXT: [usize; 3] = [1, 2, 0];
const NEXT2: [usize; 3] = [2, 0, 1];

impl Triangle {
    /// Prepares triangle `a b c` (counter-clockwise seen from the front).
    /// `None` when it is degenerate (zero area).
    pub fn new(a: Vec3, b: Vec3, c: Vec3) -> Option<Triangle> {
        let n = (b - a).cross(c - a);
        Triangle::with_normal(a, b, c, n)
    }

    /// As `new`, but facing along `normal` (for pieces of a polygon whose
    /// plane and front side are fixed by its first three vertices).
    pub fn with_normal(a: Vec3, b: Vec3, c: Vec3, normal: Vec3) -> Option<Triangle> {
        let abs = normal.abs();
        let k = if abs.x >= abs.y && abs.x >= abs.z {
            0
        } else if abs.y >= abs.z {
            1
        } else {
            2
        };
        let (u, v) = (NEXT[k], NEXT2[k]);
        let nk = normal[k];
        if nk == 0.0 || !nk.is_finite() {
            return None;
        }
        let e1 = b - a;
        let e2 = c - a;
        let det = e1[u] * e2[v] - e1[v] * e2[u];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = 1.0 / det;
        Some(Triangle {
            n_u: normal[u] / nk,
            n_v: normal[v] / nk,
            n_d: normal.dot(a) / nk,
            a_u: a[u],
            a_v: a[v],
            beta_u: e2[v] * inv,
            beta_v: -e2[u] * inv,
            gamma_u: -e1[v] * inv,
            gamma_v: e1[u] * inv,
            axis_and_sign: k as u32 | if nk < 0.0 { 4 } else { 0 },
        })
    }

    /// Distance in `(0, t_max)` and barycentric coordinates (β, γ) of the
    /// second and third vertex.
    #[inline(always)]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, f32, f32)> {
        let k = (self.axis_and_sign & 3) as usize;
        let (u, v) = (NEXT[k], NEXT2[k]);
        let o = ray.origin.to_array();
        let d = ray.dir.to_array();
        let denom = d[k] + self.n_u * d[u] + self.n_v * d[v];
        let t = (self.n_d - o[k] - self.n_u * o[u] - self.n_v * o[v]) / denom;
        // Also rejects NaN from rays in the plane.
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let pu = o[u] + t * d[u] - self.a_u;
        let pv = o[v] + t * d[v] - self.a_v;
        let beta = pu * self.beta_u + pv * self.beta_v;
        if beta < 0.0 {
            return None;
        }
        let gamma = pu * self.gamma_u + pv * self.gamma_v;
        if gamma < 0.0 || beta + gamma > 1.0 {
            return None;
        }
        Some((t, beta, gamma))
    }

    /// The unit normal on the front side.
    pub fn normal(&self) -> Vec3 {
        let k = (self.axis_and_sign & 3) as usize;
        let mut n = [0.0f32; 3];
        n[k] = 1.0;
        n[NEXT[k]] = self.n_u;
        n[NEXT2[k]] = self.n_v;
        let n = Vec3::from_array(n).normalize();
        if self.axis_and_sign & 4 != 0 {
            -n
        } else {
            n
        }
    }
}

/// The box around three points.
pub fn triangle_bounds(a: Vec3, b: Vec3, c: Vec3) -> Aabb {
    Aabb::new(a.min(b).min(c), a.max(b).max(c))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> Triangle {
        Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y).unwrap()
    }

    #[test]
    fn the_shared_cases() {
        let t = tri();
        let hit = |r: &Ray, t_max: f32| t.intersect(r, t_max);
        crate::shapes::triangle_cases::all(&hit);
        assert_eq!(t.normal(), Vec3::Z);
    }

    #[test]
    fn both_sides_are_hit_and_normal_follows_winding() {
        let back = Triangle::new(Vec3::ZERO, Vec3::Y, Vec3::X).unwrap();
        assert_eq!(back.normal(), -Vec3::Z);
        let from_below = Ray::new(Vec3::new(0.2, 0.2, -1.0), Vec3::Z);
        assert!(back.intersect(&from_below, f32::INFINITY).is_some());
    }

    #[test]
    fn every_dominant_axis_agrees_with_a_direct_solution() {
        let cases = [
            (
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.1),
                Vec3::new(0.0, 0.2, 1.0),
            ),
            (
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.1, 0.0, 1.0),
                Vec3::new(0.9, 0.2, 0.0),
            ),
            (
                Vec3::new(0.0, 0.0, 3.0),
                Vec3::new(1.0, -0.2, 3.3),
                Vec3::new(-0.3, 1.0, 2.9),
            ),
        ];
        for (a, b, c) in cases {
            let t = Triangle::new(a, b, c).unwrap();
            let target = a * 0.3 + b * 0.3 + c * 0.4;
            let origin = target + Vec3::new(0.7, 1.9, 2.3);
            let r = Ray::new(origin, target - origin);
            let (dist, beta, gamma) = t.intersect(&r, f32::INFINITY).unwrap();
            assert!((dist - (target - origin).length()).abs() < 1e-4);
            assert!((beta - 0.3).abs() < 1e-4 && (gamma - 0.4).abs() < 1e-4);
            let n = (b - a).cross(c - a).normalize();
            assert!((t.normal() - n).length() < 1e-5);
        }
    }

    #[test]
    fn degenerate_is_refused() {
        assert!(Triangle::new(Vec3::ZERO, Vec3::X, Vec3::X * 2.0).is_none());
        assert!(Triangle::new(Vec3::ZERO, Vec3::ZERO, Vec3::Y).is_none());
    }
}
