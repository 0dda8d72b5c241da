//! Primitive statements (spec 11.2, glint's `hyperboloid` and `capped`).
//! For every shape the statement is checked against the constructor the
//! reader calls (and `scene::primitive_rules`, the reader's own rules
//! for polygons, cones, caps and Phong triangles), so what is written is
//! what reads back; a shape no
//! statement makes is refused with the reason.

use glam::Vec2;

use super::numbers::{preimage, real32, triple};
use crate::math::Vec3;
use crate::scene::primitive_rules::{self as rules, Made};
use crate::scene::{Node, EPS};
use crate::shapes::{
    AxisBox, Blob, Cone, Disc, Heightfield, Hyperboloid, InfinitePlane, Patch, Shape, Sphere, Torus,
};

/// Where heightfield samples go: gives the file name to write for one.
pub(super) type HeightfieldSink<'a> = dyn FnMut(&Heightfield) -> Result<String, String> + 'a;

/// The statement for `shape` with the named surface, if any.
pub(super) fn primitive_statement(
    shape: &Shape,
    surface: Option<&str>,
    heightfields: &mut HeightfieldSink,
) -> Result<String, String> {
    let s = surface.map(|s| format!(" {s}")).unwrap_or_default();
    Ok(match shape {
        Shape::Sphere(x) => format!("sphere{s} {}", sphere(x)?),
        Shape::AxisBox(b) => {
            if AxisBox::new(b.min(), b.max()) != Some(*b) {
                return Err("a box the reader would not make".into());
            }
            format!(
                "box{s} {} {}",
                triple(b.min(), "corner")?,
                triple(b.max(), "corner")?
            )
        }
        Shape::InfinitePlane(p) => {
            let n = preimage(p.normal(), |v| {
                InfinitePlane::new(p.point(), v) == Some(**p)
            })
            .ok_or("a plane whose normal the reader cannot make again")?;
            format!(
                "plane{s} {} {}",
                triple(p.point(), "point")?,
                triple(n, "normal")?
            )
        }
        Shape::Disc(d) => {
            let n = preimage(d.normal(), |v| {
                Disc::new(d.radius(), d.centre(), v) == Some(*d)
            })
            .ok_or("a disc whose normal the reader cannot make again")?;
            format!(
                "disc{s} {} {} {}",
                real32(d.radius(), "radius")?,
                triple(d.centre(), "centre")?,
                triple(n, "normal")?
            )
        }
        Shape::Cone(c) => ConeForm::of(c)?.text(&s)?,
        Shape::Torus(t) => {
            let made = Torus::new(
                t.centre(),
                t.given_axis(),
                t.swept_radius(),
                t.tube_radius(),
            );
            if made.as_ref() != Some(&**t) {
                return Err("a torus the reader would not make".into());
            }
            format!(
                "torus{s} {} {} {} {}",
                real32(t.swept_radius(), "swept radius")?,
                real32(t.tube_radius(), "tube radius")?,
                triple(t.centre(), "centre")?,
                triple(t.given_axis(), "axis")?
            )
        }
        Shape::Hyperboloid(h) => hyperboloid_text(h, &s)?,
        Shape::Blob(b) => {
            if Blob::new(b.threshold(), b.balls().to_vec()).as_ref() != Some(&**b) {
                return Err("a blob the reader would not make".into());
            }
            let mut text = format!("blob{s} {}", real32(b.threshold(), "threshold")?);
            for m in b.balls() {
                text += &format!(
                    " {} {} {}",
                    real32(m.strength, "metaball strength")?,
                    real32(m.radius, "metaball radius")?,
                    triple(m.centre, "metaball centre")?
                );
            }
            text
        }
        Shape::Polygon(p) => {
            if rules::polygon(p.vertices.clone()).is_err() {
                return Err("a polygon without area (the reader drops it)".into());
            }
            let mut text = format!("poly{s}");
            for &v in &p.vertices {
                text += &format!(" {}", triple(v, "vertex")?);
            }
            text
        }
        Shape::Patch(p) => patch_text(p, &s)?,
        Shape::Heightfield(h) => format!("heightfield{s} {}", heightfields(h)?),
        Shape::Polyhedron(_) => {
            return Err("Rayshade has no polyhedron (glint's NFF extension `ph`)".into())
        }
    })
}

