//! The Rayshade writer on Rayshade 4.0's example scenes (tests/data/rayshade,
//! the same files as the shared examples): each read, written, and read
//! again gives an equal scene (its definitions under the names written)
//! that renders the same image bit for bit; written once more, the text is
//! the same.

use std::path::{Path, PathBuf};

use glint::formats::load::LoadOptions;
use glint::formats::rayshade::read_path;
use glint::formats::rayshade_write::{object_names, to_rayshade_string, write_rayshade_file};
use glint::scene::Scene;

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/rayshade")
}

/// The stand-in for ashtray's IMAGEFILE (its texture is parsed, not drawn).
fn options(dir: &Path) -> LoadOptions {
    let image = dir.join("stand-in.ppm");
    std::fs::write(&image, b"P3\n1 1\n255\n255 0 0\n").unwrap();
    LoadOptions {
        defines: vec![("IMAGEFILE".into(), format!("\"{}\"", image.display()))],
        ..LoadOptions::default()
    }
}

fn read(path: &Path, options: &LoadOptions) -> Scene {
    read_path(path, options)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .scene
}

/// The image at 48 × 36, one sample a pixel, as bits.
fn render(scene: &Scene) -> Vec<[u32; 3]> {
    let mut scene = scene.clone();
    scene.camera.width = 48;
    scene.camera.height = 36;
    scene.options.window = None;
    let mut settings = glint::RenderSettings::for_scene(&scene);
    settings.samples = 1;
    settings.threads = 1;
    let prepared = glint::PreparedScene::with_defaults(scene).unwrap();
    let out = prepared
        .render(&settings, None, &glint::render::NoProgress)
        .unwrap();
    out.image
        .pixels
        .iter()
        .map(|p| p.to_array().map(f32::to_bits))
        .collect()
}

const EXAMPLES: [&str; 8] = [
    "ashtray", "balls", "blob", "boxball", "csg", "glass", "mtv", "planet",
];

#[test]
fn every_example_reads_back_equal_and_renders_the_same() {
    let dir = tempfile::tempdir().unwrap();
    let options = options(dir.path());
    for name in EXAMPLES {
        let scene = read(&data().join(format!("{name}.ray")), &options);
        let written = dir.path().join(format!("{name}.ray"));
        write_rayshade_file(&scene, &written).unwrap_or_else(|e| panic!("{name}: {e}"));
        let again = read(&written, &LoadOptions::default());
        let mut expected = scene.clone();
        expected.name = again.name.clone();
        for (o, n) in expected.objects.iter_mut().zip(object_names(&scene)) {
            o.name = Some(n);
        }
        assert_eq!(again, expected, "{name}");
        let text = std::fs::read_to_string(&written).unwrap();
        assert_eq!(to_rayshade_string(&again).unwrap(), text, "{name}");
        let (a, b) = (render(&scene), render(&again));
        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        assert_eq!(differ, 0, "{name}: {differ} pixels differ");
        // Something is drawn, so the comparison means something.
        let first = a[0];
        assert!(a.iter().any(|p| *p != first), "{name}: a flat image");
    }
}

/// What the writer leaves out or changes shows up in the comparison: a
/// scene with one surface value, one transform entry or one light moved
/// by an ulp does not read back equal to the original.
#[test]
fn the_comparison_sees_one_ulp() {
    let dir = tempfile::tempdir().unwrap();
    let options = options(dir.path());
    let scene = read(&data().join("balls.ray"), &options);
    let text = to_rayshade_string(&scene).unwrap();
    let mut moved = scene.clone();
    moved.surfaces[0].specpow = f32::from_bits(moved.surfaces[0].specpow.to_bits() + 1);
    let moved_text = to_rayshade_string(&moved).unwrap();
    assert_ne!(text, moved_text);
    let path = dir.path().join("moved.ray");
    std::fs::write(&path, moved_text).unwrap();
    let again = read(&path, &LoadOptions::default());
    assert_eq!(again.surfaces[0].specpow, moved.surfaces[0].specpow);
    assert_ne!(again.surfaces, scene.surfaces);
}
