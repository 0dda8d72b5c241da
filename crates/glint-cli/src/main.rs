//! The `glint` command: subcommands over the library, a progress bar, and
//! exit codes: 0 success, 2 bad input (unreadable or malformed scene, bad
//! option), 1 any other failure (e.g. the output cannot be written).

/// Appends a formatted line to a `String` (formatting into memory cannot
/// fail); commands collect their output and hand it to `emit`.
macro_rules! outln {
    ($out:expr) => {
        $out.push('\n')
    };
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

mod animate_cmd;
mod bench_cmd;
mod compare_cmd;
mod convert_cmd;
mod dask_render;
mod frame_args;
mod gen_cmd;
mod info_cmd;
mod mode_args;
mod options;
mod progress;
mod render_cmd;
mod source;
mod stereo_cmd;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser, Debug)]
#[command(
    name = "glint",
    version,
    about = "A fast ray tracer for NFF, SPD and Rayshade scenes"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Render a scene to an image
    // Boxed: its options outweigh every other command's many times over.
    Render(Box<render_cmd::RenderArgs>),
    /// Write a Standard Procedural Database as NFF, or its polygons as a mesh (OFF, OBJ, PLY)
    Gen(gen_cmd::GenArgs),
    /// Time scenes and print a table
    Bench(bench_cmd::BenchArgs),
    /// Print what a scene holds: primitives, bounds, camera, lights, materials
    Info(info_cmd::InfoArgs),
    /// Convert an image to another format (.png, .ppm, .pgm, .pfm, .exr, .rle)
    Convert(convert_cmd::ConvertArgs),
    /// Compare two images of one size: PSNR, largest difference, background mask agreement
    Compare(compare_cmd::CompareArgs),
    /// Combine a left and a right eye's images into an anaglyph
    Stereo(stereo_cmd::StereoArgs),
    /// Play frames back as one animated GIF or PNG
    Animate(animate_cmd::AnimateArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Render(a) => render_cmd::run(a),
        Command::Gen(a) => gen_cmd::run(a),
        Command::Bench(a) => bench_cmd::run(a),
        Command::Info(a) => info_cmd::run(a),
        Command::Convert(a) => convert_cmd::run(a),
        Command::Compare(a) => compare_cmd::run(a),
        Command::Stereo(a) => stereo_cmd::run(a),
        Command::Animate(a) => animate_cmd::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("{}", failure.error);
            ExitCode::from(failure.code)
        }
    }
}

/// Writes a command's output to standard output. A reader that stopped
/// early (`glint info | head`) is not a failure.
pub fn emit(text: &str) -> Result<(), Failure> {
    emit_bytes(text.as_bytes())
}

/// `emit` for bytes (binary PLY).
pub fn emit_bytes(bytes: &[u8]) -> Result<(), Failure> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout.write_all(bytes).and_then(|()| stdout.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::output(glint::Error::io("<stdout>", e))),
    }
}

/// An error and the exit status it earns.
pub struct Failure {
    pub error: glint::Error,
    pub code: u8,
}

impl Failure {
    /// Writing an output failed: status 1.
    pub fn output(error: glint::Error) -> Failure {
        Failure { error, code: 1 }
    }
}

/// Anything the library reports while reading or preparing is bad input.
impl From<glint::Error> for Failure {
    fn from(error: glint::Error) -> Failure {
        Failure { error, code: 2 }
    }
}
