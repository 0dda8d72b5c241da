//! Tokens of the Rayshade language (spec 2.1, 2.4, 2.5): numbers,
//! keywords, identifiers (letters, digits, `.`, `_`, `-`), path names with
//! `/`, and the operators `( ) , + - * / % ^`, taken by longest match, ties
//! going to keyword, then number, then identifier, then path name. So
//! `(x-1)` is one identifier, `1x` is `1` then `x`, `planet.map` is an
//! identifier and `../maps/x.map` a path.
//!
//! glint's additions: CR and form feed count as whitespace, `//` starts a
//! comment to the end of the line (so a path cannot begin with `//`; write
//! one `/`), and `"…"` is a file name. Line markers (`# 12 "file"`) are
//! skipped, since positions come from the preprocessor's map; any other
//! line starting with `#` is an error. Every token keeps the byte offset of
//! its first character, for `Preprocessed::locate`. Bad input never stops
//! the lexer: it yields an `Error` token that the parser reports when it
//! gets there, so errors come in the order of the text.

macro_rules! keywords {
    ($($kw:ident = $($text:literal)|+),* $(,)?) => {
        /// A reserved word; synonyms are one keyword.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Kw { $($kw),* }

        impl Kw {
            pub fn from_word(word: &str) -> Option<Kw> {
                match word {
                    $($($text)|+ => Some(Kw::$kw),)*
                    _ => None,
                }
            }

            /// The (first) spelling, for messages.
            pub fn name(self) -> &'static str {
                match self {
                    $(Kw::$kw => [$($text),+][0],)*
                }
            }
        }
    };
}

keywords! {
    Ambient = "ambient", Aperture = "aperture", Applysurf = "applysurf", Area = "area",
    Atmosphere = "atmosphere", Background = "background", Blob = "blob", Blotch = "blotch",
    Body = "body", Box = "box", Bump = "bump", Checker = "checker", Cloud = "cloud",
    Component = "component", Cone = "cone", Contrast = "contrast", Crop = "crop",
    Cursurf = "cursurf", Cutoff = "cutoff", Cylinder = "cylinder",
    Cylindrical = "cylindrical", Define = "define", Diffuse = "diffuse",
    Difference = "difference", Directional = "directional", Disc = "disc", End = "end",
    Extended = "extended", Extinct = "extinct", Eyep = "eyep", Eyesep = "eyesep", Fbm = "fbm",
    Fbmbump = "fbmbump", Filter = "filter", Focaldist = "focaldist", Fog = "fog",
    Fogdeck = "fogdeck", Fov = "fov", Framelength = "framelength", Frames = "frames",
    Gauss = "gauss", Gloss = "gloss", Grid = "grid", Heightfield = "heightfield",
    Image = "image", Index = "index", Intersect = "intersect", Jitter = "jitter",
    Light = "light", List = "list", Lookp = "lookp", Map = "map", Marble = "marble",
    Maxdepth = "maxdepth", Mist = "mist", Mount = "mount", Name = "name",
    Nojitter = "nojitter", Noshadow = "noshadow", Object = "object", Outfile = "outfile",
    Planar = "planar", Plane = "plane", Point = "point", Poly = "polygon" | "poly",
    Print = "print", Quiet = "quiet", Range = "range", Reflect = "reflect" | "reflective",
    Report = "report", Rotate = "rotate", Sample = "sample", Scale = "scale",
    Screen = "screen" | "resolution", Shadowtransp = "shadowtransp", Shutter = "shutter",
    Sky = "sky", Smooth = "smooth", Specpow = "specpow", Specular = "specular",
    Sphere = "sphere", Spherical = "spherical", Spot = "spot", Starttime = "starttime",
    Stripe = "stripe", Surface = "surface", Textsurf = "textsurf", Texture = "texture",
    Tile = "tile", Torus = "torus", Transform = "transform", Translate = "translate",
    Translu = "translu" | "translucency", Transp = "transp" | "transparent",
    Triangle = "triangle", Triangleuv = "triangleuv", Union = "union", Up = "up", Uv = "uv",
    Verbose = "verbose", Window = "window", Windy = "windy", Wood = "wood",
}

