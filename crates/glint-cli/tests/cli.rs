//! The `glint` binary as a user meets it: commands, outputs, exit codes and
//! error messages.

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

/// The example scene of the README.
const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/glint.nff");

#[test]
fn ppm_output_and_size_override() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("small.ppm");
    glint()
        .args([
            "render",
            "spd:balls",
            "--width",
            "40",
            "--height",
            "30",
            "--quiet",
            "-o",
        ])
        .arg(&out)
        .assert()
        .success();
    let bytes = std::fs::read(&out).unwrap();
    assert!(bytes.starts_with(b"P6\n40 30\n255\n"));
    assert_eq!(bytes.len(), 13 + 40 * 30 * 3);
}

#[test]
fn same_image_for_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let render = |threads: &str, name: &str| {
        let out = dir.path().join(name);
        glint()
            .args([
                "render",
                "--width",
                "80",
                "--height",
                "60",
                "--samples",
                "4",
                "--threads",
                threads,
                "-o",
            ])
            .arg(&out)
            .assert()
            .success();
        std::fs::read(out).unwrap()
    };
    assert_eq!(render("1", "a.ppm"), render("2", "b.ppm"));
}

#[test]
fn scene_from_standard_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("stdin.ppm");
    let scene = format!("b 1 0 0\n{VIEW}");
    glint()
        .args(["render", "-", "-o"])
        .arg(&out)
        .write_stdin(scene)
        .assert()
        .success();
    let bytes = std::fs::read(&out).unwrap();
    // An empty scene is all background.
    let header = b"P6\n32 24\n255\n";
    assert!(bytes.starts_with(header));
    assert!(bytes[header.len()..].chunks(3).all(|p| p == [255, 0, 0]));
}

#[test]
fn with_no_scene_render_draws_the_built_in_showcase() {
    let dir = tempfile::tempdir().unwrap();
    glint()
        .current_dir(dir.path())
        .args([
            "render",
            "--width",
            "48",
            "--height",
            "30",
            "-q",
            "--stats-json",
            "s.json",
        ])
        .assert()
        .success();
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("s.json")).unwrap()).unwrap();
    assert_eq!(v["scene"], "glint:showcase");
    assert!(
        v["rays"]["refract"].as_u64().unwrap() > 0,
        "the lens refracts"
    );
    assert!(dir.path().join("glint.png").exists());
    // The same scene by name, for info.
    glint()
        .args(["info", "glint:showcase"])
        .assert()
        .success()
        .stdout(predicates::str::contains("480"));
}

#[test]
fn stats_json_has_the_schema_keys() {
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
            "--stats-json",
        ])
        .arg(&json_path)
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json_path).unwrap()).unwrap();
    for key in [
        "scene",
        "width",
        "height",
        "settings",
        "primitives",
        "rays",
        "tests",
        "time_s",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for key in [
        "accel",
        "spd",
        "max_depth",
        "threads",
        "shadow_cache",
        "samples",
    ] {
        assert!(v["settings"].get(key).is_some(), "missing settings.{key}");
    }
    for key in ["sphere", "polygon", "patch", "cone", "total"] {
        assert!(v["primitives"][key].is_u64(), "missing primitives.{key}");
    }
    for key in [
        "eye",
        "eye_hit",
        "reflect",
        "refract",
        "shadow",
        "shadow_blocked",
        "total",
    ] {
        assert!(v["rays"][key].is_u64(), "missing rays.{key}");
    }
    for key in ["sphere", "polygon", "triangle", "cone", "bbox"] {
        assert!(v["tests"][key].is_u64(), "missing tests.{key}");
    }
    for key in ["parse", "build", "trace", "write", "total"] {
        assert!(v["time_s"][key].is_f64(), "missing time_s.{key}");
    }
    assert_eq!(v["width"], 64);
    assert_eq!(v["rays"]["eye"], 64 * 48);
    assert_eq!(v["primitives"]["sphere"], 7381);
    assert_eq!(v["scene"], "spd:balls");
    assert_eq!(v["settings"]["accel"], "bvh");
    let r = &v["rays"];
    let sum = ["eye", "reflect", "refract", "shadow"]
        .iter()
        .map(|k| r[k].as_u64().unwrap())
        .sum::<u64>();
    assert_eq!(r["total"].as_u64().unwrap(), sum);
}

#[test]
fn stats_report_is_readable_and_says_what_the_json_says() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("stats.json");
    let out = glint()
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
        .arg("--stats-json")
        .arg(&json)
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    // The words of the line that starts with `label`.
    let line = |label: &str| -> Vec<String> {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(label))
            .unwrap_or_else(|| panic!("no '{label}' line in:\n{text}"));
        line.split_whitespace().map(str::to_string).collect()
    };
    let rays = &v["rays"];
    let n = |key: &str| rays[key].as_u64().unwrap().to_string();
    // 32 × 24 = 768 eye rays, and on balls every one hits (the SPD table:
    // 263,169 hits of 513² eye rays).
    assert_eq!(line("eye")[..5], ["eye", "768", "hit", "768", "(100.0"]);
    assert_eq!(line("reflection")[..2], ["reflection", &n("reflect")]);
    assert_eq!(line("refraction")[1], n("refract"));
    assert_eq!(
        line("shadow")[..4],
        ["shadow", &n("shadow"), "blocked", &n("shadow_blocked")]
    );
    assert_eq!(line("rays")[1], n("total"));
    assert!(rays["shadow"].as_u64().unwrap() > 0 && rays["reflect"].as_u64().unwrap() > 0);
    assert_eq!(line("speed").last().map(String::as_str), Some("Mrays/s"));
}

