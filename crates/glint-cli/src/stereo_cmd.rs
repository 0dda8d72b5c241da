//! `glint stereo LEFT RIGHT -o OUT`: an anaglyph from two eyes' images,
//! as the Utah Raster Toolkit's `rlestereo` makes one
//! (`render::stereo::Anaglyph`).

use std::path::PathBuf;

use clap::Args;
use glint::formats::image::{read_image, write_image_with};
use glint::Error;

use crate::options::{AnaglyphOptions, ImageOptions};

#[derive(Args, Debug)]
pub struct StereoArgs {
    /// The left eye's image
    pub left: PathBuf,
    /// The right eye's image, the same size
    pub right: PathBuf,
    /// The anaglyph to write; its extension names the format
    #[arg(short, long)]
    pub output: PathBuf,
    #[command(flatten)]
    pub anaglyph: AnaglyphOptions,
    #[command(flatten)]
    pub image: ImageOptions,
}

pub fn run(args: &StereoArgs) -> Result<(), crate::Failure> {
    args.image.check(&args.output)?;
    let left = read_image(&args.left)?;
    let right = read_image(&args.right)?;
    let combined = args
        .anaglyph
        .anaglyph()
        .combine(&left, &right)
        .map_err(|e| {
            Error::Invalid(format!(
                "{} and {}: {e}",
                args.left.display(),
                args.right.display()
            ))
        })?;
    write_image_with(&combined, &args.output, &args.image.write_options())
        .map_err(crate::Failure::output)
}
