//! Numbers as text that the Rayshade reader reads back to the same value.
//! The reader parses every number as an `f64` and rounds it to `f32` where
//! the scene model holds one, so an `f32` is written in its shortest
//! decimal form only when that form survives the double rounding (parsing
//! to `f64`, then to `f32`), and otherwise as the shortest `f64` text of
//! its exact value, which does. Far from 1 the exponent form (`1e-30`) is
//! used, which the lexer reads (spec 2.4), instead of dozens of zeros.
//!
//! Unit vectors are the other half: the reader normalises plane and disc
//! normals, triangle vertex normals and light directions, and normalising
//! a unit `f32` vector again can move it by an ulp. `preimage` finds a
//! vector near it that the reader's own constructor turns into exactly the
//! stored one.

use crate::math::Vec3;

/// Why a number cannot be written.
pub(super) fn not_finite(what: &str) -> String {
    format!("{what} is not a finite number")
}

fn shortest<T: std::fmt::Display + std::fmt::LowerExp>(v: T, magnitude: f64) -> String {
    if magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// An `f64` (finite) in the shortest text that parses back to it.
pub(super) fn f64_text(v: f64) -> String {
    shortest(v, v.abs())
}

/// An `f32` (finite) in the shortest text that the reader's
/// parse-as-`f64`-then-round reads back to the same bits.
pub(super) fn f32_text(v: f32) -> String {
    let s = shortest(v, v.abs() as f64);
    match s.parse::<f64>() {
        Ok(x) if (x as f32).to_bits() == v.to_bits() => s,
        _ => f64_text(v as f64),
    }
}

/// `v` as text, or why not.
pub(super) fn real(v: f64, what: &str) -> Result<String, String> {
    if v.is_finite() {
        Ok(f64_text(v))
    } else {
        Err(not_finite(what))
    }
}

/// An `f32` as text, or why not.
pub(super) fn real32(v: f32, what: &str) -> Result<String, String> {
    if v.is_finite() {
        Ok(f32_text(v))
    } else {
        Err(not_finite(what))
    }
}

/// Three numbers: a point, vector or colour.
pub(super) fn triple(v: Vec3, what: &str) -> Result<String, String> {
    Ok(format!(
        "{} {} {}",
        real32(v.x, what)?,
        real32(v.y, what)?,
        real32(v.z, what)?
    ))
}

/// Three `f64` numbers.
pub(super) fn triple64(v: [f64; 3], what: &str) -> Result<String, String> {
    Ok(format!(
        "{} {} {}",
        real(v[0], what)?,
        real(v[1], what)?,
        real(v[2], what)?
    ))
}

/// The `f32` `k` ulps away from `x` (towards +∞ for k > 0), through zero.
pub(super) fn step(x: f32, k: i32) -> f32 {
    // The ordered integer line of f32s: negatives mirrored below zero.
    let bits = x.to_bits() as i32;
    let ordered = if bits < 0 { i32::MIN - bits } else { bits };
    let moved = ordered.saturating_add(k);
    let back = if moved < 0 { i32::MIN - moved } else { moved };
    f32::from_bits(back as u32)
}

/// `x`, then the floats 1, 2, … `reach` ulps either side of it.
pub(super) fn nearby(x: f32, reach: i32) -> impl Iterator<Item = f32> {
    (0..=reach)
        .flat_map(move |k| [step(x, k), step(x, -k)])
        .skip(1)
}

/// A vector that `makes` turns into the wanted value (`makes` answers
/// whether it does): `unit` itself, else `unit / r` for reciprocal lengths
/// r spread over [½, 1) (a golden-ratio sequence; powers of two would only
/// repeat the same roundings), each nudged by an ulp per component. The
/// reader's normalisation is `v · (1/|v|)`; a vector a rounding short of
/// unit length is only reached through the right rounding of `1/|v|`,
/// which some r gives: on random unit vectors a few dozen tries on
/// average, a few thousand at worst. `None` after `MAX_SCALES` r values.
pub(super) fn preimage(unit: Vec3, makes: impl Fn(Vec3) -> bool) -> Option<Vec3> {
    if makes(unit) {
        return Some(unit);
    }
    const MAX_SCALES: u32 = 20_000;
    const GOLDEN: f64 = 0.618_033_988_749_894_9;
    for k in 0..MAX_SCALES {
        let r = 0.5 + 0.5 * (k as f64 * GOLDEN).fract();
        let base = unit / r as f32;
        for dx in [0, 1, -1] {
            for dy in [0, 1, -1] {
                for dz in [0, 1, -1] {
                    let v = Vec3::new(step(base.x, dx), step(base.y, dy), step(base.z, dz));
                    if v.is_finite() && makes(v) {
                        return Some(v);
                    }
                }
            }
        }
    }
    None
}
