//! Rayshade's texture coordinates ("inverse mapping", spec 11.2) of the
//! primitives whose intersection code does not compute them: sphere,
//! cylinder, cone, triangle (plain and with explicit uv) and polygon. The
//! geometry module calls these for the one hit that is shaded, in the
//! primitive's own space; the primitives stay as they are. Where the spec
//! says a rule was checked against Rayshade by rendering, the tests below
//! hold the same landmarks.
//!
//! Besides uv, the functions give the directions in which u and v increase
//! (∂p/∂u and ∂p/∂v where those exist), for bump mapping from uv slopes
//! (spec 14.5), which normalises them.

use super::axis_frame::{axis_frame, turn_around};
use crate::math::Vec3;
use glam::Vec2;
use std::f32::consts::{PI, TAU};

/// Rayshade's tolerance (spec: EPS), here the width of the polar caps in
/// which a sphere's u is 0.
const EPS: f32 = 1e-5;

/// The uv of point `p` on the sphere around `centre`, with ∂p/∂u and
/// ∂p/∂v. With n the unit vector from the centre to `p`:
/// v = acos(−n_z)/π (0 at the bottom pole, 1 at the top); u = 0 within EPS
/// of the poles in v, else acos(n_x / sin πv)/2π, replaced by 1 − u where
/// n_y ≤ 0. So u = 0 and v = ½ where +x pierces the sphere, u grows
/// towards +y, and the seam is the half-meridian through +x.
///
/// On the seam itself (n_y = 0, n_x > 0) the rule as written gives u = 1,
/// not 0 (the same meridian); it is kept so, as Rayshade computes it.
/// sin πv is taken as √(n_x² + n_y²), which it equals, without the
/// rounding of going through v.
///
/// At the poles, where ∂p/∂u vanishes, the u = 0 meridian's direction of
/// u is given instead, at the length it has on the equator. A negative
/// radius (an inside-only sphere) is taken by its size.
pub fn sphere_uv(centre: Vec3, radius: f32, p: Vec3) -> (Vec2, Vec3, Vec3) {
    let r = radius.abs();
    let Some(n) = (p - centre).try_normalize() else {
        // The centre: no direction at all; as the bottom pole.
        return (Vec2::ZERO, Vec3::Y * (TAU * r), Vec3::X * (PI * r));
    };
    let v = (-n.z).clamp(-1.0, 1.0).acos() / PI;
    let rho = (n.x * n.x + n.y * n.y).sqrt();
    if !(EPS..=1.0 - EPS).contains(&v) || rho == 0.0 {
        let dpdv = Vec3::new(-n.z, 0.0, rho) * (PI * r);
        return (Vec2::new(0.0, v), Vec3::Y * (TAU * r), dpdv);
    }
    let (cos_phi, sin_phi) = (n.x / rho, n.y / rho);
    let mut u = cos_phi.clamp(-1.0, 1.0).acos() / TAU;
    if n.y <= 0.0 {
        u = 1.0 - u;
    }
    // p = centre + r·(sin θ cos φ, sin θ sin φ, −cos θ) with θ = πv and
    // φ = 2πu, differentiated.
    let dpdu = Vec3::new(-n.y, n.x, 0.0) * (TAU * r);
    let dpdv = Vec3::new(-n.z * cos_phi, -n.z * sin_phi, rho) * (PI * r);
    (Vec2::new(u, v), dpdu, dpdv)
}

/// The uv of point `p` on the cylinder from `bottom` along the unit
/// `axis_unit` for `length`, with ∂p/∂u and ∂p/∂v: v runs from 0 at the
/// bottom to 1 at the top, u is the turn around the axis from the
/// direction Rayshade's axis frame gives (`axis_frame`: +x for an axis
/// along +z, u growing towards +y).
pub fn cylinder_uv(bottom: Vec3, axis_unit: Vec3, length: f32, p: Vec3) -> (Vec2, Vec3, Vec3) {
    let q = p - bottom;
    let along = q.dot(axis_unit);
    let frame = axis_frame(axis_unit);
    let u = turn_around(q, frame);
    let radial = q - axis_unit * along;
    let dpdu = around(axis_unit, radial, frame);
    (Vec2::new(u, along / length), dpdu, axis_unit * length)
}

