//! Meshes from the command line: `glint gen` writes the SPD teapot as OFF,
//! OBJ (with its MTL) and PLY, `glint render` gives one image from each,
//! `--camera` replaces the framing, and a bad mesh exits 2 with its name
//! and no image.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// `glint render SCENE` at 48 x 48, one sample, with `extra` arguments.
fn render_small(scene: &Path, out: &Path, extra: &[&str]) {
    glint()
        .args([
            "render",
            "-q",
            "--width",
            "48",
            "--height",
            "48",
            "--samples",
            "1",
        ])
        .arg(scene)
        .args(extra)
        .arg("-o")
        .arg(out)
        .assert()
        .success();
}

#[test]
fn the_teapot_written_in_each_format_renders_the_same() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let files = [
        ("teapot.off", None),
        ("teapot.obj", None),
        ("teapot.ply", None),
        ("binary.ply", Some("ply-binary")),
    ];
    let mut images = Vec::new();
    for (name, format) in files {
        let mut gen = glint();
        gen.args(["gen", "teapot", "-o"]).arg(d.join(name));
        if let Some(f) = format {
            gen.args(["--format", f]);
        }
        gen.assert().success();
        let out = d.join(format!("{name}.ppm"));
        render_small(&d.join(name), &out, &[]);
        images.push(std::fs::read(&out).unwrap());
    }
    assert!(d.join("teapot.mtl").exists(), "the OBJ's material library");
    assert!(
        images.iter().all(|i| *i == images[0]),
        "one image from every format"
    );
    // --camera overrides the framing.
    let moved = d.join("moved.ppm");
    let camera = ["--camera", "0,-12,4:0,0,1:0,0,1:50"];
    render_small(&d.join("teapot.off"), &moved, &camera);
    assert_ne!(std::fs::read(&moved).unwrap(), images[0]);
}

#[test]
fn a_bad_mesh_exits_2_with_its_name_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[u8], &str); 3] = [
        ("bad.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "bad.off:6:7: vertex index 3 is out of range"),
        ("bad.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 3\n", "bad.obj:3:7: f: vertex index '3'"),
        ("bad.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n", "the header promises 100000000 vertex elements"),
    ];
    for (name, bytes, message) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        let out = dir.path().join("out.png");
        glint()
            .arg("render")
            .arg(&path)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(message));
        assert!(!out.exists(), "{name}: no image");
    }
    glint()
        .args(["render", "spd:tetra", "--camera", "1,2:0,0,0"])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("--camera").and(predicate::str::contains(
                "the eye '1,2' is not three numbers",
            )),
        );
}

#[test]
fn obj_needs_an_output_file_for_its_material_library() {
    glint()
        .args(["gen", "tetra", "--format", "obj"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("give -o OUT.obj"));
}

#[test]
fn the_example_cube_renders_without_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cube.ppm");
    let cube = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cube.off");
    glint()
        .args([
            "render",
            cube,
            "--width",
            "32",
            "--height",
            "32",
            "--samples",
            "1",
            "-o",
        ])
        .arg(&out)
        .assert()
        .success()
        .stderr(predicate::str::is_empty());
    assert!(out.exists());
}
