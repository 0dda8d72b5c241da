//! The efficiency schemes through the command line: each scheme's
//! statistics, the options that fit one scheme and not another, the
//! triangle tests, polyhedra, and `glint bench`'s matrix of schemes.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

const VIEW: &str = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 32 24\n";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn grid_and_shadow_cache_statistics_in_json_and_text() {
    let dir = tempfile::tempdir().unwrap();
    let json_path = dir.path().join("stats.json");
    glint()
        .current_dir(dir.path())
        .args([
            "render",
            "spd:balls",
            "--width",
            "64",
            "--height",
            "48",
            "--accel",
            "grid",
            "--grid-res",
            "6,5,4",
            "--shadow-cache",
            "voxel",
            "--quiet",
            "--stats-json",
        ])
        .arg(&json_path)
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json_path).unwrap()).unwrap();
    assert_eq!(v["settings"]["accel"], "grid");
    assert_eq!(v["settings"]["shadow_cache"], "voxel");
    let grid = &v["grid"];
    assert_eq!(grid["resolution"], serde_json::json!([6, 5, 4]));
    assert_eq!(grid["cells"], 120);
    for key in [
        "empty_cells",
        "references",
        "cells_visited",
        "mailbox_skips",
    ] {
        assert!(grid[key].is_u64(), "missing grid.{key}");
    }
    assert!(grid["cells_visited"].as_u64().unwrap() > 0);
    for key in ["object_tests", "object_hits", "voxel_tests", "voxel_hits"] {
        assert!(
            v["shadow_cache"][key].is_u64(),
            "missing shadow_cache.{key}"
        );
    }
    // Without a cache there is no cache section, and the settings say off.
    glint()
        .current_dir(dir.path())
        .args([
            "render",
            "spd:balls",
            "--width",
            "16",
            "--height",
            "12",
            "--quiet",
        ])
        .args(["--accel", "grid", "--grid-density", "2", "--stats-json"])
        .arg(&json_path)
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json_path).unwrap()).unwrap();
    assert_eq!(v["settings"]["shadow_cache"], "off");
    assert!(v.get("shadow_cache").is_none());
    assert!(v["grid"]["cells"].as_u64().unwrap() >= 1);
    glint()
        .current_dir(dir.path())
        .args([
            "render",
            "spd:balls",
            "--width",
            "32",
            "--height",
            "24",
            "--stats",
        ])
        .args(["--accel", "grid", "--shadow-cache", "object"])
        .assert()
        .success()
        .stdout(
            predicate::str::contains("shadow cache object")
                .and(predicate::str::contains("object tests"))
                .and(predicate::str::contains("cells visited"))
                .and(predicate::str::contains("mailbox skips")),
        );
}

#[test]
fn options_that_do_not_fit_the_scheme_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (args, says) in [
        (&["--shadow-cache", "voxel"][..], "--accel grid"),
        (&["--grid-res", "8"][..], "--accel grid"),
        (
            &["--accel", "bvh", "--grid-density", "3"][..],
            "--accel grid",
        ),
        (
            &["--accel", "grid", "--grid-res", "4,0,4"][..],
            "grid resolution",
        ),
        (&["--accel", "grid", "--grid-density=-1"][..], "positive"),
        (&["--shadow-cache", "last"][..], "off, object or voxel"),
        (&["--accel", "octree"][..], "bvh, list, slabs, grid"),
    ] {
        glint()
            .current_dir(dir.path())
            .arg("render")
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(says));
        assert!(!dir.path().join("glint.png").exists(), "{args:?}");
    }
}

/// A glint-extension scene: one polyhedron (the unit cube as six planes).
fn polyhedron_scene() -> String {
    format!("{VIEW}l 2 3 4\nph 6\n1 0 0 1\n-1 0 0 1\n0 1 0 1\n0 -1 0 1\n0 0 1 1\n0 0 -1 1\n")
}

#[test]
fn triangle_test_is_chosen_and_reported() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(
        dir.path(),
        "tri.nff",
        &format!("{VIEW}l 0 0 5\np 3 -1 -1 0 1 -1 0 0 1 0\n"),
    );
    let mut eye_hits = Vec::new();
    for test in ["badouel", "moller", "snyder-barr"] {
        let json = dir.path().join(format!("{test}.json"));
        glint()
            .args(["render", "-q", &scene, "--triangle-test", test, "-o"])
            .arg(dir.path().join(format!("{test}.png")))
            .arg("--stats-json")
            .arg(&json)
            .assert()
            .success();
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        assert_eq!(v["settings"]["triangle_test"], test);
        assert!(v["tests"]["triangle"].as_u64().unwrap() > 0);
        eye_hits.push(v["rays"]["eye_hit"].as_u64().unwrap());
    }
    assert!(eye_hits[0] > 0 && eye_hits.iter().all(|&h| h == eye_hits[0]));
    glint()
        .args(["render", &scene, "--triangle-test", "plucker"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("badouel, moller or snyder-barr"));
}

