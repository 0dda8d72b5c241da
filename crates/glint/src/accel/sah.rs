//! Top-down construction of a binary hierarchy with the binned surface area
//! heuristic (Wald, "On fast Construction of SAH-based Bounding Volume
//! Hierarchies", 2007): centroids are binned along each axis, the split with
//! the least estimated cost is taken, and a node becomes a leaf when
//! splitting would cost more than testing its primitives. The binary tree is
//! an intermediate form: `Bvh` collapses it into a 4-wide tree for tracing.

use crate::geometry::{PrimBox, PrimId};
use crate::math::{Aabb, Vec3};
use glam::UVec3;

/// Estimated cost of visiting a node, relative to one primitive test. A
/// visit of the 4-wide tree tests four boxes at once, about the price of
/// two primitive tests (measured on the SPD scenes; docs/performance.md).
const TRAVERSAL_COST: f32 = 2.0;
const INTERSECTION_COST: f32 = 1.2;
const BINS: usize = 16;
/// Leaves hold at most this many primitives unless they cannot be split.
pub const MAX_LEAF: usize = 8;
/// Deeper than this, nodes become leaves.
pub const MAX_DEPTH: usize = 60;

#[derive(Clone, Copy, Debug)]
pub struct BinaryNode {
    pub bounds: Aabb,
    /// Leaf: index of the first primitive. Interior: index of second child
    /// (the first child follows its parent).
    pub first_or_second: u32,
    /// Number of primitives; 0 for an interior node.
    pub count: u32,
}

/// A binary SAH tree in depth-first order, and the primitives in leaf order.
pub struct BinaryTree {
    pub nodes: Vec<BinaryNode>,
    pub prims: Vec<PrimId>,
}

/// Below this many primitives a subtree is built on the current thread.
const PARALLEL_MIN: usize = 1 << 14;

#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    count: usize,
}

pub fn build(mut prims: Vec<PrimBox>) -> BinaryTree {
    let nodes = if prims.is_empty() {
        Vec::new()
    } else {
        build_subtree(&mut prims, 0, 0)
    };
    // Reuses the boxes' memory for the ids; then give back the rest.
    let mut ids: Vec<PrimId> = prims.into_iter().map(|p| p.id).collect();
    ids.shrink_to_fit();
    BinaryTree { nodes, prims: ids }
}

/// Where to split `items` (sorted in place so that the first part comes
/// first), or `None` to make them a leaf.
fn choose_split(items: &mut [PrimBox], bounds: &Aabb, depth: usize) -> Option<usize> {
    let n = items.len();
    if n <= 1 || depth >= MAX_DEPTH {
        return None;
    }
    let split = match best_split(items, bounds) {
        Some((axis, position, cost)) => {
            if cost >= n as f32 * INTERSECTION_COST && n <= MAX_LEAF {
                return None;
            }
            partition(items, |i| i.bounds.centroid()[axis] < position)
        }
        // All centroids coincide: no split helps, but leaves stay small.
        None if n <= MAX_LEAF * 2 => return None,
        None => n / 2,
    };
    // A binned split can leave one side empty only through rounding.
    Some(if split == 0 || split == n {
        n / 2
    } else {
        split
    })
}

fn bounds_of(items: &[PrimBox]) -> Aabb {
    items.iter().fold(Aabb::EMPTY, |b, i| b.union(&i.bounds))
}

/// The subtree over `items` (which start at `first` in the final primitive
/// order) in depth-first order, indices relative to its root. Large
/// subtrees build their two halves in parallel and splice them.
fn build_subtree(items: &mut [PrimBox], first: usize, depth: usize) -> Vec<BinaryNode> {
    let n = items.len();
    if n < PARALLEL_MIN {
        let mut nodes = Vec::with_capacity(n / 2 + 1);
        build_sequential(&mut nodes, items, first, depth);
        return nodes;
    }
    let bounds = bounds_of(items);
    let Some(split) = choose_split(items, &bounds, depth) else {
        return vec![BinaryNode {
            bounds,
            first_or_second: first as u32,
            count: n as u32,
        }];
    };
    let (left, right) = items.split_at_mut(split);
    let (left, right) = rayon::join(
        || build_subtree(left, first, depth + 1),
        || build_subtree(right, first + split, depth + 1),
    );
    let mut nodes = Vec::with_capacity(1 + left.len() + right.len());
    let second = 1 + left.len();
    nodes.push(BinaryNode {
        bounds,
        first_or_second: second as u32,
        count: 0,
    });
    for (offset, part) in [(1, left), (second, right)] {
        nodes.extend(part.into_iter().map(|mut node| {
            if node.count == 0 {
                node.first_or_second += offset as u32;
            }
            node
        }));
    }
    nodes
}

/// Appends the subtree over `items` to `nodes` in depth-first order, with
/// indices relative to the start of `nodes`.
fn build_sequential(
    nodes: &mut Vec<BinaryNode>,
    items: &mut [PrimBox],
    first: usize,
    depth: usize,
) {
    let bounds = bounds_of(items);
    let index = nodes.len();
    nodes.push(BinaryNode {
        bounds,
        first_or_second: first as u32,
        count: items.len() as u32,
    });
    if let Some(split) = choose_split(items, &bounds, depth) {
        let (left, right) = items.split_at_mut(split);
        build_sequential(nodes, left, first, depth + 1);
        nodes[index].first_or_second = nodes.len() as u32;
        nodes[index].count = 0;
        build_sequential(nodes, right, first + split, depth + 1);
    }
}

