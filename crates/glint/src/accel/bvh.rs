//! Bounding volume hierarchy over the primitives' boxes, built top-down with
//! the binned surface area heuristic (Wald, "On fast Construction of
//! SAH-based Bounding Volume Hierarchies", 2007): centroids are binned along
//! each axis, the split with the least estimated cost is taken, and a node
//! becomes a leaf when splitting would cost more than testing its primitives.
//!
//! Nodes are 32 bytes, stored depth-first: an interior node's first child
//! follows it, the index of the second is stored. Traversal tests both
//! children's boxes, descends into the nearer and keeps the farther on a
//! stack with its entry distance, so that it is skipped once a closer hit is
//! known. Shadow rays stop at the first blocker.

use super::Accelerator;
use crate::geometry::{Geometry, Hit, PrimBox, PrimId};
use crate::math::{Aabb, Ray, Vec3};
use crate::stats::Counters;

/// Estimated cost of visiting a node, relative to one primitive test.
const TRAVERSAL_COST: f32 = 1.0;
const INTERSECTION_COST: f32 = 1.2;
const BINS: usize = 16;
/// Leaves hold at most this many primitives unless they cannot be split.
const MAX_LEAF: usize = 8;
/// Deeper than this, nodes become leaves; the traversal stack fits it.
const MAX_DEPTH: usize = 60;

#[derive(Clone, Copy, Debug)]
struct Node {
    min: Vec3,
    /// Leaf: index of the first primitive. Interior: index of second child.
    first_or_second: u32,
    max: Vec3,
    /// Number of primitives; 0 for an interior node.
    count: u32,
}

impl Node {
    #[inline(always)]
    fn entry(&self, origin: Vec3, inv_dir: Vec3, t_max: f32) -> Option<f32> {
        Aabb::new(self.min, self.max).entry(origin, inv_dir, t_max)
    }
}

#[derive(Clone, Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    prims: Vec<PrimId>,
}

/// A primitive during construction.
#[derive(Clone, Copy)]
struct Item {
    bounds: Aabb,
    centroid: Vec3,
    id: PrimId,
}

#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    count: usize,
}

