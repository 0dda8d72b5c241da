//! The parser's diagnostics, each with its exact position: syntax errors,
//! undefined names, expression and transform errors, absurd sizes, CSG
//! operand counts, degenerate primitives (warnings), nesting limits.

use super::tests::{error, read, scene, warnings};
use crate::scene::{CsgOp, Node};
use crate::shapes::Shape;

#[test]
fn syntax_errors_name_the_position_and_what_was_expected() {
    assert_eq!(
        error("sphere 1 0 0\n"),
        "t.ray:2:1: expected a number (sphere centre z), found end of input"
    );
    assert_eq!(
        error("\n  sphere 1 0 0 x"),
        "t.ray:2:16: expected a number (sphere centre z), found 'x'"
    );
    assert_eq!(error("fov 40 @"), "t.ray:1:8: illegal character '@'");
    assert_eq!(
        error("samples 3"),
        "t.ray:1:1: expected a statement, found 'samples'"
    );
    assert_eq!(error("end"), "t.ray:1:1: 'end' without a block to end");
    assert_eq!(
        error("list sphere 1 0 0 0"),
        "t.ray:1:20: expected 'end' to close the block, found end of input"
    );
    assert_eq!(error("list light 1 point 0 0 0 end"), "t.ray:1:6: expected an object, 'surface', 'applysurf', 'name' or 'end' (only these are allowed inside a block), found keyword 'light'");
    assert_eq!(
        error("sphere - x 0 0 0"),
        "t.ray:1:10: expected a number after the sign (sphere radius), found 'x'"
    );
    assert_eq!(error("/* open\n"), "t.ray:1:1: unterminated comment");
    assert_eq!(
        error("box sphere"),
        "t.ray:1:5: expected the box's numbers or its surface, found keyword 'sphere'"
    );
}

#[test]
fn undefined_names_are_errors_at_the_name() {
    assert_eq!(
        error("sphere red 1 0 0 0"),
        "t.ray:1:8: undefined surface 'red'"
    );
    assert_eq!(error("object ball"), "t.ray:1:8: undefined object 'ball'");
    assert_eq!(
        error("sphere (r) 0 0 0"),
        "t.ray:1:9: undefined variable 'r'"
    );
    assert_eq!(
        error("define a 1\ndefine a 2"),
        "t.ray:2:8: variable 'a' is already defined (symbol redefined)"
    );
    assert_eq!(
        error("define pi 3"),
        "t.ray:1:8: 'pi' is predefined and cannot be redefined"
    );
}

#[test]
fn expression_errors_point_at_the_operator() {
    assert_eq!(
        error("sphere (1 / 0) 0 0 0"),
        "t.ray:1:11: division by zero"
    );
    assert_eq!(
        error("sphere (5 % 0.3) 0 0 0"),
        "t.ray:1:11: remainder by zero ('%' with a divisor that truncates to 0)"
    );
    assert_eq!(
        error("sphere (sqrt(-1)) 0 0 0"),
        "t.ray:1:9: the result is not a finite number"
    );
    assert_eq!(
        error("sphere (time) 0 0 0"),
        "t.ray:1:8: illegal expression use: sphere radius cannot vary with time (only transformations and define can)"
    );
    assert_eq!(
        error("define t (2 * time)\nlight (t) point 0 0 0"),
        "t.ray:2:7: illegal expression use: light intensity cannot vary with time (only transformations and define can)"
    );
    // `(x-1)` is one identifier.
    assert_eq!(
        error("define x 2\nsphere (x-1) 0 0 0"),
        "t.ray:2:9: undefined variable 'x-1'"
    );
    let s = scene("define x 2\nsphere (x - 1) 0 0 0\nsphere (-2^2 + 5) 1 0 0");
    match (&s.world[0], &s.world[1]) {
        (Node::Primitive(a), Node::Primitive(b)) => match (&a.shape, &b.shape) {
            (Shape::Sphere(a), Shape::Sphere(b)) => {
                assert_eq!(a.radius, 1.0);
                assert_eq!(b.radius, 1.0);
            }
            _ => panic!(),
        },
        _ => panic!(),
    }
}

