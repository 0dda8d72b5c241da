//! Mappings (spec 14): how a point becomes (u, v) for `stripe` and `image`,
//! with the surface directions Pu, Pv that bumping from uv slopes needs
//! (14.5). `uv` is the primitive's own; `planar`, `cylindrical` and
//! `spherical` work on the point in the texture's model space. glint uses
//! the planar origin as documented (14.2), and for `spherical` and
//! `cylindrical` the directions the spec's glint notes give.

use std::f64::consts::PI;

use glam::{DMat3, DVec2, DVec3};

use super::projection::PreparedProjection;
use crate::scene::texture::Mapping;

/// The point as a mapping sees it: its position in model space and the
/// primitive's own uv with its directions (in the same space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapInput {
    pub point: DVec3,
    pub uv: DVec2,
    pub dpdu: DVec3,
    pub dpdv: DVec3,
}

/// (u, v) and the normalised directions in which u and v grow.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapped {
    pub uv: DVec2,
    pub pu: DVec3,
    pub pv: DVec3,
}

/// A mapping with its frame worked out once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PreparedMapping {
    Uv,
    /// p ↦ (u, v, w) coordinates of p − origin in (uaxis, vaxis, normal).
    Planar {
        origin: DVec3,
        to_basis: DMat3,
        uaxis: DVec3,
        vaxis: DVec3,
    },
    /// Frame (a axis, b, c: the u axis made perpendicular).
    Cylindrical {
        origin: DVec3,
        a: DVec3,
        b: DVec3,
        c: DVec3,
    },
    Spherical {
        origin: DVec3,
        a: DVec3,
        b: DVec3,
        c: DVec3,
    },
    Projection(PreparedProjection),
}

/// a = normalise(axis), b = normalise(a × uaxis), c = b × a (14.3).
fn frame(axis: DVec3, uaxis: DVec3) -> (DVec3, DVec3, DVec3) {
    let a = axis.normalize_or_zero();
    let b = a.cross(uaxis).normalize_or_zero();
    (a, b, b.cross(a))
}

impl PreparedMapping {
    /// The reader has already refused zero or parallel axes.
    pub fn new(m: &Mapping) -> PreparedMapping {
        match m {
            Mapping::Uv => PreparedMapping::Uv,
            Mapping::Projection(kind, frame) => {
                PreparedMapping::Projection(PreparedProjection::new(*kind, *frame))
            }
            Mapping::Planar(None) => PreparedMapping::Planar {
                origin: DVec3::ZERO,
                to_basis: DMat3::IDENTITY,
                uaxis: DVec3::X,
                vaxis: DVec3::Y,
            },
            Mapping::Planar(Some([origin, vaxis, uaxis])) => {
                let basis = DMat3::from_cols(*uaxis, *vaxis, uaxis.cross(*vaxis));
                PreparedMapping::Planar {
                    origin: *origin,
                    to_basis: basis.inverse(),
                    uaxis: uaxis.normalize_or_zero(),
                    vaxis: vaxis.normalize_or_zero(),
                }
            }
            Mapping::Cylindrical(axes) | Mapping::Spherical(axes) => {
                let [origin, axis, uaxis] = axes.unwrap_or([DVec3::ZERO, DVec3::Z, DVec3::X]);
                let (a, b, c) = frame(axis, uaxis);
                if matches!(m, Mapping::Cylindrical(_)) {
                    PreparedMapping::Cylindrical { origin, a, b, c }
                } else {
                    PreparedMapping::Spherical { origin, a, b, c }
                }
            }
        }
    }

    pub fn map(&self, input: &MapInput) -> Mapped {
        match *self {
            PreparedMapping::Projection(p) => p.map(input.point),
            PreparedMapping::Uv => Mapped {
                uv: input.uv,
                pu: input.dpdu.normalize_or_zero(),
                pv: input.dpdv.normalize_or_zero(),
            },
            PreparedMapping::Planar {
                origin,
                to_basis,
                uaxis,
                vaxis,
            } => {
                let q = to_basis * (input.point - origin);
                Mapped {
                    uv: DVec2::new(q.x, q.y),
                    pu: uaxis,
                    pv: vaxis,
                }
            }
            PreparedMapping::Cylindrical { origin, a, b, c } => {
                let q = input.point - origin;
                let (x, y) = (q.dot(c), q.dot(b));
                let rho = (x * x + y * y).sqrt();
                let mut u = if rho > 0.0 {
                    (x / rho).clamp(-1.0, 1.0).acos() / (2.0 * PI)
                } else {
                    0.0
                };
                if y < 0.0 {
                    u = 1.0 - u;
                }
                Mapped {
                    uv: DVec2::new(u, q.dot(a)),
                    pu: a.cross(q).normalize_or_zero(),
                    pv: a,
                }
            }
            PreparedMapping::Spherical { origin, a, b, c } => {
                let n = (input.point - origin).normalize_or_zero();
                if n == DVec3::ZERO {
                    return Mapped {
                        uv: DVec2::ZERO,
                        pu: c,
                        pv: a,
                    };
                }
                let v = (-n.dot(a)).clamp(-1.0, 1.0).acos() / PI;
                let s = (PI * v).sin();
                let mut u = if v <= 0.0 || v >= 1.0 || s == 0.0 {
                    0.0
                } else {
                    (n.dot(c) / s).clamp(-1.0, 1.0).acos() / (2.0 * PI)
                };
                if n.dot(b) <= 0.0 && u != 0.0 {
                    u = 1.0 - u;
                }
                let pu = a.cross(n).normalize_or_zero();
                Mapped {
                    uv: DVec2::new(u, v),
                    pu,
                    pv: n.cross(pu),
                }
            }
        }
    }
}

