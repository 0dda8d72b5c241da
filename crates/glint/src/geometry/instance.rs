//! An instance primitive: a compiled object seen through an affine
//! transform (pbrt's `TransformedPrimitive`). Rays are moved into the
//! object's space instead of the object into the world: the direction is
//! renormalised there, so the object's primitives see unit directions, and
//! distances are scaled back on the way out. The object itself is shared
//! (`Arc`): ten thousand instances of it cost ten thousand of these, not
//! ten thousand copies.
//!
//! A moving instance (an animated transform under an open shutter, 12.3,
//! 16) works out its transform at each ray's time instead, and is bounded
//! by its object's boxes over the whole shutter interval.

use std::sync::Arc;

use glam::{Affine3A, DAffine3, Mat3A, Vec3A};

use super::hit::{Hit, PathStep};
use super::object::CompiledObject;
use crate::accel::Scratch;
use crate::math::{Aabb, Ray, Vec3};
use crate::scene::transform::{check as check_transform, Animated, TransformError};
use crate::shapes::SurfaceInteraction;
use crate::texture::TextureList;

#[derive(Clone, Debug)]
pub struct InstancePrim {
    object: Arc<CompiledObject>,
    /// The transform (of a moving instance: at the start of the shutter).
    still: Frames,
    motion: Option<Motion>,
    surface: u32,
    bounds: Aabb,
    /// Applied in the holder's space (13.2).
    textures: Option<Arc<TextureList>>,
}

/// An instance's transform in the forms tracing needs.
#[derive(Clone, Copy, Debug)]
struct Frames {
    /// From the holder's space into the object's, and back.
    to_object: Affine3A,
    to_outer: Affine3A,
    /// Normals out: the inverse transpose of `to_outer`'s linear part.
    normal_to_outer: Mat3A,
    /// From the object's space to the holder's, in double precision (for
    /// textures).
    transform: DAffine3,
}

impl Frames {
    fn of(transform: &DAffine3) -> Frames {
        let to_object = to_f32(&transform.inverse());
        Frames {
            to_object,
            to_outer: to_f32(transform),
            normal_to_outer: Mat3A::from_cols(
                to_object.matrix3.row(0),
                to_object.matrix3.row(1),
                to_object.matrix3.row(2),
            ),
            transform: *transform,
        }
    }
}

/// How a moving instance's transform varies: evaluated at a ray's time
/// within frame `frame`, held to the shutter interval its bounds cover
/// (a ray traced outside it, by a mode without a shutter, sees the
/// instance where the interval ends).
#[derive(Clone, Debug)]
struct Motion {
    animated: Arc<dyn Animated>,
    frame: u32,
    interval: (f64, f64),
}

/// Times at which a moving instance's boxes are taken over its shutter
/// interval, ends included (Rayshade samples the motion likewise).
const MOTION_SAMPLES: u32 = 128;

impl InstancePrim {
    /// `transform` takes the object's space to the holder's; it must be
    /// invertible (the reader checks).
    pub fn new(object: Arc<CompiledObject>, transform: &DAffine3, surface: u32) -> InstancePrim {
        let bounds = crate::scene::transform_box(&object.bounds, transform);
        InstancePrim {
            object,
            still: Frames::of(transform),
            motion: None,
            surface,
            bounds,
            textures: None,
        }
    }

