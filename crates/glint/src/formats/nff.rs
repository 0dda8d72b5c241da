//! NFF reader: turns the text of a Standard Procedural Databases scene into a
//! `Scene`, following `spec/nff.md` and its "glint's rules for bad input".
//!
//! The text is read as a token stream (`nff_tokens`), one entity at a time,
//! so an entity's numbers may be spread over any number of lines. Anything
//! malformed stops the read with an `Error::Parse` that points at the
//! offending token (or at the end of the file when a token is missing) and
//! says what was expected and what was found. Counts in the file are never
//! trusted for allocation. Two choices go beyond nff.md:
//! - a patch (`pp`) whose first three vertices are collinear is accepted,
//!   because the reference SPD teapot (`teapot-s1.nff`) has four such
//!   zero-area slivers at the spout tip; polygons (`p`) must not have one.
//! - a second `v` or `b` is an error rather than silently overriding the
//!   first, since the file is then ambiguous.
//!
//! One keyword goes beyond NFF: `ph`, a convex polyhedron given as planes,
//! glint's extension (docs/nff-extensions.md). `NffOptions::strict` refuses
//! it, for files that must stay readable by other NFF programs.

use std::fmt;
use std::path::Path;

use glam::DVec3;

use super::nff_tokens::{Lexer, Token};
use crate::error::Error;
use crate::math::{Color, Vec3};
use crate::scene::{Camera, Light, Material, Scene, SceneSink, TreeBuilder};
use crate::shapes::{Cone, Patch, Plane, Polygon, Polyhedron, PolyhedronError, Shape, Sphere};

#[derive(Clone, Debug, Default)]
pub struct NffOptions {
    /// Skip unknown keywords, and the numbers that follow them, with a
    /// warning instead of failing.
    pub lenient: bool,
    /// Plain NFF only: glint's extension `ph` is refused like an unknown
    /// keyword (and so skipped in lenient mode).
    pub strict: bool,
}

#[derive(Clone, Debug)]
pub struct NffScene {
    pub scene: Scene,
    /// `FILE:LINE:COLUMN: message` lines for what lenient mode skipped.
    pub warnings: Vec<String>,
}

/// Reads NFF `text`; `file` names it in messages and becomes `scene.name`.
pub fn parse(text: &str, file: &str, options: &NffOptions) -> crate::Result<NffScene> {
    Reader::new(text, file, options).read()
}

/// Reads the NFF file at `path`, named in messages as given.
pub fn read_path(path: &Path, options: &NffOptions) -> crate::Result<NffScene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    // Old files may carry Latin-1 in comments; invalid bytes become U+FFFD,
    // which is harmless in a comment and an error anywhere else.
    let text = String::from_utf8_lossy(&bytes);
    parse(&text, &path.display().to_string(), options)
}

const KEYWORDS: &str = "v, b, l, f, s, c, p, pp";
const VIEW_ORDER: [&str; 6] = ["from", "at", "up", "angle", "hither", "resolution"];
const XYZ: [&str; 3] = ["x", "y", "z"];
const RGB: [&str; 3] = ["r", "g", "b"];
const VERTEX_PARTS: [&str; 6] = ["x", "y", "z", "nx", "ny", "nz"];
const PLANE_PARTS: [&str; 4] = ["nx", "ny", "nz", "d"];

/// Which number the reader is after, so that a message can name it. Plain
/// data, formatted only when a message is made.
#[derive(Clone, Copy, Debug)]
enum What {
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

/// A token as messages show it: quoted, control characters escaped, and cut
/// short so that a runaway token cannot flood the terminal.
fn quote(text: &str) -> String {
    const LIMIT: usize = 40;
    let mut out = String::from("'");
    for (i, c) in text.chars().enumerate() {
        if i == LIMIT {
            out.push_str("...");
            break;
        }
        out.extend(c.escape_debug());
    }
    out.push('\'');
    out
}

fn show(v: Vec3) -> String {
    format!("({} {} {})", v.x, v.y, v.z)
}

/// `n` at unit length, or `None` when it has no direction. Vectors already
/// unit-length to within rounding are kept bit for bit: normalising an `f32`
/// unit vector again changes about a third of them in the last bit, which
/// would stop a scene written by `nff_write` from reading back identical.
/// Scaling by the largest component first keeps tiny and huge vectors from
/// underflowing or overflowing.
fn unit_normal(n: Vec3) -> Option<Vec3> {
    if (n.length_squared() - 1.0).abs() <= 8.0 * f32::EPSILON {
        return Some(n);
    }
    let largest = n.abs().max_element();
    if largest > 0.0 {
        (n / largest).try_normalize()
    } else {
        None
    }
}

struct Reader<'a> {
    lexer: Lexer<'a>,
    file: &'a str,
    lenient: bool,
    strict: bool,
    /// Where the entities go, in file order.
    builder: TreeBuilder,
    warnings: Vec<String>,
    /// Materials given so far (`f` lines).
    materials: u64,
    /// Lines of the first `v`, `b` and object, for the ordering rules.
    view_line: Option<usize>,
    background_line: Option<usize>,
    first_object_line: Option<usize>,
}

type Result<T> = crate::Result<T>;

