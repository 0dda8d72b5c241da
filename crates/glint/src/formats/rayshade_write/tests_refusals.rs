//! What the writer refuses, each with an error naming the part and why,
//! and names it must change to be read back.

use std::path::Path;
use std::sync::Arc;

use glam::DAffine3;

use super::tests::{assert_round_trip, built_scene, read_in};
use super::{object_names, to_rayshade_string, write_rayshade, write_rayshade_file};
use crate::math::{Color, Vec3};
use crate::scene::transform::{Animated, TransformError};
use crate::scene::{
    Aggregate, AggregateKind, Instance, Node, ObjectDef, ObjectId, Scene, ShadingRules, Surface,
    Transform,
};
use crate::shapes::{Cone, Patch, Polyhedron, Shape, Sphere};

fn refusal(scene: &Scene) -> String {
    match to_rayshade_string(scene) {
        Ok(text) => panic!("written:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_refused(scene: &Scene, parts: &[&str]) {
    let e = refusal(scene);
    assert!(e.starts_with("cannot write as Rayshade: "), "{e}");
    for p in parts {
        assert!(e.contains(p), "{e:?} lacks {p:?}");
    }
}

fn ball() -> Node {
    Node::primitive(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)), None)
}

/// `built_scene` with `node` last in the world.
fn with_world_node(node: Node) -> Scene {
    let mut s = built_scene();
    s.world.push(node);
    s
}

#[derive(Debug)]
struct Spin;

impl Animated for Spin {
    fn at(&self, time: f64, _frame: u32) -> Result<DAffine3, TransformError> {
        Ok(DAffine3::from_rotation_z(time))
    }
}

#[test]
fn nff_scenes_and_animated_transforms_are_refused() {
    let mut s = built_scene();
    s.rules = ShadingRules::Nff;
    assert_refused(&s, &["NFF", "nff_write"]);
    let mut s = built_scene();
    let Node::Instance(i) = &mut s.world[3] else {
        panic!()
    };
    i.transform.animated = Some(Arc::new(Spin));
    assert_refused(&s, &["world node 3", "animated transform"]);
    let mut s = built_scene();
    let Node::Instance(i) = &mut s.objects[2].root else {
        panic!()
    };
    i.transform = Transform {
        matrix: i.transform.matrix,
        animated: Some(Arc::new(Spin)),
    };
    assert_refused(&s, &["object 'nest' (definition 2)", "animated"]);
}

#[test]
fn shapes_without_a_rayshade_statement_are_refused() {
    let cube = Polyhedron::cuboid(Vec3::ZERO, Vec3::ONE).unwrap();
    let s = with_world_node(Node::primitive(Shape::Polyhedron(Box::new(cube)), None));
    assert_refused(&s, &["world node 5", "polyhedron"]);
    let quad = Patch::new(
        vec![Vec3::ZERO, Vec3::X, Vec3::ONE, Vec3::Y],
        vec![Vec3::Z; 4],
    );
    assert_refused(
        &with_world_node(Node::primitive(Shape::Patch(Box::new(quad)), None)),
        &["a patch of 4 vertices"],
    );
    let inside = Sphere::new(Vec3::ZERO, 1.0, true);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Sphere(inside), Some(0))),
        &["inside-only sphere"],
    );
    let wide = Cone::new(Vec3::ZERO, 2.0, Vec3::Z, 1.0, false);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Cone(Box::new(wide)), Some(0))),
        &["wider at its base"],
    );
    let almost = Cone::new(Vec3::ZERO, 1.0, Vec3::Z, 1.000001, false);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Cone(Box::new(almost)), Some(0))),
        &["cylinder"],
    );
    // Its vertex normals reverse the order, and it has no uv to keep it.
    let against = Patch::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![-Vec3::Z; 3]);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Patch(Box::new(against)), Some(0))),
        &["no triangle statement"],
    );
    let tiny = Sphere::new(Vec3::ZERO, 1e-6, false);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Sphere(tiny), Some(0))),
        &["radius"],
    );
    let nan = Sphere::new(Vec3::new(f32::NAN, 0.0, 0.0), 1.0, false);
    assert_refused(
        &with_world_node(Node::primitive(Shape::Sphere(nan), Some(0))),
        &["world node 5", "not a finite number"],
    );
}

