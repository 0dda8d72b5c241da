//! Round trips through the reader: Rayshade text using every statement the
//! writer makes, and scenes built by hand with awkward numbers, written and
//! read back equal. The refusals are in `tests_refusals.rs`.

use std::path::Path;

use glam::{DVec3, Vec2};

use super::numbers::{f32_text, f64_text, preimage};
use super::{object_names, to_rayshade_string, write_rayshade_file};
use crate::formats::load::LoadOptions;
use crate::formats::rayshade::read_text;
use crate::math::{Color, Vec3};
use crate::scene::texture::{Mapping, TextureKind};
use crate::scene::{
    transform, Aggregate, AggregateKind, Camera, Csg, CsgOp, Instance, Light, LightKind, Node,
    ObjectDef, ObjectId, Scene, ShadingRules, Surface, Texture, Transform,
};
use crate::shapes::{
    AxisBox, Blob, Cone, Disc, Hyperboloid, InfinitePlane, Metaball, Patch, Polygon, Shape, Sphere,
    Torus,
};

pub(super) fn read_in(text: &str, dir: &Path) -> Scene {
    match read_text(text, "t.ray", dir, &LoadOptions::default()) {
        Ok(r) => r.scene,
        Err(e) => panic!("{e}\n{text}"),
    }
}

/// `scene` as it reads back: its definitions under the names written.
pub(super) fn as_written(scene: &Scene) -> Scene {
    let mut s = scene.clone();
    for (o, name) in s.objects.iter_mut().zip(object_names(scene)) {
        o.name = Some(name);
    }
    s
}

/// Written and read back, `scene` comes back equal; the text, for more
/// checks.
pub(super) fn assert_round_trip(scene: &Scene) -> String {
    let text = to_rayshade_string(scene).unwrap_or_else(|e| panic!("{e}"));
    let mut again = read_in(&text, Path::new("."));
    again.name = scene.name.clone();
    assert_eq!(again, as_written(scene), "{text}");
    // And writing is stable.
    assert_eq!(to_rayshade_string(&again).unwrap(), text);
    text
}

const VIEW_AND_OPTIONS: &str =
    "eyep 1.5 -9.25 2.125 lookp 0.1 0.2 0.3 up 0.1 0 1 fov 50 37.5 screen 64 48
aperture 0.25 focaldist 7.5 eyesep 0.125
sample 3 jitter filter gauss 1.5 contrast 0.1 0.2 0.3 cutoff 0.002 maxdepth 7
outfile out.png report verbose quiet shadowtransp shadowtransp shadowtransp
frames 4 starttime 0.5 framelength 0.25 shutter 0.125 window 1 60 2 40 crop 0.1 0.9 0.2 0.8
background 0.078 0.361 0.753
light 0.25 0.3 0.35 ambient
light 1 point 1 2 3
light 0.5 0.6 0.7 directional 1 -2 3 noshadow
light 1 spot 0 0 5 0 0 0 2 10 30
light 1 0.5 0.25 spot 1 0 5 0 0.1 0 3
light 0.8 extended 0.25 3 4 5
light 0.9 area 0 0 4 1 0 4 3 0 1.5 4 2
light 1 area -1 -1 3 -0.3 -1 3 1 -1 -0.2 3.1 1 noshadow
light 0.7 area 0.1 0.2 0.3 0.7 0.2 0.3 5 0.1 0.9 0.35 3
atmosphere 1.25 fog 0.1 0.2 0.3 0.4 0.5 0.6 mist 1 1 1 0.5 0.5 0.5 0.1 2
    fogdeck 1 2 3 4 5 6 7 0.2 0.3 0.4 0.5 0.6 0.7
";

const OBJECTS: &str =
    "surface red ambient 0.1 0 0 diffuse 0.8 0.1 0.1 specular 0.5 0.5 0.5 specpow 20 reflect 0.25
