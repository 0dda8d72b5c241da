//! Options shared by `render` and `bench`: how to trace, not where to write.

use std::path::Path;

use clap::Args;
use glint::accel::AccelOptions;
use glint::formats::image::{BitDepth, ImageFormat, WriteOptions};
use glint::formats::load::{parse_define, LoadOptions};
use glint::formats::nff::NffOptions;
use glint::render::stereo::{Anaglyph, StereoColors};
use glint::render::{SettingsOverrides, ShadowCacheMode};
use glint::{AccelKind, CompileOptions, PolygonMode, RenderSettings, Scene, TriangleTest};

#[derive(Args, Clone, Debug)]
pub struct TraceOptions {
    /// Acceleration scheme: bvh (binned-SAH hierarchy), list (test every object), slabs (Kay-Kajiya slab hierarchy) or grid (uniform grid, 3D-DDA, mailboxes); bench takes a comma-separated list
    #[arg(long, default_value = "bvh", value_parser = parse_accel, value_delimiter = ',')]
    pub accel: Vec<AccelKind>,
    /// Grid cells per axis, N or X,Y,Z, instead of the heuristic (--accel grid; capped at 16M cells)
    #[arg(long, value_name = "N|X,Y,Z", value_parser = parse_grid_res)]
    pub grid_res: Option<[u32; 3]>,
    /// Grid cells per object that the resolution heuristic aims for (--accel grid; default 4)
    #[arg(long, value_name = "D", value_parser = parse_grid_density)]
    pub grid_density: Option<f32>,
    /// Shadow cache: off, object (test each light's last blocker first) or voxel (then its grid cell; --accel grid); bench takes a comma-separated list
    #[arg(long, default_value = "off", value_parser = parse_shadow_cache, value_delimiter = ',')]
    pub shadow_cache: Vec<ShadowCacheMode>,
    /// Follow the SPD testing procedure: (w+1)x(h+1) corner rays averaged into w x h pixels
    #[arg(long)]
    pub spd: bool,
    /// Maximum ray-tree depth; the eye ray has depth 1, so 1 means eye and shadow rays only (default 5; Rayshade scenes: their maxdepth + 1, else 6)
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub max_depth: Option<u32>,
    /// Samples per pixel: stratified and jittered, seeded (ignored with --spd; default 1, Rayshade scenes n² for their `sample n`, else 9)
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Adaptive supersampling: one sample a pixel, all of them where neighbours differ by more than R,G,B (Rayshade's contrast; default for Rayshade scenes 0.2,0.15,0.3), or off to sample every pixel fully (the default for other scenes)
    #[arg(long, value_name = "R,G,B|off", value_parser = parse_contrast)]
    pub contrast: Option<Contrast>,
    /// Pixel filter the samples spread over: box or gauss, with an optional width in pixels (box:1 by default, gauss:1.8)
    #[arg(long, value_name = "box|gauss[:WIDTH]", value_parser = glint::render::PixelFilter::parse)]
    pub filter: Option<glint::render::PixelFilter>,
    /// Put each sample at its sub-cell's corner instead of jittering it (Rayshade's nojitter)
    #[arg(long)]
    pub no_jitter: bool,
    /// Seed of the sample jitter
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sample as Rayshade does, with its random numbers in its order (scanlines bottom to top, one thread): jittered pictures can then match Rayshade's own; needs n x n samples, n from 1 to 8
    #[arg(long)]
    pub rayshade_sampling: bool,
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
    /// Plain formats only: refuse glint's extensions (NFF's polyhedron ph; Rayshade's hyperboloid and capped cylinders and cones)
    #[arg(long)]
    pub strict: bool,
    /// Define a preprocessor macro for Rayshade scenes, NAME or NAME=VALUE
    #[arg(short = 'D', long = "define", value_name = "NAME[=VALUE]")]
    pub define: Vec<String>,
    /// Add a directory to search for Rayshade #include files
    #[arg(short = 'I', long = "include", value_name = "DIR")]
    pub include: Vec<std::path::PathBuf>,
}

impl ReadOptions {
    pub fn nff(&self) -> NffOptions {
        NffOptions {
            lenient: self.lenient,
            strict: self.strict,
        }
    }

