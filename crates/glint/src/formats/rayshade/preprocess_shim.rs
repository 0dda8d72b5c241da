//! A stand-in for the built-in preprocessor (spec 2.3) that is being
//! written on another branch, with the same interface, so that the reader
//! can be developed and tested before it lands: `#include "…"` (relative to
//! the including file, then the include directories), object-like and
//! function-like `#define`, `#undef`, `#ifdef`/`#ifndef`/`#else`/`#endif`.
//! Positions are exact for lines without macro expansions. To be deleted
//! when the real `preprocess.rs` is merged.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::error::Error;

#[derive(Clone, Debug, Default)]
pub struct PreprocessOptions {
    pub defines: Vec<(String, String)>,
    pub undefines: Vec<String>,
    pub include_dirs: Vec<PathBuf>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    pub file: String,
    pub line: usize,
    pub column: usize,
}

/// One output line: where it starts in the text and where it came from.
#[derive(Clone, Debug)]
struct LineOrigin {
    offset: usize,
    file: usize,
    line: usize,
}

#[derive(Clone, Debug)]
pub struct Preprocessed {
    pub text: String,
    files: Vec<(String, PathBuf)>,
    lines: Vec<LineOrigin>,
    warnings: Vec<String>,
}

impl Preprocessed {
    pub fn locate(&self, offset: usize) -> Location {
        let i = self
            .lines
            .partition_point(|l| l.offset <= offset)
            .saturating_sub(1);
        match self.lines.get(i) {
            Some(l) => Location {
                file: self.files[l.file].0.clone(),
                line: l.line,
                column: offset.saturating_sub(l.offset) + 1,
            },
            None => Location {
                file: self.files.first().map(|f| f.0.clone()).unwrap_or_default(),
                line: 1,
                column: 1,
            },
        }
    }

    pub fn file_of(&self, offset: usize) -> &Path {
        let i = self
            .lines
            .partition_point(|l| l.offset <= offset)
            .saturating_sub(1);
        let f = self.lines.get(i).map_or(0, |l| l.file);
        self.files.get(f).map_or(Path::new(""), |f| f.1.as_path())
    }

    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

#[derive(Clone, Debug)]
struct Macro {
    params: Option<Vec<String>>,
    body: String,
}

struct State {
    out: Preprocessed,
    macros: HashMap<String, Macro>,
    include_dirs: Vec<PathBuf>,
    depth: usize,
}

pub fn preprocess_file(path: &Path, options: &PreprocessOptions) -> crate::Result<Preprocessed> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    let name = path.display().to_string();
    let dir = path.parent().unwrap_or(Path::new(""));
    run(&text, &name, path.to_path_buf(), dir, options)
}

pub fn preprocess_text(
    text: &str,
    name: &str,
    dir: &Path,
    options: &PreprocessOptions,
) -> crate::Result<Preprocessed> {
    run(text, name, dir.join(name), dir, options)
}

fn run(
    text: &str,
    name: &str,
    path: PathBuf,
    dir: &Path,
    options: &PreprocessOptions,
) -> crate::Result<Preprocessed> {
    let mut s = State {
        out: Preprocessed {
            text: String::new(),
            files: Vec::new(),
            lines: Vec::new(),
            warnings: Vec::new(),
        },
        macros: HashMap::new(),
        include_dirs: options.include_dirs.clone(),
        depth: 0,
    };
    for (k, v) in &options.defines {
        s.macros.insert(
            k.clone(),
            Macro {
                params: None,
                body: v.clone(),
            },
        );
    }
    for k in &options.undefines {
        s.macros.remove(k);
    }
    s.file(text, name, path, dir)?;
    Ok(s.out)
}

fn ident_end(b: &[u8], i: usize) -> usize {
    let mut j = i;
    while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
        j += 1;
    }
    j
}

impl State {
    fn file(&mut self, text: &str, name: &str, path: PathBuf, dir: &Path) -> crate::Result<()> {
        let file = self.out.files.len();
        self.out.files.push((name.to_string(), path));
        // Stack of (this branch taken, some branch taken) for conditionals.
        let mut conds: Vec<(bool, bool)> = Vec::new();
        let mut in_comment = false;
        for (n, raw) in text.split('\n').enumerate() {
            let line = n + 1;
            if n > 0 {
                self.out.text.push('\n');
            }
            let err = |message: String| Error::Parse {
                file: name.to_string(),
                line,
                column: 1,
                message,
            };
            let active = conds.iter().all(|c| c.0);
            let t = raw.trim_start();
            if !in_comment && t.starts_with('#') {
                let d = t[1..].trim_start();
                let word_end = ident_end(d.as_bytes(), 0);
                let (word, rest) = (&d[..word_end], d[word_end..].trim());
                match word {
                    "ifdef" | "ifndef" => {
                        let def = self.macros.contains_key(rest);
                        let take = active && (def == (word == "ifdef"));
                        conds.push((take, take));
                    }
                    "else" => match conds.last_mut() {
                        Some(c) => {
                            c.0 = !c.1;
                            c.1 = true;
                        }
                        None => return Err(err("#else without #if".into())),
                    },
                    "endif" => {
                        if conds.pop().is_none() {
                            return Err(err("#endif without #if".into()));
                        }
                    }
                    _ if !active => {}
                    "define" => self.define(rest).map_err(err)?,
                    "undef" => {
                        self.macros.remove(rest);
                    }
                    "include" => {
                        let inner = rest.trim_matches(|c| c == '"' || c == '<' || c == '>');
                        let candidates = std::iter::once(dir.join(inner))
                            .chain(self.include_dirs.iter().map(|d| d.join(inner)));
                        let found = candidates.into_iter().find(|p| p.is_file());
                        let Some(p) = found else {
                            return Err(err(format!("cannot find include file '{inner}'")));
                        };
                        if self.depth > 32 {
                            return Err(err("includes nested too deeply".into()));
                        }
                        let bytes = std::fs::read(&p).map_err(|e| Error::io(&p, e))?;
                        let inc = String::from_utf8_lossy(&bytes).into_owned();
                        let inc_dir = p.parent().unwrap_or(Path::new("")).to_path_buf();
                        self.depth += 1;
                        self.file(&inc, &p.display().to_string(), p.clone(), &inc_dir)?;
                        self.depth -= 1;
                        // The included text ends where this line's text goes.
                        self.out.text.push('\n');
                    }
                    _ => return Err(err(format!("unsupported directive '#{word}'"))),
                }
                self.emit_line(file, line, "");
                continue;
            }
            if !active {
                self.emit_line(file, line, "");
                continue;
            }
            let expanded = self.expand(raw, &mut in_comment, 0);
            self.emit_line(file, line, &expanded);
        }
        if !conds.is_empty() {
            return Err(Error::Parse {
                file: name.to_string(),
                line: text.split('\n').count(),
                column: 1,
                message: "unterminated #if".into(),
            });
        }
        Ok(())
    }