impl Bvh {
    pub fn build(prims: Vec<PrimBox>) -> Bvh {
        let mut items: Vec<Item> = prims
            .into_iter()
            .map(|p| Item {
                bounds: p.bounds,
                centroid: p.bounds.centroid(),
                id: p.id,
            })
            .collect();
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(items.len().max(1) * 2 / MAX_LEAF.min(4)),
            prims: Vec::new(),
        };
        if !items.is_empty() {
            bvh.nodes.push(Node {
                min: Vec3::ZERO,
                max: Vec3::ZERO,
                first_or_second: 0,
                count: 0,
            });
            bvh.build_node(0, &mut items, 0, 0);
        }
        bvh.nodes.shrink_to_fit();
        bvh.prims = items.into_iter().map(|i| i.id).collect();
        bvh
    }

    /// Fills `self.nodes[index]` for `items`, which start at `first` in the
    /// final primitive order.
    fn build_node(&mut self, index: usize, items: &mut [Item], first: usize, depth: usize) {
        let bounds = items.iter().fold(Aabb::EMPTY, |b, i| b.union(&i.bounds));
        let leaf = Node {
            min: bounds.min,
            max: bounds.max,
            first_or_second: first as u32,
            count: items.len() as u32,
        };
        let n = items.len();
        if n <= 1 || depth >= MAX_DEPTH {
            self.nodes[index] = leaf;
            return;
        }
        let split = match best_split(items, &bounds) {
            Some((axis, position, cost)) => {
                if cost >= n as f32 * INTERSECTION_COST && n <= MAX_LEAF {
                    self.nodes[index] = leaf;
                    return;
                }
                partition(items, |i| i.centroid[axis] < position)
            }
            // All centroids coincide: no split helps, but leaves stay small.
            None if n <= MAX_LEAF * 2 => {
                self.nodes[index] = leaf;
                return;
            }
            None => n / 2,
        };
        // A binned split can leave one side empty only through rounding.
        let split = if split == 0 || split == n {
            n / 2
        } else {
            split
        };
        let (left, right) = items.split_at_mut(split);
        let left_index = self.nodes.len();
        debug_assert_eq!(left_index, index + 1);
        self.nodes.push(leaf);
        self.build_node(left_index, left, first, depth + 1);
        let right_index = self.nodes.len();
        self.nodes.push(leaf);
        self.build_node(right_index, right, first + split, depth + 1);
        self.nodes[index] = Node {
            min: bounds.min,
            max: bounds.max,
            first_or_second: right_index as u32,
            count: 0,
        };
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    pub fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.prims.capacity() * std::mem::size_of::<PrimId>()
    }

    /// Depth-first walk shared by both queries. `on_leaf` tests a leaf's
    /// primitives and returns the new `t_max`, or `None` to stop at once.
    #[inline(always)]
    fn traverse(
        &self,
        ray: &Ray,
        mut t_max: f32,
        c: &mut Counters,
        mut on_leaf: impl FnMut(&[PrimId], f32, &mut Counters) -> Option<f32>,
    ) {
        let Some(root) = self.nodes.first() else {
            return;
        };
        let inv_dir = ray.dir.recip();
        let origin = ray.origin;
        c.bbox_tests += 1;
        if root.entry(origin, inv_dir, t_max).is_none() {
            return;
        }
        let mut stack = [(0u32, 0f32); MAX_DEPTH + 4];
        let mut top = 0usize;
        let mut index = 0usize;
        loop {
            let node = &self.nodes[index];
            if node.count > 0 {
                let first = node.first_or_second as usize;
                let leaf = &self.prims[first..first + node.count as usize];
                match on_leaf(leaf, t_max, c) {
                    Some(t) => t_max = t,
                    None => return,
                }
            } else {
                let (a, b) = (index + 1, node.first_or_second as usize);
                let (na, nb) = (&self.nodes[a], &self.nodes[b]);
                c.bbox_tests += 2;
                let ta = na.entry(origin, inv_dir, t_max);
                let tb = nb.entry(origin, inv_dir, t_max);
                match (ta, tb) {
                    (Some(ta), Some(tb)) => {
                        let (near, far, t_far) = if ta <= tb { (a, b, tb) } else { (b, a, ta) };
                        stack[top] = (far as u32, t_far);
                        top += 1;
                        index = near;
                        continue;
                    }
                    (Some(_), None) => {
                        index = a;
                        continue;
                    }
                    (None, Some(_)) => {
                        index = b;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next subtree that may still hold a closer hit.
            loop {
                if top == 0 {
                    return;
                }
                top -= 1;
                let (i, t_entry) = stack[top];
                if t_entry < t_max {
                    index = i as usize;
                    break;
                }
            }
        }
    }
}

impl Accelerator for Bvh {
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> Option<Hit> {
        let mut best = None;
        self.traverse(ray, t_max, c, |leaf, mut t, c| {
            for &id in leaf {
                if let Some(h) = geom.intersect(id, ray, t, c) {
                    t = h.t;
                    best = Some(h);
                }
            }
            Some(t)
        });
        best
    }

    fn blocked(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> bool {
        let mut blocked = false;
        self.traverse(ray, t_max, c, |leaf, t, c| {
            if leaf
                .iter()
                .any(|&id| geom.intersect(id, ray, t, c).is_some())
            {
                blocked = true;
                None
            } else {
                Some(t)
            }
        });
        blocked
    }
}

/// The cheapest binned split of `items`: (axis, centroid position, cost).
fn best_split(items: &[Item], bounds: &Aabb) -> Option<(usize, f32, f32)> {
    let centroids = items
        .iter()
        .fold(Aabb::EMPTY, |b, i| b.grow_point(i.centroid));
    let extent = centroids.extent();
    let parent_area = bounds.surface_area().max(f32::MIN_POSITIVE);
    let mut best: Option<(usize, f32, f32)> = None;
    for axis in 0..3 {
        if !(extent[axis] > 0.0) {
            continue;
        }
        let lo = centroids.min[axis];
        let scale = BINS as f32 / extent[axis];
        let bin_of = |c: f32| (((c - lo) * scale) as usize).min(BINS - 1);
        let mut bins = [Bin {
            bounds: Aabb::EMPTY,
            count: 0,
        }; BINS];
        for item in items {
            let b = &mut bins[bin_of(item.centroid[axis])];
            b.bounds = b.bounds.union(&item.bounds);
            b.count += 1;
        }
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
fn partition(items: &mut [Item], left: impl Fn(&Item) -> bool) -> usize {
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
    use crate::accel::ListAccel;
    use crate::geometry::PolygonMode;
    use crate::scene::{Object, Scene};
    use crate::shapes::{Shape, Sphere};

    /// A deterministic cloud of spheres.
    fn cloud(n: usize) -> Scene {
        let mut state = 12345u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let objects = (0..n)
            .map(|_| Object {
                shape: Shape::Sphere(Sphere::new(
                    Vec3::new(next(), next(), next()) * 10.0,
                    0.05 + 0.3 * next(),
                    false,
                )),
                material: 0,
            })
            .collect();
        Scene {
            objects,
            ..Scene::default()
        }
    }

    #[test]
    fn nearest_and_blocked_agree_with_the_list() {
        let scene = cloud(500);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let bvh = Bvh::build(boxes.clone());
        let list = ListAccel::build(boxes);
        let mut c = Counters::default();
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
            assert_eq!(want.map(|h| h.prim), got.map(|h| h.prim), "ray {i}");
            hits += want.is_some() as usize;
            for t_max in [1.0, 8.0, 20.0] {
                assert_eq!(
                    list.blocked(&geom, &ray, t_max, &mut c),
                    bvh.blocked(&geom, &ray, t_max, &mut c)
                );
            }
        }
        assert!(hits > 500, "the test should exercise hits: {hits}");
    }

    #[test]
    fn every_primitive_is_in_exactly_one_leaf_and_leaves_are_small() {
        let scene = cloud(3000);
        let (_, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let bvh = Bvh::build(boxes);
        let mut seen = vec![0; 3000];
        for n in bvh.nodes.iter().filter(|n| n.count > 0) {
            assert!(n.count as usize <= MAX_LEAF);
            for id in &bvh.prims[n.first_or_second as usize..(n.first_or_second + n.count) as usize]
            {
                seen[id.index()] += 1;
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
    }

    #[test]
    fn coincident_primitives_and_empty_scenes_build() {
        let same: Vec<PrimBox> = (0..100)
            .map(|i| PrimBox {
                id: PrimId::new(crate::geometry::PrimKind::Sphere, i),
                bounds: Aabb::new(Vec3::ZERO, Vec3::ONE),
            })
            .collect();
        let bvh = Bvh::build(same);
        assert!(bvh.nodes.iter().all(|n| n.count as usize <= MAX_LEAF * 2));
        let empty = Bvh::build(Vec::new());
        let ray = Ray::new(Vec3::ZERO, Vec3::X);
        assert!(empty
            .nearest(
                &Geometry::default(),
                &ray,
                f32::INFINITY,
                &mut Counters::default()
            )
            .is_none());
    }
}
