//! Bounding volume hierarchy, 4 wide: each node holds the boxes of up to
//! four children, built from binary SAH splits (`build.rs`), and one SIMD
//! slab test (glam's `Vec4`) meets all four at once.
//!
//! Nodes store boxes as structure-of-arrays, and the slab test takes the
//! near and far planes by the sign of the ray direction, so it needs no
//! min/max per axis. Leaves live in their parent's slots. Traversal keeps a
//! stack of (child, entry distance); the children a ray meets are pushed
//! farthest first, so the nearest is visited next and a subtree is skipped
//! when a closer hit is already known. Shadow rays stop at the first
//! blocker.

use glam::{BVec4A, Vec4};

use super::{Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit, PrimBox, PrimId};
use crate::math::{Aabb, Ray};

mod build;

const WIDTH: usize = 4;

#[derive(Clone, Copy, Debug)]
#[repr(C, align(16))]
struct Node {
    /// Box planes of the four children: [axis][child]; empty slots hold an
    /// inverted box that no ray meets.
    min: [Vec4; 3],
    max: [Vec4; 3],
    /// Interior child: its node index. Leaf: its first primitive.
    child: [u32; WIDTH],
    /// Leaf: number of primitives; 0 for an interior child or empty slot.
    count: [u8; WIDTH],
    /// Slots in use.
    slots: u32,
}

impl Node {
    fn empty() -> Node {
        Node {
            min: [Vec4::splat(f32::INFINITY); 3],
            max: [Vec4::splat(f32::NEG_INFINITY); 3],
            child: [u32::MAX; WIDTH],
            count: [0; WIDTH],
            slots: 0,
        }
    }

    fn set_box(&mut self, slot: usize, b: &Aabb) {
        for axis in 0..3 {
            self.min[axis][slot] = b.min[axis];
            self.max[axis][slot] = b.max[axis];
        }
    }
}

/// A ray prepared for slab tests against four boxes at a time.
struct SlabRay {
    origin: [Vec4; 3],
    inv_dir: [Vec4; 3],
    /// Per axis: whether the direction is negative, so the near plane is max.
    negative: [bool; 3],
}

impl SlabRay {
    #[inline(always)]
    fn new(ray: &Ray) -> SlabRay {
        let inv = ray.dir.recip();
        SlabRay {
            origin: [0, 1, 2].map(|a| Vec4::splat(ray.origin[a])),
            inv_dir: [0, 1, 2].map(|a| Vec4::splat(inv[a])),
            // By the sign bit: a −0 component has an inverse of −∞, so its
            // near plane is the max one too.
            negative: [0, 1, 2].map(|a| ray.dir[a].is_sign_negative()),
        }
    }

    /// Entry distances of the four children and which are met in [0, t_max].
    #[inline(always)]
    fn test(&self, node: &Node, t_max: f32) -> (Vec4, BVec4A) {
        let mut near = Vec4::ZERO;
        let mut far = Vec4::splat(t_max);
        for axis in 0..3 {
            let (lo, hi) = if self.negative[axis] {
                (node.max[axis], node.min[axis])
            } else {
                (node.min[axis], node.max[axis])
            };
            near = near.max((lo - self.origin[axis]) * self.inv_dir[axis]);
            far = far.min((hi - self.origin[axis]) * self.inv_dir[axis]);
        }
        (near, near.cmple(far))
    }
}

#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// The root's index: the build appends each node after its children.
    root: u32,
    prims: Vec<PrimId>,
}

impl Bvh {
    pub fn build(prims: Vec<PrimBox>) -> Bvh {
        let (nodes, root, prims) = build::build(prims);
        Bvh { nodes, root, prims }
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.prims.capacity() * std::mem::size_of::<PrimId>()
    }

    #[inline(always)]
    fn leaf(&self, first: u32, count: u8) -> &[PrimId] {
        &self.prims[first as usize..first as usize + count as usize]
    }
}

