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

    /// The heights as `new` kept them (non-finite ones made holes): what a
    /// heightfield file must hold to be read back as this field.
    pub fn samples(&self) -> HeightSamples {
        HeightSamples {
            size: self.size as u32,
            heights: self.heights.clone(),
        }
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
#[path = "heightfield_tests.rs"]
mod tests;
