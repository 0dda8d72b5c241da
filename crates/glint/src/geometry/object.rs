//! A compiled object: the geometry of one definition (or of the world) and
//! its own acceleration structure, plus the primitives no box bounds
//! (planes), which are tested on every ray as Rayshade does. Instances and
//! CSG operations hold objects by `Arc`, so each definition is compiled
//! once however often it is used.

use super::hit::{Hit, SceneHit};
use super::{Geometry, PrimId};
use crate::accel::{Accel, Accelerator, Blocker, Scratch};
use crate::math::{Aabb, Ray};

#[derive(Clone, Debug)]
pub struct CompiledObject {
    pub geometry: Geometry,
    pub accel: Accel,
    /// Primitives with infinite boxes, outside the structure.
    pub unbounded: Vec<PrimId>,
    /// Around the bounded primitives (the unbounded ones make the object
    /// unbounded: `bounds` is then infinite).
    pub bounds: Aabb,
}

impl CompiledObject {
    /// The nearest hit with `0 < t < t_max`: a query of its own.
    #[inline(always)]
    pub fn nearest(&self, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<SceneHit> {
        s.paths.clear();
        let hit = self.nearest_nested(ray, t_max, s)?;
        Some(SceneHit::new(hit, &s.paths, s.time))
    }

    /// `nearest` as part of an enclosing query (an instance's object, a
    /// CSG operand), adding to its paths.
    #[inline(always)]
    pub fn nearest_nested(&self, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        let mut best = self.accel.nearest(&self.geometry, ray, t_max, s);
        if !self.unbounded.is_empty() {
            let mut limit = best.map_or(t_max, |h| h.t);
            for &id in &self.unbounded {
                if let Some(h) = self.geometry.intersect(id, ray, limit, s) {
                    limit = h.t;
                    best = Some(h);
                }
            }
        }
        best
    }

    /// Something hit with `0 < t < t_max`, if any: a query of its own.
    #[inline(always)]
    pub fn blocker(&self, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Blocker> {
        s.paths.clear();
        for &id in &self.unbounded {
            if self.geometry.intersect(id, ray, t_max, s).is_some() {
                return Some(Blocker {
                    prim: id,
                    cell: None,
                });
            }
        }
        self.accel.blocker(&self.geometry, ray, t_max, s)
    }

    /// Bytes held by this object's geometry and structure (not the objects
    /// its instances refer to).
    pub fn heap_bytes(&self) -> usize {
        self.geometry.heap_bytes() + self.accel.heap_bytes()
    }
}
