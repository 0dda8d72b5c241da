//! The renderer on small scenes built in code, checked against values
//! worked out by hand from the shading model of nff.md.

mod common;

use common::small_scenes::{camera, matte, rgb, run, sphere};
use glint::accel::AccelKind;
use glint::accel::AccelOptions;
use glint::render::{NoProgress, RenderSettings, Window};
use glint::shapes::{Polygon, Shape};
use glint::PreparedScene;
use glint::{Color, Light, Material, Node, PolygonMode, Scene, Vec3};

/// One matte sphere, lit from the eye: the centre pixel sees N·L = 1.
fn lit_sphere() -> Scene {
    Scene {
        name: "lit sphere".into(),
        camera: camera(101),
        background: Color::new(0.1, 0.2, 0.3),
        lights: vec![Light::point(Vec3::new(0.0, 0.0, 10.0), Color::ONE)],
        materials: vec![matte(Color::new(1.0, 0.5, 0.25), 0.8)],
        world: vec![sphere(Vec3::ZERO, 1.0, 0)],
        ..Scene::default()
    }
}

#[test]
fn empty_scene_renders_its_background() {
    let scene = Scene {
        camera: camera(8),
        background: Color::new(0.2, 0.4, 1.0),
        ..Scene::default()
    };
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    assert!(img.pixels.iter().all(|&p| p == scene.background));
    assert_eq!((c.eye, c.eye_hit, c.shadow), (64, 0, 0));
}

#[test]
fn lambert_and_ambient_at_the_centre_and_background_at_the_corner() {
    let scene = lit_sphere();
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    // One light: I = sqrt(1)/2 = 0.5; C·Kd·(I + I·1) = C·0.8.
    assert_eq!(rgb(img.get(50, 50)), [204, 102, 51]);
    assert_eq!(img.get(0, 0), scene.background);
    // Every eye hit on the lit side casts one shadow ray, none blocked.
    assert_eq!(c.shadow, c.eye_hit);
    assert_eq!(c.shadow_blocked, 0);
    assert_eq!((c.reflect, c.refract), (0, 0));
}

#[test]
fn an_occluder_leaves_only_ambient() {
    let mut scene = lit_sphere();
    // Light from above, with a small sphere between it and the big one.
    scene.lights[0] = Light::point(Vec3::new(0.0, 10.0, 0.0), scene.lights[0].color);
    scene.world.push(sphere(Vec3::new(0.0, 5.0, 0.0), 0.5, 0));
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    // The top of the big sphere (seen at the centre column, upper rows)
    // faces the light but is shadowed: ambient C·Kd·I = C·0.4.
    let top = (0..50)
        .find(|&y| img.get(50, y) != scene.background)
        .unwrap();
    assert_eq!(rgb(img.get(50, top + 1)), [102, 51, 26]);
    assert!(c.shadow_blocked > 0);
}

#[test]
fn a_mirror_reflects_the_background_weighted_by_ks() {
    let mut scene = lit_sphere();
    scene.lights.clear();
    scene.materials[0] = Material {
        color: Color::ZERO,
        kd: 0.0,
        ks: 0.5,
        shine: 1.0,
        transmittance: 0.0,
        ior: 1.0,
    };
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    // The centre ray comes straight back and misses: Ks · background.
    assert!((img.get(50, 50) - scene.background * 0.5).length() < 1e-6);
    assert_eq!(c.reflect, c.eye_hit);
}

#[test]
fn depth_one_traces_no_secondary_rays_but_still_the_eye_rays_shadow_rays() {
    let mut scene = lit_sphere();
    scene.materials[0].ks = 0.5;
    scene.materials[0].shine = 1.0;
    let settings = RenderSettings {
        max_depth: 1,
        ..RenderSettings::for_scene(&scene)
    };
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    assert_eq!((c.reflect, c.refract), (0, 0));
    // Every eye hit faces the light at the eye: one shadow ray each.
    assert_eq!(c.shadow, c.eye_hit);
    assert!(c.eye_hit > 1000);
    // Centre: I = 0.5, N·L = R·V = 1: ambient + Lambert C·Kd·(0.5 + 0.5)
    // = (0.8, 0.4, 0.2), highlight 0.5·Ks = 0.25, and no mirror term:
    // (1.05, 0.65, 0.45), written clamped: (255, 166, 115).
    assert_eq!(rgb(img.get(50, 50)), [255, 166, 115]);
}

#[test]
fn glass_sphere_passes_the_centre_ray_straight_and_spawns_both_rays() {
    let mut scene = lit_sphere();
    scene.lights.clear();
    scene.materials[0] = Material {
        color: Color::ZERO,
        kd: 0.0,
        ks: 0.0,
        shine: 1.0,
        transmittance: 1.0,
        ior: 1.5,
    };
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    // At normal incidence Snell's law does not bend: straight through both
    // surfaces to the background behind (shading.rs checks the bending).
    assert!((img.get(50, 50) - scene.background).length() < 1e-5);
    // Transmitters always spawn a reflection ray too (spd-procedure.md 8).
    assert!(c.refract > 0 && c.reflect >= c.refract);
}

