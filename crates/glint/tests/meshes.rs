//! Meshes as a user meets them: the same model written by glint as OFF,
//! OBJ, PLY (ASCII and binary) renders to the same image from each, and
//! to the same hidden-line image as its NFF; every OFF header keyword;
//! OBJ materials; camera framing; and bad files refused with their name
//! and place.

mod common;

use std::path::{Path, PathBuf};

use glint::accel::AccelKind;
use glint::formats::load::{load, LoadOptions};
use glint::formats::mesh_write::{self, MeshFormat};
use glint::formats::nff::{parse, NffOptions};
use glint::render::{RenderMode, RenderSettings};
use glint::{Color, Image, Scene, Vec3};

const CUBE: &str = "v\nfrom 3 4 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 64 64\n\
l 5 5 5\nf 1 0 0 1 0 0 0 0\n\
p 4\n0 0 0\n0 1 0\n1 1 0\n1 0 0\np 4\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n\
f 0 1 0 1 0 0 0 0\n\
p 4\n0 0 0\n1 0 0\n1 0 1\n0 0 1\np 4\n0 1 0\n0 1 1\n1 1 1\n1 1 0\n\
f 0.2 0.4 1 0.75 0.25 3 0 0\n\
p 4\n0 0 0\n0 0 1\n0 1 1\n0 1 0\np 4\n1 0 0\n1 1 0\n1 1 1\n1 0 1\n";

const TETRA: &str = "v\nfrom 3 4 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 64 64\n\
l 5 5 5\nf 1 1 0 1 0 0 0 0\n\
p 3\n1 1 1\n-1 -1 1\n-1 1 -1\np 3\n1 1 1\n-1 1 -1\n1 -1 -1\n\
pp 3\n1 1 1 1 1 1\n1 -1 -1 1 -1 -1\n-1 -1 1 -1 -1 1\n\
pp 3\n-1 -1 1 -1 -1 1\n1 -1 -1 1 -1 -1\n-1 1 -1 -1 1 -1\n";

fn nff(text: &str) -> Scene {
    parse(text, "model.nff", &NffOptions::default())
        .unwrap()
        .scene
}

/// The model in each mesh format, in `dir`.
fn write_all(scene: &Scene, dir: &Path) -> Vec<PathBuf> {
    let formats = [
        ("model.off", MeshFormat::Off),
        ("model.obj", MeshFormat::Obj),
        ("model.ply", MeshFormat::PlyAscii),
        ("model_binary.ply", MeshFormat::PlyBinary),
    ];
    formats
        .iter()
        .map(|(name, format)| {
            let path = dir.join(name);
            let (mut text, mut mtl) = (Vec::new(), Vec::new());
            mesh_write::write(scene, *format, "model.mtl", &mut text, &mut mtl).unwrap();
            std::fs::write(&path, text).unwrap();
            if *format == MeshFormat::Obj {
                std::fs::write(dir.join("model.mtl"), mtl).unwrap();
            }
            path
        })
        .collect()
}

fn read(path: &Path) -> Scene {
    let loaded = load(path.to_str().unwrap(), &LoadOptions::default()).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    loaded.scene
}

fn render(scene: &Scene, mode: RenderMode, size: u32) -> Image {
    let mut settings = RenderSettings::for_scene(scene);
    (settings.width, settings.height, settings.samples) = (size, size, 1);
    settings.mode = mode;
    common::small_scenes::run(scene, &settings, AccelKind::Bvh).0
}

fn check_model(nff_scene: &Scene, polygons: u64, patches: u64) {
    let dir = tempfile::tempdir().unwrap();
    let paths = write_all(nff_scene, dir.path());
    let scenes: Vec<Scene> = paths.iter().map(|p| read(p)).collect();
    let counts = scenes[0].primitive_counts();
    assert_eq!((counts.polygon, counts.patch), (polygons, patches));
    let reference = render(&scenes[0], RenderMode::Full, 80);
    let lit = reference
        .pixels
        .iter()
        .filter(|c| **c != scenes[0].background)
        .count();
    assert!(lit > 300, "the model is in the picture ({lit} pixels)");
    for (path, scene) in paths.iter().zip(&scenes).skip(1) {
        assert_eq!(scene.primitive_counts(), counts, "{}", path.display());
        assert_eq!(scene.bounds(), scenes[0].bounds(), "{}", path.display());
        let image = render(scene, RenderMode::Full, 80);
        assert!(
            image.pixels == reference.pixels,
            "{} renders differently from the OFF",
            path.display()
        );
    }
    // NFF shades by its own rules; its geometry, seen by the mesh's camera,
    // draws the same hidden lines.
    let mut from_nff = nff_scene.clone();
    from_nff.camera = scenes[0].camera;
    let lines = render(&from_nff, RenderMode::HiddenLine, 80);
    for (path, scene) in paths.iter().zip(&scenes) {
        assert!(
            render(scene, RenderMode::HiddenLine, 80).pixels == lines.pixels,
            "{}: hidden lines differ from the NFF's",
            path.display()
        );
    }
}

