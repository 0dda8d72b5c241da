//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod rayshade;
pub mod small_scenes;

use std::path::{Path, PathBuf};

use glint::render::{random_pair, EyeRays};
use glint::{Ray, Scene, Vec3};

/// The reference SPD scenes, unpacked once from `tests/data/spd/*.nff.gz`
/// (they travel with the repository) into Cargo's temporary folder.
pub fn spd_dir() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        use std::io::Read;
        let packed = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/spd");
        // One folder per test process: processes never write each other's files.
        let dir =
            Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("spd-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut count = 0;
        for entry in std::fs::read_dir(&packed).unwrap() {
            let path = entry.unwrap().path();
            let Some(name) = path
                .file_name()
                .and_then(|n| n.to_str()?.strip_suffix(".gz"))
            else {
                continue;
            };
            let mut text = Vec::new();
            flate2::read::GzDecoder::new(std::fs::File::open(&path).unwrap())
                .read_to_end(&mut text)
                .unwrap();
            std::fs::write(dir.join(name), text).unwrap();
            count += 1;
        }
        assert_eq!(
            count,
            33,
            "expected the 33 reference SPD files in {}",
            packed.display()
        );
        dir
    })
    .clone()
}

/// Reads a reference SPD scene by name (`balls`, `gears-s1`, ...).
pub fn spd_scene(name: &str) -> glint::Scene {
    let path = spd_dir().join(format!("{name}.nff"));
    let parsed = glint::formats::nff::read_path(&path, &Default::default()).unwrap();
    parsed.scene
}

/// Rays from the eye through random image points, and from random points in
/// the scene box in random directions.
pub fn random_rays(scene: &Scene, n: u32) -> Vec<Ray> {
    let eye = EyeRays::new(&scene.camera, scene.camera.width, scene.camera.height);
    let b = scene.bounds();
    (0..n)
        .map(|i| {
            let (u, v) = random_pair(42, i, 0, 0);
            if i % 2 == 0 {
                eye.ray(
                    u * scene.camera.width as f32,
                    v * scene.camera.height as f32,
                )
            } else {
                let (a, c) = random_pair(43, i, 0, 0);
                let origin = b.min + b.extent() * Vec3::new(u, v, a);
                let (theta, z) = (
                    c * std::f32::consts::TAU,
                    random_pair(44, i, 0, 0).0 * 2.0 - 1.0,
                );
                let r = (1.0 - z * z).sqrt();
                Ray::new(origin, Vec3::new(r * theta.cos(), r * theta.sin(), z))
            }
        })
        .collect()
}

/// Every reference SPD scene, by name, in name order (empty when absent).
pub fn spd_names() -> Vec<String> {
    let dir = spd_dir();
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .filter_map(|e| {
                    let name = e.file_name().into_string().ok()?;
                    name.strip_suffix(".nff").map(str::to_string)
                })
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}
