//! Uniform grid (`--accel grid`): the scene box cut into equal voxels, each
//! listing the primitives whose boxes overlap it, walked along the ray with
//! the 3D-DDA of Amanatides & Woo ("A Fast Voxel Traversal Algorithm for
//! Ray Tracing", Eurographics 1987), the scheme of the source text's shadow
//! cache and ray-id articles.
//!
//! Storage is compact: one offset per cell into a single flat array of
//! references (cell `c` owns `refs[offsets[c]..offsets[c + 1]]`), built in
//! two passes (count, then fill), so a cell costs four bytes and a reference
//! four more, with no per-cell allocation.
//!
//! Resolution follows Klimaszewski's heuristic ("Faster Ray Tracing Using
//! Adaptive Grids", IEEE CG&A 1997, after Cleary & Wyvill): with N
//! primitives in a box of extents d and volume V, axis i gets
//! `d_i · ∛(λN / V)` cells, so cells are as near cubic as the box allows and
//! there are about λ cells per primitive. We chose it over Woo's rule (a
//! fixed number of cells per axis from the object count) because the SPD
//! scenes are far from cubic (a flat floor under a tree, a field of gears):
//! cubic cells keep the DDA's steps along each axis of equal worth and the
//! expected number of objects per cell alike, whatever the aspect ratio. An
//! axis that would get less than one cell (a flat scene) gets one, and the
//! others share λN among themselves. The total is capped (`MAX_CELLS`, and
//! `MAX_REFERENCES` for the references) so memory stays bounded whatever the
//! scene or the `--grid-res` asked for; the resolution actually built is the
//! one `resolution()` and the statistics report.
//!
//! Traversal stops as soon as the nearest hit found lies inside the current
//! voxel: a hit beyond it may be beaten by an object of a later voxel, so the
//! walk goes on, keeping the nearest hit so far. Mailboxing with ray ids (the
//! source text: "I store a ray_id with every object to insure that any given
//! ray is tested for intersection with an object ONLY ONCE even if it spans
//! multiple voxels") uses the per-thread `Scratch::mailbox`, never a field of
//! the shared primitive, so it is correct on any number of threads. Because
//! the nearest-so-far hit survives from voxel to voxel, an object tested in
//! an earlier voxel whose hit lay beyond it is still found when the walk
//! reaches that hit.

use super::{AccelOptions, Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit, PrimBox, PrimId, PrimKind};
use crate::math::{Aabb, Ray, Vec3};

/// Cells per primitive the heuristic aims for (λ) unless `--grid-density`
/// says otherwise. Measured (CPU time, one thread, `--spd`) on balls,
/// gears, mount, rings and tree: λ = 2 and 4 took the same total time
/// within 1 %, 1 and 8 some 4 to 8 % more; per scene the best lay between
/// 1 (balls, mount) and 4 (rings).
pub const DEFAULT_DENSITY: f32 = 4.0;
/// At most this many cells (64 MiB of offsets).
pub const MAX_CELLS: u64 = 1 << 24;
/// At most this many references (256 MiB); a finer grid that would need
/// more is coarsened until it fits.
pub const MAX_REFERENCES: u64 = 1 << 26;
/// Primitive boxes are widened by this fraction of a cell before they are
/// binned, so that a surface lying on a cell boundary is listed on both
/// sides and rounding in the walk cannot step past it.
const BOUNDARY_SLACK: f32 = 1e-4;

#[derive(Clone, Debug)]
pub struct UniformGrid {
    /// The voxelised box: the scene's box, slightly padded; empty when no
    /// primitive has a finite box.
    bounds: Aabb,
    resolution: [u32; 3],
    cell_size: Vec3,
    inv_cell_size: Vec3,
    /// `cells + 1` offsets into `refs`.
    offsets: Vec<u32>,
    refs: Vec<PrimId>,
    /// Primitives kept out of the cells and tested by every ray: those
    /// without a finite box (so no input, however odd, is dropped) and a few
    /// outsized ones (`take_outsized`).
    outside: Vec<PrimId>,
    empty_cells: usize,
}

/// Klimaszewski's resolution for `prims` primitives in a box of `extent`
/// with `density` cells per primitive (see the file header), before caps.
pub fn auto_resolution(extent: Vec3, prims: usize, density: f32) -> [u32; 3] {
    let density = if density.is_finite() && density > 0.0 {
        density as f64
    } else {
        DEFAULT_DENSITY as f64
    };
    let target = (density * prims as f64).clamp(1.0, MAX_CELLS as f64);
    let e = extent.to_array().map(|x| x as f64);
    // Axes that get a single cell: degenerate ones, and then any that would
    // get less than one cell at the density of the others.
    let mut flat = e.map(|x| !(x.is_finite() && x > 0.0));
    loop {
        let live: Vec<usize> = (0..3).filter(|&a| !flat[a]).collect();
        if live.is_empty() {
            return [1, 1, 1];
        }
        let volume: f64 = live.iter().map(|&a| e[a]).product();
        let per_unit = (target / volume).powf(1.0 / live.len() as f64);
        let thinnest = live
            .iter()
            .copied()
            .filter(|&a| e[a] * per_unit < 1.0)
            .min_by(|&a, &b| e[a].total_cmp(&e[b]));
        match thinnest {
            Some(a) => flat[a] = true,
            None => {
                let mut res = [1u32; 3];
                for &a in &live {
                    res[a] = (e[a] * per_unit).round().clamp(1.0, MAX_CELLS as f64) as u32;
                }
                return res;
            }
        }
    }
}

