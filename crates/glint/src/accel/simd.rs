//! The one place glint uses `unsafe`: SIMD instructions that safe Rust
//! does not reach. Each function here has a scalar twin, and the tests
//! hold them to the same results.
//!
//! Why: Rust's `as` from `f32` to an integer must turn NaN into 0 and
//! saturate out-of-range values, so each conversion is six instructions
//! around one `cvttss2si`. The SAH binning converts three per primitive
//! per split, and the checks were a third of its instructions. Intrinsics
//! of baseline SSE2 are still `unsafe` to call from code without a
//! `#[target_feature]` attribute of its own, even where the feature is
//! always there, hence this module.

#![allow(unsafe_code)]

use glam::Vec3A;

/// The three lanes of `v`, truncated towards zero. Each lane must lie in
/// `[0, 2^31)` (NaN and out-of-range lanes give unspecified results, but
/// never undefined behaviour).
#[inline(always)]
pub(crate) fn truncate_lanes(v: Vec3A) -> [usize; 3] {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_cvtsi128_si32, _mm_cvttps_epi32, _mm_shuffle_epi32};
        // SAFETY: SSE2 is part of x86-64 itself, so these instructions
        // exist on every CPU this code can run on; they work on registers
        // only (no memory is read or written), and every input value,
        // NaN included, has a defined result (0x80000000 for what does not
        // fit), so nothing else must hold.
        unsafe {
            let i = _mm_cvttps_epi32(v.into());
            [
                _mm_cvtsi128_si32(i) as u32 as usize,
                _mm_cvtsi128_si32(_mm_shuffle_epi32::<0b01>(i)) as u32 as usize,
                _mm_cvtsi128_si32(_mm_shuffle_epi32::<0b10>(i)) as u32 as usize,
            ]
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        truncate_lanes_scalar(v)
    }
}

/// `truncate_lanes` in plain Rust.
#[allow(dead_code)]
pub(crate) fn truncate_lanes_scalar(v: Vec3A) -> [usize; 3] {
    [v.x as usize, v.y as usize, v.z as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truncating_lanes_agrees_with_the_scalar_conversion() {
        let mut values = vec![
            0.0,
            -0.0,
            f32::MIN_POSITIVE,
            0.5,
            0.999_999_94,
            1.0,
            1.000_000_1,
            14.999_999,
            15.0,
            15.5,
            16_777_216.0,
            2_147_483_520.0,
        ];
        // And a spread of others, from a fixed sequence.
        let mut state = 0x2545_f491_u32;
        for _ in 0..10_000 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            values.push((state >> 8) as f32 / (1 << 24) as f32 * 16.0);
        }
        for w in values.windows(3) {
            let v = Vec3A::new(w[0], w[1], w[2]);
            assert_eq!(truncate_lanes(v), truncate_lanes_scalar(v), "{v:?}");
        }
    }
}
