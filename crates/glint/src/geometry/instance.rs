//! An instance primitive: a compiled object seen through an affine
//! transform (pbrt's `TransformedPrimitive`). Rays are moved into the
//! object's space instead of the object into the world: the direction is
//! renormalised there, so the object's primitives see unit directions, and
//! distances are scaled back on the way out. The object itself is shared
//! (`Arc`): ten thousand instances of it cost ten thousand of these, not
//! ten thousand copies.

use std::sync::Arc;

use glam::{Affine3A, DAffine3, Mat3A, Vec3A};

use super::hit::{Hit, PathStep};
use super::object::CompiledObject;
use crate::accel::Scratch;
use crate::math::{Aabb, Ray, Vec3};
use crate::shapes::SurfaceInteraction;
use crate::texture::TextureList;

#[derive(Clone, Debug)]
pub struct InstancePrim {
    object: Arc<CompiledObject>,
    /// From the holder's space into the object's, and back.
    to_object: Affine3A,
    to_outer: Affine3A,
    /// Normals out: the inverse transpose of `to_outer`'s linear part.
    normal_to_outer: Mat3A,
    surface: u32,
    bounds: Aabb,
    /// Applied in the holder's space (13.2), with the transform in double
    /// precision for them.
    textures: Option<Arc<TextureList>>,
    transform: DAffine3,
}

impl InstancePrim {
    /// `transform` takes the object's space to the holder's; it must be
    /// invertible (the reader checks).
    pub fn new(object: Arc<CompiledObject>, transform: &DAffine3, surface: u32) -> InstancePrim {
        let inverse = transform.inverse();
        let to_outer = to_f32(transform);
        let to_object = to_f32(&inverse);
        let normal_to_outer = Mat3A::from_cols(
            to_object.matrix3.row(0),
            to_object.matrix3.row(1),
            to_object.matrix3.row(2),
        );
        let bounds = crate::scene::transform_box(&object.bounds, transform);
        InstancePrim {
            object,
            to_object,
            to_outer,
            normal_to_outer,
            surface,
            bounds,
            textures: None,
            transform: *transform,
        }
    }

    /// From the object's space to the holder's.
    pub fn transform(&self) -> &DAffine3 {
        &self.transform
    }

    /// The instance with `textures` applied to its hits.
    pub fn with_textures(mut self, textures: Option<TextureList>) -> InstancePrim {
        self.textures = textures.map(Arc::new);
        self
    }

    pub fn textures(&self) -> Option<&TextureList> {
        self.textures.as_deref()
    }

    pub fn object(&self) -> &CompiledObject {
        &self.object
    }

    pub fn surface(&self) -> u32 {
        self.surface
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// The ray in the object's space, with a unit direction, and the factor
    /// that takes distances along the outer ray to distances along it.
    #[inline]
    pub fn ray_to_object(&self, ray: &Ray) -> Option<(Ray, f32)> {
        let origin = self.to_object.transform_point3a(Vec3A::from(ray.origin));
        let dir = self.to_object.transform_vector3a(Vec3A::from(ray.dir));
        let scale = dir.length();
        if !(scale > 0.0 && scale.is_finite()) {
            return None;
        }
        Some((
            Ray {
                origin: origin.into(),
                dir: (dir / scale).into(),
            },
            scale,
        ))
    }

    /// The nearest hit in the object, as a hit of the holder's ray.
    // `!(a < b)` on purpose: NaN distances count as misses.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn intersect(&self, index: u32, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        s.counters.instance_tests += 1;
        let (inner, scale) = self.ray_to_object(ray)?;
        // The object's own traversal takes ray ids of its own: the holder's
        // is restored afterwards, so its mailboxes stay valid.
        let outer_id = s.ray_id;
        let found = self.object.nearest_nested(&inner, t_max * scale, s);
        s.ray_id = outer_id;
        let mut hit = found?;
        hit.t /= scale;
        if !(hit.t < t_max) {
            return None;
        }
        hit.path = s.paths.push_outer(PathStep::instance(index), hit.path);
        s.counters.instance_hits += 1;
        Some(hit)
    }

    /// A surface found in the object's space, in the holder's.
    pub fn surface_to_outer(&self, s: &SurfaceInteraction) -> SurfaceInteraction {
        let normal = |n: Vec3| {
            (self.normal_to_outer * Vec3A::from(n))
                .normalize_or_zero()
                .into()
        };
        let vector = |v: Vec3| self.to_outer.transform_vector3a(Vec3A::from(v)).into();
        SurfaceInteraction {
            point: self.to_outer.transform_point3a(Vec3A::from(s.point)).into(),
            geometric_normal: normal(s.geometric_normal),
            shading_normal: normal(s.shading_normal),
            uv: s.uv,
            dpdu: vector(s.dpdu),
            dpdv: vector(s.dpdv),
        }
    }
}

fn to_f32(m: &DAffine3) -> Affine3A {
    Affine3A::from_cols_array(&m.to_cols_array().map(|x| x as f32))
}