/// Product of the axes, without overflow.
fn cell_count(r: [u32; 3]) -> u64 {
    r.iter().map(|&x| x as u64).product()
}

/// `r` scaled down, keeping its proportions as far as whole cells allow,
/// until it has at most `max` cells.
fn fit_cells(mut r: [u32; 3], max: u64) -> [u32; 3] {
    while cell_count(r) > max {
        let f = (max as f64 / cell_count(r) as f64).cbrt();
        // `floor(x·f) < x` for any x > 1, so each round shrinks some axis.
        r = r.map(|x| ((x as f64 * f).floor() as u32).max(1));
    }
    r
}

/// An object is outsized when its box spans at least this fraction of the
/// scene box along two axes (a floor, a wall)...
const OUTSIZED_SPAN: f32 = 0.5;
/// ...and outsized objects are kept out of the grid only when there are at
/// most this many (each costs a test on every ray)...
const MAX_OUTSIZED: usize = 16;
/// ...and the box of the others is at most this fraction of the scene box
/// (the product of the ratios of the extents).
const OUTSIZED_SHRINK: f32 = 0.125;

fn union_of(prims: &[PrimBox]) -> Aabb {
    prims.iter().fold(Aabb::EMPTY, |b, p| b.union(&p.bounds))
}

/// Removes from `prims` and returns the few outsized objects under which
/// the rest of the scene sits in a small part of the box: the floor under
/// the SPD sphereflake or tree. Voxelising their box would spend nearly all
/// cells on empty floor and pack the model into a handful of crowded cells
/// (Haines's "teapot in a stadium"); testing them on every ray instead, as
/// Rayshade does with its unbounded objects, costs a few tests per ray and
/// gives the grid the model's own box. A room around a field of objects
/// (the jittered polygons) is left alone: the field fills the room, so the
/// box would hardly shrink.
fn take_outsized(prims: &mut Vec<PrimBox>) -> Vec<PrimId> {
    let extent = union_of(prims).extent();
    let spans = |b: &Aabb| {
        let e = b.extent();
        (0..3)
            .filter(|&a| extent[a] > 0.0 && e[a] >= OUTSIZED_SPAN * extent[a])
            .count()
            >= 2
    };
    let count = prims.iter().filter(|p| spans(&p.bounds)).count();
    if count == 0 || count > MAX_OUTSIZED || count == prims.len() {
        return Vec::new();
    }
    let core = prims
        .iter()
        .filter(|p| !spans(&p.bounds))
        .fold(Aabb::EMPTY, |b, p| b.union(&p.bounds))
        .extent();
    let shrink: f32 = (0..3)
        .filter(|&a| extent[a] > 0.0)
        .map(|a| core[a] / extent[a])
        .product();
    if shrink > OUTSIZED_SHRINK {
        return Vec::new();
    }
    let (out, keep): (Vec<PrimBox>, Vec<PrimBox>) = prims.iter().partition(|p| spans(&p.bounds));
    *prims = keep;
    out.into_iter().map(|p| p.id).collect()
}

/// Whether a box can be binned: finite and not inverted.
fn is_finite_box(b: &Aabb) -> bool {
    b.min.is_finite() && b.max.is_finite() && !b.is_empty()
}

impl UniformGrid {
    pub fn build(prims: Vec<PrimBox>, options: &AccelOptions) -> UniformGrid {
        let (mut bounded, unbounded): (Vec<PrimBox>, Vec<PrimBox>) =
            prims.into_iter().partition(|p| is_finite_box(&p.bounds));
        let mut outside: Vec<PrimId> = unbounded.into_iter().map(|p| p.id).collect();
        outside.extend(take_outsized(&mut bounded));
        let scene = union_of(&bounded);
        if bounded.is_empty() {
            return UniformGrid {
                bounds: Aabb::EMPTY,
                resolution: [1, 1, 1],
                cell_size: Vec3::ZERO,
                inv_cell_size: Vec3::ZERO,
                offsets: vec![0, 0],
                refs: Vec::new(),
                outside,
                empty_cells: 1,
            };
        }
        let bounds = padded(&scene);
        let density = options.grid_density.unwrap_or(DEFAULT_DENSITY);
        let wanted = match options.grid_resolution {
            Some(r) => r.map(|x| x.max(1)),
            None => auto_resolution(scene.extent(), bounded.len(), density),
        };
        let mut resolution = fit_cells(wanted, MAX_CELLS);
        let mut grid = UniformGrid::empty_frame(bounds, resolution, outside);
        // Coarsen until the references fit (only pathological inputs: many
        // large overlapping objects on a fine grid).
        while grid.reference_count(&bounded) > MAX_REFERENCES && cell_count(resolution) > 1 {
            resolution = resolution.map(|x| (x / 2).max(1));
            grid = UniformGrid::empty_frame(bounds, resolution, std::mem::take(&mut grid.outside));
        }
        grid.bin(&bounded);
        grid
    }

