//! The binned surface area heuristic (Wald, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies", 2007): where to split a group of
//! primitives in two. Centroids are binned along each axis, the split with
//! the least estimated cost is taken, and a group stays a leaf when
//! splitting would cost more than testing its primitives. The wide BVH's
//! build (`bvh/build.rs`) asks this for every binary split it makes.
//!
//! Each split costs two passes over the group's items: one fills the bins
//! (over both cores for big groups), one partitions the items and gathers
//! the two halves' boxes and centroid boxes, so the halves need no pass of
//! their own before they are split in turn. Groups of up to eight items,
//! the most numerous in a big build, are split exactly instead: every
//! split between their centroids in order, found without bins.

use super::simd::{box_corners, truncate_lanes};
use crate::geometry::PrimBox;
use crate::math::{Aabb, Vec3};
use glam::Vec3A;
use rayon::prelude::*;

/// Estimated cost of visiting a node, relative to one primitive test.
/// Measured against 2.0 (bigger leaves, fewer 4-wide nodes) on the seven
/// SPD scenes: equal within noise on six, 27 % faster on tree, for about
/// 25 more bytes per primitive of nodes (docs/performance.md).
const TRAVERSAL_COST: f32 = 1.0;
const INTERSECTION_COST: f32 = 1.2;
const BINS: usize = 16;
/// Groups of at most this many items are split exactly, not binned
/// (measured: 16 costs more than it saves; ranks are kept in bytes and
/// masked, hence a power of two).
const EXACT_MAX: usize = 8;
const _: () = assert!(EXACT_MAX.is_power_of_two() && EXACT_MAX < 256);
/// Leaves hold at most this many primitives unless they cannot be split.
pub const MAX_LEAF: usize = 8;
/// Deeper than this, groups are halved without the SAH.
pub const MAX_DEPTH: u32 = 60;
/// Groups of at least this many items are binned over every core.
const PARALLEL_BINNING: usize = 1 << 16;
/// The pieces they are binned in.
const BINNING_CHUNK: usize = 1 << 14;
/// Groups of at least this many items are partitioned over every core...
const PARALLEL_PARTITION: usize = 1 << 18;
/// ...in pieces of this many (each partitioned on one thread).
const PARTITION_PIECE: usize = 1 << 16;

/// A range of the build's items (`start..start + len`, in the final
/// primitive order), with the box of their boxes and of their centroids,
/// at `depth` binary splits below the root.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Group {
    pub start: usize,
    pub len: usize,
    pub bounds: Aabb,
    pub centroids: Aabb,
    pub depth: u32,
}

impl Group {
    /// The group of `items`, which start at `start`, at `depth`.
    pub fn of(items: &[PrimBox], start: usize, depth: u32) -> Group {
        let (bounds, centroids) = boxes_of(items);
        Group {
            start,
            len: items.len(),
            bounds,
            centroids,
            depth,
        }
    }
}

/// The box of the items' boxes and the box of their centroids, over every
/// core for many items.
fn boxes_of(items: &[PrimBox]) -> (Aabb, Aabb) {
    let fold =
        |(b, c): (Aabb, Aabb), i: &PrimBox| (b.union(&i.bounds), c.grow_point(i.bounds.centroid()));
    let merge = |(b0, c0): (Aabb, Aabb), (b1, c1): (Aabb, Aabb)| (b0.union(&b1), c0.union(&c1));
    let empty = (Aabb::EMPTY, Aabb::EMPTY);
    if items.len() >= PARALLEL_BINNING {
        items
            .par_chunks(BINNING_CHUNK)
            .map(|chunk| chunk.iter().fold(empty, fold))
            .reduce(|| empty, merge)
    } else {
        items.iter().fold(empty, fold)
    }
}