/// The children a node's slab test met, with their entry distances, put
/// in `order` farthest first (at most four: an insertion sort, which keeps
/// slots of equal entry in slot order); returns how many.
#[inline(always)]
fn farthest_first(near: Vec4, met: BVec4A, order: &mut [(f32, usize); WIDTH]) -> usize {
    let mut mask = met.bitmask();
    let mut n = 0;
    while mask != 0 {
        let slot = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        let t = near[slot];
        let mut j = n;
        while j > 0 && order[j - 1].0 < t {
            order[j] = order[j - 1];
            j -= 1;
        }
        order[j] = (t, slot);
        n += 1;
    }
    n
}

impl Bvh {
    /// The nearest hit by the general walk, for any number of nodes.
    #[inline(always)]
    fn nearest_walk(
        &self,
        geom: &Geometry,
        ray: &Ray,
        mut t_max: f32,
        s: &mut Scratch,
    ) -> Option<Hit> {
        let slab = SlabRay::new(ray);
        let mut best = None;
        let mut stack = s.take_stack();
        // The nearest child met goes straight to `next` instead of through
        // the stack.
        let mut next = Some((self.root, 0u8, 0f32));
        while let Some((child, count, t_entry)) = next.take().or_else(|| stack.pop()) {
            if t_entry >= t_max {
                continue;
            }
            if count > 0 {
                self.nearest_in_leaf(geom, ray, child, count, &mut t_max, &mut best, s);
                continue;
            }
            let node = &self.nodes[child as usize];
            s.counters.bbox_tests += node.slots as u64;
            let (near, met) = slab.test(node, t_max);
            let mask = met.bitmask();
            if mask == 0 {
                continue;
            }
            if mask & (mask - 1) == 0 {
                // One child met (about a third of the nodes that meet any,
                // on the SPD scenes): no order to work out.
                let slot = mask.trailing_zeros() as usize;
                next = Some((node.child[slot], node.count[slot], near[slot]));
                continue;
            }
            // The farthest pushed first, the nearest visited next.
            let mut order = [(0f32, 0usize); WIDTH];
            let n = farthest_first(near, met, &mut order);
            for &(t, slot) in &order[..n - 1] {
                stack.push((node.child[slot], node.count[slot], t));
            }
            let (t, slot) = order[n - 1];
            next = Some((node.child[slot], node.count[slot], t));
        }
        s.give_stack(stack);
        best
    }

    /// `nearest` for a hierarchy of one node, whose children are all
    /// leaves: a CSG operand or an instanced object of a few primitives,
    /// asked again at every crossing. No stack: the met leaves are visited
    /// in the order the general walk visits them (nearest entry first, of
    /// equal entries the later slot first), so ties resolve alike.
    #[inline(never)]
    fn nearest_in_one_node(
        &self,
        geom: &Geometry,
        ray: &Ray,
        mut t_max: f32,
        s: &mut Scratch,
    ) -> Option<Hit> {
        let node = &self.nodes[0];
        s.counters.bbox_tests += node.slots as u64;
        let (near, met) = SlabRay::new(ray).test(node, t_max);
        let mut order = [(0f32, 0usize); WIDTH];
        let n = farthest_first(near, met, &mut order);
        let mut best = None;
        for &(t_entry, slot) in order[..n].iter().rev() {
            if t_entry >= t_max {
                continue;
            }
            let (first, count) = (node.child[slot], node.count[slot]);
            self.nearest_in_leaf(geom, ray, first, count, &mut t_max, &mut best, s);
        }
        best
    }

    /// Tests a leaf's primitives, keeping in `best` the nearest hit below
    /// `t_max` (and lowering `t_max` to it). Out-parameters on purpose:
    /// returning the leaf's own best instead cost csg.ray 3 % more
    /// instructions.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn nearest_in_leaf(
        &self,
        geom: &Geometry,
        ray: &Ray,
        first: u32,
        count: u8,
        t_max: &mut f32,
        best: &mut Option<Hit>,
        s: &mut Scratch,
    ) {
        for &id in self.leaf(first, count) {
            if let Some(h) = geom.intersect_out_of_line(id, ray, *t_max, s) {
                *t_max = h.t;
                *best = Some(h);
            }
        }
    }
}

