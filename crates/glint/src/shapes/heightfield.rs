//! Rayshade's height field (spec 11.2 `heightfield`, files in section 15):
//! a grid of n × n heights over the unit square, each cell split into two
//! flat triangles along the diagonal from (i+1, j) to (i, j+1), triangles
//! touching a height ≤ −1000 left out as holes.
//!
//! Rays are walked across the grid in xy with the 2D DDA of Amanatides &
//! Woo ("A Fast Voxel Traversal Algorithm for Ray Tracing", Eurographics
//! 1987), inside a min/max pyramid of blocks of 8 × 8 cells, 8 × 8 such
//! blocks, and so on up to one block holding the whole field (the "maximum
//! mipmap" of Tevs, Ihrke & Seidel, "Maximum Mipmaps for Fast, Accurate, and
//! Scalable Dynamic Height Field Rendering", I3D 2008): a block whose height
//! range the ray's z over the block misses is stepped over whole, so a ray
//! costs about the number of blocks it crosses plus the cells near where it
//! meets the surface, never a test of every triangle.
//!
//! Within a cell no general ray/triangle test is used. Along the ray's path
//! the vertical distance f(t) = z_ray(t) − z_surface(x(t), y(t)) is linear
//! on each piece of path over one triangle, so the ray meets a triangle
//! exactly where f changes sign on its piece. f is evaluated once at each
//! point where the path crosses a cell edge or a diagonal, and that one
//! value ends one piece and starts the next: a ray cannot slip between two
//! neighbouring triangles, whatever the rounding, because both read the
//! same number on their shared edge (rays exactly along an edge or a
//! diagonal, or through a corner, included).
//!
//! Memory: the heights themselves (4 bytes a sample) and 8 bytes of min/max
//! per block of 64 cells at the first level, 1/64 of that at the next, and
//! so on: about 4.13 bytes a sample in all. Per-cell ranges are not kept:
//! the sign test on a cell reads the same four heights a range test would.
//!
//! The walk works in f64 (grid coordinates reach 65535, where f32 leaves
//! only 1/128 of a cell); the interface is f32.

use super::primitive::{PrimHit, Primitive, SurfaceInteraction};
use crate::formats::heightfield::{HeightSamples, HOLE_HEIGHT};
use crate::math::{Aabb, Ray, Vec3};
use glam::Vec2;

/// Cells (or blocks) along each side of one block of the next level.
const BRANCH: usize = 8;

/// One level of the min/max pyramid: blocks of `span` × `span` cells,
/// `side` × `side` of them, row-major.
#[derive(Clone, PartialEq)]
struct Level {
    span: usize,
    side: usize,
    /// `[min, max]` height over the vertices of the block's triangles (holes
    /// left out); min > max for a block with no triangles.
    range: Vec<[f32; 2]>,
}

#[derive(Clone, PartialEq)]
pub struct Heightfield {
    /// Samples per side (n ≥ 2).
    size: usize,
    /// Cells per side, n − 1.
    cells: usize,
    /// `heights[j·n + i]` at x = i/(n − 1), y = j/(n − 1).
    heights: Vec<f32>,
    /// The pyramid, finest first; the last level is a single block.
    levels: Vec<Level>,
    z_min: f32,
    z_max: f32,
}

impl std::fmt::Debug for Heightfield {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Heightfield")
            .field("size", &self.size)
            .field("z_min", &self.z_min)
            .field("z_max", &self.z_max)
            .finish_non_exhaustive()
    }
}

fn is_hole(h: f64) -> bool {
    h <= HOLE_HEIGHT as f64
}

/// The heights at a cell's corners (i, j), (i+1, j), (i, j+1), (i+1, j+1).
type Corners = [f64; 4];

/// Which triangles of a cell are drawn: (lower, upper), the lower one being
/// (i, j), (i+1, j), (i, j+1).
fn present(h: &Corners) -> (bool, bool) {
    let [h00, h10, h01, h11] = h.map(is_hole);
    (!(h00 || h10 || h01), !(h10 || h01 || h11))
}

/// The height of a cell's triangle at cell-local (fx, fy), each 0..1. The
/// upper triangle is written from its own right-angle corner (i+1, j+1).
#[inline]
fn plane_height(h: &Corners, upper: bool, fx: f64, fy: f64) -> f64 {
    let [h00, h10, h01, h11] = *h;
    if upper {
        h11 - (h11 - h01) * (1.0 - fx) - (h11 - h10) * (1.0 - fy)
    } else {
        h00 + (h10 - h00) * fx + (h01 - h00) * fy
    }
}

/// The slopes ∂z/∂fx, ∂z/∂fy of a cell's triangle, in cell units.
fn plane_slopes(h: &Corners, upper: bool) -> (f64, f64) {
    let [h00, h10, h01, h11] = *h;
    if upper {
        (h11 - h01, h11 - h10)
    } else {
        (h10 - h00, h01 - h00)
    }
}

