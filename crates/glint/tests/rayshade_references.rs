//! glint's renders of Rayshade 4.0's complete examples against Rayshade's
//! own pictures (tests/data/rayshade/reference, made by Rayshade at each
//! file's own settings): each example is rendered by the library at its
//! file's own settings and compared with `glint::compare`, the computation
//! behind `glint compare` and docs/rayshade.md. The two renderers sample
//! differently (Rayshade adaptively, jittered from its own random numbers;
//! its noise tables are machine-dependent, spec 13.3), so the pictures
//! cannot be equal; what must hold is that the same pixels show the
//! background (≥ 98 % agree, at full resolution) and that the pictures are
//! close once sampling noise is averaged out (PSNR ≥ 30 dB after a 4×4 box
//! downsample; two runs of Rayshade itself with different seeds are 33–66
//! dB apart). ashtray, balls, csg and glass show no background at all
//! (a floor or walls fill the frame), so there the mask agrees trivially
//! and the PSNR is what bites; blob, boxball, mtv and planet show 1–70 %.
//!
//! To look at glint's renders: GLINT_RAYSHADE_RENDERS=DIR writes them.

mod common;

use std::path::Path;

use common::rayshade::{data, example, stand_in, EXAMPLES};
use common::small_scenes::run;
use glint::accel::AccelKind;
use glint::compare::{compare, CompareOptions, Comparison};
use glint::formats::image::read_image;
use glint::formats::load::{load, LoadOptions};
use glint::RenderSettings;

const MIN_MASK_PERCENT: f64 = 98.0;
const MIN_PSNR_DB: f64 = 30.0;

