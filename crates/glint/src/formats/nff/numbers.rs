//! Reading numbers for the NFF reader: finite numbers, triples, vertex and
//! plane records and whole-number counts, each named (`What`) so that a
//! message says which number was expected and what was found instead.
//! `f32::from_str` also takes `nan`, `inf` and overflowing literals; none
//! of them is a coordinate, and each is refused.

use std::fmt;

use super::{quote, Reader, Result};
use crate::formats::decimal::short_decimal;
use crate::formats::nff_tokens::Token;
use crate::math::{Color, Vec3};

pub(super) const XYZ: [&str; 3] = ["x", "y", "z"];
const RGB: [&str; 3] = ["r", "g", "b"];
const VERTEX_PARTS: [&str; 6] = ["x", "y", "z", "nx", "ny", "nz"];
const PLANE_PARTS: [&str; 4] = ["nx", "ny", "nz", "d"];

/// Which number the reader is after, so that a message can name it. Plain
/// data, formatted only when a message is made.
#[derive(Clone, Copy, Debug)]
pub(super) enum What {
    /// `sphere radius`
    Named(&'static str),
    /// One coordinate of a point or colour: `light colour` and `g`.
    Part(&'static str, &'static str),
    /// Component `part` (an index into `VERTEX_PARTS`) of vertex `index`
    /// (0-based) of a `count`-vertex polygon or patch.
    Vertex {
        shape: &'static str,
        index: usize,
        count: usize,
        part: usize,
    },
    /// Number `part` (an index into `PLANE_PARTS`) of plane `index` (0-based)
    /// of a `count`-plane polyhedron.
    Plane {
        index: usize,
        count: usize,
        part: usize,
    },
}

impl What {
    /// What the message says was expected.
    fn expected(&self) -> String {
        match *self {
            // At the start of a vertex the likely mistake is a count larger
            // than the vertices given, so say how many are still missing.
            What::Vertex {
                shape,
                index,
                count,
                part: 0,
            } => {
                let left = count - index;
                let noun = if left == 1 { "vertex" } else { "vertices" };
                format!("{left} more {shape} {noun}")
            }
            What::Plane {
                index,
                count,
                part: 0,
            } => {
                let left = count - index;
                let noun = if left == 1 { "plane" } else { "planes" };
                format!("{left} more polyhedron {noun}")
            }
            _ => format!("a number ({self})"),
        }
    }
}

impl fmt::Display for What {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match *self {
            What::Named(name) => f.write_str(name),
            What::Part(name, part) => write!(f, "{name} {part}"),
            What::Vertex {
                shape,
                index,
                count,
                part,
            } => {
                let part = VERTEX_PARTS.get(part).copied().unwrap_or("?");
                write!(f, "{shape} vertex {} of {count}, {part}", index + 1)
            }
            What::Plane { index, count, part } => {
                let part = PLANE_PARTS.get(part).copied().unwrap_or("?");
                write!(f, "polyhedron plane {} of {count}, {part}", index + 1)
            }
        }
    }
}

impl<'a> Reader<'a> {
    pub(super) fn number(&mut self, what: What) -> Result<f32> {
        self.number_token(what).map(|(value, _)| value)
    }

    /// The next number and its token, which later checks point at.
    pub(super) fn number_token(&mut self, what: What) -> Result<(f32, Token<'a>)> {
        let Some(token) = self.lexer.next_token() else {
            let message = format!("expected {}, found end of file", what.expected());
            return Err(self.error_at_end(message));
        };
        // `f32::from_str` also takes `nan`, `inf`, `infinity` and turns
        // `1e999` into infinity; none of them is a coordinate. Most
        // numerals are short, and read faster without it.
        let value = match short_decimal(token.text) {
            Some(value) => Ok(value),
            None => token.text.parse::<f32>(),
        };
        match value {
            Ok(value) if value.is_finite() => Ok((value, token)),
            Ok(_) => {
                let message = format!(
                    "expected a finite number ({what}), found {}",
                    quote(token.text)
                );
                Err(self.error_at(&token, message))
            }
            Err(_) => {
                let message = format!("expected {}, found {}", what.expected(), quote(token.text));
                Err(self.error_at(&token, message))
            }
        }
    }