impl Accelerator for Bvh {
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        if self.nodes.is_empty() {
            return None;
        }
        if self.nodes.len() == 1 {
            return self.nearest_in_one_node(geom, ray, t_max, s);
        }
        self.nearest_walk(geom, ray, t_max, s)
    }

    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        if self.nodes.is_empty() {
            return None;
        }
        let slab = SlabRay::new(ray);
        let mut stack = s.take_stack();
        // One interior child met goes straight to `next`, the others
        // through the stack.
        let mut next = Some(self.root);
        let mut found = None;
        'walk: while let Some(index) = next.take().or_else(|| stack.pop().map(|(i, _, _)| i)) {
            let node = &self.nodes[index as usize];
            s.counters.bbox_tests += node.slots as u64;
            let (_, met) = slab.test(node, t_max);
            let mut mask = met.bitmask();
            while mask != 0 {
                let slot = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let count = node.count[slot];
                if count > 0 {
                    let leaf = self.leaf(node.child[slot], count);
                    if let Some(&prim) = leaf
                        .iter()
                        .find(|&&id| geom.intersect_out_of_line(id, ray, t_max, s).is_some())
                    {
                        found = Some(Blocker { prim, cell: None });
                        break 'walk;
                    }
                } else if next.is_none() {
                    next = Some(node.child[slot]);
                } else {
                    stack.push((node.child[slot], 0, 0.0));
                }
            }
        }
        s.give_stack(stack);
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::ListAccel;
    use crate::geometry::PolygonMode;
    use crate::math::Vec3;
    use crate::scene::{Node, Scene};
    use crate::shapes::{Shape, Sphere};

    /// A deterministic cloud of spheres.
    fn cloud(n: usize) -> Scene {
        let mut state = 12345u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let objects = (0..n)
            .map(|_| {
                Node::primitive(
                    Shape::Sphere(Sphere::new(
                        Vec3::new(next(), next(), next()) * 10.0,
                        0.05 + 0.3 * next(),
                        false,
                    )),
                    0,
                )
            })
            .collect();
        Scene {
            world: objects,
            ..Scene::default()
        }
    }

    #[test]
    fn a_single_node_is_walked_as_the_general_walk_walks_it() {
        // Clouds small enough for one node, with each sphere given twice
        // (coincident surfaces: ties the order of visits decides), against
        // the general walk on the same hierarchy: the same hit, and the
        // same tests counted (the same leaves visited in the same order).
        for n in 1..=4 {
            let mut scene = cloud(n);
            let twice = scene.world.clone();
            scene.world.extend(twice);
            let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
            let centres: Vec<Vec3> = boxes.iter().map(|b| b.bounds.centroid()).collect();
            let bvh = Bvh::build(boxes);
            assert_eq!(bvh.nodes.len(), 1, "{n} spheres twice");
            let (mut fast, mut walk) = (Scratch::new(), Scratch::new());
            let mut hits = 0;
            for i in 0..3000 {
                let a = i as f32 * 0.618;
                let origin =
                    Vec3::new(5.0, 5.0, 5.0) + Vec3::new(a.cos(), a.sin(), (a * 0.3).cos()) * 9.0;
                // Near a sphere's centre, mostly within its radius.
                let target = centres[i % centres.len()]
                    + Vec3::new((a * 1.7).sin(), (a * 0.9).cos(), (a * 2.3).cos()) * 0.2;
                let ray = Ray::new(origin, target - origin);
                for t_max in [f32::INFINITY, 9.0] {
                    let want = bvh.nearest_walk(&geom, &ray, t_max, &mut walk);
                    let got = bvh.nearest(&geom, &ray, t_max, &mut fast);
                    assert_eq!(
                        want.map(|h| (h.prim, h.t)),
                        got.map(|h| (h.prim, h.t)),
                        "{n} spheres twice, ray {i}"
                    );
                    hits += want.is_some() as usize;
                }
            }
            assert!(hits > 2000, "the rays should hit: {hits}");
            assert_eq!(fast.counters.sphere_tests, walk.counters.sphere_tests);
            assert_eq!(fast.counters.bbox_tests, walk.counters.bbox_tests);
        }
    }

    #[test]
    fn nearest_and_blocked_agree_with_the_list() {
        // 20,000 spheres take the parallel build path.
        for n in [1, 3, 7, 500, 20_000] {
            let scene = cloud(n);
            let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
            let bvh = Bvh::build(boxes.clone());
            let list = ListAccel::build(boxes);
            let mut c = Scratch::new();
            let mut hits = 0;
            for i in 0..2000 {
                let a = i as f32 * 0.618;
                let origin =
                    Vec3::new(5.0, 5.0, 5.0) + Vec3::new(a.cos(), a.sin(), (a * 0.3).cos()) * 12.0;
                let target = Vec3::new(
                    (a * 1.7).sin() * 5.0 + 5.0,
                    5.0,
                    (a * 2.3).cos() * 5.0 + 5.0,
                );
                let ray = Ray::new(origin, target - origin);
                let want = list.nearest(&geom, &ray, f32::INFINITY, &mut c);
                let got = bvh.nearest(&geom, &ray, f32::INFINITY, &mut c);
                assert_eq!(
                    want.map(|h| h.prim),
                    got.map(|h| h.prim),
                    "{n} spheres, ray {i}"
                );
                hits += want.is_some() as usize;
                for t_max in [1.0, 8.0, 20.0] {
                    assert_eq!(
                        list.blocked(&geom, &ray, t_max, &mut c),
                        bvh.blocked(&geom, &ray, t_max, &mut c)
                    );
                }
            }
            if n == 500 {
                assert!(hits > 500, "the test should exercise hits: {hits}");
            }
        }
    }

    #[test]
    fn nodes_are_full_and_hold_every_primitive_once() {
        let scene = cloud(3000);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let bvh = Bvh::build(boxes);
        let mut seen = vec![0; 3000];
        for n in &bvh.nodes {
            for slot in 0..n.slots as usize {
                if n.count[slot] > 0 {
                    for id in bvh.leaf(n.child[slot], n.count[slot]) {
                        seen[id.index()] += 1;
                    }
                }
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
        // Wide nodes: on average well over two children each (pairs of
        // single-primitive leaves share a slot, so not quite four).
        let slots: u32 = bvh.nodes.iter().map(|n| n.slots).sum();
        let average = slots as f32 / bvh.nodes.len() as f32;
        assert!(average > 2.5, "{average}");
        assert_eq!(std::mem::size_of::<super::Node>(), 128);
    }

    #[test]
    fn directions_with_negative_zero_components_find_their_boxes() {
        // −Vec3::X is (−1, −0, −0): the inverses of the zeros are −∞.
        let scene = Scene {
            world: vec![Node::primitive(
                Shape::Sphere(Sphere::new(Vec3::new(-3.0, 0.0, 0.0), 1.0, false)),
                0,
            )],
            ..Scene::default()
        };
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let bvh = Bvh::build(boxes);
        let ray = Ray::new(Vec3::ZERO, -Vec3::X);
        assert!(ray.dir.y.is_sign_negative());
        let hit = bvh.nearest(&geom, &ray, f32::INFINITY, &mut Scratch::new());
        assert_eq!(hit.map(|h| h.t), Some(2.0));
    }

    #[test]
    fn empty_scene_has_no_hits() {
        let empty = Bvh::build(Vec::new());
        let ray = Ray::new(Vec3::ZERO, Vec3::X);
        let mut c = Scratch::new();
        assert!(empty
            .nearest(&Geometry::default(), &ray, f32::INFINITY, &mut c)
            .is_none());
        assert!(!empty.blocked(&Geometry::default(), &ray, f32::INFINITY, &mut c));
    }
}
