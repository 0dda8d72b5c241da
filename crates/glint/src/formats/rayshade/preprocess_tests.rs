//! Tests of `preprocess.rs`.

use super::*;
use std::time::{Duration, Instant};

#[path = "preprocess_error_tests.rs"]
mod errors;

fn opts() -> PreprocessOptions {
    PreprocessOptions::default()
}

fn pp_with(text: &str, options: &PreprocessOptions) -> Preprocessed {
    match preprocess_text(text, "t.ray", Path::new("."), options) {
        Ok(p) => p,
        Err(e) => panic!("{e}"),
    }
}

fn pp(text: &str) -> Preprocessed {
    pp_with(text, &opts())
}

fn pp_err(text: &str) -> String {
    match preprocess_text(text, "t.ray", Path::new("."), &opts()) {
        Ok(p) => panic!("expected an error, got {:?}", p.text),
        Err(e) => e.to_string(),
    }
}

fn words(p: &Preprocessed) -> Vec<&str> {
    p.text.split_whitespace().collect()
}

/// Where the first occurrence of `needle` in the output came from.
fn at(p: &Preprocessed, needle: &str) -> String {
    let offset = p.text.find(needle).unwrap_or_else(|| {
        panic!("{needle:?} not in {:?}", p.text);
    });
    p.locate(offset).to_string()
}

/// Checks that every byte of copied text maps to the same character in
/// its source: `sources` gives each file's text by the name messages use.
fn check_copied(p: &Preprocessed, sources: &[(&str, &str)]) {
    for (offset, c) in p.text.char_indices() {
        if c.is_whitespace() {
            continue;
        }
        let loc = p.locate(offset);
        let Some((_, text)) = sources.iter().find(|(name, _)| *name == loc.file) else {
            panic!("{loc}: unknown file");
        };
        let line = text.split('\n').nth(loc.line - 1).unwrap_or_default();
        assert_eq!(line.chars().nth(loc.column - 1), Some(c), "at {loc}");
    }
}

struct Dir(tempfile::TempDir);

