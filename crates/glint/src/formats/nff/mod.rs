//! NFF reader: turns the text of a Standard Procedural Databases scene into a
//! `Scene`, following `spec/nff.md` and its "glint's rules for bad input".
//!
//! The text is read as a token stream (`nff_tokens`), one entity at a time,
//! so an entity's numbers may be spread over any number of lines. Anything
//! malformed stops the read with an `Error::Parse` that points at the
//! offending token (or at the end of the file when a token is missing) and
//! says what was expected and what was found. Counts in the file are never
//! trusted for allocation. Two choices go beyond nff.md:
//! - a patch (`pp`) whose first three vertices are collinear is accepted,
//!   because the reference SPD teapot (`teapot-s1.nff`) has four such
//!   zero-area slivers at the spout tip; polygons (`p`) must not have one.
//! - a second `v` or `b` is an error rather than silently overriding the
//!   first, since the file is then ambiguous.
//!
//! One keyword goes beyond NFF: `ph`, a convex polyhedron given as planes,
//! glint's extension (docs/nff-extensions.md). `NffOptions::strict` refuses
//! it, for files that must stay readable by other NFF programs.
//!
//! This file holds the public API, the reader's top-level loop (one entity
//! per keyword; unknown keywords refused, or skipped in lenient mode) and
//! its error helpers. Numbers are read in `numbers`; the view, background,
//! lights and materials in `entities`; the objects in `objects`.

mod entities;
mod numbers;
mod objects;
mod pieces;

pub(crate) use objects::unit_normal;
#[cfg(test)]
mod tests;

use std::path::Path;

use super::nff_tokens::{Lexer, Token};
use crate::error::Error;
use crate::math::Vec3;
use crate::scene::{Scene, SceneSink, TreeBuilder};

#[derive(Clone, Debug, Default)]
pub struct NffOptions {
    /// Skip unknown keywords, and the numbers that follow them, with a
    /// warning instead of failing.
    pub lenient: bool,
    /// Plain NFF only: glint's extension `ph` is refused like an unknown
    /// keyword (and so skipped in lenient mode).
    pub strict: bool,
}

#[derive(Clone, Debug)]
pub struct NffScene {
    pub scene: Scene,
    /// `FILE:LINE:COLUMN: message` lines for what lenient mode skipped.
    pub warnings: Vec<String>,
}

/// Reads NFF `text`; `file` names it in messages and becomes `scene.name`.
/// A big text is read in pieces on every core (`pieces.rs`), with the same
/// scene, or the same error, as reading it whole.
pub fn parse(text: &str, file: &str, options: &NffOptions) -> crate::Result<NffScene> {
    pieces::parse(text, file, options)
}

/// `parse` of `text` in pieces of about `piece` bytes whatever its size:
/// for tests and the fuzzer, which hold it to `parse` on small inputs.
#[doc(hidden)]
pub fn parse_in_pieces_of(
    text: &str,
    piece: usize,
    file: &str,
    options: &NffOptions,
) -> crate::Result<NffScene> {
    pieces::parse_in_pieces(text.as_bytes(), file, options, piece)
}

/// `parse` on one thread, from the start of the text to its end.
fn parse_whole(text: &str, file: &str, options: &NffOptions) -> crate::Result<NffScene> {
    Reader::new(text, file, options).read()
}

/// Reads the NFF file at `path`, named in messages as given.
pub fn read_path(path: &Path, options: &NffOptions) -> crate::Result<NffScene> {
    let bytes = super::whole_file::read_whole(path).map_err(|e| Error::io(path, e))?;
    pieces::parse_bytes(&bytes, &path.display().to_string(), options)
}

/// `parse_whole` of `bytes`. Old files may carry Latin-1 in comments;
/// invalid bytes become U+FFFD, which is harmless in a comment and an
/// error anywhere else. Checking for valid UTF-8 first is the quicker
/// pass over a file that is (the usual case: 5 % of reading balls:6 went
/// into the lossy one).
fn parse_whole_bytes(bytes: &[u8], file: &str, options: &NffOptions) -> crate::Result<NffScene> {
    let text = match std::str::from_utf8(bytes) {
        Ok(text) => std::borrow::Cow::Borrowed(text),
        Err(_) => String::from_utf8_lossy(bytes),
    };
    parse_whole(&text, file, options)
}

const KEYWORDS: &str = "v, b, l, f, s, c, p, pp";

/// A token as messages show it: quoted, control characters escaped, and cut
/// short so that a runaway token cannot flood the terminal.
pub(crate) fn quote(text: &str) -> String {
    const LIMIT: usize = 40;
    let mut out = String::from("'");
    for (i, c) in text.chars().enumerate() {
        if i == LIMIT {
            out.push_str("...");
            break;
        }
        out.extend(c.escape_debug());
    }
    out.push('\'');
    out
}