/// 14.5: N ← normalise(N + fu·(N × Pv) − fv·(N × Pu)).
pub fn bump_from_slopes(n: DVec3, m: &Mapped, fu: f64, fv: f64) -> DVec3 {
    let bumped = n + n.cross(m.pv) * fu - n.cross(m.pu) * fv;
    bumped.try_normalize().unwrap_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(p: DVec3) -> MapInput {
        MapInput {
            point: p,
            uv: DVec2::new(0.25, 0.5),
            dpdu: DVec3::X * 3.0,
            dpdv: DVec3::Z,
        }
    }

    fn close(a: DVec2, b: DVec2) {
        assert!((a - b).length() < 1e-12, "{a} != {b}");
    }

    #[test]
    fn uv_is_the_primitives_own() {
        let m = PreparedMapping::new(&Mapping::Uv).map(&at(DVec3::ONE));
        assert_eq!(m.uv, DVec2::new(0.25, 0.5));
        assert_eq!((m.pu, m.pv), (DVec3::X, DVec3::Z));
    }

    #[test]
    fn planar_gives_coordinates_in_the_basis_from_the_origin() {
        let plain = PreparedMapping::new(&Mapping::Planar(None));
        close(
            plain.map(&at(DVec3::new(0.3, 0.7, 9.0))).uv,
            DVec2::new(0.3, 0.7),
        );
        // Origin (1, 1, 0), v axis 2z, u axis 4x: p = (3, 5, 1) is u 0.5, v 0.5.
        let m = Mapping::Planar(Some([
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::Z * 2.0,
            DVec3::X * 4.0,
        ]));
        let m = PreparedMapping::new(&m).map(&at(DVec3::new(3.0, 5.0, 1.0)));
        close(m.uv, DVec2::new(0.5, 0.5));
        assert_eq!((m.pu, m.pv), (DVec3::X, DVec3::Z));
    }

    #[test]
    fn cylindrical_measures_u_around_and_v_along_the_axis() {
        let m = PreparedMapping::new(&Mapping::Cylindrical(None));
        close(
            m.map(&at(DVec3::new(2.0, 0.0, 1.5))).uv,
            DVec2::new(0.0, 1.5),
        );
        close(
            m.map(&at(DVec3::new(0.0, 2.0, 0.0))).uv,
            DVec2::new(0.25, 0.0),
        );
        close(
            m.map(&at(DVec3::new(0.0, -2.0, 0.0))).uv,
            DVec2::new(0.75, 0.0),
        );
        close(
            m.map(&at(DVec3::new(-1.0, 0.0, -1.0))).uv,
            DVec2::new(0.5, -1.0),
        );
        // On the axis u is 0.
        close(
            m.map(&at(DVec3::new(0.0, 0.0, 3.0))).uv,
            DVec2::new(0.0, 3.0),
        );
        // Axis x through (0, 0, 1), u from +y.
        let m = Mapping::Cylindrical(Some([DVec3::Z, DVec3::X, DVec3::Y]));
        let got = PreparedMapping::new(&m).map(&at(DVec3::new(0.5, 0.0, 2.0)));
        // q = (0.5, 0, 1): along the axis 0.5; b = x × y = z, so q is a
        // quarter turn from c = y.
        close(got.uv, DVec2::new(0.25, 0.5));
    }

    #[test]
    fn spherical_puts_v_from_south_to_north_pole() {
        let m = PreparedMapping::new(&Mapping::Spherical(None));
        close(
            m.map(&at(DVec3::new(0.0, 0.0, -2.0))).uv,
            DVec2::new(0.0, 0.0),
        );
        close(
            m.map(&at(DVec3::new(0.0, 0.0, 2.0))).uv,
            DVec2::new(0.0, 1.0),
        );
        close(
            m.map(&at(DVec3::new(1.0, 0.0, 0.0))).uv,
            DVec2::new(0.0, 0.5),
        );
        close(
            m.map(&at(DVec3::new(0.0, 1.0, 0.0))).uv,
            DVec2::new(0.25, 0.5),
        );
        close(
            m.map(&at(DVec3::new(0.0, -1.0, 0.0))).uv,
            DVec2::new(0.75, 0.5),
        );
        assert_eq!(m.map(&at(DVec3::ZERO)).uv, DVec2::ZERO);
    }

    #[test]
    fn slopes_tilt_the_normal_across_the_directions() {
        let m = Mapped {
            uv: DVec2::ZERO,
            pu: DVec3::X,
            pv: DVec3::Y,
        };
        // N = z: N × Pv = −x, N × Pu = y.
        let n = bump_from_slopes(DVec3::Z, &m, 1.0, 0.0);
        assert!((n - DVec3::new(-1.0, 0.0, 1.0).normalize()).length() < 1e-12);
        let n = bump_from_slopes(DVec3::Z, &m, 0.0, 1.0);
        assert!((n - DVec3::new(0.0, -1.0, 1.0).normalize()).length() < 1e-12);
    }
}