/// The uv of point `p` on the truncated cone between `narrow` (radius
/// `narrow_radius`) and `wide` (radius `wide_radius`), with ∂p/∂u and
/// ∂p/∂v: v runs from 0 at the narrow end to 1 at the wide one, and u is
/// as for a cylinder whose axis points from the narrow end to the wide one.
///
/// Contract: the narrow end comes first. Rayshade swaps the ends of a
/// `cone` whose top radius is the smaller (spec 11.2), which turns both v
/// and the direction u runs in; `narrow_first` does that swap. The radii
/// only tilt ∂p/∂v along the cone's slant; v is measured from the first
/// end whatever they are.
pub fn cone_uv(
    narrow: Vec3,
    narrow_radius: f32,
    wide: Vec3,
    wide_radius: f32,
    p: Vec3,
) -> (Vec2, Vec3, Vec3) {
    let d = wide - narrow;
    let length = d.length();
    let w = d / length;
    let q = p - narrow;
    let along = q.dot(w);
    let frame = axis_frame(w);
    let u = turn_around(q, frame);
    let radial = q - w * along;
    let dpdu = around(w, radial, frame);
    // The surface point at (u, v) is narrow + v·d + r(v)·(its radial
    // direction), with r linear from one end's radius to the other's.
    let outward = radial.try_normalize().unwrap_or(frame.0);
    let dpdv = d + outward * (wide_radius - narrow_radius);
    (Vec2::new(u, along / length), dpdu, dpdv)
}

/// The ends of a Rayshade `cone` (bottom, its radius, top, its radius) in
/// the order `cone_uv` wants: swapped when the top radius is the smaller.
pub fn narrow_first(
    bottom: Vec3,
    bottom_radius: f32,
    top: Vec3,
    top_radius: f32,
) -> (Vec3, f32, Vec3, f32) {
    if top_radius < bottom_radius {
        (top, top_radius, bottom, bottom_radius)
    } else {
        (bottom, bottom_radius, top, top_radius)
    }
}

/// ∂p/∂u around a unit axis: a full turn of u goes once round the circle
/// of radius |radial|. On the axis, where it vanishes, the direction u
/// starts out in.
fn around(axis: Vec3, radial: Vec3, frame: (Vec3, Vec3)) -> Vec3 {
    if radial == Vec3::ZERO {
        frame.1
    } else {
        axis.cross(radial) * TAU
    }
}

/// The uv of a triangle hit with barycentric weights `b1 + b2 + b3 = 1` of
/// its vertices as written (also for a Phong triangle whose normal was
/// reversed): v = b3, u = b2/(b1 + b2), so p1 ↦ (0, 0), p2 ↦ (1, 0) and p3
/// ↦ (0, 1). At p3, where b1 + b2 = 0 (v = 1), u is 0.
pub fn triangle_uv(b1: f32, b2: f32, b3: f32) -> Vec2 {
    let s = b1 + b2;
    let u = if s == 0.0 || b3 == 1.0 { 0.0 } else { b2 / s };
    Vec2::new(u, b3)
}

/// The uv of a `triangleuv` hit: the vertices' uv weighted by the hit's
/// barycentric weights of the vertices as written.
pub fn interpolated_uv(b: [f32; 3], uvs: [Vec2; 3]) -> Vec2 {
    uvs[0] * b[0] + uvs[1] * b[1] + uvs[2] * b[2]
}