/// Renders `name` at its own settings (adaptive, up to 3 × 3 samples, as
/// Rayshade rendered it) and compares it with Rayshade's.
fn against_reference(name: &str) -> Comparison {
    let scene = example(name);
    let settings = RenderSettings::for_scene(&scene);
    let (image, _) = run(&scene, &settings, AccelKind::Bvh);
    if let Ok(dir) = std::env::var("GLINT_RAYSHADE_RENDERS") {
        let _ = glint::formats::image::write_image(
            &image,
            &Path::new(&dir).join(format!("{name}.png")),
        );
    }
    let reference = read_image(&data().join(format!("reference/{name}.png"))).unwrap();
    let options = CompareOptions {
        downsample: 4,
        background: Some(scene.background),
    };
    compare(&image, &reference, &options).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn check(name: &str) {
    let c = against_reference(name);
    let mask = c.mask_agreement.unwrap();
    assert!(
        mask >= MIN_MASK_PERCENT && c.psnr_db >= MIN_PSNR_DB,
        "{name}: background masks agree on {mask:.2} % (at least {MIN_MASK_PERCENT}), \
         PSNR {:.1} dB after a 4×4 downsample (at least {MIN_PSNR_DB})",
        c.psnr_db
    );
}

#[test]
fn ashtray() {
    check("ashtray");
}

#[test]
fn balls() {
    check("balls");
}

#[test]
fn blob() {
    check("blob");
}

#[test]
fn boxball() {
    check("boxball");
}

#[test]
fn csg() {
    check("csg");
}

#[test]
fn glass() {
    check("glass");
}

#[test]
fn mtv() {
    check("mtv");
}

#[test]
fn planet() {
    check("planet");
}

/// Rayshade's own sampler (`RenderSettings::rayshade_sampling`: spec 6.1's
/// reference algorithm, its drand48 numbers in its order) on the examples
/// where glint's shading agrees with Rayshade's closely enough that no
/// adaptive decision comes out otherwise: the eye rays are exactly as many
/// as Rayshade reported making the reference (`Eye rays` in its report),
/// and the pictures alike (every channel within one level, Rayshade
/// flooring where glint rounds) on nearly every pixel, where glint's own
/// sampler leaves most edge pixels different. What still differs are
/// single rays that f32 geometry decides otherwise than Rayshade's f64.
/// (ashtray, csg and glass: one decision differs somewhere, and from there
/// on the random numbers fall elsewhere; docs/rayshade.md.)
fn check_rayshade_sampling(name: &str, rayshade_eye_rays: u64, min_alike: f64) {
    let scene = example(name);
    let settings = RenderSettings {
        rayshade_sampling: true,
        ..RenderSettings::for_scene(&scene)
    };
    let (image, counters) = run(&scene, &settings, AccelKind::Bvh);
    let reference = read_image(&data().join(format!("reference/{name}.png"))).unwrap();
    let c = compare(&image, &reference, &CompareOptions::default()).unwrap();
    assert_eq!(counters.eye, rayshade_eye_rays, "{name}: eye rays");
    assert!(
        c.alike >= min_alike,
        "{name}: {:.2} % of pixels alike (at least {min_alike})",
        c.alike
    );
}

#[test]
fn balls_sampled_as_rayshade_does() {
    check_rayshade_sampling("balls", 159_032, 99.9);
}

#[test]
fn blob_sampled_as_rayshade_does() {
    check_rayshade_sampling("blob", 154_872, 99.5);
}

#[test]
fn boxball_sampled_as_rayshade_does() {
    // 99.995 % measured (99.993 % before the CSG skip-ahead).
    check_rayshade_sampling("boxball", 82_240, 99.99);
}

#[test]
fn mtv_sampled_as_rayshade_does() {
    // 99.61 % measured; 98.64 % before the CSG walk skipped ahead as
    // Rayshade's does (coincident faces of its CSG resolved otherwise).
    check_rayshade_sampling("mtv", 82_196, 99.5);
}

#[test]
fn planet_sampled_as_rayshade_does() {
    check_rayshade_sampling("planet", 166_352, 99.99);
}

/// Scenes of our own that use every random choice Rayshade makes (lens,
/// shutter, extended and area lights, gloss; 6 × 6 samples; a Gaussian
/// filter without jitter; a window and crop), with Rayshade's pictures of
/// them (tests/data/rayshade/sampling/README.md): under Rayshade's own
/// sampler glint makes Rayshade's picture, every pixel alike, from as many
/// eye rays.
fn check_identical_to_rayshade(name: &str, rayshade_eye_rays: u64) {
    let path = data().join(format!("sampling/{name}.ray"));
    let scene = load(path.to_str().unwrap(), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .scene;
    let settings = RenderSettings {
        rayshade_sampling: true,
        ..RenderSettings::for_scene(&scene)
    };
    let (image, counters) = run(&scene, &settings, AccelKind::Bvh);
    let reference = read_image(&data().join(format!("sampling/{name}.png"))).unwrap();
    let c = compare(&image, &reference, &CompareOptions::default())
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(counters.eye, rayshade_eye_rays, "{name}: eye rays");
    assert!(
        c.alike == 100.0 && c.max_difference <= 1,
        "{name}: {:.2} % of pixels alike, a channel {} levels off",
        c.alike,
        c.max_difference
    );
}

#[test]
fn every_random_choice_as_rayshade_makes_it() {
    check_identical_to_rayshade("stochastic", 14_496);
}

#[test]
fn six_by_six_samples_with_their_quirky_numbers() {
    check_identical_to_rayshade("six", 51_366);
}

#[test]
fn unjittered_samples_through_a_gaussian() {
    check_identical_to_rayshade("gauss", 25_096);
}

#[test]
fn a_window_and_crop_of_the_screen() {
    check_identical_to_rayshade("window", 5_450);
}

/// Every complete example has a test above and a reference picture.
#[test]
fn every_example_has_its_reference() {
    for name in EXAMPLES {
        let path = data().join(format!("reference/{name}.png"));
        let reference = read_image(&path).unwrap_or_else(|e| panic!("{e}"));
        let scene = example(name);
        assert_eq!(
            (reference.width, reference.height),
            (scene.camera.width, scene.camera.height),
            "{name}"
        );
    }
}

/// The committed stand-in is the picture the references were made with
/// (README): R = x, G = 255 − y (y from the top), B = 255 on the even
/// squares of a 32-pixel checkerboard.
#[test]
fn the_stand_in_texture_is_the_one_described() {
    let image = read_image(&stand_in()).unwrap();
    assert_eq!((image.width, image.height), (256, 256));
    let rgb = image.to_rgb8();
    for y in 0..256usize {
        for x in 0..256usize {
            let blue = if (x / 32 + y / 32) % 2 == 0 { 255 } else { 0 };
            let at = (y * 256 + x) * 3;
            assert_eq!(
                rgb[at..at + 3],
                [x as u8, 255 - y as u8, blue],
                "pixel ({x}, {y})"
            );
        }
    }
}
