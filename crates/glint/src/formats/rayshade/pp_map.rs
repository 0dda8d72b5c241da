//! The offset map: where each byte of the preprocessed text came from.
//!
//! Output is built by appending pieces, each either copied from a source
//! unit (one reading of one file) or produced by a macro expansion. A *run*
//! records where a stretch of output starts, its unit and source offset,
//! and whether it is copied (byte `k` of the run is source byte `src + k`)
//! or fixed (every byte maps to `src`, the invoking macro name). Adjacent
//! copies that are contiguous in the source extend the same run, so a file
//! with no macros or comments is a single run. `locate` binary-searches the
//! runs, then the unit's line table and `#line` marks.

use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use super::pp_token::Origin;

/// Where a byte of the preprocessed text came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    pub file: String,
    /// 1-based.
    pub line: usize,
    /// 1-based, counting characters.
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

/// The text of one file, shared by every unit that reads it.
#[derive(Clone, Debug)]
pub(super) struct FileText {
    /// The name messages give it.
    pub name: String,
    /// What `file_of` answers for it.
    pub path: PathBuf,
    pub text: Arc<str>,
    /// Offset of the first byte of each line (after a byte order mark on
    /// the first).
    line_starts: Vec<usize>,
}

impl FileText {
    pub fn new(name: String, path: PathBuf, text: String) -> FileText {
        let mut line_starts = vec![bom_len(&text)];
        line_starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        FileText {
            name,
            path,
            text: text.into(),
            line_starts,
        }
    }

    /// 0-based line of byte `src`.
    fn line_index(&self, src: usize) -> usize {
        self.line_starts
            .partition_point(|&s| s <= src)
            .saturating_sub(1)
    }
}

/// Length of a UTF-8 byte order mark at the start of `text`, which is
/// skipped as if absent.
pub(super) fn bom_len(text: &str) -> usize {
    if text.starts_with('\u{feff}') {
        '\u{feff}'.len_utf8()
    } else {
        0
    }
}

/// A `#line` directive: the line starting at `offset` is numbered `line`
/// and, when `name` is set, belongs to that file name.
#[derive(Clone, Debug)]
pub(super) struct LineMark {
    pub offset: usize,
    pub line: usize,
    pub name: Option<Arc<str>>,
}

/// One reading of a file: its text and the `#line` marks met in it (which
/// can differ between readings, under different conditionals).
#[derive(Clone, Debug)]
pub(super) struct Unit {
    pub text: usize,
    pub marks: Vec<LineMark>,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct Run {
    /// First output byte of the run.
    out: usize,
    src: usize,
    unit: u32,
    copied: bool,
}

/// The files and units behind a preprocessed text.
#[derive(Clone, Debug, Default)]
pub(super) struct SourceMap {
    pub texts: Vec<FileText>,
    pub units: Vec<Unit>,
}

impl SourceMap {
    pub fn add_text(&mut self, text: FileText) -> usize {
        self.texts.push(text);
        self.texts.len() - 1
    }

    pub fn add_unit(&mut self, text: usize) -> u32 {
        self.units.push(Unit {
            text,
            marks: Vec::new(),
        });
        (self.units.len() - 1) as u32
    }

    pub fn file(&self, unit: u32) -> Option<&FileText> {
        let u = self.units.get(unit as usize)?;
        self.texts.get(u.text)
    }

    /// The text of `unit` (empty for an unknown unit).
    pub fn text(&self, unit: u32) -> &str {
        self.file(unit).map_or("", |f| &f.text)
    }

    pub fn location(&self, at: Origin) -> Location {
        let (Some(u), Some(t)) = (self.units.get(at.unit as usize), self.file(at.unit)) else {
            return Location {
                file: String::new(),
                line: 1,
                column: 1,
            };
        };
        let li = t.line_index(at.src);
        let line_start = t.line_starts.get(li).copied().unwrap_or(0);
        let bytes = t.text.as_bytes();
        let before = bytes
            .get(line_start..at.src.min(bytes.len()))
            .unwrap_or_default();
        // Columns count characters: UTF-8 continuation bytes do not start one.
        let column = before.iter().filter(|&&b| b & 0xC0 != 0x80).count() + 1;
        let k = u.marks.partition_point(|m| m.offset <= at.src);
        match k.checked_sub(1).and_then(|i| u.marks.get(i)) {
            Some(m) => Location {
                file: m.name.as_deref().unwrap_or(&t.name).to_string(),
                line: m
                    .line
                    .saturating_add(li.saturating_sub(t.line_index(m.offset))),
                column,
            },
            None => Location {
                file: t.name.clone(),
                line: li + 1,
                column,
            },
        }
    }
}

/// The preprocessed text being built, with its runs.
#[derive(Debug, Default)]
pub(super) struct Output {
    pub text: String,
    runs: Vec<Run>,
}

impl Output {
    /// Appends `s`: with `copied`, the source text of `at.unit` starting at
    /// `at.src`; otherwise text that maps as a whole to `at`.
    pub fn push(&mut self, at: Origin, s: &str, copied: bool) {
        if s.is_empty() {
            return;
        }
        let out = self.text.len();
        let extends = self.runs.last().is_some_and(|r| {
            r.unit == at.unit
                && r.copied == copied
                && if copied {
                    r.src + (out - r.out) == at.src
                } else {
                    r.src == at.src
                }
        });
        if !extends {
            self.runs.push(Run {
                out,
                src: at.src,
                unit: at.unit,
                copied,
            });
        }
        self.text.push_str(s);
    }

    /// Ends the output: offsets at or past its end map to `end`.
    pub fn finish(mut self, end: Origin) -> (String, Runs) {
        self.runs.push(Run {
            out: self.text.len(),
            src: end.src,
            unit: end.unit,
            copied: false,
        });
        (self.text, Runs(self.runs))
    }
}

/// The runs of a finished output; never empty.
#[derive(Clone, Debug)]
pub(super) struct Runs(Vec<Run>);

impl Runs {
    /// The source of output byte `offset`.
    pub fn origin(&self, offset: usize) -> Origin {
        let i = self
            .0
            .partition_point(|r| r.out <= offset)
            .saturating_sub(1);
        match self.0.get(i) {
            Some(r) if r.copied => Origin {
                unit: r.unit,
                src: r.src + offset.saturating_sub(r.out),
            },
            Some(r) => Origin {
                unit: r.unit,
                src: r.src,
            },
            None => Origin { unit: 0, src: 0 },
        }
    }

    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.0.len()
    }
}
