//! Building the 4-wide hierarchy straight from binary SAH splits
//! (`sah.rs`), with no binary tree in between: a node starts as the two
//! halves of its group's split, and the half with the largest surface area
//! that is not a leaf is split again until the node has four children (the
//! usual BVH2 → BVH4 collapse, done as the splits are made). Each group is
//! split once, when it is made, so a child that becomes a node of its own
//! starts from the split already made.
//!
//! Big groups build their children on every core, each into a chunk of
//! nodes of its own; the chunks are copied once, in depth-first order, into
//! the final array, and each is freed as it is copied. So the build holds,
//! besides the items, only the nodes themselves.

use super::{Node, WIDTH};
use crate::accel::sah::{self, Group};
use crate::geometry::{PrimBox, PrimId};
use rayon::prelude::*;

/// Groups of at least this many items build their children in parallel.
const PARALLEL_MIN: usize = 1 << 14;
/// In a chunk's node, a child index with this bit refers to the root of
/// the chunk's sub-chunk of that number instead of to a node of the chunk.
const IN_SUB_CHUNK: u32 = 1 << 31;

/// The nodes of a subtree, its root first, in depth-first order, and the
/// subtrees built beside it in parallel.
#[derive(Default)]
struct Chunk {
    nodes: Vec<Node>,
    subs: Vec<Chunk>,
}

/// A group and its split, made when the group was (its items are already
/// partitioned).
struct Candidate {
    group: Group,
    split: Option<(Group, Group)>,
}

impl Candidate {
    /// The group `g` of `items`, which start at `offset` in the build's
    /// order, split.
    fn new(items: &mut [PrimBox], offset: usize, g: Group) -> Candidate {
        let start = g.start - offset;
        Candidate {
            group: g,
            split: sah::split(&mut items[start..start + g.len], &g),
        }
    }

    /// Whether the group takes a slot as a leaf: unsplit, or two
    /// primitives (two leaves of one primitive each cost a node of 128
    /// bytes and save almost no work, so such a pair shares a slot).
    fn is_leaf(&self) -> bool {
        self.split.is_none() || self.group.len == 2
    }
}

/// The nodes and the primitives in leaf order of the hierarchy over
/// `items`.
pub(super) fn build(mut items: Vec<PrimBox>) -> (Vec<Node>, Vec<PrimId>) {
    let mut nodes = Vec::new();
    if !items.is_empty() {
        let root = Group::of(&items, 0, 0);
        let root = Candidate::new(&mut items, 0, root);
        if root.split.is_none() {
            // A single leaf: one node with one slot.
            let mut n = Node::empty();
            n.set_box(0, &root.group.bounds);
            n.child[0] = 0;
            n.count[0] = root.group.len as u8;
            n.slots = 1;
            nodes.push(n);
        } else {
            let chunk = build_chunk(&mut items, 0, root);
            nodes.reserve_exact(node_count(&chunk));
            flatten(chunk, &mut nodes);
        }
    }
    // Reuses the items' memory for the ids; then gives back the rest.
    let mut ids: Vec<PrimId> = items.into_iter().map(|p| p.id).collect();
    ids.shrink_to_fit();
    (nodes, ids)
}

/// The chunk of the subtree of `root` (split, not a leaf), whose items
/// are `items`, starting at `offset` in the build's order.
fn build_chunk(items: &mut [PrimBox], offset: usize, root: Candidate) -> Chunk {
    let mut chunk = Chunk::default();
    build_node(items, offset, root, &mut chunk);
    chunk
}