fn show(v: Vec3) -> String {
    format!("({} {} {})", v.x, v.y, v.z)
}

struct Reader<'a> {
    lexer: Lexer<'a>,
    file: &'a str,
    lenient: bool,
    strict: bool,
    /// Where the entities go, in file order.
    builder: TreeBuilder,
    warnings: Vec<String>,
    /// Materials given so far (`f` lines).
    materials: u64,
    /// Lines of the first `v`, `b` and object, for the ordering rules.
    view_line: Option<usize>,
    background_line: Option<usize>,
    first_object_line: Option<usize>,
    /// A piece after the first of a text read in pieces (`pieces.rs`):
    /// it starts at an object, after the view, and may hold only objects
    /// and materials.
    continuation: bool,
}

type Result<T> = crate::Result<T>;

impl<'a> Reader<'a> {
    fn new(text: &'a str, file: &'a str, options: &NffOptions) -> Reader<'a> {
        Reader {
            lexer: Lexer::new(text),
            file,
            lenient: options.lenient,
            strict: options.strict,
            builder: TreeBuilder::new(file),
            warnings: Vec::new(),
            materials: 0,
            view_line: None,
            background_line: None,
            first_object_line: None,
            continuation: false,
        }
    }

    /// A reader of a piece that continues a text after its first object
    /// (`pieces.rs`). Its material 0 stands for the one current where the
    /// piece starts; its own follow.
    fn continuing(text: &'a str, file: &'a str, options: &NffOptions) -> Reader<'a> {
        let mut reader = Reader::new(text, file, options);
        reader.view_line = Some(0);
        reader.first_object_line = Some(0);
        reader.continuation = true;
        reader.builder.material(&crate::scene::Material::default());
        reader
    }

    fn read(mut self) -> Result<NffScene> {
        while let Some(keyword) = self.lexer.next_token() {
            if self.continuation && matches!(keyword.text, "v" | "b" | "l") {
                // Not for a piece: the whole text is read again, which
                // places or refuses it.
                return Err(self.error_at(&keyword, "expected an object or material".into()));
            }
            self.entity(keyword)?;
        }
        if self.view_line.is_none() {
            return Err(self.error_at_end("expected a view 'v', found end of file".into()));
        }
        Ok(NffScene {
            scene: self.builder.finish(),
            warnings: self.warnings,
        })
    }

    fn entity(&mut self, keyword: Token<'a>) -> Result<()> {
        match keyword.text {
            "v" => self.view(&keyword),
            "b" => self.background(&keyword),
            "l" => self.light(&keyword),
            "f" => self.surface(),
            "ph" if self.strict => self.unknown(&keyword),
            "s" | "c" | "p" | "pp" | "ph" => {
                self.check_object_order(&keyword)?;
                let shape = match keyword.text {
                    "s" => self.sphere()?,
                    "c" => self.cone()?,
                    "p" => self.polygon(&keyword)?,
                    "pp" => self.patch()?,
                    _ => self.polyhedron(&keyword)?,
                };
                self.push_object(shape);
                Ok(())
            }
            _ => self.unknown(&keyword),
        }
    }

    // --- errors -----------------------------------------------------------

    fn error_at(&self, token: &Token, message: String) -> Error {
        let p = self.lexer.position_of(token);
        self.error(p.line, p.column, message)
    }

    fn error_at_end(&self, message: String) -> Error {
        let p = self.lexer.end_position();
        self.error(p.line, p.column, message)
    }

    fn error(&self, line: usize, column: usize, message: String) -> Error {
        Error::Parse {
            file: self.file.to_string(),
            line,
            column,
            message,
        }
    }

    fn line_of(&self, token: &Token) -> usize {
        self.lexer.position_of(token).line
    }

    /// Not one of NFF's keywords: an error, or in lenient mode skipped
    /// together with the numbers after it. In strict mode `ph` comes here
    /// too, named as the extension it is.
    fn unknown(&mut self, token: &Token<'a>) -> Result<()> {
        if token.looks_numeric() {
            // A number where an entity should start: a count or entity that
            // took fewer numbers than were written; nothing to skip safely.
            let message = format!(
                "expected a keyword ({KEYWORDS}), found {}",
                quote(token.text)
            );
            return Err(self.error_at(token, message));
        }
        let found = if self.strict && token.text == "ph" {
            "glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses".to_string()
        } else {
            format!("unknown keyword {}", quote(token.text))
        };
        if !self.lenient {
            let message = format!("expected a keyword ({KEYWORDS}), found {found}");
            return Err(self.error_at(token, message));
        }
        let p = self.lexer.position_of(token);
        self.warnings.push(format!(
            "{}:{}:{}: skipped {found}",
            self.file, p.line, p.column
        ));
        while self.lexer.peek_token().is_some_and(|t| t.looks_numeric()) {
            self.lexer.next_token();
        }
        Ok(())
    }
}
