//! Where a generator's entities go once the emitter has mapped, cleaned up
//! and tessellated them: still in double precision, because the original
//! programs print their doubles and a byte-exact copy of their files must
//! start from the same values (spd-generators.md §2.3, §2.11).
//!
//! Two destinations: `SceneOutput` rounds everything to `f32` for a
//! `SceneSink` (glint's scenes, the `--precise` NFF writer), and
//! `original_text::OriginalNffStream` prints the numbers as the originals
//! do.

use glam::DVec3;

use super::common::{Surface, View};
use crate::math::Vec3;
use crate::scene::{white_light, Camera, Material, SceneSink};
use crate::shapes::{Cone, Patch, Polygon, Shape, Sphere};

/// The entities of an SPD database in file order, in double precision. The
/// emitter has already applied the current transformation, the polygon
/// clean-up and the tessellation.
pub(crate) trait DatabaseSink {
    fn background(&mut self, color: [f64; 3]);
    /// `view.resolution` is ignored in favour of `width` × `height`.
    fn view(&mut self, view: &View, width: u32, height: u32);
    fn light(&mut self, position: DVec3);
    fn surface(&mut self, surface: &Surface);
    fn sphere(&mut self, center: DVec3, radius: f64);
    fn cone(&mut self, base: DVec3, base_radius: f64, apex: DVec3, apex_radius: f64);
    /// At least three vertices.
    fn polygon(&mut self, vertices: &[DVec3]);
    fn patch(&mut self, positions: &[DVec3; 3], normals: &[DVec3; 3]);
}

/// Feeds a `SceneSink`, rounding every number to `f32` on the way.
pub(crate) struct SceneOutput<'a> {
    sink: &'a mut dyn SceneSink,
}

impl<'a> SceneOutput<'a> {
    pub(crate) fn new(sink: &'a mut dyn SceneSink) -> SceneOutput<'a> {
        SceneOutput { sink }
    }
}

fn out(v: DVec3) -> Vec3 {
    v.as_vec3()
}

fn out3(c: [f64; 3]) -> Vec3 {
    Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
}

impl DatabaseSink for SceneOutput<'_> {
    fn background(&mut self, color: [f64; 3]) {
        self.sink.background(out3(color));
    }

    fn view(&mut self, view: &View, width: u32, height: u32) {
        self.sink.view(&Camera {
            from: out(view.from),
            at: out(view.at),
            up: out(view.up),
            angle: view.angle as f32,
            hither: view.hither as f32,
            width,
            height,
            ..Camera::default()
        });
    }

    fn light(&mut self, position: DVec3) {
        self.sink.light(&white_light(out(position)));
    }

    fn surface(&mut self, surface: &Surface) {
        self.sink.material(&Material {
            color: out3(surface.color),
            kd: surface.kd as f32,
            ks: surface.ks as f32,
            shine: surface.shine() as f32,
            transmittance: surface.kt as f32,
            ior: surface.ior as f32,
        });
    }

    fn sphere(&mut self, center: DVec3, radius: f64) {
        self.sink.object(Shape::Sphere(Sphere::new(
            out(center),
            radius as f32,
            false,
        )));
    }

    fn cone(&mut self, base: DVec3, base_radius: f64, apex: DVec3, apex_radius: f64) {
        self.sink.object(Shape::Cone(Box::new(Cone::new(
            out(base),
            base_radius as f32,
            out(apex),
            apex_radius as f32,
            false,
        ))));
    }

    fn polygon(&mut self, vertices: &[DVec3]) {
        let vertices = vertices.iter().map(|&p| out(p)).collect();
        self.sink.object(Shape::Polygon(Polygon::new(vertices)));
    }

    fn patch(&mut self, positions: &[DVec3; 3], normals: &[DVec3; 3]) {
        self.sink.object(Shape::Patch(Box::new(Patch::new(
            positions.map(out).to_vec(),
            normals.map(out).to_vec(),
        ))));
    }
}