/// The uv of a polygon hit: the point's x and y in the polygon's own
/// (untransformed) space, whatever the polygon's orientation.
pub fn polygon_uv(p: Vec3) -> Vec2 {
    Vec2::new(p.x, p.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec2, b: Vec2) -> bool {
        (a - b).length() < 1e-5
    }

    /// Moving by `h` along ∂p/∂u changes u by about `h` and not v, and the
    /// other way round, and both stay on the surface (`on`).
    fn derivatives_hold(
        uv_at: impl Fn(Vec3) -> (Vec2, Vec3, Vec3),
        on: impl Fn(Vec3) -> f32,
        p: Vec3,
    ) {
        let h = 1e-3;
        let (uv, dpdu, dpdv) = uv_at(p);
        let (uv_u, _, _) = uv_at(p + dpdu * h);
        let (uv_v, _, _) = uv_at(p + dpdv * h);
        assert!(
            ((uv_u.x - uv.x) / h - 1.0).abs() < 2e-2,
            "u along dpdu at {p:?}"
        );
        assert!((uv_u.y - uv.y).abs() < 2e-4, "v along dpdu at {p:?}");
        assert!(
            ((uv_v.y - uv.y) / h - 1.0).abs() < 2e-2,
            "v along dpdv at {p:?}"
        );
        assert!((uv_v.x - uv.x).abs() < 2e-4, "u along dpdv at {p:?}");
        assert!(on(p + dpdu * h).abs() < 1e-3 && on(p + dpdv * h).abs() < 1e-3);
    }

    #[test]
    fn sphere_landmarks() {
        let c = Vec3::new(1.0, 2.0, 3.0);
        let r = 2.0;
        let at = |n: Vec3| sphere_uv(c, r, c + n.normalize() * r).0;
        // +y: a quarter turn from +x on the equator; then −x, −y.
        assert!(close(at(Vec3::Y), Vec2::new(0.25, 0.5)));
        assert!(close(at(-Vec3::X), Vec2::new(0.5, 0.5)));
        assert!(close(at(-Vec3::Y), Vec2::new(0.75, 0.5)));
        assert!(close(at(Vec3::new(1.0, 1.0, 0.0)), Vec2::new(0.125, 0.5)));
        // v: 0 at the bottom pole, ¼ at 45° below the equator, 1 at the top;
        // u is 0 at both poles.
        assert_eq!(at(-Vec3::Z), Vec2::ZERO);
        assert!(close(at(Vec3::Z), Vec2::new(0.0, 1.0)));
        assert!(close(at(Vec3::new(0.0, 1.0, -1.0)), Vec2::new(0.25, 0.25)));
        assert!(close(at(Vec3::new(-1.0, 0.0, 1.0)), Vec2::new(0.5, 0.75)));
        // Within EPS of a pole in v, u is 0 even off the u = 0 meridian.
        let near_pole = Vec3::new(-1e-5, 1e-5, -1.0);
        assert_eq!(at(near_pole).x, 0.0);
        assert!(at(near_pole).y < EPS);
        // Where +x pierces the sphere: v = ½ and u = 0, growing towards +y
        // and just under 1 below the seam.
        let just_above = at(Vec3::new(1.0, 1e-3, 0.0));
        assert!(just_above.x > 0.0 && just_above.x < 1e-3);
        assert!((just_above.y - 0.5).abs() < 1e-6);
        let just_below = at(Vec3::new(1.0, -1e-3, 0.0));
        assert!(just_below.x < 1.0 && just_below.x > 1.0 - 1e-3);
        // On the seam itself n_y ≤ 0 holds: u = 1 − 0, the same meridian.
        assert_eq!(at(Vec3::X), Vec2::new(1.0, 0.5));
    }

    #[test]
    fn sphere_directions() {
        let c = Vec3::new(1.0, 2.0, 3.0);
        let r = 2.0;
        let on = |p: Vec3| (p - c).length() - r;
        for n in [
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(-0.3, 0.8, 0.5),
            Vec3::new(-0.2, -0.7, -0.6),
            Vec3::new(0.6, -0.3, 0.2),
        ] {
            derivatives_hold(|p| sphere_uv(c, r, p), on, c + n.normalize() * r);
        }
        // At +x: u grows along +y, v along +z.
        let (_, dpdu, dpdv) = sphere_uv(c, r, c + Vec3::X * r);
        assert!(dpdu.normalize().abs_diff_eq(Vec3::Y, 1e-6));
        assert!(dpdv.normalize().abs_diff_eq(Vec3::Z, 1e-6));
        // At the poles and the centre: finite, non-zero, tangent.
        for p in [c - Vec3::Z * r, c + Vec3::Z * r, c] {
            let (uv, dpdu, dpdv) = sphere_uv(c, r, p);
            assert!(uv.is_finite() && dpdu.is_finite() && dpdv.is_finite());
            assert!(dpdu.length() > 0.0 && dpdv.length() > 0.0);
            assert_eq!((dpdu.z, dpdv.z), (0.0, 0.0));
        }
        // The bottom pole's v grows along +x (the u = 0 meridian), at the
        // length it has on the equator; the centre is taken as that pole.
        let (_, _, dpdv) = sphere_uv(c, r, c - Vec3::Z * r);
        assert!(dpdv.normalize().abs_diff_eq(Vec3::X, 1e-6));
        let (_, _, equator) = sphere_uv(c, r, c + Vec3::X * r);
        assert!((dpdv.length() - equator.length()).abs() < 1e-5 * equator.length());
        assert_eq!(sphere_uv(c, r, c), sphere_uv(c, r, c - Vec3::Z * r));
    }

    #[test]
    fn cylinder_along_z() {
        let b = Vec3::new(1.0, 1.0, 0.0);
        let uv = |p: Vec3| cylinder_uv(b, Vec3::Z, 2.0, b + p).0;
        assert!(close(uv(Vec3::new(1.0, 0.0, 1.0)), Vec2::new(0.0, 0.5)));
        assert!(close(uv(Vec3::new(0.0, 1.0, 0.0)), Vec2::new(0.25, 0.0)));
        assert!(close(uv(Vec3::new(-1.0, 0.0, 2.0)), Vec2::new(0.5, 1.0)));
        assert!(close(uv(Vec3::new(0.0, -1.0, 0.5)), Vec2::new(0.75, 0.25)));
    }

    #[test]
    fn cylinder_along_minus_z_and_x_checked_against_rayshade() {
        // Axis −z: the frame is the half turn about x, so u runs from +x
        // towards −y, and v from the bottom end (the higher one) down.
        let b = Vec3::new(0.0, 0.0, 2.0);
        let uv = |p: Vec3| cylinder_uv(b, -Vec3::Z, 2.0, p).0;
        assert!(close(uv(Vec3::new(1.0, 0.0, 2.0)), Vec2::new(0.0, 0.0)));
        assert!(close(uv(Vec3::new(0.0, -1.0, 1.5)), Vec2::new(0.25, 0.25)));
        assert!(close(uv(Vec3::new(0.0, 1.0, 0.0)), Vec2::new(0.75, 1.0)));
        // Axis +x: u = 0 towards −z, a quarter turn at +y, half at +z.
        let uv = |p: Vec3| cylinder_uv(Vec3::ZERO, Vec3::X, 4.0, p).0;
        assert!(close(uv(Vec3::new(1.0, 0.0, -1.0)), Vec2::new(0.0, 0.25)));
        assert!(close(uv(Vec3::new(2.0, 1.0, 0.0)), Vec2::new(0.25, 0.5)));
        assert!(close(uv(Vec3::new(3.0, 0.0, 1.0)), Vec2::new(0.5, 0.75)));
        assert!(close(uv(Vec3::new(4.0, -1.0, 0.0)), Vec2::new(0.75, 1.0)));
    }

    #[test]
    fn cylinder_directions() {
        let b = Vec3::new(0.5, -1.0, 2.0);
        let w = Vec3::new(1.0, 2.0, -2.0).normalize();
        let on = |p: Vec3| {
            let q = p - b;
            (q - w * q.dot(w)).length() - 0.7
        };
        for a in [0.3f32, 2.0, 4.0] {
            let f = axis_frame(w);
            let p = b + w * 1.2 + (f.0 * a.cos() + f.1 * a.sin()) * 0.7;
            derivatives_hold(|p| cylinder_uv(b, w, 3.0, p), on, p);
        }
        // On the axis: u = 0 and a finite direction.
        let (uv, dpdu, dpdv) = cylinder_uv(b, Vec3::Z, 3.0, b + Vec3::Z);
        assert_eq!(uv.x, 0.0);
        assert!(dpdu.is_finite() && dpdu.length() > 0.0 && dpdv.is_finite());
    }

    #[test]
    fn cone_is_measured_from_its_narrow_end() {
        // Widening upwards: no swap, v = 0 at the bottom, u as for +z.
        let (n, rn, w, rw) = narrow_first(Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 2.0), 2.0);
        assert_eq!(
            (n, rn, w, rw),
            (Vec3::ZERO, 1.0, Vec3::new(0.0, 0.0, 2.0), 2.0)
        );
        let uv = |p: Vec3| cone_uv(n, rn, w, rw, p).0;
        assert!(close(uv(Vec3::new(1.0, 0.0, 0.0)), Vec2::new(0.0, 0.0)));
        assert!(close(uv(Vec3::new(0.0, 1.5, 1.0)), Vec2::new(0.25, 0.5)));
        assert!(close(uv(Vec3::new(-2.0, 0.0, 2.0)), Vec2::new(0.5, 1.0)));
        // Narrowing upwards: Rayshade swaps the ends, so v = 0 at the top
        // and the axis points down: u runs from +x towards −y.
        let (n, rn, w, rw) = narrow_first(Vec3::ZERO, 2.0, Vec3::new(0.0, 0.0, 2.0), 1.0);
        assert_eq!(
            (n, rn, w, rw),
            (Vec3::new(0.0, 0.0, 2.0), 1.0, Vec3::ZERO, 2.0)
        );
        let uv = |p: Vec3| cone_uv(n, rn, w, rw, p).0;
        assert!(close(uv(Vec3::new(1.0, 0.0, 2.0)), Vec2::new(0.0, 0.0)));
        assert!(close(uv(Vec3::new(0.0, -1.5, 1.0)), Vec2::new(0.25, 0.5)));
        assert!(close(uv(Vec3::new(0.0, 2.0, 0.0)), Vec2::new(0.75, 1.0)));
    }

    #[test]
    fn cone_directions_and_apex() {
        let (n, rn, w, rw) = (Vec3::new(0.0, 1.0, 0.0), 0.5, Vec3::new(2.0, 1.0, 1.0), 1.5);
        let len = (w - n).length();
        let axis = (w - n) / len;
        let on = |p: Vec3| {
            let q = p - n;
            let s = q.dot(axis);
            (q - axis * s).length() - (rn + (rw - rn) * s / len)
        };
        let f = axis_frame(axis);
        for (a, s) in [(0.3f32, 0.2f32), (2.0, 0.5), (4.5, 0.9)] {
            let radius = rn + (rw - rn) * s;
            let p = n + (w - n) * s + (f.0 * a.cos() + f.1 * a.sin()) * radius;
            derivatives_hold(|p| cone_uv(n, rn, w, rw, p), on, p);
        }
        // A pointed cone at its apex: u = v = 0, directions finite.
        let (uv, dpdu, dpdv) = cone_uv(Vec3::ZERO, 0.0, Vec3::Z, 1.0, Vec3::ZERO);
        assert_eq!(uv, Vec2::ZERO);
        assert!(dpdu.is_finite() && dpdv.is_finite() && dpdv.length() > 0.0);
        // Coincident ends give nonsense, not a panic.
        let _ = cone_uv(Vec3::ZERO, 1.0, Vec3::ZERO, 2.0, Vec3::X);
    }

    #[test]
    fn triangle_vertices_and_edges_checked_against_rayshade() {
        assert_eq!(triangle_uv(1.0, 0.0, 0.0), Vec2::new(0.0, 0.0));
        assert_eq!(triangle_uv(0.0, 1.0, 0.0), Vec2::new(1.0, 0.0));
        assert_eq!(triangle_uv(0.0, 0.0, 1.0), Vec2::new(0.0, 1.0));
        assert_eq!(triangle_uv(0.5, 0.5, 0.0), Vec2::new(0.5, 0.0));
        // The edge p2–p3 is u = 1, the edge p1–p3 u = 0.
        assert_eq!(triangle_uv(0.0, 0.5, 0.5), Vec2::new(1.0, 0.5));
        assert_eq!(triangle_uv(0.25, 0.0, 0.75), Vec2::new(0.0, 0.75));
        let third = 1.0 / 3.0;
        assert!(close(
            triangle_uv(third, third, third),
            Vec2::new(0.5, third)
        ));
        // Rounding leaving b1 + b2 = 0 with b3 not quite 1: still 0.
        assert_eq!(triangle_uv(1e-8, -1e-8, 1.0 - 1e-7).x, 0.0);
        assert!(triangle_uv(f32::NAN, 0.0, 0.0).x.is_nan());
    }

    #[test]
    fn triangleuv_interpolates() {
        let uvs = [
            Vec2::new(0.1, 0.2),
            Vec2::new(0.9, 0.3),
            Vec2::new(0.4, 1.0),
        ];
        assert_eq!(interpolated_uv([1.0, 0.0, 0.0], uvs), uvs[0]);
        assert_eq!(interpolated_uv([0.0, 1.0, 0.0], uvs), uvs[1]);
        assert_eq!(interpolated_uv([0.0, 0.0, 1.0], uvs), uvs[2]);
        let mid = interpolated_uv([0.5, 0.25, 0.25], uvs);
        assert!(close(mid, Vec2::new(0.375, 0.425)), "{mid:?}");
    }

    #[test]
    fn polygon_uv_is_x_and_y_whatever_the_orientation() {
        assert_eq!(polygon_uv(Vec3::new(1.5, -2.0, 7.0)), Vec2::new(1.5, -2.0));
        // A polygon in a plane x = const: v = y, u constant.
        assert_eq!(polygon_uv(Vec3::new(3.0, 0.25, -1.0)), Vec2::new(3.0, 0.25));
    }
}
