//! `glint render`: one scene to one image, with optional statistics.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use glint::formats::atomic::write_atomically;
use glint::formats::image::{write_image, ImageFormat};
use glint::stats::Times;
use glint::{Error, PreparedScene};

use crate::mode_args::ModeArgs;
use crate::options::TraceOptions;
use crate::progress::Bar;
use crate::source;

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// NFF or Rayshade (.ray) file, - for NFF on standard input, or spd:NAME[:SIZE] (default: spd:balls)
    pub scene: Option<String>,
    /// Output image; the format follows the extension (.png, .ppm)
    #[arg(short, long, default_value = "glint.png")]
    pub output: PathBuf,
    #[command(flatten)]
    pub trace: TraceOptions,
    #[command(flatten)]
    pub modes: ModeArgs,
    /// Print a statistics report after the render
    #[arg(long)]
    pub stats: bool,
    /// Write the statistics as JSON to FILE
    #[arg(long, value_name = "FILE")]
    pub stats_json: Option<PathBuf>,
    /// No progress bar and no warnings
    #[arg(short, long)]
    pub quiet: bool,
}

pub fn run(args: &RenderArgs) -> Result<(), crate::Failure> {
    let start = Instant::now();
    args.trace.apply_threads();
    // Refuse a bad output name or option before doing any work.
    ImageFormat::from_path(&args.output)?;
    let scheme = args.trace.scheme()?;
    let loaded = source::load(args.scene.as_deref(), &args.trace.reading.load())?;
    if !args.quiet {
        for w in &loaded.warnings {
            eprintln!("warning: {w}");
        }
    }
    let scene = loaded.scene;
    let mut settings = args.trace.settings(&scene, scheme);
    settings.mode = args.modes.mode;
    let window = args.modes.window(&settings)?;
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
    let prepared = prepare(scene, scheme.accel, compile, &args.trace.accel_options())?;
    let bar = Bar::new(args.quiet);
    let trace_start = Instant::now();
    let out = prepared.render_resuming(&settings, window, &bar, checkpoint.as_ref())?;
    let trace = trace_start.elapsed().as_secs_f64();
    bar.finish();
    let write_start = Instant::now();
    write_image(&out.image, &args.output).map_err(crate::Failure::output)?;
    let write = write_start.elapsed().as_secs_f64();
    if let (Some(spec), false) = (&checkpoint, args.quiet) {
        if out.tiles_resumed > 0 {
            eprintln!(
                "resumed {} of {} tiles from {}",
                out.tiles_resumed,
                out.tiles,
                spec.path.display()
            );
        }
    }
    if let Some(spec) = &checkpoint {
        // The image holds it all now; a stale checkpoint could only be
        // refused or resumed into the same image.
        let _ = std::fs::remove_file(&spec.path);
    }
    let mut report = prepared.stats_report(
        &settings,
        &out.counters,
        Times {
            parse: loaded.seconds,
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
                "tiles": out.tiles,
                "from_checkpoint": out.tiles_resumed,
                "traced": out.tiles - out.tiles_resumed,
            }),
        );
    }
    if let Some(path) = &args.stats_json {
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