/// Splits group `g`, whose items are `items`, in two: partitions the items
/// in place, the first half first, and returns the halves; `None` when the
/// group should be a leaf.
pub fn split(items: &mut [PrimBox], g: &Group) -> Option<(Group, Group)> {
    let n = items.len();
    debug_assert_eq!(n, g.len);
    if n <= 1 {
        return None;
    }
    let (at, [(lb, lc), (rb, rc)]) = if g.depth < MAX_DEPTH {
        split_binned(items, g)?
    } else if n <= MAX_LEAF * 2 {
        return None;
    } else {
        // Past the limit (a chain of lopsided splits), halves in the order
        // the items are in: leaves stay small (a leaf counts its items in
        // a byte), and the depth grows by at most log2 n more.
        halves_at(items, n / 2)
    };
    let depth = g.depth + 1;
    Some((
        Group {
            start: g.start,
            len: at,
            bounds: lb,
            centroids: lc,
            depth,
        },
        Group {
            start: g.start + at,
            len: n - at,
            bounds: rb,
            centroids: rc,
            depth,
        },
    ))
}

/// Where a group splits, and the (box, centroid box) of each half.
type Halves = (usize, [(Aabb, Aabb); 2]);

/// A group's split, between bins; `None` for a leaf.
fn split_binned(items: &mut [PrimBox], g: &Group) -> Option<Halves> {
    let n = items.len();
    let found = match best_split(items, g) {
        Some((axis, position, cost)) => {
            if cost >= n as f32 * INTERSECTION_COST && n <= MAX_LEAF {
                return None;
            }
            let (at, halves) = partition(items, axis, position);
            // A binned split can leave one side empty only through
            // rounding.
            (at != 0 && at != n).then_some((at, halves))
        }
        // All centroids coincide: no split helps, but leaves stay small.
        None if n <= MAX_LEAF * 2 => return None,
        None => None,
    };
    Some(found.unwrap_or_else(|| halves_at(items, n / 2)))
}

/// The split of `items` at `at`, the halves' boxes by a pass over each.
fn halves_at(items: &[PrimBox], at: usize) -> Halves {
    (at, [boxes_of(&items[..at]), boxes_of(&items[at..])])
}

/// One bin of one axis: the box of the boxes whose centroids fall in it,
/// and how many they are.
#[derive(Clone, Copy)]
struct Bin {
    min: Vec3A,
    max: Vec3A,
    count: u32,
}

impl Bin {
    const EMPTY: Bin = Bin {
        min: Vec3A::INFINITY,
        max: Vec3A::NEG_INFINITY,
        count: 0,
    };
}

type Bins = [[Bin; BINS]; 3];

/// Where each centroid goes: bin `(c − lo) · scale`, per axis.
#[derive(Clone, Copy)]
struct Binning {
    lo: Vec3A,
    scale: Vec3A,
}

impl Binning {
    /// Bins `items` into `bins`. Neighbouring items of a scene often fall
    /// in the same bins, and each update waits for the previous one's
    /// store: two sets of bins, for even and odd items, halve that chain.
    fn fill(&self, items: &[PrimBox], bins: &mut Bins) {
        if items.len() < 256 {
            for item in items {
                self.add(bins, item);
            }
            return;
        }
        let mut odd = [[Bin::EMPTY; BINS]; 3];
        let mut pairs = items.chunks_exact(2);
        for pair in &mut pairs {
            self.add(bins, &pair[0]);
            self.add(&mut odd, &pair[1]);
        }
        if let [last] = pairs.remainder() {
            self.add(bins, last);
        }
        merge(bins, &odd);
    }

    #[inline(always)]
    fn add(&self, bins: &mut Bins, item: &PrimBox) {
        let (min, max) = box_corners(&item.bounds);
        let centroid = (min + max) * 0.5;
        // Not negative, `lo` being the least centroid.
        let at = (centroid - self.lo) * self.scale;
        // Clamped as floats, the conversion needs no checks (`simd.rs`).
        let at = truncate_lanes(at.min(Vec3A::splat(BINS as f32 - 1.0)));
        for (axis, axis_bins) in bins.iter_mut().enumerate() {
            let b = &mut axis_bins[at[axis] & (BINS - 1)];
            b.min = b.min.min(min);
            b.max = b.max.max(max);
            b.count += 1;
        }
    }
}

