//! The built-in C-style preprocessor that Rayshade scenes go through before
//! they are parsed (spec 2.3), and the map from its output back to the
//! source for messages.
//!
//! It is ANSI-like: `#include "…"` (the including file's directory, then
//! the `-I` directories) and `<…>` (the `-I` directories only), object-like
//! and function-like `#define` with `#` and `##`, `#undef`, `#if`/`#ifdef`/
//! `#ifndef`/`#elif`/`#else`/`#endif`, `#error`, `#warning`, `#line` and
//! line markers (`# 12 "file"`, honoured: later positions report that line
//! and file; `""` is `<stdin>`), and `#pragma` (ignored). Directives are
//! recognised only where `#` is the first thing on a line other than blanks
//! and comments, and backslash-newline continues them; in ordinary lines a
//! backslash is left alone. `/* */` and `//` comments become one space,
//! keeping the line ends inside them; text in double quotes is neither
//! expanded nor searched for comments. Tokens follow C, not Rayshade, so
//! `planet` in `planet.map` is an identifier that a macro `planet` replaces
//! (as `cpp` does), and pp-numbers such as `1e5` are never split. Where an
//! expansion would glue two tokens into one (`ONE.5` with `ONE` = `1`), a
//! space goes between them. Not supported: variadic macros, character
//! constants, `__FILE__`/`__LINE__`, unsigned arithmetic in `#if`, splices
//! outside directives. Including a file that is already being included is
//! an error even when a guard would stop the recursion.
//!
//! The output keeps source text byte for byte wherever no macro is
//! expanded (CR LF included), and each directive or skipped line leaves
//! its line ends, so lines still count; the offset map (`pp_map`) gives the
//! exact origin of every byte anyway.
//!
//! Hostile input is bounded, each bound an `Error::Parse` at the place it
//! is met: `#include` nested more than 64 deep; "macro expansion too
//! large" for expansion nested more than 1000 deep (macros within macros,
//! or invocations within arguments), output more than 256 MiB beyond the
//! size of the files read, more than 2^20 tokens pending at once or 2^25
//! produced in all (these two also catch blowups in `#if`, which writes
//! nothing); `#if` expressions nested more than 256 deep. Nothing recurses
//! deeper than that last bound, so small thread stacks are safe.

use std::path::{Path, PathBuf};

use super::pp_macros;
pub use super::pp_map::Location;
use super::pp_map::{Runs, SourceMap};
use super::pp_reader::Pp;
use crate::error::Error;
use crate::formats::file_access::FileAccess;

#[derive(Clone, Debug, Default)]
pub struct PreprocessOptions {
    /// `-D NAME[=VALUE]`, in order; VALUE defaults to "1" (see `define`).
    /// NAME may carry a parameter list: `("SQ(x)", "x*x")`.
    pub defines: Vec<(String, String)>,
    /// `-U NAME`, applied after all `defines`.
    pub undefines: Vec<String>,
    /// `-I DIR`, searched after the including file's directory.
    pub include_dirs: Vec<PathBuf>,
    /// Which files `#include` (and, through `Preprocessed::may_open`, the
    /// parser) may open; others are not found.
    pub file_access: FileAccess,
}

impl PreprocessOptions {
    /// Adds a `-D` argument written `NAME` or `NAME=VALUE`.
    pub fn define(&mut self, arg: &str) {
        let (name, value) = arg.split_once('=').unwrap_or((arg, "1"));
        self.defines.push((name.to_string(), value.to_string()));
    }

    /// Adds the options in `args`, a string of C preprocessor arguments as
    /// Rayshade's `-P` takes them: `-DNAME[=VALUE]`, `-UNAME`, `-IDIR`,
    /// each also with a space after the letter.
    pub fn add_cpp_args(&mut self, args: &str) -> crate::Result<()> {
        let mut words = args.split_whitespace();
        while let Some(word) = words.next() {
            let flag = word.get(..2).unwrap_or(word);
            if !matches!(flag, "-D" | "-U" | "-I") {
                return Err(Error::Invalid(format!(
                    "unsupported preprocessor option '{word}' (use -D, -U or -I)"
                )));
            }
            let value = match word.get(2..).filter(|v| !v.is_empty()) {
                Some(v) => v,
                None => words.next().ok_or_else(|| {
                    Error::Invalid(format!("preprocessor option {flag} needs a value"))
                })?,
            };
            match flag {
                "-D" => self.define(value),
                "-U" => self.undefines.push(value.to_string()),
                _ => self.include_dirs.push(PathBuf::from(value)),
            }
        }
        Ok(())
    }
}