impl Dir {
    fn new(files: &[(&str, &str)]) -> Dir {
        let dir = Dir(tempfile::tempdir().unwrap());
        for (name, text) in files {
            let path = dir.path(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        }
        dir
    }

    fn path(&self, name: &str) -> PathBuf {
        self.0.path().join(name)
    }

    /// `s` with the directory's path written `D`.
    fn short(&self, s: &str) -> String {
        s.replace(&self.0.path().display().to_string(), "D")
    }

    fn read(&self, main: &str, options: &PreprocessOptions) -> Result<Preprocessed, String> {
        preprocess_file(&self.path(main), options).map_err(|e| self.short(&e.to_string()))
    }

    fn err(&self, main: &str, options: &PreprocessOptions) -> String {
        match self.read(main, options) {
            Ok(p) => panic!("expected an error, got {:?}", p.text),
            Err(e) => e,
        }
    }
}

#[test]
fn includes_look_next_to_the_including_file_then_in_include_dirs() {
    let main =
        "/* main */\n#include \"sub/a.ray\"\n#include \"lib.ray\"\n#include <lib2.ray>\nsphere m\n";
    let a = "a1\n#include \"b.ray\"\n  a2";
    let dir = Dir::new(&[
        ("scenes/main.ray", main),
        ("scenes/sub/a.ray", a),
        ("scenes/sub/b.ray", "b1\n"),
        // Decoys: a.ray's own directory comes first; <…> skips the
        // including file's directory.
        ("scenes/b.ray", "wrong\n"),
        ("scenes/lib2.ray", "wrong\n"),
        ("lib/lib.ray", "lib1\n"),
        ("lib/lib2.ray", "lib2\n"),
    ]);
    let options = PreprocessOptions {
        include_dirs: vec![dir.path("lib")],
        ..opts()
    };
    let p = dir.read("scenes/main.ray", &options).unwrap();
    assert_eq!(words(&p), ["a1", "b1", "a2", "lib1", "lib2", "sphere", "m"]);
    let loc = |needle: &str| dir.short(&at(&p, needle));
    assert_eq!(loc("a1"), "D/scenes/sub/a.ray:1:1");
    assert_eq!(loc("b1"), "D/scenes/sub/b.ray:1:1");
    assert_eq!(loc("a2"), "D/scenes/sub/a.ray:3:3");
    assert_eq!(loc("lib1"), "D/lib/lib.ray:1:1");
    assert_eq!(loc("lib2"), "D/lib/lib2.ray:1:1");
    assert_eq!(loc("sphere"), "D/scenes/main.ray:5:1");
    assert_eq!(
        p.files(),
        [
            dir.path("scenes/main.ray"),
            dir.path("scenes/sub/a.ray"),
            dir.path("scenes/sub/b.ray"),
            dir.path("lib/lib.ray"),
            dir.path("lib/lib2.ray"),
        ]
    );
    let b1 = p.text.find("b1").unwrap();
    assert_eq!(p.file_of(b1), dir.path("scenes/sub/b.ray"));
    assert_eq!(p.file_of(p.text.len()), dir.path("scenes/main.ray"));
    // a.ray has no final line end: one is added so `a2` stays apart.
    assert!(p.text.contains("  a2\n"));
    let named = |f: &str| dir.path(f).display().to_string();
    let names = [
        "scenes/main.ray",
        "scenes/sub/a.ray",
        "scenes/sub/b.ray",
        "lib/lib.ray",
        "lib/lib2.ray",
    ]
    .map(named);
    let texts = [main, a, "b1\n", "lib1\n", "lib2\n"];
    let sources: Vec<(&str, &str)> = names.iter().map(String::as_str).zip(texts).collect();
    check_copied(&p, &sources);

    // Text in memory looks in its `dir`, and is not among `files`.
    let p = preprocess_text(
        "#include \"b.ray\"\n",
        "<stdin>",
        &dir.path("scenes/sub"),
        &opts(),
    )
    .unwrap();
    assert_eq!(words(&p), ["b1"]);
    assert_eq!(p.files(), [dir.path("scenes/sub/b.ray")]);
    assert_eq!(p.file_of(p.text.len()), dir.path("scenes/sub/<stdin>"));
    assert_eq!(
        p.file_of(p.text.len()).parent(),
        Some(dir.path("scenes/sub").as_path())
    );
}

const ASHTRAY: &str = "/*
 * Painted ashtray
 * C Kolb 12/90
 * Set IMAGEFILE to image you wish to use.
 */
#ifndef IMAGEFILE
#define IMAGEFILE /usr/u/utah/img/mandrill.rle
#endif

report verbose

#include \"ashtray.def.ray\"

surface white ambient .1 .1 .1 diffuse .6 .6 .6 specular .4 .4 .4
plane white 0 0 -3  0 0 1
object ashtray
\ttexture image IMAGEFILE map planar
\t\tscale 10 10 1 translate -5 -5 0

light 1. directional -.5 -1 1.9
background .1 .3 .8
eyep 5. -15 13.
screen 256 256
";

const ASHTRAY_DEF: &str = "/*
 * Ashtray object
 * C. Kolb 11/1990
 *
 * $Id: ashtray.def.ray,v 4.0 91/07/17 14:25:26 kolb Exp Locker: kolb $
 */
name indent_proto grid 3 2 1
\tcylinder  0.5  0 -1.2 0  0 1.2 0
\t\tdisc .5 0 -1.2 0 0 -1 0
end
name ashtray difference
\tbox -4 -4 0 4 4 2
\tobject indent_proto translate 0 0 1.5
end
";

const PLANET: &str = "/*
 * \"planet\" input file to demonstrate fbm texture and use of cpp
 * C. Kolb
 */
#define EXPAND(x)\tscale x x x

#define LACUNARITY\t2.
#define OCTAVES\t\t6

screen 256 256
light 1.0 0.9 0.8 directional 1. -1. 1.
eyep 0. -4. 0.
sphere  ambient .06 .05 .04
\tdiffuse .9 .85 .8
\t1.0 0 0 0
\ttexture fbm \t0.\t\t/* offset */
\t\t\t1.\t\t/* scale */
\t\t\t0.3\t\t/* h */
\t\t\tLACUNARITY\t/* lambda */
\t\t\tOCTAVES\t\t/* octaves */
\t\t\t-.2\t\t/* thresh */
\t\t\tplanet.map \t/* mapname */
\t\tEXPAND(0.7)
";

const GLASS: &str = "/*
 * Bump-mapped transparent drinking glass on checkerboard
 * C Kolb 12/90
 */
#include \"glass.def.ray\"

surface glass
\tdiffuse .08 .08 .08 specular .2 .2 .2
object glass glass /*texture bump 0.2 scale .2 .2 .2*/
";

const GLASS_DEF: &str = "/*
 * Drinking glass object.
 * C. Kolb 12/89
 */
name glass
union
\ttorus 0.95 0.06 0 0 2 0 0 1
\tdifference
\t\tlist /* outer glass */
\t\t\tcone 0.9 0 0 -0.001 1.0 0 0 2
\t\tend
\tend
end
";

#[test]
fn the_example_scenes_preprocess() {
    let dir = Dir::new(&[
        ("ashtray.ray", ASHTRAY),
        ("ashtray.def.ray", ASHTRAY_DEF),
        ("planet.ray", PLANET),
        ("glass.ray", GLASS),
        ("glass.def.ray", GLASS_DEF),
    ]);
    // `#ifndef`/`#define`/`#endif`, an absolute path as a macro, and
    // `#include "…"`.
    let p = dir.read("ashtray.ray", &opts()).unwrap();
    assert!(p
        .text
        .contains("\n\ttexture image /usr/u/utah/img/mandrill.rle map planar\n"));
    assert_eq!(dir.short(&at(&p, "/usr")), "D/ashtray.ray:17:16");
    assert_eq!(dir.short(&at(&p, "map planar")), "D/ashtray.ray:17:26");
    assert_eq!(
        dir.short(&at(&p, "name indent_proto")),
        "D/ashtray.def.ray:7:1"
    );
    assert_eq!(dir.short(&at(&p, "surface white")), "D/ashtray.ray:14:1");
    assert!(p.warnings().is_empty());
    // The way the reference pictures were made: -P "-DIMAGEFILE=...".
    let mut options = opts();
    options.add_cpp_args("-DIMAGEFILE=stand-in.rle").unwrap();
    let p = dir.read("ashtray.ray", &options).unwrap();
    assert!(p.text.contains("\ttexture image stand-in.rle map planar\n"));
    assert!(p.warnings().is_empty(), "{:?}", p.warnings());

    // A function-like macro, object-like ones, comments between numbers,
    // and `planet.map`, which no macro touches.
    let p = dir.read("planet.ray", &opts()).unwrap();
    assert!(p.text.ends_with("\t\tscale 0.7 0.7 0.7\n"), "{:?}", p.text);
    assert_eq!(dir.short(&at(&p, "scale 0.7")), "D/planet.ray:23:3");
    assert_eq!(dir.short(&at(&p, "0.7 0.7\n")), "D/planet.ray:23:3");
    assert!(p
        .text
        .contains("\n\t\t\t2.\t \n\t\t\t6\t\t \n\t\t\t-.2\t\t \n\t\t\tplanet.map \t \n"));
    assert_eq!(dir.short(&at(&p, "planet.map")), "D/planet.ray:22:4");
    assert_eq!(p.text.lines().count(), PLANET.lines().count());
    assert!(!p.text.contains("/*"));

    let p = dir.read("glass.ray", &opts()).unwrap();
    assert_eq!(dir.short(&at(&p, "torus")), "D/glass.def.ray:7:2");
    assert_eq!(dir.short(&at(&p, "surface glass")), "D/glass.ray:7:1");
    assert_eq!(
        p.text.lines().count(),
        GLASS.lines().count() + GLASS_DEF.lines().count()
    );
}

#[test]
fn command_line_defines_and_undefines() {
    let mut options = opts();
    options.define("X");
    options.define("Y=5");
    options.defines.push(("SQ(a)".into(), "((a)*(a))".into()));
    options.define("Z=7");
    options.define("EMPTY=");
    options.undefines.push("Z".into());
    let text = "#ifdef X\nx X\n#endif\n#ifdef Z\nz\n#endif\nY SQ(2) [EMPTY]\n";
    let p = pp_with(text, &options);
    assert_eq!(words(&p), ["x", "1", "5", "((2)*(2))", "[]"]);
    assert!(p.warnings().is_empty());

    // A -D redefined in the file differently is a warning.
    let p = pp_with("#define Y 6\nY\n", &options);
    assert_eq!(words(&p), ["6"]);
    assert_eq!(
        p.warnings(),
        ["t.ray:1:9: warning: macro 'Y' redefined (previous definition at <command line>:1:1)"]
    );

    let mut parsed = opts();
    parsed.add_cpp_args("-DA=1 -D B -UC -I inc -Ilib").unwrap();
    assert_eq!(
        parsed.defines,
        [("A".into(), "1".into()), ("B".into(), "1".into())]
    );
    assert_eq!(parsed.undefines, ["C"]);
    assert_eq!(
        parsed.include_dirs,
        [PathBuf::from("inc"), PathBuf::from("lib")]
    );
    assert!(opts().add_cpp_args("-O2").is_err());
    assert!(opts().add_cpp_args("-D").is_err());

    let mut bad = opts();
    bad.define("1X=2");
    let err = preprocess_text("", "t.ray", Path::new("."), &bad).unwrap_err();
    assert_eq!(err.to_string(), "-D 1X=2: macro names must be identifiers");
    assert!(matches!(err, Error::Invalid(_)));
}

#[test]
fn if_arithmetic_and_defined() {
    let text = "#define A 3
#define B (A * 2)
#if B == 6 && defined A && !defined(C) && (1 ? 0x10 : 0) == 16 && -1 < 0 && (7 % 4) << 1 == 6
yes1
#endif
#if UNDEFINED_NAME || 0
no1
#endif
#if defined A + defined B == 2 && defined ( B )
yes2
#endif
#if 0 && 1 / 0
no2
#else
yes3
#endif
";
    assert_eq!(words(&pp(text)), ["yes1", "yes2", "yes3"]);
}

#[test]
fn nested_conditionals_with_elif() {
    let text = "#if N == 1
one
#elif N == 2
two
#  if defined(INNER)
inner
#  elif 1
notinner
#  else
never
#  endif
#elif N == 2
dup
#else
other
#endif
#if 0
#if 1
a
#else
b
#endif
#frobnicate
#if 1 / 0
#elif garbage(
#elif 1
c
#endif
#elif 1
d
#else
e
#endif
end
";
    let run = |defs: &[&str]| {
        let mut options = opts();
        for d in defs {
            options.define(d);
        }
        let p = pp_with(text, &options);
        assert_eq!(p.text.lines().count(), text.lines().count());
        words(&p).join(" ")
    };
    assert_eq!(run(&["N=1"]), "one d end");
    assert_eq!(run(&["N=2"]), "two notinner d end");
    assert_eq!(run(&["N=2", "INNER"]), "two inner d end");
    assert_eq!(run(&["N=3"]), "other d end");
    assert_eq!(run(&[]), "other d end");
}

#[test]
fn function_like_macros_take_nested_parentheses_and_commas() {
    let text = "#define F(a, b) [a|b]
#define G(x) x
F((1, 2), (3))
F( f(x, y) , G((z)) )
F(,)
F(
  multi,
  line
)
after G; G
(q) G ( r )
#define H (h)
H
";
    let p = pp(text);
    assert_eq!(
        words(&p),
        [
            "[(1,",
            "2)|(3)]",
            "[f(x,",
            "y)|(z)]",
            "[|]",
            "[multi|line]",
            "after",
            "G;",
            "q",
            "r",
            "(h)"
        ]
    );
    // Line ends inside an invocation follow its expansion.
    assert_eq!(p.text.lines().position(|l| l.starts_with("after")), Some(9));
    assert_eq!(p.text.lines().count(), text.lines().count());
    assert_eq!(at(&p, "[multi"), "t.ray:6:1");
    assert_eq!(at(&p, "after"), "t.ray:10:1");
    assert_eq!(at(&p, "G;"), "t.ray:10:7");
    assert_eq!(at(&p, "q"), "t.ray:10:10");
    assert_eq!(at(&p, "(h)"), "t.ray:13:1");
}

#[test]
fn self_referential_macros_stop() {
    let text = "#define foo foo a
foo
#define x (4 + y)
#define y (2 * x)
x y
#define f(a) a*g
#define g(a) f(a)
f(2)(9)
#define A B
#define B A
A B
#define R(n) n R(n)
R(R(1))
";
    let p = pp(text);
    let lines: Vec<&str> = p.text.lines().filter(|l| !l.is_empty()).collect();
    assert_eq!(
        lines,
        [
            "foo a",
            "(4 + (2 * x)) (2 * (4 + y))",
            "2*9*g",
            "A B",
            "1 R(1) R(1 R(1))"
        ]
    );
}

#[test]
fn stringize_and_paste() {
    let text = "#define str(s) # s
#define xstr(s) str(s)
#define INC 4
str(INC) xstr(INC) str( a  \"q\" + c ) str()
#define cat(a, b) a ## b
#define xcat(a, b) cat(a, b)
cat(x, 1) cat(, y) cat(z, ) [cat(,)] xcat(INC, 2) cat(INC, 2) cat(1, .5) cat(<, <)
#define hash_hash # ## #
#define mkstr(a) # a
#define in_between(a) mkstr(a)
#define join(c, d) in_between(c hash_hash d)
join(x, y)
#define three(a, b, c) a ## b ## c
three(p, , q) three(, , r) three(1, 2, 3)
#define both(x) x #x x ## 1
both(INC)
";
    let p = pp(text);
    let lines: Vec<&str> = p.text.lines().filter(|l| !l.is_empty()).collect();
    assert_eq!(
        lines,
        [
            "\"INC\" \"4\" \"a \\\"q\\\" + c\" \"\"",
            "x1 y z [] 42 INC2 1.5 <<",
            "\"x ## y\"",
            "pq r 123",
            "4 \"INC\" INC1",
        ]
    );
    assert_eq!(
        pp_err("#define cat(a, b) a ## b\n  cat(+, -)\n"),
        "t.ray:2:3: pasting '+' and '-' does not give a valid preprocessing token"
    );
    assert_eq!(
        pp_err("#define S(a) #b\n"),
        "t.ray:1:14: '#' is not followed by a macro parameter"
    );
    assert_eq!(
        pp_err("#define P ## a\n"),
        "t.ray:1:11: '##' cannot appear at either end of a macro expansion"
    );
}

#[test]
fn tokens_follow_c_not_rayshade() {
    let text = "#define planet world
#define e 9
#define ONE 1
planet.map 1e5 0.5e planet-e ONE.5 ONE+ONE \"planet /* x */\" 1x
";
    let p = pp(text);
    assert_eq!(
        p.text.trim(),
        "world.map 1e5 0.5e world-9 1 .5 1+1 \"planet /* x */\" 1x"
    );
    assert_eq!(at(&p, "\"planet"), "t.ray:4:44");
}

#[test]
fn comments_spanning_lines_keep_line_numbers() {
    let text = "a /* one
two
three */ b
// line comment c
#define X /* multi
   line */ 5
X d /* \"x */ \"/* e\" f
  /* one */ # define Y 7
Y
";
    let p = pp(text);
    assert_eq!(words(&p), ["a", "b", "5", "d", "\"/*", "e\"", "f", "7"]);
    assert_eq!(p.text.lines().count(), text.lines().count());
    assert_eq!(at(&p, "b"), "t.ray:3:10");
    assert_eq!(at(&p, "5"), "t.ray:7:1");
    assert_eq!(at(&p, "d"), "t.ray:7:3");
    assert_eq!(at(&p, "f"), "t.ray:7:21");
    assert_eq!(at(&p, "7"), "t.ray:9:1");
    // The space standing for a comment is at its `/`.
    assert_eq!(
        p.locate(1 + p.text.find('a').unwrap() + 1).to_string(),
        "t.ray:1:3"
    );
    check_copied(
        &pp("a /* one\ntwo */ b\n  c // d\n\"/*\"\n"),
        &[("t.ray", "a /* one\ntwo */ b\n  c // d\n\"/*\"\n")],
    );
    // Backslash-newline continues directives only.
    let p = pp("#define L 1 + \\\n  2\nL \\\nx\n");
    assert_eq!(p.text, "\n\n1 + 2 \\\nx\n");
    assert_eq!(at(&p, "x"), "t.ray:4:1");
}

#[test]
fn crlf_line_ends() {
    let text = "#define A 1\r\n#if A\r\nyes\r\n#endif\r\n#define LONG 1 + \\\r\n  2\r\nLONG\r\n/* c\r\n */ z // q\r\n";
    let p = pp(text);
    assert_eq!(p.text, "\n\nyes\r\n\n\n\n1 + 2\r\n \n z  \r\n");
    assert_eq!(at(&p, "yes"), "t.ray:3:1");
    assert_eq!(at(&p, "1 + 2"), "t.ray:7:1");
    assert_eq!(at(&p, "z"), "t.ray:9:5");
    assert_eq!(p.locate(p.text.len()).to_string(), "t.ray:10:1");
}

#[test]
fn line_directives_are_honoured() {
    let text = "a\n#line 100 \"other.ray\"\nb\n# 7 \"x.ray\" 2\nc\n#line 20\nd\n# 5 \"\"\ne\n#define N 40\n#line N\nf\n";
    let p = pp(text);
    assert_eq!(at(&p, "a"), "t.ray:1:1");
    assert_eq!(at(&p, "b"), "other.ray:100:1");
    assert_eq!(at(&p, "c"), "x.ray:7:1");
    assert_eq!(at(&p, "d"), "x.ray:20:1");
    assert_eq!(at(&p, "e"), "<stdin>:5:1");
    assert_eq!(at(&p, "f"), "<stdin>:40:1");
    assert_eq!(
        pp_err("#line 50\n\n#else\n"),
        "t.ray:51:1: #else without #if"
    );
    assert_eq!(
        pp_err("#line x\n"),
        "t.ray:1:7: 'x' is not a valid line number in #line"
    );
}

#[test]
fn offset_map_is_compact() {
    let text = "sphere 1 0 0 0\n".repeat(1000);
    let p = pp(&text);
    assert_eq!(p.text, text);
    // One run for the file, one for the end.
    assert_eq!(p.runs.len(), 2);
    assert_eq!(p.locate(15 * 999 + 7).to_string(), "t.ray:1000:8");
    let p = pp("#define X x\nX X\n");
    assert_eq!(p.text, "\nx x\n");
    assert_eq!(p.runs.len(), 6);
}

/// A small deterministic generator for the mutation test.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 16) as usize
    }
}

