//! Preprocessing tokens, and the expansion of macro invocations in a token
//! list with C's rules (the definitions are in `pp_define`).
//!
//! Expansion follows Prosser's algorithm: every token carries a *hide set*,
//! the macros whose expansion produced it, and a name in its own hide set is
//! never expanded again (C's "painted blue" rule). Function-like arguments
//! are fully expanded before substitution unless they stand next to `#` or
//! `##`; that happens on an explicit stack, not by recursion, so that the
//! nesting of invocations inside arguments never touches the thread's
//! stack. The engine works on a queue of tokens and returns `NeedMore` when a
//! function-like macro name is not yet followed by enough input to tell
//! whether, or with which arguments, it is invoked; the driver then appends
//! source tokens and calls again, so invocations may span lines.
//!
//! Expansion can be made exponential by a few short lines, so the work is
//! bounded: hide sets and argument nesting deeper than `Limits::nesting`,
//! more than `Limits::list` tokens pending at once, or more than
//! `Limits::tokens` tokens produced in all, end it with "macro expansion
//! too large".

use std::collections::VecDeque;
use std::sync::Arc;

use super::pp_define::{Macro, Macros, Part};
use super::pp_lex::{self, Kind};
use super::pp_token::{HideSet, Origin, PpError, Spelling, Tok};

/// Bounds on expansion work; see the module documentation.
#[derive(Clone, Copy, Debug)]
pub(super) struct Limits {
    pub nesting: usize,
    pub list: usize,
    pub tokens: usize,
}

/// What `Engine::expand` stopped at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Status {
    /// The input is used up.
    Done,
    /// `out` reached `Engine::chunk` tokens: write them and call again.
    Yield,
    /// The input starts with a function-like macro name that needs more
    /// input: `open` is how many parentheses are still open after it
    /// (0: the next token decides whether it is invoked at all).
    NeedMore { open: usize },
}

enum Args {
    /// The next token is not `(`.
    NotInvoked,
    /// The input ends first, with `open` parentheses open.
    Incomplete { open: usize },
    /// The `( … )` takes `used` tokens, with argument-separating commas
    /// at `commas` (indices in the input).
    Complete {
        commas: Vec<usize>,
        used: usize,
        rparen: HideSet,
    },
}

const TOO_LARGE: &str = "macro expansion too large";

/// A function-like invocation waiting for the full expansions of its
/// arguments.
struct Pending {
    m: Arc<Macro>,
    name: Tok,
    args: Vec<Vec<Tok>>,
    hide: Arc<[u32]>,
    expanded: Vec<Option<Vec<Tok>>>,
    /// Parameters whose expansion is still needed, the next one last.
    todo: Vec<usize>,
}

/// The expansion of argument `index` of `pending`, under way.
struct ArgFrame {
    pending: Pending,
    index: usize,
    input: VecDeque<Tok>,
    out: Vec<Tok>,
}

/// Why `run_list` stopped.
enum Step {
    Done,
    Stop(Status),
    Invoke(Box<Pending>),
}

pub(super) struct Engine<'a> {
    pub macros: &'a Macros,
    pub limits: &'a Limits,
    /// Tokens produced so far by all expansions, against `Limits::tokens`.
    pub produced: &'a mut usize,
    /// Return `Yield` once `out` holds this many tokens, so that the driver
    /// writes (and checks the size of) a long expansion as it goes.
    pub chunk: usize,
}

