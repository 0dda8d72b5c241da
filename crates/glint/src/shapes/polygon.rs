//! Planar polygon (NFF `p`), convex or concave, any vertex count. The first
//! three vertices fix the plane's front side (nff.md).
//!
//! Two ways to intersect one are provided, and the renderer picks by
//! measurement (docs/performance.md): ear clipping at load into Badouel
//! triangles (the default: each piece gets a tight box in the hierarchy), or
//! a plane test followed by a 2D crossing test against the whole outline
//! (Haines, "Point in Polygon Strategies", Graphics Gems IV).

use super::extent::Extent;
use crate::math::{Aabb, Ray, Vec3};

#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    pub vertices: Vec<Vec3>,
}

/// Index of the largest component of `n` in absolute value.
fn dominant_axis(n: Vec3) -> usize {
    let a = n.abs();
    if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    }
}

/// Projects onto the plane that drops axis `k`, keeping a right-handed (u, v).
fn project(p: Vec3, k: usize) -> [f32; 2] {
    [p[(k + 1) % 3], p[(k + 2) % 3]]
}

fn cross2(o: [f32; 2], a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

impl Polygon {
    pub fn new(vertices: Vec<Vec3>) -> Polygon {
        Polygon { vertices }
    }

    /// Unnormalised normal from the first corner (nff.md: the first two
    /// edges form a convex, non-degenerate corner).
    pub fn corner_normal(vertices: &[Vec3]) -> Vec3 {
        (vertices[1] - vertices[0]).cross(vertices[2] - vertices[0])
    }

    pub fn normal(&self) -> Vec3 {
        Polygon::corner_normal(&self.vertices).normalize()
    }

    pub fn bounds(&self) -> Aabb {
        Aabb::from_points(&self.vertices)
    }

    /// The extent along unit `n`, reached at vertices.
    pub fn extent_along(&self, n: Vec3) -> Extent {
        Extent::of_points(&self.vertices, n)
    }

    /// Ear clipping of the outline into triangles that keep the polygon's
    /// winding. Zero-area ears (collinear vertices) are dropped. If the
    /// outline is self-intersecting and no ear can be found, the rest is
    /// closed with a fan so that no area is lost.
    pub fn triangulate(vertices: &[Vec3]) -> Vec<[u32; 3]> {
        let n = vertices.len();
        if n == 3 {
            return vec![[0, 1, 2]];
        }
        // Orientation in 2D from the whole outline (Newell's normal), which
        // is robust where a single corner might not be.
        let mut newell = Vec3::ZERO;
        for i in 0..n {
            let (a, b) = (vertices[i], vertices[(i + 1) % n]);
            newell += Vec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        let k = dominant_axis(newell);
        let sign = if newell[k] >= 0.0 { 1.0 } else { -1.0 };
        let pts: Vec<[f32; 2]> = vertices.iter().map(|&p| project(p, k)).collect();
        let mut remaining: Vec<u32> = (0..n as u32).collect();
        let mut out = Vec::with_capacity(n - 2);
        let mut i = 0usize;
        let mut since_last_ear = 0usize;
        while remaining.len() > 3 {
            let m = remaining.len();
            let (ip, ic, inx) = (
                remaining[(i + m - 1) % m],
                remaining[i % m],
                remaining[(i + 1) % m],
            );
            let (p, c, nx) = (pts[ip as usize], pts[ic as usize], pts[inx as usize]);
            let turn = sign * cross2(p, c, nx);
            let is_ear = if turn == 0.0 {
                // Collinear: removing the vertex loses no area.
                true
            } else if turn > 0.0 {
                !remaining.iter().any(|&j| {
                    if j == ip || j == ic || j == inx {
                        return false;
                    }
                    let q = pts[j as usize];
                    if q == p || q == c || q == nx {
                        return false;
                    }
                    sign * cross2(p, c, q) >= 0.0
                        && sign * cross2(c, nx, q) >= 0.0
                        && sign * cross2(nx, p, q) >= 0.0
                })
            } else {
                false
            };
            if is_ear {
                if turn != 0.0 {
                    out.push([ip, ic, inx]);
                }
                remaining.remove(i % m);
                since_last_ear = 0;
                if i >= remaining.len() {
                    i = 0;
                }
            } else {
                i = (i + 1) % m;
                since_last_ear += 1;
                if since_last_ear > m {
                    break;
                }
            }
        }
        for w in 1..remaining.len().saturating_sub(1) {
            let tri = [remaining[0], remaining[w], remaining[w + 1]];
            if cross2(
                pts[tri[0] as usize],
                pts[tri[1] as usize],
                pts[tri[2] as usize],
            ) != 0.0
            {
                out.push(tri);
            }
        }
        out
    }
}

/// A polygon prepared for the plane-plus-crossing test. Its projected
/// outline lives in a shared pool (`points[start..start + count]`) owned by
/// `Geometry`, so the prepared record stays small.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatPolygon {
    /// Unit normal and plane offset `n·x = d`.
    pub normal: Vec3,
    pub d: f32,
    /// Axis dropped for the 2D test.
    pub axis: u32,
    pub start: u32,
    pub count: u32,
}

impl FlatPolygon {
    /// Prepares `vertices`, appending its 2D outline to `pool`.
    pub fn new(vertices: &[Vec3], pool: &mut Vec<[f32; 2]>) -> FlatPolygon {
        let normal = Polygon::corner_normal(vertices).normalize();
        let k = dominant_axis(normal);
        let start = pool.len() as u32;
        pool.extend(vertices.iter().map(|&p| project(p, k)));
        FlatPolygon {
            normal,
            d: normal.dot(vertices[0]),
            axis: k as u32,
            start,
            count: vertices.len() as u32,
        }
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32, pool: &[[f32; 2]]) -> Option<f32> {
        let denom = self.normal.dot(ray.dir);
        let t = (self.d - self.normal.dot(ray.origin)) / denom;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let [pu, pv] = project(ray.at(t), self.axis as usize);
        let outline = &pool[self.start as usize..(self.start + self.count) as usize];
        // Count edges crossed by the half-line from (pu, pv) toward +u.
        let mut inside = false;
        let mut prev = outline[outline.len() - 1];
        for &cur in outline {
            if (cur[1] > pv) != (prev[1] > pv) {
                let u_cross = cur[0] + (pv - cur[1]) * (prev[0] - cur[0]) / (prev[1] - cur[1]);
                if u_cross > pu {
                    inside = !inside;
                }
            }
            prev = cur;
        }
        inside.then_some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(vertices: &[Vec3], tris: &[[u32; 3]]) -> f32 {
        tris.iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| vertices[i as usize]);
                (b - a).cross(c - a).length() * 0.5
            })
            .sum()
    }

    /// An L-shaped (concave) hexagon in the z = 1 plane, area 3.
    fn ell() -> Vec<Vec3> {
        [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
            .iter()
            .map(|&(x, y)| Vec3::new(x, y, 1.0))
            .collect()
    }

    #[test]
    fn ear_clipping_covers_a_concave_outline_exactly() {
        let v = ell();
        let tris = Polygon::triangulate(&v);
        assert_eq!(tris.len(), 4);
        assert!((area(&v, &tris) - 3.0).abs() < 1e-6);
        // And always these four: after an ear the search goes on from the
        // next corner, not from the first. Patches interpolate their
        // normals triangle by triangle, so the triangles show in the
        // shading, and a picture must not change from build to build.
        assert_eq!(tris, [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]);
        // Every piece keeps the polygon's winding (front = +z).
        for t in &tris {
            let [a, b, c] = t.map(|i| v[i as usize]);
            assert!((b - a).cross(c - a).z > 0.0);
        }
    }

    #[test]
    fn ear_clipping_of_a_star_and_a_clockwise_outline() {
        // A 10-point star (concave at every other vertex), clockwise.
        let v: Vec<Vec3> = (0..10)
            .rev()
            .map(|i| {
                let a = i as f32 * std::f32::consts::TAU / 10.0;
                let r = if i % 2 == 0 { 1.0 } else { 0.4 };
                Vec3::new(0.0, r * a.cos(), r * a.sin())
            })
            .collect();
        let tris = Polygon::triangulate(&v);
        assert_eq!(tris.len(), 8);
        let mut pool = Vec::new();
        let flat = FlatPolygon::new(&v, &mut pool);
        // The crossing test and the triangles agree on many rays.
        for i in 0..400 {
            let y = (i % 20) as f32 / 10.0 - 0.95;
            let z = (i / 20) as f32 / 10.0 - 0.95;
            let r = Ray::new(Vec3::new(2.0, y, z), -Vec3::X);
            let by_crossing = flat.intersect(&r, f32::INFINITY, &pool).is_some();
            let by_triangles = tris.iter().any(|t| {
                let [a, b, c] = t.map(|i| v[i as usize]);
                crate::shapes::Triangle::new(a, b, c)
                    .and_then(|tr| tr.intersect(&r, f32::INFINITY))
                    .is_some()
            });
            assert_eq!(by_crossing, by_triangles, "ray at {y} {z}");
        }
    }

    #[test]
    fn collinear_vertices_add_no_slivers() {
        let v: Vec<Vec3> = [(0., 0.), (1., 0.), (2., 0.), (2., 2.), (0., 2.)]
            .iter()
            .map(|&(x, y)| Vec3::new(x, y, 0.0))
            .collect();
        let tris = Polygon::triangulate(&v);
        assert!((area(&v, &tris) - 4.0).abs() < 1e-6);
        assert!(tris.iter().all(|t| {
            let [a, b, c] = t.map(|i| v[i as usize]);
            (b - a).cross(c - a).length() > 0.0
        }));
        // The same outline starting at the collinear corner: it is the
        // first the search meets, and is dropped without a triangle; the
        // rest is clipped from there, always into these (see the test
        // above on why they are pinned).
        let v: Vec<Vec3> = [(1., 0.), (2., 0.), (2., 2.), (0., 2.), (0., 0.)]
            .iter()
            .map(|&(x, y)| Vec3::new(x, y, 0.0))
            .collect();
        let tris = Polygon::triangulate(&v);
        assert!((area(&v, &tris) - 4.0).abs() < 1e-6);
        assert_eq!(tris, [[4, 1, 2], [2, 3, 4]]);
    }

    #[test]
    fn crossing_test_hit_distance_and_concave_notch_miss() {
        let v = ell();
        let mut pool = Vec::new();
        let flat = FlatPolygon::new(&v, &mut pool);
        let hit = Ray::new(Vec3::new(0.5, 1.5, 3.0), -Vec3::Z);
        assert!((flat.intersect(&hit, f32::INFINITY, &pool).unwrap() - 2.0).abs() < 1e-6);
        let notch = Ray::new(Vec3::new(1.5, 1.5, 3.0), -Vec3::Z);
        assert_eq!(flat.intersect(&notch, f32::INFINITY, &pool), None);
        let behind = Ray::new(Vec3::new(0.5, 0.5, 0.0), -Vec3::Z);
        assert_eq!(flat.intersect(&behind, f32::INFINITY, &pool), None);
    }
}
