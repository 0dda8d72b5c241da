//! Which frames of an animation `render` draws (Rayshade 16), and the file
//! each frame goes to: `--frame N` renders frame N to OUT; `--frames A..B`
//! renders frames A to B (both included) to OUT-AAA.EXT … OUT-BBB.EXT,
//! numbered with at least three digits. Without either, frame 0 (a still
//! scene is frame 0).

use std::path::{Path, PathBuf};

use clap::Args;

#[derive(Args, Debug)]
pub struct FrameArgs {
    /// Render frame N of an animation (time starttime + N·framelength)
    #[arg(long, value_name = "N", conflicts_with = "frames")]
    pub frame: Option<u32>,
    /// Render frames A to B (both included), each to OUT-NNN.EXT (e.g. coin-000.png); --stats-json FILE likewise
    #[arg(long, value_name = "A..B", value_parser = parse_frames, conflicts_with_all = ["checkpoint", "stereo"])]
    pub frames: Option<(u32, u32)>,
}

impl FrameArgs {
    /// The frames to render, in order.
    pub fn list(&self) -> Vec<u32> {
        match (self.frame, self.frames) {
            (_, Some((a, b))) => (a..=b).collect(),
            (Some(n), None) => vec![n],
            (None, None) => vec![0],
        }
    }

    /// Where frame `frame`'s file named `path` goes: `path` itself unless
    /// a range of frames is rendered.
    pub fn path(&self, path: &Path, frame: u32) -> PathBuf {
        match self.frames {
            None => path.to_path_buf(),
            Some((_, last)) => {
                let digits = last.to_string().len().max(3);
                suffixed(path, &format!("{frame:0digits$}"))
            }
        }
    }
}

/// `dir/name.ext` becomes `dir/name-SUFFIX.ext`.
pub fn suffixed(path: &Path, suffix: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = match path.extension() {
        Some(ext) => format!("{stem}-{suffix}.{}", ext.to_string_lossy()),
        None => format!("{stem}-{suffix}"),
    };
    path.with_file_name(name)
}

/// `A..B` with A ≤ B, whole numbers; at most a million frames.
fn parse_frames(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("'{s}' is not a range of frames (expected A..B, e.g. 0..31)");
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let (a, b): (u32, u32) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if a > b {
        return Err(format!("'{s}': the first frame comes after the last"));
    }
    if b - a >= 1_000_000 {
        return Err(format!("'{s}' is more than a million frames"));
    }
    Ok((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_inclusive_and_checked() {
        assert_eq!(parse_frames("0..31"), Ok((0, 31)));
        assert_eq!(parse_frames(" 4 .. 4"), Ok((4, 4)));
        assert!(parse_frames("5..2").unwrap_err().contains("comes after"));
        assert!(parse_frames("0-3").is_err());
        assert!(parse_frames("a..3").is_err());
    }

    #[test]
    fn frames_of_a_range_are_numbered_with_at_least_three_digits() {
        let f = FrameArgs {
            frame: None,
            frames: Some((0, 31)),
        };
        assert_eq!(f.list().len(), 32);
        assert_eq!(
            f.path(Path::new("out/coin.png"), 7),
            Path::new("out/coin-007.png")
        );
        let f = FrameArgs {
            frame: None,
            frames: Some((998, 1002)),
        };
        assert_eq!(f.path(Path::new("c.png"), 999), Path::new("c-0999.png"));
        let one = FrameArgs {
            frame: Some(3),
            frames: None,
        };
        assert_eq!(
            (one.list(), one.path(Path::new("c.png"), 3)),
            (vec![3], "c.png".into())
        );
    }
}
