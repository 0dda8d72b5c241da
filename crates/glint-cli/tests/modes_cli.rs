//! `glint render --mode`, `--crop` and `--checkpoint/--resume` as a user
//! meets them: statistics, byte-for-byte crops, a render killed with
//! SIGKILL and resumed, and the checkpoints that must be refused.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// Width, height and RGB bytes of a binary PPM.
fn read_ppm(path: &Path) -> (usize, usize, Vec<u8>) {
    let bytes = std::fs::read(path).unwrap();
    let text = String::from_utf8_lossy(&bytes[..20.min(bytes.len())]).into_owned();
    let fields: Vec<&str> = text.split_whitespace().take(4).collect();
    assert_eq!(fields[0], "P6");
    let (w, h): (usize, usize) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let pixels = bytes[bytes.len() - w * h * 3..].to_vec();
    (w, h, pixels)
}

fn stats(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn stats_show_the_mode_and_what_it_did_not_trace() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("s.json");
    let run = |mode: &str| {
        let out = glint()
            .args(["render", "spd:gears:1", "--width", "40", "--height", "40"])
            .args(["--mode", mode, "--stats", "-q", "-o"])
            .arg(dir.path().join("o.png"))
            .arg("--stats-json")
            .arg(&json)
            .assert()
            .success();
        let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
        assert!(
            text.contains(&format!("settings     mode {mode},")),
            "{text}"
        );
        stats(&json)
    };
    let full = run("full");
    assert!(full["rays"]["shadow"].as_u64().unwrap() > 0);
    let none = run("no-shadows");
    assert_eq!(none["settings"]["mode"], "no-shadows");
    assert_eq!(none["rays"]["shadow"], 0);
    assert_eq!(none["rays"]["reflect"], full["rays"]["reflect"]);
    let quick = run("quick");
    assert_eq!(
        (
            quick["rays"]["reflect"].as_u64(),
            quick["rays"]["refract"].as_u64()
        ),
        (Some(0), Some(0))
    );
    let hidden = run("hidden-line");
    assert_eq!(hidden["rays"]["eye"], 1600);
    assert!(hidden["hidden_line"]["line_pixels"].as_u64().unwrap() > 0);
    let wire = run("wireframe");
    assert_eq!(wire["rays"]["total"], 0);
    assert_eq!(wire["tests"]["bbox"], 0);
    assert!(wire["wireframe"]["segments"].as_u64().unwrap() > 0);
}

#[test]
fn an_unknown_mode_is_refused() {
    glint()
        .args(["render", "spd:gears:1", "--mode", "fast", "-o", "x.png"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("unknown render mode 'fast'"));
}

#[test]
fn a_crop_is_the_same_bytes_as_that_region_of_the_full_image() {
    let dir = tempfile::tempdir().unwrap();
    let render = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        glint()
            .args([
                "render",
                "scenes/glint.nff",
                "--width",
                "61",
                "--height",
                "47",
            ])
            .args(["--samples", "4", "--seed", "3", "-q"])
            .args(extra)
            .arg("-o")
            .arg(&out)
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
            .assert()
            .success();
        read_ppm(&out)
    };
    let (w, _, full) = render("full.ppm", &[]);
    for (x0, y0, x1, y1) in [
        (0, 0, 61, 47),
        (3, 5, 20, 22),
        (17, 30, 18, 47),
        (60, 0, 61, 1),
        (9, 9, 52, 40),
    ] {
        let crop = format!("{x0},{y0},{x1},{y1}");
        let (cw, ch, pixels) = render("crop.ppm", &["--crop", &crop]);
        assert_eq!((cw, ch), (x1 - x0, y1 - y0), "{crop}");
        let mut region = Vec::new();
        for y in y0..y1 {
            region.extend_from_slice(&full[(y * w + x0) * 3..(y * w + x1) * 3]);
        }
        assert!(pixels == region, "crop {crop} differs from the full image");
    }
}