#[test]
fn junk_never_panics() {
    const SNIPPETS: [&str; 30] = [
        "#",
        "(",
        ")",
        ",",
        "\"",
        "/*",
        "*/",
        "//",
        "\\\n",
        "\n#if ",
        "\n#endif\n",
        "\n#else\n",
        "\n#elif 1/0\n",
        "\n#define EXPAND(x) EXPAND(x x) x\n",
        "##",
        "\n#include \"m.def.ray\"\n",
        "\n#include \"ashtray.def.ray\"\n",
        "defined",
        "EXPAND(",
        "\r",
        "é",
        "\n#line 0\n",
        "\n# 99999999999999999999\n",
        "\n#undef EXPAND\n",
        "\n#define C(a,b) a##b #a\n",
        "C(",
        "\n#ifdef\n",
        "\0",
        "<",
        "\n#include <\n",
    ];
    let dir = Dir::new(&[
        ("ashtray.def.ray", ASHTRAY_DEF),
        ("glass.def.ray", GLASS_DEF),
        ("m.def.ray", "#define M(x) x\nM((\n"),
    ]);
    let mut rng = XorShift(0x9e37_79b9_7f4a_7c15);
    let mut cases = 0;
    let mut check = |text: &str| {
        let start = Instant::now();
        let result = preprocess_text(text, "t.ray", dir.0.path(), &opts());
        if let Ok(p) = &result {
            for offset in (0..=p.text.len() + 1).step_by(7) {
                p.locate(offset);
                p.file_of(offset);
            }
        }
        assert!(start.elapsed() < Duration::from_secs(5), "slow on {text:?}");
        cases += 1;
    };
    for base in [ASHTRAY, PLANET, GLASS, ASHTRAY_DEF] {
        let chars: Vec<(usize, char)> = base.char_indices().collect();
        for &(i, _) in chars.iter().step_by(5) {
            check(&base[..i]);
        }
        for _ in 0..1000 {
            let mut text = base.to_string();
            for _ in 0..1 + rng.next() % 6 {
                let positions: Vec<usize> = text.char_indices().map(|(i, _)| i).collect();
                let at = positions
                    .get(rng.next() % positions.len().max(1))
                    .copied()
                    .unwrap_or(0);
                let snippet = SNIPPETS[rng.next() % SNIPPETS.len()];
                match rng.next() % 3 {
                    0 => text.insert_str(at, snippet),
                    1 => {
                        let end = text[at..].chars().next().map_or(at, |c| at + c.len_utf8());
                        text.replace_range(at..end, snippet);
                    }
                    _ => text.truncate(at),
                }
            }
            check(&text);
        }
    }
    assert!(cases > 4000);
}
