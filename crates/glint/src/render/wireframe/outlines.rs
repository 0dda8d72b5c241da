//! The lines a wireframe draws, in world space, from the scene tree: every
//! primitive under every aggregate, instance (through its transform) and
//! CSG operation (both operands, whatever the operation keeps).
//!
//! Flat primitives give their edges: polygons and patches their outline,
//! boxes their twelve edges, polyhedra the edges of their plane sets (each
//! pair of planes meets in a line, clipped by all the other half-spaces).
//! Curved ones give outlines: a sphere its silhouette circle as seen from
//! the eye, plus three great circles; cones and cylinders their end
//! circles and their silhouette generators; a disc its rim; a torus its
//! four circles round the axis and four round the tube. The rest
//! (heightfields, blobs, hyperboloids) give their bounding box; infinite
//! planes give nothing. Silhouettes are found in the primitive's own
//! space, from the eye brought there, which is exact through any affine
//! transform.

use glam::{DAffine3, DVec3};

use crate::math::{Color, Vec3};
use crate::scene::{Node, Scene, ShadingRules, SurfaceId};
use crate::shapes::{axis_frame, Cone, Plane, Shape};

/// Segments per circle.
const CIRCLE: usize = 32;

/// Instances nested deeper than this are not followed (a definition that
/// contains itself would otherwise never end; compiling refuses it).
const MAX_DEPTH: usize = 64;

/// Calls `out(a, b, colour)` for every segment of the scene's wireframe.
pub(super) fn each_segment(scene: &Scene, out: &mut dyn FnMut(Vec3, Vec3, Color)) {
    // Explicit stack: aggregates nest to any depth without recursion.
    let mut stack: Vec<(&Node, DAffine3, Option<SurfaceId>, usize)> = scene
        .world
        .iter()
        .rev()
        .map(|n| (n, DAffine3::IDENTITY, None, 0))
        .collect();
    while let Some((node, to_world, inherited, depth)) = stack.pop() {
        // The nearest surface from the primitive outwards (Rayshade 8.6).
        let surface = node.surface().or(inherited);
        match node {
            Node::Primitive(p) => {
                let eye = to_world.inverse().transform_point3(f64s(scene.camera.from));
                let mut emit = |a: DVec3, b: DVec3| {
                    out(
                        f32s(to_world.transform_point3(a)),
                        f32s(to_world.transform_point3(b)),
                        line_color(scene, surface),
                    )
                };
                shape_segments(&p.shape, eye, &mut emit);
            }
            // Both operands of a CSG operation, whatever it keeps.
            Node::Aggregate(_) | Node::Csg(_) => {
                let children: &[Node] = match node {
                    Node::Aggregate(a) => &a.children,
                    Node::Csg(c) => &c.operands,
                    _ => &[],
                };
                stack.extend(children.iter().rev().map(|c| (c, to_world, surface, depth)));
            }
            Node::Instance(i) => {
                let def = scene.objects.get(i.object.0 as usize);
                if let (Some(def), true) = (def, depth < MAX_DEPTH) {
                    stack.push((&def.root, to_world * i.transform.matrix, surface, depth + 1));
                }
            }
        }
    }
}

/// A primitive's diffuse colour; white where it has none, or black, which
/// would not show on the usual background.
fn line_color(scene: &Scene, surface: Option<SurfaceId>) -> Color {
    let c = surface.and_then(|id| match scene.rules {
        ShadingRules::Nff => scene.materials.get(id as usize).map(|m| m.color),
        ShadingRules::Rayshade => scene.surfaces.get(id as usize).map(|s| s.diffuse),
    });
    match c {
        Some(c) if c.max_element() > 0.0 => c,
        _ => Color::ONE,
    }
}

