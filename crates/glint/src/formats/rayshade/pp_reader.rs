//! The preprocessor's engine room: the stack of files being read, the
//! reading of ordinary lines (directives are handed to `pp_directives`,
//! skipped groups are passed over keeping their line ends), and the
//! writing of the output with its offset map, expanding macro invocations
//! as they are met and reading on through the source for their arguments.

use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::pp_define::Macros;
use super::pp_lex::{self, Kind, Lexeme, UnterminatedComment};
use super::pp_macros::{Engine, Status};
use super::pp_map::{FileText, Output, Runs, SourceMap};
use super::pp_token::{Origin, PpError, Spelling, Tok};
use super::preprocess::{Limits, PreprocessOptions};
use crate::error::Error;

pub(super) const TOO_LARGE: &str = "macro expansion too large";

pub(super) fn read_text(path: &Path) -> crate::Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    // Old scenes may carry Latin-1 in comments; invalid bytes become
    // U+FFFD, harmless there and an illegal character anywhere else.
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// A file being read.
pub(super) struct Frame {
    pub(super) unit: u32,
    pub(super) text: Arc<str>,
    pub(super) pos: usize,
    /// `pos` is at the start of a line, where a directive may begin.
    pub(super) line_start: bool,
    pub(super) conds: Vec<Cond>,
    /// Canonical path, for include cycles; `None` for in-memory text.
    pub(super) key: Option<PathBuf>,
    /// Where its `#include "…"` look first.
    pub(super) dir: PathBuf,
}

/// An open `#if` group.
#[derive(Clone, Copy, Debug)]
pub(super) struct Cond {
    /// The `#` of its `#if`.
    pub(super) at: Origin,
    pub(super) what: &'static str,
    /// The enclosing group is active.
    pub(super) parent: bool,
    /// The current branch is being read.
    pub(super) active: bool,
    /// Some branch was (or, with an inactive parent, must never be) taken.
    pub(super) taken: bool,
    pub(super) seen_else: bool,
}

/// What the reader hands on from the source, in order.
#[derive(Clone, Copy, Debug)]
pub(super) enum Item {
    Tok {
        unit: u32,
        kind: Kind,
        start: usize,
        end: usize,
    },
    /// Blanks, a comment or a line end of an ordinary line.
    Space {
        unit: u32,
        kind: Kind,
        start: usize,
        end: usize,
    },
    /// A line end in a directive or skipped line, at the `\n`.
    Newline(Origin),
    /// An included file ended.
    FileEnd,
    End,
}

/// The last token written, when nothing separates it from what comes next.
pub(super) enum Last {
    None,
    Src { at: Origin, end: usize },
    Tok(Spelling),
}

pub(super) struct Pp<'o> {
    pub(super) options: &'o PreprocessOptions,
    pub(super) limits: Limits,
    pub(super) map: SourceMap,
    pub(super) out: Output,
    /// Canonical path to index in `map.texts`, so a file is read once.
    pub(super) keys: HashMap<PathBuf, usize>,
    pub(super) files: Vec<PathBuf>,
    pub(super) input_bytes: usize,
    pub(super) macros: Macros,
    pub(super) produced: usize,
    pub(super) warnings: Vec<String>,
    pub(super) stack: Vec<Frame>,
    pub(super) queued: VecDeque<Item>,
    pub(super) last: Last,
    /// An expansion was just written: the next source token may need a
    /// space to stay apart from it.
    pub(super) after_expansion: bool,
    /// The unit of the main input.
    pub(super) main: u32,
}

pub(super) fn make_tok(text: &Arc<str>, unit: u32, l: Lexeme, space: bool) -> Tok {
    Tok {
        kind: l.kind,
        text: Spelling::new(text.clone(), l.start, l.end),
        space,
        hide: None,
        at: Origin { unit, src: l.start },
        expanded: false,
    }
}

