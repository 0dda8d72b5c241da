//! What a ray query returns. A `Hit` is small and cheap to keep while the
//! accelerator looks for a nearer one: the distance, the primitive (in the
//! geometry of the innermost object reached), what the primitive needs to
//! describe its surface, and the path of instances and CSG operands that
//! led there, innermost first. Only the hit that is shaded is turned into a
//! `SurfacePoint`, by `Geometry::surface`, which walks the path.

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

/// Instances and CSG operands from the hit primitive outwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HitPath {
    len: u8,
    steps: [PathStep; MAX_NESTING],
}

impl Default for HitPath {
    fn default() -> HitPath {
        HitPath {
            len: 0,
            steps: [PathStep(0); MAX_NESTING],
        }
    }
}

impl HitPath {
    pub fn len(&self) -> usize {
        self.len as usize
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds the next level out; false when the path is full (the compiler
    /// refuses scenes that nest deeper, so this does not happen).
    pub fn push_outer(&mut self, step: PathStep) -> bool {
        match self.steps.get_mut(self.len as usize) {
            Some(s) => {
                *s = step;
                self.len += 1;
                true
            }
            None => false,
        }
    }

    /// The steps from the outermost to the innermost.
    pub fn outer_to_inner(&self) -> impl Iterator<Item = PathStep> + '_ {
        self.steps[..self.len as usize].iter().rev().copied()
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
    pub path: HitPath,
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
            path: HitPath::default(),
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
}
