//! The SPD testing procedure on the reference scenes: the ray counts of all
//! seven original databases against the table of spd-procedure.md, and the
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

/// spd-procedure.md's reference figures: eye rays that hit, reflection,
/// refraction and shadow rays, at default size under the procedure.
fn reference(name: &str) -> [u64; 4] {
    match name {
        "balls" => [263_169, 175_095, 0, 954_368],
        "gears" => [245_086, 304_643, 207_564, 2_246_955],
        "mount" => [173_125, 354_769, 354_769, 412_922],
        "rings" => [263_169, 315_236, 0, 1_085_002],
        "teapot" => [161_120, 225_248, 0, 407_656],
        "tetra" => [49_788, 0, 0, 46_112],
        "tree" => [169_836, 0, 0, 1_097_419],
        _ => unreachable!("{name} is not in the table"),
    }
}

/// Renders `name` at default size under the SPD procedure and compares
/// its counts with the table, each within `allowance` (a fraction).
///
/// The reference counts a refraction ray at every transmitter hit below
/// the depth limit, total internal reflection included; glint spawns none
/// under total internal reflection (spd-procedure.md, rule 9) and counts
/// those apart, so the two are compared summed.
fn assert_counts_match_the_table(name: &str, allowance: f64) -> Counters {
    let scene = common::spd_scene(name);
    let c = spd_counts(&scene, name == "teapot");
    assert_eq!(c.eye, 513 * 513, "{name}: eye rays");
    let got = [c.eye_hit, c.reflect, c.refract + c.total_internal, c.shadow];
    let what = [
        "eye hits",
        "reflection rays",
        "refraction rays",
        "shadow rays",
    ];
    let table: Vec<String> = what
        .iter()
        .zip(got)
        .zip(reference(name))
        .map(|((what, got), want)| {
            let diff = (got as f64 - want as f64).abs() / want.max(1) as f64;
            format!("{what} {got} vs {want} ({:.3} %)", diff * 100.0)
        })
        .collect();
    let worst = got
        .iter()
        .zip(reference(name))
        .map(|(&got, want)| (got as f64 - want as f64).abs() / want.max(1) as f64)
        .fold(0.0, f64::max);
    assert!(worst <= allowance, "{name}: {}", table.join(", "));
    c
}

/// A careful implementation lands close to the consensus of independent
/// ones (spd-procedure.md): 0.5 % here, a quarter of the 2 % that the spec
/// calls a bug to explain. (glint lands within 0.1 % on all six.)
const ALLOWANCE: f64 = 0.005;

/// The table's teapot was tessellated more finely than today's default
/// (spd-procedure.md), so close agreement there is partly luck: 1 %.
/// (glint lands within 0.4 %: 0.05 % eye hits, 0.35 % reflection rays,
/// 0.37 % shadow rays.)
const TEAPOT_ALLOWANCE: f64 = 0.01;

#[test]
fn balls_counts_match_the_reference_table() {
    assert_counts_match_the_table("balls", ALLOWANCE);
}

#[test]
fn gears_counts_match_the_reference_table() {
    let c = assert_counts_match_the_table("gears", ALLOWANCE);
    assert!(c.total_internal > 0);
}

#[test]
fn mount_counts_match_the_reference_table() {
    assert_counts_match_the_table("mount", ALLOWANCE);
}

#[test]
fn rings_counts_match_the_reference_table() {
    assert_counts_match_the_table("rings", ALLOWANCE);
}

#[test]
fn teapot_counts_match_the_reference_table_within_the_tessellation_allowance() {
    assert_counts_match_the_table("teapot", TEAPOT_ALLOWANCE);
}

#[test]
fn tetra_counts_match_the_reference_table() {
    assert_counts_match_the_table("tetra", ALLOWANCE);
}

#[test]
fn tree_counts_match_the_reference_table() {
    assert_counts_match_the_table("tree", ALLOWANCE);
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
