//! Primitives from their parameters, by Rayshade's rules (spec 11.2): what
//! makes one degenerate, when a cone is a cylinder, which end of a cone
//! comes first, what `capped` adds, which way a Phong triangle faces.
//!
//! One place for these rules, so that every way of building a scene makes
//! the same tree from the same numbers: the Rayshade reader turns a
//! `Degenerate` into a warning and drops the primitive (as Rayshade does);
//! the Python builder raises it as an error naming the primitive.

use glam::Vec2;

use super::node::{Node, SurfaceId};
use super::surface::EPS;
use crate::math::Vec3;
use crate::shapes::{
    uv, AxisBox, Blob, Cone, Disc, Hyperboloid, InfinitePlane, Metaball, Patch, Polygon, Shape,
    Sphere, Torus,
};

/// What a primitive's parameters made.
#[derive(Clone, Debug, PartialEq)]
pub enum Made {
    One(Shape),
    /// A capped solid: the surface and its end discs, as one list.
    Capped(Vec<Shape>),
}

impl Made {
    /// Whether what was made bounds a solid: a closed shape, or an open
    /// one with its caps.
    pub fn is_closed(&self) -> bool {
        match self {
            Made::One(shape) => shape.is_closed(),
            Made::Capped(_) => true,
        }
    }

    /// The node for the scene tree: the shape, or a list holding the
    /// surface and its caps with the surface on the list.
    pub fn into_node(self, surface: Option<SurfaceId>) -> Node {
        match self {
            Made::One(shape) => Node::primitive(shape, surface),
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
        }
    }
}

/// Why parameters make no primitive.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Degenerate {
    pub why: String,
    /// Rayshade reports this one as an advisory, not a warning (it is
    /// suppressed by `report quiet`).
    pub advisory: bool,
}

fn dropped<T>(why: impl Into<String>) -> Result<T, Degenerate> {
    Err(Degenerate {
        why: why.into(),
        advisory: false,
    })
}

pub fn sphere(radius: f32, centre: Vec3) -> Result<Made, Degenerate> {
    if radius.is_nan() || radius < EPS {
        return dropped(format!("radius {radius} is below 1e-5"));
    }
    Ok(Made::One(Shape::Sphere(Sphere::new(centre, radius, false))))
}

pub fn axis_box(corner: Vec3, opposite: Vec3) -> Result<Made, Degenerate> {
    match AxisBox::new(corner, opposite) {
        Some(b) => Ok(Made::One(Shape::AxisBox(b))),
        None => dropped("it is thinner than 1e-5 along an axis"),
    }
}

pub fn plane(point: Vec3, normal: Vec3) -> Result<Made, Degenerate> {
    match InfinitePlane::new(point, normal) {
        Some(p) => Ok(Made::One(Shape::InfinitePlane(Box::new(p)))),
        None => dropped("its normal is zero"),
    }
}

pub fn disc(radius: f32, centre: Vec3, normal: Vec3) -> Result<Made, Degenerate> {
    match Disc::new(radius, centre, normal) {
        Some(d) => Ok(Made::One(Shape::Disc(d))),
        None => dropped("its radius is below 1e-5 or its normal is zero"),
    }
}

pub fn cylinder(radius: f32, bottom: Vec3, top: Vec3, capped: bool) -> Result<Made, Degenerate> {
    cone_or_cylinder(bottom, radius, top, radius, true, capped)
}

pub fn cone(
    bottom_radius: f32,
    bottom: Vec3,
    top_radius: f32,
    top: Vec3,
    capped: bool,
) -> Result<Made, Degenerate> {
    cone_or_cylinder(bottom, bottom_radius, top, top_radius, false, capped)
}

