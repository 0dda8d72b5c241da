//! The five render modes: what each traces and what it must not (counts on
//! `spd:gears:1`), and what its picture holds (small scenes made by hand).

mod common;

use common::small_scenes::{camera, matte, run};
use glint::accel::AccelKind;
use glint::formats::load::{load, LoadOptions};
use glint::render::{brightest_light, EyeRays, NoProgress, RenderMode, RenderSettings, Window};
use glint::shapes::{Polygon, Polyhedron, Shape};
use glint::{Color, Counters, Image, Light, Node, PreparedScene, Scene, Vec3};

fn gears() -> Scene {
    load("spd:gears:1", &LoadOptions::default()).unwrap().scene
}

fn settings(scene: &Scene, mode: RenderMode) -> RenderSettings {
    RenderSettings {
        width: 48,
        height: 48,
        threads: 2,
        mode,
        ..RenderSettings::for_scene(scene)
    }
}

fn tests(c: &Counters) -> u64 {
    c.sphere_tests + c.polygon_tests + c.triangle_tests + c.cone_tests + c.polyhedron_tests
}

/// Renders keeping the scene tree (the wireframe draws it).
fn render(scene: &Scene, s: &RenderSettings, window: Option<Window>) -> (Image, Counters) {
    let p = PreparedScene::new_keeping_tree(
        scene.clone(),
        AccelKind::Bvh,
        glint::CompileOptions::default(),
        &Default::default(),
    )
    .unwrap();
    let out = p.render(s, window, &NoProgress).unwrap();
    (out.image, out.counters)
}

#[test]
fn each_mode_traces_what_it_must_and_nothing_else() {
    let scene = gears();
    let count = |mode| render(&scene, &settings(&scene, mode), None).1;
    let full = count(RenderMode::Full);
    assert!(full.shadow > 0 && full.reflect > 0 && full.refract > 0);

    // No shadows: the same ray tree, no shadow ray.
    let none = count(RenderMode::NoShadows);
    assert_eq!(
        (none.eye, none.eye_hit, none.reflect, none.refract),
        (full.eye, full.eye_hit, full.reflect, full.refract)
    );
    assert_eq!((none.shadow, none.shadow_blocked), (0, 0));

    // Quick: eye rays and at most one shadow ray each, to one light.
    let quick = count(RenderMode::Quick);
    assert_eq!((quick.eye, quick.eye_hit), (full.eye, full.eye_hit));
    assert_eq!((quick.reflect, quick.refract), (0, 0));
    assert!(quick.shadow > 0 && quick.shadow <= quick.eye_hit);
    assert!(scene.lights.len() > 1 && quick.shadow < full.shadow);

    // Hidden line: one eye ray per pixel and nothing else.
    let hidden = count(RenderMode::HiddenLine);
    assert_eq!(hidden.eye, 48 * 48);
    assert_eq!(hidden.reflect + hidden.refract + hidden.shadow, 0);
    assert!(hidden.line_pixels > 0 && tests(&hidden) > 0);

    // Wireframe: no ray, no intersection test at all.
    let wire = count(RenderMode::Wireframe);
    assert_eq!(wire.total_rays(), 0);
    assert_eq!(tests(&wire) + wire.bbox_tests, 0);
    assert!(wire.segments > 0 && wire.line_pixels > 0);
}

#[test]
fn quick_is_a_full_render_at_depth_one_with_the_other_lights_off() {
    let mut scene = gears();
    // Make a dim light come first, so that "the first" and "the
    // brightest" differ.
    scene.lights[0].color = Color::splat(0.2);
    let keep = brightest_light(&scene.lights).unwrap();
    assert_ne!(keep, 0);
    let (quick, _) = render(&scene, &settings(&scene, RenderMode::Quick), None);
    let mut dark = scene.clone();
    for (i, l) in dark.lights.iter_mut().enumerate() {
        if i != keep {
            l.color = Color::ZERO;
        }
    }
    let shallow = RenderSettings {
        max_depth: 1,
        ..settings(&dark, RenderMode::Full)
    };
    let (reference, _) = render(&dark, &shallow, None);
    assert_eq!(quick, reference);
}

/// A floor facing the camera, a light off to the side, and a small ball
/// between them whose shadow falls on the middle of the floor, which the
/// camera sees.
fn shadowed_floor() -> Scene {
    let floor = Polygon::new(vec![
        Vec3::new(-4.0, -4.0, 0.0),
        Vec3::new(4.0, -4.0, 0.0),
        Vec3::new(4.0, 4.0, 0.0),
        Vec3::new(-4.0, 4.0, 0.0),
    ]);
    Scene {
        camera: camera(33),
        materials: vec![matte(Color::ONE, 0.5)],
        lights: vec![Light::point(Vec3::new(3.0, 0.0, 8.0), Color::ONE)],
        world: vec![
            Node::primitive(Shape::Polygon(floor), 0),
            common::small_scenes::sphere(Vec3::new(1.5, 0.0, 4.0), 0.5, 0),
        ],
        ..Scene::default()
    }
}

