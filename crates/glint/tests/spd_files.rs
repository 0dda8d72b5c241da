//! The reference SPD scenes (`shared/spd`, written by the original SPD 3.14
//! programs) must all read with the primitive and light counts the files
//! hold, keep exact values, and survive a write/read round trip unchanged.
//! They travel with the repository, gzipped (`tests/data/spd`).

mod common;

use glint::formats::nff::{read_path, NffOptions, NffScene};
use glint::formats::nff_write;
use glint::{Material, Shape, Vec3};

/// Spheres, polygons (`p`), patches (`pp`), cones and lights per file,
/// counted in the files with grep.
const EXPECTED: [(&str, [usize; 5]); 33] = [
    ("balls-s1", [10, 1, 0, 0, 3]),
    ("balls-s2", [91, 1, 0, 0, 3]),
    ("balls", [7381, 1, 0, 0, 3]),
    ("gears-s1", [0, 147, 0, 0, 5]),
    ("gears-s2", [0, 1169, 0, 0, 5]),
    ("gears", [0, 9345, 0, 0, 5]),
    ("jacks-s1", [6, 0, 0, 3, 1]),
    ("jacks-s2", [54, 0, 0, 27, 1]),
    ("jacks", [6, 0, 0, 3, 1]),
    ("lattice-s1", [8, 0, 0, 12, 6]),
    ("lattice-s2", [27, 0, 0, 54, 6]),
    ("lattice", [2197, 0, 0, 6084, 6]),
    ("mount-s1", [4, 8, 0, 0, 1]),
    ("mount-s2", [4, 32, 0, 0, 1]),
    ("mount", [4, 8192, 0, 0, 1]),
    ("rings-s1", [30, 1, 0, 30, 3]),
    ("rings-s2", [150, 1, 0, 150, 3]),
    ("rings", [4200, 1, 0, 4200, 3]),
    ("shells-s1", [361, 0, 0, 0, 1]),
    ("shells-s2", [721, 0, 0, 0, 1]),
    ("shells", [5761, 0, 0, 0, 1]),
    ("sombrero-s1", [0, 1922, 0, 0, 1]),
    ("sombrero-s2", [0, 7938, 0, 0, 1]),
    ("sombrero", [0, 1922, 0, 0, 1]),
    ("teapot-s1", [0, 1, 56, 0, 2]),
    ("teapot-s2", [0, 4, 240, 0, 2]),
    ("teapot", [0, 36, 2256, 0, 2]),
    ("tetra-s1", [0, 4, 0, 0, 1]),
    ("tetra-s2", [0, 16, 0, 0, 1]),
    ("tetra", [0, 4096, 0, 0, 1]),
    ("tree-s1", [3, 1, 0, 3, 7]),
    ("tree-s2", [7, 1, 0, 7, 7]),
    ("tree", [4095, 1, 0, 4095, 7]),
];

