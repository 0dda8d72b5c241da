//! Mesh writers: a scene's polygons and Phong patches as OFF, OBJ (with
//! its MTL), and PLY in ASCII or binary little-endian, so that a model can
//! leave glint and come back, and `glint gen` can write an SPD database as
//! a mesh. What is kept: the faces in the scene's order, vertex normals
//! (a flat face's vertices get a zero normal in OFF and PLY, the readers'
//! convention for flat faces in a smooth mesh), and each face's diffuse
//! colour; the readers give a colour white plastic's other attributes
//! (`mesh::colour_surface`), and the OBJ writer's MTL says exactly those,
//! so that the four files read back to the same scene. Numbers are
//! printed in the shortest form that reads back to the same `f32`
//! (`nff_write::Num`). Instances are written in place, transformed; any
//! other primitive, and CSG, is refused.

use std::collections::HashMap;
use std::io::{self, Write};

use super::mesh::colour_surface;
use super::nff_write::{Num, Xyz};
use crate::math::{Color, Vec3};
use crate::scene::{Node, Scene, Surface, SurfaceId};
use crate::shapes::Shape;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    Off,
    Obj,
    PlyAscii,
    PlyBinary,
}

/// One face: vertex indices into `Mesh::vertices`, flat or smooth, and
/// its colour.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    pub indices: Vec<u32>,
    pub smooth: bool,
    pub colour: Color,
}

/// Vertices (position and normal, zero for flat faces) shared by faces.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub faces: Vec<Face>,
    index: HashMap<[u32; 6], u32>,
}

impl Mesh {
    fn vertex(&mut self, p: Vec3, n: Vec3) -> u32 {
        let key = [p.x, p.y, p.z, n.x, n.y, n.z].map(f32::to_bits);
        *self.index.entry(key).or_insert_with(|| {
            self.positions.push(p);
            self.normals.push(n);
            (self.positions.len() - 1) as u32
        })
    }

    pub fn has_smooth_faces(&self) -> bool {
        self.faces.iter().any(|f| f.smooth)
    }
}

fn refuse(what: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, what)
}

/// The scene's faces, instances transformed into world space.
pub fn collect(scene: &Scene) -> io::Result<Mesh> {
    let mut mesh = Mesh::default();
    for node in &scene.world {
        walk(scene, node, None, &glam::DAffine3::IDENTITY, 0, &mut mesh)?;
    }
    Ok(mesh)
}

fn walk(
    scene: &Scene,
    node: &Node,
    inherited: Option<SurfaceId>,
    m: &glam::DAffine3,
    depth: u32,
    mesh: &mut Mesh,
) -> io::Result<()> {
    let surface = node.surface().or(inherited);
    match node {
        Node::Primitive(p) => {
            let colour = surface
                .and_then(|id| scene.surface(id))
                .unwrap_or_else(Surface::default_surface)
                .diffuse;
            let point = |v: &Vec3| {
                let q = m.transform_point3(v.as_dvec3());
                q.as_vec3()
            };
            let normal_matrix = m.matrix3.inverse().transpose();
            let (vertices, normals) = match &p.shape {
                Shape::Polygon(poly) => (&poly.vertices, None),
                Shape::Patch(patch) => (&patch.vertices, Some(&patch.normals)),
                other => return Err(refuse(format!("a mesh cannot hold a {}", other.name()))),
            };
            let identity = *m == glam::DAffine3::IDENTITY;
            let mut indices = Vec::with_capacity(vertices.len());
            for (k, v) in vertices.iter().enumerate() {
                let n = match normals.and_then(|n| n.get(k)) {
                    Some(n) if identity => *n,
                    Some(n) => (normal_matrix * n.as_dvec3()).normalize_or_zero().as_vec3(),
                    None => Vec3::ZERO,
                };
                let p = if identity { *v } else { point(v) };
                indices.push(mesh.vertex(p, n));
            }
            mesh.faces.push(Face {
                indices,
                smooth: normals.is_some(),
                colour,
            });
        }
        Node::Aggregate(a) => {
            for child in &a.children {
                walk(scene, child, surface, m, depth, mesh)?;
            }
        }
        Node::Instance(i) => {
            let object = scene
                .objects
                .get(i.object.0 as usize)
                .filter(|_| depth < 64)
                .ok_or_else(|| refuse("an instance of a missing definition".into()))?;
            let inner = *m * i.transform.matrix;
            walk(scene, &object.root, surface, &inner, depth + 1, mesh)?;
        }
        Node::Csg(_) => return Err(refuse("a mesh cannot hold CSG".into())),
    }
    Ok(())
}

/// A colour as OFF's reals: always with a point or exponent, so that no
/// reader takes it for 0..255 integers.
struct Real(f32);

impl std::fmt::Display for Real {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{:?}", self.0)
    }
}

pub fn write_off(mesh: &Mesh, out: &mut impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::new(out);
    let smooth = mesh.has_smooth_faces();
    writeln!(out, "{}", if smooth { "NOFF" } else { "OFF" })?;
    writeln!(out, "# written by glint")?;
    writeln!(out, "{} {} 0", mesh.positions.len(), mesh.faces.len())?;
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        if smooth {
            writeln!(out, "{} {}", Xyz(*p), Xyz(*n))?;
        } else {
            writeln!(out, "{}", Xyz(*p))?;
        }
    }
    for face in &mesh.faces {
        write!(out, "{}", face.indices.len())?;
        for i in &face.indices {
            write!(out, " {i}")?;
        }
        let c = face.colour;
        writeln!(out, " {} {} {}", Real(c.x), Real(c.y), Real(c.z))?;
    }
    out.flush()
}