#[test]
fn without_shadows_the_shadowed_point_is_lit() {
    let scene = shadowed_floor();
    let s = |mode| RenderSettings {
        mode,
        ..RenderSettings::for_scene(&scene)
    };
    let (full, fc) = run(&scene, &s(RenderMode::Full), AccelKind::Bvh);
    let (lit, lc) = run(&scene, &s(RenderMode::NoShadows), AccelKind::Bvh);
    let ambient = 0.5 * scene.light_intensity();
    // The middle pixel sees the floor at the origin, in the ball's shadow.
    assert!((full.get(16, 16).x - ambient).abs() < 1e-6);
    assert!(lit.get(16, 16).x > ambient + 0.1);
    assert!(fc.shadow_blocked > 0);
    assert_eq!((lc.shadow, lc.shadow_blocked), (0, 0));
}

/// A triangle seen from the front, its colour known.
fn triangle_scene(size: u32) -> Scene {
    let t = Polygon::new(vec![
        Vec3::new(-2.0, -1.5, 0.0),
        Vec3::new(2.0, -1.0, 0.0),
        Vec3::new(0.5, 2.0, 0.0),
    ]);
    Scene {
        camera: camera(size),
        background: Color::new(0.0, 0.0, 0.25),
        materials: vec![matte(Color::new(1.0, 0.5, 0.0), 0.7)],
        world: vec![Node::primitive(Shape::Polygon(t), 0)],
        ..Scene::default()
    }
}

/// Where `p` lands in the image.
fn pixel_of(scene: &Scene, p: Vec3) -> (f32, f32) {
    let c = &scene.camera;
    EyeRays::new(c, c.width, c.height).project(p)
}

/// Whether a pixel within one of `(x, y)` (4-neighbours) is not `bg`.
fn line_near(image: &Image, (x, y): (f32, f32), bg: Color) -> bool {
    let (x, y) = (x.floor() as i32, y.floor() as i32);
    [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)]
        .iter()
        .any(|(dx, dy)| {
            let (px, py) = (x + dx, y + dy);
            px >= 0
                && py >= 0
                && (px as u32) < image.width
                && (py as u32) < image.height
                && image.get(px as u32, py as u32) != bg
        })
}

/// Distance from `p` to the segment `a`–`b` in the image plane.
fn distance_to_segment(p: (f32, f32), a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

/// Every line pixel lies on a projected edge, every edge is drawn along
/// its length, and every line pixel has the line colour.
fn assert_wireframe_of(scene: &Scene, image: &Image, edges: &[(Vec3, Vec3)], line: Color) {
    let bg = scene.background;
    let projected: Vec<_> = edges
        .iter()
        .map(|&(a, b)| (pixel_of(scene, a), pixel_of(scene, b)))
        .collect();
    for &(a, b) in &projected {
        for k in 1..10 {
            let s = k as f32 / 10.0;
            let p = (a.0 + (b.0 - a.0) * s, a.1 + (b.1 - a.1) * s);
            assert!(line_near(image, p, bg), "no line near {p:?} on {a:?}-{b:?}");
        }
    }
    for y in 0..image.height {
        for x in 0..image.width {
            let c = image.get(x, y);
            if c == bg {
                continue;
            }
            assert_eq!(c, line, "pixel {x},{y} is shaded");
            let centre = (x as f32 + 0.5, y as f32 + 0.5);
            let near = projected
                .iter()
                .any(|&(a, b)| distance_to_segment(centre, a, b) < 0.75);
            assert!(near, "pixel {x},{y} is on no edge");
        }
    }
}

#[test]
fn a_wireframe_triangle_is_its_three_edges_in_its_colour() {
    let scene = triangle_scene(64);
    let (image, counters) = render(&scene, &settings_of(&scene, RenderMode::Wireframe), None);
    let v = match &scene.world[0] {
        Node::Primitive(p) => match &p.shape {
            Shape::Polygon(p) => p.vertices.clone(),
            _ => unreachable!(),
        },
        _ => unreachable!(),
    };
    let edges = [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])];
    assert_wireframe_of(&scene, &image, &edges, Color::new(1.0, 0.5, 0.0));
    assert_eq!(counters.segments, 3);
    // Inside and outside the triangle: background, no shading.
    let (cx, cy) = pixel_of(&scene, Vec3::new(0.2, -0.1, 0.0));
    assert_eq!(image.get(cx as u32, cy as u32), scene.background);
    assert_eq!(image.get(1, 1), scene.background);
}

