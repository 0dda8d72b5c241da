//! The SPD generators print the reference files byte for byte: every file
//! in `tests/data/spd` (`NAME.nff` at the default size, `NAME-s1.nff` and
//! `NAME-s2.nff` at sizes 1 and 2), generated in-process with
//! `Generator::emit_original`, must equal the reference text exactly: the
//! same `%g` numbers, spacing, lines and order (spd-generators.md §2.2–§2.4,
//! §2.11). A mismatch reports the file and its first differing line.

mod common;

use glint::spd::{self, GenOptions, OriginalNffStream};

/// The generator and size a reference file's name stands for.
fn generator_and_size(file: &str) -> (&'static spd::Generator, u32) {
    let (name, size) = match file.rsplit_once("-s") {
        Some((name, size)) => (name, size.parse().ok()),
        None => (file, None),
    };
    let generator = spd::find(name).unwrap_or_else(|| panic!("{file}: no such generator"));
    (generator, size.unwrap_or(generator.default_size))
}

fn original_text(generator: &spd::Generator, size: u32) -> Vec<u8> {
    let mut stream = OriginalNffStream::new(Vec::new());
    let options = GenOptions {
        size,
        ..GenOptions::default()
    };
    generator.emit_original(&options, &mut stream).unwrap();
    stream.finish().unwrap()
}

/// `None` when equal, else where the two texts first part: line number and
/// both lines (or which one ended first).
fn first_different_line(want: &[u8], got: &[u8]) -> Option<String> {
    if want == got {
        return None;
    }
    let mut want_lines = want.split_inclusive(|&b| b == b'\n');
    let mut got_lines = got.split_inclusive(|&b| b == b'\n');
    for number in 1.. {
        match (want_lines.next(), got_lines.next()) {
            (Some(w), Some(g)) if w == g => continue,
            (w, g) => {
                let show = |line: Option<&[u8]>| match line {
                    Some(line) => format!("{:?}", String::from_utf8_lossy(line)),
                    None => "the end of the text".to_string(),
                };
                return Some(format!(
                    "line {number}: expected {}, generated {}",
                    show(w),
                    show(g)
                ));
            }
        }
    }
    unreachable!("two different texts differ at some line")
}

#[test]
fn every_reference_file_is_generated_byte_for_byte() {
    let names = common::spd_names();
    // The 31 files of the original programs plus jacks at sizes 1 and 2.
    assert_eq!(names.len(), 33, "{names:?}");
    let mut failures = Vec::new();
    for file in &names {
        let want = std::fs::read(common::spd_dir().join(format!("{file}.nff"))).unwrap();
        let (generator, size) = generator_and_size(file);
        match first_different_line(&want, &original_text(generator, size)) {
            None => eprintln!("{file}: identical ({} bytes)", want.len()),
            Some(d) => failures.push(format!("{file} (size {size}): {d}")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} differ:\n{}",
        failures.len(),
        names.len(),
        failures.join("\n")
    );
}

#[test]
fn file_names_give_generator_and_size() {
    let (g, size) = generator_and_size("balls");
    assert_eq!((g.name, size), ("balls", 4));
    let (g, size) = generator_and_size("sombrero-s2");
    assert_eq!((g.name, size), ("sombrero", 2));
}

#[test]
fn the_first_different_line_is_reported() {
    assert_eq!(first_different_line(b"a\nb\n", b"a\nb\n"), None);
    assert_eq!(
        first_different_line(b"a\nb\nc\n", b"a\nB\nc\n").as_deref(),
        Some(r#"line 2: expected "b\n", generated "B\n""#)
    );
    // A missing final newline and a text that stops early count too.
    assert_eq!(
        first_different_line(b"a\nb\n", b"a\nb").as_deref(),
        Some(r#"line 2: expected "b\n", generated "b""#)
    );
    assert_eq!(
        first_different_line(b"a\nb\n", b"a\n").as_deref(),
        Some(r#"line 2: expected "b\n", generated the end of the text"#)
    );
}
