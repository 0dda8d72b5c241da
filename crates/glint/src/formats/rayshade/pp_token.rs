//! Preprocessing tokens as the macro engine and the directives see them:
//! a spelling shared with the source text, where the token came from, its
//! hide set and whether blanks came before it.

use std::sync::Arc;

use super::pp_lex::Kind;

/// Where a token comes from: a byte offset in one source unit (one reading
/// of one file). For expansion results it is the macro name of the
/// outermost invocation in the source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Origin {
    pub unit: u32,
    pub src: usize,
}

/// An error at a place, turned into `Error::Parse` by the driver.
#[derive(Clone, Debug)]
pub(super) struct PpError {
    pub at: Origin,
    pub message: String,
}

impl PpError {
    pub fn new(at: Origin, message: impl Into<String>) -> PpError {
        PpError {
            at,
            message: message.into(),
        }
    }
}

/// A token's text: a range of a shared buffer, so that source tokens cost
/// no copy.
#[derive(Clone, Debug)]
pub(super) struct Spelling {
    buf: Arc<str>,
    start: usize,
    end: usize,
}

impl Spelling {
    pub fn new(buf: Arc<str>, start: usize, end: usize) -> Spelling {
        Spelling { buf, start, end }
    }

    pub fn owned(text: &str) -> Spelling {
        Spelling {
            buf: Arc::from(text),
            start: 0,
            end: text.len(),
        }
    }

    pub fn as_str(&self) -> &str {
        self.buf.get(self.start..self.end).unwrap_or_default()
    }
}

/// Sorted macro ids; `None` is the empty set.
pub(super) type HideSet = Option<Arc<[u32]>>;

#[derive(Clone, Debug)]
pub(super) struct Tok {
    pub kind: Kind,
    pub text: Spelling,
    /// Blanks or comments came before it.
    pub space: bool,
    pub hide: HideSet,
    pub at: Origin,
    /// Produced by an expansion (rather than a source token passed through).
    pub expanded: bool,
}

impl Tok {
    pub fn is(&self, punct: &str) -> bool {
        self.kind == Kind::Punct && self.text.as_str() == punct
    }

    pub fn is_ident(&self, name: &str) -> bool {
        self.kind == Kind::Ident && self.text.as_str() == name
    }
}

/// The tokens' text with a single space wherever a token had space before
/// it (none before the first).
pub(super) fn spell(toks: &[Tok]) -> String {
    let mut s = String::new();
    for (i, t) in toks.iter().enumerate() {
        if i > 0 && t.space {
            s.push(' ');
        }
        s.push_str(t.text.as_str());
    }
    s
}
