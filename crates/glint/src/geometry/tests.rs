//! Unit tests of the compiled geometry: primitive ids, polygon modes,
//! the three triangle tests, slots and surfaces.

use super::*;
use crate::accel::Scratch;
use crate::scene::Node;
use crate::shapes::{Patch, Polyhedron};

fn scene_with(shapes: Vec<Shape>) -> Scene {
    Scene {
        world: shapes
            .into_iter()
            .enumerate()
            .map(|(i, shape)| Node::primitive(shape, i as u32))
            .collect(),
        ..Scene::default()
    }
}

#[test]
fn prim_id_round_trips_kind_and_index() {
    for kind in [
        PrimKind::Sphere,
        PrimKind::Triangle,
        PrimKind::PatchTriangle,
        PrimKind::Cone,
        PrimKind::Polygon,
        PrimKind::MollerTriangle,
        PrimKind::MollerPatch,
        PrimKind::SnyderBarrTriangle,
        PrimKind::SnyderBarrPatch,
        PrimKind::Polyhedron,
    ] {
        for index in [0, 1, 12345, PrimId::MAX_INDEX] {
            let id = PrimId::new(kind, index);
            assert_eq!((id.kind(), id.index()), (kind, index as usize));
        }
    }
}

#[test]
fn polygons_become_triangles_or_one_crossing_polygon() {
    let square = Shape::Polygon(Polygon::new(vec![
        Vec3::ZERO,
        Vec3::X,
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::Y,
    ]));
    let scene = scene_with(vec![square]);
    let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
    assert_eq!((g.triangles.len(), boxes.len()), (2, 2));
    let (g, boxes) = Geometry::compile(&scene, PolygonMode::Crossing);
    assert_eq!((g.polygons.len(), boxes.len()), (1, 1));
}

#[test]
fn huge_polygons_use_the_crossing_test() {
    let n = MAX_EAR_CLIPPED + 1;
    let circle: Vec<Vec3> = (0..n)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / n as f32;
            Vec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    let scene = scene_with(vec![Shape::Polygon(Polygon::new(circle))]);
    let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
    assert_eq!(
        (g.polygons.len(), g.triangles.len(), boxes.len()),
        (1, 0, 1)
    );
}

#[test]
fn patch_hit_interpolates_the_shading_normal() {
    let n0 = Vec3::new(-1.0, 0.0, 1.0).normalize();
    let patch = Shape::Patch(Box::new(Patch::new(
        vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        vec![n0, Vec3::Z, Vec3::Z],
    )));
    let (g, boxes) = Geometry::compile(&scene_with(vec![patch]), PolygonMode::Triangulate);
    let ray = Ray::new(Vec3::new(0.0, 0.0, 1.0), -Vec3::Z);
    let mut scratch = Scratch::new();
    let hit = g
        .intersect(boxes[0].id, &ray, f32::INFINITY, &mut scratch)
        .unwrap();
    let s = g.surface(&SceneHit::flat(hit), &ray);
    assert_eq!(s.geometric_normal, Vec3::Z);
    assert!((s.shading_normal - n0).length() < 1e-5);
    assert_eq!(
        (
            scratch.counters.triangle_tests,
            scratch.counters.triangle_hits
        ),
        (1, 1)
    );
}

#[test]
fn slots_number_every_primitive_once_and_materials_follow() {
    let scene = scene_with(vec![
        Shape::Polygon(Polygon::new(vec![
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::Y,
        ])),
        Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)),
        Shape::Patch(Box::new(Patch::new(
            vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            vec![Vec3::Z; 3],
        ))),
        Shape::Sphere(Sphere::new(Vec3::X, 1.0, false)),
        Shape::Polyhedron(Box::new(
            crate::shapes::Polyhedron::new(
                &[Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z]
                    .map(|n| crate::shapes::Plane::new(n, 1.0)),
            )
            .unwrap(),
        )),
    ]);
    for test in TriangleTest::ALL {
        let (g, boxes) = Geometry::compile(&scene, test);
        let mut slots: Vec<usize> = boxes.iter().map(|b| g.slot(b.id)).collect();
        slots.sort_unstable();
        assert_eq!(slots, (0..g.len()).collect::<Vec<_>>(), "{test:?}");
        let materials: Vec<u32> = boxes.iter().map(|b| g.material(b.id)).collect();
        assert_eq!(materials, [0, 0, 1, 2, 3, 4], "{test:?}");
    }
}

