//! `glint info`: what a scene holds, without rendering it.

use clap::Args;

use crate::options::ReadOptions;
use crate::source;

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// NFF or Rayshade (.ray) file, - for NFF on standard input, spd:NAME[:SIZE], or glint:showcase, glint's own scene (the default)
    pub scene: Option<String>,
    #[command(flatten)]
    pub reading: ReadOptions,
}

pub fn run(args: &InfoArgs) -> Result<(), crate::Failure> {
    let loaded = source::load(args.scene.as_deref(), &args.reading.load())?;
    for w in &loaded.warnings {
        crate::source::print_warning(w);
    }
    crate::emit(&glint::scene::describe(&loaded.scene))
}
