//! The SPD testing procedure on the reference scenes: ray counts against the
//! table of spd-procedure.md (a difference above 2 % is a bug), and the
//! hierarchy against the plain list on many random rays.

mod common;

use glint::accel::AccelOptions;
use glint::accel::{Accel, AccelKind, Accelerator, Scratch};
use glint::render::{NoProgress, RenderSettings};
use glint::PreparedScene;
use glint::{Counters, PolygonMode, Scene};

fn spd_counts(scene: &Scene, two_sided: bool) -> Counters {
    let settings = RenderSettings {
        spd: true,
        two_sided,
        ..RenderSettings::for_scene(scene)
    };
    let p = PreparedScene::from_scene(
        scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    p.render(&settings, None, &NoProgress).unwrap().counters
}

fn assert_within_2_percent(what: &str, got: u64, reference: u64) {
    let diff = (got as f64 - reference as f64).abs() / reference.max(1) as f64;
    assert!(
        diff <= 0.02,
        "{what}: {got} vs reference {reference} ({:.2} %)",
        diff * 100.0
    );
}

#[test]
fn tetra_counts_match_the_reference_table() {
    let scene = common::spd_scene("tetra");
    let c = spd_counts(&scene, false);
    assert_eq!(c.eye, 513 * 513);
    assert_within_2_percent("eye hits", c.eye_hit, 49_788);
    assert_within_2_percent("shadow rays", c.shadow, 46_112);
    assert_eq!((c.reflect, c.refract), (0, 0));
}

#[test]
fn balls_counts_match_the_reference_table() {
    let scene = common::spd_scene("balls");
    let c = spd_counts(&scene, false);
    assert_eq!(c.eye, 513 * 513);
    assert_within_2_percent("eye hits", c.eye_hit, 263_169);
    assert_within_2_percent("reflection rays", c.reflect, 175_095);
    assert_within_2_percent("shadow rays", c.shadow, 954_368);
    assert_eq!(c.refract, 0);
}

#[test]
fn gears_counts_match_the_reference_table() {
    let scene = common::spd_scene("gears");
    let c = spd_counts(&scene, false);
    assert_within_2_percent("eye hits", c.eye_hit, 245_086);
    assert_within_2_percent("reflection rays", c.reflect, 304_643);
    assert_within_2_percent("shadow rays", c.shadow, 2_246_955);
    // The reference counts a refraction ray at every transmitter hit below
    // the depth limit, total internal reflection included; glint spawns
    // none under total internal reflection (spd-procedure.md, rule 9) and
    // counts those apart.
    assert_within_2_percent(
        "refraction rays + total internal reflections",
        c.refract + c.total_internal,
        207_564,
    );
    assert!(c.total_internal > 0);
}

#[test]
fn bvh_finds_the_same_nearest_hit_as_the_list_on_every_spd_scene() {
    for name in [
        "balls", "gears", "mount", "rings", "teapot", "tetra", "tree", "shells", "lattice",
        "jacks", "sombrero",
    ] {
        let scene = common::spd_scene(name);
        let p = PreparedScene::from_scene(
            &scene,
            AccelKind::Bvh,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        )
        .unwrap();
        let (geometry, boxes) = glint::Geometry::compile(&scene, PolygonMode::Triangulate);
        let list = Accel::build(AccelKind::List, boxes);
        let mut c = Scratch::new();
        let (mut hits, mut agree_t) = (0, 0);
        let rays = common::random_rays(&scene, 600);
        for (i, ray) in rays.iter().enumerate() {
            let want = list.nearest(&geometry, ray, f32::INFINITY, &mut c);
            let got = p
                .root()
                .accel
                .nearest(&p.root().geometry, ray, f32::INFINITY, &mut c);
            assert_eq!(want.is_some(), got.is_some(), "{name} ray {i}");
            if let (Some(w), Some(g)) = (want, got) {
                hits += 1;
                // Same distance; the primitive may differ only where two touch.
                assert!(
                    (w.t - g.t).abs() <= 1e-5 * w.t.max(1.0),
                    "{name} ray {i}: {} vs {}",
                    w.t,
                    g.t
                );
                agree_t += (w.prim == g.prim) as u32;
            }
            let t_max = want.map_or(10.0, |h| h.t * 0.99);
            assert_eq!(
                list.blocked(&geometry, ray, t_max, &mut c),
                p.root()
                    .accel
                    .blocked(&p.root().geometry, ray, t_max, &mut c),
                "{name} ray {i}"
            );
        }
        assert!(hits >= 30, "{name}: too few hits to mean anything ({hits})");
        assert!(
            agree_t * 100 >= hits * 95,
            "{name}: primitives differ too often"
        );
    }
}
