//! The Kay–Kajiya slab hierarchy against the plain list on every reference
//! SPD scene (nearest hit and shadow answers on many random rays), and the
//! SPD procedure's ray counts against the BVH's.

mod common;

use common::small_scenes::ray_counts;

use glint::accel::AccelOptions;
use glint::accel::{Accel, AccelKind, Accelerator, Scratch};
use glint::render::{NoProgress, RenderSettings};
use glint::PreparedScene;
use glint::{Counters, Geometry, PolygonMode};

#[test]
fn slabs_find_the_same_nearest_hit_and_blocker_as_the_list_on_every_spd_scene() {
    let names = common::spd_names();
    for name in &names {
        let scene = common::spd_scene(name);
        let p = PreparedScene::from_scene(
            &scene,
            AccelKind::Slabs,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        )
        .unwrap();
        assert_eq!(p.root().accel.kind(), AccelKind::Slabs);
        let (geometry, boxes) = Geometry::compile(&scene, PolygonMode::Triangulate);
        let list = Accel::build(AccelKind::List, boxes);
        let mut s = Scratch::new();
        let mut hits = 0;
        for (i, ray) in common::random_rays(&scene, 600).iter().enumerate() {
            let want = list.nearest(&geometry, ray, f32::INFINITY, &mut s);
            let got = p
                .root()
                .accel
                .nearest(&p.root().geometry, ray, f32::INFINITY, &mut s);
            assert_eq!(want.is_some(), got.is_some(), "{name} ray {i}");
            if let (Some(w), Some(g)) = (want, got) {
                hits += 1;
                assert!(
                    (w.t - g.t).abs() <= 1e-6 * w.t.max(1.0),
                    "{name} ray {i}: {} vs {}",
                    w.t,
                    g.t
                );
            }
            // Short of the nearest hit, just past it, and a fixed distance.
            let t_maxes = match want {
                Some(h) => [h.t * 0.99, h.t * 1.01, 10.0],
                None => [1.0, 10.0, f32::INFINITY],
            };
            for t_max in t_maxes {
                assert_eq!(
                    list.blocked(&geometry, ray, t_max, &mut s),
                    p.root()
                        .accel
                        .blocked(&p.root().geometry, ray, t_max, &mut s),
                    "{name} ray {i}, t_max {t_max}"
                );
            }
        }
        assert!(hits >= 30, "{name}: too few hits to mean anything ({hits})");
    }
    assert!(names.len() >= 11, "expected the SPD scenes: {names:?}");
}

fn spd_counts(name: &str, accel: AccelKind) -> Counters {
    let scene = common::spd_scene(name);
    let settings = RenderSettings {
        spd: true,
        ..RenderSettings::for_scene(&scene)
    };
    let p = PreparedScene::from_scene(
        &scene,
        accel,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let out = p.render(&settings, None, &NoProgress).unwrap();
    out.counters
}

#[test]
fn spd_ray_counts_of_tetra_and_balls_are_those_of_the_bvh() {
    for name in ["tetra", "balls"] {
        let (slabs, bvh) = (
            spd_counts(name, AccelKind::Slabs),
            spd_counts(name, AccelKind::Bvh),
        );
        assert_eq!(ray_counts(&slabs), ray_counts(&bvh), "{name}");
        assert!(slabs.shadow > 40_000, "{name}: {slabs:?}");
        // The slab scheme counts volume tests, not box tests.
        assert!(slabs.volume_tests > 0 && slabs.bbox_tests == 0);
        assert!(bvh.volume_tests == 0 && bvh.bbox_tests > 0);
    }
}
