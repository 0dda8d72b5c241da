//! `glint render`: one scene to one image, with optional statistics; or,
//! with `--stereo`, to both eyes of a stereo pair (written as
//! OUT-left.EXT and OUT-right.EXT) and, with `--anaglyph`, their anaglyph.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use glint::formats::atomic::write_atomically;
use glint::formats::image::write_image_with;
use glint::render::stereo::{eye_camera, Eye};
use glint::render::RenderOutput;
use glint::stats::Times;
use glint::{Error, PreparedScene};

use crate::frame_args::{suffixed, FrameArgs};
use crate::mode_args::ModeArgs;
use crate::options::{AnaglyphOptions, ImageOptions, TraceOptions};
use crate::progress::Bar;
use crate::source;

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// NFF, Rayshade (.ray) or mesh (.off, .obj, .ply) file, - for NFF on standard input, spd:NAME[:SIZE], or glint:showcase, glint's own scene (the default)
    pub scene: Option<String>,
    /// Replace the scene's view (any format; meshes are otherwise framed automatically): eye and look-at point, optionally the up vector and the field of view in degrees (vertical for NFF and meshes, horizontal for Rayshade), points as X,Y,Z; e.g. --camera 10,5,8:0,0,0:0,0,1:40
    #[arg(long, value_name = "EYE:LOOK[:UP[:FOV]]", value_parser = glint::scene::CameraOverride::parse)]
    pub camera: Option<glint::scene::CameraOverride>,
    /// Depth of field: the half-width of the camera's square lens, in scene units (Rayshade's aperture; 0 for a pinhole)
    #[arg(long, value_name = "A", value_parser = parse_length)]
    pub aperture: Option<f32>,
    /// With a lens: the distance at which the picture is sharp (default: the scene's focaldist, else the distance to the look-at point)
    #[arg(long, value_name = "F", value_parser = parse_length)]
    pub focal_distance: Option<f32>,
    /// Output image; the format follows the extension (.png, .ppm, .pgm, .pfm, .exr, .rle; default glint.png). With --stereo the eyes go to OUT-left.EXT and OUT-right.EXT
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub image: ImageOptions,
    /// Render a stereo pair: the eye moved half the eye separation left and right, looking at the same point (Rayshade's -l and -r)
    #[arg(long)]
    pub stereo: bool,
    /// With --stereo: also write the pair's anaglyph to OUT (the eyes are then written only if -o is given)
    #[arg(long, value_name = "OUT", requires = "stereo")]
    pub anaglyph: Option<PathBuf>,
    /// Render one eye of a stereo pair (Rayshade's -l and -r): the eye moved half the eye separation to that side
    #[arg(long, value_name = "left|right", conflicts_with = "stereo", value_parser = parse_eye)]
    pub eye: Option<Eye>,
    /// With --stereo or --eye: the distance between the eyes (default: the scene's eyesep)
    #[arg(long, value_name = "D", value_parser = parse_separation)]
    pub eye_separation: Option<f32>,
    #[command(flatten)]
    pub anaglyph_options: AnaglyphOptions,
    #[command(flatten)]
    pub trace: TraceOptions,
    #[command(flatten)]
    pub modes: ModeArgs,
    #[command(flatten)]
    pub frames: FrameArgs,
    /// Print a statistics report after the render
    #[arg(long)]
    pub stats: bool,
    /// Write the statistics as JSON to FILE
    #[arg(long, value_name = "FILE")]
    pub stats_json: Option<PathBuf>,
    /// No progress bar and no warnings
    #[arg(short, long)]
    pub quiet: bool,
    /// Render on the Dask cluster whose scheduler is at ADDRESS (e.g. tcp://host:8786), through the glint Python package ($GLINT_PYTHON, else python3); the image is the local render's, bit for bit
    #[arg(long, value_name = "ADDRESS")]
    pub dask: Option<String>,
    /// With --dask: about how many tiles to cut the image into
    #[arg(long, value_name = "N", default_value_t = 16, requires = "dask", value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub tiles: u32,
}

