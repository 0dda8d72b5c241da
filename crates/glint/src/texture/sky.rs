//! The two fBm textures that make surfaces transparent (spec 13.5):
//! Gardner's `cloud` for a unit sphere, seen along the ray in the sphere's
//! primitive space, and `sky`. Both return the factors to apply; the
//! surface is changed by `apply`.

use glam::DVec3;

use super::sums::{fbm, EPSILON};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CloudParams {
    pub scale: f64,
    pub omega: f64,
    pub lambda: f64,
    pub octaves: u32,
    /// M = 1/(1 − β), negative for H > 0 (reproduced as written).
    pub maxval: f64,
    pub cthresh: f64,
    pub lthresh: f64,
    pub transcale: f64,
}

/// What `cloud` does: (transp, diffuse factor, ambient factor).
pub fn cloud(p: DVec3, origin: DVec3, dir: DVec3, c: &CloudParams) -> (f64, f64, f64) {
    let d2 = origin.dot(origin);
    if d2.abs() < 1.0 + EPSILON {
        return (1.0, 0.0, 0.0);
    }
    let f = fbm(p, c.omega, c.lambda, c.octaves);
    let it = ((c.maxval + f) * 0.5 / c.maxval).clamp(0.0, 1.0);
    let d = d2.sqrt();
    let beta = (d2 - 1.0).sqrt() / d;
    let alpha = -origin.dot(dir) / d;
    let limb = (alpha - beta) / (1.0 - beta);
    let range = c.lthresh - c.cthresh;
    let transp = (1.0 - (it - c.cthresh - range * (1.0 - limb)) / c.transcale).clamp(0.0, 1.0);
    let opaque = 1.0 - transp;
    (transp, opaque * (1.0 - c.scale + c.scale * it), opaque)
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkyParams {
    pub scale: f64,
    pub omega: f64,
    pub lambda: f64,
    pub octaves: u32,
    pub cthresh: f64,
    pub lthresh: f64,
}

/// `sky`'s intensity I: the colours scale by I, transp becomes 1 − I.
pub fn sky(p: DVec3, s: &SkyParams) -> f64 {
    let f = fbm(p, s.omega, s.lambda, s.octaves);
    let maxval = 1.0 / (1.0 - s.omega);
    let it = (maxval + f) * 0.5 / maxval;
    let mut it = ((it - s.lthresh) / (s.cthresh - s.lthresh)).clamp(0.0, 1.0);
    if s.scale != 0.0 {
        it = it.powf(s.scale);
    }
    it
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_from_inside_the_cloud_sees_through_it() {
        let c = CloudParams {
            scale: 1.0,
            omega: 0.5,
            lambda: 2.0,
            octaves: 4,
            maxval: -0.5,
            cthresh: 0.2,
            lthresh: 0.5,
            transcale: 1.0,
        };
        assert_eq!(
            cloud(DVec3::ZERO, DVec3::new(0.0, 0.0, 0.5), DVec3::X, &c),
            (1.0, 0.0, 0.0)
        );
    }

    #[test]
    fn cloud_at_the_centre_of_the_outline_uses_limb_one() {
        // Zero octaves: f = 0, I = clamp(½) = 0.5 whatever M; the ray aims
        // at the centre from distance 2: α = 1, limb = 1.
        let c = CloudParams {
            scale: 0.5,
            omega: 0.5,
            lambda: 2.0,
            octaves: 0,
            maxval: -0.5,
            cthresh: 0.1,
            lthresh: 0.9,
            transcale: 2.0,
        };
        let (t, diff, amb) = cloud(DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, &c);
        // transp = 1 − (0.5 − 0.1)/2 = 0.8.
        assert!((t - 0.8).abs() < 1e-15);
        assert!((amb - 0.2).abs() < 1e-15);
        assert!((diff - 0.2 * (1.0 - 0.5 + 0.25)).abs() < 1e-15);
    }

    #[test]
    fn sky_maps_fbm_between_the_thresholds() {
        // Zero octaves: I = 0.5 before the thresholds.
        let mut s = SkyParams {
            scale: 0.0,
            omega: 0.5,
            lambda: 2.0,
            octaves: 0,
            cthresh: 0.75,
            lthresh: 0.25,
        };
        assert_eq!(sky(DVec3::ZERO, &s), 0.5);
        s.scale = 2.0;
        assert_eq!(sky(DVec3::ZERO, &s), 0.25);
        s.lthresh = 0.6;
        assert_eq!(sky(DVec3::ZERO, &s), 0.0);
    }
}
