//! Tests of the NFF reader as a whole: the token stream across lines and
//! comments, the API (`parse`, `read_path`), the top-level loop (no view,
//! unknown keywords, lenient and strict modes) and robustness against any
//! input; and the helpers that the entity, number and object tests share.

use super::*;
use crate::math::Color;
use crate::shapes::Shape;

/// A valid view on lines 1 to 7; entities under test start on line 8.
pub(super) const VIEW: &str =
    "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 64 48\n";

pub(super) fn read(text: &str) -> NffScene {
    match parse(text, "t.nff", &NffOptions::default()) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

pub(super) fn scene(body: &str) -> Scene {
    read(&format!("{VIEW}{body}")).scene
}

/// The line, column and message of a parse that must fail.
pub(super) fn fail(text: &str) -> (usize, usize, String) {
    match parse(text, "t.nff", &NffOptions::default()) {
        Err(Error::Parse {
            file,
            line,
            column,
            message,
        }) => {
            assert_eq!(file, "t.nff");
            (line, column, message)
        }
        Err(e) => panic!("not a parse error: {e}"),
        Ok(_) => panic!("parsed: {text:?}"),
    }
}

/// Asserts that `body` after `VIEW` fails at `line:column` with a
/// message containing every one of `words`.
pub(super) fn assert_fails(body: &str, line: usize, column: usize, words: &[&str]) {
    let (l, c, message) = fail(&format!("{VIEW}{body}"));
    assert_eq!((l, c), (line, column), "{message}");
    for w in words {
        assert!(message.contains(w), "{message:?} lacks {w:?}");
    }
}

pub(super) fn only_shape(s: &Scene) -> &Shape {
    assert_eq!(s.world.len(), 1);
    &s.flat_primitives()[0].shape
}

pub(super) fn view_with(resolution: &str, angle: &str, from: &str, up: &str) -> String {
    format!("v\nfrom {from}\nat 0 0 0\nup {up}\nangle {angle}\nhither 1\nresolution {resolution}\n")
}

/// A unit cube's planes, the normals of two of them not unit length.
pub(super) const CUBE: &str = "ph 6\n1 0 0 1\n-2 0 0 2\n0 1 0 1\n0 -1 0 1\n0 0 3 3\n0 0 -1 1\n";

fn strict() -> NffOptions {
    NffOptions {
        strict: true,
        ..NffOptions::default()
    }
}

// --- good input -------------------------------------------------------

#[test]
fn a_view_alone_is_an_empty_scene_with_black_background() {
    let s = scene("");
    assert!(s.world.is_empty() && s.lights.is_empty() && s.materials.is_empty());
    assert_eq!(s.background, Color::ZERO);
    assert_eq!(s.primitive_counts().total, 0);
}

#[test]
fn cone_on_one_line_and_on_three_lines_are_the_same() {
    let one = scene("c 0 0 0 1 0 0 2 0.5\n");
    let three = scene("c\n0 0 0 1\n0 0 2 0.5\n");
    assert_eq!(one, three);
    let Shape::Cone(c) = only_shape(&one) else {
        panic!("not a cone")
    };
    assert_eq!((c.base, c.base_radius), (Vec3::ZERO, 1.0));
    assert_eq!((c.apex, c.apex_radius), (Vec3::new(0.0, 0.0, 2.0), 0.5));
    assert!(!c.inside_only);
}

#[test]
fn comments_anywhere() {
    let text = "# scene\nv # the view\nfrom 0 0 5#eye\nat 0 0 0\n# between\nup 0 1 0 angle 45 hither 1 resolution 64 48\n\
                s 1.0#x\n 2 # y\n 3 4 # radius\n# end";
    let s = read(text).scene;
    let Shape::Sphere(sp) = only_shape(&s) else {
        panic!("not a sphere")
    };
    assert_eq!((sp.center, sp.radius), (Vec3::new(1.0, 2.0, 3.0), 4.0));
}

#[test]
fn crlf_and_tabs_read_like_lf() {
    let lf = format!("{VIEW}s 1 2 3 4\n");
    let crlf = lf.replace('\n', "\r\n").replace(' ', "\t");
    assert_eq!(read(&lf).scene, read(&crlf).scene);
    // Lines still count once per CR LF.
    let (line, column, _) = fail(&format!("{VIEW}s 1 2 3 x\n").replace('\n', "\r\n"));
    assert_eq!((line, column), (8, 9));
}

#[test]
fn lenient_mode_skips_unknown_keywords_with_a_warning() {
    let text = format!("{VIEW}s 0 0 0 1\nxyz 1 2 3\n  texture 4\ns 1 1 1 1\n");
    let lenient = NffOptions {
        lenient: true,
        ..NffOptions::default()
    };
    let read = parse(&text, "t.nff", &lenient).unwrap();
    assert_eq!(read.scene.world.len(), 2);
    assert_eq!(
        read.warnings,
        [
            "t.nff:9:1: skipped unknown keyword 'xyz'",
            "t.nff:10:3: skipped unknown keyword 'texture'"
        ]
    );
    assert!(parse(&text, "t.nff", &NffOptions::default()).is_err());
    // Strict reads of good files have no warnings.
    assert!(read_ok_has_no_warnings());
}

fn read_ok_has_no_warnings() -> bool {
    read(&format!("{VIEW}s 0 0 0 1")).warnings.is_empty()
}

#[test]
fn read_path_names_the_file_as_given() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("scene.nff");
    std::fs::write(&path, format!("{VIEW}s 0 0 0 0\n")).unwrap();
    let message = read_path(&path, &NffOptions::default())
        .unwrap_err()
        .to_string();
    assert_eq!(
        message,
        format!(
            "{}:8:9: expected a non-zero sphere radius, found '0'",
            path.display()
        )
    );
    std::fs::write(&path, format!("{VIEW}s 0 0 0 1\n")).unwrap();
    let s = read_path(&path, &NffOptions::default()).unwrap().scene;
    assert_eq!(s.name, path.display().to_string());

    let missing = dir.path().join("missing.nff");
    match read_path(&missing, &NffOptions::default()) {
        Err(Error::Io { path, .. }) => assert_eq!(path, missing),
        other => panic!("{other:?}"),
    }
}

