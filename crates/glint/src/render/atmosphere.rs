//! Rayshade's atmosphere (spec 9): fog, mist and fog decks blend a ray's
//! colour towards the effect's colour with the distance it travelled in
//! the outermost medium (rays inside transparent objects, shadow rays and
//! light are not touched). A distance equal to the thinness halves what
//! is left of the original colour. Effects apply last written first, as
//! Rayshade applies them.

use glam::DVec3;

use crate::math::{Color, Ray};
use crate::scene::{AtmosphereEffect, EPS};
use crate::texture::sums::turbulence;

/// `colour` after the effects, for `ray` ending at distance `distance`
/// (Rayshade's FAR for rays that hit nothing).
pub fn apply(effects: &[AtmosphereEffect], mut colour: Color, ray: &Ray, distance: f32) -> Color {
    let wide = |v: glam::Vec3| DVec3::new(v.x as f64, v.y as f64, v.z as f64);
    let (origin, dir, d) = (wide(ray.origin), wide(ray.dir), distance as f64);
    for effect in effects.iter().rev() {
        colour = match *effect {
            AtmosphereEffect::Fog { color, thinness } => blend(colour, color, thinness, d),
            AtmosphereEffect::Mist {
                color,
                thinness,
                zero,
                scale,
            } => {
                let (z0, z1) = (origin.z, origin.z + dir.z * d);
                let density = |z: f64| (zero - z / scale).exp();
                let mean = if ((z1 - z0) / scale).abs() <= EPS as f64 {
                    density(z1)
                } else {
                    (density(z0) - density(z1)) * scale / (z1 - z0)
                };
                blend(colour, color, thinness, d * mean)
            }
            AtmosphereEffect::FogDeck {
                altitude,
                offset,
                scale,
                chaoscale,
                octaves,
                color,
                thinness,
            } => {
                let h = (altitude - origin.z) / dir.z;
                if !(h > 0.0 && h < d) {
                    continue;
                }
                let p = (origin + dir * h) * DVec3::from_array(scale);
                let denominator = offset + chaoscale * turbulence(p, octaves.max(0) as u32);
                if denominator < EPS as f64 {
                    // Practically infinite thinness: no fog there.
                    continue;
                }
                let thicker = thinness * (1.0 / denominator) as f32;
                blend(colour, color, thicker, d - h)
            }
        };
    }
    colour
}

/// Each channel k: att·colour + (1 − att)·fog, att = ½^(distance/τ_k).
fn blend(colour: Color, fog: Color, thinness: Color, distance: f64) -> Color {
    let mut out = colour;
    for k in 0..3 {
        let a = attenuation(distance, thinness[k] as f64) as f32;
        out[k] = a * colour[k] + (1.0 - a) * fog[k];
    }
    out
}

