//! The extent of a shape along a direction: the interval of `n·x` over the
//! shape's points, for a unit normal `n`. A bounding volume made of slabs
//! (Kay & Kajiya, "Ray Tracing Complex Scenes", SIGGRAPH 1986) is one such
//! interval per slab normal; boxes are the special case of the three axes.
//!
//! Extents are worked out in `f64` and widened to the nearest `f32` values
//! outside the exact interval, so that rounding never cuts a shape out of
//! its own volume.

use crate::math::Vec3;

/// The interval `[min, max]` of `n·x` over a shape; `min > max` when empty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    pub min: f32,
    pub max: f32,
}

impl Extent {
    pub const EMPTY: Extent = Extent {
        min: f32::INFINITY,
        max: f32::NEG_INFINITY,
    };

    /// The smallest `f32` interval holding the exact interval `[min, max]`.
    pub fn outward(min: f64, max: f64) -> Extent {
        let down = |x: f64| {
            let f = x as f32;
            if f as f64 > x {
                next_toward_neg_infinity(f)
            } else {
                f
            }
        };
        let up = |x: f64| -(down(-x));
        Extent {
            min: down(min),
            max: up(max),
        }
    }

    /// The extent of a set of points (the vertices of a polygon): convex
    /// shapes and polygons reach their extremes at vertices.
    pub fn of_points(points: &[Vec3], n: Vec3) -> Extent {
        if points.is_empty() {
            return Extent::EMPTY;
        }
        let (lo, hi) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &p| {
                let d = dot64(p, n);
                (lo.min(d), hi.max(d))
            });
        Extent::outward(lo, hi)
    }

    /// The extent of a disc of radius `r` around `centre`, perpendicular to
    /// the unit `axis`: the disc reaches `r·|n⊥|` either side of its centre,
    /// where `n⊥` is the part of `n` perpendicular to the axis.
    pub fn of_disc(centre: Vec3, axis: Vec3, r: f32, n: Vec3) -> Extent {
        let (lo, hi) = disc64(centre, axis, r, n);
        Extent::outward(lo, hi)
    }

    #[inline]
    pub fn union(self, o: Extent) -> Extent {
        Extent {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }

    #[inline]
    pub fn is_empty(self) -> bool {
        self.min > self.max || self.min.is_nan() || self.max.is_nan()
    }
}

/// `a·n` in `f64`: products of `f32`s are exact there.
pub(crate) fn dot64(a: Vec3, n: Vec3) -> f64 {
    a.x as f64 * n.x as f64 + a.y as f64 * n.y as f64 + a.z as f64 * n.z as f64
}

/// The exact (to `f64`) extent of a disc; see `Extent::of_disc`.
pub(crate) fn disc64(centre: Vec3, axis: Vec3, r: f32, n: Vec3) -> (f64, f64) {
    let along = dot64(axis, n) / dot64(axis, axis).sqrt().max(f64::MIN_POSITIVE);
    let perp = (dot64(n, n) - along * along).max(0.0).sqrt();
    let c = dot64(centre, n);
    let reach = r.abs() as f64 * perp;
    (c - reach, c + reach)
}

/// The next `f32` below `f` (`f` itself for −∞ and NaN).
fn next_toward_neg_infinity(f: f32) -> f32 {
    if f.is_nan() || f == f32::NEG_INFINITY {
        f
    } else if f == 0.0 {
        -f32::from_bits(1)
    } else if f > 0.0 {
        f32::from_bits(f.to_bits() - 1)
    } else {
        f32::from_bits(f.to_bits() + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_extent_with_a_nan_end_is_empty() {
        assert!(Extent {
            min: f32::NAN,
            max: 1.0
        }
        .is_empty());
        assert!(Extent {
            min: 0.0,
            max: f32::NAN
        }
        .is_empty());
        assert!(Extent { min: 2.0, max: 1.0 }.is_empty());
        assert!(!Extent { min: 0.0, max: 1.0 }.is_empty());
        assert!(!Extent { min: 1.0, max: 1.0 }.is_empty());
    }

    #[test]
    fn outward_rounding_holds_the_exact_interval() {
        let third = 1.0f64 / 3.0;
        let e = Extent::outward(third, 2.0 * third);
        assert!((e.min as f64) <= third && (e.max as f64) >= 2.0 * third);
        // One ulp at most on either side.
        assert!((e.max as f64 - 2.0 * third) < 1e-7 && (third - e.min as f64) < 1e-7);
        // Values an f32 holds exactly stay as they are.
        assert_eq!(
            Extent::outward(-0.5, 4.0),
            Extent {
                min: -0.5,
                max: 4.0
            }
        );
        let neg = Extent::outward(-third, -third);
        assert!((neg.min as f64) <= -third && (neg.max as f64) >= -third);
        assert!(neg.min < neg.max);
    }

    #[test]
    fn points_and_diagonals() {
        let n = Vec3::ONE.normalize();
        let e = Extent::of_points(&[Vec3::ZERO, Vec3::X, Vec3::ONE], n);
        assert!(e.min <= 0.0 && e.min > -1e-7);
        assert!((e.max - 3f32.sqrt()).abs() < 1e-6 && e.max as f64 >= 3f64.sqrt() - 1e-7);
        assert!(Extent::of_points(&[], n).is_empty());
    }

    #[test]
    fn disc_reaches_its_rim_and_no_further() {
        // A unit disc in the z = 2 plane: along z it is flat, along x it
        // reaches ±1, along the diagonal (1,0,1)/√2 it reaches 2/√2 ± 1/√2.
        let (c, w) = (Vec3::new(0.0, 0.0, 2.0), Vec3::Z);
        let flat = Extent::of_disc(c, w, 1.0, Vec3::Z);
        assert!((flat.min - 2.0).abs() < 1e-6 && (flat.max - 2.0).abs() < 1e-6);
        let across = Extent::of_disc(c, w, 1.0, Vec3::X);
        assert!((across.min + 1.0).abs() < 1e-6 && (across.max - 1.0).abs() < 1e-6);
        let s = std::f32::consts::FRAC_1_SQRT_2;
        let diag = Extent::of_disc(c, w, 1.0, Vec3::new(s, 0.0, s));
        assert!((diag.min - s).abs() < 1e-6 && (diag.max - 3.0 * s).abs() < 1e-6);
    }
}