surface glass transp 0.9 index 1.52 body 0.9 0.95 1 extinct 0.5 translu 0.3 0.2 0.4 0.6 7 noshadow
surface plain
name ball sphere red 1 0 0 0
name ring torus glass 2 0.25 0 0 0 1 1 0.3
name tower hyperboloid 3 0 0 0 2 0 0 6 1.5 capped
name lens intersect sphere 1 0 0 0.5 sphere 1 0 0 -0.5 end
sphere 0.5 0 0 0
plane plain 0 0 -1 0.1 0.2 1
disc 2 0 0 3 1 1 1
cylinder red 0.5 0 0 0 0 0 2 capped
cone 1 0 0 0 0 0 0 2 capped
cone glass 2 0 0 5 1 0 0 7 capped
cone glass 0.25 1 1 1 1.5 2 3 4
hyperboloid 2 0 0 0 1 0 0 3 0.5
blob red 0.5 1 1 0 0 0 0.8 0.7 0.5 0.1 0
poly 0 0 0 2 0 0 2 2 0 1 0.5 0 0 2 0
triangle 0 0 0 1 0 0 0 1 0
triangle 0 0 0 0.1 0 1 1 0 0 0 0.2 1 0 1 0 0 0 1
triangle 0 0 0 0 0 -1 1 0 0 0 0 -1 0 1 0 0.3 0 -1
triangleuv 0 0 0 0 0 1 0 0  1 0 0 0 0 1 1 0  0 1 0 0 0 1 0 1
triangleuv 0 0 0 0 0 -1 0.5 0.5 1 0 0 0 0 -1 1 0 0 1 0 0 0 -1 0 1
object ball translate 1 2 3 rotate 1 1 0 33.3 scale 1 2 0.5
object glass ball rotate 0.3 0.5 0.7 17 transform 1 0.2 0 0 1 0.1 0.3 0 1 4 5 6
name pair list object ball translate 1 0 0 object red ring rotate 1 0 0 90 end
object pair scale 3 -1 0.25 translate 0 0 1
union object ball object lens translate 0 0 0.5 end
difference box -1 -1 -1 1 1 1 object ball scale 0.3 0.3 3 end
grid 3 2 1 sphere 0.5 0 0 0 sphere 0.5 1 0 0 box glass 2 0 0 3 1 1 end
list sphere 1 0 0 0 texture checker red scale 0.5 0.5 0.5 texture marble translate 1 0 0 end
sphere 1 5 5 5 texture fbm 0 1 0.5 2 6 0.1 texture bump 0.3 texture wood texture gloss 0.7
    texture cloud 1 0.5 2 4 0.1 0.9 1.5 texture sky 2 0.5 2 5 0.2 0.8
    texture stripe glass 0.1 0.3 map cylindrical 0 0 0 0 0 1 1 0 0
    texture windy 1 2 3 4 5 6 7 8 texture blotch 0.5 red texture fbmbump 0 1 0.5 2 3
applysurf glass
list sphere 1 0 0 0 sphere red 1 2 0 0 end
object ball
union sphere 1 0 0 0 box 0 0 0 2 2 2 end
";

#[test]
fn every_statement_reads_back_equal() {
    let text = format!("{VIEW_AND_OPTIONS}{OBJECTS}");
    let scene = read_in(&text, Path::new("."));
    assert_eq!(scene.objects.len(), 7);
    let written = assert_round_trip(&scene);
    // Named definitions keep their names; the reader's anonymous ones are
    // named by the writer.
    assert!(written.contains("name ball sphere s0 1 0 0 0"), "{written}");
    assert!(written.contains("name def5 sphere"), "{written}");
    assert!(written.contains(" capped\n"), "{written}");
    assert!(written.contains("applysurf s1\n"), "{written}");
}

