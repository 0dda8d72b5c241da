//! The shading model of nff.md, pixel by pixel, on scenes built so that the
//! expected colours can be worked out by hand: coloured lights at N·L < 1
//! off the centre of the image, the Phong highlight, a scene without
//! lights, normals turned for transmitters and two-sided surfaces, total
//! internal reflection and refraction that bends. Each expected value is
//! derived in the comment above it from the spec, not from what glint prints.

mod common;

use common::small_scenes::{matte, run, sphere};
use glint::accel::AccelKind;
use glint::render::RenderSettings;
use glint::shapes::{Polygon, Shape};
use glint::{Camera, Color, Light, Material, Node, Scene, Vec3};

/// 101 × 101 pixels from (0, 0, 10) toward the origin, with tan(angle/2) =
/// 1/4: pixel column `x` of row 50 looks at the point ((x − 50)/20, 0, 0)
/// of the plane z = 0 (10 · 0.25 · (x − 50)/50; nff.md measures the angle
/// between the centres of the outer pixels).
fn camera() -> Camera {
    Camera {
        angle: 2.0 * 0.25f32.atan().to_degrees(),
        ..common::small_scenes::camera(101)
    }
}

const BACKGROUND: Color = Color::new(0.1, 0.2, 0.3);

/// The plane z = 0 as a square of side 20, front (+z) toward the camera.
fn ground(material: u32) -> Node {
    let square = Polygon::new(vec![
        Vec3::new(-10.0, -10.0, 0.0),
        Vec3::new(10.0, -10.0, 0.0),
        Vec3::new(10.0, 10.0, 0.0),
        Vec3::new(-10.0, 10.0, 0.0),
    ]);
    assert!((square.normal() - Vec3::Z).length() < 1e-6);
    Node::primitive(Shape::Polygon(square), material)
}

/// A square of side 4 through the origin whose normal `normal` lies in the
/// y–z plane, tilted away from the eye rays.
fn tilted_square(normal: Vec3, material: u32) -> Node {
    let a = Vec3::X * 2.0;
    let b = normal.cross(Vec3::X) * 2.0;
    let square = Polygon::new(vec![-a - b, a - b, a + b, -a + b]);
    assert!((square.normal() - normal).length() < 1e-6);
    Node::primitive(Shape::Polygon(square), material)
}

fn scene(lights: Vec<Light>, materials: Vec<Material>, world: Vec<Node>) -> Scene {
    Scene {
        camera: camera(),
        background: BACKGROUND,
        lights,
        materials,
        world,
        ..Scene::default()
    }
}

fn render(scene: &Scene) -> (glint::Image, glint::Counters) {
    run(scene, &RenderSettings::for_scene(scene), AccelKind::Bvh)
}

/// Pixel colours are compared unquantised, to well under one 8-bit level.
fn assert_color(got: Color, want: Color, what: &str) {
    assert!(
        (got - want).abs().max_element() < 2e-4,
        "{what}: got {got:?}, want {want:?}"
    );
}

#[test]
fn two_coloured_lights_off_the_centre_at_n_dot_l_below_one() {
    // C = (1, 0.5, 0.25), Kd = 0.8: C·Kd = (0.8, 0.4, 0.2).
    let red = Light::point(Vec3::new(5.0, 0.0, 4.0), Color::new(1.0, 0.0, 0.0));
    let cyan = Light::point(Vec3::new(2.0, -8.0, 6.0), Color::new(0.0, 1.0, 0.5));
    let s = scene(
        vec![red, cyan],
        vec![matte(Color::new(1.0, 0.5, 0.25), 0.8)],
        vec![ground(0)],
    );
    let (img, c) = render(&s);
    // L = 2 lights: I = √2/4 = 0.353553.
    let i = 2f32.sqrt() / 4.0;
    // Column 90 sees P = (2, 0, 0), N = +z.
    // Red: P→light (3, 0, 4), |5|, N·L = 0.8 → I·(1,0,0)⊙(0.8,0.4,0.2)·0.8 = I·(0.64, 0, 0).
    // Cyan: P→light (0, −8, 6), |10|, N·L = 0.6 → I·(0,1,0.5)⊙(0.8,0.4,0.2)·0.6 = I·(0, 0.24, 0.06).
    // Ambient I·(0.8, 0.4, 0.2). Sum: I·(1.44, 0.64, 0.26) = (0.509117, 0.226274, 0.091924).
    assert_color(
        img.get(90, 50),
        Color::new(1.44, 0.64, 0.26) * i,
        "column 90",
    );
    // Column 70 sees P = (1, 0, 0).
    // Red: (4, 0, 4), N·L = 1/√2 = 0.707107 → I·(0.565685, 0, 0).
    // Cyan: (1, −8, 6), |√101|, N·L = 6/√101 = 0.597022 → I·(0, 0.238809, 0.059702).
    // Sum with ambient: I·(1.365685, 0.638809, 0.259702).
    assert_color(
        img.get(70, 50),
        Color::new(1.365685, 0.638809, 0.259702) * i,
        "column 70",
    );
    // Every eye ray hits the ground, which faces both lights: two shadow
    // rays each, none blocked.
    assert_eq!(c.eye_hit, 101 * 101);
    assert_eq!((c.shadow, c.shadow_blocked), (2 * 101 * 101, 0));
}