#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Kw(Kw),
    Num(f64),
    Ident(String),
    /// A path name (contains `/`) or a quoted file name.
    Path(String),
    LParen,
    RParen,
    Comma,
    Plus,
    Minus,
    Star,
    Slash,
    Percent,
    Caret,
    /// What could not be read, and why.
    Error(String),
    Eof,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub tok: Tok,
    /// Byte offsets of the first character and just past the last.
    pub start: usize,
    pub end: usize,
}

/// The whole text as tokens, ending with `Eof` at the end of the text.
pub fn tokenize(text: &str) -> Vec<Token> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut line_start = true;
    while i < b.len() {
        let c = b[i];
        match c {
            b'\n' => {
                i += 1;
                line_start = true;
                continue;
            }
            b' ' | b'\t' | b'\r' | b'\x0c' => {
                i += 1;
                continue;
            }
            b'#' if line_start => {
                let end = line_end(b, i);
                if !is_line_marker(&text[i + 1..end]) {
                    out.push(error(
                        i,
                        i + 1,
                        "unexpected preprocessor directive (a line starting with '#')",
                    ));
                }
                i = end;
                continue;
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                match text[i + 2..].find("*/") {
                    Some(k) => i += k + 4,
                    None => {
                        out.push(error(
                            i,
                            i + 2,
                            "unterminated comment (a '/*' without '*/')",
                        ));
                        i = b.len();
                    }
                }
                continue;
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                i = line_end(b, i);
                continue;
            }
            _ => {}
        }
        line_start = false;
        let start = i;
        let single = match c {
            b'(' => Some(Tok::LParen),
            b')' => Some(Tok::RParen),
            b',' => Some(Tok::Comma),
            b'+' => Some(Tok::Plus),
            b'-' => Some(Tok::Minus),
            b'*' => Some(Tok::Star),
            b'%' => Some(Tok::Percent),
            b'^' => Some(Tok::Caret),
            _ => None,
        };
        if let Some(tok) = single {
            out.push(Token {
                tok,
                start,
                end: i + 1,
            });
            i += 1;
            continue;
        }
        if c == b'"' {
            let end = b[i + 1..].iter().position(|&x| x == b'"' || x == b'\n');
            match end.map(|k| i + 1 + k) {
                Some(k) if b[k] == b'"' => {
                    out.push(Token {
                        tok: Tok::Path(text[i + 1..k].to_string()),
                        start,
                        end: k + 1,
                    });
                    i = k + 1;
                }
                _ => {
                    out.push(error(
                        i,
                        i + 1,
                        "unterminated file name (a '\"' without its closing '\"')",
                    ));
                    i = line_end(b, i);
                }
            }
            continue;
        }
        let word = if c.is_ascii_alphabetic() {
            ident_len(b, i)
        } else {
            0
        };
        let number = number_len(b, i);
        let path = path_len(b, i);
        let longest = word.max(number).max(path);
        if longest == 0 && c == b'/' {
            out.push(Token {
                tok: Tok::Slash,
                start,
                end: i + 1,
            });
            i += 1;
            continue;
        }
        if longest == 0 {
            let ch = text[i..].chars().next().unwrap_or('?');
            let shown = if ch.is_ascii_graphic() {
                format!("'{ch}'")
            } else {
                format!("{:?}", ch)
            };
            out.push(error(
                i,
                i + ch.len_utf8(),
                &format!("illegal character {shown}"),
            ));
            i += ch.len_utf8();
            continue;
        }
        let s = &text[i..i + longest];
        let tok = if word == longest {
            Kw::from_word(s).map_or_else(|| Tok::Ident(s.to_string()), Tok::Kw)
        } else if number == longest {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Tok::Num(v),
                _ => Tok::Error(format!("number '{s}' is out of range")),
            }
        } else {
            Tok::Path(s.to_string())
        };
        out.push(Token {
            tok,
            start,
            end: i + longest,
        });
        i += longest;
    }
    out.push(Token {
        tok: Tok::Eof,
        start: b.len(),
        end: b.len(),
    });
    out
}

