//! The NFF objects: spheres `s`, cones `c`, polygons `p`, patches `pp`, and
//! glint's extension `ph`, a convex polyhedron given as planes
//! (docs/nff-extensions.md). A patch whose first three vertices are
//! collinear is accepted, because the reference SPD teapot
//! (`teapot-s1.nff`) has four such zero-area slivers at the spout tip;
//! polygons must not have one. Counts in the file are never trusted for
//! allocation.

use super::numbers::{What, XYZ};
use super::{quote, show, Reader, Result};
use crate::formats::nff_tokens::Token;
use crate::math::Vec3;
use crate::scene::SceneSink;
use crate::shapes::{Cone, Patch, Plane, Polygon, Polyhedron, PolyhedronError, Shape, Sphere};

/// `n` at unit length, or `None` when it has no direction. Vectors already
/// unit-length to within rounding are kept bit for bit: normalising an `f32`
/// unit vector again changes about a third of them in the last bit, which
/// would stop a scene written by `nff_write` from reading back identical.
/// Scaling by the largest component first keeps tiny and huge vectors from
/// underflowing or overflowing.
pub(crate) fn unit_normal(n: Vec3) -> Option<Vec3> {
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

impl<'a> Reader<'a> {
    pub(super) fn push_object(&mut self, shape: Shape) {
        // Objects before the first `f` get the default material, which
        // the builder puts first in the table.
        self.builder.object(shape);
    }

    /// `s x y z r`; a negative radius makes it inside-only.
    pub(super) fn sphere(&mut self) -> Result<Shape> {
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
    pub(super) fn cone(&mut self) -> Result<Shape> {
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
        Ok(Shape::Cone(Box::new(Cone::new(
            base,
            base_radius.abs(),
            apex,
            apex_radius.abs(),
            inside_only,
        ))))
    }

    /// `p n` and `n` vertices; the first corner must fix a plane.
    pub(super) fn polygon(&mut self, keyword: &Token<'a>) -> Result<Shape> {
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
    pub(super) fn patch(&mut self) -> Result<Shape> {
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
        Ok(Shape::Patch(Box::new(Patch {
            vertices,
            normals,
            uvs: None,
        })))
    }

    /// `ph n` and `n` planes `nx ny nz d` (glint's extension): the solid
    /// where every `n·x ≤ d`.
    pub(super) fn polyhedron(&mut self, keyword: &Token<'a>) -> Result<Shape> {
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
            Ok(p) => Ok(Shape::Polyhedron(Box::new(p))),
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
}

#[cfg(test)]
mod tests {
    use crate::formats::nff::tests::{assert_fails, fail, only_shape, scene, CUBE, VIEW};
    use crate::math::Vec3;
    use crate::shapes::{Plane, Shape};

    // --- good input -------------------------------------------------------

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

    // --- bad input: one test per rule -------------------------------------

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
}