impl Engine<'_> {
    /// Expands the tokens at the front of `input` into `out`. With
    /// `at_end`, nothing follows `input`: a macro name without `(` stays as
    /// it is and an open argument list is an error.
    ///
    /// Arguments are expanded on an explicit stack of `ArgFrame`s rather
    /// than by recursion, so that no nesting of invocations in arguments
    /// can exhaust the thread's stack; `Limits::nesting` bounds its depth.
    pub fn expand(
        &mut self,
        input: &mut VecDeque<Tok>,
        out: &mut Vec<Tok>,
        at_end: bool,
    ) -> Result<Status, PpError> {
        let mut frames: Vec<ArgFrame> = Vec::new();
        loop {
            let step = match frames.last_mut() {
                Some(f) => self.run_list(&mut f.input, &mut f.out, true, false)?,
                None => self.run_list(input, out, at_end, true)?,
            };
            let pending = match step {
                Step::Stop(status) => return Ok(status),
                Step::Invoke(pending) => *pending,
                Step::Done => match frames.pop() {
                    None => return Ok(Status::Done),
                    Some(f) => {
                        let mut pending = f.pending;
                        pending.expanded[f.index] = Some(f.out);
                        pending
                    }
                },
            };
            self.advance(pending, &mut frames, input, out.len())?;
        }
    }

    /// Starts the next argument expansion `p` needs, or, when none is left,
    /// puts its substituted body in front of the list it was invoked in.
    fn advance(
        &mut self,
        mut p: Pending,
        frames: &mut Vec<ArgFrame>,
        input: &mut VecDeque<Tok>,
        out_len: usize,
    ) -> Result<(), PpError> {
        if let Some(index) = p.todo.pop() {
            if frames.len() >= self.limits.nesting {
                return Err(PpError::new(p.name.at, TOO_LARGE));
            }
            // An argument that is never used raw moves into its frame, so
            // that arguments nested in arguments are not all copied at each
            // level.
            let arg = match p.args.get_mut(index) {
                Some(arg) if used_raw(&p.m, index) => arg.clone(),
                Some(arg) => std::mem::take(arg),
                None => Vec::new(),
            };
            frames.push(ArgFrame {
                out: Vec::new(),
                input: arg.into(),
                index,
                pending: p,
            });
            return Ok(());
        }
        let result = substitute(
            &p.m,
            &p.name,
            &p.args,
            &p.expanded,
            &p.hide,
            self.limits.nesting,
        )?;
        match frames.last_mut() {
            Some(f) => self.prepend(&mut f.input, f.out.len(), result, &p.name),
            None => self.prepend(input, out_len, result, &p.name),
        }
    }

    /// Expands one list until it ends, or until an invocation needs its
    /// arguments expanded (`Invoke`) or the caller must act (`Stop`).
    fn run_list(
        &mut self,
        input: &mut VecDeque<Tok>,
        out: &mut Vec<Tok>,
        at_end: bool,
        base: bool,
    ) -> Result<Step, PpError> {
        while let Some(tok) = input.pop_front() {
            if base && out.len() >= self.chunk {
                input.push_front(tok);
                return Ok(Step::Stop(Status::Yield));
            }
            let found = match tok.kind {
                Kind::Ident => self.macros.get(tok.text.as_str()),
                _ => None,
            };
            let m = match found {
                Some(m) if !hidden(&tok.hide, m.id) => m.clone(),
                _ => {
                    out.push(tok);
                    continue;
                }
            };
            let Some(params) = &m.params else {
                let hide = with(&tok.hide, m.id);
                let result = substitute(&m, &tok, &[], &[], &hide, self.limits.nesting)?;
                self.prepend(input, out.len(), result, &tok)?;
                continue;
            };
            match find_args(input) {
                Args::NotInvoked => out.push(tok),
                Args::Incomplete { open } if !at_end => {
                    input.push_front(tok);
                    return Ok(Step::Stop(Status::NeedMore { open }));
                }
                Args::Incomplete { open: 0 } => out.push(tok),
                Args::Incomplete { .. } => {
                    return Err(PpError::new(
                        tok.at,
                        format!("unterminated argument list invoking macro '{}'", m.name),
                    ))
                }
                Args::Complete {
                    commas,
                    used,
                    rparen,
                } => {
                    let args = take_args(input, &commas, used);
                    let given = if params.is_empty() && args.len() == 1 && args[0].is_empty() {
                        0
                    } else {
                        args.len()
                    };
                    if given != params.len() {
                        return Err(PpError::new(
                            tok.at,
                            format!(
                                "macro '{}' takes {} argument{}, but {} {} given",
                                m.name,
                                params.len(),
                                if params.len() == 1 { "" } else { "s" },
                                given,
                                if given == 1 { "was" } else { "were" },
                            ),
                        ));
                    }
                    let hide = with(&intersect(&tok.hide, &rparen), m.id);
                    let mut todo = expanded_params(&m);
                    todo.reverse();
                    return Ok(Step::Invoke(Box::new(Pending {
                        expanded: vec![None; args.len()],
                        m,
                        name: tok,
                        args,
                        hide,
                        todo,
                    })));
                }
            }
        }
        Ok(Step::Done)
    }

    fn prepend(
        &mut self,
        input: &mut VecDeque<Tok>,
        out_len: usize,
        result: Vec<Tok>,
        name: &Tok,
    ) -> Result<(), PpError> {
        *self.produced += result.len();
        if *self.produced > self.limits.tokens
            || input.len() + out_len + result.len() > self.limits.list
        {
            return Err(PpError::new(name.at, TOO_LARGE));
        }
        for t in result.into_iter().rev() {
            input.push_front(t);
        }
        Ok(())
    }
}

