//! Walking the slab hierarchy. A ray meets a volume on the part of its
//! interval left inside every slab; as the source text (RT News 3:4)
//! advises, that interval starts as [0, maximum distance], so each slab test
//! cuts one interval, and a volume behind the ray or beyond the nearest hit
//! so far fails the same test. The ray's dot products with the seven normals
//! and their reciprocals are worked out once per ray; the seven slabs are
//! then tested four at a time (slabs 0–3 and 3–6 as two SIMD vectors; slab 3
//! twice, which changes nothing).
//!
//! Nearest hits are found in order of entry distance with a priority queue
//! (a binary heap of (entry distance, node)): a node is opened only when no
//! hit nearer than its entry is known; its primitives are tested, and its
//! child volumes that the ray meets before the nearest hit so far are
//! queued. Shadow rays go depth first and stop at the first blocker.

use std::collections::BinaryHeap;

use glam::Vec4;

use super::{SlabHierarchy, SlabVolume, NORMALS, SLABS};
use crate::accel::{Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit};
use crate::math::Ray;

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
    use crate::accel::slabs::tests::{cloud, slabs_of, SQRT_3};
    use crate::accel::ListAccel;
    use crate::math::{Aabb, Vec3};
    use crate::scene::{Node, Scene};
    use crate::shapes::{Shape, Sphere};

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