#[test]
fn a_crop_outside_the_image_or_empty_is_refused_with_no_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.png");
    for (crop, message) in [
        ("0,0,41,10", "is not inside the 40 x 30 image"),
        ("39,29,41,31", "is not inside"),
        ("5,5,5,9", "empty crop"),
        ("1,2,3", "not a crop"),
    ] {
        glint()
            .args([
                "render",
                "spd:gears:1",
                "--width",
                "40",
                "--height",
                "30",
                "--crop",
                crop,
                "-o",
            ])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(message));
        assert!(!out.exists(), "{crop}");
    }
}

/// A render whose tiles take a while each: long enough to be killed
/// partway, short enough for a test.
fn slow_render(out: &Path) -> Vec<String> {
    let mut args: Vec<String> = [
        "render",
        "spd:gears",
        "--width",
        "256",
        "--height",
        "256",
        "--samples",
        "4",
        "-q",
    ]
    .map(String::from)
    .to_vec();
    args.push("-o".into());
    args.push(out.to_string_lossy().into_owned());
    args
}

#[test]
fn a_killed_render_resumes_to_the_identical_image() {
    let dir = tempfile::tempdir().unwrap();
    let reference = dir.path().join("reference.ppm");
    glint().args(slow_render(&reference)).assert().success();

    let out = dir.path().join("resumed.ppm");
    let checkpoint = dir.path().join("render.ck");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("glint"))
        .args(slow_render(&out))
        .args(["--threads", "1", "--checkpoint"])
        .arg(&checkpoint)
        .spawn()
        .unwrap();
    // Header 40 bytes, a 16 x 16 tile's record 3,104: wait for three.
    let start = Instant::now();
    while std::fs::metadata(&checkpoint).map_or(0, |m| m.len()) < 40 + 3 * 3104 {
        assert!(start.elapsed() < Duration::from_secs(120), "no tiles saved");
        assert!(
            child.try_wait().unwrap().is_none(),
            "finished before it was killed"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    assert!(!out.exists());
    let saved = std::fs::metadata(&checkpoint).unwrap().len();
    assert!(saved < 40 + 256 * 3104, "the render was not interrupted");

    // A copy torn in the middle of a record resumes too.
    let torn = dir.path().join("torn.ck");
    let bytes = std::fs::read(&checkpoint).unwrap();
    std::fs::write(&torn, &bytes[..40 + 3104 + 1000]).unwrap();

    let resume = |checkpoint: &PathBuf, out: &Path| {
        let json = dir.path().join("resume.json");
        glint()
            .args(slow_render(out))
            .args(["--threads", "2", "--resume", "--checkpoint"])
            .arg(checkpoint)
            .arg("--stats-json")
            .arg(&json)
            .assert()
            .success();
        assert!(
            !checkpoint.exists(),
            "the checkpoint is removed once the image is written"
        );
        stats(&json)
    };
    let s = resume(&checkpoint, &out);
    assert_eq!(
        std::fs::read(&out).unwrap(),
        std::fs::read(&reference).unwrap()
    );
    let (tiles, resumed, traced) = (
        s["checkpoint"]["tiles"].as_u64().unwrap(),
        s["checkpoint"]["from_checkpoint"].as_u64().unwrap(),
        s["checkpoint"]["traced"].as_u64().unwrap(),
    );
    assert_eq!(tiles, 256);
    assert!((3..256).contains(&resumed), "{resumed}");
    assert_eq!(resumed + traced, tiles);
    // Only the missing tiles were traced: four eye rays a pixel of them.
    assert_eq!(s["rays"]["eye"].as_u64().unwrap(), traced * 16 * 16 * 4);

    let out_torn = dir.path().join("torn.ppm");
    let s = resume(&torn, &out_torn);
    assert_eq!(
        std::fs::read(&out_torn).unwrap(),
        std::fs::read(&reference).unwrap()
    );
    assert_eq!(s["checkpoint"]["from_checkpoint"], 1);
}

/// A small render of a small scene, quietly.
const TETRA: [&str; 7] = [
    "render",
    "spd:tetra:1",
    "--width",
    "40",
    "--height",
    "30",
    "-q",
];

/// A whole checkpoint of `scene`, left behind by a render whose image could
/// not be written (a checkpoint is removed only after the image is).
fn leftover_checkpoint(dir: &Path, scene: &str) -> PathBuf {
    let checkpoint = dir.join("left.ck");
    glint()
        .args([
            "render",
            scene,
            "--width",
            "40",
            "--height",
            "30",
            "-q",
            "--checkpoint",
        ])
        .arg(&checkpoint)
        .arg("-o")
        .arg(dir.join("missing").join("x.png"))
        .assert()
        .code(1);
    assert!(checkpoint.exists());
    checkpoint
}

#[test]
fn a_complete_checkpoint_traces_nothing_again() {
    let dir = tempfile::tempdir().unwrap();
    let checkpoint = leftover_checkpoint(dir.path(), "spd:tetra:1");
    let (plain, resumed) = (dir.path().join("plain.ppm"), dir.path().join("resumed.ppm"));
    glint().args(TETRA).arg("-o").arg(&plain).assert().success();
    let json = dir.path().join("s.json");
    glint()
        .args(TETRA)
        .arg("--resume")
        .arg("--checkpoint")
        .arg(&checkpoint)
        .arg("--stats-json")
        .arg(&json)
        .arg("-o")
        .arg(&resumed)
        .assert()
        .success();
    assert_eq!(
        std::fs::read(&plain).unwrap(),
        std::fs::read(&resumed).unwrap()
    );
    let s = stats(&json);
    assert_eq!(s["rays"]["total"], 0);
    assert_eq!(s["checkpoint"]["from_checkpoint"], s["checkpoint"]["tiles"]);
}

#[test]
fn checkpoints_of_another_scene_other_settings_or_no_checkpoint_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.png");
    let checkpoint = leftover_checkpoint(dir.path(), "spd:tetra:1");
    let resume = |scene: &str, extra: &[&str], message: &str| {
        glint()
            .args([
                "render", scene, "--width", "40", "--height", "30", "-q", "--resume",
            ])
            .args(extra)
            .arg("--checkpoint")
            .arg(&checkpoint)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(message).and(predicate::str::contains("left.ck")));
        assert!(!out.exists());
        // Refused, not replaced: the file is still there to resume.
        assert!(checkpoint.exists());
    };
    resume("spd:gears:1", &[], "another scene");
    resume("spd:tetra:2", &[], "another scene");
    resume(
        "spd:tetra:1",
        &["--seed", "2", "--samples", "4"],
        "other render settings",
    );
    resume("spd:tetra:1", &["--mode", "quick"], "other render settings");
    resume(
        "spd:tetra:1",
        &["--crop", "0,0,20,20"],
        "other render settings",
    );
    resume("spd:tetra:1", &["--accel", "grid"], "other render settings");
    resume(
        "spd:tetra:1",
        &["--max-depth", "2"],
        "other render settings",
    );
    std::fs::write(
        &checkpoint,
        b"P6 not a checkpoint at all, but long enough to have a header",
    )
    .unwrap();
    resume("spd:tetra:1", &[], "not a glint checkpoint");
    let mut bytes = std::fs::read(leftover_checkpoint(dir.path(), "spd:tetra:1")).unwrap();
    bytes[15] ^= 0x40;
    std::fs::write(&checkpoint, &bytes).unwrap();
    resume("spd:tetra:1", &[], "header is corrupt");
    std::fs::write(&checkpoint, &bytes[..20]).unwrap();
    resume("spd:tetra:1", &[], "too short");
}

#[test]
fn modes_that_do_not_tile_refuse_a_checkpoint_and_resume_needs_one() {
    let dir = tempfile::tempdir().unwrap();
    for mode in ["wireframe", "hidden-line"] {
        glint()
            .args([
                "render",
                "spd:gears:1",
                "--width",
                "8",
                "--height",
                "8",
                "--mode",
                mode,
            ])
            .arg("--checkpoint")
            .arg(dir.path().join("c"))
            .arg("-o")
            .arg(dir.path().join("o.png"))
            .assert()
            .code(2)
            .stderr(predicate::str::contains("nothing to checkpoint"));
    }
    glint()
        .args(["render", "spd:gears:1", "--resume", "-o"])
        .arg(dir.path().join("o.png"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--checkpoint"));
}
