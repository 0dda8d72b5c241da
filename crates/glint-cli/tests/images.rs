//! Pictures in and out on the command line: every format `render` and
//! `convert` write, greyscale, 16 bits, HDR values kept, `glint stereo` and
//! `render --stereo --anaglyph`, and damaged inputs refused (exit 2, the
//! file named, no output left).

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use glint::accel::{AccelKind, AccelOptions};
use glint::formats::image::read_image;
use glint::formats::load::{load, LoadOptions};
use glint::render::stereo::Anaglyph;
use glint::render::{luminance, NoProgress, RenderSettings};
use glint::{Image, PolygonMode, PreparedScene};
use predicates::prelude::*;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// The example scene of the README.
const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/glint.nff");

/// A Rayshade scene with an eye separation.
const STEREO_RAY: &str = "eyep 0 -8 2\nlookp 0 0 0\neyesep 0.5\nscreen 40 30\nsample 1\n\
    light 1 point 0 -5 5\nsurface red diffuse 1 0.2 0\nsphere red 1 0 0 0\nsphere red 0.5 1.5 1 0\n";

/// A scene lit brightly enough for values above 1.
const BRIGHT_RAY: &str = "eyep 0 -8 2\nlookp 0 0 0\nscreen 40 30\nsample 1\n\
    light 4 point 0 -5 5\nsurface red diffuse 1 0.2 0\nsphere red 1 0 0 0\n";

/// The library's unclamped picture of the example at 48 x 36.
fn library_image() -> Image {
    library_render(EXAMPLE)
}

fn library_render(path: &str) -> Image {
    let scene = load(path, &LoadOptions::default()).unwrap().scene;
    let mut settings = RenderSettings::for_scene(&scene);
    if path == EXAMPLE {
        (settings.width, settings.height) = (48, 36);
    }
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    p.render(&settings, None, &NoProgress).unwrap().image
}

fn render(out: &Path, extra: &[&str]) {
    glint()
        .args([
            "render", EXAMPLE, "--width", "48", "--height", "36", "-q", "-o",
        ])
        .arg(out)
        .args(extra)
        .assert()
        .success();
}

#[test]
fn float_outputs_keep_the_renderers_values() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("bright.ray");
    std::fs::write(&scene, BRIGHT_RAY).unwrap();
    let want = library_render(&scene.to_string_lossy());
    let brightest = want
        .pixels
        .iter()
        .map(|p| p.max_element())
        .fold(0.0, f32::max);
    assert!(brightest > 1.5, "{brightest}");
    for ext in ["exr", "pfm"] {
        let out = dir.path().join(format!("hdr.{ext}"));
        glint()
            .arg("render")
            .arg(&scene)
            .arg("-q")
            .arg("-o")
            .arg(&out)
            .assert()
            .success();
        assert!(read_image(&out).unwrap() == want, "{ext}");
    }
    // And between the two, in both directions.
    let pfm = dir.path().join("back.pfm");
    glint()
        .args(["convert"])
        .args([dir.path().join("hdr.exr"), pfm.clone()])
        .assert()
        .success();
    assert!(read_image(&pfm).unwrap() == want);
}

#[test]
fn convert_goes_between_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("a.png");
    render(&png, &[]);
    let want = library_image().to_rgb8();
    let mut from = png.clone();
    for ext in ["rle", "ppm", "exr", "pfm", "png", "rle"] {
        let to = dir.path().join(format!("b-{ext}.{ext}"));
        glint()
            .arg("convert")
            .arg(&from)
            .arg(&to)
            .assert()
            .success();
        assert_eq!(read_image(&to).unwrap().to_rgb8(), want, "{ext}");
        from = to;
    }
    let pgm = dir.path().join("grey.pgm");
    glint()
        .arg("convert")
        .arg(&from)
        .arg(&pgm)
        .assert()
        .success();
    let grey = read_image(&pgm).unwrap();
    let lum: Vec<u8> = library_image()
        .pixels
        .iter()
        .map(|&p| {
            // What the 8-bit RLE held, then its luminance.
            let q = |v: f32| glint::render::quantize(v) as f32 / 255.0;
            glint::render::quantize(luminance(glint::Color::new(q(p.x), q(p.y), q(p.z))))
        })
        .collect();
    let got: Vec<u8> = grey.to_rgb8().chunks(3).map(|p| p[0]).collect();
    assert_eq!(got, lum);
}

#[test]
fn grey_and_sixteen_bit_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let want = library_image();
    let grey_png = dir.path().join("g.png");
    render(&grey_png, &["--grey"]);
    let g = image::open(&grey_png).unwrap();
    assert_eq!(g.color(), image::ColorType::L8);
    let lum: Vec<u8> = want
        .pixels
        .iter()
        .map(|&p| glint::render::quantize(luminance(p)))
        .collect();
    assert_eq!(g.to_luma8().into_raw(), lum);
    let pgm = dir.path().join("g.pgm");
    render(&pgm, &[]);
    assert!(std::fs::read(&pgm)
        .unwrap()
        .starts_with(b"P5\n48 36\n255\n"));
    let deep = dir.path().join("d.png");
    render(&deep, &["--bit-depth", "16"]);
    let d = image::open(&deep).unwrap();
    assert_eq!(d.color(), image::ColorType::Rgb16);
    let q16: Vec<u16> = want
        .pixels
        .iter()
        .flat_map(|p| p.to_array().map(glint::render::quantize16))
        .collect();
    assert_eq!(d.to_rgb16().into_raw(), q16);
    for ext in ["rle", "exr", "pfm"] {
        let out = dir.path().join(format!("x.{ext}"));
        glint()
            .args([
                "render",
                EXAMPLE,
                "--width",
                "8",
                "--height",
                "8",
                "-q",
                "--bit-depth",
                "16",
                "-o",
            ])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(
                "--bit-depth 16 needs .png, .ppm or .pgm",
            ));
        assert!(!out.exists());
    }
}

