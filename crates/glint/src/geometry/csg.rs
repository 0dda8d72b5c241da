//! Constructive solid geometry on two compiled objects (Rayshade 11.4).
//! Along the ray each operand is asked for its next boundary crossing, and
//! whether the ray enters or leaves it there; the nearer crossing is a
//! surface of the result exactly when the set operation changes there,
//! given whether the ray is inside the other operand (which its own next
//! crossing tells: leaving means inside). Otherwise that operand is asked
//! again from just past the other's crossing, the first place where the
//! operation could change (Rayshade's skip-ahead). Operands may be anything: a
//! primitive, an aggregate, an instance, another CSG operation, each with
//! its own acceleration structure; only nearest-hit queries are needed.
//!
//! Ties (both operands crossing at exactly the same distance, as coincident
//! faces of untransformed boxes do) are decided as Rayshade decides them:
//! a union shows A's face, an intersection B's, and a difference removes
//! the shared face.

use std::sync::Arc;

use super::hit::{Hit, PathStep};
use super::object::CompiledObject;
use crate::accel::Scratch;
use crate::math::{Aabb, Ray};
use crate::scene::CsgOp;

/// Crossings tried before giving up on a ray (a guard against operands
/// that never let the walk advance).
const MAX_CROSSINGS: usize = 4096;

#[derive(Clone, Debug)]
pub struct CsgPrim {
    op: CsgOp,
    operands: [Arc<CompiledObject>; 2],
    surface: u32,
    bounds: Aabb,
}

/// An operand's next crossing: the hit (distances along the CSG's ray)
/// and whether the ray enters the operand there.
#[derive(Clone, Copy)]
struct Crossing {
    hit: Hit,
    entering: bool,
}

impl CsgPrim {
    pub fn new(op: CsgOp, a: Arc<CompiledObject>, b: Arc<CompiledObject>, surface: u32) -> CsgPrim {
        let (ba, bb) = (a.bounds, b.bounds);
        let bounds = match op {
            CsgOp::Union => ba.union(&bb),
            CsgOp::Intersection => Aabb::new(ba.min.max(bb.min), ba.max.min(bb.max)),
            CsgOp::Difference => ba,
        };
        CsgPrim {
            op,
            operands: [a, b],
            surface,
            bounds,
        }
    }

    pub fn op(&self) -> CsgOp {
        self.op
    }

    pub fn operand(&self, b: bool) -> &CompiledObject {
        &self.operands[b as usize]
    }

    pub fn surface(&self) -> u32 {
        self.surface
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// The nearest surface of the combined solid with `0 < t < t_max`.
    // `!(a < b)` on purpose: NaN distances count as misses.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn intersect(&self, index: u32, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        s.counters.csg_tests += 1;
        // An intersection or difference has no surface where A has none
        // left, an intersection none where B has none left: B is not asked
        // at all when A is missed, as in Rayshade, and the walk stops
        // there instead of going through B's remaining crossings, none of
        // which could be a boundary.
        let a = self.crossing(0, ray, 0.0, s);
        if a.is_none() && self.op != CsgOp::Union {
            return None;
        }
        let mut next = [a, self.crossing(1, ray, 0.0, s)];
        for _ in 0..MAX_CROSSINGS {
            let pick = match (&next[0], &next[1]) {
                (None, None) => return None,
                (Some(_), None) if self.op == CsgOp::Intersection => return None,
                (None, Some(_)) if self.op != CsgOp::Union => return None,
                (Some(_), None) => 0,
                (None, Some(_)) => 1,
                (Some(a), Some(b)) => {
                    if a.hit.t < b.hit.t {
                        0
                    } else if b.hit.t < a.hit.t {
                        1
                    } else {
                        // Coincident crossings: see the file's comment.
                        match self.op {
                            CsgOp::Union => 0,
                            CsgOp::Intersection | CsgOp::Difference => 1,
                        }
                    }
                }
            };
            let here = next[pick]?;
            if !(here.hit.t < t_max) {
                return None;
            }
            let inside_other = next[1 - pick].is_some_and(|o| !o.entering);
            let (boundary, entering) = match (self.op, pick) {
                (CsgOp::Union, _) => (!inside_other, here.entering),
                (CsgOp::Intersection, _) => (inside_other, here.entering),
                (CsgOp::Difference, 0) => (!inside_other, here.entering),
                // B's faces bound A − B from the other side.
                (CsgOp::Difference, _) => (inside_other, !here.entering),
            };
            if boundary {
                let mut hit = here.hit;
                hit.csg_entering = Some(entering);
                hit.path = s
                    .paths
                    .push_outer(PathStep::operand(index, pick == 1), hit.path);
                s.counters.csg_hits += 1;
                return Some(hit);
            }
            // Not a boundary: the set operation cannot change until the
            // other operand's next crossing (for a union, the ray is inside
            // the other operand until it leaves; for an intersection,
            // outside it until it enters; for a difference, likewise for B
            // and A), so this operand's crossings before that one are
            // skipped, as Rayshade skips them. Where there is no other
            // crossing, `here` was a boundary or the walk has ended above.
            let resume = next[1 - pick].map_or(here.hit.t, |o| o.hit.t);
            next[pick] = self.crossing(pick, ray, resume, s);
        }
        None
    }

    /// Operand `k`'s first crossing beyond distance `after` along `ray`
    /// (from the ray's origin when `after` is 0).
    fn crossing(&self, k: usize, ray: &Ray, after: f32, s: &mut Scratch) -> Option<Crossing> {
        s.counters.csg_crossings += 1;
        let object = &self.operands[k];
        let start = if after > 0.0 {
            // Just past the previous crossing, by a margin relative to the
            // size of the coordinates there.
            let p = ray.at(after);
            after + 1e-5 * p.abs().max_element().max(1.0)
        } else {
            0.0
        };
        let query = Ray {
            origin: ray.at(start),
            dir: ray.dir,
        };
        let outer_id = s.ray_id;
        let found = object.nearest_nested(&query, f32::INFINITY, s);
        s.ray_id = outer_id;
        let mut hit = found?;
        let entering = object.geometry.enters(&hit, &query, &s.paths, s.time);
        hit.t += start;
        Some(Crossing { hit, entering })
    }
}
