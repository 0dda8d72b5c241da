//! Geomview's Object File Format (`.off`, OFF(5) in Geomview's manual, as
//! the FTP list's models use it), read by hand.
//!
//! ```text
//! [ST][C][N][4][n]OFF        optional keyword; its prefixes add fields
//! [Ndim]                     with n: the dimension (3 here)
//! NVertices NFaces NEdges    (NEdges is ignored; it may be left out)
//! x y z [w] [nx ny nz] [r g b [a]] [s t]      one line per vertex
//! n i1 i2 ... in [colour]                     one line per face
//! ```
//!
//! `4` adds a homogeneous w (the point is divided by it), `N` a vertex
//! normal (faces become Phong patches), `C` a vertex colour, `ST` texture
//! coordinates (read and not used). A face's colour is 3 or 4 numbers,
//! integers 0..255 or reals 0..1 (integers none of which is above 1 are
//! read as reals, so `1 0 0` is red either way), or one integer, an index
//! into a colour map, which glint does not read: such faces are grey, with
//! one warning. A face without a colour takes the mean of its vertices'
//! colours when the vertices have them. `#` starts a comment. Binary OFF
//! (`OFF BINARY`) is refused. Each vertex and face is on a line of its own.

use std::path::Path;

use super::mesh::{colour_from_tokens, columns, mean_colour, object_name, MeshBuilder, MeshScene};
use super::nff::quote;
use crate::error::Error;
use crate::math::Vec3;

/// A vertex line is at least `0 0 0` and its newline; a face line at
/// least a count and a newline. Counts that the bytes left cannot hold
/// are refused before anything is allocated.
const MIN_VERTEX_BYTES: u64 = 6;
const MIN_FACE_BYTES: u64 = 2;

pub fn read_path(path: &Path) -> crate::Result<MeshScene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    parse(&text, &path.display().to_string(), &object_name(path))
}

/// The fields a header keyword adds to each vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OffFields {
    pub texcoords: bool,
    pub colours: bool,
    pub normals: bool,
    pub homogeneous: bool,
    pub dimension_line: bool,
}

/// The fields of a header keyword (`STCN4nOFF` and every subset, in that
/// order), or `None` when it is not one.
pub fn keyword_fields(word: &str) -> Option<OffFields> {
    let mut rest = word;
    let mut f = OffFields::default();
    let mut take = |prefix: &str, flag: &mut bool| {
        if let Some(r) = rest.strip_prefix(prefix) {
            rest = r;
            *flag = true;
        }
    };
    take("ST", &mut f.texcoords);
    take("C", &mut f.colours);
    take("N", &mut f.normals);
    take("4", &mut f.homogeneous);
    take("n", &mut f.dimension_line);
    (rest == "OFF").then_some(f)
}

/// One line's tokens with their 1-based columns.
struct Line<'a> {
    number: usize,
    tokens: Vec<(usize, &'a str)>,
    /// Column just past the last character, for "expected more" errors.
    end: usize,
}

struct Reader<'a> {
    file: &'a str,
    lines: std::iter::Enumerate<std::str::SplitInclusive<'a, char>>,
    offset: usize,
    len: usize,
    last_line: usize,
}

impl<'a> Reader<'a> {
    /// The next line with anything but a comment on it.
    fn next_line(&mut self) -> Option<Line<'a>> {
        for (i, raw) in self.lines.by_ref() {
            self.offset += raw.len();
            self.last_line = i + 1;
            let content = raw.split('#').next().unwrap_or_default();
            let tokens = columns(content);
            if tokens.is_empty() {
                continue;
            }
            return Some(Line {
                number: i + 1,
                tokens,
                end: content.trim_end().chars().count() + 1,
            });
        }
        None
    }

    fn remaining(&self) -> u64 {
        (self.len - self.offset) as u64
    }

    fn error(&self, line: usize, column: usize, message: impl Into<String>) -> Error {
        Error::Parse {
            file: self.file.to_string(),
            line,
            column,
            message: message.into(),
        }
    }

    fn eof(&self, what: String) -> Error {
        self.error(self.last_line.max(1), 1, format!("{what}: the file ends"))
    }
}

fn number(r: &Reader, line: &Line, (col, text): (usize, &str), what: &str) -> crate::Result<f32> {
    match text.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(r.error(
            line.number,
            col,
            format!("{what} {} is not finite", quote(text)),
        )),
        Err(_) => Err(r.error(
            line.number,
            col,
            format!("expected {what}, found {}", quote(text)),
        )),
    }
}