pub fn run(args: &RenderArgs) -> Result<(), crate::Failure> {
    if let Some(address) = &args.dask {
        return crate::dask_render::run(args, address);
    }
    let start = Instant::now();
    args.trace.apply_threads();
    // Refuse a bad output name or option before doing any work.
    let outputs = outputs(args);
    for path in outputs.iter().chain(&args.anaglyph) {
        args.image.check(path)?;
    }
    args.trace.scheme()?;
    let mut loaded = source::load(args.scene.as_deref(), &args.trace.reading.load())?;
    if !args.quiet {
        for w in &loaded.warnings {
            source::print_warning(w);
        }
    }
    let frames = args.frames.list();
    if !args.quiet && args.frames.frames.is_none() && loaded.scene.frame_count() > 1 {
        eprintln!(
            "note: the scene has {} frames; this renders frame {} (--frames 0..{} renders them all)",
            loaded.scene.frame_count(),
            frames[0],
            loaded.scene.frame_count() - 1
        );
    }
    // Every frame checked before the first is rendered: a range either
    // renders or is refused whole.
    let name = &loaded.scene.name;
    let count = loaded.scene.frame_count();
    if let Some(&last) = frames.iter().max().filter(|&&f| f >= count) {
        return Err(Error::Invalid(format!(
            "{name}: frame {last} is past the scene's frames (0..{}: `frames {count}`)",
            count - 1
        ))
        .into());
    }
    // Only animated transforms can fail at a frame: a still scene (5.4
    // million spheres in balls:7) is not walked once per frame for them.
    let still = !loaded.scene.is_animated();
    if !still {
        for &frame in &frames {
            loaded
                .scene
                .check_frame(frame)
                .map_err(|e| Error::Invalid(format!("{name}: {e}")))?;
        }
    }
    for (k, &frame) in frames.iter().enumerate() {
        // A still scene is every frame; an animated one is evaluated at
        // each. The last frame of a still scene takes the scene itself: a
        // copy of a big scene's tree would double the memory it needs.
        let scene = if !still {
            loaded
                .scene
                .at_frame(frame)
                .map_err(|e| Error::Invalid(format!("{}: {e}", loaded.scene.name)))?
        } else if k + 1 == frames.len() {
            std::mem::take(&mut loaded.scene)
        } else {
            loaded.scene.clone()
        };
        let target = Target {
            outputs: outputs.iter().map(|p| args.frames.path(p, frame)).collect(),
            anaglyph: args.anaglyph.as_ref().map(|p| args.frames.path(p, frame)),
            stats_json: args.stats_json.as_ref().map(|p| args.frames.path(p, frame)),
        };
        let parse = if frame == frames[0] {
            loaded.seconds
        } else {
            0.0
        };
        render_frame(args, scene, &target, parse, start)?;
    }
    Ok(())
}

/// Where one frame's files go.
struct Target {
    outputs: Vec<PathBuf>,
    anaglyph: Option<PathBuf>,
    stats_json: Option<PathBuf>,
}