#[test]
fn three_lights_share_the_intensity_and_each_is_shadowed_apart() {
    // Three white lights, each straight above a different point of the
    // ground, and one small sphere (radius 0.5) that hides the third from
    // column 90. C·Kd = (0.5, 0.5, 0.5).
    let white = |x: f32| Light::point(Vec3::new(x, 0.0, 4.0), Color::ONE);
    let s = scene(
        vec![white(2.0), white(-1.0), white(5.0)],
        vec![matte(Color::ONE, 0.5)],
        vec![ground(0), sphere(Vec3::new(3.5, 0.0, 2.0), 0.5, 0)],
    );
    let (img, c) = render(&s);
    // L = 3: I = √3/6 = 0.288675.
    let i = 3f32.sqrt() / 6.0;
    // Column 90, P = (2, 0, 0):
    //   light at x = 2: (0, 0, 4), N·L = 1;
    //   light at x = −1: (−3, 0, 4), N·L = 0.8;
    //   light at x = 5: (3, 0, 4) passes (3.5, 0, 2) at distance 0 — blocked.
    // 0.5·I·(1 + 1 + 0.8) = 1.4·I = 0.404145 in every channel.
    assert_color(img.get(90, 50), Color::splat(1.4 * i), "column 90");
    assert!(c.shadow_blocked > 0);
}

#[test]
fn the_phong_highlight_is_white_and_follows_the_exponent() {
    // C = (0.2, 0.4, 0.6), Kd = 0.5, Ks = 0.5, Shine = 4; one light (I = 0.5).
    let s = scene(
        vec![Light::point(Vec3::new(3.0, 0.0, 4.0), Color::ONE)],
        vec![Material {
            ks: 0.5,
            shine: 4.0,
            ..matte(Color::new(0.2, 0.4, 0.6), 0.5)
        }],
        vec![ground(0)],
    );
    let (img, c) = render(&s);
    // Centre pixel, P = 0, N = +z, V = +z. L = (0.6, 0, 0.8), N·L = 0.8;
    // R = 2(N·L)N − L = (−0.6, 0, 0.8), R·V = 0.8, 0.8⁴ = 0.4096.
    // Ambient 0.5·(0.1, 0.2, 0.3) = (0.05, 0.1, 0.15).
    // Light 0.5·((0.1, 0.2, 0.3)·0.8 + 0.5·0.4096) = (0.1424, 0.1824, 0.2224).
    // Mirror ray straight up misses: Ks·background = (0.05, 0.1, 0.15).
    // Sum: (0.2424, 0.3824, 0.5224).
    assert_color(
        img.get(50, 50),
        Color::new(0.2424, 0.3824, 0.5224),
        "centre",
    );
    assert_eq!(c.reflect, c.eye_hit);
}

#[test]
fn a_scene_without_lights_shows_the_ambient_term_at_full_intensity() {
    // nff.md's √L/(2L) has no value for L = 0; glint takes the ambient
    // intensity as 1 there (Scene::light_intensity), so the surface shows
    // C·Kd = (0.6, 0.3, 0.15) and no shadow ray is cast.
    let s = scene(
        vec![],
        vec![matte(Color::new(1.0, 0.5, 0.25), 0.6)],
        vec![ground(0)],
    );
    let (img, c) = render(&s);
    assert_color(img.get(13, 77), Color::new(0.6, 0.3, 0.15), "pixel");
    assert_eq!((c.eye_hit, c.shadow), (101 * 101, 0));
}

/// The back of a square tilted 60° from the eye rays (normal
/// (0, sin 60°, −cos 60°), away from the camera), lit from the eye.
/// Turned toward the eye ray the normal is N = (0, −0.866025, 0.5) and the
/// light straight up gives N·L = 0.5 at the centre pixel.
fn back_of_tilted_square(material: Material) -> Scene {
    let away = Vec3::new(0.0, 60f32.to_radians().sin(), -0.5);
    scene(
        vec![Light::point(Vec3::new(0.0, 0.0, 10.0), Color::ONE)],
        vec![material],
        vec![tilted_square(away, 0)],
    )
}