    /// A grid over `bounds` with no references yet.
    fn empty_frame(bounds: Aabb, resolution: [u32; 3], outside: Vec<PrimId>) -> UniformGrid {
        let cells = Vec3::new(
            resolution[0] as f32,
            resolution[1] as f32,
            resolution[2] as f32,
        );
        let cell_size = bounds.extent() / cells;
        UniformGrid {
            bounds,
            resolution,
            cell_size,
            inv_cell_size: cell_size.recip(),
            offsets: Vec::new(),
            refs: Vec::new(),
            outside,
            empty_cells: 0,
        }
    }

    /// The cells a box overlaps, inclusive, clamped to the grid.
    fn cell_range(&self, b: &Aabb) -> ([u32; 3], [u32; 3]) {
        let slack = self.cell_size * BOUNDARY_SLACK;
        let lo = (b.min - slack - self.bounds.min) * self.inv_cell_size;
        let hi = (b.max + slack - self.bounds.min) * self.inv_cell_size;
        let clamp = |x: f32, a: usize| -> u32 {
            // Float-to-int casts saturate (NaN gives 0), so this never panics.
            (x.floor() as i64).clamp(0, self.resolution[a] as i64 - 1) as u32
        };
        (
            [0, 1, 2].map(|a| clamp(lo[a], a)),
            [0, 1, 2].map(|a| clamp(hi[a], a)),
        )
    }

    fn reference_count(&self, prims: &[PrimBox]) -> u64 {
        prims
            .iter()
            .map(|p| {
                let (lo, hi) = self.cell_range(&p.bounds);
                (0..3).map(|a| (hi[a] - lo[a] + 1) as u64).product::<u64>()
            })
            .sum()
    }

    #[inline(always)]
    fn cell_index(&self, x: u32, y: u32, z: u32) -> usize {
        let [rx, ry, _] = self.resolution;
        x as usize + rx as usize * (y as usize + ry as usize * z as usize)
    }

    /// Fills `offsets` and `refs`: count per cell, prefix sums, then place.
    fn bin(&mut self, prims: &[PrimBox]) {
        let cells = cell_count(self.resolution) as usize;
        let ranges: Vec<_> = prims.iter().map(|p| self.cell_range(&p.bounds)).collect();
        let mut offsets = vec![0u32; cells + 1];
        let each_cell = |(lo, hi): &([u32; 3], [u32; 3]), f: &mut dyn FnMut(usize)| {
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    for x in lo[0]..=hi[0] {
                        f(self.cell_index(x, y, z));
                    }
                }
            }
        };
        for r in &ranges {
            each_cell(r, &mut |c| offsets[c + 1] += 1);
        }
        let empty_cells = offsets[1..].iter().filter(|&&n| n == 0).count();
        for c in 0..cells {
            offsets[c + 1] += offsets[c];
        }
        // Every slot is overwritten below; the placeholder is never read.
        let mut refs = vec![PrimId::new(PrimKind::Sphere, 0); offsets[cells] as usize];
        let mut cursor = offsets[..cells].to_vec();
        for (p, r) in prims.iter().zip(&ranges) {
            each_cell(r, &mut |c| {
                refs[cursor[c] as usize] = p.id;
                cursor[c] += 1;
            });
        }
        self.offsets = offsets;
        self.refs = refs;
        self.empty_cells = empty_cells;
    }

    /// Cells along x, y and z.
    pub fn resolution(&self) -> [u32; 3] {
        self.resolution
    }

    pub fn cells(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    pub fn empty_cells(&self) -> usize {
        self.empty_cells
    }

    /// Primitives tested by every ray instead of being binned.
    pub fn outside(&self) -> usize {
        self.outside.len()
    }

    /// References from cells to primitives (a primitive counts once per
    /// cell it overlaps).
    pub fn references(&self) -> usize {
        self.refs.len()
    }

    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.offsets.capacity() * size_of::<u32>()
            + (self.refs.capacity() + self.outside.capacity()) * size_of::<PrimId>()
    }

    /// The primitives listed in `cell` (none for an index out of range).
    #[inline(always)]
    fn cell_refs(&self, cell: usize) -> &[PrimId] {
        match (self.offsets.get(cell), self.offsets.get(cell + 1)) {
            (Some(&a), Some(&b)) => self.refs.get(a as usize..b as usize).unwrap_or(&[]),
            _ => &[],
        }
    }

    /// The nearest hit below `t_max` under the current ray id.
    fn walk_nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let mut best = Nearest::below(t_max);
        for &id in &self.outside {
            if let Some(h) = geom.intersect(id, ray, best.limit, s) {
                best.offer(h, geom.slot(id));
            }
        }
        let Some(mut walk) = Walk::start(self, ray, best.limit) else {
            return best.hit;
        };
        loop {
            s.counters.cells_visited += 1;
            for &id in self.cell_refs(walk.cell_index(self)) {
                let slot = geom.slot(id);
                if !s.first_test(slot) {
                    s.counters.mailbox_skips += 1;
                    continue;
                }
                if let Some(h) = geom.intersect(id, ray, best.limit, s) {
                    best.offer(h, slot);
                }
            }
            // A hit inside this voxel cannot be beaten by a later one; a hit
            // beyond it can, so the walk goes on. (On the boundary itself a
            // later voxel could still hold a tie.)
            if best.hit.is_some_and(|h| h.t < walk.exit()) {
                return best.hit;
            }
            if !walk.advance(self, ray) {
                return best.hit;
            }
        }
    }
}