/// The cheapest binned split of `items`: (axis, centroid position, cost).
fn best_split(items: &[PrimBox], bounds: &Aabb) -> Option<(usize, f32, f32)> {
    let centroids = items
        .iter()
        .fold(Aabb::EMPTY, |b, i| b.grow_point(i.bounds.centroid()));
    let extent = centroids.extent();
    let parent_area = bounds.surface_area().max(f32::MIN_POSITIVE);
    let mut best: Option<(usize, f32, f32)> = None;
    let lo = centroids.min;
    // Bins per unit of centroid extent, per axis; 0 for a flat axis.
    let scale = Vec3::select(
        extent.cmpgt(Vec3::ZERO),
        Vec3::splat(BINS as f32) / extent,
        Vec3::ZERO,
    );
    // One pass over the items fills the bins of all three axes.
    let mut bins = [[Bin {
        bounds: Aabb::EMPTY,
        count: 0,
    }; BINS]; 3];
    for item in items {
        let bin = ((item.bounds.centroid() - lo) * scale)
            .as_uvec3()
            .min(UVec3::splat(BINS as u32 - 1));
        for (axis, axis_bins) in bins.iter_mut().enumerate() {
            let b = &mut axis_bins[bin[axis] as usize];
            b.bounds = b.bounds.union(&item.bounds);
            b.count += 1;
        }
    }
    for (axis, bins) in bins.iter().enumerate() {
        if scale[axis] == 0.0 {
            continue;
        }
        let lo = lo[axis];
        let scale = scale[axis];
        // Sweep from the right to know each suffix, then from the left.
        let mut right_area = [0f32; BINS];
        let mut right_count = [0usize; BINS];
        let mut acc = Aabb::EMPTY;
        let mut count = 0;
        for i in (1..BINS).rev() {
            acc = acc.union(&bins[i].bounds);
            count += bins[i].count;
            right_area[i] = acc.surface_area();
            right_count[i] = count;
        }
        let mut acc = Aabb::EMPTY;
        let mut count = 0;
        for i in 0..BINS - 1 {
            acc = acc.union(&bins[i].bounds);
            count += bins[i].count;
            let (nl, nr) = (count, right_count[i + 1]);
            if nl == 0 || nr == 0 {
                continue;
            }
            let cost = TRAVERSAL_COST
                + INTERSECTION_COST
                    * (acc.surface_area() * nl as f32 + right_area[i + 1] * nr as f32)
                    / parent_area;
            if best.is_none_or(|(_, _, c)| cost < c) {
                best = Some((axis, lo + (i + 1) as f32 / scale, cost));
            }
        }
    }
    best
}

/// Moves the items satisfying `left` to the front; returns how many.
fn partition(items: &mut [PrimBox], left: impl Fn(&PrimBox) -> bool) -> usize {
    let mut i = 0;
    for j in 0..items.len() {
        if left(&items[j]) {
            items.swap(i, j);
            i += 1;
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::PrimKind;

    fn boxes(n: u32, f: impl Fn(u32) -> Aabb) -> Vec<PrimBox> {
        (0..n)
            .map(|i| PrimBox {
                id: PrimId::new(PrimKind::Sphere, i),
                bounds: f(i),
            })
            .collect()
    }

    #[test]
    fn every_primitive_is_in_exactly_one_small_leaf() {
        let tree = build(boxes(3000, |i| {
            let c = Vec3::new((i % 17) as f32, (i % 31) as f32 * 0.5, (i / 97) as f32);
            Aabb::new(c, c + Vec3::splat(0.3))
        }));
        let mut seen = vec![0; 3000];
        for n in tree.nodes.iter().filter(|n| n.count > 0) {
            assert!(n.count as usize <= MAX_LEAF * 2);
            for id in
                &tree.prims[n.first_or_second as usize..(n.first_or_second + n.count) as usize]
            {
                seen[id.index()] += 1;
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
    }

    #[test]
    fn coincident_primitives_still_give_bounded_leaves() {
        let tree = build(boxes(100, |_| Aabb::new(Vec3::ZERO, Vec3::ONE)));
        assert!(tree.nodes.iter().all(|n| n.count as usize <= MAX_LEAF * 2));
        assert_eq!(tree.prims.len(), 100);
    }

    #[test]
    fn interior_bounds_hold_their_children() {
        let tree = build(boxes(500, |i| {
            let c = Vec3::new(
                (i as f32 * 0.37).sin(),
                (i as f32 * 0.11).cos(),
                i as f32 * 0.01,
            ) * 10.0;
            Aabb::new(c, c + Vec3::ONE)
        }));
        for (i, n) in tree.nodes.iter().enumerate().filter(|(_, n)| n.count == 0) {
            for child in [i + 1, n.first_or_second as usize] {
                let c = tree.nodes[child].bounds;
                assert_eq!(n.bounds.union(&c), n.bounds);
            }
        }
    }
}
