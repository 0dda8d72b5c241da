//! A small golden image: the example scene rendered at 160 × 120 and
//! compared with the stored picture, allowing for the last-bit differences
//! that a different compiler or CPU may produce. `GLINT_BLESS=1` rewrites
//! the stored picture after a deliberate change to the renderer (look at it
//! before committing).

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
fn example_scene_matches_the_golden_image() {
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
