//! Building the 4-wide hierarchy straight from binary SAH splits
//! (`sah.rs`), with no binary tree in between: a node starts as the two
//! halves of its group's split, and the half with the largest surface area
//! that is not a leaf is split again until the node has four children (the
//! usual BVH2 → BVH4 collapse, done as the splits are made). Each group is
//! split once, when it is made, so a child that becomes a node of its own
//! starts from the split already made.
//!
//! Big groups build their children on every core. A subtree small enough
//! to build on one thread is built into a list of its own and then
//! appended to the shared array of nodes at once (its indices shifted), and
//! its list freed; a node above those is appended once its children are.
//! So the build holds, besides the items and the nodes, only the lists of
//! the subtrees in progress, and no node is copied twice. Which subtree
//! finishes first decides where it lies in the array, but not the tree.

use super::{Node, WIDTH};
use crate::accel::sah::{self, Group};
use crate::geometry::{PrimBox, PrimId};
use rayon::prelude::*;
use std::sync::Mutex;

/// Groups of at least this many items build their children in parallel.
const PARALLEL_MIN: usize = 1 << 14;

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
        // Two primitives share a slot however they would split: no need
        // to work the split out.
        let split = if g.len <= 2 {
            None
        } else {
            sah::split(&mut items[start..start + g.len], &g)
        };
        Candidate { group: g, split }
    }

    /// Whether the group takes a slot as a leaf: unsplit (as two
    /// primitives always are: two leaves of one primitive each would cost
    /// a node of 128 bytes and save almost no work).
    fn is_leaf(&self) -> bool {
        self.split.is_none()
    }
}

/// The nodes, the root's index and the primitives in leaf order of the
/// hierarchy over `items`.
pub(super) fn build(mut items: Vec<PrimBox>) -> (Vec<Node>, u32, Vec<PrimId>) {
    let mut nodes = Vec::new();
    let mut root_index = 0;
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
            let shared = Mutex::new(Vec::new());
            root_index = build_shared(&mut items, 0, root, &shared);
            nodes = shared.into_inner().unwrap_or_else(|e| e.into_inner());
        }
    }
    nodes.shrink_to_fit();
    // Reuses the items' memory for the ids; then gives back the rest.
    let mut ids: Vec<PrimId> = items.into_iter().map(|p| p.id).collect();
    ids.shrink_to_fit();
    (nodes, root_index, ids)
}

/// Builds the subtree of `root` (split, not a leaf), whose items are
/// `items`, starting at `offset` in the build's order, into `shared`;
/// returns its root's index there.
fn build_shared(
    items: &mut [PrimBox],
    offset: usize,
    root: Candidate,
    shared: &Mutex<Vec<Node>>,
) -> u32 {
    if root.group.len < PARALLEL_MIN {
        let mut own = Vec::new();
        build_node(items, offset, root, &mut own);
        return append(shared, own);
    }
    let (mut node, kids) = node_of(items, offset, root);
    // The interior children's items are disjoint ranges of `items`: cut
    // them apart in the order they lie in, and build each on its own.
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
    let built: Vec<(usize, u32)> = jobs
        .into_par_iter()
        .map(|(slot, start, kid_items, kid)| (slot, build_shared(kid_items, start, kid, shared)))
        .collect();
    for (slot, index) in built {
        node.child[slot] = index;
    }
    // Its children's indices are already those of the shared list.
    let mut nodes = shared.lock().unwrap_or_else(|e| e.into_inner());
    nodes.push(node);
    nodes.len() as u32 - 1
}

/// Appends `own`, a subtree whose interior children are indices into
/// `own` and whose root is its first node, to `shared`; returns the root's
/// index there.
fn append(shared: &Mutex<Vec<Node>>, own: Vec<Node>) -> u32 {
    // A panic elsewhere cannot leave the list half-written: take it as is.
    let mut nodes = shared.lock().unwrap_or_else(|e| e.into_inner());
    let base = nodes.len() as u32;
    nodes.extend(own.into_iter().map(|mut node| {
        for slot in 0..node.slots as usize {
            if node.count[slot] == 0 {
                node.child[slot] += base;
            }
        }
        node
    }));
    base
}

/// Appends the node of `candidate` (split, not a leaf) and its subtree to
/// `nodes`, on this thread; returns the node's index there.
fn build_node(
    items: &mut [PrimBox],
    offset: usize,
    candidate: Candidate,
    nodes: &mut Vec<Node>,
) -> u32 {
    let (mut node, kids) = node_of(items, offset, candidate);
    let me = nodes.len();
    nodes.push(node);
    for (slot, kid) in kids.into_iter().enumerate() {
        if !kid.is_leaf() {
            node.child[slot] = build_node(items, offset, kid, nodes);
        }
    }
    nodes[me] = node;
    me as u32
}

/// The node of `candidate` (split, not a leaf), its boxes and leaves
/// filled in, and its children (those not leaves still to be built).
fn node_of(items: &mut [PrimBox], offset: usize, candidate: Candidate) -> (Node, Vec<Candidate>) {
    let kids = children(items, offset, candidate);
    let mut node = Node::empty();
    node.slots = kids.len() as u32;
    for (slot, kid) in kids.iter().enumerate() {
        node.set_box(slot, &kid.group.bounds);
        if kid.is_leaf() {
            node.child[slot] = kid.group.start as u32;
            node.count[slot] = kid.group.len as u8;
        }
    }
    (node, kids)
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