/// A cone or cylinder (equal radii within EPS make a cylinder, 11.2),
/// ends ordered narrow first as Rayshade does; with `capped`, its end
/// discs too.
fn cone_or_cylinder(
    bottom: Vec3,
    rb: f32,
    top: Vec3,
    rt: f32,
    cylinder: bool,
    capped: bool,
) -> Result<Made, Degenerate> {
    let axis = top - bottom;
    if cylinder && (rb.is_nan() || rb <= 0.0) {
        return dropped(format!("radius {rb} is not positive"));
    }
    if !cylinder && (rb.is_nan() || rt.is_nan() || rb < 0.0 || rt < 0.0 || (rb < EPS && rt < EPS)) {
        return dropped(format!("radii {rb} and {rt} (negative, or both zero)"));
    }
    if axis.length() < EPS || !axis.is_finite() {
        return dropped("its ends coincide");
    }
    let shape = if (rb - rt).abs() < EPS {
        Cone::new(bottom, rb, top, rb, false)
    } else {
        let (a, ra, b, rb2) = uv::narrow_first(bottom, rb, top, rt);
        Cone::new(a, ra, b, rb2, false)
    };
    if !capped {
        return Ok(Made::One(Shape::Cone(Box::new(shape))));
    }
    let rt = if (rb - rt).abs() < EPS { rb } else { rt };
    let mut shapes = vec![Shape::Cone(Box::new(shape))];
    shapes.extend(caps(bottom, rb, top, rt));
    Ok(Made::Capped(shapes))
}

/// glint's extension (docs/rayshade-extensions.md): a hyperboloid of one
/// sheet between two end circles with a waist.
pub fn hyperboloid(
    bottom_radius: f32,
    bottom: Vec3,
    top_radius: f32,
    top: Vec3,
    waist: f32,
    capped: bool,
) -> Result<Made, Degenerate> {
    let (rb, rt) = (bottom_radius, top_radius);
    match Hyperboloid::new(rb, bottom, rt, top, waist) {
        None => dropped(format!(
            "radii {rb}, {rt} and waist {waist} need 0 < waist <= both end radii, and the ends must differ"
        )),
        Some(h) if capped => {
            let mut shapes = vec![Shape::Hyperboloid(Box::new(h))];
            shapes.extend(caps(bottom, rb, top, rt));
            Ok(Made::Capped(shapes))
        }
        Some(h) => Ok(Made::One(Shape::Hyperboloid(Box::new(h)))),
    }
}

pub fn torus(swept: f32, tube: f32, centre: Vec3, axis: Vec3) -> Result<Made, Degenerate> {
    match Torus::new(centre, axis, swept, tube) {
        Some(t) => Ok(Made::One(Shape::Torus(Box::new(t)))),
        None => dropped(format!(
            "radii {swept} and {tube} must be at least 1e-5 and the axis not zero"
        )),
    }
}

pub fn blob(threshold: f32, balls: Vec<Metaball>) -> Result<Made, Degenerate> {
    if balls.is_empty() {
        return dropped("it has no metaballs");
    }
    match Blob::new(threshold, balls) {
        Some(b) => Ok(Made::One(Shape::Blob(Box::new(b)))),
        None => dropped("a metaball's strength or radius is below 1e-5"),
    }
}

