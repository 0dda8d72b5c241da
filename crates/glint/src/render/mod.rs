//! The renderer: policy on top of a scene, its compiled geometry and an
//! accelerator. `render` cuts the image (or a window of it) into tiles and
//! traces them in parallel on a thread pool of its own; each pixel depends
//! only on its position and the seed, so the image is identical for any
//! number of threads.
//!
//! Two sampling modes: samples within each pixel (stratified, jittered,
//! filter-weighted, all of them or adaptively: `pixels.rs`), and the SPD
//! procedure, which shoots rays through the pixel corners — (w+1)·(h+1)
//! eye rays — and averages each pixel's four.

mod adaptive;
mod any_tracer;
mod atmosphere;
mod camera;
pub mod checkpoint;
mod fnv;
mod hidden_line;
mod image;
mod mode;
mod pixel_sampler;
mod pixels;
mod rayshade_lights;
mod rayshade_sampling;
mod rayshade_tracer;
mod sample_stream;
mod sampling;
pub mod shadow_cache;
pub mod stereo;
mod tiles;
mod trace_state;
mod tracer;
mod window;
pub mod wireframe;

pub use camera::EyeRays;
pub use checkpoint::{Checkpoint, CheckpointSpec};
pub use image::{luminance, quantize, quantize16, unit16, unit8, Channels, Image};
pub use mode::{brightest_light, RenderMode};
pub use pixel_sampler::{PixelFilter, PixelSampler};
pub use rayshade_lights::spot_factor;
pub use rayshade_tracer::RayshadeTracer;
pub use sample_stream::SampleStream;
pub use sampling::{random_pair, strata};
pub use shadow_cache::ShadowCacheMode;
pub use trace_state::TraceState;
pub use tracer::Tracer;
pub use window::Window;

use adaptive::FirstSamples;
use any_tracer::AnyTracer;
use pixels::PixelJob;
use tiles::{average_corners, tiles_of, trace_tiles};

use crate::geometry::CompiledObject;
use crate::math::Color;
use crate::scene::{Scene, ShadingRules};
use crate::stats::Counters;

#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    pub width: u32,
    pub height: u32,
    /// Follow the SPD testing procedure: corner rays averaged.
    pub spd: bool,
    /// Eye rays have depth 1; 1 means eye rays and their shadow rays only.
    pub max_depth: u32,
    /// Samples per pixel (pixel-centre mode).
    pub samples: u32,
    /// Samples jittered within their sub-cells (6.1).
    pub jitter: bool,
    /// The pixel filter the samples spread over and are weighed by (6.2).
    pub filter: PixelFilter,
    /// Adaptive supersampling (6.3): one sample a pixel, all of them
    /// where the first samples differ by more than this in some channel;
    /// `None` samples every pixel fully.
    pub contrast: Option<Color>,
    /// Make opaque surfaces two-sided.
    pub two_sided: bool,
    pub seed: u64,
    /// Worker threads; 0 means one per core.
    pub threads: usize,
    /// Tile edge in pixels.
    pub tile_size: u32,
    /// Shadow cache: off, last object, or last object then its voxel.
    pub shadow_cache: ShadowCacheMode,
    /// Rayshade scenes: a secondary ray is traced only if its contribution
    /// exceeds this in some channel (6.4).
    pub cutoff: Color,
    /// Rayshade scenes: shadows through transparent surfaces (6.9).
    pub transparent_shadows: bool,
    /// Which of the five techniques renders (`mode.rs`).
    pub mode: RenderMode,
    /// Rayshade's own sampler and random numbers, on one thread, for
    /// comparisons with Rayshade (`rayshade_sampling.rs`).
    pub rayshade_sampling: bool,
}

impl RenderSettings {
    /// Defaults for a scene: its own resolution; for NFF depth 5 and one
    /// sample; for Rayshade what the file says, else its defaults (depth 5
    /// counted from 0, so 6 here; 3 × 3 samples, jittered, adaptive with
    /// contrast 0.2 0.15 0.3, a box filter; cutoff 0.002).
    pub fn for_scene(scene: &Scene) -> RenderSettings {
        let o = &scene.options;
        let rayshade = scene.rules == ShadingRules::Rayshade;
        RenderSettings {
            width: scene.camera.width,
            height: scene.camera.height,
            spd: false,
            max_depth: if rayshade {
                o.max_depth.unwrap_or(5).saturating_add(1)
            } else {
                5
            },
            samples: if rayshade {
                o.samples.unwrap_or(3).pow(2)
            } else {
                1
            },
            jitter: o.jitter.unwrap_or(true),
            filter: o.filter.map_or(PixelFilter::BOX, |(kind, width)| {
                PixelFilter::rayshade(kind, width)
            }),
            contrast: rayshade.then(|| o.contrast.unwrap_or(Color::new(0.2, 0.15, 0.3))),
            two_sided: false,
            seed: 0,
            threads: 0,
            tile_size: 16,
            shadow_cache: ShadowCacheMode::Off,
            cutoff: o.cutoff.unwrap_or(Color::splat(0.002)),
            transparent_shadows: o.transparent_shadows(),
            mode: RenderMode::Full,
            rayshade_sampling: false,
        }
    }

