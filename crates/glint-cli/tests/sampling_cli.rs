//! `glint render --contrast`, `--filter`, `--no-jitter`, `--aperture`,
//! `--focal-distance` and `--rayshade-sampling` as a user meets them: what
//! each changes (counted in the statistics, or seen in the picture) and the
//! values refused.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// A 24 × 24 Rayshade scene: a sphere on a plane, 3 × 3 samples.
const SCENE: &str = "eyep 0 -6 2 lookp 0 0 0 up 0 0 1 fov 40 screen 24 24 sample 3\n\
    light 1 point 3 -4 5\n\
    plane 0 0 -1 0 0 1\n\
    sphere 1 0 0 0\n";

fn eye_rays(dir: &Path, args: &[&str]) -> u64 {
    let json = dir.join("s.json");
    glint()
        .arg("render")
        .arg(dir.join("s.ray"))
        .args(["-q", "-o"])
        .arg(dir.join("o.ppm"))
        .arg("--stats-json")
        .arg(&json)
        .args(args)
        .assert()
        .success();
    let stats: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    stats["rays"]["eye"].as_u64().unwrap()
}

fn pixels(dir: &Path) -> Vec<u8> {
    std::fs::read(dir.join("o.ppm")).unwrap()
}

#[test]
fn contrast_decides_how_many_pixels_get_all_their_samples() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.ray"), SCENE).unwrap();
    // Every pixel fully: 24 · 24 · 9.
    assert_eq!(eye_rays(dir.path(), &["--contrast", "off"]), 24 * 24 * 9);
    // Rayshade's default thresholds refine edges only; a lower threshold
    // refines more, and a threshold of 2 (never exceeded) only the
    // picture's border, on top of one first sample a pixel.
    let default = eye_rays(dir.path(), &[]);
    let low = eye_rays(dir.path(), &["--contrast", "0.01"]);
    let never = eye_rays(dir.path(), &["--contrast", "2,2,2"]);
    let border = 4 * 23;
    assert_eq!(never, 24 * 24 + border * 8);
    assert!(
        never < default && default < low && low <= 24 * 24 * 9,
        "{never} {default} {low}"
    );
}

#[test]
fn filter_jitter_and_lens_change_the_picture() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.ray"), SCENE).unwrap();
    let picture = |args: &[&str]| {
        eye_rays(dir.path(), args);
        pixels(dir.path())
    };
    let plain = picture(&[]);
    assert_eq!(
        plain,
        picture(&[]),
        "the same settings give the same picture"
    );
    for args in [
        &["--filter", "gauss"][..],
        &["--filter", "box:2"],
        &["--no-jitter"],
        &["--aperture", "0.3"],
        &["--aperture", "0.3", "--focal-distance", "3"],
    ] {
        assert_ne!(plain, picture(args), "{args:?}");
    }
    // A lens of 0 is a pinhole.
    assert_eq!(plain, picture(&["--aperture", "0"]));
}

#[test]
fn bad_sampling_values_are_refused_by_name() {
    for (args, message) in [
        (&["--contrast", "1,2"][..], "is not off nor three numbers"),
        (&["--contrast=-1,0,0"], "is not off nor three numbers"),
        (&["--filter", "tent"], "unknown filter 'tent'"),
        (&["--filter", "gauss:0"], "the filter width '0'"),
        (&["--aperture=-1"], "is not a distance of 0 or more"),
        (&["--focal-distance", "x"], "is not a distance of 0 or more"),
    ] {
        glint()
            .args(["render", "spd:tetra:1", "-o", "never.png"])
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(message));
        assert!(!Path::new("never.png").exists());
    }
}

#[test]
fn rayshade_sampling_is_one_thread_and_its_own_picture() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.ray"), SCENE).unwrap();
    let own = {
        eye_rays(dir.path(), &[]);
        pixels(dir.path())
    };
    let one = eye_rays(dir.path(), &["--rayshade-sampling", "--threads", "1"]);
    let rayshade = pixels(dir.path());
    assert_ne!(own, rayshade);
    // One stream of random numbers in one order: the thread count does
    // not matter.
    assert_eq!(
        one,
        eye_rays(dir.path(), &["--rayshade-sampling", "--threads", "2"])
    );
    assert_eq!(rayshade, pixels(dir.path()));
}

#[test]
fn rayshade_sampling_refuses_what_it_cannot_follow() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.ray"), SCENE).unwrap();
    let out = dir.path().join("never.png");
    for (args, message) in [
        (
            &["--samples", "8"][..],
            "n x n a pixel, n from 1 to 8 (1, 4, 9, ... 64 samples), not 8",
        ),
        (&["--samples", "81"], "not 81"),
        (&["--seed", "3"], "--seed does not apply"),
        (&["--spd"], "the SPD procedure shoots its own rays"),
        (&["--checkpoint", "c.ckpt"], "it cannot be checkpointed"),
    ] {
        glint()
            .arg("render")
            .arg(dir.path().join("s.ray"))
            .arg("-o")
            .arg(&out)
            .arg("--rayshade-sampling")
            .args(args)
            .current_dir(dir.path())
            .assert()
            .code(2)
            .stderr(predicate::str::contains(message));
        assert!(!out.exists(), "{args:?}");
    }
}