fn sphere(x: &Sphere) -> Result<String, String> {
    if x.inside_only {
        return Err("an inside-only sphere (NFF's negative radius) has no Rayshade form".into());
    }
    if x.radius.is_nan() || x.radius < EPS {
        return Err(format!(
            "a sphere of radius {} (the reader drops it)",
            x.radius
        ));
    }
    Ok(format!(
        "{} {}",
        real32(x.radius, "radius")?,
        triple(x.center, "centre")?
    ))
}

/// A cone as a `cone` or `cylinder` statement's numbers.
struct ConeForm {
    cylinder: bool,
    bottom: Vec3,
    rb: f32,
    top: Vec3,
    rt: f32,
}

impl ConeForm {
    fn of(c: &Cone) -> Result<ConeForm, String> {
        if c.inside_only {
            return Err("an inside-only cone (NFF's negative radii) has no Rayshade form".into());
        }
        let cylinder = c.base_radius == c.apex_radius;
        let form = ConeForm {
            cylinder,
            bottom: c.base,
            rb: c.base_radius,
            top: c.apex,
            rt: c.apex_radius,
        };
        match form.made() {
            Ok(made) if made == *c => Ok(form),
            Ok(_) if c.base_radius > c.apex_radius => Err(
                "a cone wider at its base than at its apex: the reader puts the narrow end first"
                    .into(),
            ),
            Ok(_) => Err(
                "a cone whose radii differ by less than 1e-5: the reader makes it a cylinder"
                    .into(),
            ),
            Err(why) => Err(format!("a cone the reader drops: {why}")),
        }
    }

    /// The same cone written top first (as a file may have it, wide end
    /// first): the reader orders it back, but `capped` puts its discs in
    /// the written order.
    fn reversed(&self) -> ConeForm {
        ConeForm {
            cylinder: self.cylinder,
            bottom: self.top,
            rb: self.rt,
            top: self.bottom,
            rt: self.rb,
        }
    }

    fn text(&self, s: &str) -> Result<String, String> {
        Ok(if self.cylinder {
            format!(
                "cylinder{s} {} {} {}",
                real32(self.rb, "radius")?,
                triple(self.bottom, "bottom")?,
                triple(self.top, "top")?
            )
        } else {
            format!(
                "cone{s} {} {} {} {}",
                real32(self.rb, "bottom radius")?,
                triple(self.bottom, "bottom")?,
                real32(self.rt, "top radius")?,
                triple(self.top, "top")?
            )
        })
    }

    /// The statement's `cone` or `cylinder` rule.
    fn rule(&self, capped: bool) -> Result<Made, rules::Degenerate> {
        if self.cylinder {
            rules::cylinder(self.rb, self.bottom, self.top, capped)
        } else {
            rules::cone(self.rb, self.bottom, self.rt, self.top, capped)
        }
    }

    /// The cone the statement makes, or why the reader drops it.
    fn made(&self) -> Result<Cone, String> {
        match self.rule(false) {
            Ok(Made::One(Shape::Cone(c))) => Ok(*c),
            Ok(_) => Err("it makes no single cone".into()),
            Err(d) => Err(d.why),
        }
    }

    /// The cone and end discs the statement makes with `capped`.
    fn capped(&self) -> Option<Vec<Shape>> {
        match self.rule(true) {
            Ok(Made::Capped(shapes)) => Some(shapes),
            _ => None,
        }
    }
}

fn hyperboloid_text(h: &Hyperboloid, s: &str) -> Result<String, String> {
    let made = Hyperboloid::new(
        h.bottom_radius,
        h.bottom,
        h.top_radius,
        h.top,
        h.waist_radius,
    );
    if made.as_ref() != Some(h) {
        return Err("a hyperboloid the reader would not make".into());
    }
    Ok(format!(
        "hyperboloid{s} {} {} {} {} {}",
        real32(h.bottom_radius, "bottom radius")?,
        triple(h.bottom, "bottom")?,
        real32(h.top_radius, "top radius")?,
        triple(h.top, "top")?,
        real32(h.waist_radius, "waist radius")?
    ))
}

