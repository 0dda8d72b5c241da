//! The solid colour textures of spec 13.5 as functions of the texture-space
//! point: `checker`'s cell parity, `blotch`'s weight, `marble`, `fbm`,
//! `wood` and `mount` values. Each follows the spec's formula in its
//! written order; applying them to a surface is `apply.rs`'s business.

use glam::DVec3;

use super::colormap;
use super::sums::{chaos, fbm, marble, EPSILON};

/// `checker`: whether the cell of `p` is odd (the checker surface's).
pub fn checker_odd(p: DVec3) -> bool {
    let k = |c: f64| -> i64 {
        let c = if c > 0.0 { c } else { 1.0 - c };
        // Truncation as C's (int); out of range saturates, never panics.
        c as i64
    };
    (k(p.x).wrapping_add(k(p.y)).wrapping_add(k(p.z))) & 1 == 1
}

/// `blotch`: the weight of the given surface, `None` where the object's
/// own is left as it is (n ≤ mix, or w < EPS).
pub fn blotch_weight(n: f64, mix: f64) -> Option<f64> {
    if n > mix {
        let w = (n - mix) / (1.0 - mix);
        if w >= EPSILON {
            return Some(w);
        }
    }
    None
}

/// `marble`'s value m in [0, 1], and its colormap index ⌊255 m⌋.
pub fn marble_value(p: DVec3) -> (f64, usize) {
    let m = marble(p);
    (m, colormap::index(255.0 * m))
}

/// `fbm`'s parameters, with ω worked out from H.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FbmParams {
    pub offset: f64,
    pub scale: f64,
    pub omega: f64,
    pub lambda: f64,
    pub octaves: u32,
    pub threshold: f64,
}

/// `fbm`'s value v and its colormap index ⌊255 v⌋ clamped.
pub fn fbm_value(p: DVec3, f: &FbmParams) -> (f64, usize) {
    let x = fbm(p, f.omega, f.lambda, f.octaves);
    let v = if x < f.threshold {
        f.offset
    } else {
        f.offset + f.scale * (x - f.threshold)
    };
    (v, colormap::index(255.0 * v))
}

/// `wood`'s (red, green, blue) factors.
pub fn wood(p: DVec3) -> DVec3 {
    let c = chaos(p, 7);
    let t = ((8.0 * c + 7.0 * p.x + 3.0 * p.y).sin()).sin().abs();
    let q = (40.0 * c + 50.0 * p.z).sin().abs();
    let ring = (0.5 * (t + 1.0)).powf(0.6);
    let brown = ring * (0.6 * q + 0.3);
    let green = ring * (0.2 * q + 0.8);
    let g0 = 0.5 * t.powf(0.3);
    let red = (0.5 * brown + 0.35 * green) * 2.0 * g0;
    let blue = (0.25 * brown + 0.35 * green) * 2.0 * g0;
    let grn = g0 * (brown.max(green) * (0.15 * q + 0.85));
    DVec3::new(red, grn, blue)
}

/// `mount`'s colormap index from the height, the noise and the slope
/// (`nz`: the normal's z).
pub fn mount_index(p: DVec3, nz: f64, turbulence: f64, slope: f64) -> usize {
    let h = p.z + turbulence * chaos(p, 7) - slope * (1.0 - nz);
    colormap::index(256.0 * h)
}

// Values copied from the noise spec's `%.17g` test vectors.
#[cfg(test)]
#[allow(clippy::excessive_precision)]
mod tests {
    use super::super::noise::noise;
    use super::*;

    #[test]
    fn checker_cells_alternate_across_every_face() {
        // k: (−1, 0] → 1, (0, 1) → 0, [1, 2) → 1.
        assert!(!checker_odd(DVec3::new(0.5, 0.5, 0.5)));
        assert!(checker_odd(DVec3::new(1.5, 0.5, 0.5)));
        assert!(checker_odd(DVec3::new(-0.5, 0.5, 0.5)));
        assert!(checker_odd(DVec3::new(0.0, 0.5, 0.5)));
        assert!(!checker_odd(DVec3::new(1.5, 1.5, 0.5)));
        // −1.5: trunc(2.5) = 2, even like (0, 1).
        assert!(!checker_odd(DVec3::new(-1.5, 0.5, 0.5)));
        // −1.5, 1.5, 0.5: 2 + 1 + 0, odd.
        assert!(checker_odd(DVec3::new(-1.5, 1.5, 0.5)));
        let _ = checker_odd(DVec3::splat(f64::NAN));
    }

