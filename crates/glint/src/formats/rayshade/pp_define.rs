//! Macro definitions: parsing what follows `#define` (function-like only
//! when `(` touches the name; `#` must name a parameter; `##` cannot end
//! either side), C's rule for when a redefinition differs, and the table of
//! defined macros, with stable ids for the hide sets of `pp_macros`.

use std::collections::HashMap;
use std::sync::Arc;

use super::pp_lex::Kind;
use super::pp_token::{Origin, PpError, Tok};

/// A piece of a macro body.
#[derive(Clone, Debug)]
pub(super) enum Part {
    Tok(Tok),
    Param {
        index: usize,
        space: bool,
    },
    /// `#param`
    Stringize {
        index: usize,
        space: bool,
    },
    /// `##`
    Paste,
}

impl Part {
    /// Equal for C's redefinition rule: same spelling, same whitespace.
    fn same(&self, other: &Part, first: bool) -> bool {
        match (self, other) {
            (Part::Tok(a), Part::Tok(b)) => {
                a.text.as_str() == b.text.as_str() && (first || a.space == b.space)
            }
            (
                Part::Param {
                    index: a,
                    space: sa,
                },
                Part::Param {
                    index: b,
                    space: sb,
                },
            )
            | (
                Part::Stringize {
                    index: a,
                    space: sa,
                },
                Part::Stringize {
                    index: b,
                    space: sb,
                },
            ) => a == b && (first || sa == sb),
            (Part::Paste, Part::Paste) => true,
            _ => false,
        }
    }
}

#[derive(Debug)]
pub(super) struct Macro {
    pub name: String,
    pub id: u32,
    /// `None` for object-like macros.
    pub params: Option<Vec<String>>,
    pub body: Vec<Part>,
    /// The macro name in its `#define`.
    pub at: Origin,
}

impl Macro {
    fn same_definition(&self, other: &Macro) -> bool {
        self.params == other.params
            && self.body.len() == other.body.len()
            && self
                .body
                .iter()
                .zip(&other.body)
                .enumerate()
                .all(|(i, (a, b))| a.same(b, i == 0))
    }
}

/// Parses what follows `#define`; `end` is where the directive ends (for a
/// missing name).
pub(super) fn parse_define(toks: &[Tok], end: Origin) -> Result<Macro, PpError> {
    let Some(name) = toks.first() else {
        return Err(PpError::new(end, "macro name missing after #define"));
    };
    if name.kind != Kind::Ident {
        return Err(PpError::new(
            name.at,
            format!(
                "macro names must be identifiers, found '{}'",
                name.text.as_str()
            ),
        ));
    }
    if name.is_ident("defined") {
        return Err(PpError::new(
            name.at,
            "'defined' cannot be used as a macro name",
        ));
    }
    let mut rest = &toks[1..];
    let mut params = None;
    // Function-like only when `(` touches the name: `#define A (x)` is an
    // object-like macro whose body is `(x)`.
    if rest.first().is_some_and(|t| t.is("(") && !t.space) {
        let (list, used) = parse_params(rest, end)?;
        params = Some(list);
        rest = &rest[used..];
    }
    let body = parse_body(rest, params.as_deref())?;
    Ok(Macro {
        name: name.text.as_str().to_string(),
        id: 0,
        params,
        body,
        at: name.at,
    })
}

