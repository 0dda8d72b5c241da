//! The preprocessor's lexer: splits source text into C preprocessing tokens
//! (identifiers, pp-numbers, strings, punctuators), blanks, comments and
//! line ends, one lexeme at a time, without allocating.
//!
//! Lexemes are byte ranges of the text, so the driver can copy source text
//! verbatim and map every output byte back to its origin. Every range starts
//! and ends on a character boundary: splits happen only at ASCII bytes or
//! after whole characters. Strings have no escapes (a `"` always ends one,
//! as in Rayshade file names) and end at the line end if unclosed; there are
//! no character constants. A backslash-newline is a splice only in directive
//! lines, where it joins the next line as a blank.

/// What a lexeme is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    /// `[A-Za-z_][A-Za-z0-9_]*`
    Ident,
    /// A C pp-number: `1`, `0.5`, `.5`, `1e-5`, `1x`, `0x1F`.
    Number,
    /// `"…"`, up to the next `"` or, unclosed, to the end of the line.
    Str,
    /// One ASCII punctuation character, or one of the two-character
    /// operators `#if` expressions and `##` need.
    Punct,
    /// Any other character (control characters, non-ASCII).
    Other,
    /// Spaces, tabs, vertical tabs, form feeds and lone carriage returns.
    Blank,
    /// `/* … */` or `// …` (the line end is not part of it).
    Comment,
    /// `\n` or `\r\n`.
    Newline,
    /// Backslash-newline in a directive line.
    Splice,
}

/// A lexeme: its kind and byte range in the text.
#[derive(Clone, Copy, Debug)]
pub(super) struct Lexeme {
    pub kind: Kind,
    pub start: usize,
    pub end: usize,
}

/// A `/*` with no `*/` after it, at this byte offset.
#[derive(Clone, Copy, Debug)]
pub(super) struct UnterminatedComment(pub usize);

const TWO_CHAR_PUNCTS: [&[u8; 2]; 9] = [
    b"##", b"<<", b">>", b"<=", b">=", b"==", b"!=", b"&&", b"||",
];

fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | 0x0b | 0x0c)
}

/// The lexeme at `pos`, or `None` at the end of the text. `pos` must be a
/// character boundary (every lexeme end is one). `directive` turns on
/// splices.
pub(super) fn lex(
    text: &str,
    pos: usize,
    directive: bool,
) -> Result<Option<Lexeme>, UnterminatedComment> {
    let bytes = text.as_bytes();
    let Some(&b) = bytes.get(pos) else {
        return Ok(None);
    };
    let at = |i: usize| bytes.get(i).copied();
    let (kind, end) = match b {
        b'\n' => (Kind::Newline, pos + 1),
        b'\r' if at(pos + 1) == Some(b'\n') => (Kind::Newline, pos + 2),
        b' ' | b'\t' | 0x0b | 0x0c | b'\r' => {
            let mut e = pos + 1;
            while let Some(c) = at(e) {
                if is_blank(c) || (c == b'\r' && at(e + 1) != Some(b'\n')) {
                    e += 1;
                } else {
                    break;
                }
            }
            (Kind::Blank, e)
        }
        b'\\' if directive && at(pos + 1) == Some(b'\n') => (Kind::Splice, pos + 2),
        b'\\' if directive && at(pos + 1) == Some(b'\r') && at(pos + 2) == Some(b'\n') => {
            (Kind::Splice, pos + 3)
        }
        b'/' if at(pos + 1) == Some(b'*') => {
            let rest = text.get(pos + 2..).unwrap_or_default();
            match rest.find("*/") {
                Some(i) => (Kind::Comment, pos + 2 + i + 2),
                None => return Err(UnterminatedComment(pos)),
            }
        }
        b'/' if at(pos + 1) == Some(b'/') => {
            let rest = text.get(pos..).unwrap_or_default();
            let mut e = rest.find('\n').map_or(text.len(), |i| pos + i);
            // The `\r` of a CR LF belongs to the line end, not the comment.
            if e < text.len() && e > pos + 2 && at(e - 1) == Some(b'\r') {
                e -= 1;
            }
            (Kind::Comment, e)
        }
        b'"' => {
            let mut e = pos + 1;
            loop {
                match at(e) {
                    None | Some(b'\n') => break,
                    Some(b'\r') if at(e + 1) == Some(b'\n') => break,
                    Some(b'"') => {
                        e += 1;
                        break;
                    }
                    _ => e += 1,
                }
            }
            (Kind::Str, e)
        }
        b'A'..=b'Z' | b'a'..=b'z' | b'_' => {
            let mut e = pos + 1;
            while at(e).is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_') {
                e += 1;
            }
            (Kind::Ident, e)
        }
        b'0'..=b'9' => (Kind::Number, number_end(bytes, pos)),
        b'.' if at(pos + 1).is_some_and(|c| c.is_ascii_digit()) => {
            (Kind::Number, number_end(bytes, pos))
        }
        _ if b.is_ascii_punctuation() => {
            let two = [b, at(pos + 1).unwrap_or(0)];
            let len = if TWO_CHAR_PUNCTS.iter().any(|p| **p == two) {
                2
            } else {
                1
            };
            (Kind::Punct, pos + len)
        }
        _ => {
            let len = text
                .get(pos..)
                .and_then(|s| s.chars().next())
                .map_or(1, char::len_utf8);
            (Kind::Other, pos + len)
        }
    };
    Ok(Some(Lexeme {
        kind,
        start: pos,
        end,
    }))
}