#[test]
fn files_named_by_textures_read_back_equal() {
    let dir = tempfile::tempdir().unwrap();
    for f in ["wood.map", "my map.map"] {
        std::fs::write(dir.path().join(f), "0 0 0\n").unwrap();
    }
    // The reader decodes images: a real (grey, 1 × 1) one.
    std::fs::write(dir.path().join("img.ppm"), "P3 1 1 255 0 0 0\n").unwrap();
    let text = "surface red diffuse 1 0 0
    sphere 1 0 0 0 texture marble wood.map texture mount \"my map.map\" 0.2 0.5
        texture fbm 0 1 0.5 2 6 0.1 wood.map
        texture image img.ppm component diffuse range 2 0.5 smooth textsurf red tile 2 3 map planar 0 0 0 0 0 1 1 0 0
        texture image img.ppm map spherical\n";
    let scene = read_in(text, dir.path());
    let Node::Instance(i) = &scene.world[0] else {
        panic!()
    };
    assert_eq!(i.textures.len(), 5);
    let TextureKind::Image(im) = &i.textures[3].kind else {
        panic!()
    };
    assert!(matches!(im.mapping, Mapping::Planar(Some(_))));
    let text = to_rayshade_string(&scene).unwrap();
    let again = read_in(&text, Path::new("."));
    assert_eq!(
        Scene {
            name: scene.name.clone(),
            ..again
        },
        as_written(&scene),
        "{text}"
    );
}

#[test]
fn numbers_are_the_shortest_text_that_reads_back() {
    for v in [
        0.1f32,
        1.0 / 3.0,
        -0.0,
        5.14416e-18,
        1e-30,
        -3e30,
        f32::MAX,
        f32::MIN_POSITIVE,
        1e-45,
        123456.79,
        16777217.0,
    ] {
        let text = f32_text(v);
        let back = text.parse::<f64>().unwrap() as f32;
        assert_eq!(back.to_bits(), v.to_bits(), "{text}");
        assert!(!text.contains('+'), "{text}");
    }
    assert_eq!(f32_text(0.1), "0.1");
    assert_eq!(f32_text(-2.5), "-2.5");
    assert_eq!(f32_text(1e-30), "1e-30");
    assert_eq!(f64_text(0.1), "0.1");
    assert_eq!(f64_text(1e300), "1e300");
    // One positive f32 (and its negative) reads wrongly through f64 from
    // its shortest f32 text, by double rounding (found by trying all of
    // them); it gets the f64 text of its exact value.
    let odd = 7.038531e-26f32;
    assert_ne!(
        (("7.038531e-26".parse::<f64>().unwrap()) as f32).to_bits(),
        odd.to_bits()
    );
    for v in [odd, -odd] {
        let text = f32_text(v);
        assert_eq!(
            (text.parse::<f64>().unwrap() as f32).to_bits(),
            v.to_bits(),
            "{text}"
        );
    }
    let mut bits = 0x3f80_0000u32;
    let mut checked = 0;
    while checked < 200_000 {
        let v = f32::from_bits(bits);
        if !v.is_finite() {
            bits = bits.wrapping_add(7919);
            continue;
        }
        let text = f32_text(v);
        assert_eq!(
            (text.parse::<f64>().unwrap() as f32).to_bits(),
            bits,
            "{text}"
        );
        bits = bits.wrapping_add(7919);
        checked += 1;
    }
}

#[test]
fn unit_vectors_get_a_preimage_the_reader_normalises_back() {
    for v in [
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(0.3, -0.7, 0.2),
        Vec3::new(1e-3, 2.0, 3.0),
        Vec3::new(0.123, 0.456, 0.789),
        // A rounding short of unit length once normalised: no vector near
        // it normalises to it, one further out does.
        Vec3::new(-0.2, 0.4, 0.9),
    ] {
        let unit = v.normalize();
        let p = preimage(unit, |x| x.normalize() == unit).unwrap();
        assert_eq!(p.normalize(), unit);
    }
    assert_eq!(preimage(Vec3::X, |_| false), None);
}

/// A surface with every field away from its default, some awkwardly.
fn odd_surface(k: f32) -> Surface {
    Surface {
        ambient: Color::new(0.1 * k, -0.0, 1e-30),
        diffuse: Color::new(1.0 / 3.0, 0.7, k),
        specular: Color::splat(0.25),
        specpow: 17.5,
        reflect: 0.3,
        transp: 0.6,
        body: Color::new(0.9, 0.8, 0.7),
        extinct: 0.05,
        index: 1.333,
        translucency: 0.2,
        translucent_color: Color::new(0.5, 0.4, 0.3),
        translucent_power: 3.5,
        noshadow: k > 0.5,
    }
}

