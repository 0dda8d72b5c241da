//! What a ray query returns. A `Hit` is small and cheap to keep while the
//! accelerator looks for a nearer one: the distance, the primitive (in the
//! geometry of the innermost object reached), what the primitive needs to
//! describe its surface, and a reference to the path of instances and CSG
//! operands that led there, kept in the query's `PathArena`. Only the hit
//! that is shaded is turned into a `SurfacePoint`, by `Geometry::surface`,
//! which walks the path.

use crate::math::Vec3;
use crate::scene::SurfaceId;
use glam::Vec2;

use super::prim_id::PrimId;

/// The deepest nesting of instances and CSG operations a hit can record
/// (Rayshade allows 32 nodes from the World to a primitive, aggregates
/// included; glint flattens aggregates, so this counts transforms and CSG
/// only).
pub const MAX_NESTING: usize = 12;

/// One level of a hit's path: an instance or a CSG operand of the geometry
/// one level out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PathStep(u32);

impl PathStep {
    const CSG: u32 = 1 << 31;
    const OPERAND_B: u32 = 1 << 30;
    const INDEX: u32 = (1 << 30) - 1;

    pub fn instance(index: u32) -> PathStep {
        PathStep(index & Self::INDEX)
    }

    pub fn operand(csg: u32, b: bool) -> PathStep {
        let b = if b { Self::OPERAND_B } else { 0 };
        PathStep(Self::CSG | b | (csg & Self::INDEX))
    }

    pub fn index(self) -> usize {
        (self.0 & Self::INDEX) as usize
    }

    /// `Some(is_operand_b)` for a CSG operand, `None` for an instance.
    pub fn csg_operand(self) -> Option<bool> {
        (self.0 & Self::CSG != 0).then_some(self.0 & Self::OPERAND_B != 0)
    }
}

/// Where a hit's path is kept: a `PathArena` record, or none (a hit on a
/// primitive of the queried geometry itself, every NFF hit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PathRef(u32);

impl PathRef {
    pub const EMPTY: PathRef = PathRef(u32::MAX);

    pub fn is_empty(self) -> bool {
        self == PathRef::EMPTY
    }
}

/// The paths of the hits of one top-level query, shared by the queries
/// nested in it. A record is one step and the rest of the path inside it,
/// so adding a level out is one push and nothing is ever copied or
/// overwritten: a hit that a traversal drops (a farther candidate, a CSG
/// crossing that is not a boundary) leaves a record nobody refers to,
/// which costs a few bytes until the next top-level query clears the
/// arena. This keeps `Hit` small, which the traversal loops copy for every
/// candidate, and keeps NFF hits, which have no path, free of it.
#[derive(Clone, Debug, Default)]
pub struct PathArena {
    records: Vec<(PathStep, PathRef)>,
}

impl PathArena {
    /// Forgets every path: done by each top-level query.
    #[inline]
    pub fn clear(&mut self) {
        self.records.clear();
    }

    /// The path of `inner` with `step` added one level out.
    pub fn push_outer(&mut self, step: PathStep, inner: PathRef) -> PathRef {
        let index = self.records.len() as u32;
        if index == u32::MAX {
            // Never reached by a real query (4 billion candidate hits).
            return PathRef::EMPTY;
        }
        self.records.push((step, inner));
        PathRef(index)
    }

    /// The steps of a path from the outermost to the innermost; at most
    /// `MAX_NESTING` (the compiler refuses deeper scenes), none for a
    /// reference the arena does not hold.
    pub fn outer_to_inner(&self, path: PathRef) -> impl Iterator<Item = PathStep> + '_ {
        let mut at = path;
        std::iter::from_fn(move || {
            let &(step, inner) = self.records.get(at.0 as usize)?;
            at = inner;
            Some(step)
        })
        .take(MAX_NESTING)
    }
}

/// A path taken out of its arena: the steps from the outermost in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HitPath {
    len: u8,
    steps: [PathStep; MAX_NESTING],
}

impl HitPath {
    pub const EMPTY: HitPath = HitPath {
        len: 0,
        steps: [PathStep(0); MAX_NESTING],
    };

    pub fn of(path: PathRef, paths: &PathArena) -> HitPath {
        let mut out = HitPath::EMPTY;
        for step in paths.outer_to_inner(path) {
            out.steps[out.len as usize] = step;
            out.len += 1;
        }
        out
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn outer_to_inner(&self) -> impl Iterator<Item = PathStep> + '_ {
        self.steps[..self.len as usize].iter().copied()
    }
}

