//! Real3d's way of placing a picture (Ray Tracing News 3.4: "pictures can
//! be located precisely to desired places, with desired sizes and
//! directions ... parallel, cylinder, ball and spiral projections"), as
//! glint's extension of Rayshade's `map` (docs/rayshade-extensions.md):
//! `map parallel | cylinder | ball | spiral | cube | disc [origin axis
//! uaxis]` and `map surface` (the primitive's own uv). The origin places
//! the picture; the axis (its up direction, or the axis it turns about)
//! and the u axis give its direction; their lengths its size.
//!
//! With q = p − origin, a = axis/|axis|, b = normalise(a × uaxis),
//! c = b × a (the u axis made perpendicular), Lu = |uaxis|, Lv = |axis|:
//! - parallel: the picture on the plane through the origin spanned by c and
//!   a, projected along b: u = q·c/Lu, v = q·a/Lv;
//! - cylinder: wrapped once around the axis: u = the turn from c (0…1, as
//!   Rayshade's `cylindrical`), v = q·a/Lv;
//! - ball: wrapped around a sphere: v from the south pole (−a) to the
//!   north, u the turn from c;
//! - spiral: wound along the Archimedean spiral ρ = Lv·(k + t) in the plane
//!   across the axis (t the turn): u = k + t runs along the strip, one
//!   unit a turn, v = ρ/Lv − (k + t) runs across it (0…1);
//! - cube: each of the six faces of the cube of size Lu × Lv × Lu about the
//!   origin shows the whole picture, upright and unmirrored seen from
//!   outside (the ±a faces have b as their up direction);
//! - disc: polar, in the plane across the axis: u = the turn from c,
//!   v = ρ/Lv (0 at the centre, 1 on the rim of radius Lv).

use std::f64::consts::TAU;

use glam::{DVec2, DVec3};

use super::mapping::Mapped;

pub use crate::scene::texture::Projection;

/// A projection with its frame worked out once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreparedProjection {
    kind: Projection,
    origin: DVec3,
    a: DVec3,
    b: DVec3,
    c: DVec3,
    lu: f64,
    lv: f64,
}

/// The turn of (x, y) from the +x direction, in [0, 1).
fn turn(x: f64, y: f64) -> f64 {
    let t = y.atan2(x) / TAU;
    if t < 0.0 {
        t + 1.0
    } else {
        t
    }
}

impl PreparedProjection {
    /// Without vectors: origin 0, axis +z, u axis +x, unit sizes. The
    /// reader refuses zero or parallel axes.
    pub fn new(kind: Projection, frame: Option<[DVec3; 3]>) -> PreparedProjection {
        let [origin, axis, uaxis] = frame.unwrap_or([DVec3::ZERO, DVec3::Z, DVec3::X]);
        let a = axis.normalize_or_zero();
        let b = a.cross(uaxis).normalize_or_zero();
        let c = b.cross(a);
        let size = |l: f64| if l > 0.0 { l } else { 1.0 };
        PreparedProjection {
            kind,
            origin,
            a,
            b,
            c,
            lu: size(uaxis.length()),
            lv: size(axis.length()),
        }
    }

    pub fn map(&self, p: DVec3) -> Mapped {
        let q = p - self.origin;
        let (x, y, z) = (q.dot(self.c), q.dot(self.b), q.dot(self.a));
        let rho = (x * x + y * y).sqrt();
        // Around the axis: u along the tangent, v along the axis or radius.
        let tangent = if rho > 0.0 {
            (self.c * -y + self.b * x) / rho
        } else {
            self.b
        };
        let radial = if rho > 0.0 {
            (self.c * x + self.b * y) / rho
        } else {
            self.c
        };
        let (uv, pu, pv) = match self.kind {
            Projection::Parallel => (DVec2::new(x / self.lu, z / self.lv), self.c, self.a),
            Projection::Cylinder => (DVec2::new(turn(x, y), z / self.lv), tangent, self.a),
            Projection::Ball => {
                let r = q.length();
                if r == 0.0 {
                    (DVec2::ZERO, self.c, self.a)
                } else {
                    let v = (-z / r).clamp(-1.0, 1.0).acos() / std::f64::consts::PI;
                    let u = if rho > 0.0 { turn(x, y) } else { 0.0 };
                    let n = q / r;
                    (DVec2::new(u, v), tangent, n.cross(tangent))
                }
            }
            Projection::Spiral => {
                let t = if rho > 0.0 { turn(x, y) } else { 0.0 };
                let s = rho / self.lv;
                let k = (s - t).floor();
                (DVec2::new(k + t, s - (k + t)), tangent, radial)
            }
            Projection::Disc => (
                DVec2::new(if rho > 0.0 { turn(x, y) } else { 0.0 }, rho / self.lv),
                tangent,
                radial,
            ),
            Projection::Cube => self.cube(x, y, z),
        };
        Mapped { uv, pu, pv }
    }