fn count(r: &Reader, line: &Line, index: usize, what: &str) -> crate::Result<u64> {
    let Some(&(col, text)) = line.tokens.get(index) else {
        return Err(r.error(
            line.number,
            line.end,
            format!("expected {what}, found the end of the line"),
        ));
    };
    text.parse::<u64>().map_err(|_| {
        r.error(
            line.number,
            col,
            format!("expected {what} (a whole number), found {}", quote(text)),
        )
    })
}

pub fn parse(text: &str, file: &str, name: &str) -> crate::Result<MeshScene> {
    let mut r = Reader {
        file,
        lines: text.split_inclusive('\n').enumerate(),
        offset: 0,
        len: text.len(),
        last_line: 0,
    };
    let Some(mut line) = r.next_line() else {
        return Err(r.error(
            1,
            1,
            "expected an OFF header or the counts line, found an empty file",
        ));
    };
    let mut fields = OffFields::default();
    let mut first = 0;
    let (col0, word) = line.tokens[0];
    if word.parse::<f64>().is_err() {
        fields = keyword_fields(word).ok_or_else(|| {
            r.error(
                line.number,
                col0,
                format!(
                    "expected an OFF keyword ([ST][C][N][4][n]OFF) or the vertex count, found {}",
                    quote(word)
                ),
            )
        })?;
        if let Some(&(col, w)) = line.tokens.get(1) {
            if w.eq_ignore_ascii_case("BINARY") {
                return Err(r.error(
                    line.number,
                    col,
                    "binary OFF is not supported (only the text form is read)",
                ));
            }
        }
        first = 1;
        if line.tokens.len() == 1 {
            line = r
                .next_line()
                .ok_or_else(|| r.eof("expected the counts line".into()))?;
            first = 0;
        }
    }
    if fields.dimension_line {
        let dimension = count(&r, &line, first, "the dimension")?;
        if dimension != 3 {
            let col = line.tokens[first].0;
            return Err(r.error(
                line.number,
                col,
                format!("only 3-dimensional nOFF is read, not {dimension}"),
            ));
        }
        first += 1;
        if line.tokens.len() == first {
            line = r
                .next_line()
                .ok_or_else(|| r.eof("expected the counts line".into()))?;
            first = 0;
        }
    }
    let nv = count(&r, &line, first, "the vertex count")?;
    let nf = count(&r, &line, first + 1, "the face count")?;
    if line.tokens.len() > first + 3 {
        let col = line.tokens[first + 3].0;
        return Err(r.error(
            line.number,
            col,
            "expected the counts line to end after NVertices NFaces NEdges",
        ));
    }
    if nv
        .saturating_mul(MIN_VERTEX_BYTES)
        .saturating_add(nf.saturating_mul(MIN_FACE_BYTES))
        > r.remaining()
    {
        return Err(r.error(
            line.number,
            line.tokens[first].0,
            format!("the header promises {nv} vertices and {nf} faces, more than the {} bytes left in the file can hold", r.remaining()),
        ));
    }
    let (nv, nf) = (nv as usize, nf as usize);

    let mut mesh = MeshBuilder::new(file);
    let mut points = Vec::with_capacity(nv);
    let mut normals = Vec::with_capacity(if fields.normals { nv } else { 0 });
    let mut colours = Vec::with_capacity(if fields.colours { nv } else { 0 });
    let base = 3 + fields.homogeneous as usize + 3 * fields.normals as usize;
    let st = 2 * fields.texcoords as usize;
    for index in 0..nv {
        let line = r
            .next_line()
            .ok_or_else(|| r.eof(format!("expected vertex {} of {nv}", index + 1)))?;
        let n = line.tokens.len();
        let colour_len = n.saturating_sub(base + st);
        let expected_ok = if fields.colours {
            n >= base + st && (colour_len == 3 || colour_len == 4)
        } else {
            n == base + st
        };
        if !expected_ok {
            let shape = format!(
                "x y z{}{}{}{}",
                if fields.homogeneous { " w" } else { "" },
                if fields.normals { " nx ny nz" } else { "" },
                if fields.colours { " r g b [a]" } else { "" },
                if fields.texcoords { " s t" } else { "" }
            );
            let col = line.tokens.get(n.min(base + st)).map_or(line.end, |t| t.0);
            return Err(r.error(
                line.number,
                col,
                format!(
                    "vertex {} of {nv}: expected {shape}, found {n} number{}",
                    index + 1,
                    if n == 1 { "" } else { "s" }
                ),
            ));
        }
        let mut values = [0f32; 11];
        for (k, &token) in line.tokens.iter().enumerate() {
            // Texture coordinates, past the 11 that matter, are checked and
            // not kept.
            let v = number(&r, &line, token, "a number")?;
            if let Some(slot) = values.get_mut(k).filter(|_| k < base + colour_len) {
                *slot = v;
            }
        }
        let mut p = Vec3::new(values[0], values[1], values[2]);
        let mut k = 3;
        if fields.homogeneous {
            let w = values[3];
            if w == 0.0 {
                return Err(r.error(
                    line.number,
                    line.tokens[3].0,
                    "a homogeneous w of 0 puts the vertex at infinity",
                ));
            }
            p /= w;
            k = 4;
        }
        points.push(p);
        if fields.normals {
            normals.push(Vec3::new(values[k], values[k + 1], values[k + 2]));
            k += 3;
        }
        if fields.colours {
            let integers = line.tokens[k..k + colour_len]
                .iter()
                .all(|t| t.1.parse::<i64>().is_ok());
            colours.push(colour_from_tokens(&values[k..k + 3], integers));
        }
    }

    mesh.reserve(nf);
    let mut colour_map_faces = 0usize;
    for index in 0..nf {
        let line = r
            .next_line()
            .ok_or_else(|| r.eof(format!("expected face {} of {nf}", index + 1)))?;
        let what = format!("the vertex count of face {} of {nf}", index + 1);
        let k = count(&r, &line, 0, &what)? as usize;
        if line.tokens.len() <= k {
            return Err(r.error(
                line.number,
                line.end,
                format!(
                    "face {} of {nf}: expected {k} vertex indices, found {}",
                    index + 1,
                    line.tokens.len() - 1
                ),
            ));
        }
        let mut vertices = Vec::with_capacity(k);
        let mut face_normals = fields.normals.then(|| Vec::with_capacity(k));
        let mut indices = Vec::with_capacity(k);
        for &(col, t) in &line.tokens[1..=k] {
            let i = match t.parse::<u64>() {
                Ok(i) if i < nv as u64 => i as usize,
                Ok(i) => {
                    return Err(r.error(
                        line.number,
                        col,
                        format!(
                    "vertex index {i} is out of range (the file has {nv} vertices, numbered from 0)"
                ),
                    ))
                }
                Err(_) => {
                    return Err(r.error(
                        line.number,
                        col,
                        format!("expected a vertex index, found {}", quote(t)),
                    ))
                }
            };
            indices.push(i);
            vertices.push(points[i]);
            if let Some(n) = face_normals.as_mut() {
                n.push(normals[i]);
            }
        }
        let rest = &line.tokens[k + 1..];
        let surface = match rest.len() {
            0 => match mean_colour(indices.iter().filter_map(|&i| colours.get(i).copied())) {
                Some(c) => mesh.colour(c),
                None => mesh.default_surface(),
            },
            1 => {
                number(&r, &line, rest[0], "a colour-map index")?;
                colour_map_faces += 1;
                mesh.default_surface()
            }
            3 | 4 => {
                let mut c = [0f32; 3];
                for (slot, &token) in c.iter_mut().zip(rest) {
                    *slot = number(&r, &line, token, "a colour component")?;
                }
                if let Some(&alpha) = rest.get(3) {
                    number(&r, &line, alpha, "a colour component")?;
                }
                let integers = rest.iter().all(|t| t.1.parse::<i64>().is_ok());
                mesh.colour(colour_from_tokens(&c, integers))
            }
            n => {
                return Err(r.error(line.number, rest[0].0, format!(
                    "face {} of {nf}: expected a colour of 1, 3 or 4 numbers after the {k} indices, found {n}",
                    index + 1
                )))
            }
        };
        mesh.face(vertices, face_normals, surface, line.number);
    }
    if colour_map_faces > 0 {
        mesh.warnings.push(format!(
            "{file}: {colour_map_faces} face{} coloured by a colour-map index, which glint does not read: grey",
            if colour_map_faces == 1 { " is" } else { "s are" }
        ));
    }
    Ok(mesh.finish(name, "line"))
}
