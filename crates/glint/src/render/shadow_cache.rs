//! Shadow caches (`--shadow-cache off|object|voxel`), after the source
//! text: Haines's "last object" cache, where each light remembers the object
//! that last blocked a shadow ray to it and tests that object first, and
//! Pearce's "last voxel" extension ("A Suggestion for Speeding Up Shadow
//! Testing Using Voxels"), which, when the last object misses, tests the
//! other objects of the voxel where it was found before a full traversal.
//!
//! The rules are Pearce's:
//! - a transparent blocker (T > 0) is never cached, "since multiple objects
//!   may be involved in the shadowing process", and the voxel test ignores
//!   transparent objects altogether;
//! - an entry is cleared when a shadow ray to its light finds nothing;
//! - every entry is cleared at the start of each scanline (a row of a tile:
//!   neighbouring pixels are where the cache pays).
//!
//! One ray id covers the whole query: the last object and the voxel's
//! objects are marked in the ray-id mailbox as they are tested, so that the
//! full traversal that may follow skips them ("that voxel will be skipped
//! relatively quickly"). The cache only changes the order in which objects
//! are tested, never whether a shadow ray is blocked.
//!
//! Pearce keeps entries only for shadow rays of primary hits and notes that
//! "what we really should have is a tree indicating what was hit at each
//! level of recursion". We keep that tree: an entry per light and per
//! position in the ray tree (eye ray, its reflection, the refraction of that
//! reflection, ...), down to `MAX_CACHED_DEPTH`; deeper shadow rays go
//! uncached. Caches are per render thread (`TraceState`), never shared.

use std::fmt;
use std::str::FromStr;

use crate::accel::{Accel, Accelerator, Scratch};
use crate::geometry::{CompiledObject, Geometry, PrimId, NO_SURFACE};
use crate::math::Ray;
use crate::scene::{Scene, ShadingRules};
use crate::stats::Counters;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShadowCacheMode {
    /// Every shadow ray is a full traversal.
    #[default]
    Off,
    /// The light's last blocker first (any accelerator).
    Object,
    /// Then the other objects of its voxel (grid only).
    Voxel,
}

impl ShadowCacheMode {
    pub const ALL: [ShadowCacheMode; 3] = [
        ShadowCacheMode::Off,
        ShadowCacheMode::Object,
        ShadowCacheMode::Voxel,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ShadowCacheMode::Off => "off",
            ShadowCacheMode::Object => "object",
            ShadowCacheMode::Voxel => "voxel",
        }
    }

    /// Refuses a mode the accelerator cannot serve: the voxel cache needs
    /// the cells of a grid.
    pub fn check(self, accel: &Accel) -> crate::Result<()> {
        if self == ShadowCacheMode::Voxel && !accel.has_cells() {
            return Err(crate::Error::Invalid(format!(
                "the voxel shadow cache needs --accel grid (not {}); use --shadow-cache object",
                accel.kind()
            )));
        }
        Ok(())
    }
}

impl fmt::Display for ShadowCacheMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ShadowCacheMode {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<ShadowCacheMode> {
        ShadowCacheMode::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                crate::Error::Invalid(format!(
                    "unknown shadow cache '{s}' (expected off, object or voxel)"
                ))
            })
    }
}

/// Shadow rays below this ray-tree depth (eye rays have depth 1) have cache
/// entries: 2^6 − 1 = 63 positions per light at most.
pub const MAX_CACHED_DEPTH: u32 = 6;

/// A position in the ray tree, numbered as a binary heap: the eye ray is 0,
/// the reflection of node n is 2n + 1, its refraction 2n + 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RayTreeNode(u32);

impl RayTreeNode {
    pub const EYE: RayTreeNode = RayTreeNode(0);

    pub fn reflected(self) -> RayTreeNode {
        RayTreeNode(self.0.saturating_mul(2).saturating_add(1))
    }

    pub fn refracted(self) -> RayTreeNode {
        RayTreeNode(self.0.saturating_mul(2).saturating_add(2))
    }
}