/// Adds the bins `b` to `a`.
fn merge(a: &mut Bins, b: &Bins) {
    for (axis_a, axis_b) in a.iter_mut().zip(b) {
        for (x, y) in axis_a.iter_mut().zip(axis_b) {
            x.min = x.min.min(y.min);
            x.max = x.max.max(y.max);
            x.count += y.count;
        }
    }
}

/// The cheapest binned split of group `g`: (axis, centroid position, cost).
fn best_split(items: &[PrimBox], g: &Group) -> Option<(usize, f32, f32)> {
    let extent = g.centroids.extent();
    let parent_area = g.bounds.surface_area().max(f32::MIN_POSITIVE);
    if items.len() <= EXACT_MAX {
        return best_split_exact(items, extent, parent_area);
    }
    let lo = g.centroids.min;
    // Bins per unit of centroid extent, per axis; 0 for a flat axis.
    let scale = Vec3::select(
        extent.cmpgt(Vec3::ZERO),
        Vec3::splat(BINS as f32) / extent,
        Vec3::ZERO,
    );
    let binning = Binning {
        lo: lo.into(),
        scale: scale.into(),
    };
    // One pass over the items fills the bins of all three axes.
    let mut bins = [[Bin::EMPTY; BINS]; 3];
    if items.len() >= PARALLEL_BINNING {
        let parts: Vec<Bins> = items
            .par_chunks(BINNING_CHUNK)
            .map(|chunk| {
                let mut bins = [[Bin::EMPTY; BINS]; 3];
                binning.fill(chunk, &mut bins);
                bins
            })
            .collect();
        for part in &parts {
            merge(&mut bins, part);
        }
    } else {
        binning.fill(items, &mut bins);
    }
    cheapest(&bins, lo, scale, parent_area)
}

/// The cheapest split of a small group (at most `EXACT_MAX` items) between
/// any two of its centroids in order along an axis: (axis, centroid
/// position, cost). Exact, and for so few items cheaper than filling and
/// sweeping 48 bins, which most splits of a big build would otherwise do.
fn best_split_exact(
    items: &[PrimBox],
    extent: Vec3,
    parent_area: f32,
) -> Option<(usize, f32, f32)> {
    let n = items.len();
    debug_assert!(n <= EXACT_MAX);
    let mut boxes = [Span::EMPTY; EXACT_MAX];
    let mut centroids = [Vec3A::ZERO; EXACT_MAX];
    for (k, item) in items.iter().enumerate() {
        let (min, max) = box_corners(&item.bounds);
        boxes[k] = Span { min, max };
        // As `Aabb::centroid` works it out, to the bit.
        centroids[k] = (min + max) * 0.5;
    }
    // Each item's rank along each axis, counted for the three axes at
    // once and without branches (a sort's unpredictable branches cost
    // more than these few comparisons): one byte an axis, ties broken by
    // the items' order.
    let mut ranks = [0u32; EXACT_MAX];
    for k in 0..n {
        for j in 0..n {
            let before = if j < k {
                centroids[j].cmple(centroids[k])
            } else {
                centroids[j].cmplt(centroids[k])
            };
            ranks[k] += SPREAD[before.bitmask() as usize];
        }
    }
    let mut best: Option<(usize, f32, f32)> = None;
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        // The items in order of their centroids along the axis.
        let mut order = [0u8; EXACT_MAX];
        let mut key = [0f32; EXACT_MAX];
        for k in 0..n {
            let rank = (ranks[k] >> (8 * axis)) as usize & (EXACT_MAX - 1);
            order[rank] = k as u8;
            key[rank] = centroids[k][axis];
        }
        // From the right, the area of everything past each item; then
        // from the left, each split between two different centroids
        // (`position` the right one's: `partition` sends exactly the
        // items below it left).
        let mut right_area = [0f32; EXACT_MAX];
        let mut right = Span::EMPTY;
        for j in (0..n - 1).rev() {
            let b = &boxes[order[j + 1] as usize];
            right.grow(b.min, b.max);
            right_area[j] = area(right.min, right.max);
        }
        let mut left = Span::EMPTY;
        for j in 0..n - 1 {
            let b = &boxes[order[j] as usize];
            left.grow(b.min, b.max);
            if key[j] < key[j + 1] {
                let weight =
                    area(left.min, left.max) * (j + 1) as f32 + right_area[j] * (n - j - 1) as f32;
                if best.is_none_or(|(_, _, w)| weight < w) {
                    best = Some((axis, key[j + 1], weight));
                }
            }
        }
    }
    best.map(|(axis, position, weight)| (axis, position, cost(weight, parent_area)))
}

