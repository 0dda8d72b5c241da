//! The textures that move the shading normal (spec 13.5): `bump`,
//! `fbmbump`, `windy` and `gloss`. The perturbation is added in the
//! node's space (13.2), not the texture space; glint renormalises after
//! `fbmbump` too, as the spec's glint note asks.

use glam::DVec3;

use super::noise::dnoise;
use super::sums::{vfbm, windy, WindyParams};

/// `bump`: N ← normalise(N + scale·DNoise(p)).
pub fn bump(n: DVec3, p: DVec3, scale: f64) -> DVec3 {
    let d = dnoise(p);
    renormalised(n + DVec3::new(d.x * scale, d.y * scale, d.z * scale), n)
}

/// `fbmbump`: N ← normalise(N + (offset + scale·VfBm)), per component in
/// that grouping (noise spec §14.5).
pub fn fbm_bump(
    n: DVec3,
    p: DVec3,
    offset: f64,
    scale: f64,
    omega: f64,
    lambda: f64,
    octaves: u32,
) -> DVec3 {
    let v = vfbm(p, omega, lambda, octaves);
    let add = |n: f64, v: f64| n + (offset + scale * v);
    renormalised(DVec3::new(add(n.x, v.x), add(n.y, v.y), add(n.z, v.z)), n)
}

/// `windy`: N ← normalise(N + scale·Windy(p)).
pub fn windy_bump(n: DVec3, p: DVec3, scale: f64, w: &WindyParams) -> DVec3 {
    let b = windy(p, w);
    renormalised(n + b * scale, n)
}

/// `gloss`: N tilted by (1 − glossiness)(ξa + ηb), (ξ, η) in [−1, 1]².
pub fn gloss(n: DVec3, glossiness: f64, xi: f64, eta: f64) -> DVec3 {
    let mut a = DVec3::new(-n.y, n.x, 0.0);
    if a == DVec3::ZERO {
        a = DVec3::new(n.z, 0.0, -n.x);
    }
    let a = a.normalize_or_zero();
    let b = n.cross(a);
    renormalised(n + (a * xi + b * eta) * (1.0 - glossiness), n)
}

/// A perturbed normal made unit, or the old one where it vanished.
fn renormalised(v: DVec3, old: DVec3) -> DVec3 {
    v.try_normalize().unwrap_or(old)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_adds_scaled_dnoise_and_renormalises() {
        // Noise spec vector 1: DNoise(0) = (−0.0339…, −0.0859375, 0.4230…).
        let n = bump(DVec3::Z, DVec3::ZERO, 2.0);
        let want = (DVec3::Z + dnoise(DVec3::ZERO) * 2.0).normalize();
        assert!((n - want).length() < 1e-15);
        assert!((dnoise(DVec3::ZERO).y + 0.0859375).abs() == 0.0);
        assert_eq!(bump(DVec3::Z, DVec3::ZERO, 0.0), DVec3::Z);
    }

    #[test]
    fn fbmbump_adds_offset_and_scaled_vfbm() {
        // One octave: VfBm = DNoise(p).
        let n = fbm_bump(DVec3::Z, DVec3::ZERO, 0.1, 1.0, 0.5, 2.0, 1);
        let want = (DVec3::Z + DVec3::splat(0.1) + dnoise(DVec3::ZERO)).normalize();
        assert!((n - want).length() < 1e-15);
    }

    #[test]
    fn gloss_one_is_a_mirror_and_less_tilts_across_the_normal() {
        assert_eq!(gloss(DVec3::Z, 1.0, 0.7, -0.3), DVec3::Z);
        // N = z: a = normalise(0, 0, 0) fails, so a = (1, 0, 0)·… = x.
        let n = gloss(DVec3::Z, 0.5, 1.0, 0.0);
        assert!((n - DVec3::new(0.5, 0.0, 1.0).normalize()).length() < 1e-15);
        // N = x: a = (0, 1, 0), b = x × y = z.
        let n = gloss(DVec3::X, 0.0, 0.0, 1.0);
        assert!((n - DVec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-15);
    }
}
