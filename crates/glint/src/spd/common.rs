//! What the SPD generators share, after the SPD's own support library
//! (spd-generators.md §2): the view, light and material emitters, the
//! polygon clean-up rule (§2.7), the rotations of §2.8, the current
//! transformation of §2.9, and the switch between true curved primitives and
//! their tessellation (§2.10).
//!
//! The originals compute in double precision, so the generators do too and
//! so does the emitter; only a `DatabaseSink` that builds a glint scene
//! rounds to `f32`.

use glam::{DAffine3, DMat3, DVec3};

use super::database_sink::DatabaseSink;
use super::tessellate::Tessellator;

/// `v / |v|`, or `v` unchanged when it is the zero vector (the SPD library's
/// rule, which keeps degenerate normals at zero instead of NaN).
pub(crate) fn normalize(v: DVec3) -> DVec3 {
    let length = v.length();
    if length == 0.0 {
        v
    } else {
        v / length
    }
}

/// Right-hand rotation about +X by `angle` radians.
pub(crate) fn rotate_x(v: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    DVec3::new(v.x, v.y * c - v.z * s, v.y * s + v.z * c)
}

/// Right-hand rotation about +Z by `angle` radians.
pub(crate) fn rotate_z(v: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    DVec3::new(v.x * c - v.y * s, v.x * s + v.y * c, v.z)
}

/// Right-hand rotation of `v` about the unit `axis` (Rodrigues' formula).
pub(crate) fn rotate_about(v: DVec3, axis: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    v * c + axis.cross(v) * s + axis * (axis.dot(v) * (1.0 - c))
}

/// The camera of an SPD database; the aspect ratio is always 1.
pub(crate) struct View {
    pub from: DVec3,
    pub at: DVec3,
    pub up: DVec3,
    pub angle: f64,
    pub hither: f64,
    pub resolution: u32,
}

/// A surface as the SPD programs define it. The ambient and highlight
/// strengths (ka, kh) are not part of NFF and so are left out; the highlight
/// half-angle becomes the Phong exponent.
pub(crate) struct Surface {
    pub color: [f64; 3],
    pub kd: f64,
    pub ks: f64,
    /// Highlight half-angle in degrees: the angle at which the highlight
    /// falls to half strength.
    pub highlight_deg: f64,
    pub kt: f64,
    pub ior: f64,
}

impl Surface {
    /// The Phong exponent whose highlight is at half strength at the
    /// highlight half-angle (§2.5), with the SPD's limits for 0° and ≥ 90°.
    pub(crate) fn shine(&self) -> f64 {
        let angle = std::f64::consts::PI * self.highlight_deg / 180.0;
        if angle <= 0.0 {
            100000.0
        } else if angle >= std::f64::consts::FRAC_PI_2 {
            1.0
        } else {
            0.5f64.ln() / angle.cos().ln()
        }
    }
}

/// The SPD's usual background.
pub(crate) const SKY_BLUE: [f64; 3] = [0.078, 0.361, 0.753];

/// A current affine map (§2.9) and what it does to normals and radii.
struct Transform {
    map: DAffine3,
    /// Inverse transpose of the linear part; normals are not re-normalised
    /// afterwards (the original does not).
    normals: DMat3,
    /// Radii scale by the length of the image of the unit X vector, which
    /// is exact for the uniform scales the generators use.
    radius_scale: f64,
}

/// Turns a generator's double-precision geometry into the entities the SPD
/// library would write, following its output conventions, and hands them
/// to a `DatabaseSink`.
pub(crate) struct Emitter<'a> {
    sink: &'a mut dyn DatabaseSink,
    tessellator: Option<Tessellator>,
    transform: Option<Transform>,
    /// Reused for the polygon clean-up, so that it allocates nothing.
    scratch: Vec<DVec3>,
}

