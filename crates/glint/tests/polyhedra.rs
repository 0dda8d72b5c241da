//! Plane-set polyhedra in whole renders: a cube given as six planes must
//! look like, and count rays like, the same cube given as six polygons —
//! opaque, and as glass, where refraction rays start inside and leave
//! through the plane they exit by.

use glint::accel::AccelKind;
use glint::accel::AccelOptions;
use glint::render::{quantize, NoProgress, RenderSettings};
use glint::shapes::{Plane, Polygon, Polyhedron, Shape};
use glint::PreparedScene;
use glint::{Camera, Color, Counters, Light, Material, Node, PolygonMode, Scene, Vec3};

/// A unit-half-side cube at `center`, turned by `turn`: its six planes, and
/// its six faces wound counter-clockwise seen from outside.
fn cube(center: Vec3, turn: glam::Quat) -> (Vec<Plane>, Vec<Vec<Vec3>>) {
    let mut planes = Vec::new();
    let mut faces = Vec::new();
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            // Two in-face directions with u × v = n.
            let mut u = Vec3::ZERO;
            u[(axis + 1) % 3] = 1.0;
            let v = n.cross(u);
            let world_n = turn * n;
            planes.push(Plane::new(world_n, world_n.dot(center) + 1.0));
            faces.push(
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .iter()
                    .map(|&(a, b)| center + turn * (n + u * a + v * b))
                    .collect(),
            );
        }
    }
    (planes, faces)
}

fn scene(material: Material, as_planes: bool) -> Scene {
    let turn = glam::Quat::from_euler(glam::EulerRot::XYZ, 0.4, -0.7, 0.25);
    let (planes, faces) = cube(Vec3::new(0.2, -0.1, 0.0), turn);
    let objects = if as_planes {
        vec![Node::primitive(
            Shape::Polyhedron(Box::new(Polyhedron::new(&planes).unwrap())),
            1,
        )]
    } else {
        faces
            .into_iter()
            .map(|f| Node::primitive(Shape::Polygon(Polygon::new(f)), 1))
            .collect()
    };
    // A floor under it, for shadows and for something to see through glass.
    let floor = Node::primitive(
        Shape::Polygon(Polygon::new(vec![
            Vec3::new(-8.0, -8.0, -2.0),
            Vec3::new(8.0, -8.0, -2.0),
            Vec3::new(8.0, 8.0, -2.0),
            Vec3::new(-8.0, 8.0, -2.0),
        ])),
        0,
    );
    Scene {
        name: "cube".into(),
        camera: Camera {
            from: Vec3::new(1.5, -6.0, 3.0),
            at: Vec3::ZERO,
            up: Vec3::Z,
            angle: 40.0,
            hither: 1.0,
            width: 96,
            height: 96,
            ..Camera::default()
        },
        background: Color::new(0.1, 0.2, 0.4),
        lights: vec![
            Light::point(Vec3::new(-4.0, -3.0, 8.0), Color::ONE),
            Light::point(Vec3::new(5.0, -6.0, 2.0), Color::ONE),
        ],
        materials: vec![
            Material {
                color: Color::new(0.9, 0.9, 0.6),
                ..Material::default()
            },
            material,
        ],
        world: std::iter::once(floor).chain(objects).collect(),
        ..Scene::default()
    }
}

fn run(scene: &Scene) -> (Vec<[u8; 3]>, Counters) {
    let settings = RenderSettings::for_scene(scene);
    let p = PreparedScene::from_scene(
        scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let out = p.render(&settings, None, &NoProgress).unwrap();
    let pixels = out
        .image
        .pixels
        .iter()
        .map(|c| c.to_array().map(quantize))
        .collect();
    (pixels, out.counters)
}

/// Pixels that differ by more than one level in some channel.
fn differing(a: &[[u8; 3]], b: &[[u8; 3]]) -> usize {
    a.iter()
        .zip(b)
        .filter(|(p, q)| p.iter().zip(q.iter()).any(|(&x, &y)| x.abs_diff(y) > 1))
        .count()
}

fn close(a: u64, b: u64, per_thousand: u64) -> bool {
    a.abs_diff(b) * 1000 <= a.max(b).max(1) * per_thousand
}

#[test]
fn an_opaque_plane_set_cube_renders_like_its_polygons() {
    let matte = Material {
        color: Color::new(0.8, 0.3, 0.2),
        ks: 0.3,
        shine: 20.0,
        ..Material::default()
    };
    let (want, wc) = run(&scene(matte, false));
    let (got, gc) = run(&scene(matte, true));
    assert!(gc.polyhedron_tests > 0 && gc.polyhedron_hits > 0);
    assert_eq!(wc.polyhedron_tests, 0);
    // Only pixels along the cube's edges may differ, where the polygons'
    // edge rounding and the planes' differ.
    let diff = differing(&want, &got);
    assert!(diff * 100 <= want.len(), "{diff} pixels differ");
    assert!(close(wc.eye_hit, gc.eye_hit, 5), "{wc:?}\n{gc:?}");
    assert!(close(wc.shadow, gc.shadow, 10), "{wc:?}\n{gc:?}");
    assert!(close(wc.shadow_blocked, gc.shadow_blocked, 10));
    assert!(close(wc.reflect, gc.reflect, 10));
}

#[test]
fn a_glass_plane_set_cube_refracts_like_its_polygons() {
    let glass = Material {
        color: Color::ONE,
        kd: 0.1,
        ks: 0.2,
        shine: 30.0,
        transmittance: 0.8,
        ior: 1.5,
    };
    let (want, wc) = run(&scene(glass, false));
    let (got, gc) = run(&scene(glass, true));
    // Refraction rays start inside and must find the exit plane; the ray
    // counts of the whole tree then agree with the polygon cube's.
    assert!(wc.refract > 1000, "{wc:?}");
    assert!(close(wc.refract, gc.refract, 10), "{wc:?}\n{gc:?}");
    assert!(close(wc.reflect, gc.reflect, 10), "{wc:?}\n{gc:?}");
    assert!(close(wc.total_internal, gc.total_internal, 20));
    let diff = differing(&want, &got);
    assert!(diff * 50 <= want.len(), "{diff} pixels differ");
}
