//! The one interface every primitive implements. A primitive lives in its
//! own space (instances transform rays into it), answers the nearest hit
//! along a ray, and describes the surface at a hit once shading asks for it:
//! the accelerator keeps only the small `PrimHit`, and the full
//! `SurfaceInteraction` is filled in for the one hit that is shaded.
//!
//! Rays given to primitives have unit-length directions, so `t` is a
//! distance in the primitive's own space.

use crate::math::{Aabb, Ray, Vec3};
use glam::Vec2;

/// What an intersection test found: the distance and what the primitive
/// needs to describe the surface there later (barycentrics, a face index,
/// a parameter), in whatever meaning the primitive gives them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PrimHit {
    pub t: f32,
    pub u: f32,
    pub v: f32,
    pub face: u32,
}

impl PrimHit {
    pub fn at(t: f32) -> PrimHit {
        PrimHit {
            t,
            ..PrimHit::default()
        }
    }
}

/// The surface at a hit, in the primitive's own space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceInteraction {
    /// The hit point (projected back onto the surface where that is exact).
    pub point: Vec3,
    /// Unit outward normal of the surface itself (the side the primitive
    /// calls its front).
    pub geometric_normal: Vec3,
    /// Unit normal for lighting: interpolated on smooth triangles, else the
    /// geometric one. Not yet turned toward the ray.
    pub shading_normal: Vec3,
    /// The primitive's own texture coordinates ("inverse mapping",
    /// Rayshade 11.2); (0, 0) for primitives without them.
    pub uv: Vec2,
    /// Directions in which u and v increase (not normalised; zero where
    /// the primitive has no uv).
    pub dpdu: Vec3,
    pub dpdv: Vec3,
}

impl SurfaceInteraction {
    /// Whether its shading normal differs from its geometric one (a Phong
    /// triangle's interpolated normal).
    #[inline]
    pub fn is_smooth(&self) -> bool {
        self.shading_normal != self.geometric_normal
    }

    /// A surface with one normal and no uv.
    pub fn flat(point: Vec3, normal: Vec3) -> SurfaceInteraction {
        SurfaceInteraction {
            point,
            geometric_normal: normal,
            shading_normal: normal,
            uv: Vec2::ZERO,
            dpdu: Vec3::ZERO,
            dpdv: Vec3::ZERO,
        }
    }
}

/// What CSG asks of an operand at a boundary crossing (Rayshade 11.4): is
/// the ray entering the solid there?
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InsideTest {
    /// Decide from the sign of ray direction · geometric normal.
    Normal,
    /// The primitive can say exactly whether a point is inside it
    /// (`Primitive::contains`).
    Point,
}

pub trait Primitive {
    /// The box around the primitive; `Aabb::EMPTY` never, and an infinite
    /// box for unbounded primitives (planes), which accelerators keep apart.
    fn bounds(&self) -> Aabb;

    /// The nearest hit with `0 < t < t_max` along `ray` (unit direction).
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit>;

    /// The surface at `hit`, found along `ray` by `intersect`.
    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction;

    /// `surface` with uv and its directions left zero, for hits shaded
    /// without textures and for CSG's question of which side a ray meets:
    /// the kinds whose uv costs transcendentals skip them.
    fn surface_without_uv(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        self.surface(ray, hit)
    }

    /// Whether the primitive bounds a solid (usable as a CSG operand
    /// without a warning).
    fn is_closed(&self) -> bool {
        false
    }

    /// How CSG decides entering and leaving at this primitive's crossings.
    fn inside_test(&self) -> InsideTest {
        InsideTest::Normal
    }

    /// Whether `p` lies inside the solid (only asked when `inside_test` is
    /// `Point`).
    fn contains(&self, _p: Vec3) -> bool {
        false
    }
}

/// The box of an unbounded primitive.
pub const UNBOUNDED: Aabb = Aabb {
    min: Vec3::splat(f32::NEG_INFINITY),
    max: Vec3::splat(f32::INFINITY),
};

/// Whether a box is that of an unbounded primitive (or too large to bound
/// anything usefully).
pub fn is_unbounded(b: &Aabb) -> bool {
    !(b.min.is_finite() && b.max.is_finite())
}

/// A boxed primitive is the primitive (large ones are boxed so that every
/// `Shape` does not grow to their size).
impl<T: Primitive + ?Sized> Primitive for Box<T> {
    fn bounds(&self) -> Aabb {
        (**self).bounds()
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        (**self).intersect(ray, t_max)
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        (**self).surface(ray, hit)
    }

    fn surface_without_uv(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        (**self).surface_without_uv(ray, hit)
    }

    fn is_closed(&self) -> bool {
        (**self).is_closed()
    }

    fn inside_test(&self) -> InsideTest {
        (**self).inside_test()
    }

    fn contains(&self, p: Vec3) -> bool {
        (**self).contains(p)
    }
}