fn error(start: usize, end: usize, message: &str) -> Token {
    Token {
        tok: Tok::Error(message.to_string()),
        start,
        end,
    }
}

fn line_end(b: &[u8], i: usize) -> usize {
    b[i..]
        .iter()
        .position(|&x| x == b'\n')
        .map_or(b.len(), |k| i + k)
}

/// `# 12 "file" 1 2`, `# 12` or `#line 12 "file"` (after the `#`).
fn is_line_marker(rest: &str) -> bool {
    let rest = rest.trim_start();
    let rest = rest.strip_prefix("line").unwrap_or(rest).trim_start();
    rest.starts_with(|c: char| c.is_ascii_digit())
}

fn is_ident_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, b'.' | b'_' | b'-')
}

/// A letter followed by letters, digits, `.`, `_` and `-`.
fn ident_len(b: &[u8], i: usize) -> usize {
    if !b.get(i).is_some_and(|c| c.is_ascii_alphabetic()) {
        return 0;
    }
    1 + b[i + 1..].iter().take_while(|&&c| is_ident_char(c)).count()
}

fn digits(b: &[u8], i: usize) -> usize {
    b[i.min(b.len())..]
        .iter()
        .take_while(|c| c.is_ascii_digit())
        .count()
}

/// `42`, `42.`, `4.2`, `.5`, each with an optional exponent; `1e5`.
fn number_len(b: &[u8], i: usize) -> usize {
    let whole = digits(b, i);
    let mut n = whole;
    if b.get(i + n) == Some(&b'.') {
        let frac = digits(b, i + n + 1);
        if whole == 0 && frac == 0 {
            return 0;
        }
        n += 1 + frac;
    } else if whole == 0 {
        return 0;
    }
    if matches!(b.get(i + n), Some(b'e' | b'E')) {
        let mut k = n + 1;
        if matches!(b.get(i + k), Some(b'+' | b'-')) {
            k += 1;
        }
        let e = digits(b, i + k);
        if e > 0 {
            n = k + e;
        }
    }
    n
}

