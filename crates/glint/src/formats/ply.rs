//! PLY (Greg Turk's Polygon File Format), ASCII and binary of either byte
//! order, through `ply-rs-bw` (the maintained fork of `ply-rs`), element by
//! element, so that nothing but glint's own vertices and faces is kept.
//!
//! Read: `element vertex` with `x y z`, optional `nx ny nz` (faces become
//! Phong patches; a zero normal at some vertex makes its faces flat, the
//! writers' convention for mixed meshes) and `red green blue` (integer
//! types 0..255, real types 0..1); `element face` with the list
//! `vertex_indices` (or `vertex_index`) and optional `red green blue`. A
//! face's colour is its own, else the mean of its vertices', else the
//! default surface. Other elements and properties are read past. Before
//! anything is allocated, the counts of the header are checked against the
//! bytes after it (each element takes at least its fixed-size part in
//! binary, two bytes a property in ASCII). Errors in ASCII data name line
//! and column; in binary data the element and its byte offset.

use std::io::{BufRead, Cursor};
use std::path::Path;

use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{ElementDef, Encoding, Property, PropertyAccess, PropertyType, ScalarType};

use super::mesh::{columns, mean_colour, object_name, MeshBuilder, MeshScene};
use crate::error::Error;
use crate::math::{Color, Vec3};

pub fn read_path(path: &Path) -> crate::Result<MeshScene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse(&bytes, &path.display().to_string(), &object_name(path))
}

/// One element as glint keeps it: the properties it knows, by name.
#[derive(Default)]
struct Record {
    xyz: [f64; 3],
    normal: [f64; 3],
    rgb: [f64; 3],
    indices: Vec<i64>,
}

