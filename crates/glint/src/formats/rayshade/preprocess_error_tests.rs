//! The preprocessor's errors and limits: every error at its file, line
//! and column; runaway expansion refused.

use super::*;

fn err_dir(files: &[(&str, &str)]) -> String {
    Dir::new(files).err("main.ray", &opts())
}

#[test]
fn include_errors() {
    let dir = Dir::new(&[("main.ray", "x\n#include  \"nope.ray\"\n"), ("sub.ray", "")]);
    let options = PreprocessOptions {
        include_dirs: vec![dir.path("inc")],
        ..opts()
    };
    assert_eq!(
        dir.err("main.ray", &options),
        "D/main.ray:2:11: cannot find include file 'nope.ray' (searched D, D/inc)"
    );
    assert_eq!(
        err_dir(&[("main.ray", "#include <sub.ray>\n"), ("sub.ray", "")]),
        "D/main.ray:1:10: cannot find include file 'sub.ray' (no -I directories to search)"
    );
    assert_eq!(
        err_dir(&[("main.ray", "#include\n")]),
        "D/main.ray:1:9: #include expects \"FILE\" or <FILE>"
    );
    assert_eq!(
        err_dir(&[
            ("main.ray", "#include \"a.ray\"\n"),
            ("a.ray", "#include \"b.ray\"\n"),
            ("b.ray", "\n#include \"a.ray\"\n"),
        ]),
        "D/b.ray:2:10: include cycle: D/a.ray -> D/b.ray -> D/a.ray"
    );
    assert_eq!(
        err_dir(&[("main.ray", "#include \"main.ray\"\n")]),
        "D/main.ray:1:10: include cycle: D/main.ray -> D/main.ray"
    );
    // A file may be included twice when it is not including itself.
    let dir = Dir::new(&[
        ("main.ray", "#include \"s.ray\"\n#include \"s.ray\"\n"),
        ("s.ray", "s\n"),
    ]);
    let p = dir.read("main.ray", &opts()).unwrap();
    assert_eq!(words(&p), ["s", "s"]);
    assert_eq!(p.files().len(), 2);

    // 64 nested includes are fine, 65 are not.
    let mut files: Vec<(String, String)> = (0..65)
        .map(|i| {
            (
                format!("f{i}.ray"),
                format!("#include \"f{}.ray\"\n", i + 1),
            )
        })
        .collect();
    files.push(("f65.ray".into(), "deep\n".into()));
    let refs: Vec<(&str, &str)> = files
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let dir = Dir::new(&refs);
    assert_eq!(
        dir.err("f0.ray", &opts()),
        "D/f64.ray:1:10: #include nested more than 64 levels deep"
    );
    let p = dir.read("f1.ray", &opts()).unwrap();
    assert_eq!(words(&p), ["deep"]);
}

#[test]
fn conditional_errors() {
    assert_eq!(pp_err("a\n  #else\n"), "t.ray:2:3: #else without #if");
    assert_eq!(pp_err("#elif 1\n"), "t.ray:1:1: #elif without #if");
    assert_eq!(pp_err("#endif\n"), "t.ray:1:1: #endif without #if");
    assert_eq!(
        pp_err("#if 1\n#else\n#else\n#endif\n"),
        "t.ray:3:1: #else after #else"
    );
    assert_eq!(
        pp_err("#if 1\n#else\n#elif 1\n#endif\n"),
        "t.ray:3:1: #elif after #else"
    );
    // Groups belong to one file: an included #endif closes nothing.
    assert_eq!(
        err_dir(&[
            ("main.ray", "#if 1\n#include \"inc.ray\"\n"),
            ("inc.ray", "\n#endif\n")
        ]),
        "D/inc.ray:2:1: #endif without #if"
    );
    assert_eq!(
        err_dir(&[
            ("main.ray", "#include \"inc.ray\"\n#endif\n"),
            ("inc.ray", "x\n#ifdef A\n#if 1\n#endif\n"),
        ]),
        "D/inc.ray:2:1: unterminated #ifdef (no #endif before the end of the file)"
    );
    assert_eq!(
        pp_err("\n #if 0\n#if 1\n#endif\n"),
        "t.ray:2:2: unterminated #if (no #endif before the end of the file)"
    );
    assert_eq!(
        pp_err("#if 1 +\n#endif\n"),
        "t.ray:1:8: expected a value at the end of the #if expression"
    );
    assert_eq!(
        pp_err("#if (2 3)\n#endif\n"),
        "t.ray:1:8: expected ')' in #if expression, found '3'"
    );
    assert_eq!(pp_err("#if\n#endif\n"), "t.ray:1:4: #if with no expression");
    assert_eq!(
        pp_err("#if defined + 1\n#endif\n"),
        "t.ray:1:5: operator 'defined' requires a macro name"
    );
    assert_eq!(
        pp_err("#define Z 0\n#if 1 / Z\n#endif\n"),
        "t.ray:2:7: division by zero in #if"
    );
    assert_eq!(
        pp_err("#define Z 0\n#if 0\n#elif 1 % (Z)\n#endif\n"),
        "t.ray:3:9: division by zero in #elif"
    );
    assert_eq!(
        pp_err("#ifdef\n#endif\n"),
        "t.ray:1:7: macro name missing after #ifdef"
    );
    assert_eq!(
        pp_err("#ifndef 3\n#endif\n"),
        "t.ray:1:9: macro names must be identifiers, found '3'"
    );
}

