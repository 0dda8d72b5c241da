//! `glint gen` as a user meets it: the Standard Procedural Databases
//! written byte for byte as the original programs write them, their
//! precise form, and the jittered variants, as files and as scene sources.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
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
