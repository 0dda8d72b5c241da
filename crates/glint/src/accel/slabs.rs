//! Kay–Kajiya slab hierarchy (`--accel slabs`), after Kay & Kajiya, "Ray
//! Tracing Complex Scenes" (SIGGRAPH 1986). Every bounding volume is the
//! intersection of seven slab pairs, along the three axes and the four cube
//! diagonals, so that it hugs slanted and round objects closer than a box.
//! Leaf volumes come from each primitive's own extents along the normals
//! (`Geometry::compile_along`), not from its box. A ray meets a volume on
//! the part of its interval left inside every slab; as the source text
//! (RT News 3:4) advises, that interval starts as [0, maximum distance], so
//! each slab test cuts one interval, and a volume behind the ray or beyond
//! the nearest hit so far fails the same test. The ray's dot products with
//! the seven normals and their reciprocals are worked out once per ray; the
//! seven slabs are then tested four at a time (slabs 0–3 and 3–6 as two
//! SIMD vectors; slab 3 twice, which changes nothing).
//!
//! The hierarchy is built by Goldsmith–Salmon insertion ("Automatic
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
//! insertion among coincident objects. Nodes are 68 bytes: seven pairs of
//! `f32`, then where their child nodes and primitives start, and how many.
//!
//! Nearest hits are found in order of entry distance with a priority queue
//! (a binary heap of (entry distance, node)): a node is opened only when no
//! hit nearer than its entry is known; its primitives are tested, and its
//! child volumes that the ray meets before the nearest hit so far are
//! queued. Shadow rays go depth first and stop at the first blocker.

use std::collections::BinaryHeap;

use glam::Vec4;

use super::{Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit, PrimBox, PrimId};
use crate::math::{Aabb, Ray, Vec3};
use crate::shapes::Extent;

/// Slab pairs per volume.
pub const SLABS: usize = 7;

/// 1/√3, the component of a unit cube diagonal.
const D: f32 = 0.577_350_26;

/// The slab normals: the axes, then the four cube diagonals (one of each
/// opposite pair), as in Kay & Kajiya.
pub const NORMALS: [Vec3; SLABS] = [
    Vec3::X,
    Vec3::Y,
    Vec3::Z,
    Vec3::new(D, D, D),
    Vec3::new(D, D, -D),
    Vec3::new(D, -D, D),
    Vec3::new(-D, D, D),
];

/// Most children (nodes and primitives) of one node.
const MAX_CHILDREN: usize = 32;

/// Seed of the insertion order.
const SHUFFLE_SEED: u64 = 0x5eed_51ab;

/// Volumes are widened by this fraction of the scene's largest coordinate:
/// the ray's projections are rounded to `f32`, and a primitive that only
/// touches its volume's boundary must not be cut off by that rounding.
const PAD: f32 = 1.0 / (1 << 21) as f32;

/// A bounding volume: the least and greatest `n·x` along each slab normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlabVolume {
    pub min: [f32; SLABS],
    pub max: [f32; SLABS],
}

impl SlabVolume {
    pub const EMPTY: SlabVolume = SlabVolume {
        min: [f32::INFINITY; SLABS],
        max: [f32::NEG_INFINITY; SLABS],
    };

    /// From a primitive's extents along `NORMALS`, in that order.
    pub fn from_extents(e: &[Extent; SLABS]) -> SlabVolume {
        SlabVolume {
            min: e.map(|e| e.min),
            max: e.map(|e| e.max),
        }
    }

    /// The volume of a box: its projections on the normals, exact for the
    /// box (and so a bound, looser than the primitive's own extents, for
    /// what the box holds).
    pub fn from_box(b: &Aabb) -> SlabVolume {
        let mut v = SlabVolume::EMPTY;
        for (i, n) in NORMALS.iter().enumerate() {
            let (mut lo, mut hi) = (0f64, 0f64);
            for a in 0..3 {
                let (p, q) = (n[a] as f64 * b.min[a] as f64, n[a] as f64 * b.max[a] as f64);
                lo += p.min(q);
                hi += p.max(q);
            }
            let e = Extent::outward(lo, hi);
            v.min[i] = e.min;
            v.max[i] = e.max;
        }
        v
    }

    #[inline]
    pub fn union(&self, o: &SlabVolume) -> SlabVolume {
        let mut v = *self;
        for i in 0..SLABS {
            v.min[i] = v.min[i].min(o.min[i]);
            v.max[i] = v.max[i].max(o.max[i]);
        }
        v
    }

