//! The options of `render` that choose what is drawn and how much of it:
//! the render mode, a crop of the image, and a checkpoint to resume from.
//! Kept apart from the tracing options that `bench` shares.

use std::path::PathBuf;

use clap::Args;
use glint::render::{checkpoint, CheckpointSpec, RenderMode};
use glint::{RenderSettings, Scene, Window};

#[derive(Args, Debug)]
pub struct ModeArgs {
    /// Rendering technique: full, no-shadows (no shadow rays), quick (brightest light, no secondary rays), hidden-line (visible edges, white on black) or wireframe (every edge projected, no rays)
    #[arg(long, default_value = "full", value_parser = parse_mode)]
    pub mode: RenderMode,
    /// Render only the pixels [X0, X1) x [Y0, Y1) of the image (top-left inclusive, bottom-right exclusive), exactly as the full image has them
    #[arg(long, value_name = "X0,Y0,X1,Y1", value_parser = parse_crop)]
    pub crop: Option<Window>,
    /// Save finished tiles to FILE as the render goes (removed once the image is written); not with --stereo
    #[arg(long, value_name = "FILE", conflicts_with = "stereo")]
    pub checkpoint: Option<PathBuf>,
    /// Continue from the --checkpoint file: render only the tiles it lacks
    #[arg(long, requires = "checkpoint")]
    pub resume: bool,
}

impl ModeArgs {
    /// The window to render, refused unless it lies in the image.
    pub fn window(&self, settings: &RenderSettings) -> glint::Result<Option<Window>> {
        let Some(w) = self.crop else { return Ok(None) };
        w.check_inside(settings.width, settings.height)
            .map_err(|_| {
                glint::Error::Invalid(format!(
                    "--crop {},{},{},{} is not inside the {} x {} image",
                    w.x0, w.y0, w.x1, w.y1, settings.width, settings.height
                ))
            })?;
        Ok(Some(w))
    }

    /// The checkpoint of this render, fingerprinting the scene as read
    /// (before preparing releases its tree) and the scheme.
    pub fn checkpoint(&self, scene: &Scene, scheme: String) -> Option<CheckpointSpec> {
        let path = self.checkpoint.clone()?;
        Some(CheckpointSpec {
            path,
            resume: self.resume,
            scene: checkpoint::scene_key(scene),
            scheme,
        })
    }
}

fn parse_mode(s: &str) -> Result<RenderMode, String> {
    s.parse().map_err(|e: glint::Error| e.to_string())
}

/// Four whole numbers, the rectangle not empty.
fn parse_crop(s: &str) -> Result<Window, String> {
    let numbers: Option<Vec<u32>> = s.split(',').map(|p| p.trim().parse().ok()).collect();
    match numbers.as_deref() {
        Some(&[x0, y0, x1, y1]) if x0 < x1 && y0 < y1 => Ok(Window { x0, y0, x1, y1 }),
        Some(&[_, _, _, _]) => Err(format!(
            "'{s}' is an empty crop (X0 < X1 and Y0 < Y1: the corner X1,Y1 is outside the crop)"
        )),
        _ => Err(format!(
            "'{s}' is not a crop (expected X0,Y0,X1,Y1, whole numbers from 0)"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crops_are_four_numbers_enclosing_something() {
        assert_eq!(
            parse_crop("1, 2,30,40"),
            Ok(Window {
                x0: 1,
                y0: 2,
                x1: 30,
                y1: 40
            })
        );
        for bad in [
            "",
            "1,2,3",
            "1,2,3,4,5",
            "3,0,3,5",
            "0,5,4,2",
            "-1,0,4,4",
            "a,b,c,d",
        ] {
            assert!(parse_crop(bad).is_err(), "{bad}");
        }
    }
}
