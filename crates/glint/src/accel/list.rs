//! No acceleration: every primitive is tested against every ray. Slow, and
//! for that reason the reference that the other schemes are tested against.

use super::{Accelerator, Blocker, Scratch};
use crate::geometry::{Geometry, Hit, PrimBox, PrimId};
use crate::math::Ray;

#[derive(Clone, Debug)]
pub struct ListAccel {
    prims: Vec<PrimId>,
}

impl ListAccel {
    pub fn build(prims: Vec<PrimBox>) -> ListAccel {
        ListAccel {
            prims: prims.into_iter().map(|p| p.id).collect(),
        }
    }

    pub fn heap_bytes(&self) -> usize {
        self.prims.capacity() * std::mem::size_of::<PrimId>()
    }
}

impl Accelerator for ListAccel {
    fn nearest(&self, geom: &Geometry, ray: &Ray, mut t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let mut best = None;
        for &id in &self.prims {
            if let Some(h) = geom.intersect(id, ray, t_max, s) {
                t_max = h.t;
                best = Some(h);
            }
        }
        best
    }

    fn blocker(&self, geom: &Geometry, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        let prim = *self
            .prims
            .iter()
            .find(|&&id| geom.intersect(id, ray, t_max, s).is_some())?;
        Some(Blocker { prim, cell: None })
    }
}
