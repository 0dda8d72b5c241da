//! The tracer of a scene's shading rules, NFF's or Rayshade's, behind one
//! face for the tile driver.

use super::rayshade_tracer::RayshadeTracer;
use super::shadow_cache::ShadowCacheMode;
use super::trace_state::TraceState;
use super::tracer::Tracer;
use crate::math::{Color, Ray};

pub(crate) enum AnyTracer<'a> {
    Nff(Tracer<'a>),
    Rayshade(RayshadeTracer<'a>),
}

impl AnyTracer<'_> {
    pub fn new_state(&self) -> TraceState {
        match self {
            AnyTracer::Nff(t) => t.new_state(),
            AnyTracer::Rayshade(_) => TraceState::new(ShadowCacheMode::Off, 0, 1),
        }
    }

    #[inline]
    pub fn trace_eye_ray(&self, ray: &Ray, state: &mut TraceState) -> Color {
        match self {
            AnyTracer::Nff(t) => t.trace_eye_ray(ray, state),
            AnyTracer::Rayshade(t) => t.trace_eye_ray(ray, state),
        }
    }
}