/// Renders one frame of `scene` (read in `parse` seconds) to `target`.
fn render_frame(
    args: &RenderArgs,
    mut scene: glint::Scene,
    target: &Target,
    parse: f64,
    start: Instant,
) -> Result<(), crate::Failure> {
    let scheme = args.trace.scheme()?;
    // The camera as asked: --camera's, then moved to one eye.
    if let Some(camera) = &args.camera {
        camera.apply(&mut scene.camera);
    }
    if let Some(a) = args.aperture {
        scene.camera.aperture = a;
    }
    if let Some(f) = args.focal_distance {
        scene.camera.focal_distance = Some(f);
    }
    let mut settings = args.trace.settings(&scene, scheme);
    settings.mode = args.modes.mode;
    let window = args.modes.window(&settings)?;
    let two_eyes = args.stereo || args.eye.is_some();
    let separation = match (two_eyes, args.eye_separation) {
        (false, None) => None,
        (false, Some(_)) => {
            return Err(Error::Invalid(
                "--eye-separation applies to --stereo and --eye".to_string(),
            )
            .into())
        }
        (true, Some(d)) => Some(d),
        (true, None) => Some(scene.camera.eye_separation.ok_or_else(|| {
            Error::Invalid(
                "--stereo and --eye need an eye separation: the scene's eyesep or --eye-separation D"
                    .to_string(),
            )
        })?),
    };
    // One eye: the scene seen from there, as a stereo pair's half.
    let separation = match (args.eye, separation) {
        (Some(eye), Some(d)) => {
            scene.camera = eye_camera(&scene.camera, eye, d);
            None
        }
        (_, s) => s,
    };
    let compile = args.trace.compile();
    let checkpoint = args.modes.checkpoint(
        &scene,
        format!(
            "{} {} {}",
            scheme.name(),
            compile.polygons.name(),
            compile.triangle_test.name()
        ),
    );
    // Only the wireframe draws the tree: the others release it.
    let prepare = if settings.mode == glint::render::RenderMode::Wireframe {
        PreparedScene::new_keeping_tree
    } else {
        PreparedScene::new
    };
    let mut prepared = prepare(scene, scheme.accel, compile, &args.trace.accel_options())?;
    let bar = Bar::new(args.quiet);
    let trace_start = Instant::now();
    let images: Vec<RenderOutput> = match separation {
        None => vec![prepared.render_resuming(&settings, window, &bar, checkpoint.as_ref())?],
        Some(d) => prepared.render_stereo(&settings, window, d, &bar)?.into(),
    };
    let trace = trace_start.elapsed().as_secs_f64();
    bar.finish();
    let write_start = Instant::now();
    let options = args.image.write_options();
    for (out, path) in images.iter().zip(&target.outputs) {
        write_image_with(&out.image, path, &options).map_err(crate::Failure::output)?;
    }
    if let (Some(path), [left, right]) = (&target.anaglyph, images.as_slice()) {
        let combined = args
            .anaglyph_options
            .anaglyph()
            .combine(&left.image, &right.image)?;
        // The anaglyph is colour whatever --grey says of the eyes.
        let colour = glint::formats::image::WriteOptions {
            grey: false,
            ..options
        };
        write_image_with(&combined, path, &colour).map_err(crate::Failure::output)?;
    }
    let write = write_start.elapsed().as_secs_f64();
    let first = &images[0];
    if let (Some(spec), false) = (&checkpoint, args.quiet) {
        if first.tiles_resumed > 0 {
            eprintln!(
                "resumed {} of {} tiles from {}",
                first.tiles_resumed,
                first.tiles,
                spec.path.display()
            );
        }
    }
    if let Some(spec) = &checkpoint {
        // The image holds it all now; a stale checkpoint could only be
        // refused or resumed into the same image.
        let _ = std::fs::remove_file(&spec.path);
    }
    let mut counters = first.counters;
    for out in &images[1..] {
        counters += out.counters;
    }
    let mut report = prepared.stats_report(
        &settings,
        &counters,
        Times {
            parse,
            build: prepared.build_seconds,
            trace,
            write,
            total: start.elapsed().as_secs_f64(),
        },
    );
    if let Some(w) = window {
        report.sections.insert(
            "crop".to_string(),
            serde_json::json!({ "x0": w.x0, "y0": w.y0, "x1": w.x1, "y1": w.y1 }),
        );
    }
    if checkpoint.is_some() {
        report.sections.insert(
            "checkpoint".to_string(),
            serde_json::json!({
                "tiles": first.tiles,
                "from_checkpoint": first.tiles_resumed,
                "traced": first.tiles - first.tiles_resumed,
            }),
        );
    }
    if let Some(path) = &target.stats_json {
        let mut json = serde_json::to_string_pretty(&report)
            .map_err(|e| Error::Invalid(format!("cannot encode statistics: {e}")))?;
        json.push('\n');
        write_atomically(path, json.as_bytes()).map_err(crate::Failure::output)?;
    }
    if args.stats {
        crate::emit(&report.to_text())?;
    }
    Ok(())
}

/// The images a render writes: OUT, or with `--stereo` OUT-left.EXT and
/// OUT-right.EXT (none when only the anaglyph was asked for).
fn outputs(args: &RenderArgs) -> Vec<PathBuf> {
    let out = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from("glint.png"));
    match (args.stereo, &args.output, &args.anaglyph) {
        (false, _, _) => vec![out],
        (true, None, Some(_)) => Vec::new(),
        (true, _, _) => vec![suffixed(&out, "left"), suffixed(&out, "right")],
    }
}

fn parse_eye(s: &str) -> Result<Eye, String> {
    match s {
        "left" => Ok(Eye::Left),
        "right" => Ok(Eye::Right),
        _ => Err(format!("'{s}' is not an eye (left or right)")),
    }
}

fn parse_separation(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(d) if d.is_finite() && d > 0.0 => Ok(d),
        _ => Err(format!("'{s}' is not a positive eye separation")),
    }
}

/// A finite distance of 0 or more.
fn parse_length(s: &str) -> Result<f32, String> {
    match s.parse::<f32>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!("'{s}' is not a distance of 0 or more")),
    }
}
