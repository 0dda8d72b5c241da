//! `glint gen`: writes a Standard Procedural Database as NFF, streamed
//! entity by entity, so that even balls at size 7 (5.4 million spheres)
//! never sits in memory as text or as a scene.
//!
//! By default the text is the original programs' own, byte for byte (C's
//! `%g`: six significant digits); `--precise` prints glint's `f32` values in
//! full instead (the shortest text that reads back to the same `f32`).
//!
//! `--format off|obj|ply|ply-binary` (or an output name ending in `.off`,
//! `.obj` or `.ply`) writes the database's polygons and patches as a mesh
//! instead (`formats::mesh_write`), built in memory; OBJ writes its MTL
//! beside it, OUT with the extension `.mtl`.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use glint::formats::atomic::{write_atomically, write_atomically_with};
use glint::formats::mesh_write::{self, MeshFormat};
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
    /// Output format: nff, off, obj (and its .mtl beside it), ply (ASCII) or
    /// ply-binary (little-endian); default: by the extension of -o, else nff.
    /// Meshes hold polygons and patches only, every number in full
    #[arg(long, value_name = "FORMAT", value_parser = parse_format)]
    pub format: Option<OutFormat>,
}

/// What `gen` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutFormat {
    Nff,
    Mesh(MeshFormat),
}

fn parse_format(s: &str) -> Result<OutFormat, String> {
    Ok(match s {
        "nff" => OutFormat::Nff,
        "off" => OutFormat::Mesh(MeshFormat::Off),
        "obj" => OutFormat::Mesh(MeshFormat::Obj),
        "ply" => OutFormat::Mesh(MeshFormat::PlyAscii),
        "ply-binary" => OutFormat::Mesh(MeshFormat::PlyBinary),
        _ => {
            return Err(format!(
                "'{s}' is not one of nff, off, obj, ply, ply-binary"
            ))
        }
    })
}

/// The format `--format` names, else the one the output's extension says.
fn out_format(args: &GenArgs) -> OutFormat {
    if let Some(f) = args.format {
        return f;
    }
    let extension = args
        .output
        .as_ref()
        .and_then(|p| p.extension())
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match extension.as_deref() {
        Some("off") => OutFormat::Mesh(MeshFormat::Off),
        Some("obj") => OutFormat::Mesh(MeshFormat::Obj),
        Some("ply") => OutFormat::Mesh(MeshFormat::PlyAscii),
        _ => OutFormat::Nff,
    }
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
    if let OutFormat::Mesh(format) = out_format(args) {
        return write_mesh(generator, &options, format, args.output.as_deref());
    }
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

/// The database as a mesh, to `output` (and its `.mtl` for OBJ) or to
/// standard output.
fn write_mesh(
    generator: &Generator,
    options: &GenOptions,
    format: MeshFormat,
    output: Option<&std::path::Path>,
) -> Result<(), Failure> {
    let scene = generator.generate(options)?;
    let mesh_error = |e: std::io::Error| Error::Invalid(format!("{}: {e}", generator.name));
    let mtl_path = output.map(|p| p.with_extension("mtl"));
    let mtl_name = mtl_path
        .as_ref()
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if format == MeshFormat::Obj && output.is_none() {
        return Err(Error::Invalid(
            "--format obj writes two files (OUT.obj and OUT.mtl): give -o OUT.obj".into(),
        )
        .into());
    }
    let (mut text, mut mtl) = (Vec::new(), Vec::new());
    mesh_write::write(&scene, format, &mtl_name, &mut text, &mut mtl).map_err(mesh_error)?;
    match output {
        Some(path) => {
            if let (MeshFormat::Obj, Some(mtl_path)) = (format, &mtl_path) {
                write_atomically(mtl_path, &mtl).map_err(Failure::output)?;
            }
            write_atomically(path, &text).map_err(Failure::output)
        }
        None => crate::emit_bytes(&text),
    }
}