/// Appends the node of `candidate` (split, not a leaf) and its subtree to
/// `chunk`; returns the node's index there.
fn build_node(items: &mut [PrimBox], offset: usize, candidate: Candidate, chunk: &mut Chunk) -> u32 {
    let parallel = candidate.group.len >= PARALLEL_MIN;
    let kids = children(items, offset, candidate);
    let me = chunk.nodes.len();
    chunk.nodes.push(Node::empty());
    let mut node = Node::empty();
    node.slots = kids.len() as u32;
    for (slot, kid) in kids.iter().enumerate() {
        node.set_box(slot, &kid.group.bounds);
        if kid.is_leaf() {
            node.child[slot] = kid.group.start as u32;
            node.count[slot] = kid.group.len as u8;
        }
    }
    if parallel {
        // The interior children's items are disjoint ranges of `items`:
        // cut them apart in the order they lie in, build each on its own.
        let mut inner: Vec<(usize, Candidate)> = kids
            .into_iter()
            .enumerate()
            .filter(|(_, k)| !k.is_leaf())
            .collect();
        inner.sort_by_key(|(_, k)| k.group.start);
        let mut jobs = Vec::with_capacity(inner.len());
        let mut rest = items;
        let mut rest_offset = offset;
        for (slot, kid) in inner {
            let (start, len) = (kid.group.start, kid.group.len);
            let (_, from_kid) = rest.split_at_mut(start - rest_offset);
            let (kid_items, after) = from_kid.split_at_mut(len);
            jobs.push((slot, start, kid_items, kid));
            rest = after;
            rest_offset = start + len;
        }
        let built: Vec<(usize, Chunk)> = jobs
            .into_par_iter()
            .map(|(slot, start, kid_items, kid)| (slot, build_chunk(kid_items, start, kid)))
            .collect();
        for (slot, sub) in built {
            node.child[slot] = IN_SUB_CHUNK | chunk.subs.len() as u32;
            chunk.subs.push(sub);
        }
    } else {
        for (slot, kid) in kids.into_iter().enumerate() {
            if !kid.is_leaf() {
                node.child[slot] = build_node(items, offset, kid, chunk);
            }
        }
    }
    chunk.nodes[me] = node;
    me as u32
}

/// The up to four children of `candidate`'s node: its split's halves,
/// then, while there is room, the halves of the widest child that is not a
/// leaf (largest surface area; the last of equals), in its slot and the
/// next free one.
fn children(items: &mut [PrimBox], offset: usize, candidate: Candidate) -> Vec<Candidate> {
    let (a, b) = candidate
        .split
        .expect("a node is built only for a split group");
    let mut kids = Vec::with_capacity(WIDTH);
    kids.push(Candidate::new(items, offset, a));
    kids.push(Candidate::new(items, offset, b));
    while kids.len() < WIDTH {
        let widest = (0..kids.len())
            .filter(|&i| !kids[i].is_leaf())
            .max_by(|&i, &j| {
                kids[i]
                    .group
                    .bounds
                    .surface_area()
                    .total_cmp(&kids[j].group.bounds.surface_area())
            });
        let Some(i) = widest else { break };
        let (left, right) = kids[i].split.expect("not a leaf, so split");
        kids[i] = Candidate::new(items, offset, left);
        kids.push(Candidate::new(items, offset, right));
    }
    kids
}

fn node_count(chunk: &Chunk) -> usize {
    chunk.nodes.len() + chunk.subs.iter().map(node_count).sum::<usize>()
}

/// Appends `chunk`'s nodes and then its sub-chunks' to `out`, each chunk
/// freed once copied, with child indices made global; returns the index
/// of the chunk's root.
fn flatten(chunk: Chunk, out: &mut Vec<Node>) -> u32 {
    let base = out.len();
    let Chunk { nodes, subs } = chunk;
    let len = nodes.len();
    out.extend_from_slice(&nodes);
    drop(nodes);
    let roots: Vec<u32> = subs.into_iter().map(|sub| flatten(sub, out)).collect();
    for node in &mut out[base..base + len] {
        for slot in 0..node.slots as usize {
            if node.count[slot] == 0 {
                let c = node.child[slot];
                node.child[slot] = if c & IN_SUB_CHUNK != 0 {
                    roots[(c & !IN_SUB_CHUNK) as usize]
                } else {
                    base as u32 + c
                };
            }
        }
    }
    base as u32
}
