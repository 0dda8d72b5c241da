//! Building the slab hierarchy by Goldsmith–Salmon insertion ("Automatic
//! Creation of Object Hierarchies for Ray Tracing", IEEE CG&A, 1987), the
//! automatic method of Kay–Kajiya's time, made for trees of any branching:
//! primitives are inserted one at a time, each at the place that adds the
//! least cost — as a new child of some node, or paired with a primitive
//! child into a new node — where a node costs its area times its number of
//! children (the chance that a ray meets it, times the tests then done),
//! and every ancestor's growth counts too. Two departures, both measured on
//! the SPD scenes, and why:
//!
//! - The area of a seven-slab volume is that of a polyhedron of up to 14
//!   faces, costly to work out at every step; the surface area of the box
//!   made by its three axis slabs stands in for it, as it grows and shrinks
//!   with it.
//! - G–S's single greedy descent is replaced by a branch-and-bound search of
//!   the whole tree for the cheapest place (nodes taken by the cost their
//!   growth adds, cheapest first, dropped once that alone exceeds the best
//!   place found; as in Bittner, Hapala & Havran, "Fast Insertion-Based
//!   Optimization of Bounding Volume Hierarchies", 2013). Primitives go in a
//!   shuffled order with a fixed seed: this greedy method builds a chain
//!   from objects listed along a line, as models often list them. On gears
//!   the two together halve the tests per ray (29 against 54 in scene order
//!   with the greedy descent), for a build still of tens of milliseconds.
//!
//! A node holds at most `MAX_CHILDREN` children, which bounds the work per
//! insertion among coincident objects.

use std::collections::BinaryHeap;

use super::{Node, SlabHierarchy, SlabVolume, SLABS};
use crate::geometry::PrimBox;
use crate::shapes::Extent;

/// Most children (nodes and primitives) of one node.
const MAX_CHILDREN: usize = 32;

/// Seed of the insertion order.
const SHUFFLE_SEED: u64 = 0x5eed_51ab;

/// Volumes are widened by this fraction of the scene's largest coordinate:
/// the ray's projections are rounded to `f32`, and a primitive that only
/// touches its volume's boundary must not be cut off by that rounding.
const PAD: f32 = 1.0 / (1 << 21) as f32;

impl SlabHierarchy {
    /// Builds over `prims`. `extents` holds each primitive's extents along
    /// `NORMALS` (`Geometry::compile_along`), `SLABS` per primitive in the
    /// order of `prims`; with any other length (such as none) the volumes
    /// come from the boxes.
    pub fn build(prims: Vec<PrimBox>, extents: &[Extent]) -> SlabHierarchy {
        let mut volumes: Vec<SlabVolume> = if extents.len() == prims.len() * SLABS {
            extents
                .chunks_exact(SLABS)
                .map(|e| {
                    let mut a = [Extent::EMPTY; SLABS];
                    a.copy_from_slice(e);
                    SlabVolume::from_extents(&a)
                })
                .collect()
        } else {
            prims
                .iter()
                .map(|p| SlabVolume::from_box(&p.bounds))
                .collect()
        };
        let scale = volumes
            .iter()
            .flat_map(|v| v.min.iter().chain(&v.max))
            .filter(|x| x.is_finite())
            .fold(0f32, |m, x| m.max(x.abs()));
        let pad = scale * PAD;
        for v in &mut volumes {
            *v = v.padded(pad);
        }
        let mut order: Vec<u32> = (0..volumes.len() as u32).collect();
        shuffle(&mut order, SHUFFLE_SEED);
        let tree = insert_all(&volumes, &order);
        flatten(&tree, &prims)
    }
}

/// A node while the tree grows.
struct BuildNode {
    volume: SlabVolume,
    area: f64,
    /// The parent's index; the root's is its own.
    parent: u32,
    nodes: Vec<u32>,
    prims: Vec<u32>,
}

impl BuildNode {
    fn children(&self) -> usize {
        self.nodes.len() + self.prims.len()
    }
}

/// Where a primitive goes: into node `.0`, as a new child, or paired with
/// its primitive child at position `.1`.
#[derive(Clone, Copy)]
enum Place {
    Child(usize),
    Pair(usize, usize),
}