#[test]
fn transmitters_and_two_sided_surfaces_turn_the_normal_toward_the_ray() {
    // Opaque, one-sided: the back face keeps its normal, which points away
    // from the light: no shadow ray, ambient C·Kd·I = 0.6·0.5 = 0.3.
    let opaque = back_of_tilted_square(matte(Color::ONE, 0.6));
    let (img, c) = render(&opaque);
    assert_color(img.get(50, 50), Color::splat(0.3), "one-sided");
    assert_eq!(c.shadow, 0);
    // Two-sided: ambient 0.3 + I·Kd·(N·L) = 0.5·0.6·0.5 = 0.15 → 0.45.
    let settings = RenderSettings {
        two_sided: true,
        ..RenderSettings::for_scene(&opaque)
    };
    let (img, c) = run(&opaque, &settings, AccelKind::Bvh);
    assert_color(img.get(50, 50), Color::splat(0.45), "two-sided");
    assert_eq!(c.shadow, c.eye_hit);
    // A transmitter (T = 0.5, ior 1, so the ray goes on unbent to the
    // background) is two-sided on its own: 0.45 + T·background
    // = (0.5, 0.55, 0.6); its reflection has weight Ks = 0.
    let glass = back_of_tilted_square(Material {
        transmittance: 0.5,
        ..matte(Color::ONE, 0.6)
    });
    let (img, c) = render(&glass);
    assert_color(img.get(50, 50), Color::new(0.5, 0.55, 0.6), "transmitter");
    assert_eq!(c.shadow, c.eye_hit);
    assert_eq!((c.refract, c.reflect), (c.eye_hit, c.eye_hit));
}

#[test]
fn total_internal_reflection_weighs_the_mirror_ray_by_max_of_ks_and_t() {
    // Seen from behind, the transmitter's eye ray is inside the glass
    // (ior 1.5) and meets the surface at 60°: sin 60° · 1.5 = 1.299 > 1,
    // total internal reflection. No lights, Kd = 0: only the mirror ray,
    // which leaves along (0, −0.866, −0.5) and misses: max(Ks, T) = 0.7
    // times the background = (0.07, 0.14, 0.21).
    let mut s = back_of_tilted_square(Material {
        ks: 0.2,
        shine: 1.0,
        transmittance: 0.7,
        ior: 1.5,
        ..matte(Color::ONE, 0.0)
    });
    s.lights.clear();
    let (img, c) = render(&s);
    assert_color(img.get(50, 50), BACKGROUND * 0.7, "inside");
    assert_eq!(c.refract, 0);
    assert_eq!(c.total_internal, c.eye_hit);
    assert_eq!(c.reflect, c.eye_hit);
    // From the front the ray enters (sin θt = 0.866/1.5 = 0.577 < 1): the
    // mirror ray has weight Ks and the refracted ray T, both miss:
    // (0.2 + 0.7)·background = (0.09, 0.18, 0.27).
    s.world = vec![tilted_square(
        Vec3::new(0.0, 60f32.to_radians().sin(), 0.5),
        0,
    )];
    let (img, c) = render(&s);
    assert_color(img.get(50, 50), BACKGROUND * 0.9, "outside");
    assert_eq!((c.refract, c.total_internal), (c.eye_hit, 0));
}

#[test]
fn refraction_bends_the_ray_by_snells_law() {
    // The centre eye ray d = (0, 0, −1) enters a glass square (T = 0.8,
    // ior 1.5) whose front normal n = (0, 0.866025, 0.5) makes 60° with −d.
    // Snell: η = 1/1.5, cos θi = 0.5, cos θt = √(1 − η²·0.75) = 0.816497;
    // t = η·d + (η·cos θi − cos θt)·n = (0, −0.418432, −0.908248).
    // At z = −5 that is 5/0.908248 = 5.505103 along: y = −2.303510.
    // A green sphere there catches the bent ray, a red one on the axis
    // would catch it unbent. No lights: the hit shows C·Kd·1.
    let glass = Material {
        transmittance: 0.8,
        ior: 1.5,
        ..matte(Color::ONE, 0.0)
    };
    let front = Vec3::new(0.0, 60f32.to_radians().sin(), 0.5);
    let s = scene(
        vec![],
        vec![
            glass,
            matte(Color::new(0.0, 1.0, 0.0), 1.0),
            matte(Color::new(1.0, 0.0, 0.0), 1.0),
        ],
        vec![
            tilted_square(front, 0),
            sphere(Vec3::new(0.0, -2.30351, -5.0), 0.3, 1),
            sphere(Vec3::new(0.0, 0.0, -5.0), 0.3, 2),
        ],
    );
    let (img, c) = render(&s);
    // T · green; the mirror ray (0, 0.866, −0.5) has weight Ks = 0.
    assert_color(img.get(50, 50), Color::new(0.0, 0.8, 0.0), "centre");
    assert!(c.refract > 0);
}