/// A Phong triangle: `triangle` when it has no uv, else `triangleuv`,
/// with its vertices in the order (as written or reversed) from which the
/// reader's normal rule gives back exactly this patch.
fn patch_text(p: &Patch, s: &str) -> Result<String, String> {
    let n = p.vertices.len();
    if n != 3 || p.normals.len() != 3 {
        return Err(format!(
            "a patch of {n} vertices: Rayshade's smooth triangle has 3 (split it into triangles)"
        ));
    }
    let verts = [p.vertices[0], p.vertices[1], p.vertices[2]];
    let mut normals = [Vec3::ZERO; 3];
    for (m, &unit) in normals.iter_mut().zip(&p.normals) {
        *m = preimage(unit, |v| v.normalize() == unit)
            .ok_or("a vertex normal the reader cannot make again")?;
    }
    let uvs: Option<[Vec2; 3]> = match p.uvs.as_deref().map(Vec::as_slice) {
        None => None,
        Some([a, b, c]) => Some([*a, *b, *c]),
        Some(_) => return Err("a patch with uvs for other than its 3 vertices".into()),
    };
    let makes = |order: [usize; 3], with_uv: bool| {
        let made = rules::triangle(
            order.map(|i| verts[i]),
            Some(order.map(|i| normals[i])),
            if with_uv {
                uvs.map(|u| order.map(|i| u[i]))
            } else {
                None
            },
        );
        matches!(made, Ok(t) if t.made == Made::One(Shape::Patch(Box::new(p.clone()))))
    };
    let forms = [
        ([0, 1, 2], false),
        ([0, 2, 1], false),
        ([0, 1, 2], true),
        ([0, 2, 1], true),
    ];
    let Some(&(order, with_uv)) = forms
        .iter()
        .find(|(o, uv)| (!*uv || uvs.is_some()) && makes(*o, *uv))
    else {
        return Err(
            "a patch whose vertex normals and uvs no triangle statement gives back (the reader orders vertices by the first normal)"
                .into(),
        );
    };
    let mut text = format!("{}{s}", if with_uv { "triangleuv" } else { "triangle" });
    for i in order {
        text += &format!(
            " {} {}",
            triple(verts[i], "vertex")?,
            triple(normals[i], "normal")?
        );
        if let (true, Some(u)) = (with_uv, uvs) {
            text += &format!(" {} {}", real32(u[i].x, "u")?, real32(u[i].y, "v")?);
        }
    }
    Ok(text)
}

/// The `capped` statement that makes this list (a cylinder, cone or
/// hyperboloid and its end discs, none with a surface of its own), if one
/// does.
pub(super) fn capped_statement(children: &[Node], surface: Option<&str>) -> Option<String> {
    let shapes: Vec<&Shape> = children
        .iter()
        .map(|c| match c {
            Node::Primitive(p) if p.surface.is_none() => Some(&p.shape),
            _ => None,
        })
        .collect::<Option<_>>()?;
    let s = surface.map(|s| format!(" {s}")).unwrap_or_default();
    let same = |made: Option<Vec<Shape>>| made.is_some_and(|m| m.iter().eq(shapes.iter().copied()));
    let text = match shapes.first()? {
        Shape::Cone(c) => {
            let form = ConeForm::of(c).ok()?;
            let reversed = form.reversed();
            if same(form.capped()) {
                form.text(&s).ok()?
            } else if reversed.made().as_ref() == Ok(c) && same(reversed.capped()) {
                reversed.text(&s).ok()?
            } else {
                return None;
            }
        }
        Shape::Hyperboloid(h) => {
            let made = rules::hyperboloid(
                h.bottom_radius,
                h.bottom,
                h.top_radius,
                h.top,
                h.waist_radius,
                true,
            );
            if !same(match made {
                Ok(Made::Capped(shapes)) => Some(shapes),
                _ => None,
            }) {
                return None;
            }
            hyperboloid_text(h, &s).ok()?
        }
        _ => return None,
    };
    Some(format!("{text} capped"))
}
