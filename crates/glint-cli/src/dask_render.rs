//! `glint render --dask ADDRESS`: the render handed to `glint.dask` (the
//! Python package) on the Dask scheduler at ADDRESS, which cuts the frame
//! into tiles, renders them on the cluster's workers and assembles the
//! image, bit for bit the image a local render writes.
//!
//! The command line stays the one place options are parsed: it sends the
//! job to `python3 -m glint.dask` as JSON on standard input (scene, tiles,
//! output, and the render options under the names `glint.render` takes).
//! The Python is `$GLINT_PYTHON`, else `python3`; it needs the glint
//! package and Dask (`pip install ./crates/glint-py 'dask[distributed]'`).

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use glint::formats::image::BitDepth;
use glint::Error;
use serde_json::json;

use crate::render_cmd::RenderArgs;
use crate::Failure;

/// What the Python side prefixes its one-line error with, so that it is
/// told apart from warnings on the same stream.
const ERROR_PREFIX: &str = "glint-dask-error ";

/// Renders `args` on the cluster at `address`.
pub fn run(args: &RenderArgs, address: &str) -> Result<(), Failure> {
    refuse_what_tiles_cannot_do(args)?;
    let scheme = args.trace.scheme()?;
    let output = args.output.clone().unwrap_or_else(|| "glint.png".into());
    args.image.check(&output)?;
    let trace = &args.trace;
    let grid_res = trace.grid_res.map(|[x, y, z]| json!([x, y, z]));
    let defines: serde_json::Map<String, serde_json::Value> = trace
        .reading
        .define
        .iter()
        .map(|d| {
            let (name, value) = glint::formats::load::parse_define(d);
            (name, json!(value))
        })
        .collect();
    let mut job = json!({
        "scene": scene_for_workers(args.scene.as_deref())?,
        "scheduler": address,
        "tiles": args.tiles,
        "output": absolute(&output),
        "image": {
            "grey": args.image.grey,
            "bit_depth": match args.image.bit_depth {
                BitDepth::Eight => 8,
                BitDepth::Sixteen => 16,
            },
        },
        "options": {
            "spd": trace.spd,
            "threads": trace.threads,
            "width": trace.width,
            "height": trace.height,
            "samples": trace.samples,
            "max_depth": trace.max_depth,
            "seed": trace.seed,
            "accel": scheme.accel.name(),
            "shadow_cache": scheme.shadow_cache.name(),
            "grid_res": grid_res,
            "grid_density": trace.grid_density,
            "two_sided": trace.two_sided,
            "polygons": trace.polygons.name(),
            "triangle_test": trace.triangle_test.name(),
            "mode": args.modes.mode.name(),
            "defines": defines,
            "include": trace.reading.include.iter().map(|p| absolute(p)).collect::<Vec<_>>(),
            "strict": trace.reading.strict,
            "lenient": trace.reading.lenient,
            "contrast": trace.contrast.map(|c| match c.0 {
                None => json!("off"),
                Some(c) => json!([c.x, c.y, c.z]),
            }),
            "filter": trace.filter.map(|f| format!("{}:{}", f.kind.name(), f.width)),
            "jitter": trace.no_jitter.then_some(false),
            "aperture": args.aperture,
            "focal_distance": args.focal_distance,
        },
    });
    // A range of frames is a task a frame (each frame whole); one frame,
    // tiles of it.
    if let Some((a, b)) = args.frames.frames {
        let outputs: Vec<String> = (a..=b)
            .map(|f| absolute(&args.frames.path(&output, f)))
            .collect();
        job["frames"] = json!((a..=b).collect::<Vec<u32>>());
        job["outputs"] = json!(outputs);
    } else if let Some(f) = args.frames.frame {
        job["options"]["frame"] = json!(f);
    }
    let python = std::env::var("GLINT_PYTHON").unwrap_or_else(|_| "python3".to_string());
    let mut child = Command::new(&python)
        .args(["-m", "glint.dask"])
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| {
            Error::Invalid(format!(
                "--dask runs {python} -m glint.dask, which could not start ({e}); set GLINT_PYTHON to a Python with glint and Dask installed"
            ))
        })?;
    if let Some(mut stdin) = child.stdin.take() {
        // A child that exits early closes the pipe; its stderr says why.
        let _ = stdin.write_all(job.to_string().as_bytes());
    }
    let out = child
        .wait_with_output()
        .map_err(|e| Error::Invalid(format!("--dask: waiting for {python}: {e}")))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let mut error = None;
    for line in stderr.lines() {
        match line.strip_prefix(ERROR_PREFIX) {
            Some(rest) => error = Some(rest.to_string()),
            None if !args.quiet => eprintln!("{line}"),
            None => {}
        }
    }
    if out.status.success() {
        return Ok(());
    }
    let code = out.status.code().unwrap_or(1);
    let message = error.unwrap_or_else(|| {
        format!(
            "--dask: {python} -m glint.dask failed ({}); is the glint Python package installed there? (pip install ./crates/glint-py 'dask[distributed]')",
            out.status
        )
    });
    Err(Failure {
        error: Error::Invalid(message),
        code: if code == 2 { 2 } else { 1 },
    })
}

/// Options a tiled render on the cluster does not offer, refused by name
/// rather than ignored.
fn refuse_what_tiles_cannot_do(args: &RenderArgs) -> Result<(), Failure> {
    let refused = [
        (args.stereo, "--stereo"),
        (
            args.stats || args.stats_json.is_some(),
            "--stats and --stats-json",
        ),
        (args.modes.crop.is_some(), "--crop"),
        // One stream of random numbers over the whole picture, in order.
        (args.trace.rayshade_sampling, "--rayshade-sampling"),
        (args.modes.checkpoint.is_some(), "--checkpoint"),
        (args.camera.is_some(), "--camera"),
        (args.eye.is_some(), "--eye"),
    ];
    match refused.iter().find(|(used, _)| *used) {
        Some((_, what)) => {
            Err(Error::Invalid(format!("{what} cannot be combined with --dask")).into())
        }
        None => Ok(()),
    }
}

/// The scene as the workers should name it: a file by its absolute path
/// (the workers' working directories are their own), `spd:` as given.
fn scene_for_workers(scene: Option<&str>) -> glint::Result<String> {
    Ok(match scene {
        None => crate::source::DEFAULT_SCENE.to_string(),
        Some("-") => {
            return Err(Error::Invalid(
                "--dask: the workers cannot read standard input; name the scene's file".to_string(),
            ))
        }
        Some(s) if s.starts_with("spd:") || s == glint::formats::showcase::NAME => s.to_string(),
        Some(s) => absolute(Path::new(s)),
    })
}

fn absolute(path: &Path) -> String {
    std::path::absolute(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .to_string_lossy()
        .into_owned()
}