/// Whether parameter `index` of `m` is used next to `#` or `##`, where its
/// argument goes in unexpanded.
fn used_raw(m: &Macro, index: usize) -> bool {
    m.body.iter().enumerate().any(|(i, part)| match part {
        Part::Stringize { index: k, .. } => *k == index,
        Part::Param { index: k, .. } => {
            *k == index
                && (matches!(m.body.get(i + 1), Some(Part::Paste))
                    || (i > 0 && matches!(m.body.get(i - 1), Some(Part::Paste))))
        }
        _ => false,
    })
}

/// The parameters of `m` whose arguments are substituted fully expanded:
/// those not next to `#` or `##`.
fn expanded_params(m: &Macro) -> Vec<usize> {
    let mut params = Vec::new();
    for (i, part) in m.body.iter().enumerate() {
        let Part::Param { index, .. } = part else {
            continue;
        };
        let pasted = matches!(m.body.get(i + 1), Some(Part::Paste))
            || (i > 0 && matches!(m.body.get(i - 1), Some(Part::Paste)));
        if !pasted && !params.contains(index) {
            params.push(*index);
        }
    }
    params
}

/// The body of `m` with `args` substituted (`expanded` holding their
/// full expansions where needed), each token carrying `hide` and the
/// invocation's origin.
fn substitute(
    m: &Macro,
    name: &Tok,
    args: &[Vec<Tok>],
    expanded: &[Option<Vec<Tok>>],
    hide: &Arc<[u32]>,
    nesting: usize,
) -> Result<Vec<Tok>, PpError> {
    if hide.len() > nesting {
        return Err(PpError::new(name.at, TOO_LARGE));
    }
    let raw = |index: usize| args.get(index).map(Vec::as_slice).unwrap_or_default();
    let mut result: Vec<Tok> = Vec::with_capacity(m.body.len());
    // The last operand pushed was an empty argument: C's placemarker,
    // which `##` joins to nothing.
    let mut placemarker = false;
    let mut i = 0;
    while let Some(part) = m.body.get(i) {
        i += 1;
        match part {
            Part::Tok(t) => {
                result.push(t.clone());
                placemarker = false;
            }
            Part::Stringize { index, space } => {
                result.push(stringize(raw(*index), *space, name.at));
                placemarker = false;
            }
            Part::Param { index, space } => {
                let start = result.len();
                if matches!(m.body.get(i), Some(Part::Paste)) {
                    result.extend_from_slice(raw(*index));
                } else {
                    match expanded.get(*index) {
                        Some(Some(full)) => result.extend_from_slice(full),
                        _ => result.extend_from_slice(raw(*index)),
                    }
                }
                if let Some(first) = result.get_mut(start) {
                    first.space = *space;
                }
                placemarker = result.len() == start;
            }
            Part::Paste => {
                let rhs: Vec<Tok> = match m.body.get(i) {
                    Some(Part::Param { index, .. }) => raw(*index).to_vec(),
                    Some(Part::Stringize { index, space }) => {
                        vec![stringize(raw(*index), *space, name.at)]
                    }
                    Some(Part::Tok(t)) => vec![t.clone()],
                    Some(Part::Paste) | None => Vec::new(),
                };
                i += 1;
                if placemarker {
                    placemarker = rhs.is_empty();
                    result.extend(rhs);
                } else if !rhs.is_empty() {
                    match result.pop() {
                        Some(lhs) => {
                            result.push(paste(&lhs, &rhs[0], name.at)?);
                            result.extend_from_slice(&rhs[1..]);
                        }
                        None => result.extend(rhs),
                    }
                }
            }
        }
    }
    for (k, t) in result.iter_mut().enumerate() {
        t.hide = Some(union(&t.hide, hide));
        t.at = name.at;
        t.expanded = true;
        if k == 0 {
            t.space = name.space;
        }
    }
    Ok(result)
}