fn only_files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn render_stereo_writes_both_eyes_and_their_anaglyph() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.ray");
    std::fs::write(&scene, STEREO_RAY).unwrap();
    let out = dir.path().join("eye.exr");
    let ana = dir.path().join("ana.pfm");
    glint()
        .arg("render")
        .arg(&scene)
        .args(["-q", "--stereo", "-o"])
        .arg(&out)
        .arg("--anaglyph")
        .arg(&ana)
        .assert()
        .success();
    assert_eq!(
        only_files(dir.path()),
        ["ana.pfm", "eye-left.exr", "eye-right.exr", "s.ray"]
    );
    let left = read_image(&dir.path().join("eye-left.exr")).unwrap();
    let right = read_image(&dir.path().join("eye-right.exr")).unwrap();
    assert_ne!(left, right, "the eyes see different pictures");
    let combined = Anaglyph::default().combine(&left, &right).unwrap();
    assert!(read_image(&ana).unwrap() == combined);
    // `glint stereo` makes the same anaglyph from the two files.
    let again = dir.path().join("again.pfm");
    glint()
        .args(["stereo"])
        .args([
            dir.path().join("eye-left.exr"),
            dir.path().join("eye-right.exr"),
        ])
        .arg("-o")
        .arg(&again)
        .assert()
        .success();
    assert!(read_image(&again).unwrap() == combined);
    // The left eye is the camera moved left: --eye-separation 0 would be
    // refused, a wider one differs from the scene's.
    let wide = dir.path().join("wide.exr");
    glint()
        .arg("render")
        .arg(&scene)
        .args(["-q", "--stereo", "--eye-separation", "2", "-o"])
        .arg(&wide)
        .assert()
        .success();
    assert_ne!(read_image(&dir.path().join("wide-left.exr")).unwrap(), left);
    // --eye renders one of the pair, the same pixels.
    for (eye, image) in [("left", &left), ("right", &right)] {
        let one = dir.path().join(format!("one-{eye}.exr"));
        glint()
            .arg("render")
            .arg(&scene)
            .args(["-q", "--eye", eye, "-o"])
            .arg(&one)
            .assert()
            .success();
        assert!(read_image(&one).unwrap() == *image, "{eye}");
    }
}

#[test]
fn stereo_needs_a_separation_and_a_pair_of_one_size() {
    let dir = tempfile::tempdir().unwrap();
    let ana = dir.path().join("ana.png");
    glint()
        .args(["render", EXAMPLE, "-q", "--stereo", "--anaglyph"])
        .arg(&ana)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(
            "--stereo and --eye need an eye separation",
        ));
    for args in [
        vec!["--eye", "up"],
        vec!["--eye-separation", "1"],
        vec!["--eye", "left", "--stereo"],
    ] {
        glint()
            .args(["render", EXAMPLE, "-q", "-o"])
            .arg(dir.path().join("never.png"))
            .args(&args)
            .assert()
            .code(2);
    }
    glint()
        .args(["render", EXAMPLE, "-q", "--eye-separation", "0", "--stereo"])
        .assert()
        .code(2);
    let (a, b) = (dir.path().join("a.png"), dir.path().join("b.ppm"));
    render(&a, &[]);
    glint()
        .args([
            "render", EXAMPLE, "--width", "40", "--height", "36", "-q", "-o",
        ])
        .arg(&b)
        .assert()
        .success();
    glint()
        .arg("stereo")
        .args([&a, &b])
        .arg("-o")
        .arg(&ana)
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("a.png and")
                .and(predicate::str::contains("48x36 and the right eye's 40x36")),
        );
    assert!(!ana.exists());
}

#[test]
fn damaged_images_are_refused_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let mut damaged: Vec<PathBuf> = Vec::new();
    for ext in ["rle", "exr", "pfm", "ppm", "png"] {
        let good = dir.path().join(format!("good.{ext}"));
        render(&good, &[]);
        let bytes = std::fs::read(&good).unwrap();
        let cut = dir.path().join(format!("cut.{ext}"));
        std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
        damaged.push(cut);
    }
    let huge = dir.path().join("huge.rle");
    let mut header = vec![
        0x52, 0xcc, 0, 0, 0, 0, 0xff, 0x7f, 0xff, 0x7f, 2, 3, 8, 0, 0, 0,
    ];
    header.extend_from_slice(&[7, 0]);
    std::fs::write(&huge, header).unwrap();
    damaged.push(huge);
    let promise = dir.path().join("promise.ppm");
    std::fs::write(&promise, b"P6\n4000 4000\n255\n\x01\x02\x03").unwrap();
    damaged.push(promise);
    for input in damaged {
        let out = dir.path().join("out.png");
        let name = input.file_name().unwrap().to_string_lossy().into_owned();
        glint()
            .arg("convert")
            .arg(&input)
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(name.as_str()));
        assert!(!out.exists(), "{name}");
    }
}
