//! Acceleration schemes, one file each. Every scheme is built from the boxes
//! of the compiled primitives and answers the tracer's two questions: the
//! nearest hit along a ray, and whether anything blocks a segment (shadow
//! rays stop at the first blocker). The tracer sees only `Accel`, a closed
//! enum over the schemes, so the per-ray dispatch is a predictable `match`.

mod bvh;
mod list;
mod sah;

pub use bvh::Bvh;
pub use list::ListAccel;

use std::fmt;
use std::str::FromStr;

use crate::geometry::{Geometry, Hit, PrimBox};
use crate::math::Ray;
use crate::stats::Counters;

/// What every efficiency scheme provides.
pub trait Accelerator: Send + Sync {
    /// The nearest hit with `0 < t < t_max`.
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> Option<Hit>;
    /// Whether any primitive is hit with `0 < t < t_max`.
    fn blocked(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> bool;
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AccelKind {
    /// Bounding volume hierarchy: binned SAH, 4 wide.
    #[default]
    Bvh,
    /// Every primitive tested: the ground truth.
    List,
}

impl AccelKind {
    pub const ALL: [AccelKind; 2] = [AccelKind::Bvh, AccelKind::List];

    pub fn name(self) -> &'static str {
        match self {
            AccelKind::Bvh => "bvh",
            AccelKind::List => "list",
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
                crate::Error::Invalid(format!("unknown accelerator '{s}' (expected bvh or list)"))
            })
    }
}

/// A built acceleration structure of one of the schemes.
#[derive(Clone, Debug)]
pub enum Accel {
    Bvh(Bvh),
    List(ListAccel),
}

impl Accel {
    pub fn build(kind: AccelKind, prims: Vec<PrimBox>) -> Accel {
        match kind {
            AccelKind::Bvh => Accel::Bvh(Bvh::build(prims)),
            AccelKind::List => Accel::List(ListAccel::build(prims)),
        }
    }

    pub fn kind(&self) -> AccelKind {
        match self {
            Accel::Bvh(_) => AccelKind::Bvh,
            Accel::List(_) => AccelKind::List,
        }
    }

    /// Bytes held by the structure.
    pub fn heap_bytes(&self) -> usize {
        match self {
            Accel::Bvh(b) => b.heap_bytes(),
            Accel::List(l) => l.heap_bytes(),
        }
    }
}

impl Accelerator for Accel {
    #[inline]
    fn nearest(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> Option<Hit> {
        match self {
            Accel::Bvh(b) => b.nearest(geom, ray, t_max, c),
            Accel::List(l) => l.nearest(geom, ray, t_max, c),
        }
    }

    #[inline]
    fn blocked(&self, geom: &Geometry, ray: &Ray, t_max: f32, c: &mut Counters) -> bool {
        match self {
            Accel::Bvh(b) => b.blocked(geom, ray, t_max, c),
            Accel::List(l) => l.blocked(geom, ray, t_max, c),
        }
    }
}