#[test]
fn latin1_bytes_in_comments_are_harmless() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("latin1.nff");
    let mut bytes = b"# \xa9 1990\n".to_vec();
    bytes.extend_from_slice(VIEW.as_bytes());
    std::fs::write(&path, bytes).unwrap();
    assert!(read_path(&path, &NffOptions::default()).is_ok());
}

// --- bad input: one test per rule -------------------------------------

#[test]
fn no_view_at_all() {
    for (text, line, column) in [("", 1, 1), ("# only a comment\n", 2, 1), ("b 0 0 0 ", 1, 9)] {
        let (l, c, message) = fail(text);
        assert_eq!((l, c), (line, column), "{text:?}");
        assert_eq!(message, "expected a view 'v', found end of file");
    }
}

#[test]
fn unknown_keyword() {
    assert_fails(
        "s 0 0 0 1\n  sphere 0 0 0 1\n",
        9,
        3,
        &["expected a keyword (v, b, l, f, s, c, p, pp), found unknown keyword 'sphere'"],
    );
    assert_fails("S 0 0 0 1\n", 8, 1, &["found unknown keyword 'S'"]);
    assert_fails("é\n", 8, 1, &["found unknown keyword 'é'"]);
    // Control characters are shown escaped, long tokens cut short.
    let (_, _, message) = fail(&format!("{VIEW}a\u{7}{}\n", "z".repeat(100)));
    assert!(
        message.ends_with(&format!("'a\\u{{7}}{}...'", "z".repeat(38))),
        "{message}"
    );
}

#[test]
fn number_where_a_keyword_belongs() {
    // One number more than a sphere takes; lenient mode cannot skip it.
    for lenient in [false, true] {
        let text = format!("{VIEW}s 0 0 0 1 2\n");
        let Err(Error::Parse {
            line,
            column,
            message,
            ..
        }) = parse(
            &text,
            "t.nff",
            &NffOptions {
                lenient,
                ..NffOptions::default()
            },
        )
        else {
            panic!("parsed")
        };
        assert_eq!((line, column), (8, 11));
        assert_eq!(
            message,
            "expected a keyword (v, b, l, f, s, c, p, pp), found '2'"
        );
    }
}

// --- glint's extension: ph -------------------------------------------

#[test]
fn strict_mode_refuses_the_extension() {
    let text = format!("{VIEW}s 0 0 0 1\n  {CUBE}");
    match parse(&text, "t.nff", &strict()) {
        Err(e) => assert_eq!(
            e.to_string(),
            "t.nff:9:3: expected a keyword (v, b, l, f, s, c, p, pp), found glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses"
        ),
        Ok(_) => panic!("strict mode read a polyhedron"),
    }
    // Strict and lenient: skipped, numbers and all, with a warning.
    let options = NffOptions {
        lenient: true,
        strict: true,
    };
    let read = parse(&text, "t.nff", &options).unwrap();
    assert_eq!(read.scene.world.len(), 1);
    assert_eq!(
        read.warnings,
        ["t.nff:9:3: skipped glint's extension 'ph' (polyhedron), which strict mode (--strict) refuses"]
    );
    // Another unknown keyword is named as such in strict mode too.
    let other = format!("{VIEW}s 0 0 0 1\n  xyz 1 2\n");
    match parse(&other, "t.nff", &strict()) {
        Err(e) => assert_eq!(
            e.to_string(),
            "t.nff:9:3: expected a keyword (v, b, l, f, s, c, p, pp), found unknown keyword 'xyz'"
        ),
        Ok(_) => panic!("strict mode read an unknown keyword"),
    }
    // Plain NFF reads the same either way.
    let plain = format!("{VIEW}s 0 0 0 1\n");
    assert_eq!(
        parse(&plain, "t.nff", &strict()).unwrap().scene,
        scene("s 0 0 0 1\n")
    );
}

/// Cuts and corrupts a scene with every entity in many ways; the reader
/// must answer each with a scene or an error, never a panic.
#[test]
fn never_panics_on_truncated_or_corrupted_input() {
    let good = format!(
        "b 0.1 0.2 0.3\n{VIEW}l 1 2 3\nl 1 2 3 0.5 0.5 0.5\nf 1 0.5 0.25 1 0 10 0.5 1.5\n\
         s 0 0 0 -1\nc 0 0 0 1 0 0 1 0.5\np 3 0 0 0 1 0 0 0 1 0\npp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n\
         ph 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 1\n# é ü\n"
    );
    assert!(parse(&good, "t.nff", &NffOptions::default()).is_ok());
    let junk = [
        "",
        "x",
        "é",
        "#",
        "\r",
        "-",
        "1e999",
        "nan",
        "0",
        "p",
        "1000000000",
        "\u{0}",
    ];
    let boundaries: Vec<usize> = (0..=good.len())
        .filter(|&i| good.is_char_boundary(i))
        .collect();
    for &cut in &boundaries {
        for j in junk {
            for (lenient, strict) in [(false, false), (true, false), (true, true)] {
                let options = NffOptions { lenient, strict };
                let text = format!("{}{j}{}", &good[..cut], &good[cut..]);
                let _ = parse(&text, "t.nff", &options);
                let _ = parse(&good[..cut], "t.nff", &options);
            }
        }
    }
}