#[test]
fn transform_errors_are_at_their_keyword() {
    assert_eq!(
        error("sphere 1 0 0 0\n scale 1 0 1"),
        "t.ray:2:2: a scale factor of zero (within 1e-5) is not allowed"
    );
    assert_eq!(
        error("sphere 1 0 0 0 transform 1 0 0 0 1 0 1 1 0"),
        "t.ray:1:16: transform is not allowed: a singular transform (it has no inverse)"
    );
    assert!(warnings("sphere 1 0 0 0 rotate 0 0 0 30")[0]
        .starts_with("t.ray:1:16: warning: rotation about a zero axis"));
}

#[test]
fn absurd_sizes_are_refused() {
    assert_eq!(
        error("grid 1024 1024 17 sphere 1 0 0 0 end"),
        "t.ray:1:1: a grid of 1024 x 1024 x 17 voxels is more than 16777216"
    );
    assert_eq!(
        error("grid 2 0 2 sphere 1 0 0 0 end"),
        "t.ray:1:8: grid ny must be at least 1, not 0"
    );
    assert_eq!(
        error("screen 0 10"),
        "t.ray:1:8: the screen width must be 1 to 65536 pixels, not 0"
    );
    assert_eq!(
        error("screen 10 65537"),
        "t.ray:1:11: the screen height must be 1 to 65536 pixels, not 65537"
    );
    assert_eq!(error("sample 9"), "t.ray:1:1: sample must be 1 to 8, not 9");
    assert_eq!(error("sample 0"), "t.ray:1:1: sample must be 1 to 8, not 0");
    assert_eq!(
        error("light 1 area 0 0 0 1 0 0 1000 0 1 0 1000"),
        "t.ray:1:26: an area light of 1000 x 1000 cells is more than 65536 lights"
    );
    // -1 means "not set" (5.1).
    let s = scene("screen -1 -1 sample -1 sphere 1 0 0 0");
    assert_eq!(
        (s.camera.width, s.camera.height, s.options.samples),
        (512, 512, None)
    );
}

#[test]
fn csg_needs_exactly_two_objects() {
    assert_eq!(
        error("union sphere 1 0 0 0 end"),
        "t.ray:1:22: union needs exactly two objects, found 1 object"
    );
    assert_eq!(
        error("difference\n sphere 1 0 0 0\n sphere 1 1 0 0\n sphere 1 2 0 0\nend"),
        "t.ray:5:1: difference needs exactly two objects, found 3 objects"
    );
    // Surfaces and names do not count; a dropped primitive does not either.
    let s = scene("intersect surface a diffuse 1 0 0 sphere a 1 0 0 0 name n box 0 0 0 1 1 1 box 0 0 0 1 1 1 end");
    match &s.world[0] {
        Node::Csg(c) => {
            assert_eq!(c.op, CsgOp::Intersection);
            assert!(
                matches!(&c.operands[1], Node::Primitive(p) if matches!(p.shape, Shape::AxisBox(_)))
            );
        }
        n => panic!("{n:?}"),
    }
    assert_eq!(
        error("union sphere 1 0 0 0 sphere 0 0 0 0 end"),
        "t.ray:1:37: union needs exactly two objects, found 1 object"
    );
    // One advisory per read for open operands.
    let w = warnings(
        "union plane 0 0 0 0 0 1 sphere 1 0 0 0 end union disc 1 0 0 0 0 0 1 sphere 1 0 0 0 end",
    );
    assert_eq!(w.len(), 1);
    assert!(
        w[0].starts_with("t.ray:1:1: warning: union with an open primitive"),
        "{}",
        w[0]
    );
    assert!(warnings("report quiet union plane 0 0 0 0 0 1 sphere 1 0 0 0 end").is_empty());
    // Which operands are open: each kind alone beside a sphere.
    for (operand, open) in [
        ("sphere 1 3 0 0", false),
        ("box 0 0 0 1 1 1", false),
        ("torus 1 0.2 0 0 0 0 0 1", false),
        ("blob 0.5 1 1 0 0 0", false),
        ("cylinder 1 0 0 0 0 0 1", true),
        ("cone 1 0 0 0 0.5 0 0 1", true),
        ("disc 1 0 0 0 0 0 1", true),
        ("triangle 0 0 0 1 0 0 0 1 0", true),
        ("polygon 0 0 0 1 0 0 1 1 0 0 1 0", true),
        ("hyperboloid 2 0 0 0 3 0 0 4 1", true),
    ] {
        let w = warnings(&format!("intersect sphere 1 0 0 0 {operand} end"));
        assert_eq!(w.len(), open as usize, "{operand}: {w:?}");
    }
}