/// Rayshade's att(d, τ): 0 below a thinness of EPS, and where the
/// exponent falls under −10 (or is undefined).
fn attenuation(d: f64, thinness: f64) -> f64 {
    if thinness < EPS as f64 {
        return 0.0;
    }
    let exponent = std::f64::consts::LN_2 * -d / thinness;
    if exponent.is_nan() || exponent < -10.0 {
        0.0
    } else {
        exponent.exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    fn ray(dir: Vec3) -> Ray {
        Ray::new(Vec3::new(0.0, 0.0, 1.0), dir)
    }

    #[test]
    fn fog_halves_the_colour_at_its_thinness_and_hides_what_is_far() {
        let fog = [AtmosphereEffect::Fog {
            color: Color::new(1.0, 1.0, 1.0),
            thinness: Color::new(2.0, 4.0, 0.0),
        }];
        let c = apply(&fog, Color::ZERO, &ray(Vec3::X), 2.0);
        // Red: half way to white at d = τ; green: ½^(½); blue: τ < EPS.
        assert!(
            (c.x - 0.5).abs() < 1e-6 && (c.y - (1.0 - 0.5f32.sqrt())).abs() < 1e-6 && c.z == 1.0
        );
        let far = apply(&fog, Color::ZERO, &ray(Vec3::X), 1e14);
        assert_eq!(far, Color::ONE);
    }

    #[test]
    fn mist_uses_the_mean_density_along_the_ray() {
        let mist = |zero| {
            [AtmosphereEffect::Mist {
                color: Color::ONE,
                thinness: Color::splat(1.0),
                zero,
                scale: 1.0,
            }]
        };
        // Level at z = 1 with zero = 1: density e⁰ = 1, so like fog.
        let level = apply(&mist(1.0), Color::ZERO, &ray(Vec3::X), 1.0);
        assert!((level.x - 0.5).abs() < 1e-6, "{level}");
        // Straight up from z = 1 to 3: mean density (e⁰ − e⁻²)/2.
        let up = apply(&mist(1.0), Color::ZERO, &ray(Vec3::Z), 2.0);
        let mean = (1.0 - (-2.0f64).exp()) / 2.0;
        let expected = 1.0 - 0.5f64.powf(2.0 * mean);
        assert!((up.x as f64 - expected).abs() < 1e-6, "{up} {expected}");
        // Down into the dense mist to FAR: all mist colour, no NaN.
        assert_eq!(
            apply(&mist(1.0), Color::ZERO, &ray(-Vec3::Z), 1e14),
            Color::ONE
        );
    }

    #[test]
    fn fog_decks_fog_only_beyond_the_crossing() {
        let deck = [AtmosphereEffect::FogDeck {
            altitude: 0.0,
            offset: 1.0,
            scale: [1.0, 1.0, 1.0],
            chaoscale: 0.0,
            octaves: 1,
            color: Color::ONE,
            thinness: Color::splat(1.0),
        }];
        // From z = 1 straight down: crosses at h = 1, fogs the last metre.
        let c = apply(&deck, Color::ZERO, &ray(-Vec3::Z), 2.0);
        assert!((c.x - 0.5).abs() < 1e-6, "{c}");
        // Never crossing: untouched.
        assert_eq!(apply(&deck, Color::ZERO, &ray(Vec3::Z), 5.0), Color::ZERO);
        assert_eq!(apply(&deck, Color::ZERO, &ray(-Vec3::Z), 0.5), Color::ZERO);
    }

    #[test]
    fn fog_deck_turbulence_thickens_the_fog_by_its_chaoscale() {
        // The crossing at (0.37, 0.61, 0): thinness τ / (offset + chaoscale·T)
        // with T the turbulence there, so beyond it, one unit down,
        // att = ½^((1 + 2T)/1).
        let deck = [AtmosphereEffect::FogDeck {
            altitude: 0.0,
            offset: 1.0,
            scale: [1.0, 1.0, 1.0],
            chaoscale: 2.0,
            octaves: 2,
            color: Color::ONE,
            thinness: Color::splat(1.0),
        }];
        let t = turbulence(DVec3::new(0.37f32 as f64, 0.61f32 as f64, 0.0), 2);
        assert!(t > 0.01, "a point where the turbulence is not zero: {t}");
        let from = Ray::new(Vec3::new(0.37, 0.61, 1.0), -Vec3::Z);
        let c = apply(&deck, Color::ZERO, &from, 2.0);
        let expected = 1.0 - 0.5f64.powf(1.0 + 2.0 * t);
        assert!((c.x as f64 - expected).abs() < 1e-6, "{c} {expected}");
    }

    #[test]
    fn fog_deck_turbulence_is_taken_at_the_crossing_times_the_scale() {
        // As above with scale (2, 0.5, 1): the turbulence is that of
        // (0.74, 0.305, 0), the crossing scaled (where the crossing divided
        // by the scale, (0.185, 1.22, 0), has another).
        let deck = [AtmosphereEffect::FogDeck {
            altitude: 0.0,
            offset: 1.0,
            scale: [2.0, 0.5, 1.0],
            chaoscale: 2.0,
            octaves: 2,
            color: Color::ONE,
            thinness: Color::splat(1.0),
        }];
        let (x, y) = (0.37f32 as f64, 0.61f32 as f64);
        let t = turbulence(DVec3::new(x * 2.0, y * 0.5, 0.0), 2);
        let divided = turbulence(DVec3::new(x / 2.0, y / 0.5, 0.0), 2);
        assert!((t - divided).abs() > 0.01, "{t} {divided}");
        let from = Ray::new(Vec3::new(0.37, 0.61, 1.0), -Vec3::Z);
        let c = apply(&deck, Color::ZERO, &from, 2.0);
        let expected = 1.0 - 0.5f64.powf(1.0 + 2.0 * t);
        assert!((c.x as f64 - expected).abs() < 1e-6, "{c} {expected}");
    }

    #[test]
    fn effects_apply_last_written_first() {
        let fog = |c: f32| AtmosphereEffect::Fog {
            color: Color::splat(c),
            thinness: Color::splat(1.0),
        };
        // The last (1.0) first: 0 → 0.5; then the first (0.0): 0.5 → 0.25.
        let c = apply(&[fog(0.0), fog(1.0)], Color::ZERO, &ray(Vec3::X), 1.0);
        assert!((c.x - 0.25).abs() < 1e-6, "{c}");
    }
}