    pub fn load(&self) -> LoadOptions {
        LoadOptions {
            nff: self.nff(),
            defines: self.define.iter().map(|d| parse_define(d)).collect(),
            include_dirs: self.include.clone(),
            strict: self.strict,
            ..LoadOptions::default()
        }
    }
}

/// How images are written (render, convert, stereo).
#[derive(Args, Clone, Debug)]
pub struct ImageOptions {
    /// Write luminance in one channel (0.30 R + 0.59 G + 0.11 B, as the Utah Raster Toolkit); a .pgm output is always grey
    #[arg(long)]
    pub grey: bool,
    /// Bits a sample of PNG, PPM and PGM outputs: 8 or 16 (RLE has 8 only; EXR and PFM are 32-bit float)
    #[arg(long, value_name = "8|16", default_value = "8", value_parser = parse_bit_depth)]
    pub bit_depth: BitDepth,
}

impl ImageOptions {
    pub fn write_options(&self) -> WriteOptions {
        WriteOptions {
            grey: self.grey,
            bit_depth: self.bit_depth,
        }
    }

    /// Refuses an output whose format is unknown or cannot hold what was
    /// asked, before any work is done.
    pub fn check(&self, path: &Path) -> glint::Result<()> {
        ImageFormat::from_path(path)?.check(&self.write_options())
    }
}

fn parse_bit_depth(s: &str) -> Result<BitDepth, String> {
    match s {
        "8" => Ok(BitDepth::Eight),
        "16" => Ok(BitDepth::Sixteen),
        _ => Err(format!("'{s}' is not a bit depth (expected 8 or 16)")),
    }
}

/// How two eyes make an anaglyph (render --anaglyph, stereo).
#[derive(Args, Clone, Debug)]
pub struct AnaglyphOptions {
    /// The glasses: red-blue (as rlestereo), red-green (rlestereo -g) or red-cyan
    #[arg(long, default_value = "red-blue", value_parser = parse_colors)]
    pub colors: StereoColors,
    /// Factor of the left eye's luminance (rlestereo's -l)
    #[arg(long, default_value_t = 0.7, value_parser = parse_scale)]
    pub left_scale: f32,
    /// Factor of the right eye's luminance (rlestereo's -r)
    #[arg(long, default_value_t = 1.0, value_parser = parse_scale)]
    pub right_scale: f32,
}

impl AnaglyphOptions {
    pub fn anaglyph(&self) -> Anaglyph {
        Anaglyph {
            colors: self.colors,
            left_scale: self.left_scale,
            right_scale: self.right_scale,
        }
    }
}

fn parse_colors(s: &str) -> Result<StereoColors, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

fn parse_scale(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!("'{s}' is not a factor (a number from 0)")),
    }
}

/// `NAME=VALUE`, or `NAME` for the value 1 (as cpp's -D).
/// `--contrast`: thresholds, or `None` for off (a type of its own, as
/// clap reads a bare `Option<Option<_>>` as an optional value).
#[derive(Clone, Copy, Debug)]
pub struct Contrast(pub Option<glint::Color>);

fn parse_contrast(s: &str) -> Result<Contrast, String> {
    if s == "off" {
        return Ok(Contrast(None));
    }
    let v: Vec<f32> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f32>()
                .ok()
                .filter(|v| v.is_finite() && *v >= 0.0)
        })
        .collect::<Option<_>>()
        .ok_or_else(|| format!("'{s}' is not off nor three numbers R,G,B of 0 or more"))?;
    match v.as_slice() {
        [r, g, b] => Ok(Contrast(Some(glint::Color::new(*r, *g, *b)))),
        [c] => Ok(Contrast(Some(glint::Color::splat(*c)))),
        _ => Err(format!(
            "'{s}' is not off nor three numbers R,G,B of 0 or more"
        )),
    }
}

fn parse_accel(s: &str) -> Result<AccelKind, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

/// `N` (a cube of cells) or `X,Y,Z`, each at least 1.
fn parse_grid_res(s: &str) -> Result<[u32; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let numbers = parts
        .iter()
        .map(|p| p.parse::<u32>().ok().filter(|&n| n > 0))
        .collect::<Option<Vec<u32>>>();
    match (numbers.as_deref(), parts.len()) {
        (Some(&[n]), 1) => Ok([n; 3]),
        (Some(&[x, y, z]), 3) => Ok([x, y, z]),
        _ => Err(format!(
            "'{s}' is not a grid resolution (expected N or X,Y,Z, whole numbers from 1)"
        )),
    }
}

fn parse_grid_density(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(d) if d.is_finite() && d > 0.0 => Ok(d),
        _ => Err(format!(
            "'{s}' is not a positive number of cells per object"
        )),
    }
}

fn parse_shadow_cache(s: &str) -> Result<ShadowCacheMode, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

fn parse_triangle_test(s: &str) -> Result<TriangleTest, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

fn parse_polygons(s: &str) -> Result<PolygonMode, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