/// The end of the pp-number starting at `pos`: digits, letters, `_`, `.`,
/// and a sign right after an exponent letter.
fn number_end(bytes: &[u8], pos: usize) -> usize {
    let mut e = pos + 1;
    while let Some(&c) = bytes.get(e) {
        let sign_after_exponent =
            matches!(c, b'+' | b'-') && matches!(bytes.get(e - 1), Some(b'e' | b'E' | b'p' | b'P'));
        if c.is_ascii_alphanumeric() || c == b'_' || c == b'.' || sign_after_exponent {
            e += 1;
        } else {
            break;
        }
    }
    e
}

/// Whether the line starting at `pos` is a directive: its first lexeme
/// other than blanks and comments is `#`.
pub(super) fn starts_directive(text: &str, mut pos: usize) -> Result<bool, UnterminatedComment> {
    while let Some(l) = lex(text, pos, false)? {
        match l.kind {
            Kind::Blank | Kind::Comment => pos = l.end,
            Kind::Punct => return Ok(l.end - l.start == 1 && text.as_bytes()[l.start] == b'#'),
            _ => return Ok(false),
        }
    }
    Ok(false)
}

/// One logical line, as read by `scan_line`.
#[derive(Debug, Default)]
pub(super) struct Line {
    /// The tokens, each with whether blanks or comments came before it.
    pub tokens: Vec<(Lexeme, bool)>,
    /// Offsets of the `\n` bytes the line spans: inside comments and
    /// splices, and the one that ends it.
    pub newlines: Vec<usize>,
    /// Where the next line starts (the end of the text at the last line).
    pub next: usize,
}

/// Reads the logical line starting at `pos`: up to the first line end that
/// is not inside a comment (or, with `directive`, a splice).
pub(super) fn scan_line(
    text: &str,
    mut pos: usize,
    directive: bool,
) -> Result<Line, UnterminatedComment> {
    let mut line = Line::default();
    let mut space = false;
    while let Some(l) = lex(text, pos, directive)? {
        pos = l.end;
        match l.kind {
            Kind::Newline => {
                line.newlines.push(l.end - 1);
                break;
            }
            Kind::Splice => {
                line.newlines.push(l.end - 1);
                space = true;
            }
            Kind::Comment => {
                push_newlines(text, l, &mut line.newlines);
                space = true;
            }
            Kind::Blank => space = true,
            _ => {
                line.tokens.push((l, space));
                space = false;
            }
        }
    }
    line.next = pos;
    Ok(line)
}

/// Appends the offsets of the `\n` bytes inside `l`.
pub(super) fn push_newlines(text: &str, l: Lexeme, out: &mut Vec<usize>) {
    let bytes = text.as_bytes().get(l.start..l.end).unwrap_or_default();
    out.extend(
        bytes
            .iter()
            .enumerate()
            .filter(|(_, &b)| b == b'\n')
            .map(|(i, _)| l.start + i),
    );
}

/// Whether writing `b` right after `a` would lex differently from the two
/// tokens apart (`1` `.5` becoming `1.5`, `/` `*` opening a comment), so
/// that a space must go between them. Only tokens that met by expansion
/// can need it: neighbours in the source were lexed apart already.
pub(super) fn would_paste(a: &str, b: &str) -> bool {
    let Some(c) = b.chars().next() else {
        return false;
    };
    if a.is_empty() {
        return false;
    }
    let mut joined = String::with_capacity(a.len() + c.len_utf8());
    joined.push_str(a);
    joined.push(c);
    match lex(&joined, 0, false) {
        Ok(Some(l)) => l.end != a.len(),
        _ => true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<(Kind, &str)> {
        let mut out = Vec::new();
        let mut pos = 0;
        while let Some(l) = lex(text, pos, true).unwrap() {
            out.push((l.kind, &text[l.start..l.end]));
            pos = l.end;
        }
        out
    }

    #[test]
    fn lexemes_of_a_scene_line() {
        use Kind::*;
        assert_eq!(
            kinds("a-1 1e-5 .5x \"/*x*/\" ##<= é\\\r\n//c\r\n"),
            [
                (Ident, "a"),
                (Punct, "-"),
                (Number, "1"),
                (Blank, " "),
                (Number, "1e-5"),
                (Blank, " "),
                (Number, ".5x"),
                (Blank, " "),
                (Str, "\"/*x*/\""),
                (Blank, " "),
                (Punct, "##"),
                (Punct, "<="),
                (Blank, " "),
                (Other, "é"),
                (Splice, "\\\r\n"),
                (Comment, "//c"),
                (Newline, "\r\n"),
            ]
        );
        assert!(matches!(
            lex("x /* y", 2, false),
            Err(UnterminatedComment(2))
        ));
        assert_eq!(kinds("\"open\nx")[0], (Kind::Str, "\"open"));
    }

    #[test]
    fn paste_avoidance() {
        assert!(would_paste("1", ".5"));
        assert!(would_paste("a", "b"));
        assert!(would_paste("/", "*"));
        assert!(would_paste("<", "<"));
        assert!(!would_paste("wood", ".map"));
        assert!(!would_paste("img", "/x"));
        assert!(!would_paste("-", "-"));
    }
}