fn scalar(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

fn list(p: Property) -> Vec<i64> {
    match p {
        Property::ListChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListInt(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUInt(v) => v.into_iter().map(i64::from).collect(),
        // Real-valued indices are not indices.
        _ => vec![-1],
    }
}

impl PropertyAccess for Record {
    fn new() -> Self {
        Record::default()
    }

    fn set_property(&mut self, name: &str, property: Property) {
        let slot = match name {
            "x" => &mut self.xyz[0],
            "y" => &mut self.xyz[1],
            "z" => &mut self.xyz[2],
            "nx" => &mut self.normal[0],
            "ny" => &mut self.normal[1],
            "nz" => &mut self.normal[2],
            "red" => &mut self.rgb[0],
            "green" => &mut self.rgb[1],
            "blue" => &mut self.rgb[2],
            "vertex_indices" | "vertex_index" => {
                self.indices = list(property);
                return;
            }
            _ => return,
        };
        *slot = scalar(&property).unwrap_or(f64::NAN);
    }
}

fn scalar_size(t: &ScalarType) -> u64 {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The fewest bytes one element can take.
fn min_bytes(def: &ElementDef, encoding: Encoding) -> u64 {
    def.properties
        .values()
        .map(|p| match (&p.data_type, encoding) {
            (_, Encoding::Ascii) => 2,
            (PropertyType::Scalar(t), _) => scalar_size(t),
            (PropertyType::List(count, _), _) => scalar_size(count),
        })
        .sum()
}

/// Which of `names` the element has, all or nothing; and whether they are
/// of an integer type.
fn has_all(def: &ElementDef, names: &[&str]) -> Option<bool> {
    let mut integers = true;
    for name in names {
        match def.properties.get(*name).map(|p| &p.data_type) {
            Some(PropertyType::Scalar(t)) => {
                integers &= !matches!(t, ScalarType::Float | ScalarType::Double)
            }
            _ => return None,
        }
    }
    Some(integers)
}

fn colour(rgb: [f64; 3], integers: bool) -> Color {
    let scale = if integers { 1.0 / 255.0 } else { 1.0 };
    Color::new(rgb[0] as f32, rgb[1] as f32, rgb[2] as f32) * scale
}

/// Where an ASCII element line goes wrong, by the header's properties:
/// the column and what was expected; `None` when it holds what the header
/// says and no more.
fn locate(line: &str, def: &ElementDef) -> Option<(usize, String)> {
    let tokens = columns(line);
    let end = line.trim_end().chars().count() + 1;
    let mut k = 0;
    for (name, p) in &def.properties {
        let (is_list, item) = match &p.data_type {
            PropertyType::Scalar(t) => (false, t),
            PropertyType::List(_, t) => (true, t),
        };
        let n = if is_list {
            match tokens.get(k) {
                Some(&(_, t)) if t.parse::<i64>().is_ok() => {
                    k += 1;
                    t.parse::<usize>().unwrap_or(usize::MAX)
                }
                Some(&(col, t)) => {
                    let why = format!("expected the length of list '{name}', found '{t}'");
                    return Some((col, why));
                }
                None => {
                    let why =
                        format!("expected the length of list '{name}', found the end of the line");
                    return Some((end, why));
                }
            }
        } else {
            1
        };
        let real = matches!(item, ScalarType::Float | ScalarType::Double);
        for _ in 0..n {
            match tokens.get(k) {
                Some(&(col, t))
                    if !(if real {
                        t.parse::<f64>().is_ok()
                    } else {
                        t.parse::<i64>().is_ok()
                    }) =>
                {
                    let why = format!(
                        "property '{name}': expected a number of type {item:?}, found '{t}'"
                    );
                    return Some((col, why));
                }
                Some(_) => k += 1,
                None => {
                    let why =
                        format!("property '{name}': expected a value, found the end of the line");
                    return Some((end, why));
                }
            }
        }
    }
    tokens.get(k).map(|&(col, _)| {
        (
            col,
            format!("expected the end of the '{}' element", def.name),
        )
    })
}

/// The column of the `j`-th index of the face list on an ASCII line.
fn index_column(line: &str, def: &ElementDef, j: usize) -> usize {
    let tokens = columns(line);
    let mut k = 0;
    for (name, p) in &def.properties {
        if name == "vertex_indices" || name == "vertex_index" {
            return tokens.get(k + 1 + j).map_or(1, |t| t.0);
        }
        k += match &p.data_type {
            PropertyType::Scalar(_) => 1,
            PropertyType::List(..) => {
                1 + tokens
                    .get(k)
                    .and_then(|t| t.1.parse::<usize>().ok())
                    .unwrap_or(0)
            }
        };
    }
    1
}

pub fn parse(bytes: &[u8], file: &str, name: &str) -> crate::Result<MeshScene> {
    let invalid = |message: String| Error::Invalid(format!("{file}: {message}"));
    let mut cursor = Cursor::new(bytes);
    let parser = Parser::<Record>::new();
    let header = parser.read_header(&mut cursor).map_err(|e| {
        let first = e.to_string();
        invalid(format!(
            "not a PLY header: {}",
            first.lines().next().unwrap_or_default().trim()
        ))
    })?;
    let start = cursor.position();
    let remaining = bytes.len() as u64 - start.min(bytes.len() as u64);
    let mut needed = 0u64;
    for def in header.elements.values() {
        needed = needed
            .saturating_add((def.count as u64).saturating_mul(min_bytes(def, header.encoding)));
    }
    if needed > remaining {
        let counts: Vec<String> = header
            .elements
            .values()
            .map(|d| format!("{} {}", d.count, d.name))
            .collect();
        return Err(invalid(format!(
            "the header promises {} elements, at least {needed} bytes, but only {remaining} bytes follow it",
            counts.join(" and ")
        )));
    }
    let vertex_def = header
        .elements
        .get("vertex")
        .ok_or_else(|| invalid("the header has no 'element vertex'".into()))?;
    if has_all(vertex_def, &["x", "y", "z"]).is_none() {
        return Err(invalid(
            "'element vertex' needs the properties x, y and z".into(),
        ));
    }
    let vertex_normals = has_all(vertex_def, &["nx", "ny", "nz"]).is_some();
    let vertex_colours = has_all(vertex_def, &["red", "green", "blue"]);
    let mut header_lines = bytes[..start as usize]
        .iter()
        .filter(|&&b| b == b'\n')
        .count();
    let mut mesh = MeshBuilder::new(file);
    let mut points: Vec<Vec3> = Vec::new();
    let mut normals: Vec<Vec3> = Vec::new();
    let mut colours: Vec<Color> = Vec::new();
    let mut have_vertices = false;
    let mut line = String::new();
    for (element, def) in &header.elements {
        let is_vertex = element == "vertex";
        let is_face = element == "face";
        if is_face && !have_vertices {
            return Err(invalid(
                "'element face' comes before 'element vertex'; glint reads vertices first".into(),
            ));
        }
        let face_list = def
            .properties
            .keys()
            .any(|k| k == "vertex_indices" || k == "vertex_index");
        if is_face && !face_list {
            return Err(invalid(
                "'element face' has no list 'vertex_indices'".into(),
            ));
        }
        let face_colours = if is_face {
            has_all(def, &["red", "green", "blue"])
        } else {
            None
        };
        if is_vertex {
            points.reserve(def.count);
            have_vertices = true;
        } else if is_face {
            mesh.reserve(def.count);
        }
        for i in 0..def.count {
            let offset = cursor.position();
            let read = match header.encoding {
                Encoding::Ascii => {
                    line.clear();
                    header_lines += 1;
                    match cursor.read_line(&mut line) {
                        Ok(0) => {
                            return Err(invalid(format!(
                                "line {header_lines}: the file ends before {element} {} of {}",
                                i + 1,
                                def.count
                            )))
                        }
                        Ok(_) => {
                            // Our check first: it names the column, and
                            // refuses what the crate would let pass (more
                            // numbers than the header says).
                            let wrong = locate(&line, def);
                            let read = match wrong {
                                Some(w) => Err(w),
                                None => parser.read_ascii_element(&line, def).map_err(|e| {
                                    let why = e.to_string();
                                    (1, why.lines().next().unwrap_or_default().to_string())
                                }),
                            };
                            read.map_err(|(column, message)| Error::Parse {
                                file: file.to_string(),
                                line: header_lines,
                                column,
                                message: format!("{element} {} of {}: {message}", i + 1, def.count),
                            })
                        }
                        Err(_) => Err(invalid(format!("line {header_lines}: not text"))),
                    }
                }
                Encoding::BinaryLittleEndian => {
                    let read = parser.read_little_endian_element(&mut cursor, def);
                    let at_end = cursor.position() >= bytes.len() as u64;
                    read.map_err(|e| binary_error(file, element, i, def.count, offset, at_end, e))
                }
                Encoding::BinaryBigEndian => {
                    let read = parser.read_big_endian_element(&mut cursor, def);
                    let at_end = cursor.position() >= bytes.len() as u64;
                    read.map_err(|e| binary_error(file, element, i, def.count, offset, at_end, e))
                }
            };
            let record = read?;
            let ascii = header.encoding == Encoding::Ascii;
            let fail = |column: usize, message: String| {
                fail(file, ascii, header_lines, column, offset, message)
            };
            if is_vertex {
                let p = record.xyz.map(|v| v as f32);
                if !p.iter().all(|v| v.is_finite()) {
                    return Err(fail(
                        1,
                        format!(
                            "vertex {} of {}: a coordinate is not a finite number",
                            i + 1,
                            def.count
                        ),
                    ));
                }
                points.push(Vec3::from(p));
                if vertex_normals {
                    normals.push(Vec3::from(record.normal.map(|v| v as f32)));
                }
                if let Some(integers) = vertex_colours {
                    colours.push(colour(record.rgb, integers));
                }
            } else if is_face {
                let mut vertices = Vec::with_capacity(record.indices.len());
                for (j, &k) in record.indices.iter().enumerate() {
                    match usize::try_from(k).ok().and_then(|k| points.get(k)) {
                        Some(&p) => vertices.push(p),
                        None => {
                            let column = match header.encoding {
                                Encoding::Ascii => index_column(&line, def, j),
                                _ => 1,
                            };
                            return Err(fail(column, format!(
                                "face {} of {}: vertex index {k} is out of range (the file has {} vertices, numbered from 0)",
                                i + 1, def.count, points.len()
                            )));
                        }
                    }
                }
                let indices = record.indices.iter().map(|&k| k as usize);
                let face_normals =
                    vertex_normals.then(|| indices.clone().map(|k| normals[k]).collect());
                let surface = match face_colours {
                    Some(integers) => mesh.colour(colour(record.rgb, integers)),
                    None => match mean_colour(indices.filter_map(|k| colours.get(k).copied())) {
                        Some(c) => mesh.colour(c),
                        None => mesh.default_surface(),
                    },
                };
                mesh.face(vertices, face_normals, surface, i + 1);
            }
        }
    }
    Ok(mesh.finish(name, "face"))
}

/// An error in the data: at line and column in ASCII, at a byte offset in
/// binary.
fn fail(
    file: &str,
    ascii: bool,
    line: usize,
    column: usize,
    offset: u64,
    message: String,
) -> Error {
    if ascii {
        Error::Parse {
            file: file.to_string(),
            line,
            column,
            message,
        }
    } else {
        Error::Invalid(format!("{file}: byte {offset}: {message}"))
    }
}

fn binary_error(
    file: &str,
    element: &str,
    i: usize,
    count: usize,
    offset: u64,
    at_end: bool,
    e: std::io::Error,
) -> Error {
    let why = if at_end || e.kind() == std::io::ErrorKind::UnexpectedEof {
        "the file ends".to_string()
    } else {
        e.to_string().lines().next().unwrap_or_default().to_string()
    };
    Error::Invalid(format!(
        "{file}: byte {offset}: {element} {} of {count}: {why}",
        i + 1
    ))
}