impl<'o> Pp<'o> {
    pub(super) fn new(options: &'o PreprocessOptions, limits: Limits) -> Pp<'o> {
        Pp {
            options,
            limits,
            map: SourceMap::default(),
            out: Output::default(),
            keys: HashMap::new(),
            files: Vec::new(),
            input_bytes: 0,
            macros: Macros::default(),
            produced: 0,
            warnings: Vec::new(),
            stack: Vec::new(),
            queued: VecDeque::new(),
            last: Last::None,
            after_expansion: false,
            main: 0,
        }
    }

    pub(super) fn open_main_file(&mut self, path: &Path) -> Result<(), Error> {
        let text = read_text(path)?;
        let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        let index = self.add_file(path, text, key.clone());
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        self.push_frame(index, Some(key), dir);
        self.main = self.stack.last().map_or(0, |f| f.unit);
        Ok(())
    }

    pub(super) fn open_main_text(&mut self, text: &str, name: &str, dir: &Path) {
        let file = FileText::new(name.to_string(), dir.join(name), text.to_string());
        let index = self.map.add_text(file);
        self.push_frame(index, None, dir.to_path_buf());
        self.main = self.stack.last().map_or(0, |f| f.unit);
    }

    /// The output, its map, the files read and the warnings.
    pub(super) fn finish(self) -> (String, SourceMap, Runs, Vec<PathBuf>, Vec<String>) {
        // Offsets past the end map to the end of the main input.
        let main = self.main;
        let end = Origin {
            unit: main,
            src: self.map.text(main).len(),
        };
        let (text, runs) = self.out.finish(end);
        (text, self.map, runs, self.files, self.warnings)
    }

    // --- errors -------------------------------------------------------------

    pub(super) fn error(&self, at: Origin, message: impl Into<String>) -> Error {
        let loc = self.map.location(at);
        Error::Parse {
            file: loc.file,
            line: loc.line,
            column: loc.column,
            message: message.into(),
        }
    }

    pub(super) fn pp_error(&self, e: PpError) -> Error {
        self.error(e.at, e.message)
    }

    pub(super) fn comment_error(&self, unit: u32, e: UnterminatedComment) -> Error {
        self.error(Origin { unit, src: e.0 }, "unterminated comment")
    }

    pub(super) fn warn(&mut self, at: Origin, message: impl AsRef<str>) {
        let loc = self.map.location(at);
        self.warnings
            .push(format!("{loc}: warning: {}", message.as_ref()));
    }

    pub(super) fn check_size(&self, at: Origin, expanding: bool) -> Result<(), Error> {
        if self.out.text.len() <= self.limits.output.saturating_add(self.input_bytes) {
            return Ok(());
        }
        Err(self.error(
            at,
            if expanding {
                TOO_LARGE
            } else {
                "preprocessed text too large (a file included too often?)"
            },
        ))
    }

    // --- files --------------------------------------------------------------

    pub(super) fn add_file(&mut self, path: &Path, text: String, key: PathBuf) -> usize {
        self.input_bytes += text.len();
        self.files.push(path.to_path_buf());
        let file = FileText::new(path.display().to_string(), path.to_path_buf(), text);
        let index = self.map.add_text(file);
        self.keys.insert(key, index);
        index
    }

    pub(super) fn push_frame(&mut self, text: usize, key: Option<PathBuf>, dir: PathBuf) {
        let unit = self.map.add_unit(text);
        let text = self
            .map
            .texts
            .get(text)
            .map_or_else(|| Arc::from(""), |f| f.text.clone());
        let pos = super::pp_map::bom_len(&text);
        self.stack.push(Frame {
            unit,
            text,
            pos,
            line_start: true,
            conds: Vec::new(),
            key,
            dir,
        });
    }

    // --- reading ------------------------------------------------------------

    pub(super) fn active(&self) -> bool {
        self.stack
            .last()
            .and_then(|f| f.conds.last())
            .is_none_or(|c| c.active)
    }

    /// The next item of ordinary text, after running the directives and
    /// skipping the groups on the way.
    pub(super) fn next_item(&mut self) -> Result<Item, Error> {
        loop {
            if let Some(item) = self.queued.pop_front() {
                return Ok(item);
            }
            let Some(frame) = self.stack.last_mut() else {
                return Ok(Item::End);
            };
            let unit = frame.unit;
            // At the very end there is no line left to look at, and skipping
            // one would consume nothing.
            if frame.line_start && frame.pos < frame.text.len() {
                frame.line_start = false;
                let directive = pp_lex::starts_directive(&frame.text, frame.pos);
                match directive {
                    Err(e) => return Err(self.comment_error(unit, e)),
                    Ok(true) => self.directive()?,
                    Ok(false) if !self.active() => self.skip_line()?,
                    Ok(false) => {}
                }
                continue;
            }
            let lexed = pp_lex::lex(&frame.text, frame.pos, false);
            match lexed {
                Err(e) => return Err(self.comment_error(unit, e)),
                Ok(None) => {
                    if let Some(item) = self.end_file()? {
                        return Ok(item);
                    }
                }
                Ok(Some(l)) => {
                    frame.pos = l.end;
                    let (kind, start, end) = (l.kind, l.start, l.end);
                    return Ok(match kind {
                        Kind::Newline => {
                            frame.line_start = true;
                            Item::Space {
                                unit,
                                kind,
                                start,
                                end,
                            }
                        }
                        Kind::Blank | Kind::Comment => Item::Space {
                            unit,
                            kind,
                            start,
                            end,
                        },
                        _ => Item::Tok {
                            unit,
                            kind,
                            start,
                            end,
                        },
                    });
                }
            }
        }
    }

    /// Closes the file at the top of the stack. Returns `End` for the main
    /// input; for an included file, queues its end (after a line end if it
    /// lacks one, so that its last token stays apart from the includer's
    /// next) and returns `None`.
    pub(super) fn end_file(&mut self) -> Result<Option<Item>, Error> {
        let Some(frame) = self.stack.pop() else {
            return Ok(Some(Item::End));
        };
        if let Some(c) = frame.conds.last() {
            return Err(self.error(
                c.at,
                format!(
                    "unterminated {} (no #endif before the end of the file)",
                    c.what
                ),
            ));
        }
        if self.stack.is_empty() {
            return Ok(Some(Item::End));
        }
        if !frame.text.is_empty() && !frame.text.ends_with('\n') {
            self.queued.push_back(Item::Newline(Origin {
                unit: frame.unit,
                src: frame.text.len(),
            }));
        }
        self.queued.push_back(Item::FileEnd);
        Ok(None)
    }

    /// Reads the rest of a line of a skipped group, keeping its line ends.
    pub(super) fn skip_line(&mut self) -> Result<(), Error> {
        let Some(frame) = self.stack.last_mut() else {
            return Ok(());
        };
        let unit = frame.unit;
        let line = match pp_lex::scan_line(&frame.text, frame.pos, false) {
            Ok(line) => line,
            Err(e) => return Err(self.comment_error(unit, e)),
        };
        frame.pos = line.next;
        frame.line_start = true;
        self.queued.extend(
            line.newlines
                .iter()
                .map(|&src| Item::Newline(Origin { unit, src })),
        );
        Ok(())
    }

    // --- writing ------------------------------------------------------------

    /// Copies the source text between directives, expanding macros.
    pub(super) fn run(&mut self) -> Result<(), Error> {
        loop {
            match self.next_item()? {
                Item::End => return Ok(()),
                Item::FileEnd => self.last = Last::None,
                Item::Newline(at) => self.newline(at),
                Item::Space {
                    unit,
                    kind,
                    start,
                    end,
                } => {
                    self.space(unit, kind, start, end);
                    self.last = Last::None;
                }
                Item::Tok {
                    unit,
                    kind,
                    start,
                    end,
                } => {
                    let at = Origin { unit, src: start };
                    let text = self.map.text(unit);
                    let word = text.get(start..end).unwrap_or_default();
                    if kind == Kind::Ident && self.macros.get(word).is_some() {
                        self.expand_at(unit, kind, start, end)?;
                        continue;
                    }
                    if self.after_expansion
                        && self
                            .last_text()
                            .is_some_and(|p| pp_lex::would_paste(p, word))
                    {
                        self.out.push(at, " ", false);
                    }
                    let text = self.map.text(unit);
                    self.out
                        .push(at, text.get(start..end).unwrap_or_default(), true);
                    self.last = Last::Src { at, end };
                    self.after_expansion = false;
                    self.check_size(at, false)?;
                }
            }
        }
    }

    pub(super) fn newline(&mut self, at: Origin) {
        self.out.push(at, "\n", true);
        self.last = Last::None;
    }

    /// Blanks and line ends are copied; a comment becomes a space (at its
    /// `/`) followed by the line ends inside it.
    pub(super) fn space(&mut self, unit: u32, kind: Kind, start: usize, end: usize) {
        let text = self.map.text(unit);
        let s = text.get(start..end).unwrap_or_default();
        if kind != Kind::Comment {
            self.out.push(Origin { unit, src: start }, s, true);
            return;
        }
        self.out.push(Origin { unit, src: start }, " ", true);
        for (i, b) in s.bytes().enumerate() {
            if b == b'\n' {
                self.out.push(
                    Origin {
                        unit,
                        src: start + i,
                    },
                    "\n",
                    true,
                );
            }
        }
    }

    pub(super) fn last_text(&self) -> Option<&str> {
        match &self.last {
            Last::None => None,
            Last::Src { at, end } => self.map.text(at.unit).get(at.src..*end),
            Last::Tok(s) => Some(s.as_str()),
        }
    }

    pub(super) fn emit(&mut self, tok: &Tok) -> Result<(), Error> {
        let s = tok.text.as_str();
        if tok.space || self.last_text().is_some_and(|p| pp_lex::would_paste(p, s)) {
            self.out.push(tok.at, " ", false);
        }
        self.out.push(tok.at, s, !tok.expanded);
        self.last = Last::Tok(tok.text.clone());
        self.check_size(tok.at, true)
    }

    /// Expands the macro invocation whose name is at `start..end`, reading
    /// on through the source as long as the expansion needs arguments.
    pub(super) fn expand_at(
        &mut self,
        unit: u32,
        kind: Kind,
        start: usize,
        end: usize,
    ) -> Result<(), Error> {
        let text: Arc<str> = self
            .map
            .file(unit)
            .map_or_else(|| Arc::from(""), |f| f.text.clone());
        let name = make_tok(&text, unit, Lexeme { kind, start, end }, false);
        let mut input = VecDeque::from([name]);
        let mut out = Vec::new();
        // Line ends inside the invocation, written after its expansion.
        let mut deferred = Vec::new();
        let mut at_end = false;
        loop {
            let mut engine = Engine {
                macros: &self.macros,
                limits: &self.limits.macros,
                produced: &mut self.produced,
                chunk: 4096,
            };
            let status = engine.expand(&mut input, &mut out, at_end);
            let status = status.map_err(|e| self.pp_error(e))?;
            for tok in out.drain(..) {
                self.emit(&tok)?;
            }
            match status {
                Status::Done => break,
                Status::Yield => {}
                Status::NeedMore { open } => {
                    at_end = self.pull(&mut input, open, &mut deferred)?;
                }
            }
        }
        for at in deferred {
            self.newline(at);
        }
        self.after_expansion = true;
        Ok(())
    }

    /// Appends source tokens to `input` for a pending invocation: the next
    /// token, and if it is `(`, everything up to the matching `)`; with
    /// `open` parentheses already open, up to the `)` closing them. Returns
    /// whether the input (or the current file) ended first.
    pub(super) fn pull(
        &mut self,
        input: &mut VecDeque<Tok>,
        mut open: usize,
        deferred: &mut Vec<Origin>,
    ) -> Result<bool, Error> {
        let mut space = false;
        loop {
            let item = self.next_item()?;
            match item {
                Item::End | Item::FileEnd => {
                    self.queued.push_front(item);
                    return Ok(true);
                }
                Item::Newline(at) => {
                    deferred.push(at);
                    space = true;
                }
                Item::Space {
                    unit,
                    kind,
                    start,
                    end,
                } => {
                    space = true;
                    if kind != Kind::Blank {
                        let mut newlines = Vec::new();
                        let l = Lexeme { kind, start, end };
                        pp_lex::push_newlines(self.map.text(unit), l, &mut newlines);
                        deferred.extend(newlines.into_iter().map(|src| Origin { unit, src }));
                    }
                }
                Item::Tok {
                    unit,
                    kind,
                    start,
                    end,
                } => {
                    let text = self
                        .map
                        .file(unit)
                        .map_or_else(|| Arc::from(""), |f| f.text.clone());
                    let tok = make_tok(&text, unit, Lexeme { kind, start, end }, space);
                    space = false;
                    let (opens, closes) = (tok.is("("), tok.is(")"));
                    let at = tok.at;
                    input.push_back(tok);
                    if input.len() > self.limits.macros.list {
                        return Err(self.error(at, TOO_LARGE));
                    }
                    if open == 0 && !opens {
                        return Ok(false);
                    }
                    if opens {
                        open += 1;
                    } else if closes {
                        open -= 1;
                        if open == 0 {
                            return Ok(false);
                        }
                    }
                }
            }
        }
    }

    /// Fully expands a token list that nothing follows.
    pub(super) fn expand_list(&mut self, toks: VecDeque<Tok>) -> Result<Vec<Tok>, Error> {
        let mut input = toks;
        let mut out = Vec::with_capacity(input.len());
        let mut engine = Engine {
            macros: &self.macros,
            limits: &self.limits.macros,
            produced: &mut self.produced,
            chunk: usize::MAX,
        };
        let status = engine.expand(&mut input, &mut out, true);
        status.map_err(|e| self.pp_error(e))?;
        Ok(out)
    }
}
