//! Acceleration schemes, one file each. Every scheme is built from the boxes
//! of the compiled primitives and answers the tracer's two questions: the
//! nearest hit along a ray, and whether anything blocks a segment (shadow
//! rays stop at the first blocker). The tracer sees only `Accel`, a closed
//! enum over the schemes, so the per-ray dispatch is a predictable `match`.

mod bvh;
pub mod grid;
mod list;
mod options;
mod sah;
mod scratch;
mod simd;
pub mod slabs;

pub use bvh::Bvh;
pub use grid::UniformGrid;
pub use list::ListAccel;
pub use options::AccelOptions;
pub use scratch::Scratch;
pub use slabs::SlabHierarchy;

use std::fmt;
use std::str::FromStr;

use crate::geometry::{Geometry, Hit, PrimBox, PrimId};
use crate::math::{Ray, Vec3};
use crate::shapes::Extent;

/// What stopped a shadow ray: the primitive, and for cell-based schemes the
/// cell where it was found (for the voxel shadow cache).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blocker {
    pub prim: PrimId,
    pub cell: Option<u32>,
}

/// What every efficiency scheme provides.
pub trait Accelerator: Send + Sync {
    /// The nearest hit with `0 < t < t_max`.
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit>;
    /// Some primitive hit with `0 < t < t_max`, if any (not necessarily the
    /// nearest: shadow rays stop at the first found).
    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker>;
    /// Whether anything is hit with `0 < t < t_max`.
    fn blocked(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> bool {
        self.blocker(geom, ray, t_max, s).is_some()
    }
    /// `blocker` for a ray whose id the caller has already taken with
    /// `Scratch::next_ray_id`: primitives it marked as tested
    /// (`Scratch::mark_tested`, `cell_blocker`) are not tested again. The
    /// shadow cache's full traversal, after its own tests of the same ray.
    /// Schemes without mailboxes just answer `blocker`.
    fn blocker_continued(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        s: &mut Scratch,
    ) -> Option<Blocker> {
        self.blocker(geom, ray, t_max, s)
    }
    /// The voxel shadow cache's test: a primitive listed in `cell` (a
    /// `Blocker::cell` of this structure) hit with `0 < t < t_max`, among
    /// those `opaque` accepts, tested as part of the current ray (the
    /// caller took its id) and marked so that `blocker_continued` skips
    /// them. Schemes without cells have none to test.
    fn cell_blocker(
        &self,
        _geom: &Geometry,
        _ray: &Ray,
        _t_max: f32,
        _cell: u32,
        _opaque: &dyn Fn(PrimId) -> bool,
        _s: &mut Scratch,
    ) -> Option<PrimId> {
        None
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AccelKind {
    /// Bounding volume hierarchy: binned SAH, 4 wide.
    #[default]
    Bvh,
    /// Every primitive tested: the ground truth.
    List,
    /// Kay–Kajiya hierarchy of seven-slab volumes, Goldsmith–Salmon built.
    Slabs,
    /// Uniform grid, 3D-DDA, ray-id mailboxes.
    Grid,
}

impl AccelKind {
    pub const ALL: [AccelKind; 4] = [
        AccelKind::Bvh,
        AccelKind::List,
        AccelKind::Slabs,
        AccelKind::Grid,
    ];

    pub fn name(self) -> &'static str {
        match self {
            AccelKind::Bvh => "bvh",
            AccelKind::List => "list",
            AccelKind::Slabs => "slabs",
            AccelKind::Grid => "grid",
        }
    }

    /// The unit normals along which the scheme wants each primitive's own
    /// extent (`Geometry::compile_along`, then `Accel::build_with_extents`);
    /// empty for schemes that work from boxes.
    pub fn extent_normals(self) -> &'static [Vec3] {
        match self {
            AccelKind::Slabs => &slabs::NORMALS,
            _ => &[],
        }
    }
}

impl fmt::Display for AccelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for AccelKind {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<AccelKind> {
        AccelKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                let names: Vec<_> = AccelKind::ALL.iter().map(|k| k.name()).collect();
                crate::Error::Invalid(format!(
                    "unknown accelerator '{s}' (expected one of: {})",
                    names.join(", ")
                ))
            })
    }
}

/// A built acceleration structure of one of the schemes.
#[derive(Clone, Debug)]
pub enum Accel {
    Bvh(Bvh),
    List(ListAccel),
    Slabs(SlabHierarchy),
    Grid(UniformGrid),
}

impl Accel {
    pub fn build(kind: AccelKind, prims: Vec<PrimBox>) -> Accel {
        Accel::build_with(kind, prims, &[], &AccelOptions::default())
    }