    #[test]
    fn blotch_blends_above_mix_only() {
        assert_eq!(blotch_weight(0.1, 0.2), None);
        assert_eq!(blotch_weight(0.6, 0.2), Some((0.6 - 0.2) / 0.8));
        // w < EPS leaves the surface alone.
        assert_eq!(blotch_weight(0.2 + 1e-7, 0.2), None);
        // Vector 5 of the noise spec: Noise = 0.2163848876953125.
        let n = noise(DVec3::splat(0.5));
        assert_eq!(blotch_weight(n, 0.0), Some(0.2163848876953125));
    }

    #[test]
    fn marble_index_is_the_floor_of_255_m() {
        // Noise spec §12, vector 10: Marble = 0.94536491033115999.
        let (m, k) = marble_value(DVec3::new(1.5, -2.5, 3.5));
        assert_eq!(m, 0.94536491033115999);
        assert_eq!(k, 241); // 255 · 0.945… = 241.07
    }

    #[test]
    fn fbm_is_offset_below_the_threshold_and_scaled_above() {
        // Vector 5, F1 = fBm(p, 0.5, 2, 6) = 0.31428289413452148.
        let mut f = FbmParams {
            offset: 0.1,
            scale: 2.0,
            omega: 0.5,
            lambda: 2.0,
            octaves: 6,
            threshold: 0.5,
        };
        let p = DVec3::splat(0.5);
        assert_eq!(fbm_value(p, &f), (0.1, 25));
        f.threshold = 0.2;
        let v = 0.1 + 2.0 * (0.31428289413452148 - 0.2);
        assert_eq!(fbm_value(p, &f), (v, 83)); // 255 · 0.3286 = 83.8
        f.scale = 100.0;
        assert_eq!(fbm_value(p, &f).1, 255);
    }

    #[test]
    fn wood_follows_the_formula_at_a_lattice_point() {
        // At p = 0: c = Chaos(0, 7) = Σ 2⁻ᵏ Noise(0) = Noise(0)·(2 − 2⁻⁶).
        let n0 = -0.0339202880859375;
        let c = chaos(DVec3::ZERO, 7);
        assert!((c - n0 * (2.0 - 1.0 / 64.0)).abs() < 1e-15);
        let t = (8.0 * c).sin().sin().abs();
        let q = (40.0 * c).sin().abs();
        let ring = ((t + 1.0) / 2.0).powf(0.6);
        let (brown, green) = (ring * (0.6 * q + 0.3), ring * (0.2 * q + 0.8));
        let g0 = t.powf(0.3) / 2.0;
        let w = wood(DVec3::ZERO);
        assert!((w.x - 2.0 * g0 * (0.5 * brown + 0.35 * green)).abs() < 1e-15);
        assert!((w.y - g0 * green * (0.15 * q + 0.85)).abs() < 1e-15);
        assert!((w.z - 2.0 * g0 * (0.25 * brown + 0.35 * green)).abs() < 1e-15);
    }

    #[test]
    fn mount_takes_lower_entries_on_steep_slopes() {
        let p = DVec3::new(0.0, 0.0, 0.5);
        assert_eq!(mount_index(p, 1.0, 0.0, 0.3), 128);
        // Slope 0.3, normal z 0.5: 256·(0.5 − 0.15) = 89.6.
        assert_eq!(mount_index(p, 0.5, 0.0, 0.3), 89);
        assert_eq!(mount_index(DVec3::new(0.0, 0.0, 2.0), 1.0, 0.0, 0.0), 255);
        assert_eq!(mount_index(DVec3::new(0.0, 0.0, -2.0), 1.0, 0.0, 0.0), 0);
    }
}