#[test]
fn macro_errors_and_warnings() {
    assert_eq!(
        pp_err("#define F(a,b) a\nx F(1)\n"),
        "t.ray:2:3: macro 'F' takes 2 arguments, but 1 was given"
    );
    assert_eq!(
        pp_err("#define N() n\nN() N(1)\n"),
        "t.ray:2:5: macro 'N' takes 0 arguments, but 1 was given"
    );
    assert_eq!(
        pp_err("#define F(a) a\n\n  F(1,\n(2)\n"),
        "t.ray:3:3: unterminated argument list invoking macro 'F'"
    );
    // An invocation cannot run on past the end of an included file.
    assert_eq!(
        err_dir(&[
            ("main.ray", "#define F(a) a\n#include \"inc.ray\"\n)\n"),
            ("inc.ray", "\n F(x"),
        ]),
        "D/inc.ray:2:2: unterminated argument list invoking macro 'F'"
    );
    assert_eq!(
        err_dir(&[
            ("main.ray", "#include \"inc.ray\"\n"),
            ("inc.ray", "a\n  b /* open\n c")
        ]),
        "D/inc.ray:2:5: unterminated comment"
    );
    assert_eq!(
        pp_err("#if 0\n/* x\n#endif\n"),
        "t.ray:2:1: unterminated comment"
    );
    assert_eq!(
        pp_err("#define X 1 /* x\n"),
        "t.ray:1:13: unterminated comment"
    );
    assert_eq!(
        pp_err("#if 1\n  # error Bad  thing  here\n#endif\n"),
        "t.ray:2:3: #error Bad thing here"
    );
    assert_eq!(
        pp_err("x\n#frobnicate x\n"),
        "t.ray:2:2: unknown directive '#frobnicate'"
    );
    assert_eq!(
        pp_err("#define\n"),
        "t.ray:1:8: macro name missing after #define"
    );
    assert_eq!(
        pp_err("#define F(a, a) a\n"),
        "t.ray:1:14: duplicate macro parameter 'a'"
    );
    assert_eq!(
        pp_err("#define defined 1\n"),
        "t.ray:1:9: 'defined' cannot be used as a macro name"
    );

    let p = pp("#define A 1\n#define A 1\n#define A  1\n#define A 2\n#define F(x) x\n#define F(y) y\n#pragma once\n#warning careful\n#undef A\n#undef A\nA\n");
    assert_eq!(
        p.warnings(),
        [
            "t.ray:4:9: warning: macro 'A' redefined (previous definition at t.ray:3:9)",
            "t.ray:6:9: warning: macro 'F' redefined (previous definition at t.ray:5:9)",
            "t.ray:8:1: warning: #warning careful",
        ]
    );
    assert_eq!(words(&p), ["A"]);
    let p = pp("#if 1\n#endif junk\n#ifdef A B\n#endif\n");
    assert_eq!(
        p.warnings(),
        [
            "t.ray:2:8: warning: extra tokens at the end of the #endif directive",
            "t.ray:3:10: warning: extra tokens at the end of the #ifdef directive",
        ]
    );
}