    /// Whether `o` lies inside this volume.
    pub fn contains(&self, o: &SlabVolume) -> bool {
        (0..SLABS).all(|i| self.min[i] <= o.min[i] && o.max[i] <= self.max[i])
    }

    /// Surface area of the box made by the axis slabs: the build's cost
    /// proxy for the volume's own area. In `f64`, so that no cost of a
    /// finite scene overflows.
    #[inline]
    pub fn box_area(&self) -> f64 {
        let e = |a: usize| (self.max[a] as f64 - self.min[a] as f64).max(0.0);
        let (x, y, z) = (e(0), e(1), e(2));
        2.0 * (x * y + y * z + z * x)
    }

    /// `box_area` of the union with `o`, without forming the union.
    #[inline]
    fn union_box_area(&self, o: &SlabVolume) -> f64 {
        let e = |a: usize| {
            (self.max[a].max(o.max[a]) as f64 - self.min[a].min(o.min[a]) as f64).max(0.0)
        };
        let (x, y, z) = (e(0), e(1), e(2));
        2.0 * (x * y + y * z + z * x)
    }

    /// Widened by `pad` on every side, within the finite `f32`s: planes at
    /// infinity or NaN (from input that no finite scene has) open to the
    /// largest `f32`, so that the build's costs stay numbers.
    fn padded(&self, pad: f32) -> SlabVolume {
        let clean = |x: f32, open: f32| if x.is_finite() { x } else { open };
        let mut v = *self;
        for i in 0..SLABS {
            v.min[i] = (clean(v.min[i], -f32::MAX) - pad).max(-f32::MAX);
            v.max[i] = (clean(v.max[i], f32::MAX) + pad).min(f32::MAX);
        }
        v
    }
}

/// A ray prepared for slab tests: `n·origin` and `1 / n·dir` per normal,
/// as slabs 0–3 and 3–6. `n·origin` is kept twice, once for each plane of
/// a pair, so that a ray parallel to a slab can be moved off its planes
/// (see `new`) at no cost to the test.
#[derive(Clone, Copy, Debug)]
pub struct SlabRay {
    offset_min: [Vec4; 2],
    offset_max: [Vec4; 2],
    inv: [Vec4; 2],
}

/// Slabs 0–3 and 3–6 of `a` as two vectors.
#[inline(always)]
fn halves(a: &[f32; SLABS]) -> [Vec4; 2] {
    [
        Vec4::new(a[0], a[1], a[2], a[3]),
        Vec4::new(a[3], a[4], a[5], a[6]),
    ]
}

impl SlabRay {
    #[inline]
    pub fn new(ray: &Ray) -> SlabRay {
        let mut offset_min = [0f32; SLABS];
        let mut offset_max = [0f32; SLABS];
        let mut inv = [0f32; SLABS];
        for (i, n) in NORMALS.iter().enumerate() {
            let o = n.dot(ray.origin);
            let d = n.dot(ray.dir);
            let r = 1.0 / d;
            if r.is_finite() {
                (offset_min[i], offset_max[i], inv[i]) = (o, o, r);
            } else {
                // Parallel: inside the pair for all t or for none. A huge
                // finite slope instead of ∞ keeps 0·∞ = NaN out, and the
                // origin is moved a rounding margin inward of both planes,
                // so that a ray lying in a plane counts as inside (both
                // differences nonzero, of opposite signs) rather than as
                // leaving at t = 0.
                let margin = o.abs() * (1.0 / (1 << 22) as f32) + f32::MIN_POSITIVE;
                (offset_min[i], offset_max[i]) = (o + margin, o - margin);
                inv[i] = f32::MAX.copysign(d);
            }
        }
        SlabRay {
            offset_min: halves(&offset_min),
            offset_max: halves(&offset_max),
            inv: halves(&inv),
        }
    }

    /// The part of `[0, t_max]` inside volume `v`, if any: `(near, far)`.
    /// `near` is the entry distance (0 when the ray starts inside).
    #[inline(always)]
    pub fn interval(&self, v: &SlabVolume, t_max: f32) -> Option<(f32, f32)> {
        let lo = halves(&v.min);
        let hi = halves(&v.max);
        let mut near = Vec4::ZERO;
        let mut far = Vec4::splat(t_max);
        for k in 0..2 {
            let a = (lo[k] - self.offset_min[k]) * self.inv[k];
            let b = (hi[k] - self.offset_max[k]) * self.inv[k];
            near = near.max(a.min(b));
            far = far.min(a.max(b));
        }
        let (near, far) = (near.max_element(), far.min_element());
        (near <= far).then_some((near, far))
    }
}