impl Heightfield {
    /// The field of `samples`; `None` when the samples are not a square of
    /// at least 2 × 2 or every triangle is a hole. Non-finite heights are
    /// holes (the file reader already turns NaN into one and refuses
    /// infinities).
    pub fn new(samples: HeightSamples) -> Option<Heightfield> {
        let size = samples.size as usize;
        if size < 2 || size.checked_mul(size) != Some(samples.heights.len()) {
            return None;
        }
        let mut heights = samples.heights;
        for h in &mut heights {
            if !h.is_finite() {
                *h = HOLE_HEIGHT;
            }
        }
        let mut field = Heightfield {
            size,
            cells: size - 1,
            heights,
            levels: Vec::new(),
            z_min: 0.0,
            z_max: 0.0,
        };
        field.build_pyramid();
        let [lo, hi] = field.levels.last()?.range.first().copied()?;
        if lo > hi {
            return None;
        }
        field.z_min = lo;
        field.z_max = hi;
        Some(field)
    }

    /// Samples per side.
    pub fn size(&self) -> u32 {
        self.size as u32
    }

    /// Bytes held on the heap (heights and pyramid).
    pub fn heap_bytes(&self) -> usize {
        self.heights.capacity() * std::mem::size_of::<f32>()
            + self
                .levels
                .iter()
                .map(|l| l.range.capacity() * std::mem::size_of::<[f32; 2]>())
                .sum::<usize>()
    }

    fn build_pyramid(&mut self) {
        let empty = [f32::INFINITY, f32::NEG_INFINITY];
        let merge = |a: &mut [f32; 2], b: [f32; 2]| {
            a[0] = a[0].min(b[0]);
            a[1] = a[1].max(b[1]);
        };
        let side = self.cells.div_ceil(BRANCH);
        let mut first = Level {
            span: BRANCH,
            side,
            range: vec![empty; side * side],
        };
        for cj in 0..self.cells {
            for ci in 0..self.cells {
                let h = self.corners(ci, cj);
                let (lower, upper) = present(&h);
                let mut r = empty;
                let [h00, h10, h01, h11] = h.map(|x| x as f32);
                if lower {
                    merge(&mut r, [h00.min(h10).min(h01), h00.max(h10).max(h01)]);
                }
                if upper {
                    merge(&mut r, [h11.min(h10).min(h01), h11.max(h10).max(h01)]);
                }
                if let Some(b) = first.range.get_mut(cj / BRANCH * side + ci / BRANCH) {
                    merge(b, r);
                }
            }
        }
        self.levels.push(first);
        while let Some(below) = self.levels.last().filter(|l| l.side > 1) {
            let side = below.side.div_ceil(BRANCH);
            let mut range = vec![empty; side * side];
            for by in 0..below.side {
                for bx in 0..below.side {
                    if let (Some(b), Some(&r)) = (
                        range.get_mut(by / BRANCH * side + bx / BRANCH),
                        below.range.get(by * below.side + bx),
                    ) {
                        merge(b, r);
                    }
                }
            }
            let span = below.span * BRANCH;
            self.levels.push(Level { span, side, range });
        }
    }

    /// The corner heights of cell (ci, cj); holes outside the grid, so that
    /// no index can fail.
    #[inline]
    fn corners(&self, ci: usize, cj: usize) -> Corners {
        let n = self.size;
        let at = |i: usize, j: usize| -> f64 {
            self.heights
                .get(j * n + i)
                .map_or(HOLE_HEIGHT as f64, |&h| h as f64)
        };
        [
            at(ci, cj),
            at(ci + 1, cj),
            at(ci, cj + 1),
            at(ci + 1, cj + 1),
        ]
    }