#[test]
fn materials_follow_their_primitives() {
    let scene = scene_with(vec![
        Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0, false)),
        Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, 5.0), 1.0, false)),
    ]);
    let (g, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
    let ray = Ray::new(Vec3::ZERO, Vec3::Z);
    let hit = g
        .intersect(boxes[1].id, &ray, f32::INFINITY, &mut Scratch::new())
        .unwrap();
    assert_eq!(g.surface(&SceneHit::flat(hit), &ray).material, 1);
}

fn with_test(triangle_test: TriangleTest) -> CompileOptions {
    CompileOptions {
        triangle_test,
        ..CompileOptions::default()
    }
}

#[test]
fn each_triangle_test_has_its_own_kinds_and_the_same_boxes() {
    let scene = scene_with(vec![
        Shape::Polygon(Polygon::new(vec![
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::Y,
        ])),
        Shape::Patch(Box::new(Patch::new(
            vec![Vec3::Z, Vec3::new(1.0, 0.0, 1.0), Vec3::new(0.0, 1.0, 1.0)],
            vec![Vec3::Z; 3],
        ))),
    ]);
    let kinds = |test| {
        let (g, boxes) = Geometry::compile(&scene, with_test(test));
        assert_eq!((g.len(), g.options().triangle_test), (3, test));
        let bounds: Vec<_> = boxes.iter().map(|b| b.bounds).collect();
        (
            boxes.iter().map(|b| b.id.kind()).collect::<Vec<_>>(),
            bounds,
        )
    };
    let (badouel, bounds) = kinds(TriangleTest::Badouel);
    assert_eq!(
        badouel,
        [
            PrimKind::Triangle,
            PrimKind::Triangle,
            PrimKind::PatchTriangle
        ]
    );
    let (moller, moller_bounds) = kinds(TriangleTest::Moller);
    assert_eq!(
        moller,
        [
            PrimKind::MollerTriangle,
            PrimKind::MollerTriangle,
            PrimKind::MollerPatch
        ]
    );
    let (snyder_barr, snyder_barr_bounds) = kinds(TriangleTest::SnyderBarr);
    assert_eq!(
        snyder_barr,
        [
            PrimKind::SnyderBarrTriangle,
            PrimKind::SnyderBarrTriangle,
            PrimKind::SnyderBarrPatch
        ]
    );
    assert_eq!((&moller_bounds, &snyder_barr_bounds), (&bounds, &bounds));
    // A bare polygon mode still compiles, with Badouel's test.
    let (g, _) = Geometry::compile(&scene, PolygonMode::Crossing);
    assert_eq!(g.options().triangle_test, TriangleTest::Badouel);
}

#[test]
fn every_test_hits_and_shades_a_patch_the_same() {
    let n0 = Vec3::new(-1.0, 0.0, 1.0).normalize();
    let patch = Shape::Patch(Box::new(Patch::new(
        vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        vec![n0, Vec3::Z, Vec3::Z],
    )));
    let flat = Shape::Polygon(Polygon::new(vec![
        Vec3::new(0.0, 0.0, -1.0),
        Vec3::new(0.0, 1.0, -1.0),
        Vec3::new(1.0, 0.0, -1.0),
    ]));
    let scene = scene_with(vec![patch, flat]);
    let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
    for test in TriangleTest::ALL {
        let (g, boxes) = Geometry::compile(&scene, with_test(test));
        let mut scratch = Scratch::new();
        let hit = g
            .intersect(boxes[0].id, &ray, f32::INFINITY, &mut scratch)
            .unwrap();
        assert!((hit.t - 1.0).abs() < 1e-6, "{test}");
        assert!((hit.beta - 0.25).abs() < 1e-6 && (hit.gamma - 0.25).abs() < 1e-6);
        let s = g.surface(&SceneHit::flat(hit), &ray);
        assert_eq!((s.geometric_normal, s.material), (Vec3::Z, 0), "{test}");
        let want = (n0 * 0.5 + Vec3::Z * 0.5).normalize();
        assert!((s.shading_normal - want).length() < 1e-5, "{test}");
        // The flat triangle below faces down, as wound.
        let hit = g
            .intersect(boxes[1].id, &ray, f32::INFINITY, &mut scratch)
            .unwrap();
        let s = g.surface(&SceneHit::flat(hit), &ray);
        assert_eq!((s.geometric_normal, s.material), (-Vec3::Z, 1), "{test}");
        assert_eq!(
            (
                scratch.counters.triangle_tests,
                scratch.counters.triangle_hits
            ),
            (2, 2),
            "{test}"
        );
    }
}

#[test]
fn triangle_tests_parse_by_name() {
    for test in TriangleTest::ALL {
        assert_eq!(test.name().parse::<TriangleTest>().unwrap(), test);
    }
    assert!("moeller".parse::<TriangleTest>().is_err());
    assert_eq!(TriangleTest::default(), TriangleTest::Badouel);
}