#[test]
fn heightfields_need_the_file_writer() {
    let samples = crate::formats::heightfield::HeightSamples {
        size: 2,
        heights: vec![0.0, 1.0, 0.5, 0.25],
    };
    let field = crate::shapes::Heightfield::new(samples).unwrap();
    let s = with_world_node(Node::primitive(Shape::Heightfield(Box::new(field)), None));
    assert_refused(&s, &["world node 5", "write_rayshade_file"]);
    // Nothing reaches the output, and no file is left.
    let mut out = Vec::new();
    assert!(write_rayshade(&s, &mut out).is_err());
    assert!(out.is_empty());
    let dir = tempfile::tempdir().unwrap();
    let mut bad = s.clone();
    bad.rules = ShadingRules::Nff;
    assert!(write_rayshade_file(&bad, &dir.path().join("x.ray")).is_err());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn trees_the_reader_cannot_build_are_refused() {
    let empty = Node::Aggregate(Box::new(Aggregate {
        kind: AggregateKind::List,
        children: Vec::new(),
        surface: None,
    }));
    assert_refused(
        &with_world_node(empty),
        &["world node 5", "empty aggregate"],
    );
    // A list that takes surface 0 from applysurf, then a node with none:
    // applysurf cannot be unset.
    let mut s = built_scene();
    s.world = vec![
        Node::Aggregate(Box::new(Aggregate {
            kind: AggregateKind::List,
            children: vec![ball()],
            surface: Some(0),
        })),
        ball(),
    ];
    assert_refused(&s, &["world node 1", "applysurf"]);
    // The same two the other way round are fine.
    s.world.reverse();
    assert_round_trip(&s);
    let mut s = built_scene();
    s.objects[0].root = Node::Instance(Box::new(Instance {
        object: ObjectId(2),
        transform: Transform::IDENTITY,
        surface: None,
        textures: Vec::new(),
    }));
    assert_refused(&s, &["object 'ball' (definition 0)", "defined only later"]);
    let mut s = built_scene();
    s.world.push(Node::Instance(Box::new(Instance {
        object: ObjectId(9),
        transform: Transform::IDENTITY,
        surface: None,
        textures: Vec::new(),
    })));
    assert_refused(&s, &["world node 5", "does not exist"]);
    let mut s = built_scene();
    s.world.push(Node::primitive(
        Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)),
        7,
    ));
    assert_refused(&s, &["world node 5", "surface 7 does not exist"]);
    // Deeper than the reader takes, and no stack overflow however deep.
    let mut deep = ball();
    for _ in 0..10_000 {
        deep = Node::list(vec![deep]);
    }
    assert_refused(&with_world_node(deep), &["nested more than 64"]);
}

#[test]
fn values_the_reader_refuses_or_changes_are_refused() {
    let mut s = built_scene();
    s.lights.clear();
    assert_refused(&s, &["no lights", "default light"]);
    let mut s = built_scene();
    s.surfaces[0] = Surface {
        transp: 0.5,
        index: 0.0,
        ..Surface::fresh()
    };
    assert_refused(&s, &["surface 0", "positive index"]);
    let mut s = built_scene();
    s.camera.at = s.camera.from;
    assert_refused(&s, &["the camera", "same point"]);
    let mut s = built_scene();
    s.camera.hither = 1.0;
    assert_refused(&s, &["the camera", "near distance"]);
    let mut s = built_scene();
    s.options.crop = Some([0.9, 0.1, 0.0, 1.0]);
    assert_refused(&s, &["the options", "crop"]);
    let mut s = built_scene();
    s.options.window = Some([0, 100, 0, 10]);
    assert_refused(&s, &["the camera", "window"]);
    let mut s = built_scene();
    s.camera.eye_separation = Some(-1.0);
    assert_refused(&s, &["eye separation"]);
    let mut s = built_scene();
    s.background = Color::new(f32::INFINITY, 0.0, 0.0);
    assert_refused(&s, &["the options", "background"]);
    let mut s = built_scene();
    s.materials.push(Default::default());
    assert_refused(&s, &["NFF materials"]);
    let mut s = built_scene();
    s.lights.truncate(4);
    s.lights.push(crate::scene::Light {
        kind: crate::scene::LightKind::AreaCell {
            corner: Vec3::ZERO,
            u: Vec3::X,
            v: Vec3::X * 2.0,
        },
        color: Color::ONE,
        casts_shadows: true,
    });
    assert_refused(&s, &["light 4", "area light cell"]);
}

#[test]
fn names_the_reader_would_misread_are_replaced() {
    let mut s = built_scene();
    s.objects[1].name = Some("sphere".into());
    s.objects[2].name = Some("ball".into());
    s.objects.push(ObjectDef {
        name: Some("hyperboloid".into()),
        root: ball(),
    });
    s.objects.push(ObjectDef {
        name: Some("def1".into()),
        root: ball(),
    });
    s.objects.push(ObjectDef {
        name: Some("two words".into()),
        root: ball(),
    });
    assert_eq!(
        object_names(&s),
        ["ball", "def1_1", "def2", "def3", "def1", "def5"]
    );
    assert_round_trip(&s);
}

#[test]
fn file_names_are_bare_or_quoted() {
    let mut s = built_scene();
    for (name, written) in [
        ("out.png", "outfile out.png\n"),
        ("../pictures/out.png", "outfile ../pictures/out.png\n"),
        ("box", "outfile \"box\"\n"),
        ("3d picture.png", "outfile \"3d picture.png\"\n"),
    ] {
        s.options.outfile = Some(name.into());
        let text = assert_round_trip(&s);
        assert!(text.contains(written), "{text}");
    }
    s.options.outfile = Some("say \"cheese\".png".into());
    assert_refused(&s, &["the options", "neither bare nor quoted"]);
    // The reader's own reading of a quoted name agrees.
    let r = read_in("outfile \"a b\" sphere 1 0 0 0", Path::new("."));
    assert_eq!(r.options.outfile, Some("a b".into()));
}