#[test]
fn info_describes_the_scene() {
    glint().args(["info", EXAMPLE]).assert().success().stdout(
        predicate::str::contains("4 spheres")
            .and(predicate::str::contains("2 polygons"))
            .and(predicate::str::contains("2 cones"))
            .and(predicate::str::contains("1 patches"))
            .and(predicate::str::contains("lights      3")),
    );
}

#[test]
fn bench_prints_a_table_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(
        dir.path(),
        "one.nff",
        &format!("{VIEW}l 0 0 5\nf 1 1 1 1 0 1 0 1\ns 0 0 0 1\n"),
    );
    glint()
        .args(["bench", "--runs", "2", &scene])
        .assert()
        .success()
        .stdout(predicate::str::contains("Mrays/s").and(predicate::str::contains("one.nff")));
    let out = glint()
        .args(["bench", "--runs", "1", "--json", &scene])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v[0]["primitives"], 1);
    assert_eq!(v[0]["trace_ms_runs"].as_array().unwrap().len(), 1);
}

/// Renders `text` as `bad.nff`: exit 2, `bad.nff:LINE:COLUMN: ` first, no image.
fn assert_rejected(text: &str, line: usize, column: usize) {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(dir.path(), "bad.nff", text);
    let out = dir.path().join("out.png");
    let assert = glint()
        .args(["render", &scene, "-o"])
        .arg(&out)
        .assert()
        .code(2);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).into_owned();
    let prefix = format!("{scene}:{line}:{column}: ");
    assert!(
        stderr.starts_with(&prefix),
        "expected '{prefix}…', got: {stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "one line per error: {stderr}");
    assert!(!out.exists(), "no output after an error");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no partial files"
    );
}

#[test]
fn bad_input_is_rejected_with_file_line_and_column() {
    assert_rejected(&format!("{VIEW}s 0 0 abc 1\n"), 8, 7);
    // A number missing at the end: the end of file, after the last newline.
    assert_rejected(&format!("{VIEW}s 0 0 0\n"), 9, 1);
    assert_rejected(&format!("{VIEW}p 2\n0 0 0\n1 0 0\n"), 8, 3);
    assert_rejected(&format!("{VIEW}p 4\n0 0 0\n1 0 0\n1 1 0\n"), 12, 1);
    assert_rejected(&format!("{VIEW}s 0 0 0 0\n"), 8, 9);
    // A degenerate polygon: at its keyword.
    assert_rejected(&format!("{VIEW}p 3\n0 0 0\n1 0 0\n2 0 0\n"), 8, 1);
    assert_rejected("s 0 0 0 1\n", 1, 1);
    assert_rejected(&format!("{VIEW}s 0 0 nan 1\n"), 8, 7);
    assert_rejected(&format!("{VIEW}s 0 0 0 inf\n"), 8, 9);
    assert_rejected(&format!("{VIEW}sphere 0 0 0 1\n"), 8, 1);
    assert_rejected(&format!("{VIEW}p 1000000000\n0 0 0\n"), 10, 1);
}

#[test]
fn lenient_mode_skips_unknown_keywords_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(
        dir.path(),
        "odd.nff",
        &format!("{VIEW}zz 1 2 3\ns 0 0 0 1\n"),
    );
    let out = dir.path().join("odd.png");
    glint()
        .args(["render", "--lenient", &scene, "-o"])
        .arg(&out)
        .assert()
        .success()
        .stderr(predicate::str::contains(":8:"));
    assert!(out.exists());
}

#[test]
fn missing_scene_file_exits_2_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    glint()
        .args(["render", "no/such/scene.nff", "-o"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("no/such/scene.nff"));
    assert!(!out.exists());
}

#[test]
fn unknown_image_extension_is_refused_before_rendering() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.gif");
    glint()
        .args(["render", "-o"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("x.gif"));
    assert!(!out.exists());
}

#[test]
fn unwritable_output_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("missing").join("x.png");
    glint()
        .args(["render", "spd:balls", "--width", "8", "--height", "8", "-o"])
        .arg(&out)
        .assert()
        .code(1)
        .stderr(predicate::str::contains("x.png"));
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

#[test]
fn gen_lists_the_databases() {
    glint().args(["gen", "--list"]).assert().success().stdout(
        predicate::str::contains("balls")
            .and(predicate::str::contains("7382"))
            .and(predicate::str::contains("sombrero")),
    );
}

/// A reference SPD file written by the original programs, from the
/// library's gzipped test data.
fn spd_reference(name: &str) -> String {
    use std::io::Read;
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../glint/tests/data/spd")
        .join(format!("{name}.nff.gz"));
    let mut text = String::new();
    flate2::read::GzDecoder::new(std::fs::File::open(&path).unwrap())
        .read_to_string(&mut text)
        .unwrap();
    text
}

