//! The slab hierarchy and the plain list give the same image and counters
//! for any number of threads and any tile size (render.rs checks the BVH,
//! shadow_cache.rs the grid with its caches): a scheme's traversal state
//! must not leak between the tiles a thread renders.

mod common;

use common::small_scenes::run;
use glint::accel::AccelKind;
use glint::render::RenderSettings;

#[test]
fn slabs_and_list_render_the_same_for_any_thread_count() {
    for name in ["balls-s2", "gears-s1"] {
        let scene = common::spd_scene(name);
        let base = RenderSettings {
            spd: true,
            width: 64,
            height: 64,
            ..RenderSettings::for_scene(&scene)
        };
        for accel in [AccelKind::Slabs, AccelKind::List] {
            let (one, c1) = run(
                &scene,
                &RenderSettings {
                    threads: 1,
                    ..base.clone()
                },
                accel,
            );
            let (three, c3) = run(
                &scene,
                &RenderSettings {
                    threads: 3,
                    tile_size: 7,
                    ..base.clone()
                },
                accel,
            );
            assert!(one == three, "{name}, {accel:?}: images differ");
            assert_eq!(c1, c3, "{name}, {accel:?}");
            assert!(c1.shadow > 0 && c1.reflect > 0, "{name}: {c1:?}");
        }
    }
}
