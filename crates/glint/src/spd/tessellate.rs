//! The SPD's tessellated output mode (spd-generators.md §2.10): spheres and
//! cylinders/cones become smooth-shaded triangles, with the same vertex order
//! and seam placement as the original library so that a tessellated database
//! is the same database for everyone.
//!
//! A sphere is the six faces of a cube pushed out onto the sphere, each face
//! a U × U grid of quads cut into two triangles; a cone is 4U slices around
//! its axis, two triangles each.

use std::f64::consts::PI;

use glam::DVec3;

use super::common::{normalize, rotate_about};

/// Triangles per sphere at resolution `u`.
pub(crate) fn sphere_triangles(u: u32) -> u64 {
    12 * u64::from(u) * u64::from(u)
}

/// Triangles per cylinder or cone at resolution `u`.
pub(crate) fn cone_triangles(u: u32) -> u64 {
    8 * u64::from(u)
}

/// Cuts curved primitives into `(positions, normals)` triangles.
pub(crate) struct Tessellator {
    resolution: usize,
    /// The unit vectors of the six face grids, `(U + 1)²` per face, in the
    /// order the faces are written. They are the same for every sphere, so
    /// they are made once.
    faces: Vec<DVec3>,
}

impl Tessellator {
    /// `resolution` ≥ 1.
    pub(crate) fn new(resolution: u32) -> Tessellator {
        let u = resolution.max(1) as usize;
        let side = u + 1;
        let quarter = PI / 4.0;
        let mut grid = Vec::with_capacity(side * side);
        for i in 0..side {
            let a = quarter * (2.0 * i as f64 / u as f64 - 1.0);
            for j in 0..side {
                let b = quarter * (2.0 * j as f64 / u as f64 - 1.0);
                grid.push(normalize(DVec3::new(
                    a.sin() * b.cos(),
                    -a.cos() * b.sin(),
                    a.cos() * b.cos(),
                )));
            }
        }
        // The grid starts on the +Z face and each face is reached by turning
        // the previous face's grid (cumulatively), which visits −X, −Y, −Z,
        // +X, +Y, +Z in turn.
        let mut faces = Vec::with_capacity(6 * side * side);
        for face in 0..6 {
            for g in grid.iter_mut() {
                *g = match (face + 2) % 3 {
                    0 => DVec3::new(-g.y, g.x, g.z),
                    1 => DVec3::new(g.x, -g.z, g.y),
                    _ => DVec3::new(-g.z, g.y, g.x),
                };
            }
            faces.extend_from_slice(&grid);
        }
        Tessellator {
            resolution: u,
            faces,
        }
    }

    pub(crate) fn sphere(
        &self,
        center: DVec3,
        radius: f64,
        out: &mut dyn FnMut([DVec3; 3], [DVec3; 3]),
    ) {
        let u = self.resolution;
        let side = u + 1;
        let vertex = |n: DVec3| center + n * radius;
        for face in self.faces.chunks_exact(side * side) {
            let g = |i: usize, j: usize| face[i * side + j];
            for i in 0..u {
                for j in 0..u {
                    let first = [g(i, j), g(i, j + 1), g(i + 1, j + 1)];
                    let second = [g(i + 1, j + 1), g(i + 1, j), g(i, j)];
                    for n in [first, second] {
                        out(n.map(vertex), n);
                    }
                }
            }
        }
    }

    pub(crate) fn cone(
        &self,
        base: DVec3,
        base_radius: f64,
        apex: DVec3,
        apex_radius: f64,
        out: &mut dyn FnMut([DVec3; 3], [DVec3; 3]),
    ) {
        let axis = apex - base;
        let unit_axis = normalize(axis);
        let height = axis.length();
        // The seam starts perpendicular to the axis and to +Z, or to +X for
        // an axis along Z.
        let across_z = axis.cross(DVec3::Z);
        let start = if across_z.length() < 1e-6 {
            normalize(axis.cross(DVec3::X))
        } else {
            normalize(across_z)
        };
        // A cone's normal leans towards the apex by the radius change.
        let start_normal = if base_radius == apex_radius {
            start
        } else {
            normalize(start * height + unit_axis * (base_radius - apex_radius))
        };
        let slices = 4 * self.resolution;
        let step = 2.0 * PI / slices as f64;
        let mut previous = (
            apex + start * apex_radius,
            base + start * base_radius,
            start_normal,
        );
        // The angle is accumulated, as the original does, rather than
        // computed as i·step.
        let mut angle = 0.0;
        for _ in 0..slices {
            angle += step;
            let d = rotate_about(start, unit_axis, angle);
            let n = rotate_about(start_normal, unit_axis, angle);
            let (top, bottom) = (apex + d * apex_radius, base + d * base_radius);
            let (top0, bottom0, n0) = previous;
            out([top, top0, bottom0], [n, n0, n0]);
            out([bottom, top, bottom0], [n, n, n0]);
            previous = (top, bottom, n);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(f: impl FnOnce(&mut dyn FnMut([DVec3; 3], [DVec3; 3]))) -> Vec<[DVec3; 6]> {
        let mut v = Vec::new();
        f(&mut |p, n| v.push([p[0], p[1], p[2], n[0], n[1], n[2]]));
        v
    }

    #[test]
    fn sphere_vertices_lie_on_the_sphere_with_radial_normals() {
        let t = Tessellator::new(3);
        let c = DVec3::new(1.0, 2.0, 3.0);
        let tris = collect(|out| t.sphere(c, 0.5, out));
        assert_eq!(tris.len() as u64, sphere_triangles(3));
        for tri in &tris {
            for k in 0..3 {
                assert!(((tri[k] - c).length() - 0.5).abs() < 1e-12);
                assert!(((tri[k] - c) * 2.0 - tri[k + 3]).length() < 1e-12);
            }
        }
        // The first face written is −X.
        assert!(tris[0][3].x < -0.5);
    }

    #[test]
    fn cone_vertices_lie_on_the_end_circles() {
        let t = Tessellator::new(2);
        let (b, a) = (DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0));
        let tris = collect(|out| t.cone(b, 1.0, a, 0.5, out));
        assert_eq!(tris.len() as u64, cone_triangles(2));
        for tri in &tris {
            for p in &tri[..3] {
                let r = p.truncate().length();
                assert!((p.z == 0.0 && (r - 1.0).abs() < 1e-12) || (r - 0.5).abs() < 1e-12);
            }
            for n in &tri[3..] {
                assert!((n.length() - 1.0).abs() < 1e-12);
                // Leaning outward and up: the cone narrows towards +Z.
                assert!(n.z > 0.0);
            }
        }
    }
}