/// The distinct colours in order of first use, and each face's.
fn palette(mesh: &Mesh) -> (Vec<Color>, Vec<usize>) {
    let mut colours = Vec::new();
    let mut seen: HashMap<[u32; 3], usize> = HashMap::new();
    let of_face = mesh
        .faces
        .iter()
        .map(|f| {
            *seen
                .entry(f.colour.to_array().map(f32::to_bits))
                .or_insert_with(|| {
                    colours.push(f.colour);
                    colours.len() - 1
                })
        })
        .collect();
    (colours, of_face)
}

/// OBJ text naming the material library `mtl_name` (see `write_mtl`).
/// Flat and smooth faces go in separate groups (`g`), as `tobj` reads a
/// group's normals all or none.
pub fn write_obj(mesh: &Mesh, mtl_name: &str, out: &mut impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::new(out);
    writeln!(out, "# written by glint\nmtllib {mtl_name}")?;
    for p in &mesh.positions {
        writeln!(out, "v {}", Xyz(*p))?;
    }
    if mesh.has_smooth_faces() {
        for n in &mesh.normals {
            writeln!(out, "vn {}", Xyz(*n))?;
        }
    }
    let (_, of_face) = palette(mesh);
    let mut group: Option<bool> = None;
    let mut material = None;
    for (k, (face, &colour)) in mesh.faces.iter().zip(&of_face).enumerate() {
        if group != Some(face.smooth) {
            writeln!(out, "g {}{k}", if face.smooth { "smooth" } else { "flat" })?;
            group = Some(face.smooth);
            material = None;
        }
        if material != Some(colour) {
            writeln!(out, "usemtl colour{colour}")?;
            material = Some(colour);
        }
        write!(out, "f")?;
        for i in &face.indices {
            if face.smooth {
                write!(out, " {}//{}", i + 1, i + 1)?;
            } else {
                write!(out, " {}", i + 1)?;
            }
        }
        writeln!(out)?;
    }
    out.flush()
}

/// The MTL of `write_obj`: one material per colour, the surface the other
/// readers give that colour.
pub fn write_mtl(mesh: &Mesh, out: &mut impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::new(out);
    writeln!(out, "# written by glint")?;
    for (k, c) in palette(mesh).0.into_iter().enumerate() {
        let s = colour_surface(c);
        writeln!(out, "newmtl colour{k}")?;
        writeln!(out, "Ka {}", Xyz(s.ambient))?;
        writeln!(out, "Kd {}", Xyz(s.diffuse))?;
        writeln!(out, "Ks {}", Xyz(s.specular))?;
        writeln!(out, "Ns {}", Num(s.specpow))?;
        writeln!(out, "illum 2")?;
    }
    out.flush()
}

pub fn write_ply(mesh: &Mesh, binary: bool, out: &mut impl Write) -> io::Result<()> {
    let mut out = io::BufWriter::new(out);
    let smooth = mesh.has_smooth_faces();
    let wide = mesh.faces.iter().any(|f| f.indices.len() > 255);
    let format = if binary {
        "binary_little_endian"
    } else {
        "ascii"
    };
    writeln!(out, "ply\nformat {format} 1.0\ncomment written by glint")?;
    writeln!(out, "element vertex {}", mesh.positions.len())?;
    writeln!(out, "property float x\nproperty float y\nproperty float z")?;
    if smooth {
        writeln!(
            out,
            "property float nx\nproperty float ny\nproperty float nz"
        )?;
    }
    writeln!(out, "element face {}", mesh.faces.len())?;
    let count_type = if wide { "uint" } else { "uchar" };
    writeln!(out, "property list {count_type} uint vertex_indices")?;
    writeln!(
        out,
        "property float red\nproperty float green\nproperty float blue"
    )?;
    writeln!(out, "end_header")?;
    for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
        let values: &[Vec3] = if smooth { &[*p, *n] } else { &[*p] };
        if binary {
            for v in values {
                for x in v.to_array() {
                    out.write_all(&x.to_le_bytes())?;
                }
            }
        } else if smooth {
            writeln!(out, "{} {}", Xyz(*p), Xyz(*n))?;
        } else {
            writeln!(out, "{}", Xyz(*p))?;
        }
    }
    for face in &mesh.faces {
        let c = face.colour;
        if binary {
            let n = face.indices.len();
            if wide {
                out.write_all(&(n as u32).to_le_bytes())?;
            } else {
                out.write_all(&[n as u8])?;
            }
            for i in &face.indices {
                out.write_all(&i.to_le_bytes())?;
            }
            for x in c.to_array() {
                out.write_all(&x.to_le_bytes())?;
            }
        } else {
            write!(out, "{}", face.indices.len())?;
            for i in &face.indices {
                write!(out, " {i}")?;
            }
            writeln!(out, " {}", Xyz(c))?;
        }
    }
    out.flush()
}

/// Writes `scene` in `format`; for OBJ, `mtl` receives the material
/// library, which the OBJ text names `mtl_name`.
pub fn write(
    scene: &Scene,
    format: MeshFormat,
    mtl_name: &str,
    out: &mut impl Write,
    mtl: &mut impl Write,
) -> io::Result<()> {
    let mesh = collect(scene)?;
    match format {
        MeshFormat::Off => write_off(&mesh, out),
        MeshFormat::Obj => {
            write_obj(&mesh, mtl_name, out)?;
            write_mtl(&mesh, mtl)
        }
        MeshFormat::PlyAscii => write_ply(&mesh, false, out),
        MeshFormat::PlyBinary => write_ply(&mesh, true, out),
    }
}
