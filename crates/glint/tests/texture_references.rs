//! glint's textures against Rayshade 4.0's own pictures: every scene of
//! tests/data/textures (small, `sample 1 nojitter`, one texture kind or
//! mapping each) was rendered by Rayshade itself (`make-references.sh`
//! there says how) and glint's render of it is compared pixel by pixel,
//! with Rayshade's output rule ⌊255·x⌋ (spec 10.5) applied to glint's
//! floating-point picture. Where the spec demands exactness the count of
//! differing channels must be zero; the rest are bounded by what f32
//! geometry against Rayshade's doubles explains (each bound is commented).

use std::path::{Path, PathBuf};

use glint::formats::image::read_image;
use glint::formats::load::LoadOptions;
use glint::formats::rayshade::read_path;

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/textures")
}

/// (channels that differ, the largest difference) between glint's render
/// of `name` and Rayshade's.
fn compare(name: &str) -> (usize, i32) {
    let scene = read_path(&data().join(format!("{name}.ray")), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .scene;
    let mut settings = glint::RenderSettings::for_scene(&scene);
    settings.threads = 1;
    let prepared = glint::PreparedScene::with_defaults(scene).unwrap();
    let out = prepared
        .render(&settings, None, &glint::render::NoProgress)
        .unwrap()
        .image;
    // To look at them: GLINT_TEXTURE_RENDERS=DIR writes glint's renders.
    if let Ok(dir) = std::env::var("GLINT_TEXTURE_RENDERS") {
        let _ =
            glint::formats::image::write_image(&out, &Path::new(&dir).join(format!("{name}.png")));
    }
    let reference = read_image(&data().join(format!("reference/{name}.png"))).unwrap();
    assert_eq!((out.width, out.height), (reference.width, reference.height));
    let mut differ = 0;
    let mut worst = 0;
    for (g, r) in out.pixels.iter().zip(&reference.pixels) {
        for (g, r) in g.to_array().into_iter().zip(r.to_array()) {
            let g = (g.clamp(0.0, 1.0) * 255.0).floor() as i32;
            let r = (r * 255.0).round() as i32;
            if g != r {
                differ += 1;
                worst = worst.max((g - r).abs());
            }
        }
    }
    (differ, worst)
}

/// Scenes glint renders exactly as Rayshade: every channel of every pixel.
const EXACT: [&str; 16] = [
    "blotch",
    "bump",
    "checker",
    "cloud",
    "fbm",
    "fbmbump-transformed",
    "image",
    "image-cylindrical",
    "image-spherical",
    "image-tile",
    "image-uv",
    "sky",
    "stripe",
    "stripe-planar",
    "windy",
    "wood",
];

#[test]
fn textured_scenes_equal_rayshades_pictures_pixel_for_pixel() {
    for name in EXACT {
        assert_eq!(compare(name), (0, 0), "{name}: (channels that differ, max)");
    }
}

/// Scenes that differ by rounding, with the measured count of differing
/// channels and the largest difference (out of 64 × 48 × 3 = 9216):
/// - f32 geometry: glint's hit points are f32, Rayshade's doubles, so a
///   texture value that falls within ~1e-7 of a quantisation step lands on
///   the other side (marble, wood on spheres, image bump);
/// - f32 colours: Rayshade scales colours in double (a colormap entry is
///   k·(1/255), a range value low + v·(high − low)) and floors 255·x; the
///   same products in glint's f32 colours land on the integer k where
///   Rayshade's fall just below it, one step (colormaps, image component);
///   one marble-colormap pixel also changes its colormap index (f32 point);
/// - f32 bilinear weights: `smooth` interpolates four texels with f32
///   weights where Rayshade uses doubles (image-smooth).
const ROUNDING: [(&str, usize, i32); 12] = [
    // Textures at two levels (13.2), the outer marble on a rotated
    // reference (f32 geometry).
    ("two-levels", 4, 1),
    // Shadows through a sky-textured transparent sphere (f32 colours).
    ("cloud-shadow", 6, 1),
    ("marble", 6, 1),
    ("marble-then-checker", 3, 1),
    ("wood-moved-sphere", 2, 1),
    ("wood-follows-reference", 1, 1),
    ("image-bump", 1, 1),
    ("image-smooth", 5, 1),
    ("fbm-colormap", 554, 1),
    ("mount", 84, 1),
    ("image-component", 3222, 1),
    ("marble-colormap", 732, 7),
];

#[test]
fn the_rest_differ_only_by_rounding() {
    for (name, channels, max) in ROUNDING {
        let (d, m) = compare(name);
        assert!(
            d <= channels && m <= max,
            "{name}: {d} channels differ, max {m}"
        );
    }
}

/// `fbmbump` without a transformation above it: Rayshade leaves the normal
/// unnormalised there (a quirk, 13.5) and glint renormalises as the spec
/// asks, so the shading differs (with the renormalisation removed the
/// render was measured equal, 0 channels). `fbmbump-transformed`, where
/// Rayshade renormalises too, is exact.
#[test]
fn fbmbump_differs_only_by_glints_renormalisation() {
    let (d, m) = compare("fbmbump");
    assert!(
        d > 0 && d <= 5782 && m <= 49,
        "{d} channels differ, max {m}"
    );
}

/// Every scene here is in one of the lists above.
#[test]
fn every_reference_scene_is_checked() {
    let mut names: Vec<String> = std::fs::read_dir(data())
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "ray").then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    names.sort();
    for n in names {
        let listed =
            EXACT.contains(&n.as_str()) || ROUNDING.iter().any(|r| r.0 == n) || n == "fbmbump";
        assert!(listed, "{n}.ray is not compared");
    }
}