    /// The nearest hit and the number of cells whose triangles were looked
    /// at (the cost the tests check).
    fn walk(&self, ray: &Ray, t_max: f32) -> (Option<PrimHit>, usize) {
        if !(ray.origin.is_finite() && ray.dir.is_finite() && t_max > 0.0) {
            return (None, 0);
        }
        let n = self.cells as f64;
        // Grid units in x and y (one cell = 1); t is unchanged by scaling
        // origin and direction together.
        let o = [
            ray.origin.x as f64 * n,
            ray.origin.y as f64 * n,
            ray.origin.z as f64,
        ];
        let d = [ray.dir.x as f64 * n, ray.dir.y as f64 * n, ray.dir.z as f64];
        // A flat field has a box of no thickness: pad it, so that the walk
        // has a piece of path either side of the surface.
        let (z_lo, z_hi) = (self.z_min as f64, self.z_max as f64);
        let pad = 1e-6 * (1.0 + z_lo.abs().max(z_hi.abs()));
        let slabs = [(0.0, n), (0.0, n), (z_lo - pad, z_hi + pad)];
        let (mut t0, mut t1) = (0.0f64, t_max as f64);
        for ((lo, hi), (o, d)) in slabs.into_iter().zip(o.into_iter().zip(d)) {
            if d == 0.0 {
                // Closed slabs: a ray exactly along the square's edge is in.
                if o < lo || o > hi {
                    return (None, 0);
                }
            } else {
                let (a, b) = ((lo - o) / d, (hi - o) / d);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return (None, 0);
        }
        let mut walk = Walk {
            field: self,
            o,
            d,
            t_max: t_max as f64,
            t_max32: t_max,
            prev: None,
            visited: 0,
        };
        let found = walk.visit(self.levels.len(), 0, 0, t0, t1);
        let hit = found.map(|f| PrimHit {
            t: f.t,
            u: f.fx as f32,
            v: f.fy as f32,
            // At most 65535² cells: the index fits in u32.
            face: (f.cj * self.cells + f.ci) as u32,
        });
        (hit, walk.visited)
    }
}

/// A hit found by the walk: distance, cell and cell-local position.
struct Found {
    t: f32,
    ci: usize,
    cj: usize,
    fx: f64,
    fy: f64,
}

/// One ray's walk through the pyramid.
struct Walk<'a> {
    field: &'a Heightfield,
    o: [f64; 3],
    d: [f64; 3],
    t_max: f64,
    t_max32: f32,
    /// f at the start of the next piece of path, when the piece before ended
    /// there on a drawn triangle; None after a hole or a skipped block.
    prev: Option<f64>,
    visited: usize,
}

impl Walk<'_> {
    /// Walks block (bx, by) of `level` (0: a single cell) over `[t0, t1]`,
    /// the part of the ray above it.
    fn visit(&mut self, level: usize, bx: usize, by: usize, t0: f64, t1: f64) -> Option<Found> {
        if level == 0 {
            return self.cell(bx, by, t0, t1);
        }
        let field = self.field;
        let [lo, hi] = field
            .levels
            .get(level - 1)
            .and_then(|l| l.range.get(by * l.side + bx))
            .map_or([1.0, 0.0], |r| r.map(f64::from));
        // Nothing to meet here: no triangles, or the ray passes wholly above
        // or below them. The margin is far above the rounding of z, so that
        // no crossing is ever stepped over; a block stepped over holds none,
        // so no sign needs carrying past it.
        let (z0, z1) = (self.o[2] + self.d[2] * t0, self.o[2] + self.d[2] * t1);
        let margin = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
        if lo > hi || z0.min(z1) > hi + margin || z0.max(z1) < lo - margin {
            self.prev = None;
            return None;
        }
        let (span, side) = match level {
            1 => (1, field.cells),
            _ => field
                .levels
                .get(level - 2)
                .map_or((1, field.cells), |l| (l.span, l.side)),
        };
        let s = span as f64;
        let first = |b: usize| b * BRANCH;
        let end = |b: usize| (b * BRANCH + BRANCH).min(side);
        let start = |o: f64, d: f64, b: usize| -> usize {
            let i = ((o + d * t0) / s).floor().max(0.0) as usize;
            i.clamp(first(b), end(b).saturating_sub(1).max(first(b)))
        };
        let (mut ix, mut iy) = (
            start(self.o[0], self.d[0], bx),
            start(self.o[1], self.d[1], by),
        );
        // The distance to the next child boundary ahead, computed afresh
        // from the boundary each time (no accumulated increments), with the
        // same arithmetic at every level: a block's last child ends exactly
        // where the block does.
        let boundary = |i: usize, o: f64, d: f64| -> f64 {
            if d > 0.0 {
                ((i + 1) as f64 * s - o) / d
            } else if d < 0.0 {
                (i as f64 * s - o) / d
            } else {
                f64::INFINITY
            }
        };
        let mut t = t0;
        loop {
            let tx = boundary(ix, self.o[0], self.d[0]);
            let ty = boundary(iy, self.o[1], self.d[1]);
            let t_exit = tx.min(ty).min(t1).max(t);
            if let Some(found) = self.visit(level - 1, ix, iy, t, t_exit) {
                return Some(found);
            }
            if t_exit >= t1 {
                return None;
            }
            let (i, d, b) = if tx <= ty {
                (&mut ix, self.d[0], bx)
            } else {
                (&mut iy, self.d[1], by)
            };
            if d > 0.0 && *i + 1 < end(b) {
                *i += 1;
            } else if d < 0.0 && *i > first(b) {
                *i -= 1;
            } else {
                return None;
            }
            t = t_exit;
        }
    }

    /// The two triangles of cell (ci, cj) over `[ta, tb]`.
    fn cell(&mut self, ci: usize, cj: usize, ta: f64, tb: f64) -> Option<Found> {
        self.visited += 1;
        let h = self.field.corners(ci, cj);
        let (lower, upper) = present(&h);
        if !lower && !upper {
            self.prev = None;
            return None;
        }
        // g = fx + fy − 1: negative over the lower triangle, positive over
        // the upper one, zero on the diagonal.
        let g0 = (self.o[0] - ci as f64) + (self.o[1] - cj as f64) - 1.0;
        let dg = self.d[0] + self.d[1];
        let (ga, gb) = (g0 + dg * ta, g0 + dg * tb);
        if (ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0) {
            let tm = (-g0 / dg).max(ta).min(tb);
            let first_upper = ga > 0.0;
            let drawn = |on_upper: bool| if on_upper { upper } else { lower };
            if let Some(found) = self.piece(ci, cj, &h, first_upper, drawn(first_upper), ta, tm) {
                return Some(found);
            }
            self.piece(ci, cj, &h, !first_upper, drawn(!first_upper), tm, tb)
        } else {
            let g = ga + gb;
            // A path along the diagonal lies on both triangles: either will
            // do, as long as it is drawn.
            let on_upper = if g == 0.0 { !lower } else { g > 0.0 };
            let drawn = if on_upper { upper } else { lower };
            self.piece(ci, cj, &h, on_upper, drawn, ta, tb)
        }
    }

    /// The piece of path `[ta, tb]` over one triangle (`drawn` unless a
    /// hole): a hit where f changes sign.
    #[allow(clippy::too_many_arguments)]
    fn piece(
        &mut self,
        ci: usize,
        cj: usize,
        h: &Corners,
        upper: bool,
        drawn: bool,
        ta: f64,
        tb: f64,
    ) -> Option<Found> {
        if !drawn {
            self.prev = None;
            return None;
        }
        let (o, d) = (self.o, self.d);
        let local = |t: f64| (o[0] + d[0] * t - ci as f64, o[1] + d[1] * t - cj as f64);
        let f = |t: f64| {
            let (fx, fy) = local(t);
            o[2] + d[2] * t - plane_height(h, upper, fx, fy)
        };
        let fa = self.prev.unwrap_or_else(|| f(ta));
        let fb = f(tb);
        self.prev = Some(fb);
        let mut candidates = [None; 3];
        if fa == 0.0 {
            candidates[0] = Some(ta);
        }
        if fa != 0.0 && fb != 0.0 && (fa > 0.0) != (fb > 0.0) {
            candidates[1] = Some(ta + (tb - ta) * (fa / (fa - fb)));
        }
        if fb == 0.0 {
            candidates[2] = Some(tb);
        }
        candidates.into_iter().flatten().find_map(|t| {
            let t32 = t as f32;
            // The first root past the origin: a ray starting on the surface
            // does not hit it at t = 0 but may further on.
            (t > 0.0 && t < self.t_max && t32 > 0.0 && t32 < self.t_max32).then(|| {
                let (fx, fy) = local(t);
                Found {
                    t: t32,
                    ci,
                    cj,
                    fx: fx.clamp(0.0, 1.0),
                    fy: fy.clamp(0.0, 1.0),
                }
            })
        })
    }
}

