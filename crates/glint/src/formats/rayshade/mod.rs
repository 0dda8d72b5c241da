//! The Rayshade 4 scene language (spec/rayshade.md): the preprocessor
//! (2.3; `preprocess` with its private `pp_*` helpers: lexing, the file
//! stack, directives, macro definitions and expansion, `#if` expressions,
//! and the map from output bytes to where they came from), the lexer
//! (2.4), expressions (3) and the parser (4–16), feeding a
//! `SceneBuilder`. `read_path` and `read_text` are the ways in; both give
//! the scene, the warnings (`FILE:LINE:COLUMN: warning: …`) and the lines
//! `print` statements produced (the library never prints).
//!
//! Transforms that vary with time store their value at the file's start
//! time. Since `starttime` may come after them, a file with such
//! transforms whose start time is not 0 is parsed a second time with the
//! start time known from the first pass.

mod expr;
pub(crate) mod lexer;
pub(crate) mod lights;
pub(crate) mod objects;
pub(crate) mod parser;
mod pp_define;
mod pp_directives;
mod pp_expr;
mod pp_lex;
mod pp_macros;
mod pp_map;
mod pp_reader;
mod pp_token;
pub mod preprocess;
pub(crate) mod primitives;
pub(crate) mod statements;
mod surfaces;
mod textures;
mod transforms;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_diagnostics;
#[cfg(test)]
mod tests_file_access;

use std::path::Path;

use super::load::LoadOptions;
use crate::scene::{Scene, TreeBuilder};
use preprocess::{PreprocessOptions, Preprocessed};

/// The reader's limits, which other builders of scene trees keep too.
pub use lights::{MAX_AREA_CELLS, MAX_LIGHTS};
pub use objects::MAX_GRID_CELLS;
pub use parser::MAX_NESTING;

#[derive(Debug)]
pub struct RayshadeScene {
    pub scene: Scene,
    /// `FILE:LINE:COLUMN: warning: …` lines, in the order found.
    pub warnings: Vec<String>,
    /// What `print` statements printed, one line each.
    pub messages: Vec<String>,
}

fn preprocess_options(options: &LoadOptions) -> PreprocessOptions {
    PreprocessOptions {
        defines: options.defines.clone(),
        undefines: Vec::new(),
        include_dirs: options.include_dirs.clone(),
        file_access: options.file_access.clone(),
    }
}

/// Reads the Rayshade scene at `path`; the scene is named by the path as
/// given.
pub fn read_path(path: &Path, options: &LoadOptions) -> crate::Result<RayshadeScene> {
    let pre = preprocess::preprocess_file(path, &preprocess_options(options))?;
    parse(&pre, &path.display().to_string(), options)
}

/// Reads Rayshade `text` named `name` (in messages and as the scene name),
/// as if it were a file in `dir` (for `#include` and the files it names).
pub fn read_text(
    text: &str,
    name: &str,
    dir: &Path,
    options: &LoadOptions,
) -> crate::Result<RayshadeScene> {
    let pre = preprocess::preprocess_text(text, name, dir, &preprocess_options(options))?;
    parse(&pre, name, options)
}

fn parse(pre: &Preprocessed, name: &str, options: &LoadOptions) -> crate::Result<RayshadeScene> {
    let mut time0 = 0.0;
    loop {
        let mut builder = TreeBuilder::new(name);
        let outcome = parser::Parser::new(pre, &mut builder, options.strict, time0).run()?;
        if outcome.animated && outcome.start_time != time0 && time0 == 0.0 {
            time0 = outcome.start_time;
            continue;
        }
        return Ok(RayshadeScene {
            scene: builder.finish(),
            warnings: outcome.warnings,
            messages: outcome.messages,
        });
    }
}