#[test]
fn a_cube_renders_the_same_from_every_format() {
    check_model(&nff(CUBE), 6, 0);
}

#[test]
fn a_tetrahedron_with_flat_and_smooth_faces_renders_the_same_from_every_format() {
    check_model(&nff(TETRA), 2, 2);
}

#[test]
fn the_spd_teapot_renders_the_same_from_every_format() {
    check_model(&common::spd_scene("teapot"), 36, 2256);
}

#[test]
fn framing_shows_the_whole_model() {
    let dir = tempfile::tempdir().unwrap();
    let paths = write_all(&common::spd_scene("teapot"), dir.path());
    let scene = read(&paths[0]);
    let image = render(&scene, RenderMode::Full, 64);
    let size = 64usize;
    let border = (0..size).flat_map(|i| [(i, 0), (i, size - 1), (0, i), (size - 1, i)]);
    for (x, y) in border {
        assert_eq!(
            image.pixels[y * size + x],
            scene.background,
            "object pixel on the border at {x}, {y}"
        );
    }
    let lit = image
        .pixels
        .iter()
        .filter(|c| **c != scene.background)
        .count();
    assert!(lit > size * size / 10, "{lit} object pixels");
    assert_eq!(scene.lights.len(), 1, "a framed mesh gets one light");
}

/// A tetrahedron as OFF text with the fields a keyword's prefixes add.
fn off_variant(st: bool, c: bool, n: bool, four: bool, dim: bool) -> String {
    let keyword = format!(
        "{}{}{}{}{}OFF",
        if st { "ST" } else { "" },
        if c { "C" } else { "" },
        if n { "N" } else { "" },
        if four { "4" } else { "" },
        if dim { "n" } else { "" }
    );
    let mut text = format!("# a variant\n{keyword}\n");
    if dim {
        text += "3\n";
    }
    text += "4 4 6\n";
    for p in [
        [1.0f32, 1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [-1.0, 1.0, -1.0],
        [1.0, -1.0, -1.0],
    ] {
        let w = if four { 2.0 } else { 1.0 };
        text += &format!("{} {} {}", p[0] * w, p[1] * w, p[2] * w);
        if four {
            text += " 2";
        }
        if n {
            text += &format!(" {} {} {}", p[0], p[1], p[2]);
        }
        if c {
            text += " 1 0 0 1";
        }
        if st {
            text += " 0.5 0.25";
        }
        text += "  # a vertex\n";
    }
    text + "3 0 1 2\n3 0 2 3\n3 0 3 1\n3 1 3 2\n"
}

#[test]
fn every_off_header_keyword_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("variant.off");
    let plain_bounds = glint::Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
    for bits in 0..32u32 {
        let flag = |k: u32| bits & (1 << k) != 0;
        let (st, c, n, four, dim) = (flag(0), flag(1), flag(2), flag(3), flag(4));
        let text = off_variant(st, c, n, four, dim);
        std::fs::write(&path, &text).unwrap();
        let scene = read(&path);
        assert_eq!(scene.bounds(), plain_bounds, "{text}");
        let counts = scene.primitive_counts();
        let expected = if n { (0, 4) } else { (4, 0) };
        assert_eq!((counts.polygon, counts.patch), expected, "{text}");
        let diffuse = scene.surfaces[0].diffuse;
        let want = if c {
            Color::new(1.0, 0.0, 0.0)
        } else {
            Color::splat(0.6)
        };
        assert_eq!(diffuse, want, "{text}");
    }
    // The counts on the keyword's line, as some files have them.
    std::fs::write(&path, "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
    assert_eq!(read(&path).primitive_counts().polygon, 1);
    // No keyword at all, and face colours in both spellings.
    let text = "4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 255 128 0\n3 0 1 3 0.5 0.5 1 1\n";
    std::fs::write(&path, text).unwrap();
    let scene = read(&path);
    let colours: Vec<Color> = scene.surfaces.iter().map(|s| s.diffuse).collect();
    assert_eq!(
        colours,
        vec![
            Color::new(1.0, 128.0 / 255.0, 0.0),
            Color::new(0.5, 0.5, 1.0)
        ]
    );
}

#[test]
fn obj_materials_become_surfaces_and_a_missing_library_is_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("m.obj");
    std::fs::write(
        dir.path().join("m.mtl"),
        "newmtl shiny\nKa 0.05 0.1 0.15\nKd 0.8 0.2 0.1\nKs 0.9 0.9 0.9\nNs 60\nd 0.5\nNi 1.33\nillum 3\n",
    )
    .unwrap();
    let body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n";
    std::fs::write(&obj, format!("mtllib m.mtl\n{body}")).unwrap();
    let scene = read(&obj);
    let s = &scene.surfaces[0];
    assert_eq!(
        (s.ambient, s.diffuse, s.specular),
        (
            Color::new(0.05, 0.1, 0.15),
            Color::new(0.8, 0.2, 0.1),
            Color::splat(0.9)
        )
    );
    assert_eq!(
        (s.specpow, s.transp, s.index, s.reflect),
        (60.0, 0.5, 1.33, 1.0)
    );

    std::fs::write(&obj, format!("mtllib gone.mtl\n{body}")).unwrap();
    let loaded = load(obj.to_str().unwrap(), &LoadOptions::default()).unwrap();
    assert_eq!(loaded.warnings.len(), 1, "{:?}", loaded.warnings);
    assert!(
        loaded.warnings[0].contains("gone.mtl"),
        "{:?}",
        loaded.warnings
    );
    assert_eq!(
        loaded.scene.surfaces,
        vec![glint::scene::Surface::default_surface()]
    );
}

