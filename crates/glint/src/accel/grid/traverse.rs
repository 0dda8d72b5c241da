//! Walking the uniform grid with the 3D-DDA of Amanatides & Woo, for
//! nearest hits, shadow-ray blockers and the voxel shadow cache's cell test.
//!
//! Traversal stops as soon as the nearest hit found lies inside the current
//! voxel: a hit beyond it may be beaten by an object of a later voxel, so the
//! walk goes on, keeping the nearest hit so far. Mailboxing with ray ids (the
//! source text: "I store a ray_id with every object to insure that any given
//! ray is tested for intersection with an object ONLY ONCE even if it spans
//! multiple voxels") uses the per-thread `Scratch::mailbox`, never a field of
//! the shared primitive, so it is correct on any number of threads. Because
//! the nearest-so-far hit survives from voxel to voxel, an object tested in
//! an earlier voxel whose hit lay beyond it is still found when the walk
//! reaches that hit.

use super::UniformGrid;
use crate::accel::{Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit, PrimId};
use crate::math::Ray;

impl UniformGrid {
    /// The nearest hit below `t_max` under the current ray id.
    fn walk_nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let mut best = Nearest::below(t_max);
        for &id in &self.outside {
            if let Some(h) = geom.intersect(id, ray, best.limit, s) {
                best.offer(h, geom.slot(id));
            }
        }
        let Some(mut walk) = Walk::start(self, ray, best.limit) else {
            return best.hit;
        };
        loop {
            s.counters.cells_visited += 1;
            for &id in self.cell_refs(walk.cell_index(self)) {
                let slot = geom.slot(id);
                if !s.first_test(slot) {
                    s.counters.mailbox_skips += 1;
                    continue;
                }
                if let Some(h) = geom.intersect(id, ray, best.limit, s) {
                    best.offer(h, slot);
                }
            }
            // A hit inside this voxel cannot be beaten by a later one; a hit
            // beyond it can, so the walk goes on. (On the boundary itself a
            // later voxel could still hold a tie.)
            if best.hit.is_some_and(|h| h.t < walk.exit()) {
                return best.hit;
            }
            if !walk.advance(self, ray) {
                return best.hit;
            }
        }
    }
}

/// The nearest hit so far. Ties at exactly the same distance (coincident
/// faces, shared edges) go to the lower mailbox slot, so the answer does not
/// depend on the order in which voxels meet primitives: for primitives of
/// one kind it is the list's, which keeps the first in scene order.
struct Nearest {
    hit: Option<Hit>,
    slot: usize,
    /// The distance a primitive test must stay below: the caller's limit,
    /// then just above the best hit, so that a tie is still reported.
    limit: f32,
}

impl Nearest {
    fn below(t_max: f32) -> Nearest {
        Nearest {
            hit: None,
            slot: usize::MAX,
            limit: t_max,
        }
    }

    #[inline(always)]
    fn offer(&mut self, h: Hit, slot: usize) {
        let better = match self.hit {
            None => true,
            Some(b) => h.t < b.t || (h.t == b.t && slot < self.slot),
        };
        if better {
            self.hit = Some(h);
            self.slot = slot;
            // The next float up: a hit at exactly `h.t` passes a strict test.
            self.limit = if h.t.is_finite() && h.t >= 0.0 {
                f32::from_bits(h.t.to_bits() + 1)
            } else {
                h.t
            };
        }
    }
}

/// The state of a 3D-DDA walk (Amanatides & Woo): the current cell, and per
/// axis the ray distance at which the next cell boundary is crossed.
struct Walk {
    cell: [i32; 3],
    step: [i32; 3],
    next: [f32; 3],
    inv_dir: [f32; 3],
    /// Where the ray leaves the grid or reaches `t_max`.
    t_end: f32,
}

