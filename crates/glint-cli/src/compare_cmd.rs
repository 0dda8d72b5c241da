//! `glint compare A B`: how close two pictures of one scene are
//! (`glint::compare`): PSNR after an optional box downsample, the largest
//! channel difference, and with `--background` how often the two agree on
//! which pixels are background. `--min-psnr` and `--min-mask` turn it into
//! a check for scripts: exit 1 when a figure falls short, after printing
//! the figures.

use std::path::PathBuf;

use clap::Args;
use glint::compare::{compare, CompareOptions, Comparison};
use glint::formats::image::read_image;
use glint::{Color, Error};
use serde_json::json;

#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The first image (.png, .ppm, .pgm, .pfm, .exr, .rle)
    pub a: PathBuf,
    /// The second image, the same size
    pub b: PathBuf,
    /// Average N×N blocks before the PSNR (on 8-bit values)
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub downsample: u32,
    /// The scene's background (0..1 each): report how often the images agree
    /// on which pixels show it (within one 8-bit level of floor(255·c))
    #[arg(long, value_name = "R,G,B", value_parser = parse_background)]
    pub background: Option<Color>,
    /// Exit 1 when the PSNR is below DB
    #[arg(long, value_name = "DB", value_parser = parse_finite)]
    pub min_psnr: Option<f64>,
    /// Exit 1 when the background masks agree on fewer than PERCENT % of pixels
    #[arg(long, value_name = "PERCENT", requires = "background", value_parser = parse_finite)]
    pub min_mask: Option<f64>,
    /// Print one line of JSON instead
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &CompareArgs) -> Result<(), crate::Failure> {
    let a = read_image(&args.a)?;
    let b = read_image(&args.b)?;
    // The library's own size error cannot name the files.
    if (a.width, a.height) != (b.width, b.height) {
        return Err(Error::Invalid(format!(
            "{} is {}×{} but {} is {}×{}: only images of one size compare",
            args.a.display(),
            a.width,
            a.height,
            args.b.display(),
            b.width,
            b.height
        ))
        .into());
    }
    let options = CompareOptions {
        downsample: args.downsample,
        background: args.background,
    };
    let c = compare(&a, &b, &options)?;
    crate::emit(&if args.json {
        json_line(args, &c)
    } else {
        text(&c)
    })?;
    let mut short = Vec::new();
    if let Some(min) = args.min_psnr {
        if c.psnr_db < min {
            short.push(format!("PSNR {:.1} dB is below {min} dB", c.psnr_db));
        }
    }
    if let (Some(min), Some(mask)) = (args.min_mask, c.mask_agreement) {
        if mask < min {
            short.push(format!(
                "background masks agree on {mask:.2} %, below {min} %"
            ));
        }
    }
    if short.is_empty() {
        Ok(())
    } else {
        Err(crate::Failure {
            error: Error::Invalid(format!(
                "{} against {}: {}",
                args.a.display(),
                args.b.display(),
                short.join("; ")
            )),
            code: 1,
        })
    }
}

fn psnr_text(db: f64) -> String {
    if db.is_infinite() {
        "inf".into()
    } else {
        format!("{db:.1}")
    }
}

fn text(c: &Comparison) -> String {
    let mut out = String::new();
    let after = if c.downsample > 1 {
        format!(" after a {0}×{0} box downsample", c.downsample)
    } else {
        String::new()
    };
    outln!(
        out,
        "PSNR {} dB{after}; largest channel difference {} of 255; {:.2} % of pixels alike",
        psnr_text(c.psnr_db),
        c.max_difference,
        c.alike
    );
    if let (Some(mask), Some((a, b))) = (c.mask_agreement, c.background_share) {
        outln!(
            out,
            "background mask agreement {mask:.2} % (background: {a:.2} % of A, {b:.2} % of B)"
        );
    }
    out
}

/// One line; an infinite PSNR (identical images) is `null`, as JSON has no
/// infinity.
fn json_line(args: &CompareArgs, c: &Comparison) -> String {
    let finite = |v: f64| v.is_finite().then_some(v);
    let value = json!({
        "a": args.a.display().to_string(),
        "b": args.b.display().to_string(),
        "width": c.width,
        "height": c.height,
        "downsample": c.downsample,
        "mse": c.mse,
        "psnr_db": finite(c.psnr_db),
        "max_difference": c.max_difference,
        "alike_percent": c.alike,
        "background": args.background.map(|b| b.to_array()),
        "mask_agreement_percent": c.mask_agreement,
        "background_percent": c.background_share.map(|(a, b)| [a, b]),
    });
    format!("{value}\n")
}

/// `R,G,B`, three numbers from 0 to 1.
fn parse_background(s: &str) -> Result<Color, String> {
    let values: Option<Vec<f32>> = s
        .split(',')
        .map(|p| {
            p.trim()
                .parse::<f32>()
                .ok()
                .filter(|v| (0.0..=1.0).contains(v))
        })
        .collect();
    match values.as_deref() {
        Some(&[r, g, b]) => Ok(Color::new(r, g, b)),
        _ => Err(format!(
            "'{s}' is not a colour (expected R,G,B, three numbers from 0 to 1)"
        )),
    }
}

fn parse_finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("'{s}' is not a number")),
    }
}