/// Looks for `( … )` at the front of `input`, splitting it into arguments
/// at commas outside nested parentheses.
fn find_args(input: &VecDeque<Tok>) -> Args {
    match input.front() {
        None => return Args::Incomplete { open: 0 },
        Some(t) if !t.is("(") => return Args::NotInvoked,
        _ => {}
    }
    let mut commas = Vec::new();
    let mut depth = 1;
    for (i, t) in input.iter().enumerate().skip(1) {
        if t.is("(") {
            depth += 1;
        } else if t.is(")") {
            depth -= 1;
            if depth == 0 {
                return Args::Complete {
                    commas,
                    used: i + 1,
                    rparen: t.hide.clone(),
                };
            }
        } else if t.is(",") && depth == 1 {
            commas.push(i);
        }
    }
    Args::Incomplete { open: depth }
}

/// Moves the `( … )` that `find_args` measured out of `input`, as
/// arguments.
fn take_args(input: &mut VecDeque<Tok>, commas: &[usize], used: usize) -> Vec<Vec<Tok>> {
    input.pop_front();
    let mut all: Vec<Tok> = input.drain(..used.saturating_sub(1)).collect();
    all.pop();
    // The tokens moved on into the arguments, possibly to be nested again:
    // leaving each level's buffer behind would use memory quadratic in the
    // nesting.
    if input.capacity() > 2 * input.len() + 64 {
        input.shrink_to_fit();
    }
    // Without the `(`, the comma at input index `c` is at `c - 1`.
    let mut args = Vec::with_capacity(commas.len() + 1);
    for &c in commas.iter().rev() {
        args.push(all.split_off(c.min(all.len())));
        all.truncate(c.saturating_sub(1));
    }
    args.push(all);
    args.reverse();
    args
}

/// `#arg`: the argument's spelling as a string, with `"` and `\` inside
/// its strings escaped as C does.
fn stringize(arg: &[Tok], space: bool, at: Origin) -> Tok {
    let mut s = String::from("\"");
    for (i, t) in arg.iter().enumerate() {
        if i > 0 && t.space {
            s.push(' ');
        }
        if t.kind == Kind::Str {
            for c in t.text.as_str().chars() {
                if c == '"' || c == '\\' {
                    s.push('\\');
                }
                s.push(c);
            }
        } else {
            s.push_str(t.text.as_str());
        }
    }
    s.push('"');
    Tok {
        kind: Kind::Str,
        text: Spelling::owned(&s),
        space,
        hide: None,
        at,
        expanded: true,
    }
}

/// `a ## b`: must form one token.
fn paste(a: &Tok, b: &Tok, at: Origin) -> Result<Tok, PpError> {
    let joined = format!("{}{}", a.text.as_str(), b.text.as_str());
    let kind = match pp_lex::lex(&joined, 0, false) {
        Ok(Some(l))
            if l.end == joined.len()
                && !matches!(l.kind, Kind::Blank | Kind::Comment | Kind::Newline) =>
        {
            l.kind
        }
        _ => {
            return Err(PpError::new(
                at,
                format!(
                    "pasting '{}' and '{}' does not give a valid preprocessing token",
                    a.text.as_str(),
                    b.text.as_str()
                ),
            ))
        }
    };
    Ok(Tok {
        kind,
        text: Spelling::owned(&joined),
        space: a.space,
        hide: None,
        at,
        expanded: true,
    })
}

fn hidden(hide: &HideSet, id: u32) -> bool {
    hide.as_ref().is_some_and(|s| s.binary_search(&id).is_ok())
}

fn with(hide: &HideSet, id: u32) -> Arc<[u32]> {
    let mut v: Vec<u32> = hide.as_deref().unwrap_or_default().to_vec();
    if let Err(i) = v.binary_search(&id) {
        v.insert(i, id);
    }
    v.into()
}

fn union(a: &HideSet, b: &Arc<[u32]>) -> Arc<[u32]> {
    let Some(a) = a else {
        return b.clone();
    };
    let mut v: Vec<u32> = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        match (a.get(i), b.get(j)) {
            (Some(&x), Some(&y)) if x == y => {
                v.push(x);
                i += 1;
                j += 1;
            }
            (Some(&x), Some(&y)) if x < y => {
                v.push(x);
                i += 1;
            }
            (Some(_), Some(&y)) | (None, Some(&y)) => {
                v.push(y);
                j += 1;
            }
            (Some(&x), None) => {
                v.push(x);
                i += 1;
            }
            (None, None) => break,
        }
    }
    v.into()
}

fn intersect(a: &HideSet, b: &HideSet) -> HideSet {
    let (Some(a), Some(b)) = (a, b) else {
        return None;
    };
    let v: Vec<u32> = a
        .iter()
        .copied()
        .filter(|x| b.binary_search(x).is_ok())
        .collect();
    (!v.is_empty()).then(|| v.into())
}