fn prim(shape: Shape, surface: Option<u32>) -> Node {
    Node::primitive(shape, surface)
}

fn rotation(axis: DVec3, degrees: f64) -> Transform {
    Transform::from_matrix(transform::rotate(axis, degrees)).unwrap()
}

/// Every kind of shape, light, CSG operation, nested instances with odd
/// rotations and non-uniform scales, surface overrides and grids.
pub(super) fn built_scene() -> Scene {
    let odd = Vec3::new(0.1, 1.0 / 3.0, -2e-7);
    let shapes = vec![
        Shape::Sphere(Sphere::new(odd, 0.7, false)),
        Shape::AxisBox(AxisBox::new(Vec3::new(3.0, 2.0, 1.0), -odd).unwrap()),
        Shape::InfinitePlane(Box::new(
            InfinitePlane::new(odd, Vec3::new(1.0, 1.0, 1.0)).unwrap(),
        )),
        Shape::Disc(Disc::new(0.3, odd, Vec3::new(0.3, 0.4, 1.7)).unwrap()),
        Shape::Cone(Box::new(Cone::new(
            Vec3::ZERO,
            0.5,
            Vec3::new(0.1, 0.2, 2.0),
            1.5,
            false,
        ))),
        Shape::Cone(Box::new(Cone::new(
            Vec3::ZERO,
            0.0,
            Vec3::new(0.0, 0.2, 2.0),
            1.5,
            false,
        ))),
        Shape::Cone(Box::new(Cone::new(
            odd,
            0.25,
            Vec3::new(1.0, 0.2, 2.0),
            0.25,
            false,
        ))),
        Shape::Torus(Box::new(
            Torus::new(odd, Vec3::new(0.123, 0.456, 0.789), 1.5, 0.2).unwrap(),
        )),
        Shape::Hyperboloid(Box::new(
            Hyperboloid::new(1.0, Vec3::ZERO, 2.0, Vec3::new(0.3, 0.1, 3.0), 0.75).unwrap(),
        )),
        Shape::Blob(Box::new(
            Blob::new(
                0.45,
                vec![
                    Metaball {
                        strength: 1.0,
                        radius: 0.9,
                        centre: odd,
                    },
                    Metaball {
                        strength: 0.6,
                        radius: 0.7,
                        centre: Vec3::new(0.5, 0.1, 0.0),
                    },
                ],
            )
            .unwrap(),
        )),
        Shape::Polygon(Polygon::new(vec![
            Vec3::ZERO,
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(1.0, 0.5, 0.0),
            Vec3::new(0.0, 2.0, 0.1),
        ])),
        Shape::Patch(Box::new(Patch::new(
            vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            vec![Vec3::new(0.3, 0.1, 1.0), Vec3::Z, Vec3::new(-0.2, 0.4, 0.9)],
        ))),
        Shape::Patch(Box::new(Patch {
            uvs: Some(Box::new(vec![Vec2::ZERO, Vec2::new(0.7, 0.1), Vec2::Y])),
            ..Patch::new(
                vec![Vec3::ZERO, Vec3::X, Vec3::new(0.1, 1.0, 0.0)],
                vec![Vec3::new(0.3, 0.1, 1.0), Vec3::Z, Vec3::new(-0.2, 0.4, 0.9)],
            )
        })),
    ];
    let prims: Vec<Node> = shapes
        .into_iter()
        .enumerate()
        .map(|(k, s)| prim(s, (k % 3 != 0).then_some((k % 2) as u32)))
        .collect();
    let ball = prim(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)), None);
    let squash = Transform::from_matrix(
        transform::scale(DVec3::new(1.5, 0.25, 3.0)).unwrap()
            * transform::rotate(DVec3::new(0.3, 0.5, 0.7), 37.1),
    )
    .unwrap();
    let instance = |k: u32, t: Transform, surface: Option<u32>, textures: Vec<Texture>| {
        Node::Instance(Box::new(Instance {
            object: ObjectId(k),
            transform: t,
            surface,
            textures,
        }))
    };
    let objects = vec![
        ObjectDef {
            name: Some("ball".into()),
            root: ball.clone(),
        },
        ObjectDef {
            name: None,
            root: Node::Aggregate(Box::new(Aggregate {
                kind: AggregateKind::Grid([2, 3, 1]),
                children: vec![
                    instance(0, squash.clone(), Some(1), Vec::new()),
                    instance(0, rotation(DVec3::Z, 123.456), None, Vec::new()),
                    ball.clone(),
                ],
                surface: None,
            })),
        },
        ObjectDef {
            name: Some("nest".into()),
            root: instance(1, squash.then(&rotation(DVec3::X, -71.3)), None, Vec::new()),
        },
    ];
    let csg = |op: CsgOp, surface: Option<u32>| {
        Node::Csg(Box::new(Csg {
            op,
            operands: [
                ball.clone(),
                instance(0, squash.clone(), Some(0), Vec::new()),
            ],
            surface,
        }))
    };
    let textures = vec![Texture {
        kind: TextureKind::Checker { surface: 1 },
        transform: rotation(DVec3::new(1.0, 2.0, 3.0), 11.0),
    }];
    // The CSG nodes that take surfaces from applysurf are in a block of
    // their own, so that nodes without a surface may follow at the top.
    let world = vec![
        Node::list(prims),
        csg(CsgOp::Union, None),
        instance(1, Transform::IDENTITY, None, Vec::new()),
        instance(
            2,
            rotation(DVec3::new(-1.0, 0.5, 0.25), 200.0),
            Some(0),
            textures,
        ),
        Node::list(vec![
            csg(CsgOp::Intersection, Some(1)),
            csg(CsgOp::Difference, Some(0)),
        ]),
    ];
    let direction = Vec3::new(0.3, -0.7, 0.2).normalize();
    let mut lights = vec![
        Light::point(odd, Color::new(0.9, 0.8, 0.7)),
        Light {
            kind: LightKind::Directional { direction },
            color: Color::splat(0.5),
            casts_shadows: false,
        },
        Light {
            kind: LightKind::Spot {
                position: Vec3::new(0.0, 0.0, 5.0),
                at: odd,
                alpha: 3.0,
                inner: 15.0,
                outer: 40.0,
            },
            color: Color::ONE,
            casts_shadows: true,
        },
        Light {
            kind: LightKind::Extended {
                position: Vec3::new(1.0, 2.0, 3.0),
                radius: 0.3,
            },
            color: Color::splat(0.7),
            casts_shadows: true,
        },
    ];
    // An area light as the reader keeps one: cells reversed.
    let cells = Light::area_cells(
        Vec3::new(0.1, 0.2, 4.0),
        Vec3::new(1.3, 0.2, 4.0),
        Vec3::new(0.1, 1.7, 4.1),
        (3, 2),
        Color::new(0.9, 0.6, 0.3),
        true,
    );
    lights.extend(cells.into_iter().rev());
    Scene {
        name: "built".into(),
        camera: Camera {
            from: Vec3::new(3.0, -7.5, 2.25),
            at: odd,
            up: Vec3::new(0.1, 0.0, 1.0),
            angle: 52.5,
            width: 48,
            height: 36,
            ..Camera::rayshade_default()
        },
        background: Color::new(0.1, 0.2, 0.3),
        lights,
        ambient: Color::splat(0.2),
        rules: ShadingRules::Rayshade,
        surfaces: vec![odd_surface(0.3), odd_surface(0.9), Surface::fresh()],
        objects,
        world,
        ..Scene::default()
    }
}