#[test]
fn polyhedra_render_and_are_counted() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(dir.path(), "cube.nff", &polyhedron_scene());
    let json = dir.path().join("cube.json");
    glint()
        .args(["render", "-q", &scene, "-o"])
        .arg(dir.path().join("cube.png"))
        .arg("--stats-json")
        .arg(&json)
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(v["primitives"]["polyhedron"], 1);
    assert_eq!(v["primitives"]["total"], 1);
    assert!(v["tests"]["polyhedron"].as_u64().unwrap() > 0);
    assert!(v["rays"]["eye_hit"].as_u64().unwrap() > 0);
    glint()
        .args(["info", &scene])
        .assert()
        .success()
        .stdout(predicate::str::contains("1 polyhedra"));
}

#[test]
fn strict_refuses_the_polyhedron_extension_with_its_position() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(dir.path(), "cube.nff", &polyhedron_scene());
    let out = dir.path().join("cube.png");
    for command in ["render", "info", "bench"] {
        glint()
            .args([command, "--strict", &scene])
            .args(if command == "render" {
                vec!["-o", out.to_str().unwrap()]
            } else {
                vec![]
            })
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!("{scene}:9:1: ")))
            .stderr(predicate::str::contains("glint's extension 'ph'"));
    }
    assert!(!out.exists());
}

#[test]
fn slab_hierarchy_reports_its_section_and_the_same_rays_as_the_bvh() {
    let dir = tempfile::tempdir().unwrap();
    let run = |accel: &str| {
        let json_path = dir.path().join(format!("{accel}.json"));
        let out = glint()
            .current_dir(dir.path())
            .args([
                "render",
                "spd:balls",
                "--width",
                "64",
                "--height",
                "48",
                "--quiet",
            ])
            .args(["--accel", accel, "--stats", "--stats-json"])
            .arg(&json_path)
            .assert()
            .success();
        let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(&json_path).unwrap()).unwrap();
        (v, text)
    };
    let (slabs, text) = run("slabs");
    let (bvh, _) = run("bvh");
    assert_eq!(slabs["settings"]["accel"], "slabs");
    assert!(slabs["slabs"]["nodes"].as_u64().unwrap() > 0);
    assert!(slabs["slabs"]["volume_tests"].as_u64().unwrap() > 0);
    assert_eq!(slabs["tests"]["bbox"], 0);
    assert!(slabs["tests"].get("volume").is_none());
    assert_eq!(slabs["rays"], bvh["rays"]);
    assert!(text.contains("volume tests"), "{text}");
}

#[test]
fn a_bad_polyhedron_is_a_positioned_error() {
    let dir = tempfile::tempdir().unwrap();
    // The cube without its +x plane is open toward +x.
    let open = polyhedron_scene()
        .replace("1 0 0 1\n-1", "-1")
        .replace("ph 6", "ph 5");
    let scene = write(dir.path(), "open.nff", &open);
    glint()
        .args(["info", &scene])
        .assert()
        .code(2)
        .stderr(predicate::str::contains(format!("{scene}:9:1: ")))
        .stderr(predicate::str::contains("open in some direction"));
}

#[test]
fn bench_runs_the_matrix_of_schemes_that_apply() {
    let out = glint()
        .args([
            "bench",
            "spd:tetra:2",
            "--runs",
            "1",
            "--width",
            "32",
            "--height",
            "32",
        ])
        .args([
            "--accel",
            "bvh,grid,slabs,list",
            "--shadow-cache",
            "off,object,voxel",
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    for scheme in [
        "bvh",
        "bvh+object",
        "grid",
        "grid+object",
        "grid+voxel",
        "slabs+object",
        "list+object",
    ] {
        assert!(
            text.lines()
                .any(|l| l.split_whitespace().next() == Some(scheme)),
            "{scheme} missing:\n{text}"
        );
    }
    assert!(
        !text.contains("bvh+voxel") && !text.contains("slabs+voxel"),
        "{text}"
    );
    let out = glint()
        .args([
            "bench",
            "spd:tetra:1",
            "--runs",
            "1",
            "--width",
            "16",
            "--height",
            "16",
            "--json",
        ])
        .args(["--accel", "bvh,grid", "--shadow-cache", "off,voxel"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let names: Vec<&str> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["scheme"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["bvh", "grid", "grid+voxel"]);
    // Every scheme sees the same rays.
    let rays: Vec<u64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["rays"].as_u64().unwrap())
        .collect();
    assert!(rays.windows(2).all(|w| w[0] == w[1]), "{rays:?}");
}

#[test]
fn render_refuses_lists_of_schemes() {
    glint()
        .args(["render", "--accel", "bvh,grid"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("bench"));
}
