//! Options shared by `render` and `bench`: how to trace, not where to write.

use clap::Args;
use glint::formats::nff::NffOptions;
use glint::{AccelKind, CompileOptions, PolygonMode, RenderSettings, Scene, TriangleTest};

#[derive(Args, Clone, Debug)]
pub struct TraceOptions {
    /// Acceleration scheme: bvh (binned-SAH hierarchy), list (test every object) or slabs (Kay-Kajiya slab hierarchy)
    #[arg(long, default_value = "bvh", value_parser = parse_accel)]
    pub accel: AccelKind,
    /// Follow the SPD testing procedure: (w+1)x(h+1) corner rays averaged into w x h pixels
    #[arg(long)]
    pub spd: bool,
    /// Maximum ray-tree depth; the eye ray has depth 1, so 1 means eye and shadow rays only
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub max_depth: u32,
    /// Samples per pixel: stratified and jittered, seeded (ignored with --spd)
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: u32,
    /// Seed of the sample jitter
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Make opaque surfaces two-sided (the SPD teapot needs it)
    #[arg(long)]
    pub two_sided: bool,
    /// Image width in pixels (default: the scene's resolution)
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=65536))]
    pub width: Option<u32>,
    /// Image height in pixels (default: the scene's resolution)
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=65536))]
    pub height: Option<u32>,
    /// Worker threads (default: one per core)
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub threads: Option<u32>,
    /// How polygons of more than three vertices are intersected: triangulate (ear clipping) or crossing (2D crossing test)
    #[arg(long, default_value = "triangulate", value_parser = parse_polygons)]
    pub polygons: PolygonMode,
    /// Ray/triangle test: badouel (2D projection), moller (Möller–Trumbore) or snyder-barr (3D barycentric)
    #[arg(long, default_value = "badouel", value_parser = parse_triangle_test)]
    pub triangle_test: TriangleTest,
    #[command(flatten)]
    pub reading: ReadOptions,
}

/// How scene files are read (render, bench and info).
#[derive(Args, Clone, Debug)]
pub struct ReadOptions {
    /// Skip unknown NFF keywords with a warning instead of failing
    #[arg(long)]
    pub lenient: bool,
    /// Plain NFF only: refuse glint's extensions (the polyhedron keyword ph)
    #[arg(long)]
    pub strict: bool,
}

impl ReadOptions {
    pub fn nff(&self) -> NffOptions {
        NffOptions {
            lenient: self.lenient,
            strict: self.strict,
        }
    }
}

fn parse_accel(s: &str) -> Result<AccelKind, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

fn parse_triangle_test(s: &str) -> Result<TriangleTest, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

fn parse_polygons(s: &str) -> Result<PolygonMode, String> {
    match s {
        "triangulate" => Ok(PolygonMode::Triangulate),
        "crossing" => Ok(PolygonMode::Crossing),
        _ => Err(format!(
            "unknown polygon test '{s}' (expected triangulate or crossing)"
        )),
    }
}

impl TraceOptions {
    /// Makes `--threads` hold for the parallel work outside the render
    /// itself (building the hierarchy), which runs on rayon's global pool.
    pub fn apply_threads(&self) {
        if let Some(n) = self.threads {
            // Fails only if the pool is already set up, as it then is.
            let _ = rayon::ThreadPoolBuilder::new()
                .num_threads(n as usize)
                .build_global();
        }
    }

    /// How the scene's shapes are compiled.
    pub fn compile(&self) -> CompileOptions {
        CompileOptions {
            polygons: self.polygons,
            triangle_test: self.triangle_test,
        }
    }

    pub fn settings(&self, scene: &Scene) -> RenderSettings {
        let mut s = RenderSettings::for_scene(scene);
        s.width = self.width.unwrap_or(s.width);
        s.height = self.height.unwrap_or(s.height);
        s.spd = self.spd;
        s.max_depth = self.max_depth;
        s.samples = if self.spd { 1 } else { self.samples };
        s.seed = self.seed;
        s.two_sided = self.two_sided;
        s.threads = self.threads.unwrap_or(0) as usize;
        s
    }

    pub fn report(&self, settings: &RenderSettings) -> glint::stats::SettingsReport {
        glint::stats::SettingsReport {
            accel: self.accel.name().to_string(),
            spd: settings.spd,
            max_depth: settings.max_depth,
            threads: settings.thread_count(),
            shadow_cache: "off".to_string(),
            samples: settings.samples,
            two_sided: settings.two_sided,
            polygons: self.polygons.name().to_string(),
            triangle_test: self.triangle_test.name().to_string(),
        }
    }
}