/// A comparison's three axes (bits 0 to 2) spread one to a byte.
const SPREAD: [u32; 8] = {
    let mut t = [0u32; 8];
    let mut m = 0;
    while m < 8 {
        t[m] = (m as u32 & 1) | (m as u32 & 2) << 7 | (m as u32 & 4) << 14;
        m += 1;
    }
    t
};

/// The cheapest split between the bins: (axis, centroid position, cost).
fn cheapest(bins: &Bins, lo: Vec3, scale: Vec3, parent_area: f32) -> Option<(usize, f32, f32)> {
    let mut best = None;
    for (axis, bins) in bins.iter().enumerate() {
        if scale[axis] != 0.0 {
            sweep(bins, axis, lo[axis], scale[axis], &mut best);
        }
    }
    best.map(|(axis, position, weight)| (axis, position, cost(weight, parent_area)))
}

/// The estimated cost of a split of weight `weight` (see `sweep`) of a
/// group whose box has area `parent_area`.
fn cost(weight: f32, parent_area: f32) -> f32 {
    TRAVERSAL_COST + INTERSECTION_COST * weight / parent_area
}

/// Sweeps the bins of `axis` (centroids from `lo`, `scale` bins a unit)
/// for a split lighter than `best`'s: (axis, centroid position, weight).
/// Splits are compared by their weight, the sum of area × count over both
/// sides, which orders them as their cost does.
fn sweep(
    bins: &[Bin; BINS],
    axis: usize,
    lo: f32,
    scale: f32,
    best: &mut Option<(usize, f32, f32)>,
) {
    // Only bins that hold something matter: a split after an empty bin
    // divides as the one before it. Small groups, the most numerous,
    // leave most bins empty, so the sweeps go over the full ones only.
    let mut full = [0u8; BINS];
    let mut k = 0;
    for (i, bin) in bins.iter().enumerate() {
        full[k] = i as u8;
        k += (bin.count > 0) as usize;
    }
    let full = &full[..k];
    // From the right, the area and count of everything past each full
    // bin; then from the left, each split after a full bin but the last.
    let mut right_area = [0f32; BINS];
    let mut right_count = [0u32; BINS];
    let (mut right, mut count) = (Span::EMPTY, 0);
    for j in (1..k).rev() {
        let bin = &bins[full[j] as usize];
        right.grow(bin.min, bin.max);
        count += bin.count;
        right_area[j - 1] = area(right.min, right.max);
        right_count[j - 1] = count;
    }
    let (mut left, mut count) = (Span::EMPTY, 0);
    for j in 0..k.saturating_sub(1) {
        let i = full[j] as usize;
        left.grow(bins[i].min, bins[i].max);
        count += bins[i].count;
        let weight =
            area(left.min, left.max) * count as f32 + right_area[j] * right_count[j] as f32;
        if best.is_none_or(|(_, _, w)| weight < w) {
            *best = Some((axis, lo + (i + 1) as f32 / scale, weight));
        }
    }
}

/// The surface area of the box from `min` to `max`, which holds something
/// (`Aabb::surface_area` without its test for an empty box).
#[inline(always)]
fn area(min: Vec3A, max: Vec3A) -> f32 {
    let e = max - min;
    2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
}

