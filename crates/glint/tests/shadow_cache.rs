//! Shadow caches on every reference SPD scene: every mode, on the grid,
//! gives exactly the image of the grid without a cache, and finds what the
//! hierarchy finds without a cache (the same SPD ray counts and the same
//! image within one level); at full size on balls, exactly the uncached
//! image too; and the caches do succeed where the source text says they
//! should.

mod common;

use common::small_scenes::{ray_counts, run};

use glint::accel::{AccelKind, AccelOptions};
use glint::render::{quantize, NoProgress, RenderSettings, ShadowCacheMode};
use glint::PreparedScene;
use glint::{Counters, Image, PolygonMode, Scene};

/// The SPD procedure at a reduced size, to keep the test quick.
fn spd_settings(name: &str, scene: &Scene, shadow_cache: ShadowCacheMode) -> RenderSettings {
    RenderSettings {
        spd: true,
        width: 128,
        height: 128,
        two_sided: name.starts_with("teapot"),
        shadow_cache,
        ..RenderSettings::for_scene(scene)
    }
}

/// The largest difference of one 8-bit channel between two images.
fn max_level_difference(a: &Image, b: &Image) -> i32 {
    assert_eq!((a.width, a.height), (b.width, b.height));
    a.pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| {
            (0..3).map(move |i| (quantize(p[i]) as i32 - quantize(q[i]) as i32).abs())
        })
        .max()
        .unwrap_or(0)
}

#[test]
fn every_cache_mode_on_the_grid_finds_what_the_bvh_finds_on_every_spd_scene() {
    let names = common::spd_names();
    for name in &names {
        let scene = common::spd_scene(name);
        let (want_image, want) = run(
            &scene,
            &spd_settings(name, &scene, ShadowCacheMode::Off),
            AccelKind::Bvh,
        );
        let (grid_image, _) = run(
            &scene,
            &spd_settings(name, &scene, ShadowCacheMode::Off),
            AccelKind::Grid,
        );
        for mode in ShadowCacheMode::ALL {
            let (image, got) = run(&scene, &spd_settings(name, &scene, mode), AccelKind::Grid);
            assert_eq!(ray_counts(&got), ray_counts(&want), "{name}, grid, {mode}");
            // A cache only changes which blocker is found first, never
            // whether one is: the image of the grid without a cache, exactly.
            assert!(
                image == grid_image,
                "{name}, grid, {mode}: not the uncached image"
            );
            // Grid and hierarchy may pick different primitives where two touch.
            let diff = max_level_difference(&image, &want_image);
            assert!(diff <= 1, "{name}, grid, {mode}: {diff} levels apart");
        }
        // The object cache works on the hierarchy too.
        let (image, got) = run(
            &scene,
            &spd_settings(name, &scene, ShadowCacheMode::Object),
            AccelKind::Bvh,
        );
        assert_eq!(ray_counts(&got), ray_counts(&want), "{name}, bvh, object");
        assert_eq!(image, want_image, "{name}, bvh, object");
    }
}

#[test]
fn every_cache_mode_gives_exactly_the_uncached_image_of_balls_at_full_size() {
    let scene = common::spd_scene("balls");
    let full = |mode| RenderSettings {
        width: 512,
        height: 512,
        ..spd_settings("balls", &scene, mode)
    };
    let (want_image, want) = run(&scene, &full(ShadowCacheMode::Off), AccelKind::Grid);
    assert_eq!(want.eye, 513 * 513);
    for mode in [ShadowCacheMode::Object, ShadowCacheMode::Voxel] {
        let (image, got) = run(&scene, &full(mode), AccelKind::Grid);
        assert_eq!(ray_counts(&got), ray_counts(&want), "{mode}");
        assert!(image == want_image, "{mode}: not the uncached image");
        assert!(got.object_hits > 0, "{mode}: the cache was never used");
    }
}

#[test]
fn caches_succeed_on_balls_and_save_tests() {
    let scene = common::spd_scene("balls");
    let count = |mode| {
        run(
            &scene,
            &spd_settings("balls", &scene, mode),
            AccelKind::Grid,
        )
        .1
    };
    let (off, object, voxel) = (
        count(ShadowCacheMode::Off),
        count(ShadowCacheMode::Object),
        count(ShadowCacheMode::Voxel),
    );
    assert_eq!(
        (off.object_tests, off.voxel_tests, object.voxel_tests),
        (0, 0, 0)
    );
    // The light's last blocker blocks again often (the source text reports
    // 50 to 90 %), and accounts for a good share of all blocked rays.
    assert!(
        object.object_hits * 10 >= object.object_tests * 3,
        "{object:?}"
    );
    assert!(
        object.object_hits * 4 >= object.shadow_blocked,
        "{object:?}"
    );
    assert!(voxel.voxel_hits > 0 && voxel.voxel_tests >= voxel.voxel_hits);
    // A voxel test only follows a failed object test.
    assert!(voxel.voxel_tests <= voxel.object_tests - voxel.object_hits);
    let tests = |c: &Counters| c.sphere_tests + c.triangle_tests;
    assert!(tests(&object) < tests(&off), "the last object saves tests");
}

#[test]
fn cache_counts_do_not_depend_on_the_thread_count() {
    let scene = common::spd_scene("tree");
    let settings = |threads| RenderSettings {
        threads,
        ..spd_settings("tree", &scene, ShadowCacheMode::Voxel)
    };
    let (a_image, a) = run(&scene, &settings(1), AccelKind::Grid);
    let (b_image, b) = run(&scene, &settings(3), AccelKind::Grid);
    assert_eq!(a_image, b_image);
    assert_eq!(a, b);
    assert!(a.object_hits > 0);
}

#[test]
fn the_voxel_cache_is_refused_without_a_grid() {
    let scene = common::spd_scene("tetra");
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let settings = spd_settings("tetra", &scene, ShadowCacheMode::Voxel);
    let err = p
        .render(&settings, None, &NoProgress)
        .err()
        .expect("refused");
    assert!(err.to_string().contains("grid"), "{err}");
}

#[test]
fn every_scanline_starts_with_empty_caches() {
    let scene = common::spd_scene("balls");
    let columns = |width| {
        let settings = RenderSettings {
            width,
            height: 64,
            shadow_cache: ShadowCacheMode::Voxel,
            ..RenderSettings::for_scene(&scene)
        };
        run(&scene, &settings, AccelKind::Grid).1
    };
    // One pixel per row: no shadow ray ever finds an entry of its own row.
    let one = columns(1);
    assert!(one.shadow_blocked > 0);
    assert_eq!(one.object_tests, 0);
    // Two pixels per row: the second can use the first's blocker.
    assert!(columns(2).object_tests > 0);
}