fn read(dir: &std::path::Path, name: &str) -> NffScene {
    let path = dir.join(format!("{name}.nff"));
    match read_path(&path, &NffOptions::default()) {
        Ok(scene) => scene,
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn every_reference_file_reads_with_the_expected_counts() {
    let dir = common::spd_dir();
    // Every file in the folder is one we know, and the other way round.
    let mut present: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|n| n.strip_suffix(".nff").map(str::to_string))
        .collect();
    present.sort();
    let mut expected: Vec<String> = EXPECTED.iter().map(|(n, _)| n.to_string()).collect();
    expected.sort();
    assert_eq!(present, expected);

    for (name, [spheres, polygons, patches, cones, lights]) in EXPECTED {
        let read = read(&dir, name);
        let s = &read.scene;
        assert!(read.warnings.is_empty(), "{name}: {:?}", read.warnings);
        let c = s.primitive_counts();
        assert_eq!(
            [c.sphere, c.polygon, c.patch, c.cone].map(|n| n as usize),
            [spheres, polygons, patches, cones],
            "{name}"
        );
        assert_eq!(c.total as usize, spheres + polygons + patches + cones);
        assert_eq!(s.lights.len(), lights, "{name}");
        assert!(s.name.ends_with(&format!("{name}.nff")));
        // jacks alone is drawn at 256 by 256.
        let size = if name.starts_with("jacks") { 256 } else { 512 };
        assert_eq!((s.camera.width, s.camera.height), (size, size), "{name}");
        assert!(s
            .flat_primitives()
            .into_iter()
            .all(|o| (o.material() as usize) < s.materials.len()));
    }
}

#[test]
fn tetra_s1_exact_values() {
    let dir = common::spd_dir();
    let s = read(&dir, "tetra-s1").scene;
    assert_eq!(s.background, Vec3::new(0.078, 0.361, 0.753));
    let c = s.camera;
    assert_eq!(c.from, Vec3::new(1.02285, -3.17715, -2.17451));
    assert_eq!(c.at, Vec3::new(-0.004103, -0.004103, 0.216539));
    assert_eq!(c.up, Vec3::new(-0.816497, -0.816497, 0.816497));
    assert_eq!(
        (c.angle, c.hither, c.width, c.height),
        (45.0, 1.0, 512, 512)
    );
    assert_eq!(s.lights[0].position().unwrap(), Vec3::new(2.0, -18.0, -5.0));
    assert_eq!(s.lights[0].color, Vec3::ONE);
    assert_eq!(
        s.materials,
        [Material {
            color: Vec3::new(1.0, 0.2, 0.2),
            kd: 1.0,
            ks: 0.0,
            shine: 100000.0,
            transmittance: 0.0,
            ior: 0.0,
        }]
    );
    let Shape::Polygon(p) = &s.flat_primitives()[0].shape else {
        panic!("first object is not a polygon")
    };
    assert_eq!(
        p.vertices,
        [
            Vec3::new(-1.0, -1.0, 1.0),
            Vec3::new(-1.0, 1.0, -1.0),
            Vec3::new(1.0, -1.0, -1.0)
        ]
    );
    assert!(s.flat_primitives().into_iter().all(|o| o.material() == 0));
}

#[test]
fn cones_spheres_and_patches_keep_their_values() {
    let dir = common::spd_dir();
    // jacks.nff line 11: `c -0.704769 -0.128258 -0.222149 0.075 0.704769
    // 0.128258 0.222149 0.075`.
    let jacks = read(&dir, "jacks").scene;
    let cone = jacks
        .flat_primitives()
        .into_iter()
        .find_map(|o| match &o.shape {
            Shape::Cone(c) => Some(**c),
            _ => None,
        })
        .unwrap();
    assert_eq!(cone.base, Vec3::new(-0.704769, -0.128258, -0.222149));
    assert_eq!(cone.apex, Vec3::new(0.704769, 0.128258, 0.222149));
    assert_eq!(
        (cone.base_radius, cone.apex_radius, cone.inside_only),
        (0.075, 0.075, false)
    );

    // teapot-s1: the floor polygon, then patches with unit normals; two `f`
    // lines in a row leave the first material unused.
    let teapot = read(&dir, "teapot-s1").scene;
    assert_eq!(teapot.materials.len(), 3);
    assert_eq!(teapot.flat_primitives()[0].material(), 1);
    let Shape::Patch(patch) = &teapot.flat_primitives()[1].shape else {
        panic!("second object is not a patch")
    };
    assert_eq!(patch.vertices[0], Vec3::new(1.4, 0.0, 2.4));
    let n = patch.normals[0];
    assert!((n - Vec3::new(-0.902861, 0.0, -0.429934)).length() < 1e-6);
    assert!(patch
        .normals
        .iter()
        .all(|n| (n.length() - 1.0).abs() < 1e-6));
}

#[test]
fn every_reference_file_round_trips_through_the_writer() {
    let dir = common::spd_dir();
    for (name, _) in EXPECTED {
        let scene = read(&dir, name).scene;
        let text = nff_write::to_string(&scene);
        let again = match glint::formats::nff::parse(&text, &scene.name, &NffOptions::default()) {
            Ok(s) => s.scene,
            Err(e) => panic!("{name} written: {e}"),
        };
        // Compare piecewise first, for a readable failure on big scenes.
        assert_eq!(again.camera, scene.camera, "{name}");
        assert_eq!(again.lights, scene.lights, "{name}");
        assert_eq!(again.materials, scene.materials, "{name}");
        for (i, (a, b)) in again
            .flat_primitives()
            .into_iter()
            .zip(scene.flat_primitives())
            .enumerate()
        {
            assert_eq!(a, b, "{name}: object {i}");
        }
        assert_eq!(again, scene, "{name}");
    }
}