    /// The scene's own settings with a front end's overrides (the command
    /// line's flags, Python's keywords): the same rule for both.
    pub fn for_scene_with(scene: &Scene, o: &SettingsOverrides) -> RenderSettings {
        let mut s = RenderSettings::for_scene(scene);
        s.width = o.width.unwrap_or(s.width);
        s.height = o.height.unwrap_or(s.height);
        s.spd = o.spd;
        s.max_depth = o.max_depth.unwrap_or(s.max_depth);
        // The SPD procedure's corner rays are one sample each.
        s.samples = if o.spd {
            1
        } else {
            o.samples.unwrap_or(s.samples)
        };
        s.jitter = o.jitter.unwrap_or(s.jitter);
        s.filter = o.filter.unwrap_or(s.filter);
        s.contrast = o.contrast.unwrap_or(s.contrast);
        s.seed = o.seed;
        s.two_sided = o.two_sided;
        s.threads = o.threads.unwrap_or(0) as usize;
        s.shadow_cache = o.shadow_cache;
        s.mode = o.mode;
        s.rayshade_sampling = o.rayshade_sampling;
        s
    }

    /// The number of threads a render will use.
    pub fn thread_count(&self) -> usize {
        if self.threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            self.threads
        }
    }
}

/// What a front end may set of a render; `None` keeps the scene's own.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SettingsOverrides {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub spd: bool,
    pub max_depth: Option<u32>,
    pub samples: Option<u32>,
    pub jitter: Option<bool>,
    pub filter: Option<PixelFilter>,
    /// `Some(None)` turns adaptive sampling off.
    pub contrast: Option<Option<Color>>,
    pub seed: u64,
    pub two_sided: bool,
    pub threads: Option<u32>,
    pub shadow_cache: ShadowCacheMode,
    pub mode: RenderMode,
    pub rayshade_sampling: bool,
}

/// The largest image rendered in one piece (12 bytes a pixel in memory).
pub const MAX_PIXELS: u64 = 1 << 28;

/// Told about each finished tile (from worker threads).
pub trait Progress: Sync {
    fn start(&self, _tiles: usize) {}
    /// A tile is done; `rays` is the number of rays it traced.
    fn tile_done(&self, _rays: u64) {}
}

/// Reports nothing.
pub struct NoProgress;
impl Progress for NoProgress {}

pub struct RenderOutput {
    /// The window's pixels (the whole image unless a window was asked for).
    pub image: Image,
    pub counters: Counters,
    /// Tiles of the render, and how many of them came from a checkpoint
    /// instead of being traced (0 for the modes that do not tile).
    pub tiles: usize,
    pub tiles_resumed: usize,
}

/// Renders `window` of the scene (default: the region its file asks for,
/// Rayshade's `window` and `crop`, else the whole image). The
/// wireframe mode draws `scene`'s tree, which a `PreparedScene` keeps only
/// when asked to (`PreparedScene::new_keeping_tree`).
pub fn render(
    scene: &Scene,
    root: &CompiledObject,
    settings: &RenderSettings,
    window: Option<Window>,
    progress: &dyn Progress,
) -> crate::Result<RenderOutput> {
    render_resuming(scene, root, settings, window, progress, None)
}

