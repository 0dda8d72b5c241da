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