fn settings_of(scene: &Scene, mode: RenderMode) -> RenderSettings {
    RenderSettings {
        mode,
        ..RenderSettings::for_scene(scene)
    }
}

#[test]
fn a_wireframe_cube_shows_all_twelve_edges_hidden_or_not() {
    let mut scene = triangle_scene(96);
    scene.camera.from = Vec3::new(6.0, 5.0, 9.0);
    let cube = Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    scene.world = vec![Node::primitive(Shape::Polyhedron(Box::new(cube)), 0)];
    let (image, counters) = render(&scene, &settings_of(&scene, RenderMode::Wireframe), None);
    let corner = |i: u32| {
        Vec3::new(
            if i & 1 == 0 { -1.0 } else { 1.0 },
            if i & 2 == 0 { -1.0 } else { 1.0 },
            if i & 4 == 0 { -1.0 } else { 1.0 },
        )
    };
    let mut edges = Vec::new();
    for i in 0..8 {
        for bit in [1, 2, 4] {
            if i & bit == 0 {
                edges.push((corner(i), corner(i | bit)));
            }
        }
    }
    assert_wireframe_of(&scene, &image, &edges, Color::new(1.0, 0.5, 0.0));
    assert_eq!(counters.segments, 12);
}

#[test]
fn wireframe_lines_behind_the_eye_are_clipped_not_wrapped() {
    // The eye inside a long triangle: its far part is in view, the part
    // behind the eye must not come back mirrored.
    let mut scene = triangle_scene(64);
    scene.world = vec![Node::primitive(
        Shape::Polygon(Polygon::new(vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, -1.0, 30.0),
        ])),
        0,
    )];
    let (image, _) = render(&scene, &settings_of(&scene, RenderMode::Wireframe), None);
    // The near edge is in view (y = -1 at z = 0 is below the centre); all
    // lines are in the lower half, where the floor-like triangle goes.
    let drawn: Vec<(u32, u32)> = (0..64)
        .flat_map(|y| (0..64).map(move |x| (x, y)))
        .filter(|&(x, y)| image.get(x, y) != scene.background)
        .collect();
    assert!(!drawn.is_empty());
    assert!(
        drawn.iter().all(|&(_, y)| y >= 32),
        "a line above the horizon"
    );
}

/// A square at z = 0 with a wider square in front of it (z = 1) hiding
/// the middle of its right edge.
fn overlapping_squares() -> Scene {
    let square = |x0: f32, y0: f32, x1: f32, y1: f32, z: f32| {
        Node::primitive(
            Shape::Polygon(Polygon::new(vec![
                Vec3::new(x0, y0, z),
                Vec3::new(x1, y0, z),
                Vec3::new(x1, y1, z),
                Vec3::new(x0, y1, z),
            ])),
            0,
        )
    };
    let mut scene = triangle_scene(96);
    scene.world = vec![
        square(-2.0, -2.0, 2.0, 2.0, 0.0),
        square(-1.0, -1.0, 3.0, 1.0, 1.0),
    ];
    scene
}

#[test]
fn hidden_line_draws_visible_edges_only() {
    let scene = overlapping_squares();
    let (image, counters) = render(&scene, &settings_of(&scene, RenderMode::HiddenLine), None);
    let black = Color::ZERO;
    assert!(image.pixels.iter().all(|&c| c == black || c == Color::ONE));
    assert_eq!(
        counters.line_pixels,
        image.pixels.iter().filter(|&&c| c == Color::ONE).count() as u64
    );
    let at = |x: f32, y: f32, z: f32| pixel_of(&scene, Vec3::new(x, y, z));
    // The back square's right edge: hidden in the middle, visible low down.
    assert!(!line_near(&image, at(2.0, 0.0, 0.0), black));
    assert!(line_near(&image, at(2.0, -1.7, 0.0), black));
    // The front square's edges, over the back square and over nothing
    // (its right edge is outside the picture); its top and bottom are
    // found from the neighbours above and below, the back square's sides
    // from those left and right.
    assert!(line_near(&image, at(-1.0, 0.0, 1.0), black));
    assert!(line_near(&image, at(2.2, 1.0, 1.0), black));
    assert!(line_near(&image, at(0.0, 1.0, 1.0), black));
    assert!(line_near(&image, at(0.0, -1.0, 1.0), black));
    assert!(line_near(&image, at(2.2, -1.0, 1.0), black));
    assert!(line_near(&image, at(-2.0, 0.0, 0.0), black));
    // Not the diagonal the triangulation put across each square.
    assert!(!line_near(&image, at(1.0, 0.0, 1.0), black));
    assert!(!line_near(&image, at(-1.5, 1.5, 0.0), black));
}