/// The nearest hit so far. Ties at exactly the same distance (coincident
/// faces, shared edges) go to the lower mailbox slot, so the answer does not
/// depend on the order in which voxels meet primitives: for primitives of
/// one kind it is the list's, which keeps the first in scene order.
struct Nearest {
    hit: Option<Hit>,
    slot: usize,
    /// The distance a primitive test must stay below: the caller's limit,
    /// then just above the best hit, so that a tie is still reported.
    limit: f32,
}

impl Nearest {
    fn below(t_max: f32) -> Nearest {
        Nearest {
            hit: None,
            slot: usize::MAX,
            limit: t_max,
        }
    }

    #[inline(always)]
    fn offer(&mut self, h: Hit, slot: usize) {
        let better = match self.hit {
            None => true,
            Some(b) => h.t < b.t || (h.t == b.t && slot < self.slot),
        };
        if better {
            self.hit = Some(h);
            self.slot = slot;
            // The next float up: a hit at exactly `h.t` passes a strict test.
            self.limit = if h.t.is_finite() && h.t >= 0.0 {
                f32::from_bits(h.t.to_bits() + 1)
            } else {
                h.t
            };
        }
    }
}

/// The grid box around `scene`, padded so that surfaces on its faces lie
/// inside and a flat axis still has a cell of nonzero width.
fn padded(scene: &Aabb) -> Aabb {
    let extent = scene.extent();
    let magnitude = scene.min.abs().max(scene.max.abs()).max_element();
    let largest = extent.max_element();
    let pad = if largest > 0.0 {
        largest * 1e-5 + magnitude * 1e-6
    } else {
        // Everything at one point: any small box around it will do.
        magnitude * 1e-6 + 1e-6
    };
    // A flat axis gets a width of a thousandth of the scene.
    let flat = largest.max(1e-3) * 1e-3;
    let half = Vec3::select(
        extent.cmplt(Vec3::splat(flat)),
        Vec3::splat(flat * 0.5),
        Vec3::ZERO,
    );
    Aabb::new(scene.min - half - pad, scene.max + half + pad)
}

/// The state of a 3D-DDA walk (Amanatides & Woo): the current cell, and per
/// axis the ray distance at which the next cell boundary is crossed.
struct Walk {
    cell: [i32; 3],
    step: [i32; 3],
    next: [f32; 3],
    inv_dir: [f32; 3],
    /// Where the ray leaves the grid or reaches `t_max`.
    t_end: f32,
}

impl Walk {
    /// The walk from where the ray enters the grid, if it meets it within
    /// `[0, t_max]`.
    #[inline(always)]
    fn start(grid: &UniformGrid, ray: &Ray, t_max: f32) -> Option<Walk> {
        if grid.refs.is_empty() || !ray.origin.is_finite() || !ray.dir.is_finite() {
            return None;
        }
        let (lo, hi) = (grid.bounds.min, grid.bounds.max);
        let (mut t0, mut t1) = (0.0f32, t_max);
        let mut inv_dir = [0.0f32; 3];
        for a in 0..3 {
            let (o, d) = (ray.origin[a], ray.dir[a]);
            if d == 0.0 {
                // Parallel to this slab: inside it everywhere or nowhere.
                if o < lo[a] || o > hi[a] {
                    return None;
                }
                continue;
            }
            inv_dir[a] = 1.0 / d;
            let (ta, tb) = ((lo[a] - o) * inv_dir[a], (hi[a] - o) * inv_dir[a]);
            t0 = t0.max(ta.min(tb));
            t1 = t1.min(ta.max(tb));
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return None;
        }
        let entry = ray.at(t0);
        let mut walk = Walk {
            cell: [0; 3],
            step: [0; 3],
            next: [f32::INFINITY; 3],
            inv_dir,
            t_end: t1,
        };
        for a in 0..3 {
            let c = ((entry[a] - lo[a]) * grid.inv_cell_size[a]).floor() as i64;
            walk.cell[a] = c.clamp(0, grid.resolution[a] as i64 - 1) as i32;
            let d = ray.dir[a];
            walk.step[a] = if d > 0.0 {
                1
            } else if d < 0.0 {
                -1
            } else {
                0
            };
            walk.next[a] = walk.boundary(grid, ray, a);
        }
        Some(walk)
    }

    /// Distance to the boundary the ray crosses next along axis `a`,
    /// computed from the origin (not accumulated) so no error builds up.
    #[inline(always)]
    fn boundary(&self, grid: &UniformGrid, ray: &Ray, a: usize) -> f32 {
        if self.step[a] == 0 {
            return f32::INFINITY;
        }
        let side = self.cell[a] + (self.step[a] > 0) as i32;
        let plane = grid.bounds.min[a] + side as f32 * grid.cell_size[a];
        (plane - ray.origin[a]) * self.inv_dir[a]
    }