#[test]
fn polyhedra_compile_to_plane_ranges_with_counted_tests_and_face_normals() {
    let cube = Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let scene = scene_with(vec![
        Shape::Polyhedron(Box::new(cube.clone())),
        Shape::Sphere(Sphere::new(Vec3::new(5.0, 0.0, 0.0), 1.0, false)),
        Shape::Polyhedron(Box::new(cube.clone())),
    ]);
    let (g, boxes) = Geometry::compile(&scene, CompileOptions::default());
    assert_eq!(g.len(), 3);
    assert_eq!(g.polyhedron_planes.len(), 12);
    assert_eq!(boxes[2].id, PrimId::new(PrimKind::Polyhedron, 1));
    assert_eq!(boxes[0].bounds, cube.bounds());
    let mut scratch = Scratch::new();
    let from_above = Ray::new(Vec3::new(0.5, 0.5, 4.0), -Vec3::Z);
    let hit = g
        .intersect(boxes[2].id, &from_above, f32::INFINITY, &mut scratch)
        .unwrap();
    assert_eq!(hit.t, 3.0);
    let s = g.surface(&SceneHit::flat(hit), &from_above);
    assert_eq!((s.geometric_normal, s.shading_normal), (Vec3::Z, Vec3::Z));
    assert_eq!(s.material, 2);
    // From inside: the far face, its normal pointing out.
    let inside = Ray::new(Vec3::ZERO, -Vec3::Y);
    let hit = g
        .intersect(boxes[0].id, &inside, f32::INFINITY, &mut scratch)
        .unwrap();
    assert_eq!(
        g.surface(&SceneHit::flat(hit), &inside).geometric_normal,
        -Vec3::Y
    );
    let past = Ray::new(Vec3::new(3.0, 3.0, 3.0), Vec3::X);
    assert!(g
        .intersect(boxes[0].id, &past, f32::INFINITY, &mut scratch)
        .is_none());
    assert_eq!(
        (
            scratch.counters.polyhedron_tests,
            scratch.counters.polyhedron_hits
        ),
        (3, 2)
    );
    assert_eq!(scene.primitive_counts().polyhedron, 2);
}

#[test]
fn a_tree_node_stays_as_small_as_the_flat_object_it_replaced() {
    // The world of a 5-million-sphere SPD scene is a list of these while
    // it is compiled: primitives bigger than a disc are boxed inside
    // `Shape` (each node written, scanned and read again costs its size
    // 5.4 million times over).
    let node = std::mem::size_of::<crate::scene::Node>();
    let shape = std::mem::size_of::<Shape>();
    use std::mem::size_of;
    let each = [
        ("box", size_of::<crate::shapes::AxisBox>()),
        ("plane", size_of::<crate::shapes::InfinitePlane>()),
        ("disc", size_of::<crate::shapes::Disc>()),
        ("hyperboloid", size_of::<crate::shapes::Hyperboloid>()),
        ("cone", size_of::<Cone>()),
        ("polyhedron", size_of::<crate::shapes::Polyhedron>()),
        ("patch", size_of::<Patch>()),
    ];
    assert!(
        shape <= 32 && node <= 40,
        "Shape {shape} bytes, Node {node}: {each:?}"
    );
}

#[test]
fn simple_primitives_are_counted_by_kind_and_keep_their_surfaces() {
    let cube = crate::shapes::AxisBox::new(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let scene = scene_with(vec![
        Shape::Sphere(Sphere::new(Vec3::new(5.0, 0.0, 0.0), 1.0, false)),
        Shape::AxisBox(cube),
    ]);
    let (g, boxes) = Geometry::compile(&scene, CompileOptions::default());
    assert_eq!(boxes[1].id.kind(), PrimKind::Simple);
    assert_eq!(boxes[1].id.simple_kind(), Some(SimpleKind::AxisBox));
    assert_eq!(g.material(boxes[1].id), 1);
    let mut scratch = Scratch::new();
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let hit = g
        .intersect(boxes[1].id, &ray, f32::INFINITY, &mut scratch)
        .unwrap();
    assert_eq!(hit.t, 4.0);
    let k = SimpleKind::AxisBox as usize;
    assert_eq!(
        (
            scratch.counters.simple_tests[k],
            scratch.counters.simple_hits[k]
        ),
        (1, 1)
    );
    let s = g.surface(&SceneHit::flat(hit), &ray);
    assert_eq!((s.geometric_normal, s.surface), (Vec3::Z, Some(1)));
    let mut slots: Vec<usize> = boxes.iter().map(|b| g.slot(b.id)).collect();
    slots.sort_unstable();
    assert_eq!(slots, vec![0, 1]);
}
