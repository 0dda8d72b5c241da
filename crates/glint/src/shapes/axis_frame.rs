//! The reference frame Rayshade measures angles around an axis in (spec
//! 11.2, cylinder): the minimal rotation that takes +z onto the axis takes
//! +x to the direction where the angle u is 0, and +y to where it is a
//! quarter turn. An axis exactly along −z has no minimal rotation; Rayshade
//! uses a half turn about x there. Cylinders, cones, tori and hyperboloids
//! all measure their u this way.

use crate::math::Vec3;

/// `(x', y')` for the unit `axis`: the images of +x and +y under the
/// minimal rotation taking +z onto `axis` (right-handed: x' × y' = axis).
pub fn axis_frame(axis: Vec3) -> (Vec3, Vec3) {
    let a = axis;
    let c = a.z;
    if c <= -1.0 + 1e-7 {
        return (Vec3::X, -Vec3::Y);
    }
    // Rodrigues' formula with k = z × a, simplified for v = +x.
    let x = Vec3::new(1.0 - a.x * a.x / (1.0 + c), -a.x * a.y / (1.0 + c), -a.x).normalize();
    let y = a.cross(x).normalize();
    (x, y)
}

/// The angle of `q` (a point relative to the axis) around `axis` as a
/// fraction of a turn in [0, 1): Rayshade's u = acos(x/ρ)/2π, replaced by
/// 1 − u below the x' axis; 0 on the axis itself.
pub fn turn_around(q: Vec3, frame: (Vec3, Vec3)) -> f32 {
    let x = q.dot(frame.0);
    let y = q.dot(frame.1);
    let rho = (x * x + y * y).sqrt();
    if rho == 0.0 {
        return 0.0;
    }
    let u = (x / rho).clamp(-1.0, 1.0).acos() / std::f32::consts::TAU;
    if y < 0.0 {
        1.0 - u
    } else {
        u
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-6
    }

    #[test]
    fn frames_of_the_axes_checked_against_rayshade() {
        // +z: no rotation.
        let (x, y) = axis_frame(Vec3::Z);
        assert!(close(x, Vec3::X) && close(y, Vec3::Y));
        // −z: a half turn about x.
        let (x, y) = axis_frame(-Vec3::Z);
        assert!(close(x, Vec3::X) && close(y, -Vec3::Y));
        // +x: the quarter turn about y that takes z to x takes x to −z.
        let (x, y) = axis_frame(Vec3::X);
        assert!(close(x, -Vec3::Z) && close(y, Vec3::Y));
        // +y: about −x; x stays.
        let (x, y) = axis_frame(Vec3::Y);
        assert!(close(x, Vec3::X) && close(y, -Vec3::Z));
    }

    #[test]
    fn frames_are_orthonormal_and_right_handed() {
        for a in [
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::new(-0.3, 0.1, -0.9),
            Vec3::new(0.0, 0.0, -1.0 + 1e-4),
        ] {
            let a = a.normalize();
            let (x, y) = axis_frame(a);
            assert!(x.dot(a).abs() < 1e-5 && y.dot(a).abs() < 1e-5 && x.dot(y).abs() < 1e-5);
            assert!(close(x.cross(y), a));
        }
    }

    #[test]
    fn turns_run_counter_clockwise_from_x() {
        let f = axis_frame(Vec3::Z);
        assert_eq!(turn_around(Vec3::X, f), 0.0);
        assert!((turn_around(Vec3::Y, f) - 0.25).abs() < 1e-6);
        assert!((turn_around(-Vec3::X, f) - 0.5).abs() < 1e-6);
        assert!((turn_around(-Vec3::Y, f) - 0.75).abs() < 1e-6);
        assert_eq!(turn_around(Vec3::Z, f), 0.0);
    }
}
