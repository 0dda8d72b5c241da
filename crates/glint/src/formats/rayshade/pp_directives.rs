//! The directives: conditional groups, `#define`/`#undef`, `#include`
//! with its search and cycle check, `#line` and line markers, `#error`,
//! `#warning` and `#pragma`. Each runs on the tokens of one logical line.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::pp_define;
use super::pp_expr;
use super::pp_lex::{self, Kind};
use super::pp_map::{FileText, LineMark};
use super::pp_reader::{make_tok, read_text, Cond, Item, Pp};
use super::pp_token::{spell, Origin, Spelling, Tok};
use crate::error::Error;

impl Pp<'_> {
    /// Defines the `-D` macros and removes the `-U` ones.
    pub(super) fn command_line(&mut self) -> Result<(), Error> {
        let options = self.options;
        for (name, value) in &options.defines {
            let arg = format!("-D {name}={value}");
            let invalid = |message: &str| Error::Invalid(format!("{arg}: {message}"));
            let name_ok = match pp_lex::lex(name, 0, false) {
                Ok(Some(l)) => {
                    l.kind == Kind::Ident && (l.end == name.len() || name[l.end..].starts_with('('))
                }
                _ => false,
            };
            if !name_ok {
                return Err(invalid("macro names must be identifiers"));
            }
            let line = format!("{name} {}", value.replace(['\r', '\n'], " "));
            let scanned =
                pp_lex::scan_line(&line, 0, true).map_err(|_| invalid("unterminated comment"))?;
            let file = FileText::new("<command line>".into(), "<command line>".into(), line);
            let text = file.text.clone();
            let unit = {
                let index = self.map.add_text(file);
                self.map.add_unit(index)
            };
            let toks: Vec<Tok> = scanned
                .tokens
                .iter()
                .map(|&(l, space)| make_tok(&text, unit, l, space))
                .collect();
            let end = Origin {
                unit,
                src: text.len(),
            };
            let m = pp_define::parse_define(&toks, end).map_err(|e| invalid(&e.message))?;
            self.define(m);
        }
        for name in &options.undefines {
            self.macros.undefine(name);
        }
        Ok(())
    }

    pub(super) fn define(&mut self, m: pp_define::Macro) {
        let (name, at) = (m.name.clone(), m.at);
        if let Some(old) = self.macros.define(m) {
            let previous = self.map.location(old.at);
            self.warn(
                at,
                format!("macro '{name}' redefined (previous definition at {previous})"),
            );
        }
    }

    /// Reads and runs the directive line at the top frame's position.
    pub(super) fn directive(&mut self) -> Result<(), Error> {
        let Some(frame) = self.stack.last_mut() else {
            return Ok(());
        };
        let (unit, text) = (frame.unit, frame.text.clone());
        let line = match pp_lex::scan_line(&text, frame.pos, true) {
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
        let toks: Vec<Tok> = line
            .tokens
            .iter()
            .map(|&(l, space)| make_tok(&text, unit, l, space))
            .collect();
        let end = Origin {
            unit,
            src: line.tokens.last().map_or(line.next, |(l, _)| l.end),
        };
        match toks.split_first() {
            Some((hash, rest)) => self.run_directive(hash.at, rest, end),
            None => Ok(()),
        }
    }

    /// Runs the directive after the `#` at `hash`.
    pub(super) fn run_directive(
        &mut self,
        hash: Origin,
        toks: &[Tok],
        end: Origin,
    ) -> Result<(), Error> {
        let Some((name, args)) = toks.split_first() else {
            return Ok(());
        };
        let active = self.active();
        if name.kind == Kind::Number {
            return if active {
                self.line_marker(toks, true, end)
            } else {
                Ok(())
            };
        }
        let word = if name.kind == Kind::Ident {
            name.text.as_str()
        } else {
            ""
        };
        match word {
            "if" | "ifdef" | "ifndef" => return self.open_group(word, hash, args, end, active),
            "elif" => return self.elif(hash, args, end),
            "else" => return self.else_(hash, args),
            "endif" => return self.endif(hash, args),
            _ if !active => return Ok(()),
            _ => {}
        }
        match word {
            "define" => {
                let m = pp_define::parse_define(args, end).map_err(|e| self.pp_error(e))?;
                self.define(m);
                Ok(())
            }
            "undef" => {
                self.macro_name("#undef", args, end)?;
                if let Some(t) = args.first() {
                    self.macros.undefine(t.text.as_str());
                }
                Ok(())
            }
            "include" => self.include(args, end),
            "line" => self.line_marker(args, false, end),
            "error" => Err(self.error(hash, message_with("#error", args))),
            "warning" => {
                self.warn(hash, message_with("#warning", args));
                Ok(())
            }
            "pragma" => Ok(()),
            _ => Err(self.error(
                name.at,
                format!("unknown directive '#{}'", name.text.as_str()),
            )),
        }
    }

    /// Checks the operand of `#ifdef`, `#ifndef` or `#undef`.
    pub(super) fn macro_name<'t>(
        &mut self,
        what: &str,
        args: &'t [Tok],
        end: Origin,
    ) -> Result<&'t str, Error> {
        let Some(t) = args.first() else {
            return Err(self.error(end, format!("macro name missing after {what}")));
        };
        if t.kind != Kind::Ident {
            return Err(self.error(
                t.at,
                format!(
                    "macro names must be identifiers, found '{}'",
                    t.text.as_str()
                ),
            ));
        }
        self.extra_tokens(what, &args[1..]);
        Ok(t.text.as_str())
    }

    pub(super) fn extra_tokens(&mut self, what: &str, rest: &[Tok]) {
        if let Some(t) = rest.first() {
            self.warn(
                t.at,
                format!("extra tokens at the end of the {what} directive"),
            );
        }
    }

    pub(super) fn open_group(
        &mut self,
        word: &str,
        hash: Origin,
        args: &[Tok],
        end: Origin,
        active: bool,
    ) -> Result<(), Error> {
        let what = match word {
            "if" => "#if",
            "ifdef" => "#ifdef",
            _ => "#ifndef",
        };
        let value = if !active {
            false
        } else if word == "if" {
            self.condition(what, args, end)?
        } else {
            let name = self.macro_name(what, args, end)?;
            self.macros.is_defined(name) == (word == "ifdef")
        };
        if let Some(frame) = self.stack.last_mut() {
            frame.conds.push(Cond {
                at: hash,
                what,
                parent: active,
                active: value,
                taken: value || !active,
                seen_else: false,
            });
        }
        Ok(())
    }

    pub(super) fn current_group(&self, hash: Origin, what: &str) -> Result<Cond, Error> {
        let cond = self.stack.last().and_then(|f| f.conds.last()).copied();
        let Some(cond) = cond else {
            return Err(self.error(hash, format!("{what} without #if")));
        };
        if cond.seen_else {
            return Err(self.error(hash, format!("{what} after #else")));
        }
        Ok(cond)
    }

    pub(super) fn set_group(&mut self, cond: Cond) {
        if let Some(c) = self.stack.last_mut().and_then(|f| f.conds.last_mut()) {
            *c = cond;
        }
    }

    pub(super) fn elif(&mut self, hash: Origin, args: &[Tok], end: Origin) -> Result<(), Error> {
        let mut cond = self.current_group(hash, "#elif")?;
        cond.active = cond.parent && !cond.taken && self.condition("#elif", args, end)?;
        cond.taken |= cond.active;
        self.set_group(cond);
        Ok(())
    }

    pub(super) fn else_(&mut self, hash: Origin, args: &[Tok]) -> Result<(), Error> {
        let mut cond = self.current_group(hash, "#else")?;
        cond.active = cond.parent && !cond.taken;
        cond.taken = true;
        cond.seen_else = true;
        self.set_group(cond);
        if cond.parent {
            self.extra_tokens("#else", args);
        }
        Ok(())
    }

    pub(super) fn endif(&mut self, hash: Origin, args: &[Tok]) -> Result<(), Error> {
        let cond = self.stack.last_mut().and_then(|f| f.conds.pop());
        let Some(cond) = cond else {
            return Err(self.error(hash, "#endif without #if"));
        };
        if cond.parent {
            self.extra_tokens("#endif", args);
        }
        Ok(())
    }

    /// Evaluates the expression of `#if` or `#elif`.
    pub(super) fn condition(
        &mut self,
        what: &str,
        args: &[Tok],
        end: Origin,
    ) -> Result<bool, Error> {
        // `defined` is applied before expansion, so that its operand is
        // not expanded.
        let mut list = VecDeque::with_capacity(args.len());
        let mut i = 0;
        while let Some(t) = args.get(i) {
            if !t.is_ident("defined") {
                list.push_back(t.clone());
                i += 1;
                continue;
            }
            let (name, used) = match (args.get(i + 1), args.get(i + 2), args.get(i + 3)) {
                (Some(n), _, _) if n.kind == Kind::Ident => (n, 2),
                (Some(l), Some(n), Some(r)) if l.is("(") && n.kind == Kind::Ident && r.is(")") => {
                    (n, 4)
                }
                _ => {
                    return Err(self.error(t.at, "operator 'defined' requires a macro name"));
                }
            };
            let value = if self.macros.is_defined(name.text.as_str()) {
                "1"
            } else {
                "0"
            };
            list.push_back(Tok {
                kind: Kind::Number,
                text: Spelling::owned(value),
                ..t.clone()
            });
            i += used;
        }
        let toks = self.expand_list(list)?;
        let macros = &self.macros;
        let value = pp_expr::evaluate(&toks, what, end, &|n| macros.is_defined(n));
        value.map(|v| v != 0).map_err(|e| self.pp_error(e))
    }

    pub(super) fn include(&mut self, args: &[Tok], end: Origin) -> Result<(), Error> {
        let Some(first) = args.first() else {
            return Err(self.error(end, "#include expects \"FILE\" or <FILE>"));
        };
        let at = first.at;
        let (spelled, mut extra) = match first.kind {
            Kind::Str => (first.text.as_str().to_string(), args.len() > 1),
            Kind::Punct if first.is("<") => match args.iter().position(|t| t.is(">")) {
                Some(j) => (spell(&args[..=j]), args.len() > j + 1),
                None => (spell(args), false),
            },
            _ => {
                let toks = self.expand_list(args.iter().cloned().collect())?;
                (spell(&toks), false)
            }
        };
        let (name, angle, rest) = if let Some(s) = spelled.strip_prefix('"') {
            let Some((name, rest)) = s.split_once('"') else {
                return Err(self.error(at, "missing terminating '\"' in #include"));
            };
            (name, false, rest)
        } else if let Some(s) = spelled.strip_prefix('<') {
            let Some((name, rest)) = s.split_once('>') else {
                return Err(self.error(at, "missing '>' in #include"));
            };
            (name, true, rest)
        } else {
            return Err(self.error(at, "#include expects \"FILE\" or <FILE>"));
        };
        extra |= !rest.trim().is_empty();
        if name.is_empty() {
            return Err(self.error(at, "empty file name in #include"));
        }
        if extra {
            self.warn(at, "extra tokens at the end of the #include directive");
        }
        let name = name.to_string();
        self.open_include(&name, angle, at)
    }

    pub(super) fn open_include(
        &mut self,
        name: &str,
        angle: bool,
        at: Origin,
    ) -> Result<(), Error> {
        let mut dirs: Vec<PathBuf> = Vec::new();
        if Path::new(name).is_absolute() {
            dirs.push(PathBuf::new());
        } else {
            if !angle {
                dirs.extend(self.stack.last().map(|f| f.dir.clone()));
            }
            dirs.extend(self.options.include_dirs.iter().cloned());
        }
        let Some(found) = dirs
            .iter()
            .map(|d| d.join(name))
            .find(|p| p.is_file() && self.options.file_access.allows(p))
        else {
            let searched: Vec<String> = dirs
                .iter()
                .map(|d| match d.as_os_str().is_empty() {
                    true => ".".to_string(),
                    false => d.display().to_string(),
                })
                .collect();
            let message = if Path::new(name).is_absolute() {
                format!("cannot find include file '{name}'")
            } else if searched.is_empty() {
                format!("cannot find include file '{name}' (no -I directories to search)")
            } else {
                format!(
                    "cannot find include file '{name}' (searched {})",
                    searched.join(", ")
                )
            };
            return Err(self.error(at, message));
        };
        if self.stack.len() > self.limits.include_depth {
            return Err(self.error(
                at,
                format!(
                    "#include nested more than {} levels deep",
                    self.limits.include_depth
                ),
            ));
        }
        let key = std::fs::canonicalize(&found).unwrap_or_else(|_| found.clone());
        if let Some(i) = self.stack.iter().position(|f| f.key.as_ref() == Some(&key)) {
            let mut chain: Vec<String> = self.stack[i..]
                .iter()
                .map(|f| {
                    self.map
                        .file(f.unit)
                        .map_or(String::new(), |t| t.name.clone())
                })
                .collect();
            chain.push(found.display().to_string());
            return Err(self.error(at, format!("include cycle: {}", chain.join(" -> "))));
        }
        let index = match self.keys.get(&key) {
            Some(&index) => index,
            None => {
                let text = read_text(&found)?;
                self.add_file(&found, text, key.clone())
            }
        };
        let dir = found.parent().map(Path::to_path_buf).unwrap_or_default();
        self.push_frame(index, Some(key), dir);
        Ok(())
    }

    /// `#line N ["FILE"]`, or with `gnu` a line marker `# N ["FILE" FLAGS]`:
    /// the next line is line N (of FILE).
    pub(super) fn line_marker(
        &mut self,
        args: &[Tok],
        gnu: bool,
        end: Origin,
    ) -> Result<(), Error> {
        let toks = if gnu {
            args.to_vec()
        } else {
            self.expand_list(args.iter().cloned().collect())?
        };
        let what = if gnu { "line marker" } else { "#line" };
        let Some(number) = toks.first() else {
            return Err(self.error(end, "#line needs a line number"));
        };
        let digits = number.text.as_str();
        let line = Some(digits)
            .filter(|d| number.kind == Kind::Number && d.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|d| d.parse::<usize>().ok())
            .filter(|&n| n <= i32::MAX as usize);
        let Some(line) = line else {
            return Err(self.error(
                number.at,
                format!("'{digits}' is not a valid line number in {what}"),
            ));
        };
        let mut name: Option<Arc<str>> = None;
        if let Some(t) = toks.get(1) {
            let s = t.text.as_str();
            match s.strip_prefix('"').and_then(|s| s.strip_suffix('"')) {
                Some(inner) if t.kind == Kind::Str => {
                    name = Some(Arc::from(if inner.is_empty() { "<stdin>" } else { inner }));
                }
                _ => {
                    return Err(self.error(t.at, format!("invalid file name '{s}' in {what}")));
                }
            }
            // A marker's flags (1: enter a file, 2: return, ...) do not matter.
            if !gnu {
                self.extra_tokens("#line", &toks[2..]);
            }
        }
        let Some(frame) = self.stack.last() else {
            return Ok(());
        };
        let (unit, offset) = (frame.unit, frame.pos);
        if let Some(u) = self.map.units.get_mut(unit as usize) {
            let name = name.or_else(|| u.marks.last().and_then(|m| m.name.clone()));
            u.marks.push(LineMark { offset, line, name });
        }
        Ok(())
    }
}

/// `#error` or `#warning` with the directive's text after it.
fn message_with(what: &str, args: &[Tok]) -> String {
    match spell(args) {
        text if text.is_empty() => what.to_string(),
        text => format!("{what} {text}"),
    }
}