#[test]
fn gen_writes_the_original_programs_text_byte_for_byte() {
    let want = spd_reference("tetra-s1");
    let stdout = glint()
        .args(["gen", "tetra", "--size", "1"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    // Compared as text so that a failure shows the lines.
    assert_eq!(String::from_utf8(stdout).unwrap(), want);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tetra.nff");
    glint()
        .args(["gen", "tetra", "--size", "1", "-o"])
        .arg(&out)
        .assert()
        .success();
    assert_eq!(std::fs::read_to_string(&out).unwrap(), want);
}

#[test]
fn gen_precise_prints_the_f32_values_in_full() {
    let view = |args: &[&str]| {
        let stdout = glint()
            .args(args)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let text = String::from_utf8(stdout).unwrap();
        text.lines()
            .find(|l| l.starts_with("from "))
            .unwrap()
            .to_string()
    };
    // tetra's eye is at (1.022846, −3.177154, −2.174512) (spd-generators.md
    // §3.6): six digits by default, as the original prints it, and every
    // digit of the f32 with --precise.
    assert_eq!(view(&["gen", "tetra"]), "from 1.02285 -3.17715 -2.17451");
    assert_eq!(
        view(&["gen", "tetra", "--precise"]),
        "from 1.022846 -3.177154 -2.174512"
    );
    glint()
        .args(["gen", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains("--precise").and(predicate::str::contains("%g")));
}

/// `--precise` text holds glint's `f32` values exactly, so rendering it is
/// rendering the database itself; the default six digits are not (they
/// round what glint computes).
#[test]
fn generated_nff_renders_like_the_database_in_memory() {
    let dir = tempfile::tempdir().unwrap();
    for (name, size) in [
        ("balls", "2"),
        ("gears", "1"),
        ("mount", "2"),
        ("rings", "1"),
        ("teapot", "2"),
        ("tetra", "2"),
        ("tree", "3"),
        ("jacks", "1"),
    ] {
        let text = glint()
            .args(["gen", name, "-s", size, "--precise"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let piped = dir.path().join(format!("{name}-piped.ppm"));
        glint()
            .args(["render", "-", "--width", "64", "--height", "64", "-o"])
            .arg(&piped)
            .write_stdin(text)
            .assert()
            .success();
        let direct = dir.path().join(format!("{name}-direct.ppm"));
        glint()
            .args([
                "render",
                &format!("spd:{name}:{size}"),
                "--width",
                "64",
                "--height",
                "64",
                "-o",
            ])
            .arg(&direct)
            .assert()
            .success();
        assert_eq!(
            std::fs::read(&piped).unwrap(),
            std::fs::read(&direct).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn gen_writes_a_file_atomically_and_tessellates() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tree.nff");
    glint()
        .args(["gen", "tree", "-s", "2", "--tessellate", "-o"])
        .arg(&out)
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).unwrap();
    let keywords: std::collections::BTreeSet<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|w| w.chars().all(|c| c.is_ascii_lowercase()))
        .collect();
    assert!(keywords.contains("pp"));
    assert!(
        !keywords.contains("s") && !keywords.contains("c"),
        "{keywords:?}"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn gen_refuses_unknown_names_and_sizes() {
    glint()
        .args(["gen", "nope"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("nope"));
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.nff");
    glint()
        .args(["gen", "balls", "-s", "99", "-o"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("99"));
    assert!(!out.exists());
    glint().args(["render", "spd:balls:x"]).assert().code(2);
}

#[test]
fn spd_sources_work_for_info_and_bench() {
    glint()
        .args(["info", "spd:tetra:2"])
        .assert()
        .success()
        .stdout(predicate::str::contains("16 polygons"));
    glint()
        .args(["bench", "--runs", "1", "spd:tetra:1"])
        .assert()
        .success()
        .stdout(predicate::str::contains("spd:tetra:1"));
}

#[test]
fn an_absurd_resolution_is_refused_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write(
        dir.path(),
        "big.nff",
        "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 100000 100000\n",
    );
    let out = dir.path().join("big.png");
    glint()
        .args(["render", &scene, "-o"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("too large"));
    assert!(!out.exists());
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
fn jitter_is_generated_from_the_command_line_and_as_a_source() {
    let text = glint()
        .args(["gen", "jitter", "-s", "2", "--scale", "0.2"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(text).unwrap();
    assert_eq!(text.lines().filter(|l| l.starts_with("l ")).count(), 15);
    assert!(text.contains("angle 145") && text.contains("resolution 645 486"));
    glint()
        .args(["info", "spd:jitter:2:0.2"])
        .assert()
        .success()
        .stdout(
            predicate::str::contains("spd:jitter:2:0.2")
                .and(predicate::str::contains("lights      15")),
        );
    glint()
        .args(["gen", "balls", "--scale", "2"])
        .assert()
        .code(2);
    glint().args(["info", "spd:balls:3:2"]).assert().code(2);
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