/// Moves the items whose centroid lies below `position` on `axis` to the
/// front; returns how many, and the (box, centroid box) of each side.
/// The front keeps its items in the order they came in: neighbours in a
/// scene's order stay neighbours in the leaves, and where two primitives
/// are hit at exactly the same distance the hierarchy finds the one the
/// list of all primitives finds.
fn partition(items: &mut [PrimBox], axis: usize, position: f32) -> (usize, [(Aabb, Aabb); 2]) {
    if items.len() >= PARALLEL_PARTITION {
        return partition_in_pieces(items, axis, position);
    }
    // The axis fixed at compile time: the comparison reads one lane.
    match axis {
        0 => partition_along::<0>(items, position),
        1 => partition_along::<1>(items, position),
        _ => partition_along::<2>(items, position),
    }
}

/// `partition` of a big group over every core: its pieces are partitioned
/// at once, and then each piece's front is moved down to follow the
/// fronts before it, in order (the backs between them make way, their
/// order not kept). The pieces are of a fixed size, so the result does
/// not depend on the number of threads.
fn partition_in_pieces(
    items: &mut [PrimBox],
    axis: usize,
    position: f32,
) -> (usize, [(Aabb, Aabb); 2]) {
    let pieces: Vec<(usize, [(Aabb, Aabb); 2])> = items
        .par_chunks_mut(PARTITION_PIECE)
        .map(|piece| partition(piece, axis, position))
        .collect();
    let mut halves = [(Aabb::EMPTY, Aabb::EMPTY); 2];
    // The front gathered so far is `..front`; the backs of the pieces
    // gathered so far lie between it and the next piece's start.
    let mut front = 0;
    for (k, (len, piece_halves)) in pieces.into_iter().enumerate() {
        for (half, (b, c)) in halves.iter_mut().zip(piece_halves) {
            *half = (half.0.union(&b), half.1.union(&c));
        }
        let start = k * PARTITION_PIECE;
        let gap = start - front;
        if len <= gap {
            // The piece's front swaps places with as many back items.
            let (before, from) = items.split_at_mut(start);
            before[front..front + len].swap_with_slice(&mut from[..len]);
        } else {
            // Less back than front to move past: rotate, at most twice
            // the piece's front in moves.
            items[front..start + len].rotate_left(gap);
        }
        front += len;
    }
    (front, halves)
}

fn partition_along<const AXIS: usize>(
    items: &mut [PrimBox],
    position: f32,
) -> (usize, [(Aabb, Aabb); 2]) {
    let (mut lb, mut lc) = (Span::EMPTY, Span::EMPTY);
    let (mut rb, mut rc) = (Span::EMPTY, Span::EMPTY);
    let mut i = 0;
    for j in 0..items.len() {
        let b = &items[j].bounds;
        let (min, max) = box_corners(b);
        // As `Aabb::centroid` works it out, to the bit.
        let c = (min + max) * 0.5;
        if c[AXIS] < position {
            lb.grow(min, max);
            lc.grow(c, c);
            // Until the first item of the right side, each is in place.
            if i != j {
                items.swap(i, j);
            }
            i += 1;
        } else {
            rb.grow(min, max);
            rc.grow(c, c);
        }
    }
    (i, [(lb.aabb(), lc.aabb()), (rb.aabb(), rc.aabb())])
}

/// A box grown in SIMD registers. The boxes of a build are finite, so
/// `minps`/`maxps` do (`f32::min` takes four instructions a lane to
/// mind NaN; in the partition's two boxes that was a third of its time).
#[derive(Clone, Copy)]
struct Span {
    min: Vec3A,
    max: Vec3A,
}

impl Span {
    const EMPTY: Span = Span {
        min: Vec3A::INFINITY,
        max: Vec3A::NEG_INFINITY,
    };

    #[inline(always)]
    fn grow(&mut self, min: Vec3A, max: Vec3A) {
        self.min = self.min.min(min);
        self.max = self.max.max(max);
    }

    fn aabb(&self) -> Aabb {
        Aabb::new(self.min.into(), self.max.into())
    }
}

#[cfg(test)]
#[path = "sah_tests.rs"]
mod tests;
