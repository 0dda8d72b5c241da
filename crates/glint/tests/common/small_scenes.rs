//! Small scenes built in code for the renderer tests, and a way to render
//! them: a camera on the +z axis looking at the origin, matte materials,
//! spheres, and the image and counters of one render.

use glint::accel::{AccelKind, AccelOptions};
use glint::render::{quantize, NoProgress, RenderSettings};
use glint::shapes::{Shape, Sphere};
use glint::PreparedScene;
use glint::{Camera, Color, Counters, Image, Material, Node, PolygonMode, Scene, Vec3};

/// A square image seen from (0, 0, 10) toward the origin, 30° wide.
pub fn camera(size: u32) -> Camera {
    Camera {
        from: Vec3::new(0.0, 0.0, 10.0),
        at: Vec3::ZERO,
        up: Vec3::Y,
        angle: 30.0,
        hither: 1.0,
        width: size,
        height: size,
        ..Camera::default()
    }
}

pub fn matte(color: Color, kd: f32) -> Material {
    Material {
        color,
        kd,
        ks: 0.0,
        shine: 0.0,
        transmittance: 0.0,
        ior: 1.0,
    }
}

pub fn sphere(center: Vec3, radius: f32, material: u32) -> Node {
    Node::primitive(Shape::Sphere(Sphere::new(center, radius, false)), material)
}

/// Renders `scene` with `accel` (polygons triangulated).
pub fn run(scene: &Scene, settings: &RenderSettings, accel: AccelKind) -> (Image, Counters) {
    let p = PreparedScene::from_scene(
        scene,
        accel,
        PolygonMode::Triangulate,
        &AccelOptions::default(),
    )
    .unwrap();
    let out = p.render(settings, None, &NoProgress).unwrap();
    (out.image, out.counters)
}

/// A colour as the 8-bit levels written to an image file.
pub fn rgb(c: Color) -> [u8; 3] {
    c.to_array().map(quantize)
}

/// Every ray count of the SPD procedure (items 12–14): what no scheme,
/// cache or polygon test may change.
pub fn ray_counts(c: &Counters) -> [u64; 7] {
    [
        c.eye,
        c.eye_hit,
        c.reflect,
        c.refract,
        c.total_internal,
        c.shadow,
        c.shadow_blocked,
    ]
}
