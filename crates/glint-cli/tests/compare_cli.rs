//! `glint compare A B` on small pictures whose figures are worked out by
//! hand: identical images, one pixel changed, a size mismatch (exit 2),
//! the background mask, and the thresholds that make it exit 1.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use glint::formats::image::write_image;
use glint::{Color, Image};
use predicates::prelude::*;

fn glint() -> Command {
    Command::cargo_bin("glint").unwrap()
}

/// The background used below, and the 8-bit grey of the flat pictures.
const SKY: Color = Color::new(0.1, 0.3, 0.8);
const GREY: f32 = 100.0 / 255.0;

fn write(dir: &Path, name: &str, width: u32, height: u32, fill: Color) -> (PathBuf, Image) {
    let mut image = Image::new(width, height);
    image.pixels.fill(fill);
    let path = dir.join(name);
    write_image(&image, &path).unwrap();
    (path, image)
}

/// An 8×8 grey picture and a copy with pixel (5, 2) ten levels brighter in
/// each channel.
fn grey_pair(dir: &Path) -> (PathBuf, PathBuf) {
    let (a, mut image) = write(dir, "a.png", 8, 8, Color::splat(GREY));
    image.pixels[2 * 8 + 5] = Color::splat(110.0 / 255.0);
    let b = dir.join("b.png");
    write_image(&image, &b).unwrap();
    (a, b)
}

#[test]
fn identical_images_are_inf() {
    let dir = tempfile::tempdir().unwrap();
    let (a, _) = write(dir.path(), "a.png", 8, 8, Color::splat(GREY));
    let copy = dir.path().join("a.ppm");
    glint().arg("convert").arg(&a).arg(&copy).assert().success();
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&copy)
        .assert()
        .success()
        .stdout("PSNR inf dB; largest channel difference 0 of 255; 100.00 % of pixels alike\n");
    // JSON has no infinity: null.
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&copy)
        .arg("--json")
        .assert()
        .success()
        .stdout(predicate::str::contains(r#""psnr_db":null"#))
        .stdout(predicate::str::contains(r#""mse":0.0"#));
}

#[test]
fn one_changed_pixel_gives_the_psnr_worked_out_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = grey_pair(dir.path());
    // 3 channels off by 10 among 8·8·3 = 192 values: MSE = 300 / 192 =
    // 1.5625, PSNR = 10·log10(65025 / 1.5625) = 10·log10(41616) = 46.19 dB.
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .assert()
        .success()
        .stdout("PSNR 46.2 dB; largest channel difference 10 of 255; 98.44 % of pixels alike\n");
    // 4×4 blocks: the one block holding it is 10/16 = 0.625 off in each of
    // 3 channels, among 2·2·3 = 12 values: MSE = 3 · 0.390625 / 12 =
    // 0.09765625, PSNR = 10·log10(665856) = 58.23 dB.
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .args(["--downsample", "4"])
        .assert()
        .success()
        .stdout(
            "PSNR 58.2 dB after a 4×4 box downsample; largest channel difference 10 of 255; \
             98.44 % of pixels alike\n",
        );
    let out = glint()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .arg("--json")
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(out.stdout.iter().filter(|&&c| c == b'\n').count(), 1);
    assert_eq!(v["mse"], 1.5625);
    assert!((v["psnr_db"].as_f64().unwrap() - 10.0 * 41616f64.log10()).abs() < 1e-9);
    assert_eq!(v["max_difference"], 10);
    // 63 of the 64 pixels are alike (the changed one is 10 levels off).
    assert_eq!(v["alike_percent"], 100.0 * 63.0 / 64.0);
    assert_eq!(
        (v["width"].clone(), v["height"].clone()),
        (8.into(), 8.into())
    );
    assert_eq!(v["mask_agreement_percent"], serde_json::Value::Null);
}

#[test]
fn a_size_mismatch_names_both_files_and_sizes() {
    let dir = tempfile::tempdir().unwrap();
    let (a, _) = write(dir.path(), "a.png", 8, 8, Color::splat(GREY));
    let (b, _) = write(dir.path(), "wide.png", 8, 4, Color::splat(GREY));
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .assert()
        .code(2)
        .stdout("")
        .stderr(predicate::str::contains(format!(
            "{} is 8×8 but {} is 8×4",
            a.display(),
            b.display()
        )));
}

#[test]
fn background_mask_agreement_at_full_resolution() {
    let dir = tempfile::tempdir().unwrap();
    // Glint rounds .1 .3 .8 to 26 77 204, Rayshade floors it to 25 76 204:
    // both are background.
    let (a, mut image) = write(dir.path(), "a.png", 8, 8, SKY);
    image.pixels[0] = Color::ONE;
    image.pixels[63] = Color::ZERO;
    let b = dir.path().join("b.ppm");
    write_image(&image, &b).unwrap();
    // 62 of 64 pixels classified alike.
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&b)
        .args(["--background", ".1,.3,.8", "--downsample", "4"])
        .assert()
        .success()
        .stdout(predicate::str::ends_with(
            "background mask agreement 96.88 % (background: 100.00 % of A, 96.88 % of B)\n",
        ));
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&a)
        .args(["--background", "0.1,0.3,0.8", "--json"])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            r#""mask_agreement_percent":100.0"#,
        ))
        .stdout(predicate::str::contains(
            r#""background_percent":[100.0,100.0]"#,
        ));
}

#[test]
fn thresholds_exit_1_when_not_met() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = grey_pair(dir.path());
    let compare = |extra: &[&str]| {
        let mut c = glint();
        c.arg("compare").arg(&a).arg(&b).args(extra);
        c.assert()
    };
    compare(&["--min-psnr", "46"]).success();
    compare(&["--min-psnr", "46.3"])
        .code(1)
        .stdout(predicate::str::starts_with("PSNR 46.2 dB"))
        .stderr(predicate::str::contains("PSNR 46.2 dB is below 46.3 dB"));
    // The pair's one changed pixel is grey either way: masks agree for a
    // grey background; for black, pixel (5, 2) is background in neither.
    compare(&["--background", "0.392,0.392,0.392", "--min-mask", "98.5"])
        .code(1)
        .stderr(predicate::str::contains(
            "background masks agree on 98.44 %, below 98.5 %",
        ));
    compare(&["--background", "0.392,0.392,0.392", "--min-mask", "98.4"]).success();
    compare(&["--background", "0,0,0", "--min-mask", "100"]).success();
    // Both at once: both shortfalls in one message.
    compare(&[
        "--background",
        "0.392,0.392,0.392",
        "--min-mask",
        "99",
        "--min-psnr",
        "50",
    ])
    .code(1)
    .stderr(predicate::str::contains("below 50 dB; background masks"));
    // A mask threshold needs a background; a bad colour is bad input.
    compare(&["--min-mask", "50"]).code(2);
    compare(&["--background", "1,2,0"]).code(2);
    compare(&["--background", "1,1"]).code(2);
    compare(&["--downsample", "0"]).code(2);
}

#[test]
fn unreadable_input_is_exit_2_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let (a, _) = write(dir.path(), "a.png", 8, 8, SKY);
    let missing = dir.path().join("missing.png");
    glint()
        .arg("compare")
        .arg(&a)
        .arg(&missing)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("missing.png"));
}