#[test]
fn degenerate_faces_are_dropped_with_one_warning() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flat.off");
    std::fs::write(
        &path,
        "OFF\n4 3 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n2 0 1\n",
    )
    .unwrap();
    let loaded = load(path.to_str().unwrap(), &LoadOptions::default()).unwrap();
    assert_eq!(loaded.scene.primitive_counts().polygon, 1);
    assert_eq!(loaded.warnings.len(), 1);
    assert!(
        loaded.warnings[0].contains("2 degenerate faces dropped (the first at line 7"),
        "{:?}",
        loaded.warnings
    );
}

fn error(name: &str, bytes: &[u8]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    match load(path.to_str().unwrap(), &LoadOptions::default()) {
        Ok(_) => panic!("{name} accepted: {}", String::from_utf8_lossy(bytes)),
        Err(e) => {
            let text = e.to_string();
            let shown = path.display().to_string();
            assert!(text.starts_with(&shown), "{text} names the file");
            text[shown.len()..].to_string()
        }
    }
}

#[test]
fn bad_off_files_are_refused_with_line_and_column() {
    let head = "OFF\n3 1 0\n0.5 0.5 0.5\n1.5 0.5 0.5\n";
    assert_eq!(
        error("t.off", head.as_bytes()),
        ":4:1: expected vertex 3 of 3: the file ends"
    );
    assert_eq!(
        error("t.off", b"OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"),
        ":4:3: expected a number, found 'x'"
    );
    assert_eq!(
        error("t.off", format!("{head}0 1 0\n3 0 1 7\n").as_bytes()),
        ":6:7: vertex index 7 is out of range (the file has 3 vertices, numbered from 0)"
    );
    assert!(error("t.off", format!("{head}0 1 0\n3 0 1\n").as_bytes())
        .starts_with(":6:6: face 1 of 1: expected 3 vertex indices, found 2"));
    assert!(error("t.off", b"OFF\n9999999999999 1 0\n0 0 0\n")
        .starts_with(":2:1: the header promises 9999999999999 vertices"));
    assert!(error("t.off", b"OFF BINARY\n").contains("binary OFF is not supported"));
    assert!(error("t.off", b"COFFEE\n").starts_with(":1:1: expected an OFF keyword"));
    assert!(error("t.off", b"OFF\n1 0 0\n0 0 inf\n").contains("is not finite"));
    assert_eq!(
        error("t.off", b"STOFF\n1 0 0\n0 0 0 0.5 st\n"),
        ":3:11: expected a number, found 'st'"
    );
}