fn f64s(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

fn f32s(v: DVec3) -> Vec3 {
    v.as_vec3()
}

/// The segments of one shape in its own space, `eye` being there too.
fn shape_segments(shape: &Shape, eye: DVec3, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let mut polyline = |points: &[Vec3], closed: bool| {
        for w in points.windows(2) {
            emit(f64s(w[0]), f64s(w[1]));
        }
        if let (true, Some(first), Some(last)) =
            (closed && points.len() > 2, points.first(), points.last())
        {
            emit(f64s(*last), f64s(*first));
        }
    };
    match shape {
        Shape::Polygon(p) => polyline(&p.vertices, true),
        Shape::Patch(p) => polyline(&p.vertices, true),
        Shape::Sphere(s) => sphere(f64s(s.center), s.radius as f64, eye, emit),
        Shape::Cone(c) => cone(c, eye, emit),
        Shape::Disc(d) => circle(f64s(d.centre()), f64s(d.normal()), d.radius() as f64, emit),
        Shape::Torus(t) => torus(
            f64s(t.centre()),
            f64s(t.axis()),
            t.swept_radius() as f64,
            t.tube_radius() as f64,
            emit,
        ),
        Shape::Polyhedron(p) => polyhedron(p.planes(), emit),
        Shape::InfinitePlane(_) => {}
        other => {
            let b = other.bounds();
            if !b.is_empty() && !crate::shapes::is_unbounded(&b) {
                box_edges(f64s(b.min), f64s(b.max), emit);
            }
        }
    }
}

/// A circle of `radius` round `axis` through `centre`.
fn circle(centre: DVec3, axis: DVec3, radius: f64, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let Some(axis) = axis.try_normalize() else {
        return;
    };
    if !(radius > 0.0 && radius.is_finite()) {
        return;
    }
    let (u, v) = axis_frame(axis.as_vec3());
    let (u, v) = (f64s(u), f64s(v));
    let at = |i: usize| {
        let a = std::f64::consts::TAU * i as f64 / CIRCLE as f64;
        centre + (u * a.cos() + v * a.sin()) * radius
    };
    for i in 0..CIRCLE {
        emit(at(i), at(i + 1));
    }
}

/// The silhouette seen from `eye` (the circle where the lines of sight
/// graze the sphere) and the great circles round the three axes.
fn sphere(c: DVec3, r: f64, eye: DVec3, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let to_eye = eye - c;
    let d2 = to_eye.length_squared();
    if d2 > r * r {
        let k = r * r / d2;
        circle(c + to_eye * k, to_eye, r * (1.0 - k).sqrt(), emit);
    }
    for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
        circle(c, axis, r, emit);
    }
}

