//! `glint gen`: writes a Standard Procedural Database as NFF, streamed
//! entity by entity, so that even balls at size 7 (5.4 million spheres)
//! never sits in memory as text or as a scene.
//!
//! By default the text is the original programs' own, byte for byte (C's
//! `%g`: six significant digits); `--precise` prints glint's `f32` values in
//! full instead (the shortest text that reads back to the same `f32`).

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use glint::formats::atomic::write_atomically_with;
use glint::formats::nff_write::NffStream;
use glint::spd::{GenOptions, Generator, OriginalNffStream};
use glint::Error;

use crate::Failure;

#[derive(Args, Debug)]
pub struct GenArgs {
    /// Database name (see --list)
    #[arg(required_unless_present = "list")]
    pub name: Option<String>,
    /// Size factor, with each database's own meaning and default
    #[arg(short, long)]
    pub size: Option<u32>,
    /// Output file (default: standard output)
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Write curved primitives as polygonal patches, as the originals' -t mode does
    #[arg(short, long)]
    pub tessellate: bool,
    /// Print every number at glint's full f32 precision, not as the originals do
    /// (C's %g, six significant digits: by default their files byte for byte)
    #[arg(long)]
    pub precise: bool,
    /// Seeded databases (jitter): the size of each object (0.2 sparse, 1 dense)
    #[arg(long)]
    pub scale: Option<f64>,
    /// Seeded databases (jitter): the seed of their random numbers
    #[arg(long)]
    pub seed: Option<u64>,
    /// List the databases with their default size and primitive count
    #[arg(long)]
    pub list: bool,
}

pub fn run(args: &GenArgs) -> Result<(), Failure> {
    if args.list {
        let mut text = String::new();
        outln!(
            text,
            "{:<10} {:>5} {:>11}  description",
            "name",
            "size",
            "primitives"
        );
        for g in glint::spd::generators().iter().chain(glint::spd::extras()) {
            outln!(
                text,
                "{:<10} {:>5} {:>11}  {}",
                g.name,
                g.default_size,
                g.primitive_count(g.default_size),
                g.description
            );
        }
        return crate::emit(&text);
    }
    let name = args.name.as_deref().unwrap_or_default();
    let (generator, mut options) = glint::formats::load::generator(name)?;
    if let Some(size) = args.size {
        options.size = size;
    }
    options.tessellate = args.tessellate;
    if (args.scale.is_some() || args.seed.is_some()) && !generator.seeded {
        return Err(Error::Invalid(format!(
            "{}: --scale and --seed apply only to seeded databases (jitter)",
            generator.name
        ))
        .into());
    }
    options.scale = args.scale.unwrap_or(options.scale);
    options.seed = args.seed.unwrap_or(options.seed);
    // Refuse a bad size before creating any file.
    generator.primitive_counts(&options)?;
    match &args.output {
        Some(path) => write_atomically_with(path, |file| {
            write_database(generator, &options, args.precise, file)
                .map_err(std::io::Error::other)?
                .map(|_| ())
        })
        .map_err(Failure::output),
        None => {
            let stdout = std::io::stdout().lock();
            match write_database(generator, &options, args.precise, stdout)?
                .and_then(|mut out| out.flush())
            {
                Ok(()) => Ok(()),
                // A reader that stopped early (`| head`) is not our failure.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
                Err(e) => Err(Failure::output(Error::io("<stdout>", e))),
            }
        }
    }
}

/// Streams the database to `out`, in the originals' text or, `precise`, at
/// glint's precision. The outer error is the generator's (a bad option), the
/// inner one the writer's.
fn write_database<W: Write>(
    generator: &Generator,
    options: &GenOptions,
    precise: bool,
    out: W,
) -> Result<std::io::Result<W>, Error> {
    if precise {
        let mut stream = NffStream::new(out);
        generator.emit(options, &mut stream)?;
        Ok(stream.finish())
    } else {
        let mut stream = OriginalNffStream::new(out);
        generator.emit_original(options, &mut stream)?;
        Ok(stream.finish())
    }
}