impl<'a> Reader<'a> {
    fn new(text: &'a str, file: &'a str, options: &NffOptions) -> Reader<'a> {
        Reader {
            lexer: Lexer::new(text),
            file,
            lenient: options.lenient,
            strict: options.strict,
            builder: TreeBuilder::new(file),
            warnings: Vec::new(),
            materials: 0,
            view_line: None,
            background_line: None,
            first_object_line: None,
        }
    }

    fn read(mut self) -> Result<NffScene> {
        while let Some(keyword) = self.lexer.next_token() {
            self.entity(keyword)?;
        }
        if self.view_line.is_none() {
            return Err(self.error_at_end("expected a view 'v', found end of file".into()));
        }
        Ok(NffScene {
            scene: self.builder.finish(),
            warnings: self.warnings,
        })
    }

    fn entity(&mut self, keyword: Token<'a>) -> Result<()> {
        match keyword.text {
            "v" => self.view(&keyword),
            "b" => self.background(&keyword),
            "l" => self.light(&keyword),
            "f" => self.surface(),
            "ph" if self.strict => self.unknown(&keyword),
            "s" | "c" | "p" | "pp" | "ph" => {
                self.check_object_order(&keyword)?;
                let shape = match keyword.text {
                    "s" => self.sphere()?,
                    "c" => self.cone()?,
                    "p" => self.polygon(&keyword)?,
                    "pp" => self.patch()?,
                    _ => self.polyhedron(&keyword)?,
                };
                self.push_object(shape);
                Ok(())
            }
            _ => self.unknown(&keyword),
        }
    }

    // --- errors -----------------------------------------------------------

    fn error_at(&self, token: &Token, message: String) -> Error {
        let p = self.lexer.position_of(token);
        self.error(p.line, p.column, message)
    }

    fn error_at_end(&self, message: String) -> Error {
        let p = self.lexer.end_position();
        self.error(p.line, p.column, message)
    }

    fn error(&self, line: usize, column: usize, message: String) -> Error {
        Error::Parse {
            file: self.file.to_string(),
            line,
            column,
            message,
        }
    }

    fn line_of(&self, token: &Token) -> usize {
        self.lexer.position_of(token).line
    }

    // --- numbers ----------------------------------------------------------

    fn number(&mut self, what: What) -> Result<f32> {
        self.number_token(what).map(|(value, _)| value)
    }

    /// The next number and its token, which later checks point at.
    fn number_token(&mut self, what: What) -> Result<(f32, Token<'a>)> {
        let Some(token) = self.lexer.next_token() else {
            let message = format!("expected {}, found end of file", what.expected());
            return Err(self.error_at_end(message));
        };
        // `f32::from_str` also takes `nan`, `inf`, `infinity` and turns
        // `1e999` into infinity; none of them is a coordinate.
        match token.text.parse::<f32>() {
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
    fn triple(
        &mut self,
        name: &'static str,
        parts: [&'static str; 3],
    ) -> Result<(Vec3, Token<'a>)> {
        let (x, first) = self.number_token(What::Part(name, parts[0]))?;
        let y = self.number(What::Part(name, parts[1]))?;
        let z = self.number(What::Part(name, parts[2]))?;
        Ok((Vec3::new(x, y, z), first))
    }

    fn vec3(&mut self, name: &'static str) -> Result<Vec3> {
        self.triple(name, XYZ).map(|(v, _)| v)
    }

    fn color(&mut self, name: &'static str) -> Result<Color> {
        self.triple(name, RGB).map(|(v, _)| v)
    }

    /// Three components of a polygon or patch vertex record, from `first`.
    fn vertex_triple(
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
    fn whole_number(&mut self, expected: &str, min: u64, max: u64) -> Result<(u64, Token<'a>)> {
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

    fn vertex_count(&mut self, shape: &str) -> Result<usize> {
        let expected = format!("a {shape} vertex count (a whole number, at least 3)");
        // A count too large for memory still reads; it fails at the end of
        // the file like any other count larger than what follows.
        let max = usize::MAX as u64;
        Ok(self.whole_number(&expected, 3, max)?.0 as usize)
    }

    fn resolution(&mut self, name: &str) -> Result<u32> {
        let expected = format!("a positive whole number (view resolution {name})");
        Ok(self.whole_number(&expected, 1, u32::MAX.into())?.0 as u32)
    }

    // --- entities ---------------------------------------------------------

    /// `v` and its six sub-keywords, each required, in nff.md's order.
    fn view(&mut self, keyword: &Token<'a>) -> Result<()> {
        if let Some(line) = self.view_line {
            let message =
                format!("expected one view, found a second 'v' (the first is on line {line})");
            return Err(self.error_at(keyword, message));
        }
        self.view_line = Some(self.line_of(keyword));

        self.sub_keyword("from")?;
        let from = self.vec3("view from")?;
        let at_keyword = self.sub_keyword("at")?;
        let at = self.vec3("view at")?;
        // Checked in f64, where no difference or product of finite f32s
        // overflows or underflows.
        let direction = at.as_dvec3() - from.as_dvec3();
        if direction == DVec3::ZERO {
            let message = format!(
                "expected an 'at' point apart from 'from', found both at {}",
                show(at)
            );
            return Err(self.error_at(&at_keyword, message));
        }
        let up_keyword = self.sub_keyword("up")?;
        let up = self.vec3("view up")?;
        let up64 = up.as_dvec3();
        // A sine below 1e-6 leaves nothing to orthogonalise against; this
        // also catches a zero `up`.
        if up64.cross(direction).length() <= 1e-6 * up64.length() * direction.length() {
            let message = format!(
                "expected an 'up' vector not parallel to the view direction {}, found {}",
                show(direction.as_vec3()),
                show(up)
            );
            return Err(self.error_at(&up_keyword, message));
        }
        self.sub_keyword("angle")?;
        let (angle, angle_token) = self.number_token(What::Named("view angle"))?;
        if !(angle > 0.0 && angle < 180.0) {
            let message = format!(
                "expected a view angle between 0 and 180 degrees (both excluded), found {}",
                quote(angle_token.text)
            );
            return Err(self.error_at(&angle_token, message));
        }
        self.sub_keyword("hither")?;
        let hither = self.number(What::Named("view hither"))?;
        self.sub_keyword("resolution")?;
        let width = self.resolution("width")?;
        let height = self.resolution("height")?;
        self.builder.view(&Camera {
            from,
            at,
            up,
            angle,
            hither,
            width,
            height,
            ..Camera::default()
        });
        Ok(())
    }

    fn sub_keyword(&mut self, word: &'static str) -> Result<Token<'a>> {
        match self.lexer.next_token() {
            Some(token) if token.text == word => Ok(token),
            Some(token) => {
                let hint = if VIEW_ORDER.contains(&token.text) {
                    " (they come in the order from, at, up, angle, hither, resolution)"
                } else {
                    ""
                };
                let message = format!(
                    "expected '{word}' (view), found {}{hint}",
                    quote(token.text)
                );
                Err(self.error_at(&token, message))
            }
            None => Err(self.error_at_end(format!("expected '{word}' (view), found end of file"))),
        }
    }

    fn background(&mut self, keyword: &Token<'a>) -> Result<()> {
        if let Some(line) = self.background_line {
            let message = format!(
                "expected one background, found a second 'b' (the first is on line {line})"
            );
            return Err(self.error_at(keyword, message));
        }
        self.background_line = Some(self.line_of(keyword));
        let color = self.color("background")?;
        self.builder.background(color);
        Ok(())
    }

    /// `l x y z [r g b]`: the colour is there when the next token is a number.
    fn light(&mut self, keyword: &Token<'a>) -> Result<()> {
        if self.view_line.is_none() {
            return Err(self.error_at(
                keyword,
                "expected the view 'v' before any light, found 'l'".into(),
            ));
        }
        if let Some(line) = self.first_object_line {
            let message = format!(
                "expected lights before objects, found 'l' after the first object (line {line})"
            );
            return Err(self.error_at(keyword, message));
        }
        let position = self.vec3("light position")?;
        let color = if self.lexer.peek_token().is_some_and(|t| t.looks_numeric()) {
            self.color("light colour")?
        } else {
            Color::ONE
        };
        self.builder.light(&Light::point(position, color));
        Ok(())
    }

    /// `f r g b Kd Ks Shine T ior`: a new material for what follows.
    fn surface(&mut self) -> Result<()> {
        let color = self.color("surface colour")?;
        let kd = self.number(What::Named("surface Kd"))?;
        let ks = self.number(What::Named("surface Ks"))?;
        let shine = self.number(What::Named("surface Shine"))?;
        let transmittance = self.number(What::Named("surface T"))?;
        let (ior, ior_token) = self.number_token(What::Named("surface ior"))?;
        // Snell's law divides by the index; an opaque surface never uses it
        // (the SPD files write 0 there).
        if transmittance > 0.0 && ior <= 0.0 {
            let message = format!(
                "expected a positive index of refraction for a transmitting surface (T = {transmittance}), found {}",
                quote(ior_token.text)
            );
            return Err(self.error_at(&ior_token, message));
        }
        if self.materials >= u32::MAX as u64 {
            return Err(self.error_at(
                &ior_token,
                "expected at most 2^32 materials, found more".into(),
            ));
        }
        self.materials += 1;
        self.builder.material(&Material {
            color,
            kd,
            ks,
            shine,
            transmittance,
            ior,
        });
        Ok(())
    }

    fn check_object_order(&mut self, keyword: &Token<'a>) -> Result<()> {
        if self.view_line.is_none() {
            let message = format!(
                "expected the view 'v' before any object, found {}",
                quote(keyword.text)
            );
            return Err(self.error_at(keyword, message));
        }
        if self.first_object_line.is_none() {
            self.first_object_line = Some(self.line_of(keyword));
        }
        Ok(())
    }

    fn push_object(&mut self, shape: Shape) {
        // Objects before the first `f` get the default material, which
        // the builder puts first in the table.
        self.builder.object(shape);
    }

    /// `s x y z r`; a negative radius makes it inside-only.
    fn sphere(&mut self) -> Result<Shape> {
        let center = self.vec3("sphere centre")?;
        let (radius, radius_token) = self.number_token(What::Named("sphere radius"))?;
        if radius == 0.0 {
            let message = format!(
                "expected a non-zero sphere radius, found {}",
                quote(radius_token.text)
            );
            return Err(self.error_at(&radius_token, message));
        }
        Ok(Shape::Sphere(Sphere::new(
            center,
            radius.abs(),
            radius < 0.0,
        )))
    }

    /// `c base base_radius apex apex_radius`; both radii negative (a zero
    /// one counts with either sign) make it inside-only.
    fn cone(&mut self) -> Result<Shape> {
        let base = self.vec3("cone base")?;
        let base_radius = self.number(What::Named("cone base radius"))?;
        let (apex, apex_token) = self.triple("cone apex", XYZ)?;
        // The shape divides by the axis length, computed in f32 as here
        // (finite inputs cannot make it NaN).
        let length = (apex - base).length();
        if length == 0.0 {
            let message = format!(
                "expected a cone apex apart from its base, found both at {}",
                show(apex)
            );
            return Err(self.error_at(&apex_token, message));
        }
        if !length.is_finite() {
            let message = format!(
                "expected a cone axis of finite length in f32, found base {} and apex {}",
                show(base),
                show(apex)
            );
            return Err(self.error_at(&apex_token, message));
        }
        let (apex_radius, radius_token) = self.number_token(What::Named("cone apex radius"))?;
        if base_radius == 0.0 && apex_radius == 0.0 {
            let message =
                "expected a non-zero cone radius, found base and apex radii both 0".to_string();
            return Err(self.error_at(&radius_token, message));
        }
        if (base_radius > 0.0 && apex_radius < 0.0) || (base_radius < 0.0 && apex_radius > 0.0) {
            let message = format!(
                "expected cone radii of one sign (both negative for inside-only), found base radius {base_radius} and apex radius {}",
                quote(radius_token.text)
            );
            return Err(self.error_at(&radius_token, message));
        }
        let inside_only = base_radius < 0.0 || apex_radius < 0.0;
        Ok(Shape::Cone(Cone::new(
            base,
            base_radius.abs(),
            apex,
            apex_radius.abs(),
            inside_only,
        )))
    }

    /// `p n` and `n` vertices; the first corner must fix a plane.
    fn polygon(&mut self, keyword: &Token<'a>) -> Result<Shape> {
        let count = self.vertex_count("polygon")?;
        // A vertex takes at least 6 bytes ("0 0 0 "), so what is left of the
        // text bounds how many can really follow.
        let mut vertices = Vec::with_capacity(count.min(self.lexer.remaining_bytes() / 6));
        for index in 0..count {
            vertices.push(self.vertex_triple("polygon", index, count, 0)?.0);
        }
        // The renderer normalises this very vector (nff.md's first-corner
        // rule); where that fails the polygon has no plane.
        if Polygon::corner_normal(&vertices).try_normalize().is_none() {
            let message = format!(
                "expected a polygon whose first three vertices make a corner, found them collinear or coincident: {} {} {}",
                show(vertices[0]),
                show(vertices[1]),
                show(vertices[2])
            );
            return Err(self.error_at(keyword, message));
        }
        Ok(Shape::Polygon(Polygon::new(vertices)))
    }

    /// `pp n` and `n` records of vertex and normal.
    fn patch(&mut self) -> Result<Shape> {
        let count = self.vertex_count("patch")?;
        let capacity = count.min(self.lexer.remaining_bytes() / 12);
        let mut vertices = Vec::with_capacity(capacity);
        let mut normals = Vec::with_capacity(capacity);
        for index in 0..count {
            let (vertex, _) = self.vertex_triple("patch", index, count, 0)?;
            let (normal, normal_token) = self.vertex_triple("patch", index, count, 3)?;
            let Some(unit) = unit_normal(normal) else {
                let message = format!(
                    "expected a non-zero patch normal (vertex {} of {count}), found {}",
                    index + 1,
                    show(normal)
                );
                return Err(self.error_at(&normal_token, message));
            };
            vertices.push(vertex);
            normals.push(unit);
        }
        // Not `Patch::new`: it would normalise again, and a second rounding
        // would break exact write/read round trips.
        Ok(Shape::Patch(Patch {
            vertices,
            normals,
            uvs: None,
        }))
    }

    /// `ph n` and `n` planes `nx ny nz d` (glint's extension): the solid
    /// where every `n·x ≤ d`.
    fn polyhedron(&mut self, keyword: &Token<'a>) -> Result<Shape> {
        let expected = format!(
            "a polyhedron plane count (a whole number from 4 to {})",
            Polyhedron::MAX_PLANES
        );
        let (count, _) = self.whole_number(&expected, 4, Polyhedron::MAX_PLANES as u64)?;
        let count = count as usize;
        let mut planes = Vec::with_capacity(count);
        let mut first_tokens = Vec::with_capacity(count);
        for index in 0..count {
            let what = |part| What::Plane { index, count, part };
            let (x, token) = self.number_token(what(0))?;
            let y = self.number(what(1))?;
            let z = self.number(what(2))?;
            let d = self.number(what(3))?;
            planes.push(Plane::new(Vec3::new(x, y, z), d));
            first_tokens.push(token);
        }
        match Polyhedron::new(&planes) {
            Ok(p) => Ok(Shape::Polyhedron(p)),
            Err(e) => {
                let (token, message) = match e {
                    PolyhedronError::ZeroNormal(i) | PolyhedronError::NotFinite(i) => {
                        let what = if matches!(e, PolyhedronError::ZeroNormal(_)) {
                            "a non-zero polyhedron plane normal"
                        } else {
                            "a polyhedron plane whose offset stays finite at unit normal length"
                        };
                        let p = planes.get(i).copied().unwrap_or(Plane::new(Vec3::ZERO, 0.0));
                        let message = format!(
                            "expected {what} (plane {} of {count}), found normal {} and d {}",
                            i + 1,
                            show(p.normal),
                            p.offset
                        );
                        (first_tokens.get(i).copied().unwrap_or(*keyword), message)
                    }
                    PolyhedronError::Unbounded => (
                        *keyword,
                        format!("expected the {count} planes of a bounded polyhedron, found them leaving it open in some direction"),
                    ),
                    PolyhedronError::Empty => (
                        *keyword,
                        format!("expected the {count} planes of a polyhedron with an inside, found them enclosing no volume"),
                    ),
                    PolyhedronError::PlaneCount(n) => {
                        (*keyword, format!("expected {expected}, found {n}"))
                    }
                };
                Err(self.error_at(&token, message))
            }
        }
    }

    /// Not one of NFF's keywords: an error, or in lenient mode skipped
    /// together with the numbers after it. In strict mode `ph` comes here
    /// too, named as the extension it is.
    fn unknown(&mut self, token: &Token<'a>) -> Result<()> {
        if token.looks_numeric() {
            // A number where an entity should start: a count or entity that
            // took fewer numbers than were written; nothing to skip safely.
            let message = format!(
                "expected a keyword ({KEYWORDS}), found {}",
                quote(token.text)
            );
            return Err(self.error_at(token, message));
        }
        let found = if self.strict && token.text == "ph" {
            "glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses".to_string()
        } else {
            format!("unknown keyword {}", quote(token.text))
        };
        if !self.lenient {
            let message = format!("expected a keyword ({KEYWORDS}), found {found}");
            return Err(self.error_at(token, message));
        }
        let p = self.lexer.position_of(token);
        self.warnings.push(format!(
            "{}:{}:{}: skipped {found}",
            self.file, p.line, p.column
        ));
        while self.lexer.peek_token().is_some_and(|t| t.looks_numeric()) {
            self.lexer.next_token();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A valid view on lines 1 to 7; entities under test start on line 8.
    const VIEW: &str = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 48\n";

    fn read(text: &str) -> NffScene {
        match parse(text, "t.nff", &NffOptions::default()) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        }
    }

    fn scene(body: &str) -> Scene {
        read(&format!("{VIEW}{body}")).scene
    }

    /// The line, column and message of a parse that must fail.
    fn fail(text: &str) -> (usize, usize, String) {
        match parse(text, "t.nff", &NffOptions::default()) {
            Err(Error::Parse {
                file,
                line,
                column,
                message,
            }) => {
                assert_eq!(file, "t.nff");
                (line, column, message)
            }
            Err(e) => panic!("not a parse error: {e}"),
            Ok(_) => panic!("parsed: {text:?}"),
        }
    }

    /// Asserts that `body` after `VIEW` fails at `line:column` with a
    /// message containing every one of `words`.
    fn assert_fails(body: &str, line: usize, column: usize, words: &[&str]) {
        let (l, c, message) = fail(&format!("{VIEW}{body}"));
        assert_eq!((l, c), (line, column), "{message}");
        for w in words {
            assert!(message.contains(w), "{message:?} lacks {w:?}");
        }
    }

    fn only_shape(s: &Scene) -> &Shape {
        assert_eq!(s.world.len(), 1);
        &s.flat_primitives()[0].shape
    }

    // --- good input -------------------------------------------------------

    #[test]
    fn view_background_and_name() {
        let s = read(&format!("b 0.078 0.361 0.753\n{VIEW}")).scene;
        assert_eq!(s.name, "t.nff");
        assert_eq!(s.background, Vec3::new(0.078, 0.361, 0.753));
        let c = s.camera;
        assert_eq!(
            (c.from, c.at, c.up),
            (Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y)
        );
        assert_eq!((c.angle, c.hither, c.width, c.height), (45.0, 1.0, 64, 48));
    }

    #[test]
    fn a_view_alone_is_an_empty_scene_with_black_background() {
        let s = scene("");
        assert!(s.world.is_empty() && s.lights.is_empty() && s.materials.is_empty());
        assert_eq!(s.background, Color::ZERO);
        assert_eq!(s.primitive_counts().total, 0);
    }

    #[test]
    fn cone_on_one_line_and_on_three_lines_are_the_same() {
        let one = scene("c 0 0 0 1 0 0 2 0.5\n");
        let three = scene("c\n0 0 0 1\n0 0 2 0.5\n");
        assert_eq!(one, three);
        let Shape::Cone(c) = only_shape(&one) else {
            panic!("not a cone")
        };
        assert_eq!((c.base, c.base_radius), (Vec3::ZERO, 1.0));
        assert_eq!((c.apex, c.apex_radius), (Vec3::new(0.0, 0.0, 2.0), 0.5));
        assert!(!c.inside_only);
    }

    #[test]
    fn comments_anywhere() {
        let text = "# scene\nv # the view\nfrom 0 0 5#eye\nat 0 0 0\n# between\nup 0 1 0 angle 45 hither 1 resolution 64 48\n\
                    s 1.0#x\n 2 # y\n 3 4 # radius\n# end";
        let s = read(text).scene;
        let Shape::Sphere(sp) = only_shape(&s) else {
            panic!("not a sphere")
        };
        assert_eq!((sp.center, sp.radius), (Vec3::new(1.0, 2.0, 3.0), 4.0));
    }

    #[test]
    fn crlf_and_tabs_read_like_lf() {
        let lf = format!("{VIEW}s 1 2 3 4\n");
        let crlf = lf.replace('\n', "\r\n").replace(' ', "\t");
        assert_eq!(read(&lf).scene, read(&crlf).scene);
        // Lines still count once per CR LF.
        let (line, column, _) = fail(&format!("{VIEW}s 1 2 3 x\n").replace('\n', "\r\n"));
        assert_eq!((line, column), (8, 9));
    }

    #[test]
    fn exponents_and_signs() {
        let s = scene("s 5.14416e-18 -1.5E+2 +.5 1e3\n");
        let Shape::Sphere(sp) = only_shape(&s) else {
            panic!("not a sphere")
        };
        assert_eq!(sp.center, Vec3::new(5.14416e-18, -150.0, 0.5));
        assert_eq!(sp.radius, 1000.0);
    }

    #[test]
    fn coloured_and_white_lights() {
        let s = scene("l 1 2 3\nl 4 5 6 0.5 0.25 1\nl 7 8 9\n");
        assert_eq!(s.lights.len(), 3);
        assert_eq!(
            s.lights[0],
            Light::point(Vec3::new(1.0, 2.0, 3.0), Color::ONE)
        );
        assert_eq!(s.lights[1].color, Vec3::new(0.5, 0.25, 1.0));
        assert_eq!(s.lights[2].color, Color::ONE);
        // The colour may sit on the next line, and a light may end the file.
        let s = scene("l 1 2 3\n0.5 0.5 0.5\nl 0 0 0");
        assert_eq!(s.lights[0].color, Vec3::splat(0.5));
        assert_eq!(s.lights[1].color, Color::ONE);
    }

    #[test]
    fn inside_only_sphere_and_cone() {
        let s = scene("s 0 0 0 -2\nc 0 0 0 -1 0 0 1 -0.5\nc 0 0 0 -1 0 0 1 0\n");
        let Shape::Sphere(sp) = &s.flat_primitives()[0].shape else {
            panic!("not a sphere")
        };
        assert_eq!((sp.radius, sp.inside_only), (2.0, true));
        for (object, apex_radius) in s.flat_primitives()[1..].iter().zip([0.5, 0.0]) {
            let Shape::Cone(c) = &object.shape else {
                panic!("not a cone")
            };
            assert_eq!(
                (c.base_radius, c.apex_radius, c.inside_only),
                (1.0, apex_radius, true)
            );
        }
    }

    #[test]
    fn polygons_and_patches() {
        let s = scene(
            "p 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\npp 3\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 0 0.5 0.5\n",
        );
        let Shape::Polygon(p) = &s.flat_primitives()[0].shape else {
            panic!("not a polygon")
        };
        assert_eq!(p.vertices.len(), 4);
        assert_eq!(p.vertices[2], Vec3::new(1.0, 1.0, 0.0));
        let Shape::Patch(pp) = &s.flat_primitives()[1].shape else {
            panic!("not a patch")
        };
        assert_eq!(pp.vertices, vec![Vec3::ZERO, Vec3::X, Vec3::Y]);
        assert_eq!(pp.normals[0], Vec3::Z);
        assert_eq!(pp.normals[1], Vec3::Z);
        assert!((pp.normals[2] - Vec3::new(0.0, 1.0, 1.0).normalize()).length() < 1e-7);
        assert_eq!(s.primitive_counts().polygon, 1);
        assert_eq!(s.primitive_counts().patch, 1);
    }

    #[test]
    fn concave_polygons_and_degenerate_patches_are_accepted() {
        // Only the first corner must be convex; a zero-area patch is kept
        // (the SPD teapot has some).
        scene("p 6\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n");
        let s = scene("pp 3\n2.7 0 2.4 -0.6 0 0.8\n3.3 0 2.4 0.4 0 -0.9\n3.2 0 2.4 -0.4 0 0.9\n");
        assert_eq!(s.primitive_counts().patch, 1);
    }

    #[test]
    fn materials_follow_f_and_default_comes_first() {
        let s = scene("s 0 0 0 1\nf 1 0 0 1 0 0 0 0\ns 1 0 0 1\ns 2 0 0 1\nf 0 1 0 1 0 0 0 0\nf 0 0 1 0.5 0.5 10 0.5 1.5\np 3 0 0 0 1 0 0 0 1 0\n");
        assert_eq!(s.materials.len(), 4);
        assert_eq!(s.materials[0], Material::default());
        assert_eq!(s.materials[1].color, Vec3::X);
        let last = s.materials[3];
        assert_eq!(
            (last.kd, last.ks, last.shine, last.transmittance, last.ior),
            (0.5, 0.5, 10.0, 0.5, 1.5)
        );
        let used: Vec<u32> = s
            .flat_primitives()
            .into_iter()
            .map(|o| o.material())
            .collect();
        assert_eq!(used, [0, 1, 1, 3]);
        // No default when the first object already has an `f`.
        let s = scene("f 1 1 1 1 0 0 0 0\ns 0 0 0 1\n");
        assert_eq!(
            (s.materials.len(), s.flat_primitives()[0].material()),
            (1, 0)
        );
    }

    #[test]
    fn f_and_b_may_come_before_the_view() {
        let s = read(&format!("b 1 1 1\nf 1 0 0 1 0 0 0 0\n{VIEW}s 0 0 0 1\n")).scene;
        assert_eq!(s.background, Color::ONE);
        assert_eq!(s.flat_primitives()[0].material(), 0);
        assert_eq!(s.materials[0].color, Vec3::X);
    }

    #[test]
    fn opaque_surfaces_may_have_ior_zero() {
        let s = scene("f 1 0.2 0.2 1 0 100000 0 0\n");
        assert_eq!(s.materials[0].ior, 0.0);
    }

    #[test]
    fn lenient_mode_skips_unknown_keywords_with_a_warning() {
        let text = format!("{VIEW}s 0 0 0 1\nxyz 1 2 3\n  texture 4\ns 1 1 1 1\n");
        let lenient = NffOptions {
            lenient: true,
            ..NffOptions::default()
        };
        let read = parse(&text, "t.nff", &lenient).unwrap();
        assert_eq!(read.scene.world.len(), 2);
        assert_eq!(
            read.warnings,
            [
                "t.nff:9:1: skipped unknown keyword 'xyz'",
                "t.nff:10:3: skipped unknown keyword 'texture'"
            ]
        );
        assert!(parse(&text, "t.nff", &NffOptions::default()).is_err());
        // Strict reads of good files have no warnings.
        assert!(read_ok_has_no_warnings());
    }

    fn read_ok_has_no_warnings() -> bool {
        read(&format!("{VIEW}s 0 0 0 1")).warnings.is_empty()
    }

    #[test]
    fn read_path_names_the_file_as_given() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("scene.nff");
        std::fs::write(&path, format!("{VIEW}s 0 0 0 0\n")).unwrap();
        let message = read_path(&path, &NffOptions::default())
            .unwrap_err()
            .to_string();
        assert_eq!(
            message,
            format!(
                "{}:8:9: expected a non-zero sphere radius, found '0'",
                path.display()
            )
        );
        std::fs::write(&path, format!("{VIEW}s 0 0 0 1\n")).unwrap();
        let s = read_path(&path, &NffOptions::default()).unwrap().scene;
        assert_eq!(s.name, path.display().to_string());

        let missing = dir.path().join("missing.nff");
        match read_path(&missing, &NffOptions::default()) {
            Err(Error::Io { path, .. }) => assert_eq!(path, missing),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn latin1_bytes_in_comments_are_harmless() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("latin1.nff");
        let mut bytes = b"# \xa9 1990\n".to_vec();
        bytes.extend_from_slice(VIEW.as_bytes());
        std::fs::write(&path, bytes).unwrap();
        assert!(read_path(&path, &NffOptions::default()).is_ok());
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
    fn huge_count_is_not_trusted_for_allocation() {
        // Would ask for 12 GB if the count were believed.
        assert_fails(
            "p 1000000000\n0 0 0\n",
            10,
            1,
            &["expected 999999999 more polygon vertices, found end of file"],
        );
        assert_fails(
            "pp 1000000000\n",
            9,
            1,
            &["expected 1000000000 more patch vertices"],
        );
        assert_fails(
            "p 99999999999999999999999\n",
            8,
            3,
            &["expected a polygon vertex count"],
        );
    }

    #[test]
    fn sphere_radius_zero() {
        assert_fails(
            "s 1 2 3 0\n",
            8,
            9,
            &["expected a non-zero sphere radius, found '0'"],
        );
        assert_fails(
            "s 1 2 3 -0.0\n",
            8,
            9,
            &["expected a non-zero sphere radius, found '-0.0'"],
        );
    }

    #[test]
    fn degenerate_polygon() {
        // Collinear first corner, though the whole outline has area.
        assert_fails(
            "s 0 0 0 1\np 4\n0 0 0\n1 0 0\n2 0 0\n1 1 0\n",
            9,
            1,
            &["expected a polygon whose first three vertices make a corner, found them collinear or coincident"],
        );
        // Coincident vertices.
        assert_fails(
            "p 3 1 1 1 1 1 1 0 0 0\n",
            8,
            1,
            &["collinear or coincident"],
        );
    }

    #[test]
    fn zero_length_patch_normal() {
        assert_fails(
            "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n",
            10,
            7,
            &["expected a non-zero patch normal (vertex 2 of 3), found (0 0 0)"],
        );
    }

    #[test]
    fn object_before_the_view() {
        let (line, column, message) = fail("s 0 0 0 1\nv\n");
        assert_eq!((line, column), (1, 1));
        assert_eq!(
            message,
            "expected the view 'v' before any object, found 's'"
        );
        let (line, column, message) = fail("b 0 0 0\n  pp 3\n");
        assert_eq!((line, column), (2, 3));
        assert_eq!(
            message,
            "expected the view 'v' before any object, found 'pp'"
        );
    }

    #[test]
    fn light_before_the_view() {
        let (line, column, message) = fail("l 0 0 0\n");
        assert_eq!((line, column), (1, 1));
        assert_eq!(message, "expected the view 'v' before any light, found 'l'");
    }

    #[test]
    fn light_after_an_object() {
        assert_fails(
            "l 1 1 1\ns 0 0 0 1\nf 1 1 1 1 0 0 0 0\n l 2 2 2\n",
            11,
            2,
            &["expected lights before objects, found 'l' after the first object (line 9)"],
        );
    }

    #[test]
    fn no_view_at_all() {
        for (text, line, column) in [("", 1, 1), ("# only a comment\n", 2, 1), ("b 0 0 0 ", 1, 9)] {
            let (l, c, message) = fail(text);
            assert_eq!((l, c), (line, column), "{text:?}");
            assert_eq!(message, "expected a view 'v', found end of file");
        }
    }

    #[test]
    fn a_second_view_or_background() {
        assert_fails(
            "v\n",
            8,
            1,
            &["expected one view, found a second 'v' (the first is on line 1)"],
        );
        let (line, column, message) = fail(&format!("b 0 0 0\n{VIEW}b 1 1 1\n"));
        assert_eq!((line, column), (9, 1));
        assert_eq!(
            message,
            "expected one background, found a second 'b' (the first is on line 1)"
        );
    }

    #[test]
    fn missing_or_misordered_view_sub_keyword() {
        let cases = [
            (
                "v\nat 0 0 0\n",
                2,
                1,
                "expected 'from' (view), found 'at' (they come in the order",
            ),
            (
                "v from 0 0 5 at 0 0 0 angle 45\n",
                1,
                23,
                "expected 'up' (view), found 'angle'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 resolution 4 4",
                1,
                41,
                "expected 'hither' (view), found 'resolution'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1\ns 0 0 0 1",
                2,
                1,
                "expected 'resolution' (view), found 's'",
            ),
            (
                "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 ",
                1,
                50,
                "expected 'resolution' (view), found end of file",
            ),
            (
                "v\nfrom 0 0 5\nfrom 0 0 0\n",
                3,
                1,
                "expected 'at' (view), found 'from'",
            ),
            (
                "v FROM 0 0 5\n",
                1,
                3,
                "expected 'from' (view), found 'FROM'",
            ),
        ];
        for (text, line, column, expected) in cases {
            let (l, c, message) = fail(text);
            assert_eq!((l, c), (line, column), "{text:?}: {message}");
            assert!(message.starts_with(expected), "{message:?}");
        }
    }

    fn view_with(resolution: &str, angle: &str, from: &str, up: &str) -> String {
        format!(
            "v\nfrom {from}\nat 0 0 0\nup {up}\nangle {angle}\nhither 1\nresolution {resolution}\n"
        )
    }

    #[test]
    fn resolution_not_a_positive_integer() {
        for (resolution, column, found) in [
            ("0 512", 12, "'0'"),
            ("512 -5", 16, "'-5'"),
            ("512.5 512", 12, "'512.5'"),
            ("512 1e3", 16, "'1e3'"),
            ("99999999999 1", 12, "'99999999999'"),
        ] {
            let (line, c, message) = fail(&view_with(resolution, "45", "0 0 5", "0 1 0"));
            assert_eq!((line, c), (7, column), "{message}");
            assert!(
                message.starts_with("expected a positive whole number (view resolution "),
                "{message}"
            );
            assert!(message.ends_with(&format!("found {found}")), "{message}");
        }
        let (line, column, message) =
            fail("v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 resolution 64");
        assert_eq!((line, column), (1, 63));
        assert_eq!(
            message,
            "expected a positive whole number (view resolution height), found end of file"
        );
    }

    #[test]
    fn angle_outside_0_to_180() {
        for angle in ["0", "180", "-45", "200"] {
            let (line, column, message) = fail(&view_with("4 4", angle, "0 0 5", "0 1 0"));
            assert_eq!((line, column), (5, 7));
            assert_eq!(message, format!("expected a view angle between 0 and 180 degrees (both excluded), found '{angle}'"));
        }
        // Just inside is fine.
        read(&view_with("4 4", "179.9", "0 0 5", "0 1 0"));
    }

    #[test]
    fn from_equal_to_at() {
        let (line, column, message) = fail(&view_with("4 4", "45", "0 0 0", "0 1 0"));
        assert_eq!((line, column), (3, 1));
        assert_eq!(
            message,
            "expected an 'at' point apart from 'from', found both at (0 0 0)"
        );
    }

    #[test]
    fn up_parallel_to_the_view_direction() {
        for up in ["0 0 1", "0 0 -3", "0 0 0"] {
            let (line, column, message) = fail(&view_with("4 4", "45", "0 0 5", up));
            assert_eq!((line, column), (4, 1), "{message}");
            assert!(
                message.starts_with(
                    "expected an 'up' vector not parallel to the view direction (0 0 -5), found ("
                ),
                "{message}"
            );
        }
        // Skew but not parallel is fine: the renderer orthogonalises it.
        read(&view_with("4 4", "45", "0 0 5", "0 1 1"));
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

    #[test]
    fn transmitting_surface_without_a_positive_ior() {
        for ior in ["0", "-1.5"] {
            assert_fails(
                &format!("f 1 1 1 0.5 0.5 10 0.5 {ior}\n"),
                8,
                24,
                &[&format!("expected a positive index of refraction for a transmitting surface (T = 0.5), found '{ior}'")],
            );
        }
    }

    #[test]
    fn unknown_keyword() {
        assert_fails(
            "s 0 0 0 1\n  sphere 0 0 0 1\n",
            9,
            3,
            &["expected a keyword (v, b, l, f, s, c, p, pp), found unknown keyword 'sphere'"],
        );
        assert_fails("S 0 0 0 1\n", 8, 1, &["found unknown keyword 'S'"]);
        assert_fails("é\n", 8, 1, &["found unknown keyword 'é'"]);
        // Control characters are shown escaped, long tokens cut short.
        let (_, _, message) = fail(&format!("{VIEW}a\u{7}{}\n", "z".repeat(100)));
        assert!(
            message.ends_with(&format!("'a\\u{{7}}{}...'", "z".repeat(38))),
            "{message}"
        );
    }

    #[test]
    fn number_where_a_keyword_belongs() {
        // One number more than a sphere takes; lenient mode cannot skip it.
        for lenient in [false, true] {
            let text = format!("{VIEW}s 0 0 0 1 2\n");
            let Err(Error::Parse {
                line,
                column,
                message,
                ..
            }) = parse(
                &text,
                "t.nff",
                &NffOptions {
                    lenient,
                    ..NffOptions::default()
                },
            )
            else {
                panic!("parsed")
            };
            assert_eq!((line, column), (8, 11));
            assert_eq!(
                message,
                "expected a keyword (v, b, l, f, s, c, p, pp), found '2'"
            );
        }
    }

    #[test]
    fn cone_radii_of_mixed_sign_or_both_zero() {
        assert_fails(
            "c 0 0 0 1 0 0 1 -0.5\n",
            8,
            17,
            &["expected cone radii of one sign (both negative for inside-only), found base radius 1 and apex radius '-0.5'"],
        );
        assert_fails(
            "c 0 0 0 -1e-30 0 0 1 1e-30\n",
            8,
            22,
            &["expected cone radii of one sign"],
        );
        assert_fails(
            "c 0 0 0 0 0 0 1 -0\n",
            8,
            17,
            &["expected a non-zero cone radius, found base and apex radii both 0"],
        );
    }

    #[test]
    fn cone_base_equal_to_apex() {
        assert_fails(
            "c\n1 2 3 1\n1 2 3 0.5\n",
            10,
            1,
            &["expected a cone apex apart from its base, found both at (1 2 3)"],
        );
        assert_fails(
            "c -3e38 0 0 1 3e38 0 0 1\n",
            8,
            15,
            &["expected a cone axis of finite length"],
        );
    }

    // --- glint's extension: ph -------------------------------------------

    /// A unit cube's planes, the normals of two of them not unit length.
    const CUBE: &str = "ph 6\n1 0 0 1\n-2 0 0 2\n0 1 0 1\n0 -1 0 1\n0 0 3 3\n0 0 -1 1\n";

    fn strict() -> NffOptions {
        NffOptions {
            strict: true,
            ..NffOptions::default()
        }
    }

    #[test]
    fn polyhedron_planes_are_read_with_normals_brought_to_unit_length() {
        let s = scene(&format!("f 1 0 0 1 0 0 0 0\n{CUBE}"));
        let Shape::Polyhedron(p) = only_shape(&s) else {
            panic!("not a polyhedron")
        };
        assert_eq!(p.planes().len(), 6);
        assert_eq!(p.planes()[0], Plane::new(Vec3::X, 1.0));
        // -2 0 0 2 and 0 0 3 3: normal and offset divided by the length.
        assert_eq!(p.planes()[1], Plane::new(-Vec3::X, 1.0));
        assert_eq!(p.planes()[4], Plane::new(Vec3::Z, 1.0));
        let b = p.bounds();
        assert!((b.min + Vec3::ONE).abs().max_element() < 1e-4);
        assert!((b.max - Vec3::ONE).abs().max_element() < 1e-4);
        let counts = s.primitive_counts();
        assert_eq!((counts.polyhedron, counts.total), (1, 1));
        // A token stream like every entity: one line or many.
        let one_line = scene(&format!("f 1 0 0 1 0 0 0 0\n{}", CUBE.replace('\n', " ")));
        assert_eq!(one_line, s);
    }

    #[test]
    fn polyhedron_plane_count_outside_4_to_256() {
        for count in ["3", "257", "0", "-4", "4.0", "x"] {
            assert_fails(
                &format!("ph {count}\n"),
                8,
                4,
                &[&format!(
                    "expected a polyhedron plane count (a whole number from 4 to 256), found '{count}'"
                )],
            );
        }
    }

    #[test]
    fn polyhedron_with_missing_numbers() {
        assert_fails(
            "ph 4\n-1 0 0 0\n",
            10,
            1,
            &["expected 3 more polyhedron planes, found end of file"],
        );
        assert_fails(
            "ph 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1 0\ns 0 0 0 1\n",
            12,
            1,
            &["expected 1 more polyhedron plane, found 's'"],
        );
        assert_fails(
            "ph 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1",
            11,
            7,
            &["expected a number (polyhedron plane 3 of 4, d), found end of file"],
        );
        assert_fails(
            "ph 4\n-1 0 0 0\n0 -1 x 0\n",
            10,
            6,
            &["expected a number (polyhedron plane 2 of 4, nz), found 'x'"],
        );
        assert_fails(
            "ph 4\n-1 0 0 nan\n",
            9,
            8,
            &["expected a finite number (polyhedron plane 1 of 4, d), found 'nan'"],
        );
    }

    #[test]
    fn polyhedron_plane_with_a_zero_or_overflowing_normal() {
        assert_fails(
            "ph 4\n-1 0 0 0\n0 0 0 1\n0 0 -1 0\n1 1 1 1\n",
            10,
            1,
            &["expected a non-zero polyhedron plane normal (plane 2 of 4), found normal (0 0 0) and d 1"],
        );
        assert_fails(
            "ph 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1e-30 1e30\n1 1 1 1\n",
            11,
            1,
            &["expected a polyhedron plane whose offset stays finite at unit normal length (plane 3 of 4)"],
        );
    }

    #[test]
    fn unbounded_or_empty_polyhedron() {
        // The cube without its +x face.
        assert_fails(
            "ph 5\n-1 0 0 1\n0 1 0 1\n0 -1 0 1\n0 0 1 1\n0 0 -1 1\n",
            8,
            1,
            &["expected the 5 planes of a bounded polyhedron, found them leaving it open in some direction"],
        );
        // Four planes around the z axis and none across it.
        assert_fails(
            "ph 4\n1 0 0 1\n-1 0 0 1\n0 1 0 1\n0 -1 0 1\n",
            8,
            1,
            &["leaving it open"],
        );
        // x ≤ −1 and x ≥ 1.
        assert_fails(
            "ph 6\n1 0 0 -1\n-1 0 0 -1\n0 1 0 1\n0 -1 0 1\n0 0 1 1\n0 0 -1 1\n",
            8,
            1,
            &["expected the 6 planes of a polyhedron with an inside, found them enclosing no volume"],
        );
    }

    #[test]
    fn polyhedron_before_the_view() {
        let (line, column, message) = fail(&format!("{CUBE}{VIEW}"));
        assert_eq!((line, column), (1, 1));
        assert!(message.contains("expected the view 'v' before any object, found 'ph'"));
    }

    #[test]
    fn strict_mode_refuses_the_extension() {
        let text = format!("{VIEW}s 0 0 0 1\n  {CUBE}");
        match parse(&text, "t.nff", &strict()) {
            Err(e) => assert_eq!(
                e.to_string(),
                "t.nff:9:3: expected a keyword (v, b, l, f, s, c, p, pp), found glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses"
            ),
            Ok(_) => panic!("strict mode read a polyhedron"),
        }
        // Strict and lenient: skipped, numbers and all, with a warning.
        let options = NffOptions {
            lenient: true,
            strict: true,
        };
        let read = parse(&text, "t.nff", &options).unwrap();
        assert_eq!(read.scene.world.len(), 1);
        assert_eq!(
            read.warnings,
            ["t.nff:9:3: skipped glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses"]
        );
        // Plain NFF reads the same either way.
        let plain = format!("{VIEW}s 0 0 0 1\n");
        assert_eq!(
            parse(&plain, "t.nff", &strict()).unwrap().scene,
            scene("s 0 0 0 1\n")
        );
    }

    /// Cuts and corrupts a scene with every entity in many ways; the reader
    /// must answer each with a scene or an error, never a panic.
    #[test]
    fn never_panics_on_truncated_or_corrupted_input() {
        let good = format!(
            "b 0.1 0.2 0.3\n{VIEW}l 1 2 3\nl 1 2 3 0.5 0.5 0.5\nf 1 0.5 0.25 1 0 10 0.5 1.5\n\
             s 0 0 0 -1\nc 0 0 0 1 0 0 1 0.5\np 3 0 0 0 1 0 0 0 1 0\npp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n\
             ph 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 1\n# é ü\n"
        );
        assert!(parse(&good, "t.nff", &NffOptions::default()).is_ok());
        let junk = [
            "",
            "x",
            "é",
            "#",
            "\r",
            "-",
            "1e999",
            "nan",
            "0",
            "p",
            "1000000000",
            "\u{0}",
        ];
        let boundaries: Vec<usize> = (0..=good.len())
            .filter(|&i| good.is_char_boundary(i))
            .collect();
        for &cut in &boundaries {
            for j in junk {
                for (lenient, strict) in [(false, false), (true, false), (true, true)] {
                    let options = NffOptions { lenient, strict };
                    let text = format!("{}{j}{}", &good[..cut], &good[cut..]);
                    let _ = parse(&text, "t.nff", &options);
                    let _ = parse(&good[..cut], "t.nff", &options);
                }
            }
        }
    }
}