    /// Three numbers named `name x`, `name y`, `name z` (or r, g, b), and the
    /// first one's token.
    pub(super) fn triple(
        &mut self,
        name: &'static str,
        parts: [&'static str; 3],
    ) -> Result<(Vec3, Token<'a>)> {
        let (x, first) = self.number_token(What::Part(name, parts[0]))?;
        let y = self.number(What::Part(name, parts[1]))?;
        let z = self.number(What::Part(name, parts[2]))?;
        Ok((Vec3::new(x, y, z), first))
    }

    pub(super) fn vec3(&mut self, name: &'static str) -> Result<Vec3> {
        self.triple(name, XYZ).map(|(v, _)| v)
    }

    pub(super) fn color(&mut self, name: &'static str) -> Result<Color> {
        self.triple(name, RGB).map(|(v, _)| v)
    }

    /// Three components of a polygon or patch vertex record, from `first`.
    pub(super) fn vertex_triple(
        &mut self,
        shape: &'static str,
        index: usize,
        count: usize,
        first: usize,
    ) -> Result<(Vec3, Token<'a>)> {
        let what = |part| What::Vertex {
            shape,
            index,
            count,
            part,
        };
        let (x, token) = self.number_token(what(first))?;
        let y = self.number(what(first + 1))?;
        let z = self.number(what(first + 2))?;
        Ok((Vec3::new(x, y, z), token))
    }

    /// A whole number in `min..=max`, written with digits only (no sign,
    /// point or exponent: counts and pixels are not measurements).
    pub(super) fn whole_number(
        &mut self,
        expected: &str,
        min: u64,
        max: u64,
    ) -> Result<(u64, Token<'a>)> {
        let Some(token) = self.lexer.next_token() else {
            return Err(self.error_at_end(format!("expected {expected}, found end of file")));
        };
        let digits = token.text.bytes().all(|b| b.is_ascii_digit());
        match token.text.parse::<u64>() {
            Ok(n) if digits && (min..=max).contains(&n) => Ok((n, token)),
            _ => {
                let message = format!("expected {expected}, found {}", quote(token.text));
                Err(self.error_at(&token, message))
            }
        }
    }

    pub(super) fn vertex_count(&mut self, shape: &str) -> Result<usize> {
        let expected = format!("a {shape} vertex count (a whole number, at least 3)");
        // A count too large for memory still reads; it fails at the end of
        // the file like any other count larger than what follows.
        let max = usize::MAX as u64;
        Ok(self.whole_number(&expected, 3, max)?.0 as usize)
    }

    pub(super) fn resolution(&mut self, name: &str) -> Result<u32> {
        let expected = format!("a positive whole number (view resolution {name})");
        Ok(self.whole_number(&expected, 1, u32::MAX.into())?.0 as u32)
    }
}

#[cfg(test)]
mod tests {
    use crate::formats::nff::tests::{assert_fails, fail, only_shape, scene, view_with};
    use crate::math::Vec3;
    use crate::shapes::Shape;

    // --- good input -------------------------------------------------------

    #[test]
    fn exponents_and_signs() {
        let s = scene("s 5.14416e-18 -1.5E+2 +.5 1e3\n");
        let Shape::Sphere(sp) = only_shape(&s) else {
            panic!("not a sphere")
        };
        assert_eq!(sp.center, Vec3::new(5.14416e-18, -150.0, 0.5));
        assert_eq!(sp.radius, 1000.0);
    }

    // --- bad input: one test per rule -------------------------------------

    #[test]
    fn missing_number_at_end_of_file() {
        assert_fails(
            "s 0 0 0",
            8,
            8,
            &["expected a number (sphere radius)", "found end of file"],
        );
        // With a trailing newline the end of the file is on the next line.
        assert_fails(
            "s 0 0 0\n",
            9,
            1,
            &["expected a number (sphere radius)", "found end of file"],
        );
    }