/// A node: its volume, then its child nodes (`nodes` of them from
/// `first_node`, contiguous) and its primitives (`prims` from `first_prim`).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
struct Node {
    volume: SlabVolume,
    first_node: u32,
    first_prim: u32,
    nodes: u16,
    prims: u16,
}

#[derive(Clone, Debug, Default)]
pub struct SlabHierarchy {
    nodes: Vec<Node>,
    prims: Vec<PrimId>,
}

/// Heap key: larger for nearer entries (the std heap pops its largest),
/// ties broken by node index. Entry distances are ≥ 0, whose bit patterns
/// order as the numbers do; the sign bit is cleared so that −0 sorts as 0.
#[inline(always)]
fn key(t: f32, node: u32) -> u64 {
    (((!(t.to_bits() & 0x7fff_ffff)) as u64) << 32) | node as u64
}

#[inline(always)]
fn unkey(k: u64) -> (f32, usize) {
    (f32::from_bits(!((k >> 32) as u32)), k as u32 as usize)
}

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

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.prims.capacity() * std::mem::size_of::<PrimId>()
    }

    #[inline(always)]
    fn prims_of(&self, n: &Node) -> &[PrimId] {
        &self.prims[n.first_prim as usize..n.first_prim as usize + n.prims as usize]
    }

    #[inline(always)]
    fn children_of(n: &Node) -> std::ops::Range<usize> {
        n.first_node as usize..n.first_node as usize + n.nodes as usize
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

impl Accelerator for SlabHierarchy {
    fn nearest(&self, geom: &Geometry, ray: &Ray, mut t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let root = self.nodes.first()?;
        let slab = SlabRay::new(ray);
        s.counters.volume_tests += 1;
        let (entry, _) = slab.interval(&root.volume, t_max)?;
        // The heap lives in the scratch between rays, so no ray allocates;
        // an empty vector becomes a heap at no cost.
        let mut heap = BinaryHeap::from(s.take_queue());
        heap.push(key(entry, 0));
        let mut best = None;
        while let Some(k) = heap.pop() {
            let (entry, index) = unkey(k);
            // Every volume still queued is entered at least this far away.
            if entry >= t_max {
                break;
            }
            let node = &self.nodes[index];
            for &id in self.prims_of(node) {
                if let Some(h) = geom.intersect(id, ray, t_max, s) {
                    t_max = h.t;
                    best = Some(h);
                }
            }
            for child in Self::children_of(node) {
                s.counters.volume_tests += 1;
                if let Some((t, _)) = slab.interval(&self.nodes[child].volume, t_max) {
                    heap.push(key(t, child as u32));
                }
            }
        }
        s.give_queue(heap.into_vec());
        best
    }

    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        let root = self.nodes.first()?;
        let slab = SlabRay::new(ray);
        s.counters.volume_tests += 1;
        slab.interval(&root.volume, t_max)?;
        let mut stack = s.take_queue();
        stack.push(0);
        let mut found = None;
        'search: while let Some(index) = stack.pop() {
            let node = &self.nodes[index as usize];
            for &prim in self.prims_of(node) {
                if geom.intersect(prim, ray, t_max, s).is_some() {
                    found = Some(Blocker { prim, cell: None });
                    break 'search;
                }
            }
            for child in Self::children_of(node) {
                s.counters.volume_tests += 1;
                if slab.interval(&self.nodes[child].volume, t_max).is_some() {
                    stack.push(child as u64);
                }
            }
        }
        s.give_queue(stack);
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::ListAccel;
    use crate::geometry::PolygonMode;
    use crate::scene::{Node, Scene};
    use crate::shapes::{Polygon, Shape, Sphere};

    const SQRT_3: f32 = 1.732_050_8;

    /// The cube [-1, 1]³ with its corners cut off by the diagonal slabs
    /// |n·x| ≤ 2/√3 (a corner such as (1, 1, 1) lies at √3 along its
    /// diagonal).
    fn cut_cube() -> SlabVolume {
        let h = 2.0 / SQRT_3;
        SlabVolume {
            min: [-1.0, -1.0, -1.0, -h, -h, -h, -h],
            max: [1.0, 1.0, 1.0, h, h, h, h],
        }
    }

    fn close(got: Option<(f32, f32)>, want: (f32, f32)) -> bool {
        got.is_some_and(|(a, b)| (a - want.0).abs() < 1e-5 && (b - want.1).abs() < 1e-5)
    }

    #[test]
    fn a_ray_along_a_diagonal_enters_and_leaves_through_the_diagonal_slab() {
        // From (-5,-5,-5) along (1,1,1): the axis slabs hold t in
        // [4√3, 6√3], the diagonal slab t in [5√3 - 2/√3, 5√3 + 2/√3], the
        // other diagonals more; the diagonal slab decides both ends.
        let ray = Ray::new(Vec3::splat(-5.0), Vec3::ONE);
        let got = SlabRay::new(&ray).interval(&cut_cube(), f32::INFINITY);
        assert!(close(got, (13.0 / SQRT_3, 17.0 / SQRT_3)), "{got:?}");
    }

    #[test]
    fn a_ray_along_an_axis_enters_and_leaves_through_two_other_diagonals() {
        // Along x at y = z = 0.8: the box holds x in [-1, 1], but the
        // diagonal (-1,1,1) stops x at -0.4 and (1,1,1) at 0.4.
        let ray = Ray::new(Vec3::new(-5.0, 0.8, 0.8), Vec3::X);
        let slab = SlabRay::new(&ray);
        let got = slab.interval(&cut_cube(), f32::INFINITY);
        assert!(close(got, (4.6, 5.4)), "{got:?}");
        // The interval starts as [0, t_max]: a maximum distance inside the
        // volume cuts its far end, one before it misses it.
        assert!(close(slab.interval(&cut_cube(), 5.0), (4.6, 5.0)));
        assert_eq!(slab.interval(&cut_cube(), 4.5), None);
        // And a volume behind the origin is missed.
        let away = Ray::new(Vec3::new(-5.0, 0.8, 0.8), -Vec3::X);
        assert_eq!(
            SlabRay::new(&away).interval(&cut_cube(), f32::INFINITY),
            None
        );
    }

    #[test]
    fn parallel_rays_outside_and_inside_a_diagonal_slab_pair() {
        // Direction (1,-1,0) is parallel to the slabs of (1,1,1). Through
        // (0.9, 0.9, 0.9) the ray stays at 2.7/√3 > 2/√3 along it: outside
        // the pair, although it crosses the box.
        let dir = Vec3::new(1.0, -1.0, 0.0);
        let outside = Ray::new(Vec3::splat(0.9) - dir * 5.0, dir);
        assert_eq!(
            SlabRay::new(&outside).interval(&cut_cube(), f32::INFINITY),
            None
        );
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::ONE);
        assert!(b
            .entry(outside.origin, outside.dir.recip(), f32::INFINITY)
            .is_some());
        // Through (0.5, 0.5, 0.5) it stays at 1.5/√3: inside the pair, which
        // then limits nothing; the axis slabs y ≤ 1 and x ≤ 1 decide.
        let inside = Ray::new(Vec3::splat(0.5) - dir.normalize() * 5.0, dir);
        let s = std::f32::consts::SQRT_2;
        let got = SlabRay::new(&inside).interval(&cut_cube(), f32::INFINITY);
        assert!(close(got, (5.0 - 0.5 * s, 5.0 + 0.5 * s)), "{got:?}");
    }

    #[test]
    fn a_ray_in_a_slab_plane_is_inside_and_one_beside_it_outside() {
        // Along an axis, so parallel to the axis slabs of y and z: lying in
        // either plane of the y pair counts as inside, whatever the sign of
        // the zero in the direction; just beyond them, outside.
        for dir in [Vec3::X, Vec3::new(1.0, -0.0, 0.0)] {
            for y in [1.0, -1.0] {
                let on = Ray::new(Vec3::new(-5.0, y, 0.0), dir);
                let got = SlabRay::new(&on).interval(&cut_cube(), f32::INFINITY);
                // The diagonals cut the edge at y = ±1 down to x in [-1, 1]
                // at z = 0: (±1·x + 1)/√3 ≤ 2/√3.
                assert!(close(got, (4.0, 6.0)), "y = {y}, {dir:?}: {got:?}");
            }
            for y in [1.001, -1.001] {
                let beyond = Ray::new(Vec3::new(-5.0, y, 0.0), dir);
                let got = SlabRay::new(&beyond).interval(&cut_cube(), f32::INFINITY);
                assert_eq!(got, None, "y = {y}");
            }
        }
    }

    #[test]
    fn a_ray_starting_inside_enters_at_zero() {
        let ray = Ray::new(Vec3::ZERO, Vec3::ONE);
        let got = SlabRay::new(&ray).interval(&cut_cube(), f32::INFINITY);
        // It leaves through the diagonal slab, before the box's corner.
        assert!(close(got, (0.0, 2.0 / SQRT_3)), "{got:?}");
        let got = SlabRay::new(&Ray::new(Vec3::new(0.5, 0.0, 0.0), -Vec3::X))
            .interval(&cut_cube(), f32::INFINITY);
        assert!(close(got, (0.0, 1.5)), "{got:?}");
    }

    #[test]
    fn box_volumes_are_the_box() {
        let b = Aabb::new(Vec3::new(0.0, 1.0, 2.0), Vec3::new(1.0, 3.0, 4.0));
        let v = SlabVolume::from_box(&b);
        // Along (1,1,1)/√3 the corners reach 3/√3 and 8/√3.
        assert!(v.min[3] <= 3.0 / SQRT_3 && v.min[3] > 3.0 / SQRT_3 - 1e-6);
        assert!(v.max[3] >= 8.0 / SQRT_3 && v.max[3] < 8.0 / SQRT_3 + 1e-6);
        // A ray just inside the corner (1, 3, 4) meets it; one just outside
        // does not.
        let toward = |p: Vec3| Ray::new(p + Vec3::ONE, -Vec3::ONE);
        let near_corner = toward(Vec3::new(0.999, 2.999, 3.999));
        assert!(SlabRay::new(&near_corner)
            .interval(&v, f32::INFINITY)
            .is_some());
        let past = Ray::new(Vec3::new(1.001, 3.0, 4.0), Vec3::Y);
        assert_eq!(SlabRay::new(&past).interval(&v, f32::INFINITY), None);
    }

    /// A deterministic cloud of spheres and slanted triangles.
    fn cloud(n: usize) -> Scene {
        let mut state = 2024u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let objects = (0..n)
            .map(|i| {
                let c = Vec3::new(next(), next(), next()) * 10.0;
                let shape = if i % 3 == 0 {
                    let (a, b) = (
                        Vec3::new(next(), next(), next()),
                        Vec3::new(next(), 0.5, 1.0),
                    );
                    Shape::Polygon(Polygon::new(vec![c, c + a, c + b]))
                } else {
                    Shape::Sphere(Sphere::new(c, 0.05 + 0.3 * next(), false))
                };
                Node::primitive(shape, 0)
            })
            .collect();
        Scene {
            world: objects,
            ..Scene::default()
        }
    }

    fn slabs_of(scene: &Scene) -> (Geometry, SlabHierarchy, Vec<PrimBox>) {
        let (geom, boxes, extents) =
            Geometry::compile_along(scene, PolygonMode::Triangulate, &NORMALS);
        let slabs = SlabHierarchy::build(boxes.clone(), &extents);
        (geom, slabs, boxes)
    }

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
    fn nearest_and_blocked_agree_with_the_list() {
        for n in [1, 2, 5, 40, 1500] {
            let scene = cloud(n);
            let (geom, slabs, boxes) = slabs_of(&scene);
            let list = ListAccel::build(boxes);
            let mut s = Scratch::new();
            let mut hits = 0;
            for i in 0..3000 {
                let a = i as f32 * 0.618;
                let origin =
                    Vec3::new(5.0, 5.0, 5.0) + Vec3::new(a.cos(), a.sin(), (a * 0.3).cos()) * 12.0;
                let target = Vec3::new(
                    (a * 1.7).sin() * 5.0 + 5.0,
                    (a * 0.9).cos() * 5.0 + 5.0,
                    (a * 2.3).cos() * 5.0 + 5.0,
                );
                let ray = Ray::new(origin, target - origin);
                let want = list.nearest(&geom, &ray, f32::INFINITY, &mut s);
                let got = slabs.nearest(&geom, &ray, f32::INFINITY, &mut s);
                assert_eq!(want.map(|h| h.t), got.map(|h| h.t), "{n} objects, ray {i}");
                hits += want.is_some() as usize;
                for t_max in [1.0, 8.0, 14.0, 20.0] {
                    assert_eq!(
                        list.blocked(&geom, &ray, t_max, &mut s),
                        slabs.blocked(&geom, &ray, t_max, &mut s),
                        "{n} objects, ray {i}, t_max {t_max}"
                    );
                }
            }
            if n == 1500 {
                assert!(hits > 1000, "the test should exercise hits: {hits}");
            }
        }
    }

    #[test]
    fn tight_volumes_spare_tests_that_boxes_cannot() {
        // A triangle across the diagonal of its box, seen along z through
        // the empty corner of the box: the box volume lets the ray reach the
        // triangle test, the triangle's own extents do not.
        let scene = Scene {
            world: vec![Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    Vec3::new(0.0, 0.0, 0.0),
                    Vec3::new(1.0, 0.0, 1.0),
                    Vec3::new(0.0, 1.0, 1.0),
                ])),
                0,
            )],
            ..Scene::default()
        };
        let (geom, boxes, extents) =
            Geometry::compile_along(&scene, PolygonMode::Triangulate, &NORMALS);
        let ray = Ray::new(Vec3::new(0.9, 0.9, 5.0), -Vec3::Z);
        let mut s = Scratch::new();
        let tight = SlabHierarchy::build(boxes.clone(), &extents);
        assert_eq!(tight.nearest(&geom, &ray, f32::INFINITY, &mut s), None);
        assert_eq!(s.counters.triangle_tests, 0);
        assert_eq!(s.counters.volume_tests, 1);
        let loose = SlabHierarchy::build(boxes, &[]);
        assert_eq!(loose.nearest(&geom, &ray, f32::INFINITY, &mut s), None);
        assert_eq!(s.counters.triangle_tests, 1);
    }

    #[test]
    fn nearer_volumes_are_opened_first() {
        // Two clusters of eight spheres on the x axis, the far one listed
        // first. A ray along the axis meets the near cluster at t = 9 and
        // must never open the far one (entered at t ≈ 100).
        let sphere = |x: f32, k: usize| {
            Node::primitive(
                Shape::Sphere(Sphere::new(
                    Vec3::new(
                        x + (k % 2) as f32 * 2.5,
                        (k / 2 % 2) as f32 * 2.5,
                        (k / 4) as f32 * 2.5,
                    ),
                    1.0,
                    false,
                )),
                0,
            )
        };
        let objects = (0..8)
            .map(|k| sphere(110.0, k))
            .chain((0..8).map(|k| sphere(0.0, k)))
            .collect();
        let scene = Scene {
            world: objects,
            ..Scene::default()
        };
        let (geom, slabs, _) = slabs_of(&scene);
        let mut s = Scratch::new();
        let ray = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
        let hit = slabs.nearest(&geom, &ray, f32::INFINITY, &mut s).unwrap();
        assert!((hit.t - 9.0).abs() < 1e-5);
        assert!(
            s.counters.sphere_tests <= 8,
            "{} sphere tests",
            s.counters.sphere_tests
        );
        // A shadow ray that stops short of the far cluster finds the first
        // blocker without it too.
        let mut s = Scratch::new();
        assert!(slabs.blocked(&geom, &ray, 50.0, &mut s));
        assert!(s.counters.sphere_tests <= 8);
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

    #[test]
    fn empty_scene_has_no_hits() {
        let empty = SlabHierarchy::build(Vec::new(), &[]);
        let ray = Ray::new(Vec3::ZERO, Vec3::X);
        let mut s = Scratch::new();
        assert!(empty
            .nearest(&Geometry::default(), &ray, f32::INFINITY, &mut s)
            .is_none());
        assert!(!empty.blocked(&Geometry::default(), &ray, f32::INFINITY, &mut s));
        assert_eq!(empty.node_count(), 0);
    }

    #[test]
    fn heap_keys_order_by_distance_then_node() {
        assert!(key(1.0, 5) > key(2.0, 0));
        assert!(key(0.0, 0) > key(f32::MIN_POSITIVE, 9));
        assert_eq!(key(-0.0, 3), key(0.0, 3));
        assert_eq!(unkey(key(2.5, 7)), (2.5, 7));
    }
}
