//! The uniform grid against the plain list on the reference SPD scenes:
//! the same nearest hits and shadow answers on many random rays, at the
//! heuristic's resolution and at forced odd ones, and the same render for
//! any number of threads (mailboxes are per thread).

mod common;

use glint::accel::{Accel, AccelKind, AccelOptions, Accelerator, Scratch};
use glint::render::{NoProgress, RenderSettings};
use glint::PreparedScene;
use glint::{PolygonMode, Scene};

/// Asserts the grid built with `options` answers like the list on random
/// rays; returns how many rays hit.
fn assert_grid_agrees_with_list(name: &str, scene: &Scene, options: &AccelOptions) {
    let grid = PreparedScene::from_scene(scene, AccelKind::Grid, PolygonMode::Triangulate, options)
        .unwrap();
    let (geometry, boxes) = glint::Geometry::compile(scene, PolygonMode::Triangulate);
    let list = Accel::build(AccelKind::List, boxes);
    let mut s = Scratch::new();
    let (mut hits, mut same_prim) = (0, 0);
    for (i, ray) in common::random_rays(scene, 600).iter().enumerate() {
        let want = list.nearest(&geometry, ray, f32::INFINITY, &mut s);
        let got = grid
            .root()
            .accel
            .nearest(&grid.root().geometry, ray, f32::INFINITY, &mut s);
        assert_eq!(want.is_some(), got.is_some(), "{name} ray {i}");
        if let (Some(w), Some(g)) = (want, got) {
            hits += 1;
            // The same distance exactly: both run the same primitive test
            // on the same ray; the primitive may differ only at a tie.
            assert_eq!(w.t, g.t, "{name} ray {i}");
            same_prim += (w.prim == g.prim) as u32;
        }
        for t_max in [want.map_or(10.0, |h| h.t * 0.99), f32::INFINITY] {
            assert_eq!(
                list.blocked(&geometry, ray, t_max, &mut s),
                grid.root()
                    .accel
                    .blocked(&grid.root().geometry, ray, t_max, &mut s),
                "{name} ray {i} t_max {t_max}"
            );
        }
    }
    assert!(hits >= 30, "{name}: too few hits to mean anything ({hits})");
    assert!(
        same_prim * 100 >= hits * 98,
        "{name}: primitives differ too often ({same_prim} of {hits})"
    );
}

#[test]
fn grid_finds_the_same_nearest_hit_as_the_list_on_every_spd_scene() {
    let names = common::spd_names();
    for name in &names {
        let scene = common::spd_scene(name);
        assert_grid_agrees_with_list(name, &scene, &AccelOptions::default());
    }
    assert!(names.len() >= 11, "expected the SPD scenes: {names:?}");
}

#[test]
fn forced_resolutions_and_densities_change_speed_not_answers() {
    for name in ["balls", "gears", "tetra"] {
        let scene = common::spd_scene(name);
        for options in [
            AccelOptions {
                grid_resolution: Some([1, 1, 1]),
                ..AccelOptions::default()
            },
            AccelOptions {
                grid_resolution: Some([7, 3, 29]),
                ..AccelOptions::default()
            },
            AccelOptions {
                grid_density: Some(0.3),
                ..AccelOptions::default()
            },
        ] {
            assert_grid_agrees_with_list(&format!("{name} {options:?}"), &scene, &options);
        }
    }
}

#[test]
fn the_grid_renders_the_same_on_one_thread_and_on_four() {
    let scene = common::spd_scene("balls");
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Grid,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let run = |threads| {
        let settings = RenderSettings {
            width: 96,
            height: 96,
            threads,
            ..RenderSettings::for_scene(&scene)
        };
        p.render(&settings, None, &NoProgress).unwrap()
    };
    let (one, four) = (run(1), run(4));
    assert_eq!(one.image, four.image);
    // Every count, mailbox skips included: each tile is traced by one
    // thread with that thread's own mailbox, whatever the thread count.
    assert_eq!(one.counters, four.counters);
    assert!(one.counters.mailbox_skips > 0 && one.counters.cells_visited > 0);
}