/// `[/]{component/}final`: components `.`, `..` or identifiers, the final
/// one an identifier. Only the longest prefix that ends in an identifier
/// counts, so `pi/2` gives just `pi` (no longer than the identifier).
fn path_len(b: &[u8], i: usize) -> usize {
    let mut k = i;
    if b.get(k) == Some(&b'/') {
        k += 1;
    }
    let mut best = 0;
    loop {
        let id = ident_len(b, k);
        if id > 0 {
            best = k + id - i;
            k += id;
        } else if b[k.min(b.len())..].starts_with(b"../") {
            k += 2;
        } else if b[k.min(b.len())..].starts_with(b"./") {
            k += 1;
        } else {
            break;
        }
        if b.get(k) == Some(&b'/') && b.get(k + 1) != Some(&b'/') && b.get(k + 1) != Some(&b'*') {
            k += 1;
        } else {
            break;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(text: &str) -> Vec<Tok> {
        tokenize(text)
            .into_iter()
            .map(|t| t.tok)
            .filter(|t| *t != Tok::Eof)
            .collect()
    }

    fn id(s: &str) -> Tok {
        Tok::Ident(s.to_string())
    }

    fn path(s: &str) -> Tok {
        Tok::Path(s.to_string())
    }

    #[test]
    fn identifiers_take_dots_dashes_and_underscores() {
        assert_eq!(toks("(x-1)"), vec![Tok::LParen, id("x-1"), Tok::RParen]);
        assert_eq!(
            toks("(x - 1)"),
            vec![Tok::LParen, id("x"), Tok::Minus, Tok::Num(1.0), Tok::RParen]
        );
        assert_eq!(
            toks("planet.map my-surf tile_3"),
            vec![id("planet.map"), id("my-surf"), id("tile_3")]
        );
        assert_eq!(
            toks("spheres sphere1 box.x Sphere"),
            vec![id("spheres"), id("sphere1"), id("box.x"), id("Sphere")]
        );
    }

    #[test]
    fn numbers_stop_where_their_form_ends() {
        assert_eq!(toks("1x"), vec![Tok::Num(1.0), id("x")]);
        assert_eq!(
            toks("42. 4.2 4.2e3 .5 .5E-2 1e5"),
            [42.0, 4.2, 4200.0, 0.5, 0.005, 1e5].map(Tok::Num).to_vec()
        );
        assert_eq!(toks("1e"), vec![Tok::Num(1.0), id("e")]);
        assert_eq!(toks("2e-x"), vec![Tok::Num(2.0), id("e-x")]);
        assert_eq!(toks("-.5"), vec![Tok::Minus, Tok::Num(0.5)]);
        assert!(matches!(toks("1e999")[0], Tok::Error(_)));
    }

    #[test]
    fn keywords_are_whole_words_and_synonyms_merge() {
        assert_eq!(toks("sphere"), vec![Tok::Kw(Kw::Sphere)]);
        assert_eq!(
            toks("polygon poly"),
            vec![Tok::Kw(Kw::Poly), Tok::Kw(Kw::Poly)]
        );
        assert_eq!(
            toks("reflective resolution translucency transparent"),
            [Kw::Reflect, Kw::Screen, Kw::Translu, Kw::Transp]
                .map(Tok::Kw)
                .to_vec()
        );
        assert_eq!(
            toks("samples rotd time"),
            vec![id("samples"), id("rotd"), id("time")]
        );
    }

    #[test]
    fn path_names_need_a_slash_and_end_in_an_identifier() {
        assert_eq!(
            toks("/usr/u/utah/img/mandrill.rle"),
            vec![path("/usr/u/utah/img/mandrill.rle")]
        );
        assert_eq!(
            toks("../maps/wood.map ./x.rle maps/x.map"),
            vec![
                path("../maps/wood.map"),
                path("./x.rle"),
                path("maps/x.map")
            ]
        );
        assert_eq!(toks("(a/b)"), vec![Tok::LParen, path("a/b"), Tok::RParen]);
        assert_eq!(
            toks("(pi/2)"),
            vec![
                Tok::LParen,
                id("pi"),
                Tok::Slash,
                Tok::Num(2.0),
                Tok::RParen
            ]
        );
        assert_eq!(toks("a/ b"), vec![id("a"), Tok::Slash, id("b")]);
        assert_eq!(toks("\"my file.png\""), vec![path("my file.png")]);
    }

    #[test]
    fn comments_whitespace_and_line_markers_are_skipped() {
        assert_eq!(
            toks("a /* b\n c */ d // e f\r\n\x0cg"),
            vec![id("a"), id("d"), id("g")]
        );
        assert_eq!(
            toks("# 12 \"x.ray\"\n#line 3\nsphere"),
            vec![Tok::Kw(Kw::Sphere)]
        );
        assert!(matches!(toks("#define X 1")[0], Tok::Error(_)));
        assert!(matches!(toks("a # b")[1], Tok::Error(_)));
        assert!(matches!(toks("/* open")[0], Tok::Error(_)));
        assert!(matches!(toks("é")[0], Tok::Error(_)));
    }

    #[test]
    fn tokens_keep_their_offsets() {
        let t = tokenize("sphere  1.5\n x");
        assert_eq!((t[0].start, t[0].end), (0, 6));
        assert_eq!((t[1].start, t[1].end), (8, 11));
        assert_eq!((t[2].start, t[3].start), (13, 14));
        assert_eq!(t[3].tok, Tok::Eof);
    }
}