/// One efficiency setting: an accelerator and a shadow cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scheme {
    pub accel: AccelKind,
    pub shadow_cache: ShadowCacheMode,
}

impl Scheme {
    /// `bvh`, or `grid+voxel` when a cache is on.
    pub fn name(&self) -> String {
        match self.shadow_cache {
            ShadowCacheMode::Off => self.accel.name().to_string(),
            cache => format!("{}+{}", self.accel.name(), cache.name()),
        }
    }
}

impl TraceOptions {
    /// The one scheme of a render; lists are for `bench`. Refuses
    /// combinations that cannot work before any scene is read.
    pub fn scheme(&self) -> glint::Result<Scheme> {
        let (&[accel], &[shadow_cache]) = (self.accel.as_slice(), self.shadow_cache.as_slice())
        else {
            return Err(glint::Error::Invalid(
                "render takes one --accel and one --shadow-cache (lists are for bench)".to_string(),
            ));
        };
        let scheme = Scheme {
            accel,
            shadow_cache,
        };
        self.validate(scheme)?;
        Ok(scheme)
    }

    /// Every combination of the listed accelerators and caches that
    /// applies (the voxel cache only with the grid), for `bench`.
    pub fn schemes(&self) -> glint::Result<Vec<Scheme>> {
        let all: Vec<Scheme> = self
            .accel
            .iter()
            .flat_map(|&accel| {
                self.shadow_cache.iter().map(move |&shadow_cache| Scheme {
                    accel,
                    shadow_cache,
                })
            })
            .collect();
        if all.len() == 1 {
            self.validate(all[0])?;
            return Ok(all);
        }
        self.accel_options().validate()?;
        if self.accel_options().has_grid_options() && !self.accel.contains(&AccelKind::Grid) {
            return Err(glint::Error::Invalid(
                "--grid-res and --grid-density apply to --accel grid".to_string(),
            ));
        }
        let usable: Vec<Scheme> = all
            .into_iter()
            .filter(|s| s.accel == AccelKind::Grid || s.shadow_cache != ShadowCacheMode::Voxel)
            .collect();
        if usable.is_empty() {
            return Err(glint::Error::Invalid(
                "--shadow-cache voxel needs --accel grid".to_string(),
            ));
        }
        Ok(usable)
    }

    /// Grid options or the voxel cache with another scheme cannot work.
    fn validate(&self, scheme: Scheme) -> glint::Result<()> {
        let options = self.accel_options();
        options.validate()?;
        if scheme.accel != AccelKind::Grid {
            if options.has_grid_options() {
                return Err(glint::Error::Invalid(format!(
                    "--grid-res and --grid-density apply to --accel grid, not {}",
                    scheme.accel
                )));
            }
            if scheme.shadow_cache == ShadowCacheMode::Voxel {
                return Err(glint::Error::Invalid(format!(
                    "--shadow-cache voxel needs --accel grid (not {}); use --shadow-cache object",
                    scheme.accel
                )));
            }
        }
        Ok(())
    }

    pub fn accel_options(&self) -> AccelOptions {
        AccelOptions {
            grid_resolution: self.grid_res,
            grid_density: self.grid_density,
        }
    }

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

    pub fn settings(&self, scene: &Scene, scheme: Scheme) -> RenderSettings {
        RenderSettings::for_scene_with(
            scene,
            &SettingsOverrides {
                width: self.width,
                height: self.height,
                spd: self.spd,
                max_depth: self.max_depth,
                samples: self.samples,
                contrast: self.contrast.map(|c| c.0),
                filter: self.filter,
                jitter: self.no_jitter.then_some(false),
                seed: self.seed,
                two_sided: self.two_sided,
                threads: self.threads,
                shadow_cache: scheme.shadow_cache,
                rayshade_sampling: self.rayshade_sampling,
                // `render` sets its --mode on the settings (mode_args.rs).
                ..SettingsOverrides::default()
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_resolution_is_one_number_or_three() {
        assert_eq!(parse_grid_res("8"), Ok([8, 8, 8]));
        assert_eq!(parse_grid_res("4,5, 6"), Ok([4, 5, 6]));
        for bad in ["", "0", "4,5", "4,5,6,7", "4,0,6", "-3", "x", "1.5"] {
            assert!(parse_grid_res(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn grid_density_is_positive() {
        assert_eq!(parse_grid_density("2.5"), Ok(2.5));
        for bad in ["0", "-1", "nan", "inf", "x"] {
            assert!(parse_grid_density(bad).is_err(), "{bad}");
        }
    }
}