    /// An instance whose transform is `animated` at the time of each ray,
    /// in frame `frame`, for rays of times within `shutter` (start, end).
    /// Its bounds hold the object at every sampled time, grown by a
    /// thousandth of their size for the motion between samples. Fails if
    /// the transform cannot be used at one of those times.
    pub fn moving(
        object: Arc<CompiledObject>,
        animated: Arc<dyn Animated>,
        frame: u32,
        (start, end): (f64, f64),
        surface: u32,
    ) -> Result<InstancePrim, (f64, TransformError)> {
        let mut bounds = Aabb::EMPTY;
        let mut first = None;
        for k in 0..=MOTION_SAMPLES {
            let time = start + (end - start) * k as f64 / MOTION_SAMPLES as f64;
            let m = animated
                .at(time, frame)
                .and_then(|m| check_transform(&m).map(|()| m))
                .map_err(|e| (time, e))?;
            bounds = bounds.union(&crate::scene::transform_box(&object.bounds, &m));
            first.get_or_insert(m);
        }
        if bounds.min.is_finite() && bounds.max.is_finite() {
            let grow = (bounds.max - bounds.min) * 1e-3;
            bounds = Aabb {
                min: bounds.min - grow,
                max: bounds.max + grow,
            };
        }
        Ok(InstancePrim {
            object,
            still: Frames::of(&first.unwrap_or(DAffine3::IDENTITY)),
            motion: Some(Motion {
                animated,
                frame,
                interval: (start, end),
            }),
            surface,
            bounds,
            textures: None,
        })
    }

    /// Runs `f` with the transform at `time` (for a still instance, its
    /// only one); `None` where a moving one's cannot be used.
    #[inline(always)]
    fn at_time<R>(&self, time: f32, f: impl FnOnce(&Frames) -> R) -> Option<R> {
        match &self.motion {
            None => Some(f(&self.still)),
            Some(m) => {
                let time = (time as f64).clamp(m.interval.0, m.interval.1);
                let t = m.animated.at(time, m.frame).ok()?;
                check_transform(&t).ok()?;
                Some(f(&Frames::of(&t)))
            }
        }
    }

    /// From the object's space to the holder's, at `time`.
    pub fn transform_at(&self, time: f32) -> DAffine3 {
        self.at_time(time, |f| f.transform)
            .unwrap_or(self.still.transform)
    }

    /// Whether the transform varies with the ray's time.
    pub fn is_moving(&self) -> bool {
        self.motion.is_some()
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

    /// The ray (of time `time`) in the object's space, with a unit
    /// direction, and the factor that takes distances along the outer ray
    /// to distances along it.
    #[inline]
    pub fn ray_to_object(&self, ray: &Ray, time: f32) -> Option<(Ray, f32)> {
        self.at_time(time, |f| {
            let origin = f.to_object.transform_point3a(Vec3A::from(ray.origin));
            let dir = f.to_object.transform_vector3a(Vec3A::from(ray.dir));
            let scale = dir.length();
            (scale > 0.0 && scale.is_finite()).then(|| {
                (
                    Ray {
                        origin: origin.into(),
                        dir: (dir / scale).into(),
                    },
                    scale,
                )
            })
        })
        .flatten()
    }

    /// The nearest hit in the object, as a hit of the holder's ray.
    // `!(a < b)` on purpose: NaN distances count as misses.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn intersect(&self, index: u32, ray: &Ray, t_max: f32, s: &mut Scratch) -> Option<Hit> {
        s.counters.instance_tests += 1;
        let (inner, scale) = self.ray_to_object(ray, s.time)?;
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

    /// A surface found in the object's space (by a ray of time `time`),
    /// in the holder's.
    pub fn surface_to_outer(&self, s: &SurfaceInteraction, time: f32) -> SurfaceInteraction {
        let out = |f: &Frames| {
            let normal = |n: Vec3| {
                (f.normal_to_outer * Vec3A::from(n))
                    .normalize_or_zero()
                    .into()
            };
            let vector = |v: Vec3| f.to_outer.transform_vector3a(Vec3A::from(v)).into();
            SurfaceInteraction {
                point: f.to_outer.transform_point3a(Vec3A::from(s.point)).into(),
                geometric_normal: normal(s.geometric_normal),
                shading_normal: normal(s.shading_normal),
                uv: s.uv,
                dpdu: vector(s.dpdu),
                dpdv: vector(s.dpdv),
            }
        };
        self.at_time(time, out).unwrap_or_else(|| out(&self.still))
    }
}

fn to_f32(m: &DAffine3) -> Affine3A {
    Affine3A::from_cols_array(&m.to_cols_array().map(|x| x as f32))
}