    #[inline(always)]
    fn cell_index(&self, grid: &UniformGrid) -> usize {
        grid.cell_index(
            self.cell[0] as u32,
            self.cell[1] as u32,
            self.cell[2] as u32,
        )
    }

    /// Where the ray leaves the current cell.
    #[inline(always)]
    fn exit(&self) -> f32 {
        self.next[0].min(self.next[1]).min(self.next[2])
    }

    /// Steps into the next cell; false when the ray ends in this one or
    /// leaves the grid. Each step moves one axis one cell in the direction
    /// of the ray, so a walk takes at most the sum of the resolutions.
    #[inline(always)]
    fn advance(&mut self, grid: &UniformGrid, ray: &Ray) -> bool {
        let a = if self.next[0] <= self.next[1] && self.next[0] <= self.next[2] {
            0
        } else if self.next[1] <= self.next[2] {
            1
        } else {
            2
        };
        // A NaN distance ends the walk too.
        let ends_here = self.next[a].is_nan() || self.next[a] >= self.t_end;
        if ends_here || self.step[a] == 0 {
            return false;
        }
        self.cell[a] += self.step[a];
        if self.cell[a] < 0 || self.cell[a] >= grid.resolution[a] as i32 {
            return false;
        }
        self.next[a] = self.boundary(grid, ray, a);
        true
    }
}