    fn emit_line(&mut self, file: usize, line: usize, text: &str) {
        self.out.lines.push(LineOrigin {
            offset: self.out.text.len(),
            file,
            line,
        });
        self.out.text.push_str(text);
    }

    fn define(&mut self, rest: &str) -> Result<(), String> {
        let b = rest.as_bytes();
        let end = ident_end(b, 0);
        if end == 0 {
            return Err("expected a macro name after #define".into());
        }
        let name = rest[..end].to_string();
        let (params, body) = if b.get(end) == Some(&b'(') {
            let close = rest[end..]
                .find(')')
                .ok_or("unterminated macro parameters")?
                + end;
            let params = rest[end + 1..close]
                .split(',')
                .map(|p| p.trim().to_string())
                .filter(|p| !p.is_empty())
                .collect();
            (Some(params), rest[close + 1..].trim())
        } else {
            (None, rest[end..].trim())
        };
        self.macros.insert(
            name,
            Macro {
                params,
                body: body.to_string(),
            },
        );
        Ok(())
    }

    /// Expands macros in `line`, leaving comments alone.
    fn expand(&self, line: &str, in_comment: &mut bool, depth: usize) -> String {
        let b = line.as_bytes();
        let mut out = String::new();
        let mut i = 0;
        while i < b.len() {
            if *in_comment {
                match line[i..].find("*/") {
                    Some(k) => {
                        out.push_str(&line[i..i + k + 2]);
                        i += k + 2;
                        *in_comment = false;
                    }
                    None => {
                        out.push_str(&line[i..]);
                        i = b.len();
                    }
                }
                continue;
            }
            if line[i..].starts_with("/*") {
                *in_comment = true;
                out.push_str("/*");
                i += 2;
                continue;
            }
            if line[i..].starts_with("//") {
                out.push_str(&line[i..]);
                break;
            }
            if b[i].is_ascii_alphabetic() || b[i] == b'_' {
                let end = ident_end(b, i);
                let word = &line[i..end];
                match self.macros.get(word) {
                    Some(m) if depth < 16 => {
                        let (text, next) = self.apply(m, line, end);
                        let mut c = false;
                        out.push_str(&self.expand(&text, &mut c, depth + 1));
                        i = next;
                    }
                    _ => {
                        out.push_str(word);
                        i = end;
                    }
                }
                continue;
            }
            let ch = line[i..].chars().next().unwrap_or(' ');
            out.push(ch);
            i += ch.len_utf8();
        }
        out
    }

    /// The replacement of macro `m` used at `at` (just after its name), and
    /// where the text goes on.
    fn apply(&self, m: &Macro, line: &str, at: usize) -> (String, usize) {
        let Some(params) = &m.params else {
            return (m.body.clone(), at);
        };
        let rest = &line[at..];
        let trimmed = rest.trim_start();
        if !trimmed.starts_with('(') {
            return (String::new(), at);
        }
        let open = at + rest.len() - trimmed.len();
        let mut level = 0;
        let mut args = vec![String::new()];
        for (k, ch) in line[open..].char_indices() {
            match ch {
                '(' => {
                    level += 1;
                    if level > 1 {
                        if let Some(a) = args.last_mut() {
                            a.push(ch);
                        }
                    }
                }
                ')' => {
                    level -= 1;
                    if level == 0 {
                        let b = m.body.as_bytes();
                        let mut out = String::new();
                        let mut i = 0;
                        while i < b.len() {
                            if b[i].is_ascii_alphabetic() || b[i] == b'_' {
                                let end = ident_end(b, i);
                                let w = &m.body[i..end];
                                match params.iter().position(|p| p == w) {
                                    Some(p) => out.push_str(args.get(p).map_or("", |a| a.trim())),
                                    None => out.push_str(w),
                                }
                                i = end;
                            } else {
                                let ch = m.body[i..].chars().next().unwrap_or(' ');
                                out.push(ch);
                                i += ch.len_utf8();
                            }
                        }
                        return (out, open + k + 1);
                    }
                    if let Some(a) = args.last_mut() {
                        a.push(ch);
                    }
                }
                ',' if level == 1 => args.push(String::new()),
                _ => {
                    if let Some(a) = args.last_mut() {
                        a.push(ch);
                    }
                }
            }
        }
        (String::new(), line.len())
    }
}