#[test]
fn hidden_line_finds_the_creases_of_a_cube() {
    let mut scene = triangle_scene(96);
    scene.camera.from = Vec3::new(6.0, 5.0, 9.0);
    let cube = Polyhedron::cuboid(Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    scene.world = vec![Node::primitive(Shape::Polyhedron(Box::new(cube)), 0)];
    let (image, _) = render(&scene, &settings_of(&scene, RenderMode::HiddenLine), None);
    let black = Color::ZERO;
    let at = |x: f32, y: f32, z: f32| pixel_of(&scene, Vec3::new(x, y, z));
    // The three edges from the corner nearest the eye are creases between
    // visible faces; the middles of faces are not lines.
    for p in [at(0.0, 1.0, 1.0), at(1.0, 0.0, 1.0), at(1.0, 1.0, 0.0)] {
        assert!(line_near(&image, p, black), "{p:?}");
    }
    assert!(!line_near(&image, at(0.0, 0.0, 1.0), black));
    assert!(!line_near(&image, at(1.0, 0.0, 0.0), black));
}

/// A hidden-line pixel depends on its four neighbours: a strip one pixel
/// wide, at every column and every row, is exactly that strip of the whole
/// picture (its neighbours outside the strip traced too).
#[test]
fn hidden_line_strips_one_pixel_wide_match_the_whole_picture() {
    let scene = gears();
    let s = settings(&scene, RenderMode::HiddenLine);
    let (full, _) = render(&scene, &s, None);
    let lines = |image: &Image| image.pixels.iter().filter(|c| c.x > 0.5).count();
    assert!(lines(&full) > 100, "the gears have edges to draw");
    for k in 0..48 {
        for window in [
            Window {
                x0: k,
                y0: 0,
                x1: k + 1,
                y1: 48,
            },
            Window {
                x0: 0,
                y0: k,
                x1: 48,
                y1: k + 1,
            },
        ] {
            let (strip, _) = render(&scene, &s, Some(window));
            for y in window.y0..window.y1 {
                for x in window.x0..window.x1 {
                    assert_eq!(
                        strip.get(x - window.x0, y - window.y0),
                        full.get(x, y),
                        "{window:?} at {x},{y}"
                    );
                }
            }
        }
    }
}

#[test]
fn every_mode_crops_to_exactly_the_full_images_pixels() {
    let scene = gears();
    for mode in RenderMode::ALL {
        for spd in [false, true] {
            let s = RenderSettings {
                spd,
                samples: if spd { 1 } else { 4 },
                ..settings(&scene, mode)
            };
            let (full, _) = render(&scene, &s, None);
            for w in [
                (0, 0, 48, 48),
                (5, 7, 18, 30),
                (47, 0, 48, 1),
                (13, 17, 46, 20),
            ] {
                let window = Window {
                    x0: w.0,
                    y0: w.1,
                    x1: w.2,
                    y1: w.3,
                };
                let (crop, _) = render(&scene, &s, Some(window));
                for y in window.y0..window.y1 {
                    for x in window.x0..window.x1 {
                        assert_eq!(
                            crop.get(x - window.x0, y - window.y0)
                                .to_array()
                                .map(f32::to_bits),
                            full.get(x, y).to_array().map(f32::to_bits),
                            "{mode} spd {spd} {w:?} at {x},{y}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn wireframe_follows_instances_and_both_csg_operands() {
    let text = "eyep 0 0 10\nlookp 0 0 0\nup 0 1 0\nfov 40\nscreen 64 64\n\
                surface red diffuse 1 0 0\n\
                name ball sphere 1 0 0 0\n\
                object red ball translate 1.5 0 0\n\
                difference box -1 -1 -1 1 1 1 sphere 1.2 0 0 0 end translate -1.5 0 0\n";
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.ray");
    std::fs::write(&path, text).unwrap();
    let scene = load(path.to_str().unwrap(), &LoadOptions::default())
        .unwrap()
        .scene;
    let (image, counters) = render(&scene, &settings_of(&scene, RenderMode::Wireframe), None);
    // The instance's sphere (4 circles) and the difference's box (12
    // edges) and sphere (4 circles), all drawn.
    assert_eq!(counters.segments, 12 + 8 * 32);
    let at = |x: f32, y: f32, z: f32| pixel_of(&scene, Vec3::new(x, y, z));
    let bg = scene.background;
    // The moved sphere's outline, in its surface's colour.
    let (x, y) = at(2.5, 0.0, 0.0);
    assert!(line_near(&image, (x - 0.5, y), bg));
    assert!(image.pixels.contains(&Color::new(1.0, 0.0, 0.0)));
    // The box's corner (kept by the difference) and the subtracted
    // sphere's equator (drawn though it removes material).
    assert!(line_near(&image, at(-2.5, 1.0, 1.0), bg));
    assert!(line_near(&image, at(-1.5, 1.2, 0.0), bg));
}
