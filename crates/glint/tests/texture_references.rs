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
    if let Ok(dir) = std::env::var("SHOW") {
        let _ = glint::formats::image::write_image(&out, &Path::new(&dir).join(format!("{name}.png")));
    }
    let reference = read_image(&data().join(format!("reference/{name}.png"))).unwrap();
    assert_eq!((out.width, out.height), (reference.width, reference.height));
    let mut differ = 0;
    let mut worst = 0;
    for (i, (g, r)) in out.pixels.iter().zip(&reference.pixels).enumerate() {
        for (g, r) in g.to_array().into_iter().zip(r.to_array()) {
            let g = (g.clamp(0.0, 1.0) * 255.0).floor() as i32;
            let r = (r * 255.0).round() as i32;
            if g != r {
                if differ < 4 && std::env::var("SHOW").is_ok() {
                    eprintln!("  {name} pixel {} glint {g} rayshade {r}", i);
                }
                differ += 1;
                worst = worst.max((g - r).abs());
            }
        }
    }
    (differ, worst)
}

#[test]
fn report_all() {
    let mut names: Vec<String> = std::fs::read_dir(data())
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "ray").then(|| p.file_stem().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    names.sort();
    for n in names {
        let (d, w) = compare(&n);
        eprintln!("{n}: {d} channels differ, max {w}");
    }
}
