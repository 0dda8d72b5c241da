//! Polygonal patch (NFF `pp`): a planar polygon with a normal per vertex,
//! shaded with the normals interpolated across it (Phong shading). SPD
//! patches are triangles; larger ones are triangulated like polygons and the
//! normals interpolated within each piece.

use super::extent::Extent;
use crate::math::{Aabb, Vec3};

#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    pub vertices: Vec<Vec3>,
    /// One per vertex, unit length.
    pub normals: Vec<Vec3>,
    /// Texture coordinates per vertex (Rayshade's `triangleuv`); NFF
    /// patches have none.
    pub uvs: Option<Box<Vec<glam::Vec2>>>,
}

impl Patch {
    pub fn new(vertices: Vec<Vec3>, normals: Vec<Vec3>) -> Patch {
        let normals = normals.into_iter().map(|n| n.normalize()).collect();
        Patch {
            vertices,
            normals,
            uvs: None,
        }
    }

    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(&self.vertices)
    }

    /// The extent along unit `n`, reached at vertices.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        Extent::of_points(&self.vertices, n)
    }
}

/// The shading normal at barycentric (β, γ) of a triangle with vertex
/// normals `n`.
#[inline]
pub fn interpolate_normal(n: &[Vec3; 3], beta: f32, gamma: f32) -> Vec3 {
    (n[0] * (1.0 - beta - gamma) + n[1] * beta + n[2] * gamma).normalize_or_zero()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_reproduces_vertex_normals_and_blends() {
        let n = [Vec3::X, Vec3::Y, Vec3::Z];
        assert_eq!(interpolate_normal(&n, 0.0, 0.0), Vec3::X);
        assert_eq!(interpolate_normal(&n, 1.0, 0.0), Vec3::Y);
        assert_eq!(interpolate_normal(&n, 0.0, 1.0), Vec3::Z);
        let mid = interpolate_normal(&n, 1.0 / 3.0, 1.0 / 3.0);
        assert!((mid - Vec3::ONE.normalize()).length() < 1e-6);
    }

    #[test]
    fn normals_are_normalised_on_construction() {
        let p = Patch::new(
            vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            vec![Vec3::Z * 3.0, Vec3::Z, Vec3::new(0.0, 0.0, 0.5)],
        );
        assert!(p.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-6));
    }
}