impl Primitive for Heightfield {
    fn bounds(&self) -> Aabb {
        Aabb::new(
            Vec3::new(0.0, 0.0, self.z_min),
            Vec3::new(1.0, 1.0, self.z_max),
        )
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        self.walk(ray, t_max).0
    }

    /// Flat shading on the triangle hit. The hit keeps its cell and
    /// cell-local position; a hit that rounding puts on the other side of
    /// the diagonal is on the shared edge, where either triangle is right,
    /// unless that one is a hole.
    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let cell = hit.face as usize;
        let (ci, cj) = (cell % self.cells, cell / self.cells);
        let h = self.corners(ci, cj);
        let (lower, upper) = present(&h);
        if cj >= self.cells || !(lower || upper) {
            return SurfaceInteraction::flat(ray.at(hit.t), Vec3::Z);
        }
        let (fx, fy) = (
            (hit.u as f64).clamp(0.0, 1.0),
            (hit.v as f64).clamp(0.0, 1.0),
        );
        let on_upper = if fx + fy > 1.0 { upper } else { !lower };
        let n = self.cells as f64;
        let (bx, by) = plane_slopes(&h, on_upper);
        // Slopes per unit of x and y, not per cell.
        let (sx, sy) = (bx * n, by * n);
        let x = (ci as f64 + fx) / n;
        let y = (cj as f64 + fy) / n;
        let z = plane_height(&h, on_upper, fx, fy);
        let normal = glam::DVec3::new(-sx, -sy, 1.0).normalize().as_vec3();
        SurfaceInteraction {
            point: Vec3::new(x as f32, y as f32, z as f32),
            geometric_normal: normal,
            shading_normal: normal,
            uv: Vec2::new(x as f32, y as f32),
            dpdu: Vec3::new(1.0, 0.0, sx as f32),
            dpdv: Vec3::new(0.0, 1.0, sy as f32),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::heightfield::parse_heightfield;

    fn field(n: u32, height: impl Fn(f32, f32) -> f32) -> Heightfield {
        let s = (n - 1) as f32;
        let heights = (0..n * n)
            .map(|k| height((k % n) as f32 / s, (k / n) as f32 / s))
            .collect();
        Heightfield::new(HeightSamples { size: n, heights }).unwrap()
    }

    fn close(a: Vec3, b: Vec3, eps: f32) -> bool {
        (a - b).length() < eps
    }

    /// Fixed-seed xorshift, 0..1.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// Every drawn triangle tested, in f64 with a hair of tolerance on the
    /// barycentrics (Möller–Trumbore): the reference the walk must agree
    /// with.
    fn brute_force(f: &Heightfield, ray: &Ray) -> Option<f64> {
        let n = f.cells as f64;
        let o = ray.origin.as_dvec3();
        let d = ray.dir.as_dvec3();
        let mut best: Option<f64> = None;
        for cj in 0..f.cells {
            for ci in 0..f.cells {
                let h = f.corners(ci, cj);
                let (lower, upper) = present(&h);
                let p = |i: usize, j: usize, z: f64| {
                    glam::DVec3::new((ci + i) as f64 / n, (cj + j) as f64 / n, z)
                };
                let [h00, h10, h01, h11] = h;
                let tris = [
                    (lower, [p(0, 0, h00), p(1, 0, h10), p(0, 1, h01)]),
                    (upper, [p(1, 0, h10), p(1, 1, h11), p(0, 1, h01)]),
                ];
                for (drawn, [a, b, c]) in tris {
                    if !drawn {
                        continue;
                    }
                    let (e1, e2) = (b - a, c - a);
                    let pv = d.cross(e2);
                    let det = e1.dot(pv);
                    if det.abs() < 1e-300 {
                        continue;
                    }
                    let tv = o - a;
                    let u = tv.dot(pv) / det;
                    let qv = tv.cross(e1);
                    let v = d.dot(qv) / det;
                    let t = e2.dot(qv) / det;
                    let tol = 1e-9;
                    if u >= -tol && v >= -tol && u + v <= 1.0 + tol && t > 0.0 {
                        best = Some(best.map_or(t, |b: f64| b.min(t)));
                    }
                }
            }
        }
        best
    }

    #[test]
    fn flat_field_from_above_at_the_exact_distance() {
        let f = field(9, |_, _| 0.5);
        for (origin, dir) in [
            (Vec3::new(0.3, 0.6, 2.0), -Vec3::Z),
            (Vec3::new(0.0, 0.0, 2.0), -Vec3::Z),
            (Vec3::new(1.0, 1.0, 2.0), -Vec3::Z),
            (Vec3::new(0.1, 0.2, 1.5), Vec3::new(0.3, 0.4, -1.0)),
        ] {
            let r = Ray::new(origin, dir);
            let hit = f.intersect(&r, f32::INFINITY).unwrap();
            let expected = (origin.z - 0.5) / -r.dir.z;
            assert!((hit.t - expected).abs() < 1e-6, "{origin:?}: {}", hit.t);
            let s = f.surface(&r, &hit);
            assert_eq!(s.geometric_normal, Vec3::Z);
            assert_eq!(s.shading_normal, Vec3::Z);
            let p = r.at(hit.t);
            assert!(close(s.point, p, 1e-6), "{:?} {p:?}", s.point);
            assert!((s.uv - Vec2::new(p.x, p.y)).length() < 1e-6);
            assert!(close(s.dpdu, Vec3::X, 1e-6) && close(s.dpdv, Vec3::Y, 1e-6));
        }
        assert_eq!(
            f.bounds(),
            Aabb::new(Vec3::new(0.0, 0.0, 0.5), Vec3::new(1.0, 1.0, 0.5))
        );
        assert!(!f.is_closed());
        // Beyond t_max and behind the origin: nothing.
        let r = Ray::new(Vec3::new(0.3, 0.6, 2.0), -Vec3::Z);
        assert!(f.intersect(&r, 1.5).is_none());
        assert!(f.intersect(&r, 1.500_1).is_some());
        let up = Ray::new(Vec3::new(0.3, 0.6, 2.0), Vec3::Z);
        assert!(f.intersect(&up, f32::INFINITY).is_none());
    }

    #[test]
    fn tilted_field_has_the_tilted_normal() {
        // z = x: normal (−1, 0, 1)/√2 on both triangles of every cell.
        let f = field(5, |x, _| x);
        for (x, y) in [(0.3, 0.7), (0.6, 0.1), (0.125, 0.875), (0.9, 0.95)] {
            let r = Ray::new(Vec3::new(x, y, 3.0), -Vec3::Z);
            let hit = f.intersect(&r, f32::INFINITY).unwrap();
            assert!((hit.t - (3.0 - x)).abs() < 1e-6, "{x} {y}: {}", hit.t);
            let s = f.surface(&r, &hit);
            let n = Vec3::new(-1.0, 0.0, 1.0).normalize();
            assert!(
                close(s.geometric_normal, n, 1e-6),
                "{:?}",
                s.geometric_normal
            );
            assert!(close(s.dpdu, Vec3::new(1.0, 0.0, 1.0), 1e-5));
            assert!(close(s.dpdv, Vec3::Y, 1e-5));
            assert!(close(s.point, Vec3::new(x, y, x), 1e-6));
        }
        // Obliquely, the distance is where the ray meets the plane z = x.
        let r = Ray::new(Vec3::new(0.0, 0.5, 1.0), Vec3::new(1.0, 0.0, -1.0));
        let t = f.intersect(&r, f32::INFINITY).unwrap().t;
        assert!((t - 0.5 * 2f32.sqrt()).abs() < 1e-6, "{t}");
    }

    #[test]
    fn holes_let_rays_through() {
        // A hole at sample (1, 1), the middle of a 3 × 3 field: every
        // triangle touches it but the lower one of cell (0, 0) (x + y ≤ ½)
        // and the upper one of cell (1, 1) (x + y ≥ 3/2).
        let mut heights = vec![0.0f32; 9];
        heights[4] = -1000.0;
        let f = Heightfield::new(HeightSamples { size: 3, heights }).unwrap();
        let down = |x: f32, y: f32| Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z);
        assert!(f.intersect(&down(0.1, 0.1), f32::INFINITY).is_some());
        assert!(f.intersect(&down(0.9, 0.9), f32::INFINITY).is_some());
        for (x, y) in [(0.4, 0.4), (0.6, 0.4), (0.4, 0.6), (0.6, 0.6), (0.5, 0.5)] {
            assert!(f.intersect(&down(x, y), f32::INFINITY).is_none(), "{x} {y}");
        }
        // A slanting ray over the hole reaches the far triangle.
        let r = Ray::new(Vec3::new(0.3, 0.3, 0.5), Vec3::new(1.0, 1.0, -1.0));
        let hit = f.intersect(&r, f32::INFINITY).unwrap();
        let p = r.at(hit.t);
        assert!(p.x + p.y > 1.5 && p.z.abs() < 1e-6, "{p:?}");
        // NaN read from a file is a hole as well; all holes: no field.
        let mut file = vec![0.0f32; 4];
        file[0] = f32::NAN;
        let bytes = crate::formats::heightfield::write_heightfield(
            &HeightSamples {
                size: 2,
                heights: file,
            },
            true,
        );
        let f = Heightfield::new(parse_heightfield(&bytes, "nan.hf").unwrap()).unwrap();
        assert!(f.intersect(&down(0.1, 0.1), f32::INFINITY).is_none());
        assert!(f.intersect(&down(0.9, 0.9), f32::INFINITY).is_some());
        let all = HeightSamples {
            size: 2,
            heights: vec![-1000.0, 0.0, 0.0, -2000.0],
        };
        assert!(Heightfield::new(all).is_none());
        let odd = HeightSamples {
            size: 3,
            heights: vec![0.0; 8],
        };
        assert!(Heightfield::new(odd).is_none());
        let tiny = HeightSamples {
            size: 1,
            heights: vec![0.0],
        };
        assert!(Heightfield::new(tiny).is_none());
    }

