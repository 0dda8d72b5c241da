//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use glint::render::{random_pair, EyeRays};
use glint::{Ray, Scene, Vec3};

/// The reference SPD scenes (`$GLINT_SHARED/spd`, else `shared/spd` beside
/// the checkout), or `None` when absent: tests that need them then skip.
pub fn spd_dir() -> Option<PathBuf> {
    let base = std::env::var_os("GLINT_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared")));
    let dir = base.join("spd");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("note: {} not found, skipping", dir.display());
        None
    }
}

/// Reads a reference SPD scene by name (`balls`, `gears-s1`, ...).
pub fn spd_scene(name: &str) -> Option<glint::Scene> {
    let path = spd_dir()?.join(format!("{name}.nff"));
    let parsed = glint::formats::nff::read_path(&path, &Default::default()).unwrap();
    Some(parsed.scene)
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
    let Some(dir) = spd_dir() else {
        return Vec::new();
    };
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