/// The nearest intersection found so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray given to the query.
    pub t: f32,
    pub prim: PrimId,
    /// Barycentric coordinates of the second and third vertex (triangles),
    /// or the primitive's own `PrimHit::u`, `v`.
    pub beta: f32,
    pub gamma: f32,
    /// Which face was hit: a polyhedron's plane index, a box's face; 0 for
    /// the others.
    pub face: u32,
    /// Set by CSG: whether the ray enters the combined solid here, which
    /// overrides the normal-based decision (Rayshade 11.4).
    pub csg_entering: Option<bool>,
    /// The instances and CSG operands that led to the primitive, in the
    /// query's `Scratch::paths`.
    pub path: PathRef,
}

impl Hit {
    pub fn new(t: f32, prim: PrimId, beta: f32, gamma: f32, face: u32) -> Hit {
        Hit {
            t,
            prim,
            beta,
            gamma,
            face,
            csg_entering: None,
            path: PathRef::EMPTY,
        }
    }
}

/// What a top-level query returns: the hit with its path taken out of the
/// query's arena, so that it stays valid whatever is traced next (the
/// shading of a hit casts more rays).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneHit {
    pub hit: Hit,
    pub path: HitPath,
    /// The time of the ray that found it (where moving instances were).
    pub time: f32,
}

impl SceneHit {
    pub fn new(hit: Hit, paths: &PathArena, time: f32) -> SceneHit {
        let path = if hit.path.is_empty() {
            HitPath::EMPTY
        } else {
            HitPath::of(hit.path, paths)
        };
        SceneHit { hit, path, time }
    }

    /// A hit on a primitive of the queried geometry itself.
    pub fn flat(hit: Hit) -> SceneHit {
        SceneHit {
            hit: Hit {
                path: PathRef::EMPTY,
                ..hit
            },
            path: HitPath::EMPTY,
            time: 0.0,
        }
    }
}

/// What shading needs to know about a hit, in world space.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    pub point: Vec3,
    /// Front-side (outward) normal of the surface itself.
    pub geometric_normal: Vec3,
    /// Normal for lighting: the interpolated one on patches, else geometric.
    pub shading_normal: Vec3,
    /// The surface bound to the hit: the nearest one on its path from the
    /// primitive outwards (Rayshade 8.6); `None` when no node carries one.
    pub surface: Option<SurfaceId>,
    /// Kept for NFF callers: `surface`, or 0.
    pub material: u32,
    /// The primitive's own uv and its directions (world space).
    pub uv: Vec2,
    pub dpdu: Vec3,
    pub dpdv: Vec3,
    /// The hit point in the primitive's own space (for solid textures).
    pub object_point: Vec3,
    /// From CSG, when it decided whether the ray enters.
    pub csg_entering: Option<bool>,
    /// Whether the primitive's own shading normal differs from its
    /// geometric one (Phong triangles), decided in the primitive's space
    /// before any transform or texture, as Rayshade decides it.
    pub smooth: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::PrimKind;

    #[test]
    fn a_hit_stays_small_whatever_the_nesting() {
        // The traversal loops copy one per candidate: the path lives in the
        // arena, not here.
        assert!(std::mem::size_of::<Hit>() <= 28);
        assert!(std::mem::size_of::<Option<Hit>>() <= 32);
    }

    #[test]
    fn a_dropped_candidate_leaves_the_kept_path_alone() {
        let mut paths = PathArena::default();
        // Kept: instance 3 around instance 1 around the primitive.
        let inner = paths.push_outer(PathStep::instance(1), PathRef::EMPTY);
        let kept = paths.push_outer(PathStep::instance(3), inner);
        // A farther candidate through CSG 7 is found and dropped later.
        let dropped = paths.push_outer(PathStep::operand(7, true), PathRef::EMPTY);
        let _ = paths.push_outer(PathStep::instance(9), dropped);
        let steps: Vec<_> = paths.outer_to_inner(kept).collect();
        assert_eq!(steps, [PathStep::instance(3), PathStep::instance(1)]);
        let hit = Hit {
            path: kept,
            ..Hit::new(1.0, PrimId::new(PrimKind::Sphere, 0), 0.0, 0.0, 0)
        };
        let scene_hit = SceneHit::new(hit, &paths, 0.0);
        paths.clear();
        // Taken out of the arena: still whole after it is cleared.
        let steps: Vec<_> = scene_hit.path.outer_to_inner().collect();
        assert_eq!(steps, [PathStep::instance(3), PathStep::instance(1)]);
        assert_eq!(paths.outer_to_inner(kept).count(), 0);
        assert_eq!(PathStep::operand(7, true).csg_operand(), Some(true));
    }
}