impl Walk {
    /// The walk from where the ray enters the grid, if it meets it within
    /// `[0, t_max]`.
    #[inline(always)]
    fn start(grid: &UniformGrid, ray: &Ray, t_max: f32) -> Option<Walk> {
        if grid.refs.is_empty() || !ray.origin.is_finite() || !ray.dir.is_finite() {
            return None;
        }
        let (lo, hi) = (grid.bounds.min, grid.bounds.max);
        let (mut t0, mut t1) = (0.0f32, t_max);
        let mut inv_dir = [0.0f32; 3];
        for a in 0..3 {
            let (o, d) = (ray.origin[a], ray.dir[a]);
            if d == 0.0 {
                // Parallel to this slab: inside it everywhere or nowhere.
                if o < lo[a] || o > hi[a] {
                    return None;
                }
                continue;
            }
            inv_dir[a] = 1.0 / d;
            let (ta, tb) = ((lo[a] - o) * inv_dir[a], (hi[a] - o) * inv_dir[a]);
            t0 = t0.max(ta.min(tb));
            t1 = t1.min(ta.max(tb));
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return None;
        }
        let entry = ray.at(t0);
        let mut walk = Walk {
            cell: [0; 3],
            step: [0; 3],
            next: [f32::INFINITY; 3],
            inv_dir,
            t_end: t1,
        };
        for a in 0..3 {
            let c = ((entry[a] - lo[a]) * grid.inv_cell_size[a]).floor() as i64;
            walk.cell[a] = c.clamp(0, grid.resolution[a] as i64 - 1) as i32;
            let d = ray.dir[a];
            walk.step[a] = if d > 0.0 {
                1
            } else if d < 0.0 {
                -1
            } else {
                0
            };
            walk.next[a] = walk.boundary(grid, ray, a);
        }
        Some(walk)
    }

    /// Distance to the boundary the ray crosses next along axis `a`,
    /// computed from the origin (not accumulated) so no error builds up.
    #[inline(always)]
    fn boundary(&self, grid: &UniformGrid, ray: &Ray, a: usize) -> f32 {
        if self.step[a] == 0 {
            return f32::INFINITY;
        }
        let side = self.cell[a] + (self.step[a] > 0) as i32;
        let plane = grid.bounds.min[a] + side as f32 * grid.cell_size[a];
        (plane - ray.origin[a]) * self.inv_dir[a]
    }

    #[inline(always)]
    fn cell_index(&self, grid: &UniformGrid) -> usize {
        grid.cell_index(
            self.cell[0] as u32,
            self.cell[1] as u32,
            self.cell[2] as u32,
        )
    }

    /// Where the ray leaves the current cell.
    #[inline(always)]
    fn exit(&self) -> f32 {
        self.next[0].min(self.next[1]).min(self.next[2])
    }

    /// Steps into the next cell; false when the ray ends in this one or
    /// leaves the grid. Each step moves one axis one cell in the direction
    /// of the ray, so a walk takes at most the sum of the resolutions.
    #[inline(always)]
    fn advance(&mut self, grid: &UniformGrid, ray: &Ray) -> bool {
        let a = if self.next[0] <= self.next[1] && self.next[0] <= self.next[2] {
            0
        } else if self.next[1] <= self.next[2] {
            1
        } else {
            2
        };
        // A NaN distance ends the walk too.
        let ends_here = self.next[a].is_nan() || self.next[a] >= self.t_end;
        if ends_here || self.step[a] == 0 {
            return false;
        }
        self.cell[a] += self.step[a];
        if self.cell[a] < 0 || self.cell[a] >= grid.resolution[a] as i32 {
            return false;
        }
        self.next[a] = self.boundary(grid, ray, a);
        true
    }
}

