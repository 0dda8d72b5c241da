//! A regression test, not a check of correctness: the example scene rendered
//! at 160 × 120 is compared with a picture glint itself made earlier, so it
//! says only that the picture has not changed, not that it was ever right
//! (shading.rs and render.rs check values worked out from the spec). It
//! allows for the last-bit differences a different compiler or CPU may
//! produce: ±1 level anywhere, and up to 57 bytes (one in a thousand) off
//! by up to 8.
//!
//! `GLINT_BLESS=1` rewrites the stored picture after a deliberate change to
//! the renderer (look at it before committing) and then fails on purpose:
//! a run that wrote the picture it compares against proves nothing, so it
//! must never count as a pass.

use glint::accel::AccelKind;
use glint::accel::AccelOptions;
use glint::formats::image::write_image;
use glint::formats::nff::{read_path, NffOptions};
use glint::render::{NoProgress, RenderSettings};
use glint::PolygonMode;
use glint::PreparedScene;
use std::path::Path;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/glint.nff");
const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/glint-160x120.png");

#[test]
fn example_scene_is_unchanged_since_its_picture_was_blessed() {
    let scene = read_path(Path::new(SCENE), &NffOptions::default())
        .unwrap()
        .scene;
    let settings = RenderSettings {
        width: 160,
        height: 120,
        samples: 4,
        ..RenderSettings::for_scene(&scene)
    };
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let image = p.render(&settings, None, &NoProgress).unwrap().image;
    if std::env::var_os("GLINT_BLESS").is_some() {
        write_image(&image, Path::new(GOLDEN)).unwrap();
        panic!("blessed {GOLDEN}: look at it, then run again without GLINT_BLESS");
    }
    let golden = ::image::open(GOLDEN).expect("golden image").to_rgb8();
    assert_eq!(golden.dimensions(), (160, 120));
    let ours = image.to_rgb8();
    let mut off_by_more_than_one = 0;
    for (i, (&a, &b)) in ours.iter().zip(golden.as_raw()).enumerate() {
        let d = (a as i32 - b as i32).abs();
        assert!(
            d <= 8,
            "byte {i} (pixel {}, {}) differs by {d}",
            (i / 3) % 160,
            i / 3 / 160
        );
        off_by_more_than_one += (d > 1) as usize;
    }
    assert!(
        off_by_more_than_one * 1000 <= ours.len(),
        "{off_by_more_than_one} bytes off by more than 1"
    );
}