/// Fisher–Yates with a fixed-seed xorshift generator.
fn shuffle(order: &mut [u32], seed: u64) {
    let mut state = seed | 1;
    for i in (1..order.len()).rev() {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let j = (state % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
}

/// A node to look at during an insertion, by the cost its growth adds.
#[derive(Clone, Copy, PartialEq)]
struct Candidate {
    inherited: f64,
    node: u32,
}

impl Eq for Candidate {}

impl PartialOrd for Candidate {
    fn partial_cmp(&self, o: &Candidate) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Candidate {
    /// Reversed, so that the std max-heap pops the cheapest first; among
    /// equals the newest node, which tends to be deeper and less full, so
    /// that a place is found early and prunes the rest.
    fn cmp(&self, o: &Candidate) -> std::cmp::Ordering {
        o.inherited
            .total_cmp(&self.inherited)
            .then(self.node.cmp(&o.node))
    }
}

/// Goldsmith–Salmon insertion of the volumes in `order`, each at the
/// cheapest place in the whole tree. Node 0 is the root.
///
/// The search takes nodes cheapest `inherited` first: the cost that the
/// growth of a node and of its ancestors adds (area increase times
/// children). Every place at or below a node costs at least its inherited
/// cost plus the new volume's own area (a new child or pair holds it), and
/// a child's inherited cost is no less than its parent's, so once that
/// bound reaches the best place found, nothing left can beat it.
fn insert_all(volumes: &[SlabVolume], order: &[u32]) -> Vec<BuildNode> {
    let mut tree: Vec<BuildNode> = Vec::with_capacity(volumes.len());
    let mut queue: BinaryHeap<Candidate> = BinaryHeap::new();
    for &p in order {
        let v = &volumes[p as usize];
        if tree.is_empty() {
            tree.push(BuildNode {
                volume: *v,
                area: v.box_area(),
                parent: 0,
                nodes: Vec::new(),
                prims: vec![p],
            });
            continue;
        }
        let own = v.box_area();
        let mut best: Option<(f64, Place)> = None;
        let better = |cost: f64, best: &Option<(f64, Place)>| best.is_none_or(|b| cost < b.0);
        queue.clear();
        let root = &tree[0];
        queue.push(Candidate {
            inherited: (root.volume.union_box_area(v) - root.area) * root.children() as f64,
            node: 0,
        });
        while let Some(Candidate {
            inherited,
            node: at,
        }) = queue.pop()
        {
            if !better(inherited + own, &best) {
                break;
            }
            let node = &tree[at as usize];
            let grown = node.volume.union_box_area(v);
            if node.children() < MAX_CHILDREN {
                let cost = inherited + grown;
                if better(cost, &best) {
                    best = Some((cost, Place::Child(at as usize)));
                }
            }
            for (j, &q) in node.prims.iter().enumerate() {
                let cost = inherited + 2.0 * volumes[q as usize].union_box_area(v);
                if better(cost, &best) {
                    best = Some((cost, Place::Pair(at as usize, j)));
                }
            }
            for &c in &node.nodes {
                let child = &tree[c as usize];
                let grown = child.volume.union_box_area(v);
                let inherited = inherited + (grown - child.area) * child.children() as f64;
                if better(inherited + own, &best) {
                    queue.push(Candidate { inherited, node: c });
                }
            }
        }
        // The root is always looked at, and a node either has room, or
        // primitive children to pair with, or child nodes to go on into: a
        // place is always priced. The fallback only keeps that unspoken.
        let place = best.map_or(Place::Child(0), |b| b.1);
        let target = match place {
            Place::Child(n) | Place::Pair(n, _) => n,
        };
        let mut n = target;
        loop {
            let node = &mut tree[n];
            node.volume = node.volume.union(v);
            node.area = node.volume.box_area();
            if n == 0 {
                break;
            }
            n = node.parent as usize;
        }
        match place {
            Place::Child(_) => tree[target].prims.push(p),
            Place::Pair(_, j) => {
                let q = tree[target].prims.swap_remove(j);
                let volume = volumes[q as usize].union(v);
                let new = tree.len() as u32;
                tree.push(BuildNode {
                    volume,
                    area: volume.box_area(),
                    parent: target as u32,
                    nodes: Vec::new(),
                    prims: vec![q, p],
                });
                tree[target].nodes.push(new);
            }
        }
    }
    tree
}

/// Lays the tree out breadth first, so that each node's children are
/// contiguous, and its primitives too.
fn flatten(tree: &[BuildNode], prims: &[PrimBox]) -> SlabHierarchy {
    let mut nodes = Vec::with_capacity(tree.len());
    let mut ids = Vec::with_capacity(prims.len());
    if tree.is_empty() {
        return SlabHierarchy { nodes, prims: ids };
    }
    // `order[i]`: the build node laid out at `i`.
    let mut order = Vec::with_capacity(tree.len());
    order.push(0u32);
    let mut i = 0;
    while i < order.len() {
        let b = &tree[order[i] as usize];
        let first_node = order.len() as u32;
        order.extend_from_slice(&b.nodes);
        let first_prim = ids.len() as u32;
        ids.extend(b.prims.iter().map(|&p| prims[p as usize].id));
        nodes.push(Node {
            volume: b.volume,
            first_node,
            first_prim,
            nodes: b.nodes.len() as u16,
            prims: b.prims.len() as u16,
        });
        i += 1;
    }
    SlabHierarchy { nodes, prims: ids }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::slabs::tests::{cloud, slabs_of};
    use crate::accel::{Accelerator, Scratch};
    use crate::math::{Ray, Vec3};
    use crate::scene::{Node, Scene};
    use crate::shapes::{Shape, Sphere};

    #[test]
    fn every_primitive_is_reachable_exactly_once_and_volumes_nest() {
        let scene = cloud(3000);
        let (_, slabs, boxes) = slabs_of(&scene);
        let mut seen = vec![0; boxes.len()];
        let mut reached = vec![false; slabs.nodes.len()];
        reached[0] = true;
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let n = &slabs.nodes[i];
            assert!(n.nodes as usize + n.prims as usize <= MAX_CHILDREN);
            assert!(n.nodes as usize + n.prims as usize >= 1);
            for &id in slabs.prims_of(n) {
                let k = boxes.iter().position(|b| b.id == id).unwrap();
                seen[k] += 1;
            }
            for c in SlabHierarchy::children_of(n) {
                assert!(!reached[c], "node {c} has two parents");
                reached[c] = true;
                assert!(n.volume.contains(&slabs.nodes[c].volume));
                stack.push(c);
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
        assert!(reached.iter().all(|&r| r));
        assert_eq!(slabs.prims.len(), boxes.len());
        assert_eq!(std::mem::size_of::<super::Node>(), 68);
    }

    #[test]
    fn objects_listed_in_sorted_order_make_a_shallow_tree() {
        // Inserted in this order, Goldsmith–Salmon would hang each sphere
        // below the last and build a chain; the shuffled order does not.
        let objects = (0..4096)
            .map(|i| {
                Node::primitive(
                    Shape::Sphere(Sphere::new(Vec3::new(i as f32 * 3.0, 0.0, 0.0), 1.0, false)),
                    0,
                )
            })
            .collect();
        let scene = Scene {
            world: objects,
            ..Scene::default()
        };
        let (_, slabs, _) = slabs_of(&scene);
        let mut depth = vec![0usize; slabs.nodes.len()];
        for (i, n) in slabs.nodes.iter().enumerate() {
            for c in SlabHierarchy::children_of(n) {
                depth[c] = depth[i] + 1;
            }
        }
        let deepest = depth.iter().max().copied().unwrap_or(0);
        assert!(deepest <= 40, "depth {deepest}");
    }

    #[test]
    fn coincident_objects_build_quickly_into_bounded_nodes() {
        let objects = (0..20_000)
            .map(|_| Node::primitive(Shape::Sphere(Sphere::new(Vec3::ONE, 1.0, false)), 0))
            .collect();
        let scene = Scene {
            world: objects,
            ..Scene::default()
        };
        let (geom, slabs, _) = slabs_of(&scene);
        assert!(slabs
            .nodes
            .iter()
            .all(|n| (n.nodes + n.prims) as usize <= MAX_CHILDREN));
        let mut s = Scratch::new();
        let ray = Ray::new(Vec3::new(1.0, 1.0, -5.0), Vec3::Z);
        let hit = slabs.nearest(&geom, &ray, f32::INFINITY, &mut s).unwrap();
        assert!((hit.t - 5.0).abs() < 1e-5);
    }
}
