//! The primitives (spec 11.2) with their degenerate rules: a degenerate
//! primitive draws a warning and is dropped, never an error. Each takes an
//! optional surface (8.7) and otherwise the current surface of its block,
//! except `heightfield`, which keeps none (8.6 quirk).
//!
//! Triangles: 9 numbers make a flat one, 18 a Phong-shaded one whose
//! vertex normals are trusted over the vertex order (when n1 points away
//! from the geometric normal the order is reversed, with an advisory).
//! `poly` reads numbers in threes until the next statement, never sizing
//! anything from a count. glint's extensions: `hyperboloid`, and `capped`
//! after the numbers of `cylinder`, `cone` and `hyperboloid`, which makes
//! a `list` of the surface and its end discs, normals outward.

use glam::Vec2;

use super::lexer::{Kw, Tok};
use super::parser::{Item, PResult, Parser};
use crate::formats::heightfield::read_heightfield;
use crate::math::Vec3;
use crate::scene::primitive_rules::{self as rules, Degenerate, Made};
use crate::scene::SurfaceId;
use crate::shapes::{Heightfield, Metaball, Shape};

impl Parser<'_> {
    /// A primitive; `k` is its keyword (`None`: the extension word).
    pub fn primitive(&mut self, k: Option<Kw>) -> PResult<Option<Item>> {
        let at = self.offset();
        let name = match k {
            Some(k) => k.name(),
            None => {
                self.extension(at, "hyperboloid is")?;
                "hyperboloid"
            }
        };
        self.bump();
        let explicit = if k == Some(Kw::Heightfield) {
            self.heightfield_surface()?
        } else {
            self.optional_surface(name)?.map(|s| s.id)
        };
        let surface = match k {
            Some(Kw::Heightfield) => explicit,
            _ => explicit.or_else(|| self.current_surface()),
        };
        let made: Result<Made, Degenerate> = match k {
            Some(Kw::Sphere) => {
                let r = self.real32("sphere radius")?;
                let c = self.vec3("sphere centre")?;
                rules::sphere(r, c)
            }
            Some(Kw::Box) => {
                let a = self.vec3("box corner")?;
                let b = self.vec3("box opposite corner")?;
                rules::axis_box(a, b)
            }
            Some(Kw::Plane) => {
                let p = self.vec3("plane point")?;
                let n = self.vec3("plane normal")?;
                rules::plane(p, n)
            }
            Some(Kw::Disc) => {
                let r = self.real32("disc radius")?;
                let c = self.vec3("disc centre")?;
                let n = self.vec3("disc normal")?;
                rules::disc(r, c, n)
            }
            Some(Kw::Cylinder) => {
                let r = self.real32("cylinder radius")?;
                let bottom = self.vec3("cylinder bottom")?;
                let top = self.vec3("cylinder top")?;
                let capped = self.capped()?;
                rules::cylinder(r, bottom, top, capped)
            }
            Some(Kw::Cone) => {
                let rb = self.real32("cone bottom radius")?;
                let bottom = self.vec3("cone bottom")?;
                let rt = self.real32("cone top radius")?;
                let top = self.vec3("cone top")?;
                let capped = self.capped()?;
                rules::cone(rb, bottom, rt, top, capped)
            }
            Some(Kw::Triangle) => self.triangle(at, false)?,
            Some(Kw::Triangleuv) => self.triangle(at, true)?,
            Some(Kw::Poly) => self.polygon()?,
            Some(Kw::Heightfield) => self.heightfield()?,
            None => {
                let rb = self.real32("hyperboloid bottom radius")?;
                let bottom = self.vec3("hyperboloid bottom")?;
                let rt = self.real32("hyperboloid top radius")?;
                let top = self.vec3("hyperboloid top")?;
                let w = self.real32("hyperboloid waist radius")?;
                let capped = self.capped()?;
                rules::hyperboloid(rb, bottom, rt, top, w, capped)
            }
            Some(Kw::Torus) => {
                let swept = self.real32("torus swept radius")?;
                let tube = self.real32("torus tube radius")?;
                let centre = self.vec3("torus centre")?;
                let axis = self.vec3("torus axis")?;
                rules::torus(swept, tube, centre, axis)
            }
            Some(Kw::Blob) => self.blob()?,
            Some(_) => return Err(self.unexpected("an object")),
        };
        match made {
            Err(Degenerate { why, advisory }) => {
                let message = format!("degenerate {name} dropped: {why}");
                if advisory {
                    self.advise_at(at, message);
                } else {
                    self.warn_at(at, message);
                }
                Ok(None)
            }
            Ok(made) => {
                let capped = matches!(made, Made::Capped(_));
                let open = !made.is_closed();
                Ok(Some(Item {
                    node: made.into_node(surface),
                    depth: if capped { 2 } else { 1 },
                    open,
                }))
            }
        }
    }

    /// `heightfield`'s optional surface: a first identifier is a surface
    /// exactly when an attribute, identifier or path name follows (8.7).
    fn heightfield_surface(&mut self) -> PResult<Option<SurfaceId>> {
        let is_surface = match (self.peek(), self.peek_at(1)) {
            (Tok::Ident(_), Tok::Ident(n)) => n != "hyperboloid",
            (Tok::Ident(_), Tok::Path(_)) => true,
            (Tok::Ident(_), _) => {
                self.pos += 1;
                let attr = self.at_attribute();
                self.pos -= 1;
                attr
            }
            (Tok::Path(_), _) => false,
            _ => self.at_surface(),
        };
        Ok(if is_surface {
            Some(self.surface_spec("heightfield")?.id)
        } else {
            None
        })
    }

    /// `blob [s] threshold {strength radius centre}` (11.2): groups of five
    /// numbers until the next statement.
    fn blob(&mut self) -> PResult<Result<Made, Degenerate>> {
        let threshold = self.real32("blob threshold")?;
        let mut balls = Vec::new();
        while self.at_real() {
            let k = balls.len() + 1;
            let strength = self.real32(&format!("blob metaball {k} strength"))?;
            let radius = self.real32(&format!("blob metaball {k} radius"))?;
            let centre = self.vec3(&format!("blob metaball {k} centre"))?;
            balls.push(Metaball {
                strength,
                radius,
                centre,
            });
        }
        Ok(rules::blob(threshold, balls))
    }

    /// `heightfield [s] file` (15): the file is read now.
    fn heightfield(&mut self) -> PResult<Result<Made, Degenerate>> {
        let at = self.offset();
        let path = self.existing_file("heightfield file")?;
        let samples = read_heightfield(&path).map_err(|e| {
            self.error_at(
                at,
                format!("cannot read heightfield file '{}': {e}", path.display()),
            )
        })?;
        Ok(match Heightfield::new(samples) {
            Some(h) => Ok(Made::One(Shape::Heightfield(Box::new(h)))),
            None => Err(Degenerate {
                why: "every triangle is a hole".into(),
                advisory: false,
            }),
        })
    }

    /// Takes the extension word `capped` if it follows.
    fn capped(&mut self) -> PResult<bool> {
        if matches!(self.peek(), Tok::Ident(s) if s == "capped") {
            self.extension(self.offset(), "capped is")?;
            self.bump();
            return Ok(true);
        }
        Ok(false)
    }

    fn triangle(&mut self, at: usize, with_uv: bool) -> PResult<Result<Made, Degenerate>> {
        let mut p = [Vec3::ZERO; 3];
        let mut n = [Vec3::ZERO; 3];
        let mut uvs = [Vec2::ZERO; 3];
        let phong = if with_uv {
            for i in 0..3 {
                p[i] = self.vec3(&format!("triangleuv vertex {}", i + 1))?;
                n[i] = self.vec3(&format!("triangleuv normal {}", i + 1))?;
                let u = self.real32(&format!("triangleuv vertex {} u", i + 1))?;
                let v = self.real32(&format!("triangleuv vertex {} v", i + 1))?;
                uvs[i] = Vec2::new(u, v);
            }
            true
        } else {
            // p1 p2 p3, or p1 n1 p2 n2 p3 n3: the count decides (11.2).
            let mut v = Vec::with_capacity(6);
            for i in 0..3 {
                v.push(self.vec3(&format!("triangle vector {}", i + 1))?);
            }
            if self.at_real() {
                for i in 3..6 {
                    v.push(self.vec3(&format!("triangle vector {}", i + 1))?);
                }
                p = [v[0], v[2], v[4]];
                n = [v[1], v[3], v[5]];
                true
            } else {
                p = [v[0], v[1], v[2]];
                false
            }
        };
        let normals = phong.then_some(n);
        let uvs = with_uv.then_some(uvs);
        Ok(rules::triangle(p, normals, uvs).map(|t| {
            if t.reversed {
                self.advise_at(
                    at,
                    "triangle's vertex normals disagree with its vertex order: the order is reversed",
                );
            }
            t.made
        }))
    }

    fn polygon(&mut self) -> PResult<Result<Made, Degenerate>> {
        let mut v = Vec::new();
        while self.at_real() {
            let k = v.len() + 1;
            let x = self.real32(&format!("polygon vertex {k} x"))?;
            let y = self.real32(&format!("polygon vertex {k} y"))?;
            let z = self.real32(&format!("polygon vertex {k} z"))?;
            v.push(Vec3::new(x, y, z));
        }
        Ok(rules::polygon(v))
    }
}
