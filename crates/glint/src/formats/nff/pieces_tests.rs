//! Tests of reading NFF in pieces (`pieces.rs`): the same scene as reading
//! whole, or the same error.

use super::*;
use crate::error::Error;
use crate::formats::nff::parse_whole;
use crate::spd::{self, OriginalNffStream};

/// The original generator's text of `name` at its default size.
fn spd_text(name: &str) -> String {
    let g = spd::find(name).unwrap();
    let mut stream = OriginalNffStream::new(Vec::new());
    g.emit_original(&g.default_options(), &mut stream).unwrap();
    String::from_utf8(stream.finish().unwrap()).unwrap()
}

fn whole(text: &str) -> crate::Result<NffScene> {
    parse_whole(text, "t.nff", &NffOptions::default())
}

fn in_pieces(text: &str, piece: usize) -> crate::Result<NffScene> {
    parse_in_pieces(text.as_bytes(), "t.nff", &NffOptions::default(), piece)
}

#[test]
fn every_spd_scene_reads_in_pieces_as_whole() {
    for g in spd::generators() {
        let text = spd_text(g.name);
        let expected = whole(&text).unwrap().scene;
        // Pieces of about 4 kB (all but the smallest scenes in hundreds
        // of them), each starting at an object.
        if text.len() > 40_000 {
            assert!(cuts(text.as_bytes(), 4096).len() > 10, "{}", g.name);
        }
        let got = in_pieces(&text, 4096).unwrap().scene;
        assert!(got == expected, "{}", g.name);
    }
}

#[test]
fn objects_before_any_material_take_the_default_as_in_a_whole_read() {
    // No `f` before the first pieces' objects, then one in a later piece.
    let mut text =
        String::from("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 8 8\n");
    for k in 0..200 {
        if k == 150 {
            text.push_str("f 1 0 0 1 0 0 0 1\n");
        }
        text.push_str(&format!("s {k} 0 0 0.5\n"));
    }
    let expected = whole(&text).unwrap().scene;
    assert_eq!(expected.materials.len(), 2);
    // Pieces of one line each (the first holds the view alone), and of a
    // few lines.
    for piece in [1, 64] {
        let got = in_pieces(&text, piece).unwrap().scene;
        assert!(got == expected, "pieces of {piece}");
    }
}

#[test]
fn a_bad_entity_in_a_late_piece_is_the_error_a_whole_read_gives() {
    let good = spd_text("tetra");
    let lines: Vec<&str> = good.lines().collect();
    let late = lines.len() * 9 / 10;
    let bad_texts = [
        // A number missing: the piece may read the next keyword as it.
        lines[..late].join("\n") + "\ns 1 2 3\n" + &lines[late..].join("\n"),
        // A light after the objects, and a second view.
        lines[..late].join("\n") + "\nl 1 1 1\n" + &lines[late..].join("\n"),
        lines[..late].join("\n") + "\nv\n" + &lines[late..].join("\n"),
        // A word that is no keyword.
        lines[..late].join("\n") + "\nsphere 1 2 3 4\n" + &lines[late..].join("\n"),
    ];
    for bad in &bad_texts {
        let expected = match whole(bad) {
            Err(Error::Parse {
                line,
                column,
                message,
                ..
            }) => (line, column, message),
            other => panic!("expected an error, got {other:?}"),
        };
        match in_pieces(bad, 4096) {
            Err(Error::Parse {
                line,
                column,
                message,
                ..
            }) => {
                assert_eq!((line, column, message), expected)
            }
            other => panic!("expected {expected:?}, got {other:?}"),
        }
    }
}

#[test]
fn a_late_background_is_placed_as_a_whole_read_places_it() {
    // Legal anywhere (once): a piece that meets one hands the text back
    // whole. Tetra's own, on its first line, moves near the end.
    let tetra = spd_text("tetra");
    let (first, good) = tetra.split_once('\n').unwrap();
    assert!(first.starts_with("b "));
    let at = good.len() * 9 / 10;
    let at = at + good[at..].find('\n').unwrap() + 1;
    let text = format!("{}b 0.5 0.5 0.5\n{}", &good[..at], &good[at..]);
    let expected = whole(&text).unwrap().scene;
    assert!(in_pieces(&text, 4096).unwrap().scene == expected);
}

#[test]
fn a_piece_that_is_not_utf8_has_the_text_read_whole_as_its_lossy_form() {
    // Latin-1 in a late comment: harmless, as in a whole read.
    let good = spd_text("tetra");
    let at = good.len() * 9 / 10;
    let at = at + good[at..].find('\n').unwrap() + 1;
    let mut bytes = good.as_bytes()[..at].to_vec();
    bytes.extend_from_slice(b"# caf\xe9\n");
    bytes.extend_from_slice(&good.as_bytes()[at..]);
    let expected = whole(&good).unwrap().scene;
    let got = parse_in_pieces(&bytes, "t.nff", &NffOptions::default(), 4096).unwrap();
    assert!(got.scene == expected);
}

#[test]
fn cuts_fall_at_lines_that_start_with_an_object() {
    let text = "v\nfrom 0 0 1\n# s in a comment\n  s indented\npp 3\n1 2 3\ns 1\n";
    let at = |s: &str| text.find(s).unwrap();
    assert_eq!(
        cuts(text.as_bytes(), 1),
        vec![0, at("pp 3"), at("s 1"), text.len()]
    );
    assert_eq!(cuts(text.as_bytes(), 1000), vec![0, text.len()]);
}
