//! What `glint render` writes is the picture the library renders for the
//! same scene and settings, pixel for pixel (the library's pictures are
//! checked against the spec in crates/glint/tests/shading.rs), not merely
//! a file of the right size.

use assert_cmd::Command;
use glint::accel::{AccelKind, AccelOptions};
use glint::render::{NoProgress, RenderSettings};
use glint::{PolygonMode, PreparedScene, Scene};
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// The example scene of the README.
const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/glint.nff");

/// The library's picture of `scene` with its own settings, as 8-bit RGB.
fn library_picture(scene: &Scene) -> image::RgbImage {
    let p = PreparedScene::from_scene(
        scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let settings = RenderSettings::for_scene(scene);
    let image = p.render(&settings, None, &NoProgress).unwrap().image;
    image::RgbImage::from_raw(image.width, image.height, image.to_rgb8()).unwrap()
}

fn assert_same_picture(file: &Path, want: &image::RgbImage) {
    let got = image::open(file).unwrap().to_rgb8();
    assert_eq!(got.dimensions(), want.dimensions());
    let differing = got
        .as_raw()
        .iter()
        .zip(want.as_raw())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "bytes that differ from the library's picture");
}

#[test]
fn render_with_no_arguments_writes_the_showcase() {
    let dir = tempfile::tempdir().unwrap();
    glint()
        .current_dir(dir.path())
        .arg("render")
        .assert()
        .success();
    let file = dir.path().join("glint.png");
    let scene = glint::formats::showcase::read(&Default::default())
        .unwrap()
        .scene;
    let want = library_picture(&scene);
    assert_eq!(want.dimensions(), (480, 300));
    assert_same_picture(&file, &want);
    // The floor and the fogged sky fill the frame: no pixel is black.
    assert!(want.pixels().all(|p| p.0 != [0, 0, 0]));
}

#[test]
fn the_example_scene_renders() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("example.png");
    glint()
        .args(["render", EXAMPLE, "-q", "-o"])
        .arg(&out)
        .assert()
        .success();
    let scene = glint::formats::nff::read_path(Path::new(EXAMPLE), &Default::default())
        .unwrap()
        .scene;
    let want = library_picture(&scene);
    assert_eq!(want.dimensions(), (640, 480));
    assert_same_picture(&out, &want);
}

#[test]
fn the_crossing_test_renders_gears_like_the_triangulation() {
    let dir = tempfile::tempdir().unwrap();
    let run = |mode: &str| {
        let png = dir.path().join(format!("{mode}.png"));
        let json = dir.path().join(format!("{mode}.json"));
        glint()
            .args(["render", "spd:gears:1", "--spd", "-q", "--polygons", mode])
            .args(["--width", "96", "--height", "96", "-o"])
            .arg(&png)
            .arg("--stats-json")
            .arg(&json)
            .assert()
            .success();
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        (image::open(&png).unwrap().to_rgb8(), v)
    };
    let (tri_image, tri) = run("triangulate");
    let (cross_image, cross) = run("crossing");
    assert_eq!(cross["settings"]["polygons"], "crossing");
    assert_eq!(tri["settings"]["polygons"], "triangulate");
    assert_eq!(cross["rays"], tri["rays"]);
    // Crossing tests polygons whole; the triangulation tests triangles.
    assert!(cross["tests"]["polygon"].as_u64().unwrap() > 0);
    assert_eq!(tri["tests"]["polygon"], 0);
    assert!(cross_image == tri_image, "the pictures differ");
}