/// A polygon of three or more vertices with an area.
pub fn polygon(vertices: Vec<Vec3>) -> Result<Made, Degenerate> {
    if vertices.len() < 3 {
        return dropped(format!("{} vertices (it needs at least 3)", vertices.len()));
    }
    // Newell's normal: zero for a polygon without area.
    let mut normal = Vec3::ZERO;
    for (i, a) in vertices.iter().enumerate() {
        let b = vertices[(i + 1) % vertices.len()];
        normal += Vec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    if !(normal.length() > 0.0 && normal.is_finite()) {
        return dropped("it has no area");
    }
    Ok(Made::One(Shape::Polygon(Polygon::new(vertices))))
}

/// A triangle made: the shape, and whether its vertex order was reversed
/// to agree with its vertex normals (Rayshade says so in an advisory).
#[derive(Clone, Debug, PartialEq)]
pub struct MadeTriangle {
    pub made: Made,
    pub reversed: bool,
}

/// A triangle: flat without normals, Phong-shaded with them, with uv at
/// the vertices for `triangleuv`. Vertex normals are trusted over the
/// vertex order: when n1 points away from the geometric normal the order
/// is reversed.
pub fn triangle(
    p: [Vec3; 3],
    normals: Option<[Vec3; 3]>,
    uvs: Option<[Vec2; 3]>,
) -> Result<MadeTriangle, Degenerate> {
    let geometric = (p[1] - p[0]).cross(p[2] - p[1]);
    if !(geometric.length() > 0.0 && geometric.is_finite()) {
        return Err(Degenerate {
            why: "it has zero area".into(),
            advisory: true,
        });
    }
    let Some(n) = normals else {
        return Ok(MadeTriangle {
            made: Made::One(Shape::Polygon(Polygon::new(p.to_vec()))),
            reversed: false,
        });
    };
    if n.iter().any(|v| !(v.length() > 0.0 && v.is_finite())) {
        return dropped("a vertex normal is zero");
    }
    let with_uv = uvs.is_some();
    let mut uvs = uvs.unwrap_or([Vec2::ZERO; 3]);
    let mut order = [0usize, 1, 2];
    let reversed = n[0].dot(geometric) < 0.0;
    if reversed {
        order = [0, 2, 1];
        if !with_uv {
            // Keep the as-written uv at the vertices (11.2: p1 (0, 0),
            // p2 (1, 0), p3 (0, 1)), now interpolated.
            uvs = [Vec2::ZERO, Vec2::X, Vec2::Y];
        }
    }
    let mut patch = Patch::new(order.map(|i| p[i]).to_vec(), order.map(|i| n[i]).to_vec());
    if with_uv || reversed {
        patch.uvs = Some(Box::new(order.map(|i| uvs[i]).to_vec()));
    }
    Ok(MadeTriangle {
        made: Made::One(Shape::Patch(Box::new(patch))),
        reversed,
    })
}

/// The end discs of a capped solid around the axis from `bottom` to `top`,
/// normals outward; a pointed end (radius below EPS) needs none.
fn caps(bottom: Vec3, rb: f32, top: Vec3, rt: f32) -> Vec<Shape> {
    let axis = top - bottom;
    [(rb, bottom, -axis), (rt, top, axis)]
        .into_iter()
        .filter(|(r, _, _)| *r >= EPS)
        .filter_map(|(r, c, n)| Disc::new(r, c, n).map(Shape::Disc))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_parameters_are_refused_with_a_reason() {
        assert!(sphere(0.0, Vec3::ZERO).is_err());
        assert!(sphere(f32::NAN, Vec3::ZERO).is_err());
        assert!(cylinder(1.0, Vec3::ZERO, Vec3::ZERO, false).is_err());
        assert!(cone(-1.0, Vec3::ZERO, 1.0, Vec3::Z, false).is_err());
        assert!(polygon(vec![Vec3::ZERO, Vec3::X]).is_err());
        let flat = triangle([Vec3::ZERO, Vec3::X, Vec3::X * 2.0], None, None).unwrap_err();
        assert!(flat.advisory, "a flat triangle is an advisory in Rayshade");
        assert!(blob(0.5, Vec::new()).is_err());
    }

    #[test]
    fn a_cone_keeps_its_narrow_end_first_and_capping_adds_its_discs() {
        let Made::One(Shape::Cone(c)) = cone(2.0, Vec3::ZERO, 1.0, Vec3::Z, false).unwrap() else {
            panic!("a cone");
        };
        assert_eq!((c.base, c.base_radius), (Vec3::Z, 1.0));
        let Made::Capped(parts) = cylinder(1.0, Vec3::ZERO, Vec3::Z, true).unwrap() else {
            panic!("capped");
        };
        assert_eq!(parts.iter().filter(|s| s.name() == "disc").count(), 2);
    }

    #[test]
    fn a_triangle_whose_normals_disagree_with_its_order_is_reversed() {
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y];
        let down = [-Vec3::Z; 3];
        let t = triangle(p, Some(down), None).unwrap();
        assert!(t.reversed);
        let Made::One(Shape::Patch(patch)) = t.made else {
            panic!("a patch");
        };
        assert_eq!(patch.vertices, vec![Vec3::ZERO, Vec3::Y, Vec3::X]);
        assert!(!triangle(p, Some([Vec3::Z; 3]), None).unwrap().reversed);
    }
}
