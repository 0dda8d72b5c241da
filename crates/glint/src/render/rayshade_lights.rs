//! Rayshade's lights as the tracer meets them (spec 7): where a light is
//! seen from a point, with what colour (spotlights' cone, 7.5), and where
//! an extended light's shadow ray goes (7.6). An area light's cell is seen
//! from a fresh random point of it each time (7.7), drawn from the stream
//! of the sample being traced (under Rayshade's own sampler, drawn as
//! Rayshade draws it, which is not quite uniform over a slanting cell).

use super::rayshade_tracer::FAR;
use super::trace_state::TraceState;
use crate::math::{Color, Vec3};
use crate::scene::{Light, LightKind};

/// Where an extended light's shadow ray from a point goes (7.6): `l` from
/// the point to the light's centre, moved by `(ξ, η)` of `[−1, 1]²` times
/// the radius across a square perpendicular to it; its unit direction and
/// length.
pub(super) fn extended_shadow_ray(l: Vec3, radius: f32, (xi, eta): (f32, f32)) -> (Vec3, f32) {
    let a = Vec3::new(-l.y, l.x, 0.0);
    let a = if a == Vec3::ZERO {
        Vec3::new(l.z, 0.0, -l.x)
    } else {
        a
    }
    .normalize_or_zero();
    let b = l.cross(a).normalize_or_zero();
    let v = l + a * (radius * eta) + b * (radius * xi);
    let d = v.length();
    (if d > 0.0 { v / d } else { Vec3::Z }, d)
}

/// The unit direction to the light, its distance (FAR for directional
/// lights) and the light's colour at `p` (with a spotlight's factor);
/// `None` where it gives nothing. An area light's cell is seen from a
/// random point of it, drawn from the sample's stream.
pub(super) fn incidence(
    light: &Light,
    p: Vec3,
    state: &mut TraceState,
) -> Option<(Vec3, f32, Color)> {
    let towards = |position: Vec3| {
        let v = position - p;
        let d = v.length();
        (d > 0.0).then(|| (v / d, d))
    };
    match light.kind {
        LightKind::Directional { direction } => Some((direction, FAR, light.color)),
        LightKind::Point { position } | LightKind::Extended { position, .. } => {
            let (l, d) = towards(position)?;
            Some((l, d, light.color))
        }
        LightKind::AreaCell { corner, u, v } => {
            let point = match state.sample.sequence_draws::<6>() {
                // Under Rayshade's own sampler, its own point: its
                // `VecAddScaled(pos, nrand(), e1, …)` is a macro that
                // evaluates `nrand()` once per component, so each of x, y,
                // z along each edge takes a number of its own, six in all.
                Some(r) => {
                    corner
                        + Vec3::new(r[0] * u.x, r[1] * u.y, r[2] * u.z)
                        + Vec3::new(r[3] * v.x, r[4] * v.y, r[5] * v.z)
                }
                None => {
                    let (r1, r2) = state.sample.uniform();
                    corner + u * r1 + v * r2
                }
            };
            let (l, d) = towards(point)?;
            Some((l, d, light.color))
        }
        LightKind::Spot {
            position,
            at,
            alpha,
            inner,
            outer,
        } => {
            let (l, d) = towards(position)?;
            let axis = (at - position).normalize_or_zero();
            let cos = axis.dot(-l);
            let factor = spot_factor(cos, alpha, inner, outer);
            (factor > 0.0).then_some((l, d, light.color * factor))
        }
    }
}

/// The spotlight's scale at `cos` from its axis (7.5).
pub fn spot_factor(cos: f32, alpha: f32, inner: f32, outer: f32) -> f32 {
    if cos <= 0.0 {
        return 0.0;
    }
    let c_in = inner.to_radians().cos();
    let c_out = outer.to_radians().cos();
    let ramp = if c_in <= 0.0 {
        1.0
    } else if cos < c_out {
        0.0
    } else if cos > c_in {
        1.0
    } else if c_in == c_out {
        0.0
    } else {
        let t = (cos - c_out) / (c_in - c_out);
        t * t * (3.0 - 2.0 * t)
    };
    cos.powf(alpha) * ramp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_ramps_smoothly_between_its_angles() {
        let c = |deg: f32| deg.to_radians().cos();
        // Inside the inner cone: only the cosine power.
        assert!((spot_factor(c(5.0), 2.0, 10.0, 30.0) - c(5.0).powi(2)).abs() < 1e-6);
        // Outside the outer cone and behind: nothing.
        assert_eq!(spot_factor(c(40.0), 2.0, 10.0, 30.0), 0.0);
        assert_eq!(spot_factor(-0.5, 2.0, 10.0, 30.0), 0.0);
        // Halfway in cos: 3t² − 2t³ at t = ½ is ½.
        let mid = (c(10.0) + c(30.0)) * 0.5;
        assert!((spot_factor(mid, 0.0, 10.0, 30.0) - 0.5).abs() < 1e-5);
        // Angles of 90° and more: no ramp at all.
        assert_eq!(spot_factor(0.3, 0.0, 180.0, 180.0), 1.0);
    }

    #[test]
    fn a_spotlight_gives_no_incidence_outside_its_cone() {
        // At the origin, pointing down -z with a 30° outer cone.
        let spot = Light {
            kind: LightKind::Spot {
                position: Vec3::ZERO,
                at: -Vec3::Z,
                alpha: 1.0,
                inner: 10.0,
                outer: 30.0,
            },
            color: Color::ONE,
            casts_shadows: true,
        };
        let mut state = TraceState::new(Default::default(), 1, 5);
        // Straight below: lit, at full colour (cos 1, inside the inner cone).
        let (l, d, c) = incidence(&spot, Vec3::new(0.0, 0.0, -2.0), &mut state).unwrap();
        assert_eq!((l, d, c), (Vec3::Z, 2.0, Color::ONE));
        // 45° off the axis, and beside the light: nothing at all, so that
        // no shadow ray is traced for a light that cannot add to the point.
        for p in [Vec3::new(2.0, 0.0, -2.0), Vec3::new(1.0, 0.0, 0.0)] {
            assert_eq!(incidence(&spot, p, &mut state), None, "{p}");
        }
    }

    #[test]
    fn extended_shadow_rays_cross_a_square_across_the_light() {
        let l = Vec3::new(0.0, 0.0, 10.0);
        // The centre of the square is the light's centre.
        let (dir, d) = extended_shadow_ray(l, 2.0, (0.0, 0.0));
        assert_eq!((dir, d), (Vec3::Z, 10.0));
        // Its corners lie a radius off along two axes perpendicular to l.
        let (dir, d) = extended_shadow_ray(l, 2.0, (1.0, -1.0));
        let end = dir * d;
        assert!(
            (end.z - 10.0).abs() < 1e-5
                && (end.x.abs() - 2.0).abs() < 1e-5
                && (end.y.abs() - 2.0).abs() < 1e-5
        );
        // A light straight up the y axis uses Rayshade's other axis.
        let (dir, _) =
            extended_shadow_ray(Vec3::new(0.0, 0.0, 0.0) + Vec3::Y * 5.0, 1.0, (0.5, 0.5));
        assert!(dir.is_finite() && dir.y > 0.9);
    }
}
