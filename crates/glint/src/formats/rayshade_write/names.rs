//! Names in the written text: surfaces (`s0`, `s1`, … in table order, as
//! the Scene keeps no surface names), object definitions (their own name
//! where the reader would take it back, else a generated one), and file
//! names (bare where the lexer reads them as one identifier or path name,
//! else quoted, glint's extension).

use std::collections::HashSet;
use std::path::Path;

use crate::formats::rayshade::lexer::{tokenize, Tok};
use crate::scene::Scene;

/// Words the reader treats specially where a statement starts or after
/// numbers (glint's extensions), kept out of names so they cannot be
/// misread.
const RESERVED_WORDS: [&str; 2] = ["hyperboloid", "capped"];

/// The one token `text` lexes as, if it is exactly one.
fn single_token(text: &str) -> Option<Tok> {
    let toks = tokenize(text);
    match toks.as_slice() {
        [t, end] if end.tok == Tok::Eof && t.start == 0 && t.end == text.len() => {
            Some(t.tok.clone())
        }
        _ => None,
    }
}

/// Whether `name` reads back as the identifier `name` (not a keyword).
pub(super) fn is_identifier(name: &str) -> bool {
    !RESERVED_WORDS.contains(&name)
        && matches!(single_token(name), Some(Tok::Ident(s)) if s == name)
}

/// The name of surface `k`.
pub(super) fn surface_name(k: usize) -> String {
    format!("s{k}")
}

/// The name each definition is written under, by `ObjectId`: its own when
/// it is an identifier no earlier definition took, else `defK` (made unique
/// against every other name).
pub fn object_names(scene: &Scene) -> Vec<String> {
    let mut taken = HashSet::new();
    let own: Vec<Option<&str>> = scene
        .objects
        .iter()
        .map(|o| {
            o.name
                .as_deref()
                .filter(|n| is_identifier(n) && taken.insert(n.to_string()))
        })
        .collect();
    own.iter()
        .enumerate()
        .map(|(k, name)| match name {
            Some(n) => n.to_string(),
            None => {
                let mut candidate = format!("def{k}");
                let mut n = 1;
                while !taken.insert(candidate.clone()) {
                    candidate = format!("def{k}_{n}");
                    n += 1;
                }
                candidate
            }
        })
        .collect()
}

/// A file name as the reader reads it back to `path`.
pub(super) fn file_name(path: &Path) -> Result<String, String> {
    let Some(text) = path.to_str() else {
        return Err(format!("the file name {} is not UTF-8", path.display()));
    };
    match single_token(text) {
        Some(Tok::Ident(s) | Tok::Path(s))
            if s == text && !text.starts_with('"') && !RESERVED_WORDS.contains(&text) =>
        {
            Ok(text.to_string())
        }
        _ if !text.is_empty() && !text.contains(['"', '\n', '\r']) => Ok(format!("\"{text}\"")),
        _ => Err(format!(
            "the file name {text:?} can be written neither bare nor quoted"
        )),
    }
}