    #[test]
    fn rays_along_edges_and_diagonals_do_not_leak() {
        // 17 × 17 random heights in 0.1..0.9. Each ray runs from z = 2 to
        // z = 0 between two points of the square, so it must cross the
        // surface; the points lie on a 1/64 grid (4 to a cell), so many rays
        // run exactly along cell edges or the split diagonals, or through
        // corners.
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let n = 17u32;
        let heights = (0..n * n).map(|_| 0.1 + 0.8 * rng.next()).collect();
        let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
        let toward_middle = |a: f32, step: f32| if a < 0.5 { a + step } else { a - step };
        let mut rays = 0;
        for a in 0..=64 {
            for b in 0..=64 {
                let (x, y) = (a as f32 / 64.0, b as f32 / 64.0);
                // The split diagonals run along (1, −1): go that way or back,
                // whichever has more room in the square (none at the corners
                // (0, 0) and (1, 1), where the ray is vertical).
                let (ahead, back) = ((1.0 - x).min(y), x.min(1.0 - y));
                let anti = if ahead >= back {
                    ahead.min(0.25)
                } else {
                    -back.min(0.25)
                };
                let ends = [
                    (x, y),
                    (toward_middle(x, 0.25), y),
                    (x, toward_middle(y, 0.25)),
                    (x + anti, y - anti),
                    (toward_middle(x, 0.25), toward_middle(y, 0.25)),
                    (toward_middle(x, 0.15), toward_middle(y, 0.2)),
                ];
                for (ex, ey) in ends {
                    let from = Vec3::new(x, y, 2.0);
                    let to = Vec3::new(ex, ey, 0.0);
                    let r = Ray::new(from, to - from);
                    let hit = f.intersect(&r, f32::INFINITY);
                    let Some(hit) = hit else {
                        panic!("leak: {from:?} -> {to:?}");
                    };
                    let reference = brute_force(&f, &r).expect("reference hit");
                    assert!(
                        (hit.t as f64 - reference).abs() < 1e-5,
                        "{from:?} -> {to:?}: {} vs {reference}",
                        hit.t
                    );
                    let s = f.surface(&r, &hit);
                    assert!(close(s.point, r.at(hit.t), 1e-5));
                    assert!(s.geometric_normal.z > 0.0);
                    rays += 1;
                }
            }
        }
        assert!(rays >= 10_000);
        // The same along the exact lines, but every 1/64 in between too,
        // for vertical rays: all hit.
        for a in 0..=256 {
            let x = a as f32 / 256.0;
            for y in [0.0, 0.5, 1.0, 1.0 - x, x] {
                let r = Ray::new(Vec3::new(x, y, 2.0), -Vec3::Z);
                assert!(f.intersect(&r, f32::INFINITY).is_some(), "{x} {y}");
            }
        }
    }