    /// The face of the largest coordinate (in units of the cube's size),
    /// and the picture's (u, v) on it: (0.5, 0.5) at the face's centre.
    fn cube(&self, x: f64, y: f64, z: f64) -> (DVec2, DVec3, DVec3) {
        let (sx, sy, sz) = (x / self.lu, y / self.lu, z / self.lv);
        let (c, b, a) = (self.c, self.b, self.a);
        // (right, up) of each face seen from outside, and the in-face
        // coordinates along them.
        let (u, v, pu, pv) = if sy.abs() >= sx.abs() && sy.abs() >= sz.abs() {
            // ±b faces: −b is the front (looking along +b).
            if sy < 0.0 {
                (sx, sz, c, a)
            } else {
                (-sx, sz, -c, a)
            }
        } else if sx.abs() >= sz.abs() {
            if sx > 0.0 {
                (sy, sz, b, a)
            } else {
                (-sy, sz, -b, a)
            }
        } else if sz > 0.0 {
            // Top: seen from above, up is +b.
            (sx, sy, c, b)
        } else {
            (sx, -sy, c, -b)
        };
        (DVec2::new(u + 0.5, v + 0.5), pu, pv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec2, b: DVec2) {
        assert!((a - b).length() < 1e-12, "{a} != {b}");
    }

    /// Origin (1, 2, 3), axis 2y (size 2), u axis 4x (size 4): c = x,
    /// b = y × x = −z, a = y.
    fn placed(kind: Projection) -> PreparedProjection {
        PreparedProjection::new(
            kind,
            Some([DVec3::new(1.0, 2.0, 3.0), DVec3::Y * 2.0, DVec3::X * 4.0]),
        )
    }

    #[test]
    fn parallel_places_the_picture_by_origin_size_and_direction() {
        let m = placed(Projection::Parallel).map(DVec3::new(3.0, 3.0, 7.0));
        // q = (2, 1, 4): u = 2/4, v = 1/2; the depth along b does not count.
        close(m.uv, DVec2::new(0.5, 0.5));
        assert_eq!((m.pu, m.pv), (DVec3::X, DVec3::Y));
        let plain = PreparedProjection::new(Projection::Parallel, None);
        close(
            plain.map(DVec3::new(0.25, 9.0, 0.75)).uv,
            DVec2::new(0.25, 0.75),
        );
    }

    #[test]
    fn cylinder_and_disc_turn_about_the_axis() {
        let cyl = PreparedProjection::new(Projection::Cylinder, None);
        close(cyl.map(DVec3::new(0.0, 3.0, 0.5)).uv, DVec2::new(0.25, 0.5));
        close(
            cyl.map(DVec3::new(0.0, -3.0, 2.0)).uv,
            DVec2::new(0.75, 2.0),
        );
        let disc = PreparedProjection::new(Projection::Disc, None);
        close(
            disc.map(DVec3::new(-0.5, 0.0, 7.0)).uv,
            DVec2::new(0.5, 0.5),
        );
        close(disc.map(DVec3::ZERO).uv, DVec2::ZERO);
        // Placed: axis y through (1, 2, 3), radius 2 is v = 1.
        let m = placed(Projection::Disc).map(DVec3::new(3.0, 0.0, 3.0));
        close(m.uv, DVec2::new(0.0, 1.0));
    }

    #[test]
    fn ball_runs_from_pole_to_pole() {
        let ball = PreparedProjection::new(Projection::Ball, None);
        close(
            ball.map(DVec3::new(0.0, 0.0, -2.0)).uv,
            DVec2::new(0.0, 0.0),
        );
        close(ball.map(DVec3::new(0.0, 0.0, 2.0)).uv, DVec2::new(0.0, 1.0));
        close(
            ball.map(DVec3::new(0.0, 1.0, 0.0)).uv,
            DVec2::new(0.25, 0.5),
        );
    }

    #[test]
    fn spiral_winds_one_unit_of_u_per_turn() {
        let s = PreparedProjection::new(Projection::Spiral, None);
        // A quarter turn at radius 1.5: s = 1.5, t = 0.25, k = 1:
        // u = 1.25, v = 0.25.
        close(s.map(DVec3::new(0.0, 1.5, 0.0)).uv, DVec2::new(1.25, 0.25));
        // On +x at radius 0.5: k = 0, u = 0, v = 0.5.
        close(s.map(DVec3::new(0.5, 0.0, 0.0)).uv, DVec2::new(0.0, 0.5));
        // Half a turn further out by half the pitch: the same place on the
        // strip's next turn has u one more.
        let a = s.map(DVec3::new(-0.9, 0.0, 0.0)).uv;
        let b = s.map(DVec3::new(-1.9, 0.0, 0.0)).uv;
        close(b - a, DVec2::new(1.0, 0.0));
    }

    #[test]
    fn cube_faces_each_show_the_whole_picture_upright() {
        let cube = PreparedProjection::new(Projection::Cube, None);
        // Front face (−y), seen from −y: right is +x, up is +z.
        let m = cube.map(DVec3::new(0.25, -0.5, 0.25));
        close(m.uv, DVec2::new(0.75, 0.75));
        assert_eq!((m.pu, m.pv), (DVec3::X, DVec3::Z));
        // Back face (+y): right is −x.
        close(
            cube.map(DVec3::new(0.25, 0.5, 0.25)).uv,
            DVec2::new(0.25, 0.75),
        );
        // +x face: right is +y.
        close(
            cube.map(DVec3::new(0.5, 0.25, -0.25)).uv,
            DVec2::new(0.75, 0.25),
        );
        // Top: up is +y... here b = z × x = y.
        close(
            cube.map(DVec3::new(-0.25, 0.25, 0.5)).uv,
            DVec2::new(0.25, 0.75),
        );
        close(
            cube.map(DVec3::new(-0.25, 0.25, -0.5)).uv,
            DVec2::new(0.25, 0.25),
        );
    }
}
