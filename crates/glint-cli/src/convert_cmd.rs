//! `glint convert IN OUT`: one image to another format, both chosen by
//! their extensions (`formats::image`). Float formats keep their values;
//! integer formats clamp and quantise on the way out.

use std::path::PathBuf;

use clap::Args;
use glint::formats::image::{read_image, write_image_with};

use crate::options::ImageOptions;

#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The image to read (.png, .ppm, .pgm, .pfm, .exr, .rle)
    pub input: PathBuf,
    /// The image to write; its extension names the format
    pub output: PathBuf,
    #[command(flatten)]
    pub image: ImageOptions,
}

pub fn run(args: &ConvertArgs) -> Result<(), crate::Failure> {
    args.image.check(&args.output)?;
    let image = read_image(&args.input)?;
    write_image_with(&image, &args.output, &args.image.write_options())
        .map_err(crate::Failure::output)
}