impl Accelerator for UniformGrid {
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        s.ensure_mailbox(geom.slot_end());
        s.next_ray_id();
        self.walk_nearest(geom, ray, t_max, s)
    }

    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        s.ensure_mailbox(geom.slot_end());
        s.next_ray_id();
        self.blocker_continued(geom, ray, t_max, s)
    }

    fn blocker_continued(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        s: &mut Scratch,
    ) -> Option<Blocker> {
        s.ensure_mailbox(geom.slot_end());
        for &prim in &self.outside {
            if geom.intersect(prim, ray, t_max, s).is_some() {
                return Some(Blocker { prim, cell: None });
            }
        }
        let mut walk = Walk::start(self, ray, t_max)?;
        loop {
            s.counters.cells_visited += 1;
            let cell = walk.cell_index(self);
            for &prim in self.cell_refs(cell) {
                if !s.first_test(geom.slot(prim)) {
                    s.counters.mailbox_skips += 1;
                    continue;
                }
                if geom.intersect(prim, ray, t_max, s).is_some() {
                    return Some(Blocker {
                        prim,
                        cell: Some(cell as u32),
                    });
                }
            }
            if !walk.advance(self, ray) {
                return None;
            }
        }
    }

    fn cell_blocker(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        cell: u32,
        opaque: &dyn Fn(PrimId) -> bool,
        s: &mut Scratch,
    ) -> Option<PrimId> {
        s.ensure_mailbox(geom.slot_end());
        for &prim in self.cell_refs(cell as usize) {
            // Transparent objects are left to the traversal, untested and
            // unmarked (the source text: the voxel test "ignores transparent
            // objects altogether").
            if !opaque(prim) {
                continue;
            }
            if !s.first_test(geom.slot(prim)) {
                s.counters.mailbox_skips += 1;
                continue;
            }
            if geom.intersect(prim, ray, t_max, s).is_some() {
                return Some(prim);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::grid::tests::{
        assert_agrees_with_list, clutter, rays, scene_of, triangle, with_res,
    };
    use crate::accel::AccelOptions;
    use crate::geometry::{Geometry, PolygonMode};
    use crate::math::Vec3;

    #[test]
    fn nearest_and_blocked_agree_with_the_list_at_any_resolution() {
        let scene = clutter(600, 7);
        let hits = assert_agrees_with_list(&scene, &AccelOptions::default(), "auto");
        assert!(hits > 300, "the rays should hit often: {hits}");
        for r in [[1, 1, 1], [37, 1, 5], [3, 60, 2], [64, 64, 64]] {
            assert_agrees_with_list(&scene, &with_res(r), &format!("{r:?}"));
        }
        for n in [1, 2, 5] {
            assert_agrees_with_list(&clutter(n, 3), &AccelOptions::default(), "few");
        }
    }

    /// One long thin triangle along x through a 16-cell row, for counting.
    fn long_triangle_grid() -> (Geometry, UniformGrid) {
        let scene = scene_of(vec![triangle(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(16.0, 0.0, 1.0),
            Vec3::new(16.0, 1.0, 1.0),
        )]);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        (geom, UniformGrid::build(boxes, &with_res([16, 1, 1])))
    }

    #[test]
    fn an_object_across_many_voxels_is_tested_once_per_ray() {
        let (geom, grid) = long_triangle_grid();
        assert_eq!(grid.references(), 16);
        let mut s = Scratch::new();
        // The triangle lies in the plane z = x / 16 and spans 0 ≤ y ≤ x / 16.
        // Along x inside its box, this ray meets the plane at x = 15.2,
        // where y = 0.99 is off the triangle: it crosses every cell and
        // misses.
        let miss = Ray::new(Vec3::new(-1.0, 0.99, 0.95), Vec3::X);
        assert!(grid.nearest(&geom, &miss, 100.0, &mut s).is_none());
        assert_eq!(s.counters.triangle_tests, 1);
        assert_eq!(s.counters.cells_visited, 16);
        assert_eq!(s.counters.mailbox_skips, 15);
        // A second ray gets a new id: tested once again, not skipped.
        assert!(!grid.blocked(&geom, &miss, 100.0, &mut s));
        assert_eq!(s.counters.triangle_tests, 2);
        assert_eq!(s.counters.mailbox_skips, 30);
    }

    #[test]
    fn a_hit_beyond_the_voxel_where_it_was_tested_is_still_found() {
        let (geom, grid) = long_triangle_grid();
        let mut s = Scratch::new();
        // Along x at z = 0.53, y = 0.1: meets the triangle's plane z = x / 16
        // at x = 8.48, inside it (y ≤ z there), in cell 8. The triangle is
        // tested in cell 0, where the hit lies beyond the voxel; the walk
        // must go on and, the object being mailboxed, keep that hit.
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.53), Vec3::X);
        let hit = grid.nearest(&geom, &ray, f32::INFINITY, &mut s).unwrap();
        assert!((hit.t - 10.48).abs() < 1e-4, "{}", hit.t);
        assert_eq!(s.counters.triangle_tests, 1);
        // Stopped in the voxel of the hit: cells 0..=8.
        assert_eq!(s.counters.cells_visited, 9);
        assert_eq!(s.counters.mailbox_skips, 8);
    }

    #[test]
    fn mailboxes_are_per_scratch() {
        // Two threads' scratches: a ray id in one says nothing of the other.
        let (geom, grid) = long_triangle_grid();
        let (mut a, mut b) = (Scratch::new(), Scratch::new());
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.5), Vec3::X);
        for _ in 0..3 {
            assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut a).is_some());
            assert!(grid.nearest(&geom, &ray, f32::INFINITY, &mut b).is_some());
        }
        assert_eq!(a.counters, b.counters);
    }

    #[test]
    fn blockers_name_their_cell_and_the_cell_test_finds_them() {
        let scene = clutter(400, 11);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        let mut s = Scratch::new();
        let mut found = 0;
        for ray in rays(300, 4) {
            let Some(b) = grid.blocker(&geom, &ray, 30.0, &mut s) else {
                continue;
            };
            found += 1;
            let cell = b.cell.expect("grid blockers have a cell");
            assert!(grid.cell_refs(cell as usize).contains(&b.prim));
            // Same ray again under a fresh id: the cell test finds a blocker.
            s.next_ray_id();
            assert!(grid
                .cell_blocker(&geom, &ray, 30.0, cell, &|_| true, &mut s)
                .is_some());
            // Nothing is accepted: nothing is found, nothing tested.
            s.next_ray_id();
            let tests = s.counters.sphere_tests + s.counters.triangle_tests;
            assert!(grid
                .cell_blocker(&geom, &ray, 30.0, cell, &|_| false, &mut s)
                .is_none());
            assert_eq!(tests, s.counters.sphere_tests + s.counters.triangle_tests);
        }
        assert!(found > 50, "{found}");
        assert!(grid
            .cell_blocker(&geom, &rays(1, 4)[0], 30.0, u32::MAX, &|_| true, &mut s)
            .is_none());
    }

    #[test]
    fn a_continued_ray_skips_what_its_caller_marked() {
        let (geom, grid) = long_triangle_grid();
        let ray = Ray::new(Vec3::new(-2.0, 0.1, 0.5), Vec3::X);
        let mut s = Scratch::new();
        assert!(grid.blocked(&geom, &ray, 100.0, &mut s));
        // The caller tested the triangle itself under this id (and missed,
        // say, for a shorter segment): the traversal does not test it again.
        s.next_ray_id();
        s.mark_tested(0);
        let tests = s.counters.triangle_tests;
        assert!(grid.blocker_continued(&geom, &ray, 100.0, &mut s).is_none());
        assert_eq!(s.counters.triangle_tests, tests);
    }

    #[test]
    fn odd_rays_end_cleanly() {
        let scene = clutter(100, 5);
        let (geom, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let grid = UniformGrid::build(boxes, &AccelOptions::default());
        let mut s = Scratch::new();
        let nan = Ray {
            origin: Vec3::splat(5.0),
            dir: Vec3::new(f32::NAN, 0.0, 1.0),
        };
        assert!(grid.nearest(&geom, &nan, f32::INFINITY, &mut s).is_none());
        // Parallel to an axis outside the box, and pointing away from it.
        let beside = Ray::new(Vec3::new(-1.0, 20.0, 5.0), Vec3::X);
        assert!(grid
            .nearest(&geom, &beside, f32::INFINITY, &mut s)
            .is_none());
        let away = Ray::new(Vec3::new(-10.0, 5.0, 5.0), -Vec3::X);
        assert!(grid.nearest(&geom, &away, f32::INFINITY, &mut s).is_none());
        assert!(grid.nearest(&geom, &away, f32::NAN, &mut s).is_none());
        assert_eq!(s.counters.cells_visited, 0);
    }
}