/// Parses `(a, b)` at the start of `toks`; returns the names and how many
/// tokens they took.
fn parse_params(toks: &[Tok], end: Origin) -> Result<(Vec<String>, usize), PpError> {
    let mut names: Vec<String> = Vec::new();
    let mut i = 1;
    if toks.get(i).is_some_and(|t| t.is(")")) {
        return Ok((names, 2));
    }
    loop {
        let Some(t) = toks.get(i) else {
            return Err(PpError::new(end, "missing ')' in macro parameter list"));
        };
        if t.kind != Kind::Ident {
            return Err(PpError::new(
                t.at,
                format!("expected a parameter name, found '{}'", t.text.as_str()),
            ));
        }
        let name = t.text.as_str();
        if names.iter().any(|n| n == name) {
            return Err(PpError::new(
                t.at,
                format!("duplicate macro parameter '{name}'"),
            ));
        }
        names.push(name.to_string());
        i += 1;
        match toks.get(i) {
            Some(t) if t.is(",") => i += 1,
            Some(t) if t.is(")") => return Ok((names, i + 1)),
            Some(t) => {
                return Err(PpError::new(
                    t.at,
                    format!(
                        "expected ',' or ')' in macro parameter list, found '{}'",
                        t.text.as_str()
                    ),
                ))
            }
            None => return Err(PpError::new(end, "missing ')' in macro parameter list")),
        }
    }
}

fn parse_body(toks: &[Tok], params: Option<&[String]>) -> Result<Vec<Part>, PpError> {
    let param_index = |t: &Tok| {
        let names = params?;
        if t.kind != Kind::Ident {
            return None;
        }
        names.iter().position(|n| n == t.text.as_str())
    };
    let mut body = Vec::with_capacity(toks.len());
    let mut i = 0;
    while let Some(t) = toks.get(i) {
        // Leading blanks of the body are not part of it.
        let space = t.space && i > 0;
        if t.is("##") {
            if i == 0 || i + 1 == toks.len() {
                return Err(PpError::new(
                    t.at,
                    "'##' cannot appear at either end of a macro expansion",
                ));
            }
            body.push(Part::Paste);
        } else if t.is("#") && params.is_some() {
            let index = toks
                .get(i + 1)
                .and_then(param_index)
                .ok_or_else(|| PpError::new(t.at, "'#' is not followed by a macro parameter"))?;
            body.push(Part::Stringize { index, space });
            i += 1;
        } else if let Some(index) = param_index(t) {
            body.push(Part::Param { index, space });
        } else {
            let mut t = t.clone();
            t.space = space;
            body.push(Part::Tok(t));
        }
        i += 1;
    }
    Ok(body)
}

/// The defined macros.
#[derive(Debug)]
pub(super) struct Macros {
    table: HashMap<String, Arc<Macro>>,
    /// Ids outlive definitions so that a redefinition keeps the name's id.
    ids: HashMap<String, u32>,
    /// How many defined names start with each byte: most identifiers of a
    /// scene are then ruled out without hashing them.
    first_bytes: [u32; 256],
}

impl Default for Macros {
    fn default() -> Macros {
        Macros {
            table: HashMap::new(),
            ids: HashMap::new(),
            first_bytes: [0; 256],
        }
    }
}

impl Macros {
    pub fn get(&self, name: &str) -> Option<&Arc<Macro>> {
        let first = *name.as_bytes().first()?;
        if self.first_bytes[first as usize] == 0 {
            return None;
        }
        self.table.get(name)
    }

    pub fn is_defined(&self, name: &str) -> bool {
        self.get(name).is_some()
    }

    pub fn undefine(&mut self, name: &str) {
        if self.table.remove(name).is_some() {
            self.count(name, false);
        }
    }

    fn count(&mut self, name: &str, add: bool) {
        if let Some(&b) = name.as_bytes().first() {
            let n = &mut self.first_bytes[b as usize];
            *n = if add { *n + 1 } else { n.saturating_sub(1) };
        }
    }

    /// Defines `m`; returns the previous definition when it differed.
    pub fn define(&mut self, mut m: Macro) -> Option<Arc<Macro>> {
        let next = self.ids.len() as u32;
        m.id = *self.ids.entry(m.name.clone()).or_insert(next);
        let m = Arc::new(m);
        let Some(old) = self.table.insert(m.name.clone(), m.clone()) else {
            self.count(&m.name, true);
            return None;
        };
        (!old.same_definition(&m)).then_some(old)
    }
}
