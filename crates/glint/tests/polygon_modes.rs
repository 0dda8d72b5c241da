//! The two polygon tests on gears, the scene of 144-vertex concave gear
//! faces: the 2D crossing test against the whole outline sees what the
//! triangulation (ear clipping) sees — the same SPD ray counts and the same
//! picture.

mod common;

use common::small_scenes::ray_counts;

use glint::accel::{AccelKind, AccelOptions};
use glint::render::{quantize, NoProgress, RenderSettings};
use glint::{Counters, Image, PolygonMode, PreparedScene};

fn render(mode: PolygonMode) -> (Image, Counters) {
    let scene = common::spd_scene("gears");
    let settings = RenderSettings {
        spd: true,
        width: 128,
        height: 128,
        ..RenderSettings::for_scene(&scene)
    };
    let p =
        PreparedScene::from_scene(&scene, AccelKind::Bvh, mode, &AccelOptions::default()).unwrap();
    let out = p.render(&settings, None, &NoProgress).unwrap();
    (out.image, out.counters)
}

#[test]
fn crossing_test_and_triangulation_see_the_same_gears() {
    let (tri_image, tri) = render(PolygonMode::Triangulate);
    let (cross_image, cross) = render(PolygonMode::Crossing);
    assert_eq!(ray_counts(&cross), ray_counts(&tri));
    // The modes test different primitives: polygons against triangles.
    assert!(cross.polygon_tests > 0 && cross.triangle_tests < tri.triangle_tests);
    let levels = |i: &Image| -> Vec<u8> {
        i.pixels
            .iter()
            .flat_map(|p| p.to_array().map(quantize))
            .collect()
    };
    let differing = levels(&cross_image)
        .iter()
        .zip(levels(&tri_image))
        .filter(|(a, b)| **a != *b)
        .count();
    assert_eq!(differing, 0, "bytes that differ");
}

/// A quadrilateral whose fourth corner is three units off the plane of
/// the first three (render_tiny's finding): each of its triangles must be
/// hit where it is, so that every scheme, bounding them by their corners,
/// sees the same picture as the list.
#[test]
fn a_polygon_that_is_not_flat_is_seen_alike_by_every_scheme() {
    let text = "b 0.1 0.3 0.7\nv\nfrom -1 -2.61313 0.5\nat -1 -1.61313 0.5\nup 0 0 1\n\
        angle 45\nhither 1\nresolution 24 24\nl 3 -2.61313 3\nf 1 1 1 1 0 100000 0 0\n\
        p 4\n2.27965 5.22625 3.77965\n-4.27965 5.22625 3.77965\n\
        -4.27965 5.22625 -2.77965\n2.27965 8.22625 -2.77965\n";
    let scene = glint::formats::nff::parse(text, "quad.nff", &Default::default())
        .unwrap()
        .scene;
    let settings = RenderSettings {
        max_depth: 1,
        threads: 1,
        ..RenderSettings::for_scene(&scene)
    };
    let picture = |accel| {
        let p = PreparedScene::from_scene(
            &scene,
            accel,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        )
        .unwrap();
        let out = p.render(&settings, None, &NoProgress).unwrap();
        let bytes: Vec<[u8; 3]> = out
            .image
            .pixels
            .iter()
            .map(|c| [c.x, c.y, c.z].map(quantize))
            .collect();
        (out.counters.eye_hit, bytes)
    };
    let list = picture(AccelKind::List);
    assert!(list.0 > 100, "the quad fills much of the view: {}", list.0);
    for accel in [AccelKind::Bvh, AccelKind::Slabs, AccelKind::Grid] {
        assert!(picture(accel) == list, "{accel:?} differs from the list");
    }
}