/// What a shadow ray can be blocked by, shared by all render threads: the
/// top-level object (its primitives are what the cache remembers).
pub struct Occluders<'a> {
    pub accel: &'a Accel,
    pub geometry: &'a Geometry,
    /// Primitives outside the structure (planes), tested first.
    unbounded: &'a [PrimId],
    /// Per surface: whether it transmits (T > 0).
    transparent: Vec<bool>,
}

impl<'a> Occluders<'a> {
    pub fn new(scene: &Scene, object: &'a CompiledObject) -> Occluders<'a> {
        let transparent = match scene.rules {
            ShadingRules::Nff => scene.materials.iter().map(|m| m.is_transmitter()).collect(),
            ShadingRules::Rayshade => scene.surfaces.iter().map(|s| s.is_transparent()).collect(),
        };
        Occluders {
            accel: &object.accel,
            geometry: &object.geometry,
            unbounded: &object.unbounded,
            transparent,
        }
    }

    /// Whether a blocker may let light through, so that it is not cached.
    /// Instances and CSG operations have no surface of their own to judge
    /// by (their parts may be glass): never cached either.
    #[inline]
    fn is_transparent(&self, prim: PrimId) -> bool {
        let m = self.geometry.material(prim);
        if m == NO_SURFACE {
            return true;
        }
        self.transparent.get(m as usize).copied().unwrap_or(false)
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// The last opaque blocker of this light.
    object: Option<PrimId>,
    /// The grid cell where it was found (voxel mode).
    cell: Option<u32>,
    /// The scanline the entry was written in; entries of earlier scanlines
    /// are empty, so clearing them all is one increment.
    scanline: u32,
}

/// One thread's caches: an entry per light and ray-tree position.
#[derive(Clone, Debug)]
pub struct ShadowCache {
    mode: ShadowCacheMode,
    /// Ray-tree positions with entries, per light.
    nodes: usize,
    entries: Vec<Entry>,
    scanline: u32,
}

impl ShadowCache {
    /// Caches for `lights` lights and rays down to `max_depth`.
    pub fn new(mode: ShadowCacheMode, lights: usize, max_depth: u32) -> ShadowCache {
        let depth = max_depth.clamp(1, MAX_CACHED_DEPTH);
        let nodes = (1usize << depth) - 1;
        let entries = match mode {
            ShadowCacheMode::Off => Vec::new(),
            _ => vec![Entry::default(); lights * nodes],
        };
        ShadowCache {
            mode,
            nodes,
            entries,
            scanline: 1,
        }
    }

    pub fn mode(&self) -> ShadowCacheMode {
        self.mode
    }

    /// Forgets every entry (the source text: at the end of each scanline).
    pub fn start_scanline(&mut self) {
        self.scanline = self.scanline.wrapping_add(1);
        if self.scanline == 0 {
            // After 2^32 scanlines: really clear, so no stale entry revives.
            self.entries.fill(Entry::default());
            self.scanline = 1;
        }
    }

    fn slot(&self, light: usize, node: RayTreeNode) -> Option<usize> {
        let node = node.0 as usize;
        (node < self.nodes)
            .then(|| light * self.nodes + node)
            .filter(|&i| i < self.entries.len())
    }

    /// Whether anything blocks `ray` with `0 < t < t_max`: a shadow ray to
    /// light `light` from a hit of the ray at `node` of the ray tree.
    pub fn blocked(
        &mut self,
        light: usize,
        node: RayTreeNode,
        ray: &Ray,
        t_max: f32,
        occ: &Occluders,
        s: &mut Scratch,
    ) -> bool {
        let (accel, geom) = (occ.accel, occ.geometry);
        // A query of its own: the paths of earlier ones are done with.
        s.paths.clear();
        if !occ.unbounded.is_empty()
            && occ
                .unbounded
                .iter()
                .any(|&id| geom.intersect(id, ray, t_max, s).is_some())
        {
            return true;
        }
        let Some(slot) = self.slot(light, node) else {
            return accel.blocked(geom, ray, t_max, s);
        };
        let cleared = Entry {
            object: None,
            cell: None,
            scanline: self.scanline,
        };
        let mut entry = self.entries[slot];
        if entry.scanline != self.scanline {
            entry = cleared;
        }
        // One id for every test of this shadow ray (see the header).
        s.next_ray_id();
        if let Some(object) = entry.object {
            s.counters.object_tests += 1;
            s.mark_tested(geom.slot(object));
            if geom.intersect(object, ray, t_max, s).is_some() {
                s.counters.object_hits += 1;
                return true;
            }
            if let (ShadowCacheMode::Voxel, Some(cell)) = (self.mode, entry.cell) {
                s.counters.voxel_tests += 1;
                let opaque = |p: PrimId| !occ.is_transparent(p);
                if let Some(found) = accel.cell_blocker(geom, ray, t_max, cell, &opaque, s) {
                    s.counters.voxel_hits += 1;
                    // Still the same voxel: only the object changes.
                    self.entries[slot] = Entry {
                        object: Some(found),
                        ..entry
                    };
                    return true;
                }
            }
        }
        let found = accel.blocker_continued(geom, ray, t_max, s);
        self.entries[slot] = match found {
            Some(b) if !occ.is_transparent(b.prim) => Entry {
                object: Some(b.prim),
                cell: b.cell.filter(|_| self.mode == ShadowCacheMode::Voxel),
                scanline: self.scanline,
            },
            // Nothing in the way, or a transparent blocker: forget.
            _ => cleared,
        };
        found.is_some()
    }
}

/// The `"shadow_cache"` section of the statistics, when a cache is on.
pub fn stats_section(
    mode: ShadowCacheMode,
    c: &Counters,
) -> Option<(&'static str, serde_json::Value)> {
    (mode != ShadowCacheMode::Off).then(|| {
        (
            "shadow_cache",
            serde_json::json!({
                "mode": mode.name(),
                "object_tests": c.object_tests,
                "object_hits": c.object_hits,
                "voxel_tests": c.voxel_tests,
                "voxel_hits": c.voxel_hits,
            }),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::{AccelKind, AccelOptions};
    use crate::geometry::PolygonMode;
    use crate::math::Vec3;
    use crate::scene::{Material, Node};
    use crate::shapes::{Shape, Sphere};

    #[test]
    fn each_light_and_ray_tree_node_has_a_slot_of_its_own() {
        // Depth 2: the eye ray and its reflection and refraction, per light.
        let cache = ShadowCache::new(ShadowCacheMode::Object, 2, 2);
        let eye = RayTreeNode::EYE;
        let nodes = [eye, eye.reflected(), eye.refracted()];
        let mut slots: Vec<usize> = (0..2)
            .flat_map(|light| nodes.map(|n| cache.slot(light, n).unwrap()))
            .collect();
        slots.sort_unstable();
        assert_eq!(slots, [0, 1, 2, 3, 4, 5]);
        // One level deeper goes uncached, for every light: it must not
        // take the next light's eye-ray slot.
        for light in 0..2 {
            assert_eq!(cache.slot(light, eye.reflected().reflected()), None);
            assert_eq!(cache.slot(light, eye.refracted().refracted()), None);
        }
        assert_eq!(cache.slot(2, eye), None);
    }

    /// Spheres at the given centres (radius 0.4), the listed ones glass.
    fn scene(centres: &[Vec3], glass: &[usize]) -> Scene {
        Scene {
            materials: vec![
                Material::default(),
                Material {
                    transmittance: 0.5,
                    ..Material::default()
                },
            ],
            world: centres
                .iter()
                .enumerate()
                .map(|(i, &c)| {
                    Node::primitive(
                        Shape::Sphere(Sphere::new(c, 0.4, false)),
                        glass.contains(&i) as u32,
                    )
                })
                .collect(),
            ..Scene::default()
        }
    }

    struct Fixture {
        scene: Scene,
        object: CompiledObject,
    }

    fn fixture(scene: Scene, kind: AccelKind) -> Fixture {
        let (geometry, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let options = AccelOptions {
            // One cell for the whole scene: every sphere is a neighbour.
            grid_resolution: Some([1, 1, 1]),
            ..AccelOptions::default()
        };
        let accel = Accel::build_with(kind, boxes, &[], &options);
        Fixture {
            scene,
            object: CompiledObject {
                geometry,
                accel,
                unbounded: Vec::new(),
                bounds: crate::math::Aabb::EMPTY,
            },
        }
    }

    /// A shadow ray from `from` straight up to a light at height 10.
    fn up_from(from: Vec3) -> (Ray, f32) {
        (Ray::new(from, Vec3::Z), 10.0 - from.z)
    }

    #[test]
    fn modes_parse_by_name_and_voxel_needs_a_grid() {
        for m in ShadowCacheMode::ALL {
            assert_eq!(m.name().parse::<ShadowCacheMode>().unwrap(), m);
            // As reports print it, and as it is read back.
            assert_eq!(m.to_string().parse::<ShadowCacheMode>().unwrap(), m);
        }
        assert!("last".parse::<ShadowCacheMode>().is_err());
        let s = scene(&[Vec3::ZERO], &[]);
        let bvh = fixture(s.clone(), AccelKind::Bvh);
        let grid = fixture(s, AccelKind::Grid);
        assert!(ShadowCacheMode::Voxel.check(&bvh.object.accel).is_err());
        assert!(ShadowCacheMode::Object.check(&bvh.object.accel).is_ok());
        assert!(ShadowCacheMode::Voxel.check(&grid.object.accel).is_ok());
    }

    #[test]
    fn the_last_blocker_is_tested_first_and_forgotten_when_nothing_blocks() {
        let f = fixture(scene(&[Vec3::new(0.0, 0.0, 5.0)], &[]), AccelKind::Bvh);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Object, 1, 5);
        let mut s = Scratch::new();
        let (blocked, t) = up_from(Vec3::ZERO);
        let (clear, t2) = up_from(Vec3::new(3.0, 0.0, 0.0));
        // First ray: full traversal; the sphere is remembered.
        assert!(cache.blocked(0, RayTreeNode::EYE, &blocked, t, &occ, &mut s));
        assert_eq!(s.counters.object_tests, 0);
        // Second: the sphere, first and successfully.
        assert!(cache.blocked(0, RayTreeNode::EYE, &blocked, t, &occ, &mut s));
        assert_eq!((s.counters.object_tests, s.counters.object_hits), (1, 1));
        // A ray that nothing blocks: the sphere misses, the entry goes.
        assert!(!cache.blocked(0, RayTreeNode::EYE, &clear, t2, &occ, &mut s));
        assert_eq!((s.counters.object_tests, s.counters.object_hits), (2, 1));
        assert!(!cache.blocked(0, RayTreeNode::EYE, &clear, t2, &occ, &mut s));
        assert_eq!(s.counters.object_tests, 2);
        // Other lights and ray-tree positions have entries of their own.
        assert!(cache.blocked(0, RayTreeNode::EYE, &blocked, t, &occ, &mut s));
        let reflected = RayTreeNode::EYE.reflected();
        assert!(cache.blocked(0, reflected, &blocked, t, &occ, &mut s));
        assert!(cache.blocked(0, RayTreeNode::EYE, &blocked, t, &occ, &mut s));
        assert_eq!(s.counters.object_tests, 3);
    }

    #[test]
    fn a_new_scanline_forgets_every_entry() {
        let f = fixture(scene(&[Vec3::new(0.0, 0.0, 5.0)], &[]), AccelKind::Bvh);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Object, 2, 5);
        let mut s = Scratch::new();
        let (ray, t) = up_from(Vec3::ZERO);
        for light in 0..2 {
            assert!(cache.blocked(light, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        }
        cache.start_scanline();
        for light in 0..2 {
            assert!(cache.blocked(light, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        }
        assert_eq!(s.counters.object_tests, 0);
        // Wrapping the scanline counter clears for real.
        cache.scanline = u32::MAX;
        assert!(cache.blocked(0, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        cache.start_scanline();
        assert!(cache.blocked(0, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        assert_eq!(s.counters.object_tests, 0);
    }

    #[test]
    fn transparent_blockers_are_never_cached() {
        let f = fixture(scene(&[Vec3::new(0.0, 0.0, 5.0)], &[0]), AccelKind::Grid);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Voxel, 1, 5);
        let mut s = Scratch::new();
        let (ray, t) = up_from(Vec3::ZERO);
        for _ in 0..3 {
            // Still blocked: the cache changes nothing of what is found.
            assert!(cache.blocked(0, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        }
        assert_eq!((s.counters.object_tests, s.counters.voxel_tests), (0, 0));
    }

    #[test]
    fn the_last_voxel_finds_a_neighbour_of_the_last_blocker() {
        // Two opaque spheres side by side under the light, one glass one.
        let centres = [
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::new(1.0, 0.0, 5.0),
            Vec3::new(2.0, 0.0, 5.0),
        ];
        let f = fixture(scene(&centres, &[2]), AccelKind::Grid);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Voxel, 1, 5);
        let mut s = Scratch::new();
        let (under_first, t) = up_from(Vec3::ZERO);
        let (under_second, _) = up_from(Vec3::new(1.0, 0.0, 0.0));
        let (under_glass, _) = up_from(Vec3::new(2.0, 0.0, 0.0));
        assert!(cache.blocked(0, RayTreeNode::EYE, &under_first, t, &occ, &mut s));
        // The first sphere misses; the voxel test finds the second.
        let tests = s.counters.sphere_tests;
        assert!(cache.blocked(0, RayTreeNode::EYE, &under_second, t, &occ, &mut s));
        assert_eq!((s.counters.object_tests, s.counters.object_hits), (1, 0));
        assert_eq!((s.counters.voxel_tests, s.counters.voxel_hits), (1, 1));
        // The first sphere was not tested twice: marked by the cache.
        assert_eq!(s.counters.sphere_tests - tests, 2);
        assert!(s.counters.mailbox_skips >= 1);
        // Now the second is the last object.
        assert!(cache.blocked(0, RayTreeNode::EYE, &under_second, t, &occ, &mut s));
        assert_eq!(s.counters.object_hits, 1);
        // Under the glass sphere: the voxel test ignores it, the traversal
        // finds it, and the entry is cleared.
        assert!(cache.blocked(0, RayTreeNode::EYE, &under_glass, t, &occ, &mut s));
        assert_eq!((s.counters.voxel_tests, s.counters.voxel_hits), (2, 1));
        let before = s.counters.object_tests;
        assert!(cache.blocked(0, RayTreeNode::EYE, &under_glass, t, &occ, &mut s));
        assert_eq!(s.counters.object_tests, before);
    }

    #[test]
    fn cached_objects_beyond_the_light_do_not_block() {
        let centres = [Vec3::new(0.0, 0.0, 5.0), Vec3::new(1.0, 0.0, 2.0)];
        let f = fixture(scene(&centres, &[]), AccelKind::Grid);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Voxel, 1, 5);
        let mut s = Scratch::new();
        let (ray, t) = up_from(Vec3::ZERO);
        assert!(cache.blocked(0, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        // The light now sits below the cached sphere: no shadow.
        assert!(!cache.blocked(0, RayTreeNode::EYE, &ray, 3.0, &occ, &mut s));
        assert!(cache.blocked(0, RayTreeNode::EYE, &ray, t, &occ, &mut s));
        // Beside it, under the other sphere but with the light below that
        // one: the voxel test meets it beyond the light, which is no block.
        let beside = Ray::new(Vec3::new(1.0, 0.0, 0.0), Vec3::Z);
        assert!(!cache.blocked(0, RayTreeNode::EYE, &beside, 1.0, &occ, &mut s));
        // Two voxel tests (this ray's and the second's), neither a block.
        assert_eq!((s.counters.voxel_tests, s.counters.voxel_hits), (2, 0));
    }

    #[test]
    fn every_mode_blocks_exactly_what_the_accelerator_blocks() {
        let mut state = 17u32;
        let mut r = move || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1 << 24) as f32
        };
        let centres: Vec<Vec3> = (0..300)
            .map(|_| Vec3::new(r(), r(), r() * 0.3 + 0.4) * 10.0)
            .collect();
        let glass: Vec<usize> = (0..300).step_by(7).collect();
        let grid = fixture(scene(&centres, &glass), AccelKind::Grid);
        let options = AccelOptions::default();
        let (_, boxes) = Geometry::compile(&grid.scene, PolygonMode::Triangulate);
        let fine = Accel::build_with(AccelKind::Grid, boxes, &[], &options);
        // Lights among the spheres: some blockers of one ray lie beyond the
        // light for the next, and must not count.
        let lights = [Vec3::new(2.0, 3.0, 5.5), Vec3::new(8.0, 6.0, 5.0)];
        for (accel, mode) in [
            (&grid.object.accel, ShadowCacheMode::Object),
            (&grid.object.accel, ShadowCacheMode::Voxel),
            (&fine, ShadowCacheMode::Voxel),
        ] {
            let object = CompiledObject {
                geometry: grid.object.geometry.clone(),
                accel: accel.clone(),
                unbounded: Vec::new(),
                bounds: crate::math::Aabb::EMPTY,
            };
            let occ = Occluders::new(&grid.scene, &object);
            let mut cache = ShadowCache::new(mode, lights.len(), 5);
            let (mut s, mut plain) = (Scratch::new(), Scratch::new());
            let mut blocked = 0;
            for i in 0..2000 {
                if i % 50 == 0 {
                    cache.start_scanline();
                }
                // Points along a row on the floor, as a scanline would see.
                let p = Vec3::new((i % 50) as f32 * 0.2, (i / 50) as f32 * 0.25, 0.0);
                for (l, &light) in lights.iter().enumerate() {
                    let ray = Ray::new(p, light - p);
                    let t = (light - p).length();
                    let want = accel.blocked(&grid.object.geometry, &ray, t, &mut plain);
                    let got = cache.blocked(l, RayTreeNode::EYE, &ray, t, &occ, &mut s);
                    assert_eq!(want, got, "{mode} point {i} light {l}");
                    blocked += want as u32;
                }
            }
            assert!(blocked > 400, "{blocked}");
            assert!(s.counters.object_hits > 0, "{mode}");
            if mode == ShadowCacheMode::Voxel {
                assert!(s.counters.voxel_hits > 0);
            }
        }
    }

    #[test]
    fn deep_rays_go_uncached() {
        let f = fixture(scene(&[Vec3::new(0.0, 0.0, 5.0)], &[]), AccelKind::Bvh);
        let occ = Occluders::new(&f.scene, &f.object);
        let mut cache = ShadowCache::new(ShadowCacheMode::Object, 1, 64);
        let mut node = RayTreeNode::EYE;
        for _ in 1..MAX_CACHED_DEPTH {
            node = node.refracted();
        }
        assert!(cache.slot(0, node).is_some());
        let deep = node.reflected();
        assert!(cache.slot(0, deep).is_none());
        let mut s = Scratch::new();
        let (ray, t) = up_from(Vec3::ZERO);
        for _ in 0..3 {
            assert!(cache.blocked(0, deep, &ray, t, &occ, &mut s));
        }
        assert_eq!(s.counters.object_tests, 0);
        // Numbering saturates instead of overflowing.
        let mut far = RayTreeNode::EYE;
        for _ in 0..70 {
            far = far.refracted();
        }
        assert!(cache.slot(0, far).is_none());
        // An Off cache has no entries at all.
        let off = ShadowCache::new(ShadowCacheMode::Off, 15, 5);
        assert!(off.slot(0, RayTreeNode::EYE).is_none());
    }
}