impl<'a> Emitter<'a> {
    /// `tessellation`: `None` for true curved primitives, else the
    /// resolution U of §2.10.
    pub(crate) fn new(sink: &'a mut dyn DatabaseSink, tessellation: Option<u32>) -> Emitter<'a> {
        Emitter {
            sink,
            tessellator: tessellation.map(Tessellator::new),
            transform: None,
            scratch: Vec::new(),
        }
    }

    /// Makes `map` the current transformation; `None` (or a map within
    /// 10⁻⁸ of the identity everywhere) switches it off.
    pub(crate) fn set_transform(&mut self, map: Option<DAffine3>) {
        self.transform = map
            .filter(|m| !m.abs_diff_eq(DAffine3::IDENTITY, 1e-8))
            .map(|map| Transform {
                map,
                normals: map.matrix3.inverse().transpose(),
                radius_scale: map.transform_vector3(DVec3::X).length(),
            });
    }

    pub(crate) fn background(&mut self, color: [f64; 3]) {
        self.sink.background(color);
    }

    pub(crate) fn view(&mut self, view: &View) {
        self.view_sized(view, view.resolution, view.resolution);
    }

    /// A view with a non-square image (glint's own generators; the SPD's
    /// are all square), ignoring `view.resolution`.
    pub(crate) fn view_sized(&mut self, view: &View, width: u32, height: u32) {
        self.sink.view(view, width, height);
    }

    pub(crate) fn light(&mut self, position: DVec3) {
        let position = match &self.transform {
            Some(t) => t.map.transform_point3(position),
            None => position,
        };
        self.sink.light(position);
    }

    pub(crate) fn surface(&mut self, surface: &Surface) {
        self.sink.surface(surface);
    }

    pub(crate) fn sphere(&mut self, center: DVec3, radius: f64) {
        if let Some(tessellator) = &self.tessellator {
            let (sink, transform) = (&mut *self.sink, &self.transform);
            tessellator.sphere(center, radius, &mut |p, n| {
                emit_patch(sink, transform.as_ref(), p, n)
            });
            return;
        }
        let (center, radius) = match &self.transform {
            Some(t) => (t.map.transform_point3(center), radius * t.radius_scale),
            None => (center, radius),
        };
        self.sink.sphere(center, radius);
    }

    /// A cylinder (equal radii) or truncated cone, without end caps.
    pub(crate) fn cone(&mut self, base: DVec3, base_radius: f64, apex: DVec3, apex_radius: f64) {
        if let Some(tessellator) = &self.tessellator {
            let (sink, transform) = (&mut *self.sink, &self.transform);
            tessellator.cone(base, base_radius, apex, apex_radius, &mut |p, n| {
                emit_patch(sink, transform.as_ref(), p, n)
            });
            return;
        }
        let (base, base_radius, apex, apex_radius) = match &self.transform {
            Some(t) => (
                t.map.transform_point3(base),
                base_radius * t.radius_scale,
                t.map.transform_point3(apex),
                apex_radius * t.radius_scale,
            ),
            None => (base, base_radius, apex, apex_radius),
        };
        self.sink.cone(base, base_radius, apex, apex_radius);
    }

    /// A polygon, after the clean-up rule of §2.7: consecutive vertices
    /// closer than 10⁻⁶ are merged (the earlier one goes), and what has fewer
    /// than three vertices left is not written.
    pub(crate) fn polygon(&mut self, vertices: &[DVec3]) {
        let v = &mut self.scratch;
        v.clear();
        v.extend(vertices.iter().map(|&p| match &self.transform {
            Some(t) => t.map.transform_point3(p),
            None => p,
        }));
        let mut i = 0;
        while i < v.len() {
            let next = (i + 1) % v.len();
            if v[i].distance(v[next]) < 1e-6 {
                v.remove(i);
            } else {
                i += 1;
            }
        }
        if v.len() < 3 {
            return;
        }
        self.sink.polygon(v);
    }

    /// A smooth-shaded triangle (NFF `pp 3`); not subject to the clean-up.
    pub(crate) fn patch(&mut self, positions: [DVec3; 3], normals: [DVec3; 3]) {
        emit_patch(&mut *self.sink, self.transform.as_ref(), positions, normals);
    }
}

fn emit_patch(
    sink: &mut dyn DatabaseSink,
    transform: Option<&Transform>,
    positions: [DVec3; 3],
    normals: [DVec3; 3],
) {
    let (positions, normals) = match transform {
        Some(t) => (
            positions.map(|p| t.map.transform_point3(p)),
            normals.map(|n| t.normals * n),
        ),
        None => (positions, normals),
    };
    sink.patch(&positions, &normals);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;
    use crate::scene::TreeBuilder;
    use crate::shapes::Shape;
    use crate::spd::database_sink::SceneOutput;

    #[test]
    fn shine_follows_the_half_angle_rule() {
        let s = |deg| Surface {
            color: [1.0; 3],
            kd: 1.0,
            ks: 0.0,
            highlight_deg: deg,
            kt: 0.0,
            ior: 1.0,
        };
        for (deg, shine) in [
            (37.0, 3.0827),
            (30.0, 4.81884),
            (6.7, 101.148),
            (20.0, 11.1434),
        ] {
            assert!((s(deg).shine() - shine).abs() < 1e-4 * shine, "{deg}");
        }
        assert_eq!(s(0.0).shine(), 100000.0);
        assert_eq!(s(90.0).shine(), 1.0);
    }

    #[test]
    fn clean_up_drops_repeated_vertices_and_degenerate_polygons() {
        let mut b = TreeBuilder::new("t");
        let mut scene = SceneOutput::new(&mut b);
        let mut e = Emitter::new(&mut scene, None);
        let (o, x, y) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        e.polygon(&[o, x, x + DVec3::splat(1e-9), y, o]);
        e.polygon(&[o, x, x]);
        let s = b.finish();
        assert_eq!(s.world.len(), 1);
        let Shape::Polygon(p) = &s.flat_primitives()[0].shape else {
            panic!("not a polygon")
        };
        // The later of two equal vertices stays, and the wrap-around pair
        // (last, first) counts too.
        assert_eq!(p.vertices.len(), 3);
        assert_eq!(p.vertices[1], Vec3::new(1.0, 1e-9, 1e-9));
        assert_eq!(p.vertices[2], Vec3::Y);
    }

    #[test]
    fn transform_maps_points_and_scales_radii() {
        let mut b = TreeBuilder::new("t");
        let mut scene = SceneOutput::new(&mut b);
        let mut e = Emitter::new(&mut scene, None);
        e.set_transform(Some(
            DAffine3::from_translation(DVec3::Z) * DAffine3::from_scale(DVec3::splat(2.0)),
        ));
        e.sphere(DVec3::X, 0.5);
        let s = b.finish();
        let Shape::Sphere(sp) = &s.flat_primitives()[0].shape else {
            panic!("not a sphere")
        };
        assert_eq!((sp.center, sp.radius), (Vec3::new(2.0, 0.0, 1.0), 1.0));
    }

    #[test]
    fn rotations_are_right_handed() {
        let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-15;
        let q = std::f64::consts::FRAC_PI_2;
        assert!(close(rotate_x(DVec3::Y, q), DVec3::Z));
        assert!(close(rotate_z(DVec3::X, q), DVec3::Y));
        assert!(close(rotate_about(DVec3::X, DVec3::Z, q), DVec3::Y));
    }
}
