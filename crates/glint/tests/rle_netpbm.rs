//! glint's Utah RLE against netpbm's: what glint writes, `rletopnm`
//! decodes to exactly glint's pixels, and what `pnmtorle` writes, glint
//! reads to exactly the pixels `rletopnm` gives. On rendered pictures and
//! on edge cases: 1x1, lines longer than 255 pixels (the long
//! instructions), runs of 1, 256 and more, lines of background only,
//! alpha, comments, grey. The tests need netpbm and fail, saying so,
//! without it (`.ci/run` installs it).

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use glint::accel::{AccelKind, AccelOptions};
use glint::formats::image::{decode, encode_with, ImageFormat, WriteOptions};
use glint::formats::load::{load, LoadOptions};
use glint::formats::rle::{self, Raster};
use glint::render::{NoProgress, RenderSettings};
use glint::{Image, PolygonMode, PreparedScene};

/// Runs a netpbm program on `input`, giving its standard output.
fn netpbm(program: &str, args: &[&str], input: &[u8]) -> Vec<u8> {
    let child = Command::new(program)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => panic!(
            "{program} could not be run ({e}): these tests need netpbm; `apt-get install netpbm`"
        ),
    };
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    let feeder = std::thread::spawn(move || stdin.write_all(&input));
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap().unwrap();
    assert!(
        out.status.success(),
        "{program} {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// A netpbm file's samples (8-bit, P5 or P6), as glint reads them.
fn pnm_samples(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let grey = bytes.starts_with(b"P5");
    let format = if grey {
        ImageFormat::Pgm
    } else {
        ImageFormat::Ppm
    };
    let image = decode(bytes, format, Path::new("netpbm-output")).unwrap();
    let rgb = image.to_rgb8();
    let samples = if grey {
        rgb.chunks(3).map(|p| p[0]).collect()
    } else {
        rgb
    };
    (image.width, image.height, samples)
}

/// glint writes `r`; `rletopnm` must give its pixels back (and its alpha).
fn assert_rletopnm_reads(r: &Raster, what: &str) {
    let bytes = rle::encode(r).unwrap();
    let (w, h, samples) = pnm_samples(&netpbm("rletopnm", &[], &bytes));
    assert_eq!((w, h), (r.width, r.height), "{what}");
    assert!(
        samples == r.samples,
        "{what}: rletopnm's pixels differ from glint's"
    );
    if let Some(alpha) = &r.alpha {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("alpha.pgm");
        let arg = format!("--alphaout={}", file.display());
        netpbm("rletopnm", &[&arg], &bytes);
        let (_, _, got) = pnm_samples(&std::fs::read(&file).unwrap());
        assert!(&got == alpha, "{what}: rletopnm's alpha differs");
    }
}

/// `pnmtorle` writes `pnm` (with `args`); glint must read what `rletopnm`
/// reads from the same file.
fn assert_reads_pnmtorle(pnm: &[u8], args: &[&str], what: &str) {
    let file = netpbm("pnmtorle", args, pnm);
    let r = rle::decode(&file, Path::new("pnmtorle.rle")).unwrap();
    let (w, h, samples) = pnm_samples(&netpbm("rletopnm", &[], &file));
    assert_eq!((r.width, r.height), (w, h), "{what}");
    assert!(
        r.samples == samples,
        "{what}: glint's pixels differ from rletopnm's"
    );
    assert!(
        r.comments.iter().any(|c| c.starts_with("HISTORY=")),
        "{what}: {:?}",
        r.comments
    );
}

fn netpbm_bytes(r: &Raster) -> Vec<u8> {
    let magic = if r.channels == 1 { "P5" } else { "P6" };
    let mut out = format!("{magic}\n{} {}\n255\n", r.width, r.height).into_bytes();
    out.extend_from_slice(&r.samples);
    out
}

fn edge_cases() -> Vec<(&'static str, Raster)> {
    let mut cases = vec![
        ("1x1", Raster::from_fn(1, 1, 3, |_, _, c| 60 * c + 7)),
        ("1x1 grey", Raster::from_fn(1, 1, 1, |_, _, _| 200)),
        (
            // Runs of 1 between neighbours that differ, a run of 256, one
            // of 300, and byte data longer than 255, on 700-pixel lines.
            "wide lines",
            Raster::from_fn(700, 3, 3, |x, y, c| match x {
                0..256 => 9 + c,
                256..556 => 250 - y as u8,
                _ => ((x * 7 + c as u32 * 31 + y) % 256) as u8,
            }),
        ),
        (
            "single-pixel runs",
            Raster::from_fn(41, 2, 1, |x, y, _| ((x + y) % 2 * 255) as u8),
        ),
    ];
    let mut background = Raster::from_fn(300, 260, 3, |x, y, c| {
        if y % 50 == 0 && x > 100 {
            (x % 256) as u8 ^ c
        } else {
            [12, 34, 56][c as usize]
        }
    });
    background.background = Some(vec![12, 34, 56]);
    background.comments = vec!["image_gamma=1.0".into(), "HISTORY=glint test".into()];
    cases.push(("background lines and pixels, comments", background));
    let mut alpha = Raster::from_fn(270, 4, 3, |x, y, c| {
        (x as u8).wrapping_mul(3) ^ (y as u8 + c)
    });
    alpha.alpha = Some(
        (0..270 * 4)
            .map(|i| if i % 270 < 200 { 255 } else { (i % 7) as u8 })
            .collect(),
    );
    alpha.background = Some(vec![0, 0, 0]);
    cases.push(("alpha", alpha));
    cases
}

fn rendered(scene: &str, width: u32, height: u32) -> Image {
    let scene = load(scene, &LoadOptions::default()).unwrap().scene;
    let mut settings = RenderSettings::for_scene(&scene);
    (settings.width, settings.height) = (width, height);
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    p.render(&settings, None, &NoProgress).unwrap().image
}

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/glint.nff");

#[test]
fn rletopnm_decodes_glints_files_to_glints_pixels() {
    for (what, r) in edge_cases() {
        assert_rletopnm_reads(&r, what);
    }
    for (scene, w, h) in [
        (EXAMPLE, 96, 72),
        ("spd:balls:2", 300, 200),
        ("spd:tetra:3", 64, 64),
    ] {
        let image = rendered(scene, w, h);
        for grey in [false, true] {
            let options = WriteOptions {
                grey,
                ..WriteOptions::default()
            };
            let bytes = encode_with(&image, ImageFormat::Rle, &options).unwrap();
            let pnm = netpbm("rletopnm", &[], &bytes);
            let own = if grey {
                ImageFormat::Pgm
            } else {
                ImageFormat::Ppm
            };
            let want = encode_with(&image, own, &options).unwrap();
            assert!(
                pnm == want,
                "{scene} grey={grey}: rletopnm's file differs from glint's"
            );
        }
    }
}

#[test]
fn glint_reads_pnmtorles_files_as_rletopnm_does() {
    for (what, r) in edge_cases() {
        assert_reads_pnmtorle(&netpbm_bytes(&r), &[], what);
        if r.channels == 3 {
            // Alpha from the colour (0 for black): rletopnm segfaults on
            // grey images with alpha, so colour only.
            assert_reads_pnmtorle(&netpbm_bytes(&r), &["-alpha"], what);
        }
    }
    let image = rendered(EXAMPLE, 96, 72);
    for format in [ImageFormat::Ppm, ImageFormat::Pgm] {
        let pnm = encode_with(&image, format, &WriteOptions::default()).unwrap();
        assert_reads_pnmtorle(&pnm, &[], "rendered");
    }
}
