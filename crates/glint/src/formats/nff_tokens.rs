//! The NFF tokeniser: splits scene text into whitespace-separated tokens
//! and drops `#` comments, tracking line and column for error messages.
//!
//! NFF is a token stream, not a line format (nff.md, "Lexical rules"): an
//! entity's numbers may span lines, so the reader asks for one token at a
//! time and never looks at line ends. The scan runs over bytes with no
//! allocation per token; a token's column is only worked out (by counting
//! characters from the start of its line) when a message needs it.

/// A 1-based place in the text, as `FILE:LINE:COLUMN` prints it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Position {
    pub line: usize,
    pub column: usize,
}

/// One token: a maximal run of bytes that are neither whitespace nor `#`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Token<'a> {
    pub text: &'a str,
    /// Byte offset of the token's first byte.
    start: usize,
    line: usize,
    /// Byte offset at which the token's line starts.
    line_start: usize,
}

impl Token<'_> {
    /// Whether the token is meant as a number: it starts like one (digit,
    /// sign or point) or is one of the words `f32` parsing accepts (`inf`,
    /// `nan`, ...). Used to tell an optional trailing number from the next
    /// keyword, and a malformed number from an unknown keyword.
    pub fn looks_numeric(&self) -> bool {
        match self.text.as_bytes().first() {
            Some(b'0'..=b'9' | b'+' | b'-' | b'.') => true,
            _ => self.text.parse::<f32>().is_ok(),
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Lexer<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
    line_start: usize,
}

/// Whitespace as nff.md means it; `\r` and `\n` are handled apart because
/// they end lines.
#[inline]
fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | 0x0b | 0x0c)
}

/// Whether `b` ends a token (or comes between two).
#[inline]
pub(super) fn ends_token(b: u8) -> bool {
    is_blank(b) || matches!(b, b'\n' | b'\r' | b'#')
}

impl<'a> Lexer<'a> {
    pub fn new(text: &'a str) -> Lexer<'a> {
        Lexer {
            text,
            pos: 0,
            line: 1,
            line_start: 0,
        }
    }

    /// The next token, or `None` at the end of the text.
    #[inline]
    pub fn next_token(&mut self) -> Option<Token<'a>> {
        self.skip_blanks_and_comments();
        let bytes = self.text.as_bytes();
        let start = self.pos;
        while bytes.get(self.pos).is_some_and(|&b| !ends_token(b)) {
            self.pos += 1;
        }
        if start == self.pos {
            return None;
        }
        // Tokens end only at ASCII bytes, which are always character
        // boundaries, so this slice cannot fail; `get` keeps that panic-free
        // even so.
        let text = self.text.get(start..self.pos).unwrap_or_default();
        Some(Token {
            text,
            start,
            line: self.line,
            line_start: self.line_start,
        })
    }

    /// The token `next_token` would return, without consuming it.
    #[inline]
    pub fn peek_token(&self) -> Option<Token<'a>> {
        let mut ahead = *self;
        ahead.next_token()
    }

    /// Bytes not yet read: an upper bound on what a count in the file can
    /// honestly announce, used to cap allocations.
    pub fn remaining_bytes(&self) -> usize {
        self.text.len().saturating_sub(self.pos)
    }

    pub fn position_of(&self, token: &Token) -> Position {
        self.position_at(token.line, token.line_start, token.start)
    }

    /// Where the text ends; meant for after `next_token` has returned `None`.
    pub fn end_position(&self) -> Position {
        let mut end = *self;
        end.skip_blanks_and_comments();
        end.position_at(end.line, end.line_start, end.text.len())
    }

    fn position_at(&self, line: usize, line_start: usize, offset: usize) -> Position {
        // Columns count characters, not bytes, so that they match what an
        // editor shows for UTF-8 text.
        let before = self.text.get(line_start..offset).unwrap_or_default();
        Position {
            line,
            column: before.chars().count() + 1,
        }
    }

    fn skip_blanks_and_comments(&mut self) {
        let bytes = self.text.as_bytes();
        while let Some(&b) = bytes.get(self.pos) {
            match b {
                b'\n' => {
                    self.pos += 1;
                    self.start_line();
                }
                b'\r' => {
                    self.pos += 1;
                    // CR LF ends one line, at the LF; a lone CR (old Mac
                    // text) ends one by itself.
                    if bytes.get(self.pos) != Some(&b'\n') {
                        self.start_line();
                    }
                }
                b'#' => {
                    while bytes
                        .get(self.pos)
                        .is_some_and(|&c| c != b'\n' && c != b'\r')
                    {
                        self.pos += 1;
                    }
                }
                _ if is_blank(b) => self.pos += 1,
                _ => break,
            }
        }
    }

    fn start_line(&mut self) {
        self.line += 1;
        self.line_start = self.pos;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tokens(text: &str) -> Vec<(&str, usize, usize)> {
        let mut lexer = Lexer::new(text);
        let mut out = Vec::new();
        while let Some(t) = lexer.next_token() {
            let p = lexer.position_of(&t);
            out.push((t.text, p.line, p.column));
        }
        out
    }

    #[test]
    fn splits_on_any_whitespace_and_tracks_positions() {
        assert_eq!(
            tokens("s 1\t2\r\n  3 4\n\nc"),
            vec![
                ("s", 1, 1),
                ("1", 1, 3),
                ("2", 1, 5),
                ("3", 2, 3),
                ("4", 2, 5),
                ("c", 4, 1)
            ]
        );
    }

    #[test]
    fn comments_run_to_the_end_of_the_line_even_right_after_a_token() {
        assert_eq!(
            tokens("# head\n1.0#x y\n2 # z\r\n3"),
            vec![("1.0", 2, 1), ("2", 3, 1), ("3", 4, 1)]
        );
    }

    #[test]
    fn lone_carriage_returns_end_lines() {
        assert_eq!(
            tokens("a\rb\r\rc"),
            vec![("a", 1, 1), ("b", 2, 1), ("c", 4, 1)]
        );
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        assert_eq!(tokens("é ü x"), vec![("é", 1, 1), ("ü", 1, 3), ("x", 1, 5)]);
    }

    #[test]
    fn end_position_is_past_trailing_comments() {
        let mut lexer = Lexer::new("s 1\n# done\n");
        while lexer.next_token().is_some() {}
        assert_eq!(lexer.end_position(), Position { line: 3, column: 1 });
        let mut lexer = Lexer::new("ab  ");
        while lexer.next_token().is_some() {}
        assert_eq!(lexer.end_position(), Position { line: 1, column: 5 });
    }

    #[test]
    fn peeking_does_not_consume() {
        let mut lexer = Lexer::new("1 x");
        assert_eq!(lexer.peek_token().map(|t| t.text), Some("1"));
        assert_eq!(lexer.next_token().map(|t| t.text), Some("1"));
        let x = lexer.peek_token().unwrap();
        assert!(!x.looks_numeric());
        assert_eq!(lexer.next_token().map(|t| t.text), Some("x"));
        assert!(lexer.next_token().is_none());
    }

    #[test]
    fn numeric_looking_tokens() {
        let mut lexer = Lexer::new("-1 .5 +2 1abc inf NaN s pp é");
        let mut looks = Vec::new();
        while let Some(t) = lexer.next_token() {
            looks.push(t.looks_numeric());
        }
        assert_eq!(
            looks,
            [true, true, true, true, true, true, false, false, false]
        );
    }
}