/// End circles, and the generators along which the lines of sight graze
/// the side: where the side's normal, constant along a generator, turns
/// from facing the eye to facing away.
fn cone(c: &Cone, eye: DVec3, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let (base, apex) = (f64s(c.base), f64s(c.apex));
    let (r0, r1) = (c.base_radius as f64, c.apex_radius as f64);
    let Some(w) = (apex - base).try_normalize() else {
        return;
    };
    circle(base, w, r0, emit);
    circle(apex, w, r1, emit);
    let slope = (r1 - r0) / (apex - base).length();
    let (u, v) = axis_frame(w.as_vec3());
    let (u, v) = (f64s(u), f64s(v));
    let radial = |a: f64| u * a.cos() + v * a.sin();
    let facing = |a: f64| (radial(a) - w * slope).dot(base + radial(a) * r0 - eye);
    let steps = 4 * CIRCLE;
    for i in 0..steps {
        let (mut lo, mut hi) = (
            std::f64::consts::TAU * i as f64 / steps as f64,
            std::f64::consts::TAU * (i + 1) as f64 / steps as f64,
        );
        let f_lo = facing(lo);
        if (f_lo < 0.0) == (facing(hi) < 0.0) {
            continue;
        }
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if (facing(mid) < 0.0) == (f_lo < 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let a = 0.5 * (lo + hi);
        emit(base + radial(a) * r0, apex + radial(a) * r1);
    }
}

/// Circles round the axis (outer, inner, top, bottom) and round the tube
/// at four places.
fn torus(c: DVec3, axis: DVec3, swept: f64, tube: f64, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let Some(w) = axis.try_normalize() else {
        return;
    };
    circle(c, w, swept + tube, emit);
    circle(c, w, swept - tube, emit);
    circle(c + w * tube, w, swept, emit);
    circle(c - w * tube, w, swept, emit);
    let (u, v) = axis_frame(w.as_vec3());
    for dir in [f64s(u), f64s(v), -f64s(u), -f64s(v)] {
        // The tube's circle lies in the plane of the axis and `dir`.
        circle(c + dir * swept, dir.cross(w), tube, emit);
    }
}

/// The twelve edges of a box.
fn box_edges(min: DVec3, max: DVec3, emit: &mut dyn FnMut(DVec3, DVec3)) {
    let corner = |i: usize| {
        DVec3::new(
            if i & 1 == 0 { min.x } else { max.x },
            if i & 2 == 0 { min.y } else { max.y },
            if i & 4 == 0 { min.z } else { max.z },
        )
    };
    for i in 0..8 {
        for bit in [1, 2, 4] {
            if i & bit == 0 {
                emit(corner(i), corner(i | bit));
            }
        }
    }
}

/// The edges of the convex solid `n·x ≤ offset` of every plane: the line
/// where two planes meet, clipped by all the other half-spaces, wherever
/// something of it is left.
fn polyhedron(planes: &[Plane], emit: &mut dyn FnMut(DVec3, DVec3)) {
    let planes: Vec<(DVec3, f64)> = planes
        .iter()
        .map(|p| (f64s(p.normal), p.offset as f64))
        .collect();
    let scale = planes.iter().map(|p| p.1.abs()).fold(1.0, f64::max);
    let eps = 1e-9 * scale;
    for (i, &(ni, oi)) in planes.iter().enumerate() {
        for (j, &(nj, oj)) in planes.iter().enumerate().skip(i + 1) {
            let d = ni.cross(nj);
            let dd = d.length_squared();
            if dd < 1e-12 {
                continue;
            }
            let p = (nj.cross(d) * oi + d.cross(ni) * oj) / dd;
            let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
            for (k, &(nk, ok)) in planes.iter().enumerate() {
                if k == i || k == j {
                    continue;
                }
                let (along, at) = (nk.dot(d), ok + eps - nk.dot(p));
                if along.abs() < 1e-15 {
                    if at < 0.0 {
                        t1 = f64::NEG_INFINITY;
                    }
                } else if along > 0.0 {
                    t1 = t1.min(at / along);
                } else {
                    t0 = t0.max(at / along);
                }
            }
            // The slack `eps` lets a line through a vertex of more than
            // three planes keep a sliver a few `eps` long: not an edge.
            if t0.is_finite() && t1.is_finite() && (t1 - t0) * dd.sqrt() > 1e3 * eps {
                emit(p + d * t0, p + d * t1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::Polyhedron;

    fn collect(shape: &Shape, eye: DVec3) -> Vec<(DVec3, DVec3)> {
        let mut out = Vec::new();
        shape_segments(shape, eye, &mut |a, b| out.push((a, b)));
        out
    }

    #[test]
    fn a_cones_outline_grazes_it_along_two_lines_of_sight() {
        // Off the origin, narrowing, seen from the side and above.
        let cone = Cone::new(
            Vec3::new(2.0, -1.0, 3.0),
            1.5,
            Vec3::new(2.5, 0.0, 6.0),
            0.5,
            false,
        );
        let eye = DVec3::new(12.0, 4.0, 8.0);
        let (base, apex) = (f64s(cone.base), f64s(cone.apex));
        let length = (apex - base).length();
        let w = (apex - base) / length;
        // The side's lines run from the base circle to the top one; the
        // circles' pieces stay at one height.
        let sides: Vec<(DVec3, DVec3)> = collect(&Shape::Cone(Box::new(cone)), eye)
            .into_iter()
            .filter(|(a, b)| ((b - a).dot(w) - length).abs() < 1e-6)
            .collect();
        assert_eq!(sides.len(), 2, "{sides:?}");
        for (a, b) in sides {
            // On the surface, where the line of sight meets it at a
            // right angle to its normal.
            for (p, radius) in [(a, 1.5), (b, 0.5)] {
                let q = p - base;
                assert!(((q - w * q.dot(w)).length() - radius).abs() < 1e-5, "{p}");
            }
            let mid = (a + b) * 0.5;
            let n = f64s(cone.normal(mid.as_vec3()));
            assert!(n.dot((mid - eye).normalize()).abs() < 1e-5, "{a} {b}");
        }
    }

    #[test]
    fn a_cube_of_planes_has_the_twelve_edges_of_a_box() {
        let cube = Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
        let edges = collect(&Shape::Polyhedron(Box::new(cube)), DVec3::splat(9.0));
        assert_eq!(edges.len(), 12);
        for (a, b) in edges {
            assert!(((a - b).length() - 2.0).abs() < 1e-5, "{a} {b}");
            // Every corner of an edge is a corner of the cube.
            for p in [a, b] {
                assert!(p.abs().cmpgt(DVec3::splat(0.99999)).all(), "{p}");
            }
        }
    }

    #[test]
    fn a_box_has_its_twelve_edges_each_as_long_as_the_box_along_it() {
        let (lo, hi) = (Vec3::new(-1.0, 0.5, 2.0), Vec3::new(3.0, 1.5, 2.25));
        let b = crate::shapes::AxisBox::new(lo, hi).unwrap();
        let edges = collect(&Shape::AxisBox(b), DVec3::splat(9.0));
        assert_eq!(edges.len(), 12);
        let size = f64s(hi - lo);
        let mut per_axis = [0; 3];
        for (a, b) in &edges {
            let d = (*b - *a).abs();
            let axis = (0..3).find(|&k| d[k] > 1e-9).unwrap();
            assert!((d[axis] - size[axis]).abs() < 1e-6, "{a} {b}");
            per_axis[axis] += 1;
            // Both ends are corners of the box.
            for p in [*a, *b] {
                for k in 0..3 {
                    let on =
                        (p[k] - lo[k] as f64).abs() < 1e-6 || (p[k] - hi[k] as f64).abs() < 1e-6;
                    assert!(on, "{p}");
                }
            }
        }
        assert_eq!(per_axis, [4, 4, 4]);
    }

    #[test]
    fn an_octahedron_of_planes_has_its_edges_between_its_six_corners() {
        // |x| + |y| + |z| <= 1: faces whose normals lie off every axis.
        let mut planes = Vec::new();
        for sx in [-1.0f32, 1.0] {
            for sy in [-1.0f32, 1.0] {
                for sz in [-1.0f32, 1.0] {
                    let n = Vec3::new(sx, sy, sz);
                    planes.push(Plane::new(n.normalize(), 1.0 / 3f32.sqrt()));
                }
            }
        }
        let mut edges = Vec::new();
        polyhedron(&planes, &mut |a, b| edges.push((a, b)));
        assert_eq!(edges.len(), 12, "{edges:?}");
        let corner = |p: DVec3| {
            let mut sorted = p.abs().to_array();
            sorted.sort_by(f64::total_cmp);
            sorted[0] < 1e-5 && sorted[1] < 1e-5 && (sorted[2] - 1.0).abs() < 1e-5
        };
        for (a, b) in edges {
            assert!(corner(a) && corner(b), "{a} {b}");
            assert!(((a - b).length() - 2f64.sqrt()).abs() < 1e-5, "{a} {b}");
        }
    }

    #[test]
    fn an_edge_cut_away_by_a_parallel_face_is_not_drawn() {
        // A cube with the edge at x = y = 1 bevelled off by x + y <= 1.5,
        // a face parallel to it: 15 edges, none where the old edge was.
        let mut planes: Vec<Plane> = [Vec3::X, Vec3::Y, Vec3::Z]
            .into_iter()
            .flat_map(|n| [Plane::new(n, 1.0), Plane::new(-n, 1.0)])
            .collect();
        planes.push(Plane::new(
            Vec3::new(1.0, 1.0, 0.0).normalize(),
            1.5 / 2f32.sqrt(),
        ));
        let bevelled = Polyhedron::new(&planes).unwrap();
        let edges = collect(&Shape::Polyhedron(Box::new(bevelled)), DVec3::splat(9.0));
        assert_eq!(edges.len(), 15, "{edges:?}");
        for (a, b) in edges {
            for p in [a, b] {
                assert!(p.x + p.y <= 1.5 + 1e-6, "{a} {b}");
            }
        }
    }

    #[test]
    fn where_four_faces_meet_no_edge_of_zero_length_is_drawn() {
        // A square pyramid: its apex is on four planes, and the two pairs
        // of opposite sides meet only there.
        let side = |x: f32, y: f32| Plane::new(Vec3::new(x, y, 1.0).normalize(), 0.5_f32.sqrt());
        let planes = [
            Plane::new(-Vec3::Z, 0.0),
            side(1.0, 0.0),
            side(-1.0, 0.0),
            side(0.0, 1.0),
            side(0.0, -1.0),
        ];
        let mut edges = Vec::new();
        polyhedron(&planes, &mut |a, b| edges.push((a, b)));
        assert_eq!(edges.len(), 8, "{edges:?}");
    }

    #[test]
    fn a_sphere_silhouette_is_tangent_to_the_lines_of_sight() {
        let eye = DVec3::new(0.0, 0.0, 5.0);
        let mut segments = Vec::new();
        sphere(DVec3::ZERO, 1.0, eye, &mut |a, b| segments.push((a, b)));
        assert_eq!(segments.len(), 4 * CIRCLE);
        // The first circle is the silhouette: each of its points sees the
        // eye along the tangent plane.
        for &(a, _) in &segments[..CIRCLE] {
            assert!(a.dot(eye - a).abs() < 1e-9, "{a}");
        }
    }

    #[test]
    fn a_cylinder_seen_from_the_side_has_two_silhouette_lines() {
        let cylinder = Cone::new(Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 3.0), 1.0, false);
        let eye = DVec3::new(10.0, 0.0, 1.5);
        let segments = collect(&Shape::Cone(Box::new(cylinder)), eye);
        let sides: Vec<_> = segments.iter().skip(2 * CIRCLE).collect();
        assert_eq!(sides.len(), 2);
        for (a, b) in sides {
            // Tangent from the eye: the radial direction is perpendicular
            // to the line of sight.
            let radial = DVec3::new(a.x, a.y, 0.0);
            assert!(radial.dot(eye - *a).abs() < 1e-6, "{a}");
            assert!((b.z - 3.0).abs() < 1e-6 && a.z.abs() < 1e-6);
        }
    }
}
