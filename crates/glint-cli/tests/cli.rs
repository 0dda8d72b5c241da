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
    // A Rayshade file's window and crop: the part of the picture rendered
    // (x ⌊0.25·63⌋ = 15 to ⌊0.75·63⌋ = 47, rows from the bottom ⌊0.2·47⌋ = 9
    // to ⌊0.8·47⌋ = 37, so 10..39 from the top), and the image has its size.
    let dir = tempfile::tempdir().unwrap();
    let scene = write(
        dir.path(),
        "cropped.ray",
        "screen 64 48 sample 1 sphere 1 0 0 0 crop 0.25 0.75 0.2 0.8\n",
    );
    glint()
        .args(["info", &scene])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "renders 33 x 29 pixels of it: x 15..48, y 10..39 (window and crop)",
        ));
    let out = dir.path().join("cropped.ppm");
    glint()
        .args(["render", &scene, "-q", "-o"])
        .arg(&out)
        .assert()
        .success();
    assert!(std::fs::read(&out).unwrap().starts_with(b"P6\n33 29\n"));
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