#[test]
fn degenerate_primitives_are_dropped_with_a_warning() {
    let cases = [
        ("sphere 0 0 0 0", "t.ray:1:1: warning: degenerate sphere dropped: radius 0 is below 1e-5"),
        ("box 0 0 0 1 0 1", "t.ray:1:1: warning: degenerate box dropped: it is thinner than 1e-5 along an axis"),
        ("plane 0 0 0 0 0 0", "t.ray:1:1: warning: degenerate plane dropped: its normal is zero"),
        ("disc 1 0 0 0 0 0 0", "t.ray:1:1: warning: degenerate disc dropped: its radius is below 1e-5 or its normal is zero"),
        ("cylinder 0 0 0 0 0 0 1", "t.ray:1:1: warning: degenerate cylinder dropped: radius 0 is not positive"),
        ("cylinder 1 0 0 0 0 0 0", "t.ray:1:1: warning: degenerate cylinder dropped: its ends coincide"),
        ("cone 1 0 0 0 2 0 0 0", "t.ray:1:1: warning: degenerate cone dropped: its ends coincide"),
        ("poly 0 0 0 1 0 0", "t.ray:1:1: warning: degenerate polygon dropped: 2 vertices (it needs at least 3)"),
        ("poly 0 0 0 1 0 0 2 0 0", "t.ray:1:1: warning: degenerate polygon dropped: it has no area"),
        ("triangle 0 0 0 1 1 1 2 2 2", "t.ray:1:1: warning: degenerate triangle dropped: it has zero area"),
        ("triangle 0 0 0 0 0 1 1 0 0 0 0 0 0 1 0 0 0 1", "t.ray:1:1: warning: degenerate triangle dropped: a vertex normal is zero"),
        ("list end", "t.ray:1:1: warning: null object defined: an empty list is dropped"),
        ("torus 1 0 0 0 0 0 0 1", "t.ray:1:1: warning: degenerate torus dropped: radii 1 and 0 must be at least 1e-5 and the axis not zero"),
        ("torus 1 0.5 0 0 0 0 0 0", "t.ray:1:1: warning: degenerate torus dropped: radii 1 and 0.5 must be at least 1e-5 and the axis not zero"),
        ("blob 0.5", "t.ray:1:1: warning: degenerate blob dropped: it has no metaballs"),
        ("blob 0.5 1 1 0 0 0 0 1 0 0 0", "t.ray:1:1: warning: degenerate blob dropped: a metaball's strength or radius is below 1e-5"),
    ];
    for (text, warning) in cases {
        let r = read(text).unwrap();
        assert_eq!(r.warnings, vec![warning.to_string()], "{text}");
        assert!(r.scene.world.is_empty(), "{text}");
    }
    // Advisories only (degenerate triangles) go with `report quiet`.
    assert!(warnings("report quiet triangle 0 0 0 1 1 1 2 2 2").is_empty());
    assert_eq!(
        error("poly 0 0 0 1 0 0 1 1"),
        "t.ray:1:21: expected a number (polygon vertex 3 z), found end of input"
    );
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let deep = format!(
        "{}sphere 1 0 0 0{}",
        "list ".repeat(10_000),
        " end".repeat(10_000)
    );
    assert!(
        error(&deep).contains("nested more than 64 deep"),
        "{}",
        error(&deep)
    );
    let mut chain = String::from("name o0 sphere 1 0 0 0\n");
    for i in 1..200 {
        chain.push_str(&format!("name o{i} object o{}\n", i - 1));
    }
    assert!(error(&chain).contains("objects nested more than 64 deep"));
    let parens = format!(
        "sphere {}1{} 0 0 0",
        "(".repeat(100_000),
        ")".repeat(100_000)
    );
    assert!(error(&parens).contains("nested too deeply"));
}