/// `render`, saving each finished tile to a checkpoint file and, when
/// resuming, taking the tiles it already holds instead of tracing them.
pub fn render_resuming(
    scene: &Scene,
    root: &CompiledObject,
    settings: &RenderSettings,
    window: Option<Window>,
    progress: &dyn Progress,
    checkpoint: Option<&CheckpointSpec>,
) -> crate::Result<RenderOutput> {
    let window = match window {
        Some(w) => w,
        None => Window::of_scene(&scene.options, settings.width, settings.height)?
            .unwrap_or(Window::full(settings.width, settings.height)),
    };
    window.check_inside(settings.width, settings.height)?;
    let pixels = settings.width as u64 * settings.height as u64;
    if pixels > MAX_PIXELS {
        return Err(crate::Error::Invalid(format!(
            "an image of {} x {} pixels is too large (at most {MAX_PIXELS} pixels)",
            settings.width, settings.height
        )));
    }
    settings.shadow_cache.check(&root.accel)?;
    if scene.rules == ShadingRules::Rayshade && settings.shadow_cache != ShadowCacheMode::Off {
        return Err(crate::Error::Invalid(
            "the shadow caches work with NFF scenes (Rayshade's shadows pass through transparent surfaces)"
                .to_string(),
        ));
    }
    if checkpoint.is_some()
        && matches!(
            settings.mode,
            RenderMode::Wireframe | RenderMode::HiddenLine
        )
    {
        return Err(crate::Error::Invalid(format!(
            "--mode {} does not render in tiles: there is nothing to checkpoint",
            settings.mode
        )));
    }
    if settings.mode == RenderMode::Wireframe {
        return Ok(wireframe::draw(scene, settings, window));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.thread_count())
        .build()
        .map_err(|e| crate::Error::Invalid(format!("cannot start render threads: {e}")))?;
    if settings.mode == RenderMode::HiddenLine {
        return Ok(pool.install(|| hidden_line::render(scene, root, settings, window)));
    }
    let tracer = match scene.rules {
        ShadingRules::Nff => AnyTracer::Nff(Tracer::new(
            scene,
            root,
            settings.max_depth,
            settings.two_sided,
            settings.shadow_cache,
            settings.mode,
        )),
        ShadingRules::Rayshade => AnyTracer::Rayshade(RayshadeTracer::new(
            scene,
            root,
            settings.max_depth,
            settings.cutoff,
            settings.transparent_shadows,
            settings.mode,
        )),
    };
    let eye = EyeRays::new(&scene.camera, settings.width, settings.height);
    let rayshade = scene.rules == ShadingRules::Rayshade;
    let shutter = scene
        .options
        .shutter
        .map(|open| (scene.frame_time(0), open));
    let sampler = PixelSampler::new(settings, rayshade, shutter);
    if settings.rayshade_sampling {
        let side = rayshade_sampling::check(settings, checkpoint.is_some())?;
        let reference = rayshade_sampling::RayshadeSampling {
            tracer: &tracer,
            eye: &eye,
            sampler: &sampler,
            n: side,
            jitter: settings.jitter,
            filter_width: settings.filter.width as f64,
            contrast: settings.contrast,
            shutter: shutter.filter(|s| s.1 > 0.0),
            height: settings.height,
        };
        let (image, counters) = reference.render(window, progress);
        return Ok(RenderOutput {
            image,
            counters,
            tiles: window.height() as usize,
            tiles_resumed: 0,
        });
    }
    // In SPD mode the samples are the corners of the window's pixels.
    let grid = if settings.spd {
        Window {
            x1: window.x1 + 1,
            y1: window.y1 + 1,
            ..window
        }
    } else {
        window
    };
    let tile_size = settings.tile_size.max(1);
    let tiles = tiles_of(grid, tile_size);
    let saved = match checkpoint {
        Some(spec) => Some(Checkpoint::open(
            spec,
            checkpoint::settings_key(settings, window, &spec.scheme),
            &tiles,
        )?),
        None => None,
    };
    let contrast = settings
        .contrast
        .filter(|_| !settings.spd && sampler.cells() > 1);
    // With adaptive sampling, the first samples of the window and the
    // ring around it that the contrast test reads.
    let ring = adaptive::ring(window, settings.width, settings.height);
    let first_tiles = match contrast {
        Some(_) => tiles_of(ring, tile_size),
        None => Vec::new(),
    };
    progress.start(first_tiles.len() + tiles.len());
    let mut job = PixelJob {
        tracer: &tracer,
        eye: &eye,
        sampler: &sampler,
        width: settings.width,
        height: settings.height,
        adaptive: None,
    };
    let mut counters = Counters::default();
    let first = contrast.map(|contrast| {
        let (image, c) = trace_tiles(
            &pool,
            &tracer,
            ring,
            &first_tiles,
            progress,
            None,
            |x, y, state| job.first_sample(x, y, state),
        );
        counters += c;
        FirstSamples::new(
            ring,
            image.pixels,
            contrast,
            settings.width,
            settings.height,
        )
    });
    job.adaptive = first.as_ref();
    let (samples, c) = trace_tiles(
        &pool,
        &tracer,
        grid,
        &tiles,
        progress,
        saved.as_ref(),
        |x, y, state| {
            if settings.spd {
                state.sample = SampleStream::single(settings.seed, (x, y));
                tracer.trace_eye_ray(&eye.ray(x as f32, y as f32), state)
            } else {
                job.pixel(x, y, state)
            }
        },
    );
    counters += c;
    let tiles_resumed = match saved {
        Some(s) => s.finish()?,
        None => 0,
    };
    let image = if settings.spd {
        pool.install(|| average_corners(&samples))
    } else {
        samples
    };
    Ok(RenderOutput {
        image,
        counters,
        tiles: tiles.len(),
        tiles_resumed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_count_is_the_asked_number_or_every_core() {
        let mut settings = RenderSettings::for_scene(&Scene::default());
        settings.threads = 3;
        assert_eq!(settings.thread_count(), 3);
        settings.threads = 0;
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert_eq!(settings.thread_count(), cores);
        assert!(cores >= 1);
    }
}
