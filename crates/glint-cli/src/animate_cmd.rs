//! `glint animate FRAMES… -o OUT.gif|OUT.png`: frames played back as one
//! animated file, as Real3d plays an animation from a script: `--fps`
//! sets the rate, `--order` the sequence (ranges of the frames' positions
//! on the command line, e.g. `0..31,31..0` for a ping-pong).

use std::path::PathBuf;

use clap::Args;
use glint::formats::animation::{encode_animation, AnimationFormat};
use glint::formats::atomic::write_atomically;
use glint::formats::image::read_image;
use glint::Error;

#[derive(Args, Debug)]
pub struct AnimateArgs {
    /// The frames, any image format glint reads, all the same size
    #[arg(required = true)]
    pub frames: Vec<PathBuf>,
    /// The animation to write: .gif, or .png for an animated PNG (lossless)
    #[arg(short, long)]
    pub output: PathBuf,
    /// Frames per second
    #[arg(long, default_value_t = 24.0)]
    pub fps: f64,
    /// The order to play the frames in: comma-separated positions or ranges A..B (both included, descending too), counting the frames given from 0; default all in order
    #[arg(long, value_name = "SPEC")]
    pub order: Option<String>,
}

pub fn run(args: &AnimateArgs) -> Result<(), crate::Failure> {
    let format = AnimationFormat::from_path(&args.output)?;
    let order = match &args.order {
        Some(spec) => parse_order(spec, args.frames.len())?,
        None => (0..args.frames.len()).collect(),
    };
    let images = args
        .frames
        .iter()
        .map(|p| read_image(p))
        .collect::<glint::Result<Vec<_>>>()?;
    let size = |k: usize| (images[k].width, images[k].height);
    if let Some(k) = (1..images.len()).find(|&k| size(k) != size(0)) {
        return Err(Error::Invalid(format!(
            "{} is {} x {}, but {} is {} x {}: every frame needs the same size",
            args.frames[k].display(),
            size(k).0,
            size(k).1,
            args.frames[0].display(),
            size(0).0,
            size(0).1
        ))
        .into());
    }
    let played: Vec<&glint::Image> = order.iter().map(|&k| &images[k]).collect();
    let bytes = encode_animation(&played, args.fps, format)?;
    write_atomically(&args.output, &bytes).map_err(crate::Failure::output)
}

/// The positions `spec` plays, each below `count`.
fn parse_order(spec: &str, count: usize) -> glint::Result<Vec<usize>> {
    let bad = |part: &str, why: &str| Error::Invalid(format!("--order {spec}: '{part}' {why}"));
    let position = |part: &str, s: &str| -> glint::Result<usize> {
        let k: usize = s
            .trim()
            .parse()
            .map_err(|_| bad(part, "is not a frame position or a range A..B"))?;
        if k >= count {
            return Err(bad(
                part,
                &format!(
                    "names frame {k}, but {count} frames were given (0..{})",
                    count - 1
                ),
            ));
        }
        Ok(k)
    };
    let mut order = Vec::new();
    for part in spec.split(',') {
        match part.split_once("..") {
            Some((a, b)) => {
                let (a, b) = (position(part, a)?, position(part, b)?);
                if a <= b {
                    order.extend(a..=b);
                } else {
                    order.extend((b..=a).rev());
                }
            }
            None => order.push(position(part, part)?),
        }
        if order.len() > 1_000_000 {
            return Err(bad(part, "makes more than a million frames"));
        }
    }
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_are_positions_and_ranges_either_way() {
        assert_eq!(
            parse_order("0..3,3..0", 4).unwrap(),
            [0, 1, 2, 3, 3, 2, 1, 0]
        );
        assert_eq!(parse_order("2, 0", 3).unwrap(), [2, 0]);
        let e = parse_order("0..4", 4).unwrap_err().to_string();
        assert!(
            e.contains("names frame 4, but 4 frames were given (0..3)"),
            "{e}"
        );
        assert!(parse_order("a", 4).is_err());
        assert!(parse_order("", 4).is_err());
    }
}