    #[test]
    fn word_where_a_number_belongs() {
        assert_fails(
            "s 0 0 0 abc\n",
            8,
            9,
            &["expected a number (sphere radius), found 'abc'"],
        );
        assert_fails(
            "l 1 two 3\n",
            8,
            5,
            &["expected a number (light position y), found 'two'"],
        );
        assert_fails(
            "f 1 1 1 1 0 0 0\ns 0 0 0 1\n",
            9,
            1,
            &["expected a number (surface ior), found 's'"],
        );
        assert_fails(
            "c 0 0 0 1 0 0 1 0.5x\n",
            8,
            17,
            &["expected a number (cone apex radius), found '0.5x'"],
        );
        assert_fails(
            "b 0 0 é\n",
            8,
            7,
            &["expected a number (background b), found 'é'"],
        );
        // A partial colour after a light is a broken colour, not white.
        assert_fails(
            "l 1 2 3 0.5 s 0 0 0 1\n",
            8,
            13,
            &["expected a number (light colour g), found 's'"],
        );
    }

    #[test]
    fn polygon_count_below_three() {
        for count in ["2", "0", "-1", "1.5", "3x", "many"] {
            assert_fails(
                &format!("p {count}\n0 0 0\n1 0 0\n0 1 0\n"),
                8,
                3,
                &[
                    "expected a polygon vertex count (a whole number, at least 3)",
                    &format!("found '{count}'"),
                ],
            );
        }
        assert_fails(
            "pp 2\n",
            8,
            4,
            &["expected a patch vertex count", "found '2'"],
        );
        assert_fails(
            "p",
            8,
            2,
            &["expected a polygon vertex count", "found end of file"],
        );
    }

    #[test]
    fn count_larger_than_the_vertices_that_follow() {
        assert_fails(
            "p 3\n0 0 0\n",
            10,
            1,
            &["expected 2 more polygon vertices, found end of file"],
        );
        assert_fails(
            "p 4\n0 0 0\n1 0 0\n0 1 0\ns 0 0 0 1\n",
            12,
            1,
            &["expected 1 more polygon vertex, found 's'"],
        );
        assert_fails(
            "p 3\n0 0 0\n1 0 0\n0 1",
            11,
            4,
            &["expected a number (polygon vertex 3 of 3, z), found end of file"],
        );
        assert_fails(
            "pp 3\n0 0 0 0 0 1\n1 0 0 0 0\n",
            11,
            1,
            &["expected a number (patch vertex 2 of 3, nz), found end of file"],
        );
        assert_fails(
            "pp 3\n0 0 0 0 0 1\np 3",
            10,
            1,
            &["expected 2 more patch vertices, found 'p'"],
        );
    }

    #[test]
    fn nan_and_infinity_in_any_spelling() {
        for (word, body) in [
            ("nan", "s 0 0 0 nan\n"),
            ("NaN", "s 0 0 0 NaN\n"),
            ("inf", "s 0 0 0 inf\n"),
            ("-infinity", "s 0 0 0 -infinity\n"),
            ("+Inf", "s 0 0 0 +Inf\n"),
            ("1e999", "s 0 0 0 1e999\n"),
            ("-3.5e39", "s 0 0 0 -3.5e39\n"),
        ] {
            assert_fails(
                body,
                8,
                9,
                &[&format!(
                    "expected a finite number (sphere radius), found '{word}'"
                )],
            );
        }
        assert_fails(
            "p 3\n0 0 0\n1 inf 0\n",
            10,
            3,
            &["expected a finite number (polygon vertex 2 of 3, y), found 'inf'"],
        );
        let (line, column, message) = fail(&view_with("4 4", "nan", "0 0 5", "0 1 0"));
        assert_eq!(
            (line, column, message.as_str()),
            (5, 7, "expected a finite number (view angle), found 'nan'")
        );
    }
}