impl Accelerator for UniformGrid {
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        s.ensure_mailbox(geom.slot_end());
        s.next_ray_id();
        self.walk_nearest(geom, ray, t_max, s)
    }

    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        s.ensure_mailbox(geom.slot_end());
        s.next_ray_id();
        self.blocker_continued(geom, ray, t_max, s)
    }

    fn blocker_continued(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        s: &mut Scratch,
    ) -> Option<Blocker> {
        s.ensure_mailbox(geom.slot_end());
        for &prim in &self.outside {
            if geom.intersect(prim, ray, t_max, s).is_some() {
                return Some(Blocker { prim, cell: None });
            }
        }
        let mut walk = Walk::start(self, ray, t_max)?;
        loop {
            s.counters.cells_visited += 1;
            let cell = walk.cell_index(self);
            for &prim in self.cell_refs(cell) {
                if !s.first_test(geom.slot(prim)) {
                    s.counters.mailbox_skips += 1;
                    continue;
                }
                if geom.intersect(prim, ray, t_max, s).is_some() {
                    return Some(Blocker {
                        prim,
                        cell: Some(cell as u32),
                    });
                }
            }
            if !walk.advance(self, ray) {
                return None;
            }
        }
    }

    fn cell_blocker(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        cell: u32,
        opaque: &dyn Fn(PrimId) -> bool,
        s: &mut Scratch,
    ) -> Option<PrimId> {
        s.ensure_mailbox(geom.slot_end());
        for &prim in self.cell_refs(cell as usize) {
            // Transparent objects are left to the traversal, untested and
            // unmarked (the source text: the voxel test "ignores transparent
            // objects altogether").
            if !opaque(prim) {
                continue;
            }
            if !s.first_test(geom.slot(prim)) {
                s.counters.mailbox_skips += 1;
                continue;
            }
            if geom.intersect(prim, ray, t_max, s).is_some() {
                return Some(prim);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::ListAccel;
    use crate::geometry::PolygonMode;
    use crate::scene::{Node, Scene};
    use crate::shapes::{Polygon, Shape, Sphere};

    /// A deterministic generator of numbers in [0, 1).
    fn numbers(seed: u32) -> impl FnMut() -> f32 {
        let mut state = seed;
        move || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        }
    }

    fn scene_of(shapes: Vec<Shape>) -> Scene {
        Scene {
            world: shapes
                .into_iter()
                .map(|shape| Node::primitive(shape, 0))
                .collect(),
            ..Scene::default()
        }
    }

    fn triangle(a: Vec3, b: Vec3, c: Vec3) -> Shape {
        Shape::Polygon(Polygon::new(vec![a, b, c]))
    }

    /// Spheres and triangles of mixed sizes in a 10-unit box.
    fn clutter(n: usize, seed: u32) -> Scene {
        let mut r = numbers(seed);
        let shapes = (0..n)
            .map(|i| {
                let p = Vec3::new(r(), r(), r()) * 10.0;
                if i % 3 == 0 {
                    let q = p + Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 4.0;
                    let s = p + Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 4.0;
                    triangle(p, q, s)
                } else {
                    Shape::Sphere(Sphere::new(p, 0.05 + 0.4 * r() * r(), false))
                }
            })
            .collect();
        scene_of(shapes)
    }

    fn with_res(r: [u32; 3]) -> AccelOptions {
        AccelOptions {
            grid_resolution: Some(r),
            ..AccelOptions::default()
        }
    }

    /// Rays from around and inside the box toward random points in it.
    fn rays(n: usize, seed: u32) -> Vec<Ray> {
        let mut r = numbers(seed);
        (0..n)
            .map(|i| {
                let origin = if i % 4 == 0 {
                    Vec3::new(r(), r(), r()) * 10.0
                } else {
                    Vec3::new(r() - 0.5, r() - 0.5, r() - 0.5) * 40.0 + Vec3::splat(5.0)
                };
                let target = Vec3::new(r(), r(), r()) * 10.0;
                Ray::new(origin, target - origin)
            })
            .collect()
    }

    fn assert_agrees_with_list(scene: &Scene, options: &AccelOptions, what: &str) -> usize {
        let (geom, boxes) = Geometry::compile(scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes.clone(), options);
        let list = ListAccel::build(boxes);
        let mut s = Scratch::new();
        let mut hits = 0;
        for (i, ray) in rays(1500, 99).iter().enumerate() {
            let want = list.nearest(&geom, ray, f32::INFINITY, &mut s);
            let got = grid.nearest(&geom, ray, f32::INFINITY, &mut s);
            assert_eq!(
                want.map(|h| (h.prim, h.t)),
                got.map(|h| (h.prim, h.t)),
                "{what}, ray {i}"
            );
            hits += want.is_some() as usize;
            for t_max in [0.5, 3.0, 12.0] {
                assert_eq!(
                    list.blocked(&geom, ray, t_max, &mut s),
                    grid.blocked(&geom, ray, t_max, &mut s),
                    "{what}, ray {i}, t_max {t_max}"
                );
            }
        }
        hits
    }

    #[test]
    fn nearest_and_blocked_agree_with_the_list_at_any_resolution() {
        let scene = clutter(600, 7);
        let hits = assert_agrees_with_list(&scene, &AccelOptions::default(), "auto");
        assert!(hits > 300, "the rays should hit often: {hits}");
        for r in [[1, 1, 1], [37, 1, 5], [3, 60, 2], [64, 64, 64]] {
            assert_agrees_with_list(&scene, &with_res(r), &format!("{r:?}"));
        }
        for n in [1, 2, 5] {
            assert_agrees_with_list(&clutter(n, 3), &AccelOptions::default(), "few");
        }
    }

    #[test]
    fn resolution_follows_the_density_and_the_shape_of_the_box() {
        // A cube: λN cells, the same on each axis.
        let r = auto_resolution(Vec3::splat(10.0), 1000, 4.0);
        assert_eq!(r, [16, 16, 16]);
        // A 4 x 2 x 1 box, 1000 objects at 8 cells each: 10 cells per unit.
        assert_eq!(
            auto_resolution(Vec3::new(4.0, 2.0, 1.0), 1000, 8.0),
            [40, 20, 10]
        );
        // More density, more cells.
        let coarse = cell_count(auto_resolution(Vec3::splat(1.0), 500, 1.0));
        let fine = cell_count(auto_resolution(Vec3::splat(1.0), 500, 8.0));
        assert!((400..=600).contains(&coarse), "{coarse}");
        assert!((3400..=4600).contains(&fine), "{fine}");
        // A bad density falls back to the default.
        assert_eq!(
            auto_resolution(Vec3::splat(10.0), 1000, f32::NAN),
            auto_resolution(Vec3::splat(10.0), 1000, DEFAULT_DENSITY)
        );
    }

    #[test]
    fn flat_and_thin_boxes_give_their_cells_to_the_other_axes() {
        // Flat: the 400 cells go to x and y.
        assert_eq!(
            auto_resolution(Vec3::new(10.0, 10.0, 0.0), 100, 4.0),
            [20, 20, 1]
        );
        // Thin but not flat: less than one cell's worth along z.
        assert_eq!(
            auto_resolution(Vec3::new(10.0, 10.0, 0.01), 100, 4.0),
            [20, 20, 1]
        );
        // A line of objects.
        assert_eq!(
            auto_resolution(Vec3::new(0.0, 50.0, 0.0), 25, 2.0),
            [1, 50, 1]
        );
        assert_eq!(auto_resolution(Vec3::ZERO, 10, 4.0), [1, 1, 1]);
        assert_eq!(auto_resolution(Vec3::splat(f32::NAN), 10, 4.0), [1, 1, 1]);
    }

    #[test]
    fn a_flat_scene_is_traced_like_the_list() {
        let mut r = numbers(5);
        let shapes = (0..300)
            .map(|_| {
                let p = Vec3::new(r() * 10.0, r() * 10.0, 0.0);
                triangle(
                    p,
                    p + Vec3::new(0.7, 0.1, 0.0),
                    p + Vec3::new(0.2, 0.6, 0.0),
                )
            })
            .collect();
        let scene = scene_of(shapes);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        assert_eq!(grid.resolution()[2], 1);
        assert!(grid.resolution()[0] > 10 && grid.resolution()[1] > 10);
        let hits = assert_agrees_with_list(&scene, &AccelOptions::default(), "flat");
        assert!(hits > 100, "{hits}");
        // And forced cells across the flat axis.
        assert_agrees_with_list(&scene, &with_res([8, 8, 8]), "flat, 8^3");
    }

    #[test]
    fn an_empty_scene_has_one_empty_cell_and_no_hits() {
        for grid in [
            UniformGrid::build(Vec::new(), &AccelOptions::default()),
            UniformGrid::build(Vec::new(), &with_res([4, 4, 4])),
        ] {
            assert_eq!(
                (grid.cells(), grid.empty_cells(), grid.references()),
                (1, 1, 0)
            );
            let mut s = Scratch::new();
            let geom = Geometry::default();
            for ray in rays(20, 1) {
                assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut s).is_none());
                assert!(!grid.blocked(&geom, &ray, f32::INFINITY, &mut s));
            }
            assert_eq!(s.counters.cells_visited, 0);
        }
    }

    #[test]
    fn an_override_is_built_as_asked_within_the_cap() {
        let (_, boxes) = Geometry::compile(&clutter(50, 2), PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes.clone(), &with_res([8, 4, 2]));
        assert_eq!(grid.resolution(), [8, 4, 2]);
        assert_eq!(grid.cells(), 64);
        let zero = UniformGrid::build(boxes.clone(), &with_res([0, 3, 0]));
        assert_eq!(zero.resolution(), [1, 3, 1]);
        let huge = UniformGrid::build(boxes.clone(), &with_res([100_000, 100_000, 10]));
        assert!(grid_cells_within_cap(&huge));
        let r = huge.resolution();
        assert!(r[0] > 100 * r[2] && r[0] == r[1], "proportions kept: {r:?}");
        let dense = AccelOptions {
            grid_density: Some(32.0),
            ..AccelOptions::default()
        };
        let sparse = AccelOptions {
            grid_density: Some(1.0),
            ..AccelOptions::default()
        };
        let (a, b) = (
            UniformGrid::build(boxes.clone(), &dense),
            UniformGrid::build(boxes, &sparse),
        );
        assert!(a.cells() > 16 * b.cells() && a.cells() < 48 * b.cells());
    }

    fn grid_cells_within_cap(g: &UniformGrid) -> bool {
        g.cells() as u64 <= MAX_CELLS && cell_count(g.resolution()) == g.cells() as u64
    }

    #[test]
    fn storage_is_one_offset_per_cell_and_one_reference_per_overlap() {
        // Two spheres, each inside one cell of a 4 x 1 x 1 grid, and a long
        // triangle across all four.
        let scene = scene_of(vec![
            Shape::Sphere(Sphere::new(Vec3::new(0.5, 0.5, 0.5), 0.2, false)),
            Shape::Sphere(Sphere::new(Vec3::new(3.5, 0.5, 0.5), 0.2, false)),
            triangle(
                Vec3::ZERO,
                Vec3::new(4.0, 0.0, 0.0),
                Vec3::new(4.0, 1.0, 1.0),
            ),
        ]);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &with_res([4, 1, 1]));
        assert_eq!(grid.offsets.len(), 5);
        assert_eq!(grid.references(), 6);
        assert_eq!(grid.empty_cells(), 0);
        let counts: Vec<usize> = (0..4).map(|c| grid.cell_refs(c).len()).collect();
        assert_eq!(counts, [2, 1, 1, 2]);
    }

    /// One long thin triangle along x through a 16-cell row, for counting.
    fn long_triangle_grid() -> (Geometry, UniformGrid) {
        let scene = scene_of(vec![triangle(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(16.0, 0.0, 1.0),
            Vec3::new(16.0, 1.0, 1.0),
        )]);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        (geom, UniformGrid::build(boxes, &with_res([16, 1, 1])))
    }

    #[test]
    fn an_object_across_many_voxels_is_tested_once_per_ray() {
        let (geom, grid) = long_triangle_grid();
        assert_eq!(grid.references(), 16);
        let mut s = Scratch::new();
        // The triangle lies in the plane z = x / 16 and spans 0 ≤ y ≤ x / 16.
        // Along x inside its box, this ray meets the plane at x = 15.2,
        // where y = 0.99 is off the triangle: it crosses every cell and
        // misses.
        let miss = Ray::new(Vec3::new(-1.0, 0.99, 0.95), Vec3::X);
        assert!(grid.nearest(&geom, &miss, 100.0, &mut s).is_none());
        assert_eq!(s.counters.triangle_tests, 1);
        assert_eq!(s.counters.cells_visited, 16);
        assert_eq!(s.counters.mailbox_skips, 15);
        // A second ray gets a new id: tested once again, not skipped.
        assert!(!grid.blocked(&geom, &miss, 100.0, &mut s));
        assert_eq!(s.counters.triangle_tests, 2);
        assert_eq!(s.counters.mailbox_skips, 30);
    }

    #[test]
    fn a_hit_beyond_the_voxel_where_it_was_tested_is_still_found() {
        let (geom, grid) = long_triangle_grid();
        let mut s = Scratch::new();
        // Along x at z = 0.53, y = 0.1: meets the triangle's plane z = x / 16
        // at x = 8.48, inside it (y ≤ z there), in cell 8. The triangle is
        // tested in cell 0, where the hit lies beyond the voxel; the walk
        // must go on and, the object being mailboxed, keep that hit.
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.53), Vec3::X);
        let hit = grid.nearest(&geom, &ray, f32::INFINITY, &mut s).unwrap();
        assert!((hit.t - 10.48).abs() < 1e-4, "{}", hit.t);
        assert_eq!(s.counters.triangle_tests, 1);
        // Stopped in the voxel of the hit: cells 0..=8.
        assert_eq!(s.counters.cells_visited, 9);
        assert_eq!(s.counters.mailbox_skips, 8);
    }

    #[test]
    fn mailboxes_are_per_scratch() {
        // Two threads' scratches: a ray id in one says nothing of the other.
        let (geom, grid) = long_triangle_grid();
        let (mut a, mut b) = (Scratch::new(), Scratch::new());
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.5), Vec3::X);
        for _ in 0..3 {
            assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut a).is_some());
            assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut b).is_some());
        }
        assert_eq!(a.counters, b.counters);
    }

    #[test]
    fn blockers_name_their_cell_and_the_cell_test_finds_them() {
        let scene = clutter(400, 11);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        let mut s = Scratch::new();
        let mut found = 0;
        for ray in rays(300, 4) {
            let Some(b) = grid.blocker(&geom, &ray, 30.0, &mut s) else {
                continue;
            };
            found += 1;
            let cell = b.cell.expect("grid blockers have a cell");
            assert!(grid.cell_refs(cell as usize).contains(&b.prim));
            // Same ray again under a fresh id: the cell test finds a blocker.
            s.next_ray_id();
            assert!(grid
                .cell_blocker(&geom, &ray, 30.0, cell, &|_| true, &mut s)
                .is_some());
            // Nothing is accepted: nothing is found, nothing tested.
            s.next_ray_id();
            let tests = s.counters.sphere_tests + s.counters.triangle_tests;
            assert!(grid
                .cell_blocker(&geom, &ray, 30.0, cell, &|_| false, &mut s)
                .is_none());
            assert_eq!(tests, s.counters.sphere_tests + s.counters.triangle_tests);
        }
        assert!(found > 50, "{found}");
        assert!(grid
            .cell_blocker(&geom, &rays(1, 4)[0], 30.0, u32::MAX, &|_| true, &mut s)
            .is_none());
    }

    #[test]
    fn a_continued_ray_skips_what_its_caller_marked() {
        let (geom, grid) = long_triangle_grid();
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.5), Vec3::X);
        let mut s = Scratch::new();
        assert!(grid.blocked(&geom, &ray, 100.0, &mut s));
        // The caller tested the triangle itself under this id (and missed,
        // say, for a shorter segment): the traversal does not test it again.
        s.next_ray_id();
        s.mark_tested(0);
        let tests = s.counters.triangle_tests;
        assert!(grid.blocker_continued(&geom, &ray, 100.0, &mut s).is_none());
        assert_eq!(s.counters.triangle_tests, tests);
    }

    #[test]
    fn odd_rays_end_cleanly() {
        let scene = clutter(100, 5);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        let mut s = Scratch::new();
        let nan = Ray {
            origin: Vec3::splat(5.0),
            dir: Vec3::new(f32::NAN, 0.0, 1.0),
        };
        assert!(grid.nearest(&geom, &nan, f32::INFINITY, &mut s).is_none());
        // Parallel to an axis outside the box, and pointing away from it.
        let beside = Ray::new(Vec3::new(-1.0, 20.0, 5.0), Vec3::X);
        assert!(grid
            .nearest(&geom, &beside, f32::INFINITY, &mut s)
            .is_none());
        let away = Ray::new(Vec3::new(-10.0, 5.0, 5.0), -Vec3::X);
        assert!(grid.nearest(&geom, &away, f32::INFINITY, &mut s).is_none());
        assert!(grid.nearest(&geom, &away, f32::NAN, &mut s).is_none());
        assert_eq!(s.counters.cells_visited, 0);
    }

    #[test]
    fn a_floor_under_a_small_model_is_kept_out_of_the_grid() {
        let mut r = numbers(8);
        let mut shapes: Vec<Shape> = (0..200)
            .map(|_| {
                Shape::Sphere(Sphere::new(
                    Vec3::new(r(), r(), r() + 0.2) * 2.0,
                    0.05,
                    false,
                ))
            })
            .collect();
        shapes.push(Shape::Polygon(Polygon::new(vec![
            Vec3::new(-50.0, -50.0, 0.0),
            Vec3::new(50.0, -50.0, 0.0),
            Vec3::new(50.0, 50.0, 0.0),
            Vec3::new(-50.0, 50.0, 0.0),
        ])));
        let scene = scene_of(shapes);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        // The floor's two triangles are outside; the cells cover the model.
        assert_eq!(grid.outside(), 2);
        assert!(grid.bounds.extent().max_element() < 3.0);
        assert_agrees_with_list(&scene, &AccelOptions::default(), "floor");
        // A room around a field that fills it stays in the grid.
        let mut field = clutter(300, 9);
        for z in [-1.0, 11.0] {
            field.world.push(Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    Vec3::new(-1.0, -1.0, z),
                    Vec3::new(11.0, -1.0, z),
                    Vec3::new(11.0, 11.0, z),
                    Vec3::new(-1.0, 11.0, z),
                ])),
                0,
            ));
        }
        let (_, boxes) = Geometry::compile(&field, PolygonMode::Triangulate);
        assert_eq!(
            UniformGrid::build(boxes, &AccelOptions::default()).outside(),
            0
        );
    }
}
