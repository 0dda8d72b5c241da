//! How a pixel's colour is made: each of its samples traced from its
//! image point (through the lens, at its time) and the results weighed by
//! the filter; either all samples of every pixel, or adaptively, one
//! first and all of them only where the image changes (`adaptive.rs`).

use super::adaptive::FirstSamples;
use super::any_tracer::AnyTracer;
use super::camera::EyeRays;
use super::pixel_sampler::PixelSampler;
use super::trace_state::TraceState;
use crate::math::Color;

/// What a tile needs to colour its pixels.
pub(crate) struct PixelJob<'a> {
    pub tracer: &'a AnyTracer<'a>,
    pub eye: &'a EyeRays,
    pub sampler: &'a PixelSampler,
    /// Image size (the edges are always sampled fully).
    pub width: u32,
    pub height: u32,
    /// With adaptive sampling: the first samples, tested against the
    /// contrast.
    pub adaptive: Option<&'a FirstSamples>,
}

impl PixelJob<'_> {
    /// Sample `cell` of pixel `(x, y)`.
    pub fn trace_sample(&self, x: u32, y: u32, cell: u32, state: &mut TraceState) -> Color {
        state.sample = self.sampler.stream(x, y, cell);
        state.scratch.time = state.sample.time as f32;
        let (px, py) = self.sampler.position(x, y, cell);
        let ray = if self.eye.has_lens() {
            let lens = state.sample.in_stratum_signed();
            self.eye.ray_through_lens(px, py, lens)
        } else {
            self.eye.ray(px, py)
        };
        self.tracer.trace_eye_ray(&ray, state)
    }

    /// The first sample of pixel `(x, y)`: in a sub-cell chosen at random.
    pub fn first_sample(&self, x: u32, y: u32, state: &mut TraceState) -> Color {
        self.trace_sample(x, y, self.sampler.first_cell(x, y), state)
    }

    /// The colour of pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32, state: &mut TraceState) -> Color {
        let Some(first) = self.adaptive else {
            return self.all_samples(x, y, None, state);
        };
        let one = first.get(x, y);
        if first.needs_all(x, y, self.width, self.height) {
            self.all_samples(x, y, Some((self.sampler.first_cell(x, y), one)), state)
        } else {
            one
        }
    }

    /// Every sample of the pixel, filter-weighted; `known` is a sample
    /// already traced (its cell and colour), kept instead of traced again.
    fn all_samples(
        &self,
        x: u32,
        y: u32,
        known: Option<(u32, Color)>,
        state: &mut TraceState,
    ) -> Color {
        let mut sum = Color::ZERO;
        for cell in 0..self.sampler.cells() {
            let c = match known {
                Some((k, c)) if k == cell => c,
                _ => self.trace_sample(x, y, cell, state),
            };
            sum += c * self.sampler.weight(cell);
        }
        sum
    }
}