#[test]
fn spd_mode_shoots_corner_rays() {
    let scene = lit_sphere();
    let settings = RenderSettings {
        spd: true,
        ..RenderSettings::for_scene(&scene)
    };
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    assert_eq!((img.width, img.height), (101, 101));
    assert_eq!(c.eye, 102 * 102);
}

#[test]
fn same_image_and_counts_for_any_thread_count_and_with_supersampling() {
    let mut scene = lit_sphere();
    scene.materials[0].ks = 0.3;
    scene.materials[0].shine = 20.0;
    scene.world.push(sphere(Vec3::new(1.2, 0.8, 0.5), 0.5, 0));
    let base = RenderSettings {
        samples: 4,
        seed: 7,
        ..RenderSettings::for_scene(&scene)
    };
    let (one, c1) = run(
        &scene,
        &RenderSettings {
            threads: 1,
            ..base.clone()
        },
        AccelKind::Bvh,
    );
    let (two, c2) = run(
        &scene,
        &RenderSettings {
            threads: 2,
            ..base.clone()
        },
        AccelKind::Bvh,
    );
    let (three, _) = run(
        &scene,
        &RenderSettings {
            threads: 3,
            tile_size: 7,
            ..base.clone()
        },
        AccelKind::Bvh,
    );
    assert_eq!(one, two);
    assert_eq!(one, three);
    assert_eq!(c1, c2);
    assert_eq!(c1.eye, 101 * 101 * 4);
    // Another seed jitters differently.
    let (other, _) = run(&scene, &RenderSettings { seed: 8, ..base }, AccelKind::Bvh);
    assert_ne!(one, other);
}

#[test]
fn a_window_is_the_same_as_that_part_of_the_whole_image() {
    let scene = lit_sphere();
    for spd in [false, true] {
        let settings = RenderSettings {
            spd,
            ..RenderSettings::for_scene(&scene)
        };
        let p = PreparedScene::from_scene(
            &scene,
            AccelKind::Bvh,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        )
        .unwrap();
        let whole = p.render(&settings, None, &NoProgress).unwrap().image;
        let w = Window {
            x0: 30,
            y0: 40,
            x1: 70,
            y1: 61,
        };
        let part = p.render(&settings, Some(w), &NoProgress).unwrap().image;
        assert_eq!((part.width, part.height), (40, 21));
        for y in 0..21 {
            for x in 0..40 {
                assert_eq!(part.get(x, y), whole.get(x + 30, y + 40));
            }
        }
    }
    let settings = RenderSettings::for_scene(&scene);
    let p = PreparedScene::from_scene(
        &scene,
        AccelKind::Bvh,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let outside = Window {
        x0: 0,
        y0: 0,
        x1: 200,
        y1: 10,
    };
    assert!(p.render(&settings, Some(outside), &NoProgress).is_err());
}

#[test]
fn one_sided_polygon_seen_from_behind_is_dark_unless_two_sided() {
    // A square facing away from the camera (normal -z), lit from the eye.
    let square = Polygon::new(vec![
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
    ]);
    assert!(square.normal().z < 0.0);
    let mut scene = lit_sphere();
    scene.world = vec![Node::primitive(Shape::Polygon(square), 0)];
    let settings = RenderSettings::for_scene(&scene);
    let (img, c) = run(&scene, &settings, AccelKind::Bvh);
    // Back face, one-sided: the normal points away from the light: ambient.
    assert_eq!(rgb(img.get(50, 50)), [102, 51, 26]);
    assert_eq!(c.shadow, 0);
    let (img, c) = run(
        &scene,
        &RenderSettings {
            two_sided: true,
            ..settings
        },
        AccelKind::Bvh,
    );
    assert_eq!(rgb(img.get(50, 50)), [204, 102, 51]);
    assert_eq!(c.shadow, c.eye_hit);
}

#[test]
fn list_and_bvh_render_the_same_image() {
    let mut scene = lit_sphere();
    scene.materials.push(Material {
        ks: 0.6,
        shine: 30.0,
        ..matte(Color::new(0.3, 0.9, 0.4), 0.5)
    });
    for i in 0..60 {
        let a = i as f32 * 0.7;
        scene.world.push(sphere(
            Vec3::new(
                a.cos() * (1.0 + i as f32 * 0.05),
                a.sin() * 1.7,
                (i % 5) as f32 * 0.3,
            ),
            0.2,
            (i % 2) as u32,
        ));
    }
    let settings = RenderSettings::for_scene(&scene);
    let (a, ca) = run(&scene, &settings, AccelKind::Bvh);
    let (b, cb) = run(&scene, &settings, AccelKind::List);
    assert_eq!(a, b);
    assert_eq!(
        (ca.eye_hit, ca.shadow, ca.shadow_blocked, ca.reflect),
        (cb.eye_hit, cb.shadow, cb.shadow_blocked, cb.reflect)
    );
    assert!(ca.sphere_tests < cb.sphere_tests / 3);
}
