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
use crate::scene::{Node, SurfaceId, EPS};
use crate::shapes::{
    uv, AxisBox, Blob, Cone, Disc, Heightfield, Hyperboloid, InfinitePlane, Metaball, Patch,
    Polygon, Shape, Sphere, Torus,
};

/// What a primitive statement made: a shape, several (capped), or nothing.
enum Made {
    One(Shape),
    Capped(Vec<Shape>),
    Dropped(String),
    /// Dropped with an advisory (suppressed by `report quiet`, 20).
    Advised(String),
}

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
        let made = match k {
            Some(Kw::Sphere) => {
                let r = self.real32("sphere radius")?;
                let c = self.vec3("sphere centre")?;
                if r < EPS {
                    Made::Dropped(format!("radius {r} is below 1e-5"))
                } else {
                    Made::One(Shape::Sphere(Sphere::new(c, r, false)))
                }
            }
            Some(Kw::Box) => {
                let a = self.vec3("box corner")?;
                let b = self.vec3("box opposite corner")?;
                match AxisBox::new(a, b) {
                    Some(x) => Made::One(Shape::AxisBox(x)),
                    None => Made::Dropped("it is thinner than 1e-5 along an axis".into()),
                }
            }
            Some(Kw::Plane) => {
                let p = self.vec3("plane point")?;
                let n = self.vec3("plane normal")?;
                match InfinitePlane::new(p, n) {
                    Some(x) => Made::One(Shape::InfinitePlane(x)),
                    None => Made::Dropped("its normal is zero".into()),
                }
            }
            Some(Kw::Disc) => {
                let r = self.real32("disc radius")?;
                let c = self.vec3("disc centre")?;
                let n = self.vec3("disc normal")?;
                match Disc::new(r, c, n) {
                    Some(x) => Made::One(Shape::Disc(x)),
                    None => Made::Dropped("its radius is below 1e-5 or its normal is zero".into()),
                }
            }
            Some(Kw::Cylinder) => {
                let r = self.real32("cylinder radius")?;
                let bottom = self.vec3("cylinder bottom")?;
                let top = self.vec3("cylinder top")?;
                self.cone(bottom, r, top, r, true)?
            }
            Some(Kw::Cone) => {
                let rb = self.real32("cone bottom radius")?;
                let bottom = self.vec3("cone bottom")?;
                let rt = self.real32("cone top radius")?;
                let top = self.vec3("cone top")?;
                self.cone(bottom, rb, top, rt, false)?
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
                match Hyperboloid::new(rb, bottom, rt, top, w) {
                    None => Made::Dropped(format!(
                        "radii {rb}, {rt} and waist {w} need 0 < waist <= both end radii, and the ends must differ"
                    )),
                    Some(h) if capped => {
                        let mut shapes = vec![Shape::Hyperboloid(Box::new(h))];
                        shapes.extend(caps(bottom, rb, top, rt));
                        Made::Capped(shapes)
                    }
                    Some(h) => Made::One(Shape::Hyperboloid(Box::new(h))),
                }
            }
            Some(Kw::Torus) => {
                let swept = self.real32("torus swept radius")?;
                let tube = self.real32("torus tube radius")?;
                let centre = self.vec3("torus centre")?;
                let axis = self.vec3("torus axis")?;
                match Torus::new(centre, axis, swept, tube) {
                    Some(t) => Made::One(Shape::Torus(Box::new(t))),
                    None => Made::Dropped(format!(
                        "radii {swept} and {tube} must be at least 1e-5 and the axis not zero"
                    )),
                }
            }
            Some(Kw::Blob) => self.blob()?,
            Some(_) => return Err(self.unexpected("an object")),
        };
        let open = !matches!(k, Some(Kw::Sphere | Kw::Box | Kw::Torus | Kw::Blob));
        let node = match made {
            Made::Dropped(why) => {
                self.warn_at(at, format!("degenerate {name} dropped: {why}"));
                return Ok(None);
            }
            Made::Advised(why) => {
                self.advise_at(at, format!("degenerate {name} dropped: {why}"));
                return Ok(None);
            }
            Made::One(shape) => {
                return Ok(Some(Item {
                    node: Node::primitive(shape, surface),
                    depth: 1,
                    open,
                }))
            }
            Made::Capped(shapes) => {
                let mut list = Node::list(
                    shapes
                        .into_iter()
                        .map(|s| Node::primitive(s, None::<SurfaceId>))
                        .collect(),
                );
                list.set_surface(surface);
                list
            }
        };
        Ok(Some(Item {
            node,
            depth: 2,
            open: false,
        }))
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
    fn blob(&mut self) -> PResult<Made> {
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
        if balls.is_empty() {
            return Ok(Made::Dropped("it has no metaballs".into()));
        }
        Ok(match Blob::new(threshold, balls) {
            Some(b) => Made::One(Shape::Blob(Box::new(b))),
            None => Made::Dropped("a metaball's strength or radius is below 1e-5".into()),
        })
    }

    /// `heightfield [s] file` (15): the file is read now.
    fn heightfield(&mut self) -> PResult<Made> {
        let at = self.offset();
        let path = self.existing_file("heightfield file")?;
        let samples = read_heightfield(&path).map_err(|e| {
            self.error_at(
                at,
                format!("cannot read heightfield file '{}': {e}", path.display()),
            )
        })?;
        Ok(match Heightfield::new(samples) {
            Some(h) => Made::One(Shape::Heightfield(Box::new(h))),
            None => Made::Dropped("every triangle is a hole".into()),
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

    /// A cone or cylinder (equal radii within EPS make a cylinder, 11.2),
    /// ends ordered narrow first as Rayshade does; with `capped`, its end
    /// discs too.
    fn cone(&mut self, bottom: Vec3, rb: f32, top: Vec3, rt: f32, cylinder: bool) -> PResult<Made> {
        let capped = self.capped()?;
        let shape = match cone_as_read(bottom, rb, top, rt, cylinder) {
            Ok(c) => c,
            Err(why) => return Ok(Made::Dropped(why)),
        };
        if !capped {
            return Ok(Made::One(Shape::Cone(shape)));
        }
        let rt = if (rb - rt).abs() < EPS { rb } else { rt };
        let mut shapes = vec![Shape::Cone(shape)];
        shapes.extend(caps(bottom, rb, top, rt));
        Ok(Made::Capped(shapes))
    }

    fn triangle(&mut self, at: usize, with_uv: bool) -> PResult<Made> {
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
        let (p, n, uvs) = (p, n, if with_uv { Some(uvs) } else { None });
        if !phong {
            let geometric = (p[1] - p[0]).cross(p[2] - p[1]);
            if !(geometric.length() > 0.0 && geometric.is_finite()) {
                return Ok(Made::Advised("it has zero area".into()));
            }
            return Ok(Made::One(Shape::Polygon(Polygon::new(p.to_vec()))));
        }
        Ok(match smooth_triangle(p, n, uvs) {
            SmoothTriangle::ZeroArea => Made::Advised("it has zero area".into()),
            SmoothTriangle::ZeroNormal => Made::Dropped("a vertex normal is zero".into()),
            SmoothTriangle::Made { patch, reversed } => {
                if reversed {
                    self.advise_at(
                        at,
                        "triangle's vertex normals disagree with its vertex order: the order is reversed",
                    );
                }
                Made::One(Shape::Patch(patch))
            }
        })
    }

    fn polygon(&mut self) -> PResult<Made> {
        let mut v = Vec::new();
        while self.at_real() {
            let k = v.len() + 1;
            let x = self.real32(&format!("polygon vertex {k} x"))?;
            let y = self.real32(&format!("polygon vertex {k} y"))?;
            let z = self.real32(&format!("polygon vertex {k} z"))?;
            v.push(Vec3::new(x, y, z));
        }
        if v.len() < 3 {
            return Ok(Made::Dropped(format!(
                "{} vertices (it needs at least 3)",
                v.len()
            )));
        }
        if !polygon_has_area(&v) {
            return Ok(Made::Dropped("it has no area".into()));
        }
        Ok(Made::One(Shape::Polygon(Polygon::new(v))))
    }
}

/// The cone or cylinder a `cone` (`cylinder`: the radii are equal) statement
/// makes, or why it is dropped: equal radii within EPS make a cylinder,
/// ends are ordered narrow first as Rayshade does (11.2).
pub(crate) fn cone_as_read(
    bottom: Vec3,
    rb: f32,
    top: Vec3,
    rt: f32,
    cylinder: bool,
) -> Result<Cone, String> {
    let axis = top - bottom;
    if cylinder && rb <= 0.0 {
        return Err(format!("radius {rb} is not positive"));
    }
    if !cylinder && (rb < 0.0 || rt < 0.0 || (rb < EPS && rt < EPS)) {
        return Err(format!("radii {rb} and {rt} (negative, or both zero)"));
    }
    if axis.length() < EPS || !axis.is_finite() {
        return Err("its ends coincide".to_string());
    }
    Ok(if (rb - rt).abs() < EPS {
        Cone::new(bottom, rb, top, rb, false)
    } else {
        let (a, ra, b, rb2) = uv::narrow_first(bottom, rb, top, rt);
        Cone::new(a, ra, b, rb2, false)
    })
}

/// What a Phong-shaded `triangle` (uv `None`) or `triangleuv` statement
/// with these vertices and normals makes.
pub(crate) enum SmoothTriangle {
    ZeroArea,
    ZeroNormal,
    /// `reversed`: the vertex normals disagreed with the vertex order, which
    /// was reversed to agree with them.
    Made {
        patch: Patch,
        reversed: bool,
    },
}

/// The Phong triangle of 11.2 as the reader builds it (the scene writer
/// asks the same question to find the statement that makes a patch).
pub(crate) fn smooth_triangle(
    p: [Vec3; 3],
    n: [Vec3; 3],
    uvs: Option<[Vec2; 3]>,
) -> SmoothTriangle {
    let geometric = (p[1] - p[0]).cross(p[2] - p[1]);
    if !(geometric.length() > 0.0 && geometric.is_finite()) {
        return SmoothTriangle::ZeroArea;
    }
    if n.iter().any(|v| !(v.length() > 0.0 && v.is_finite())) {
        return SmoothTriangle::ZeroNormal;
    }
    let mut order = [0usize, 1, 2];
    let with_uv = uvs.is_some();
    let mut uvs = uvs.unwrap_or([Vec2::ZERO; 3]);
    if n[0].dot(geometric) < 0.0 {
        // Trust the vertex normals: reverse the order, so that the
        // geometric normal (from the order) agrees with them.
        order = [0, 2, 1];
        if !with_uv {
            // Keep the as-written uv at the vertices (11.2: p1 (0, 0),
            // p2 (1, 0), p3 (0, 1)), now interpolated.
            uvs = [Vec2::ZERO, Vec2::X, Vec2::Y];
        }
    }
    let reversed = order != [0, 1, 2];
    let mut patch = Patch::new(order.map(|i| p[i]).to_vec(), order.map(|i| n[i]).to_vec());
    if with_uv || reversed {
        patch.uvs = Some(Box::new(order.map(|i| uvs[i]).to_vec()));
    }
    SmoothTriangle::Made { patch, reversed }
}

/// Whether `poly` keeps these vertices: Newell's normal is zero for a
/// polygon without area.
pub(crate) fn polygon_has_area(v: &[Vec3]) -> bool {
    let mut normal = Vec3::ZERO;
    for (i, a) in v.iter().enumerate() {
        let b = v[(i + 1) % v.len()];
        normal += Vec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    normal.length() > 0.0 && normal.is_finite()
}

/// The end discs of a capped solid around the axis from `bottom` to `top`,
/// normals outward; a pointed end (radius below EPS) needs none.
pub(crate) fn caps(bottom: Vec3, rb: f32, top: Vec3, rt: f32) -> Vec<Shape> {
    let axis = top - bottom;
    [(rb, bottom, -axis), (rt, top, axis)]
        .into_iter()
        .filter(|(r, _, _)| *r >= EPS)
        .filter_map(|(r, c, n)| Disc::new(r, c, n).map(Shape::Disc))
        .collect()
}
