//! What one render thread owns while it traces: the accelerator's scratch
//! (statistics counters, ray-id mailboxes), the shadow caches and the
//! sample being traced. The tile
//! driver makes one per worker and hands it to every eye ray, so nothing
//! the tracer mutates is shared between threads.

use super::sample_stream::SampleStream;
use super::shadow_cache::{ShadowCache, ShadowCacheMode};
use crate::accel::Scratch;

#[derive(Clone, Debug)]
pub struct TraceState {
    pub scratch: Scratch,
    pub shadow_cache: ShadowCache,
    /// The eye sample being traced: its strata, random numbers and time,
    /// shared by every ray of its tree.
    pub sample: SampleStream,
}

impl TraceState {
    pub fn new(shadow_cache: ShadowCacheMode, lights: usize, max_depth: u32) -> TraceState {
        TraceState {
            scratch: Scratch::new(),
            shadow_cache: ShadowCache::new(shadow_cache, lights, max_depth),
            sample: SampleStream::single(0, (0, 0)),
        }
    }

    /// Called before the first pixel of each scanline: the shadow caches
    /// are forgotten there, as the source text prescribes.
    pub fn start_scanline(&mut self) {
        self.shadow_cache.start_scanline();
    }
}