    /// As `build`, given each primitive's extents along
    /// `kind.extent_normals()` (from `Geometry::compile_along`); schemes
    /// that want none ignore them, and the slab hierarchy falls back to the
    /// boxes' own extents, looser, when they are missing.
    pub fn build_with_extents(kind: AccelKind, prims: Vec<PrimBox>, extents: &[Extent]) -> Accel {
        Accel::build_with(kind, prims, extents, &AccelOptions::default())
    }

    /// As `build_with_extents`, with the schemes' build options (grid
    /// resolution and density); a scheme ignores the options not its own.
    pub fn build_with(
        kind: AccelKind,
        prims: Vec<PrimBox>,
        extents: &[Extent],
        options: &AccelOptions,
    ) -> Accel {
        match kind {
            AccelKind::Bvh => Accel::Bvh(Bvh::build(prims)),
            AccelKind::List => Accel::List(ListAccel::build(prims)),
            AccelKind::Slabs => Accel::Slabs(SlabHierarchy::build(prims, extents)),
            AccelKind::Grid => Accel::Grid(UniformGrid::build(prims, options)),
        }
    }

    pub fn kind(&self) -> AccelKind {
        match self {
            Accel::Bvh(_) => AccelKind::Bvh,
            Accel::List(_) => AccelKind::List,
            Accel::Slabs(_) => AccelKind::Slabs,
            Accel::Grid(_) => AccelKind::Grid,
        }
    }

    /// The scheme's own statistics section for `StatsReport::sections`:
    /// its name and a JSON object of structure sizes and traversal counts.
    pub fn stats_section(
        &self,
        counters: &crate::stats::Counters,
    ) -> (&'static str, serde_json::Value) {
        match self {
            Accel::Bvh(b) => (
                "bvh",
                serde_json::json!({ "nodes": b.node_count(), "width": 4, "bytes": b.heap_bytes() }),
            ),
            Accel::List(l) => ("list", serde_json::json!({ "bytes": l.heap_bytes() })),
            Accel::Slabs(s) => (
                "slabs",
                serde_json::json!({
                    "nodes": s.node_count(),
                    "volume_tests": counters.volume_tests,
                    "bytes": s.heap_bytes(),
                }),
            ),
            Accel::Grid(g) => (
                "grid",
                serde_json::json!({
                    "resolution": g.resolution(),
                    "cells": g.cells(),
                    "empty_cells": g.empty_cells(),
                    "references": g.references(),
                    "outside_grid": g.outside(),
                    "cells_visited": counters.cells_visited,
                    "mailbox_skips": counters.mailbox_skips,
                    "bytes": g.heap_bytes(),
                }),
            ),
        }
    }

    /// Bytes held by the structure.
    pub fn heap_bytes(&self) -> usize {
        match self {
            Accel::Bvh(b) => b.heap_bytes(),
            Accel::List(l) => l.heap_bytes(),
            Accel::Slabs(s) => s.heap_bytes(),
            Accel::Grid(g) => g.heap_bytes(),
        }
    }

    /// Whether `Blocker::cell` is filled in, so the voxel shadow cache can
    /// work on this structure.
    pub fn has_cells(&self) -> bool {
        matches!(self, Accel::Grid(_))
    }
}

impl Accelerator for Accel {
    #[inline]
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        match self {
            Accel::Bvh(b) => b.nearest(geom, ray, t_max, s),
            Accel::List(l) => l.nearest(geom, ray, t_max, s),
            Accel::Slabs(a) => a.nearest(geom, ray, t_max, s),
            Accel::Grid(g) => g.nearest(geom, ray, t_max, s),
        }
    }

    #[inline]
    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        match self {
            Accel::Bvh(b) => b.blocker(geom, ray, t_max, s),
            Accel::List(l) => l.blocker(geom, ray, t_max, s),
            Accel::Slabs(a) => a.blocker(geom, ray, t_max, s),
            Accel::Grid(g) => g.blocker(geom, ray, t_max, s),
        }
    }

    #[inline]
    fn blocker_continued(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        s: &mut Scratch,
    ) -> Option<Blocker> {
        match self {
            Accel::Grid(g) => g.blocker_continued(geom, ray, t_max, s),
            _ => self.blocker(geom, ray, t_max, s),
        }
    }

    #[inline]
    fn cell_blocker(
        &self,
        geom: &Geometry,
        ray: &Ray,
        t_max: f32,
        cell: u32,
        opaque: &dyn Fn(PrimId) -> bool,
        s: &mut Scratch,
    ) -> Option<PrimId> {
        match self {
            Accel::Grid(g) => g.cell_blocker(geom, ray, t_max, cell, opaque, s),
            _ => None,
        }
    }
}
