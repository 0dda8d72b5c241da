//! Top-down construction of a binary hierarchy with the binned surface area
//! heuristic (Wald, "On fast Construction of SAH-based Bounding Volume
//! Hierarchies", 2007): centroids are binned along each axis, the split with
//! the least estimated cost is taken, and a node becomes a leaf when
//! splitting would cost more than testing its primitives. The binary tree is
//! an intermediate form: `Bvh` collapses it into a 4-wide tree for tracing.

use crate::geometry::{PrimBox, PrimId};
use crate::math::{Aabb, Vec3};
use glam::UVec3;

/// Estimated cost of visiting a node, relative to one primitive test.
/// Measured against 2.0 (bigger leaves, fewer 4-wide nodes) on the seven
/// SPD scenes: equal within noise on six, 27 % faster on tree, for about
/// 25 more bytes per primitive of nodes (docs/performance.md).
const TRAVERSAL_COST: f32 = 1.0;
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
        // A tree over n primitives has at most 2n − 1 nodes. Parallel
        // halves write into disjoint parts of this one array sized for
        // their bound (leaving gaps that nothing points to), so no subtree
        // is ever copied and the array is the only node memory.
        let mut nodes = vec![
            BinaryNode {
                bounds: Aabb::EMPTY,
                first_or_second: 0,
                count: 0,
            };
            2 * prims.len() - 1
        ];
        let used = build_into(&mut nodes, 0, &mut prims, 0, 0);
        nodes.truncate(used);
        nodes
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

/// Builds the subtree over `items` (which start at `first` in the final
/// primitive order) into `out`, its root at `out[0]`, which is node `base`
/// of the whole array; returns how much of `out` it spans. Large subtrees
/// build their halves in parallel, each in the room its bound allows;
/// smaller ones pack depth-first.
fn build_into(
    out: &mut [BinaryNode],
    base: usize,
    items: &mut [PrimBox],
    first: usize,
    depth: usize,
) -> usize {
    let n = items.len();
    let bounds = bounds_of(items);
    let Some(split) = choose_split(items, &bounds, depth) else {
        out[0] = BinaryNode {
            bounds,
            first_or_second: first as u32,
            count: n as u32,
        };
        return 1;
    };
    let (left_items, right_items) = items.split_at_mut(split);
    let (root, rest) = out.split_at_mut(1);
    let (second, span) = if n >= PARALLEL_MIN {
        let room = 2 * split - 1;
        let (left_out, right_out) = rest.split_at_mut(room);
        let (_, right_used) = rayon::join(
            || build_into(left_out, base + 1, left_items, first, depth + 1),
            || {
                build_into(
                    right_out,
                    base + 1 + room,
                    right_items,
                    first + split,
                    depth + 1,
                )
            },
        );
        (1 + room, 1 + room + right_used)
    } else {
        let left_used = build_into(rest, base + 1, left_items, first, depth + 1);
        let right_used = build_into(
            &mut rest[left_used..],
            base + 1 + left_used,
            right_items,
            first + split,
            depth + 1,
        );
        (1 + left_used, 1 + left_used + right_used)
    };
    root[0] = BinaryNode {
        bounds,
        first_or_second: (base + second) as u32,
        count: 0,
    };
    span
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
        // 40,000 also takes the parallel path, with its gaps in the array.
        for n in [3000u32, 40_000] {
            let tree = build(boxes(n, |i| {
                let c = Vec3::new((i % 17) as f32, (i % 31) as f32 * 0.5, (i / 97) as f32);
                Aabb::new(c, c + Vec3::splat(0.3))
            }));
            // Walk from the root: gaps are never reached.
            let mut seen = vec![0; n as usize];
            let mut stack = vec![0usize];
            while let Some(i) = stack.pop() {
                let node = &tree.nodes[i];
                if node.count > 0 {
                    assert!(node.count as usize <= MAX_LEAF * 2);
                    for id in &tree.prims[node.first_or_second as usize
                        ..(node.first_or_second + node.count) as usize]
                    {
                        seen[id.index()] += 1;
                    }
                } else {
                    for child in [i + 1, node.first_or_second as usize] {
                        assert_eq!(node.bounds.union(&tree.nodes[child].bounds), node.bounds);
                        stack.push(child);
                    }
                }
            }
            assert!(seen.iter().all(|&s| s == 1), "{n}");
        }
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