/// The preprocessed text and where each of its bytes came from.
#[derive(Clone, Debug)]
pub struct Preprocessed {
    pub text: String,
    map: SourceMap,
    runs: Runs,
    files: Vec<PathBuf>,
    warnings: Vec<String>,
    file_access: FileAccess,
}

impl Preprocessed {
    /// The source position of byte `offset` of `text`: for text copied from
    /// a file, exactly its file, line and column; for text produced by a
    /// macro expansion, the position of the macro name where it was invoked
    /// (the outermost one, in the source). Offsets at or past the end give
    /// the end of the main input.
    pub fn locate(&self, offset: usize) -> Location {
        self.map.location(self.runs.origin(offset))
    }

    /// Every file that was read from disk, in the order first read (text
    /// given to `preprocess_text` is not among them).
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// The file that contains byte `offset` (for resolving relative file
    /// names the scene mentions). For the text given to `preprocess_text`
    /// it is `dir` joined with `name`, so that its parent is `dir`.
    pub fn file_of(&self, offset: usize) -> &Path {
        self.map
            .file(self.runs.origin(offset).unit)
            .map_or(Path::new(""), |f| &f.path)
    }

    /// Whether the text may make its reader open `path` (the options'
    /// `file_access`).
    pub fn may_open(&self, path: &Path) -> bool {
        self.file_access.allows(path)
    }

    /// Warnings (e.g. a redefined macro), as "FILE:LINE:COLUMN: warning: …"
    /// strings.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// An `Error::Parse` at byte `offset`, for readers of the text.
    pub fn error_at(&self, offset: usize, message: impl Into<String>) -> Error {
        let loc = self.locate(offset);
        Error::Parse {
            file: loc.file,
            line: loc.line,
            column: loc.column,
            message: message.into(),
        }
    }
}

/// Preprocesses the file at `path` (read from disk, includes resolved
/// relative to it). Messages name it as `path` displays.
pub fn preprocess_file(path: &Path, options: &PreprocessOptions) -> crate::Result<Preprocessed> {
    run(Input::File(path), options, LIMITS)
}

/// Preprocesses `text` already in memory, named `name` in messages;
/// relative includes are looked up in `dir` (the current directory for
/// standard input).
pub fn preprocess_text(
    text: &str,
    name: &str,
    dir: &Path,
    options: &PreprocessOptions,
) -> crate::Result<Preprocessed> {
    run(Input::Text { text, name, dir }, options, LIMITS)
}

pub(super) enum Input<'a> {
    File(&'a Path),
    Text {
        text: &'a str,
        name: &'a str,
        dir: &'a Path,
    },
}

/// Bounds that keep hostile input from exhausting time, memory or stack.
#[derive(Clone, Copy, Debug)]
pub(super) struct Limits {
    pub include_depth: usize,
    /// Output bytes allowed beyond the size of the files read.
    pub output: usize,
    pub macros: pp_macros::Limits,
}

const LIMITS: Limits = Limits {
    include_depth: 64,
    output: 256 << 20,
    macros: pp_macros::Limits {
        nesting: 1000,
        list: 1 << 20,
        tokens: 32 << 20,
    },
};

fn run(input: Input, options: &PreprocessOptions, limits: Limits) -> crate::Result<Preprocessed> {
    let mut pp = Pp::new(options, limits);
    pp.command_line()?;
    match input {
        Input::File(path) => pp.open_main_file(path)?,
        Input::Text { text, name, dir } => pp.open_main_text(text, name, dir),
    }
    pp.run()?;
    let (text, map, runs, files, warnings) = pp.finish();
    Ok(Preprocessed {
        text,
        map,
        runs,
        files,
        warnings,
        file_access: options.file_access.clone(),
    })
}

#[cfg(test)]
#[path = "preprocess_tests.rs"]
mod tests;