fn with_limits(text: &str, limits: Limits) -> Result<Preprocessed, String> {
    let input = Input::Text {
        text,
        name: "t.ray",
        dir: Path::new("."),
    };
    run(input, &opts(), limits).map_err(|e| e.to_string())
}

#[test]
fn runaway_expansion_is_refused() {
    // Each A(i) is two A(i-1): A40 would be 2^40 tokens.
    let mut text: String = "#define A0 x\n".into();
    for i in 1..=40 {
        text += &format!("#define A{i} A{} A{}\n", i - 1, i - 1);
    }
    let small = Limits {
        output: 1 << 16,
        ..LIMITS
    };
    let expect = "t.ray:43:3: macro expansion too large";
    assert_eq!(
        with_limits(&format!("{text}\n  A40\n"), small).unwrap_err(),
        expect
    );
    assert!(with_limits(&format!("{text}\n  A10\n"), small).is_ok());
    // In #if nothing is written, so the token count stops it.
    let few_tokens = Limits {
        macros: pp_macros::Limits {
            tokens: 1 << 16,
            ..LIMITS.macros
        },
        ..LIMITS
    };
    let expect = "t.ray:43:5: macro expansion too large";
    assert_eq!(
        with_limits(&format!("{text}\n#if A40\n#endif\n"), few_tokens).unwrap_err(),
        expect
    );
    // Exponential arguments: each level doubles its argument.
    let args = format!("#define D(x) x x\n{}1{}\n", "D(".repeat(40), ")".repeat(40));
    let few_list = Limits {
        macros: pp_macros::Limits {
            list: 1 << 12,
            ..LIMITS.macros
        },
        ..LIMITS
    };
    // It stops at the `D` (the 28th) whose argument grew past the list limit.
    assert_eq!(
        with_limits(&args, few_list).unwrap_err(),
        "t.ray:2:55: macro expansion too large"
    );
    // Repeated includes are bounded too.
    let dir = Dir::new(&[
        ("main.ray", "#include \"a.ray\"\n"),
        ("a.ray", &"#include \"b.ray\"\n".repeat(8)),
        ("b.ray", &"#include \"c.ray\"\n".repeat(8)),
        ("c.ray", &"#include \"d.ray\"\n".repeat(8)),
        ("d.ray", &"#include \"e.ray\"\n".repeat(8)),
        ("e.ray", &"0123456789\n".repeat(100)),
    ]);
    let input = Input::File(&dir.path("main.ray"));
    let message = run(input, &opts(), small).unwrap_err().to_string();
    assert!(
        message.ends_with(": preprocessed text too large (a file included too often?)"),
        "{message}"
    );
}

#[test]
fn expansion_nesting_is_limited_to_1000() {
    // A chain of macros, each naming the next: 1000 deep is the limit.
    let mut text = String::from("#define M0 end\n");
    for i in 1..=1000 {
        text += &format!("#define M{i} M{}\n", i - 1);
    }
    assert_eq!(words(&pp(&format!("{text}M999\n"))), ["end"]);
    assert_eq!(
        pp_err(&format!("{text}M1000\n")),
        "t.ray:1002:1: macro expansion too large"
    );
    // Arguments nested in arguments.
    let nested = |n: usize| format!("#define F(x) x\n {}1{}\n", "F(".repeat(n), ")".repeat(n));
    assert_eq!(words(&pp(&nested(1000))), ["1"]);
    // Past the limit only the limit stops it: expansion does not recurse,
    // so deep nesting needs no stack (this thread has 2 MiB).
    let deep = Limits {
        macros: pp_macros::Limits {
            nesting: 1 << 20,
            ..LIMITS.macros
        },
        ..LIMITS
    };
    assert_eq!(
        with_limits(&nested(3000), deep).map(|p| p.text),
        Ok("\n 1\n".to_string())
    );
    // The limit is met inside the arguments, at the innermost `F`.
    assert_eq!(
        pp_err(&nested(1001)),
        "t.ray:2:2002: macro expansion too large"
    );
}
