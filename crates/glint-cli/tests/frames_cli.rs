//! `glint render --frame N` and `--frames A..B` on an animated Rayshade
//! scene: each frame is, byte for byte, the still scene with its transforms
//! at that frame's time (Rayshade 16), in files numbered by frame; a range
//! with a frame that cannot be drawn is refused whole.

use assert_cmd::Command;
use predicates::prelude::*;
use std::path::Path;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// A sphere moved by `time` along x and by `frame` along z; frame f starts
/// at 0.5 + 2f.
const MOVING: &str = "screen 32 24
eyep 0 -10 0 lookp 0 0 0 up 0 0 1
frames 3 starttime 0.5 framelength 2
light 1 point 0 -10 10
surface r diffuse .8 .2 .2
sphere r 1 0 0 0 translate (time - 2.5) 0 (frame * 0.5)
";

/// Frame `f` of MOVING as a still scene.
fn still(f: u32) -> String {
    let x = 0.5 + 2.0 * f as f64 - 2.5;
    let z = f as f64 * 0.5;
    MOVING
        .replace("frames 3 starttime 0.5 framelength 2\n", "")
        .replace("(time - 2.5) 0 (frame * 0.5)", &format!("{x} 0 {z}"))
}

fn render(dir: &Path, scene: &str, args: &[&str], out: &str) {
    glint()
        .current_dir(dir)
        .args(["render", scene, "-q", "-o", out])
        .args(args)
        .assert()
        .success();
}

#[test]
fn each_frame_is_the_scene_at_its_time() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("moving.ray"), MOVING).unwrap();
    render(d, "moving.ray", &["--frames", "0..2"], "m.png");
    let mut frames = Vec::new();
    for f in 0..3 {
        std::fs::write(d.join(format!("still{f}.ray")), still(f)).unwrap();
        render(d, &format!("still{f}.ray"), &[], &format!("s{f}.png"));
        let moving = std::fs::read(d.join(format!("m-00{f}.png"))).unwrap();
        assert_eq!(
            moving,
            std::fs::read(d.join(format!("s{f}.png"))).unwrap(),
            "frame {f}"
        );
        frames.push(moving);
    }
    assert!(
        frames[0] != frames[1] && frames[1] != frames[2],
        "the sphere moves"
    );
    // --frame renders one, to the name given; without either, frame 0.
    render(d, "moving.ray", &["--frame", "2"], "two.png");
    assert_eq!(std::fs::read(d.join("two.png")).unwrap(), frames[2]);
    render(d, "moving.ray", &[], "zero.png");
    assert_eq!(std::fs::read(d.join("zero.png")).unwrap(), frames[0]);
    // Frames past the scene's count are refused, naming them.
    for args in [["--frames", "1..3"], ["--frame", "3"]] {
        glint()
            .current_dir(d)
            .args(["render", "moving.ray", "-o", "late.png"])
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(
                "frame 3 is past the scene's frames (0..2",
            ));
    }
    assert!(!d.join("late.png").exists() && !d.join("late-001.png").exists());
}

#[test]
fn statistics_files_are_numbered_like_the_images() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("moving.ray"), MOVING).unwrap();
    render(
        d,
        "moving.ray",
        &["--frames", "1..2", "--stats-json", "s.json"],
        "m.png",
    );
    for f in ["001", "002"] {
        let text = std::fs::read_to_string(d.join(format!("s-{f}.json"))).unwrap();
        assert!(text.contains("\"rays\""), "{text}");
    }
}

#[test]
fn a_frame_that_cannot_be_drawn_refuses_the_whole_range() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The scale reaches zero at time 2, frame 2.
    std::fs::write(
        d.join("shrink.ray"),
        "screen 8 8\nframes 4\nsphere 1 0 0 0 scale (1 - time / 2) 1 1\n",
    )
    .unwrap();
    glint()
        .current_dir(d)
        .args(["render", "shrink.ray", "--frames", "0..3", "-o", "x.png"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("frame 2 (time 2):"));
    assert!(
        std::fs::read_dir(d).unwrap().count() == 1,
        "no frame written"
    );
}

#[test]
fn ranges_and_combinations_that_make_no_sense_are_refused() {
    for args in [
        vec!["--frames", "3..1"],
        vec!["--frames", "0-3"],
        vec!["--frames", "0..3", "--frame", "1"],
        vec!["--frames", "0..3", "--checkpoint", "c.ck"],
        vec!["--frames", "0..3", "--stereo"],
    ] {
        glint()
            .args(["render", "spd:tetra:1", "-o", "/nonexistent/x.png"])
            .args(&args)
            .assert()
            .code(2);
    }
}

#[test]
fn rendered_frames_play_back_as_one_animation_in_the_order_asked() {
    use image::AnimationDecoder;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("moving.ray"), MOVING).unwrap();
    render(d, "moving.ray", &["--frames", "0..2"], "m.png");
    glint()
        .current_dir(d)
        .args([
            "animate",
            "m-000.png",
            "m-001.png",
            "m-002.png",
            "-o",
            "a.png",
        ])
        .args(["--fps", "8", "--order", "0..2,1..0"])
        .assert()
        .success();
    let file = std::fs::File::open(d.join("a.png")).unwrap();
    let decoder = image::codecs::png::PngDecoder::new(std::io::BufReader::new(file)).unwrap();
    let frames = decoder
        .apng()
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 5);
    let stills: Vec<image::RgbImage> = (0..3)
        .map(|f| {
            image::open(d.join(format!("m-00{f}.png")))
                .unwrap()
                .to_rgb8()
        })
        .collect();
    for (played, want) in frames.iter().zip([0, 1, 2, 1, 0]) {
        let rgb = image::DynamicImage::ImageRgba8(played.buffer().clone()).to_rgb8();
        assert!(
            rgb == stills[want],
            "frame {want} played as it was rendered"
        );
        assert_eq!(played.delay().numer_denom_ms(), (125, 1));
    }
    glint()
        .current_dir(d)
        .args(["animate", "m-000.png", "m-001.png", "-o", "a.gif"])
        .assert()
        .success();
    assert!(std::fs::read(d.join("a.gif"))
        .unwrap()
        .starts_with(b"GIF89a"));
    // Frames of other sizes, a position past the frames, a format that
    // is no animation: refused, nothing written.
    render(
        d,
        "moving.ray",
        &["--width", "16", "--height", "12"],
        "small.png",
    );
    for args in [
        vec!["m-000.png", "small.png", "-o", "bad.png"],
        vec!["m-000.png", "m-001.png", "--order", "0..2", "-o", "bad.png"],
        vec!["m-000.png", "-o", "bad.mp4"],
        vec!["missing.png", "-o", "bad.png"],
    ] {
        glint()
            .current_dir(d)
            .arg("animate")
            .args(&args)
            .assert()
            .code(2);
    }
    assert!(!d.join("bad.png").exists() && !d.join("bad.mp4").exists());
}