#[test]
fn bad_obj_files_are_refused_with_line_and_column() {
    let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    assert!(error("t.obj", format!("{v}f 1 2 9\n").as_bytes())
        .starts_with(":4:7: f: vertex index '9' is not one of the 3"));
    assert!(error("t.obj", b"v 0 0 zero\n")
        .starts_with(":1:7: v: expected a finite number, found 'zero'"));
    assert!(error(
        "t.obj",
        format!("{v}vn 0 0 1\nf 1//2 2//1 3//1\n").as_bytes()
    )
    .starts_with(":5:3: f: normal index '2'"));
    assert!(error("t.obj", format!("{v}f 1 2\n").as_bytes()).contains("at least 3 vertices"));
}

fn ply_header(format: &str, vertices: &str, faces: &str) -> String {
    format!(
        "ply\nformat {format} 1.0\nelement vertex {vertices}\nproperty float x\nproperty float y\nproperty float z\n\
element face {faces}\nproperty list uchar int vertex_indices\nend_header\n"
    )
}

#[test]
fn bad_ply_files_are_refused() {
    let ascii = ply_header("ascii", "3", "1");
    assert_eq!(
        error(
            "t.ply",
            format!("{ascii}0 0 0 5\n1 0 0\n0 1 0\n3 0 1 2\n").as_bytes()
        ),
        ":10:7: vertex 1 of 3: expected the end of the 'vertex' element"
    );
    assert_eq!(error("t.ply", format!("{ascii}0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n").as_bytes()), ":13:7: face 1 of 1: vertex index 5 is out of range (the file has 3 vertices, numbered from 0)");
    assert!(error(
        "t.ply",
        format!("{ascii}0 0 0\n1 oops 0\n0 1 0\n3 0 1 2\n").as_bytes()
    )
    .starts_with(":11:3: vertex 2 of 3: property 'y'"));
    assert!(error(
        "t.ply",
        format!("{ascii}0.0 0.0 0.0\n1.0 0.0 0.0\n").as_bytes()
    )
    .contains("the file ends before vertex 3 of 3"));
    let absurd = ply_header("binary_little_endian", "4000000000", "4000000000");
    assert!(error("t.ply", absurd.as_bytes())
        .contains("the header promises 4000000000 vertex and 4000000000 face elements"));
    let mut truncated = ply_header("binary_little_endian", "3", "1").into_bytes();
    for x in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        truncated.extend(x.to_le_bytes());
    }
    truncated.push(3);
    truncated.extend(0i32.to_le_bytes());
    assert!(
        error("t.ply", &truncated).contains("face 1 of 1: the file ends"),
        "{}",
        error("t.ply", &truncated)
    );
    assert!(error(
        "t.ply",
        b"ply\nformat ascii 1.0\nelement vertex x\nend_header\n"
    )
    .contains("not a PLY header"));
    assert!(error("t.ply", b"not a ply file\n").contains("not a PLY header"));
}

#[test]
fn big_endian_ply_reads_like_ascii() {
    let mut big = ply_header("binary_big_endian", "3", "1").into_bytes();
    for x in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        big.extend(x.to_be_bytes());
    }
    big.push(3);
    for i in [0i32, 1, 2] {
        big.extend(i.to_be_bytes());
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.ply");
    std::fs::write(&path, big).unwrap();
    let scene = read(&path);
    assert_eq!(
        scene.bounds(),
        glint::Aabb::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0))
    );
}

/// Every prefix of a small file of each format, and each of its bytes
/// changed, is read or refused without a panic.
#[test]
fn truncated_and_damaged_meshes_never_panic() {
    let dir = tempfile::tempdir().unwrap();
    let paths = write_all(&nff(TETRA), dir.path());
    for path in &paths {
        let bytes = std::fs::read(path).unwrap();
        let name = path.file_name().unwrap().to_str().unwrap();
        let try_read = |data: &[u8]| {
            let text = String::from_utf8_lossy(data);
            let _ = match path.extension().and_then(|e| e.to_str()) {
                Some("off") => glint::formats::off::parse(&text, name, "t").map(|_| ()),
                Some("obj") => glint::formats::obj::parse(&text, name, "t", None).map(|_| ()),
                _ => glint::formats::ply::parse(data, name, "t").map(|_| ()),
            };
        };
        for len in 0..bytes.len() {
            try_read(&bytes[..len]);
        }
        for i in 0..bytes.len() {
            for b in [b'9', b' ', b'\n', b'-', 0xff, 0] {
                let mut damaged = bytes.clone();
                damaged[i] = b;
                try_read(&damaged);
            }
        }
    }
}