#[test]
fn a_built_scene_of_every_kind_reads_back_equal() {
    let scene = built_scene();
    let text = assert_round_trip(&scene);
    // One area statement gives back the six cells.
    assert!(
        text.contains(" 3 ") && text.matches("area").count() == 1,
        "{text}"
    );
    assert!(text.contains("name def1 grid 2 3 1"), "{text}");
}

#[test]
fn heightfields_are_written_beside_the_scene() {
    let dir = tempfile::tempdir().unwrap();
    let samples = crate::formats::heightfield::HeightSamples {
        size: 3,
        heights: vec![0.0, 0.1, 0.2, 0.3, -1000.0, 0.5, 0.6, 0.7, 1.0 / 3.0],
    };
    let field = crate::shapes::Heightfield::new(samples).unwrap();
    let mut scene = built_scene();
    scene.objects.push(ObjectDef {
        name: Some("land".into()),
        root: prim(Shape::Heightfield(Box::new(field.clone())), Some(2)),
    });
    scene
        .world
        .push(prim(Shape::Heightfield(Box::new(field)), None));
    scene.world.push(Node::Instance(Box::new(Instance {
        object: ObjectId(3),
        transform: rotation(DVec3::X, 10.0),
        surface: None,
        textures: Vec::new(),
    })));
    let path = dir.path().join("terrain.ray");
    write_rayshade_file(&scene, &path).unwrap();
    assert!(dir.path().join("terrain-0.hf").is_file());
    assert!(dir.path().join("terrain-1.hf").is_file());
    let again = crate::formats::rayshade::read_path(&path, &LoadOptions::default())
        .unwrap()
        .scene;
    assert_eq!(
        Scene {
            name: scene.name.clone(),
            ..again
        },
        as_written(&scene)
    );
}