    #[test]
    fn grazing_rays() {
        // Nearly parallel to a flat field: meets it at x = 0.5.
        let f = field(9, |_, _| 0.5);
        let dir = Vec3::new(1.0, 0.0, -1e-3);
        let r = Ray::new(Vec3::new(-0.5, 0.37, 0.5 + 1e-3), dir);
        let hit = f.intersect(&r, f32::INFINITY).unwrap();
        let p = r.at(hit.t);
        assert!(
            (p.x - 0.5).abs() < 1e-4 && (p.z - 0.5).abs() < 1e-6,
            "{p:?}"
        );
        // Just above and parallel: no hit; exactly in the surface: no panic.
        let above = Ray::new(Vec3::new(-0.5, 0.37, 0.5 + 1e-5), Vec3::X);
        assert!(f.intersect(&above, f32::INFINITY).is_none());
        let inside = Ray::new(Vec3::new(-0.5, 0.37, 0.5), Vec3::X);
        let _ = f.intersect(&inside, f32::INFINITY);
        // Over random terrain at a shallow angle, agreeing with every
        // triangle tested.
        let mut rng = Rng(12345);
        let n = 33u32;
        let heights = (0..n * n).map(|_| 0.3 * rng.next()).collect();
        let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
        for i in 0..200 {
            let y = rng.next();
            let slope = -0.002 - 0.05 * rng.next();
            let o = Vec3::new(-0.2, y, 0.3 + 0.2 * rng.next());
            let r = Ray::new(o, Vec3::new(1.0, 0.1 * rng.next() - 0.05, slope));
            let hit = f.intersect(&r, f32::INFINITY).map(|h| h.t as f64);
            let reference = brute_force(&f, &r);
            match (hit, reference) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-4, "{i}: {a} vs {b}"),
                (a, b) => assert_eq!(a.is_some(), b.is_some(), "{i}: {a:?} vs {b:?}"),
            }
        }
    }

    #[test]
    fn from_below_the_normal_still_points_up() {
        let f = field(4, |_, _| 0.5);
        let r = Ray::new(Vec3::new(0.3, 0.4, -1.0), Vec3::Z);
        let hit = f.intersect(&r, f32::INFINITY).unwrap();
        assert!((hit.t - 1.5).abs() < 1e-6);
        let s = f.surface(&r, &hit);
        assert_eq!(s.geometric_normal, Vec3::Z);
        assert!(s.geometric_normal.dot(r.dir) > 0.0);
    }

    #[test]
    fn outside_the_square_misses() {
        let f = field(5, |x, y| x * y);
        for (x, y) in [(1.5, 0.5), (-0.01, 0.5), (0.5, 1.001), (0.5, -3.0)] {
            let r = Ray::new(Vec3::new(x, y, 2.0), -Vec3::Z);
            assert!(f.intersect(&r, f32::INFINITY).is_none(), "{x} {y}");
        }
        // Passing beside the square, and away from it.
        let beside = Ray::new(Vec3::new(-1.0, 1.5, 0.5), Vec3::X);
        assert!(f.intersect(&beside, f32::INFINITY).is_none());
        let away = Ray::new(Vec3::new(-1.0, 0.5, 0.5), -Vec3::X);
        assert!(f.intersect(&away, f32::INFINITY).is_none());
        // Non-finite rays and limits: no hit, no panic.
        let bad = Ray {
            origin: Vec3::new(f32::NAN, 0.5, 1.0),
            dir: -Vec3::Z,
        };
        assert!(f.intersect(&bad, f32::INFINITY).is_none());
        let r = Ray::new(Vec3::new(0.5, 0.5, 2.0), -Vec3::Z);
        assert!(f.intersect(&r, f32::NAN).is_none());
        assert!(f.intersect(&r, 0.0).is_none());
    }

    #[test]
    fn a_big_field_is_walked_not_searched() {
        // 1025 × 1025 smooth terrain with a little noise.
        let n = 1025u32;
        let mut rng = Rng(7);
        let s = (n - 1) as f32;
        let heights = (0..n * n)
            .map(|k| {
                let (x, y) = ((k % n) as f32 / s, (k / n) as f32 / s);
                0.5 + 0.2 * (7.0 * x).sin() * (5.0 * y).cos() + 0.001 * rng.next()
            })
            .collect();
        let f = Heightfield::new(HeightSamples { size: n, heights }).unwrap();
        let per_sample = f.heap_bytes() as f64 / (n as f64 * n as f64);
        assert!(per_sample < 4.2, "{per_sample} bytes a sample");
        // The height under (x, y), straight from the samples: the check of
        // each hit, O(1) a ray.
        let surface_at = |x: f32, y: f32| -> f64 {
            let (gx, gy) = (x as f64 * 1024.0, y as f64 * 1024.0);
            let (ci, cj) = (
                (gx.floor() as usize).min(1023),
                (gy.floor() as usize).min(1023),
            );
            let (fx, fy) = (gx - ci as f64, gy - cj as f64);
            plane_height(&f.corners(ci, cj), fx + fy > 1.0, fx, fy)
        };
        let mut steep_cells = 0;
        for i in 0..2000 {
            let steep = i % 2 == 0;
            let o = Vec3::new(rng.next(), rng.next(), 1.0 + rng.next());
            let a = rng.next() * std::f32::consts::TAU;
            let slope = if steep {
                -3.0
            } else {
                -0.05 - 0.3 * rng.next()
            };
            let r = Ray::new(o, Vec3::new(a.cos(), a.sin(), slope));
            let (hit, cells) = f.walk(&r, f32::INFINITY);
            // Never more cells than the path crosses (about 2·1024 for the
            // longest), never all of them.
            assert!(cells <= 3 * 1024, "{i}: {cells} cells");
            if steep {
                steep_cells += cells;
            }
            if let Some(hit) = hit {
                let p = r.at(hit.t);
                let z = surface_at(p.x, p.y);
                assert!((p.z as f64 - z).abs() < 1e-4, "{i}: {p:?} vs {z}");
                assert!(f.surface(&r, &hit).geometric_normal.z > 0.0);
            }
            // Steep rays start above every height and come down inside or
            // near the square: they hit unless they leave it first.
            if steep {
                let down = r.at((o.z - 0.29) / -r.dir.z);
                let inside = (0.0..=1.0).contains(&down.x) && (0.0..=1.0).contains(&down.y);
                assert!(!inside || hit.is_some(), "{i}: missed");
            }
        }
        // Between the field's lowest and highest heights a steep ray's path
        // crosses some 190 cells in xy; the walk looks at a few of them near
        // the hit, stepping over whole blocks elsewhere.
        let mean = steep_cells as f64 / 1000.0;
        assert!(mean < 16.0, "{mean} cells a steep ray");
    }

    #[test]
    fn odd_input_never_panics() {
        // Extreme and non-finite heights, holes scattered, rays from
        // anywhere (inside the box too), tiny and huge limits, and hits
        // made up rather than found.
        let mut rng = Rng(99);
        for size in [2u32, 3, 9, 10, 65] {
            let heights = (0..size * size)
                .map(|_| match (rng.next() * 8.0) as u32 {
                    0 => -1000.0,
                    1 => f32::NAN,
                    2 => f32::INFINITY,
                    3 => 1e38,
                    4 => -1e38,
                    _ => rng.next(),
                })
                .collect();
            let Some(f) = Heightfield::new(HeightSamples { size, heights }) else {
                continue;
            };
            let b = f.bounds();
            assert!(b.min.is_finite() && b.max.is_finite());
            for _ in 0..2000 {
                let o = Vec3::new(rng.next(), rng.next(), rng.next()) * 3.0 - 1.0;
                let d = Vec3::new(rng.next(), rng.next(), rng.next()) * 2.0 - 1.0;
                if d.length() < 1e-3 {
                    continue;
                }
                let r = Ray::new(o, d);
                for t_max in [f32::INFINITY, 1e-7, 0.5] {
                    if let Some(hit) = f.intersect(&r, t_max) {
                        assert!(hit.t > 0.0 && hit.t < t_max);
                        let s = f.surface(&r, &hit);
                        assert!((s.geometric_normal.length() - 1.0).abs() < 1e-5);
                    }
                }
            }
            for face in [0, 1, u32::MAX, size * size * 3] {
                let hit = PrimHit {
                    t: 1.0,
                    u: f32::NAN,
                    v: 2.0,
                    face,
                };
                let _ = f.surface(&Ray::new(Vec3::ZERO, Vec3::Z), &hit);
            }
        }
        // Random bytes as a file: an error or samples, never a panic.
        for len in [0usize, 3, 4, 8, 19, 20, 21, 40] {
            let bytes: Vec<u8> = (0..len).map(|_| (rng.next() * 256.0) as u8).collect();
            let _ = parse_heightfield(&bytes, "noise.hf");
        }
    }
}