#[test]
fn real3d_projections_read_back_equal() {
    let text = "surface red diffuse 1 0 0
    sphere 1 0 0 0 texture stripe red 0.1 0.2 map spiral 1 2 3 0 0 2 4 0 0
        texture stripe red 0.1 0.2 map cube texture stripe red 0.1 0.2 map cylinder
        texture stripe red 0.1 0.2 map disc 0 0 0 0 1 0 1 0 0 texture stripe red 0.1 0.2 map surface\n";
    let scene = read_in(text, Path::new("."));
    let Node::Instance(i) = &scene.world[0] else {
        panic!()
    };
    let maps: Vec<&Mapping> = i
        .textures
        .iter()
        .map(|t| match &t.kind {
            TextureKind::Stripe { mapping, .. } => mapping,
            k => panic!("{k:?}"),
        })
        .collect();
    use crate::scene::texture::Projection;
    use glam::DVec3;
    assert_eq!(
        *maps[0],
        Mapping::Projection(
            Projection::Spiral,
            Some([DVec3::new(1.0, 2.0, 3.0), DVec3::Z * 2.0, DVec3::X * 4.0])
        )
    );
    assert_eq!(*maps[1], Mapping::Projection(Projection::Cube, None));
    assert_eq!(*maps[2], Mapping::Projection(Projection::Cylinder, None));
    assert!(matches!(
        maps[3],
        Mapping::Projection(Projection::Disc, Some(_))
    ));
    assert_eq!(*maps[4], Mapping::Uv);
    let text = to_rayshade_string(&scene).unwrap();
    assert!(text.contains("map spiral 1 2 3 0 0 2 4 0 0"), "{text}");
    let again = read_in(&text, Path::new("."));
    assert_eq!(
        Scene {
            name: scene.name.clone(),
            ..again
        },
        as_written(&scene),
        "{text}"
    );
    let strict = LoadOptions {
        strict: true,
        ..LoadOptions::default()
    };
    let e = read_text(
        "surface red diffuse 1 0 0\nsphere 1 0 0 0 texture stripe red 0.1 0.2 map ball",
        "t.ray",
        Path::new("."),
        &strict,
    );
    assert_eq!(
        e.err().unwrap().to_string(),
        "t.ray:2:47: the ball projection is a glint extension, refused in strict mode"
    );
}
