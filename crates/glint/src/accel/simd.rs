//! The one place glint uses `unsafe`: SIMD instructions that safe Rust
//! does not reach. Each function here has a scalar twin, and the tests
//! hold them to the same results.
//!
//! Why, for the conversion: Rust's `as` from `f32` to an integer must turn NaN into 0 and
//! saturate out-of-range values, so each conversion is six instructions
//! around one `cvttss2si`. The SAH binning converts three per primitive
//! per split, and the checks were a third of its instructions. Intrinsics
//! of baseline SSE2 are still `unsafe` to call from code without a
//! `#[target_feature]` attribute of its own, even where the feature is
//! always there, hence this module. For the loads: a `Vec3` becomes a
//! `Vec3A` in five instructions (three lanes gathered, the fourth filled),
//! and the SAH build loads both corners of every item's box at every
//! split (6 % of a big build's instructions); one unaligned load of four
//! lanes does it.

#![allow(unsafe_code)]

use std::mem::{offset_of, size_of};

use glam::{Vec3, Vec3A};

use crate::math::Aabb;

// `box_corners` reads an `Aabb` as six consecutive `f32`s.
const _: () = assert!(
    size_of::<Aabb>() == 24
        && offset_of!(Aabb, min) == 0
        && offset_of!(Aabb, max) == 12
        && offset_of!(Vec3, x) == 0
        && offset_of!(Vec3, y) == 4
        && offset_of!(Vec3, z) == 8
);

/// The corners of `b` in SIMD registers. Their fourth lanes hold other
/// coordinates of the same box, not 0: callers use the first three lanes
/// only (which every operation of the SAH build on them does: lanes are
/// compared, added and taken apart lane by lane, and turned back into
/// `Vec3`s).
#[inline(always)]
pub(crate) fn box_corners(b: &Aabb) -> (Vec3A, Vec3A) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_loadu_ps, _mm_shuffle_ps};
        let at = (b as *const Aabb).cast::<f32>();
        // SAFETY: `b` is a reference, so its 24 bytes are readable; the
        // assertion above fixes them as min.x, min.y, min.z, max.x,
        // max.y, max.z. The loads read floats 0..4 and 2..6 of them,
        // both inside, and `loadu` needs no alignment. SSE is part of
        // x86-64 itself.
        unsafe {
            let min = _mm_loadu_ps(at);
            // min.z, max.x, max.y, max.z, turned to max.x, max.y, max.z, min.z.
            let high = _mm_loadu_ps(at.add(2));
            let max = _mm_shuffle_ps::<0b00_11_10_01>(high, high);
            (Vec3A::from(min), Vec3A::from(max))
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        box_corners_scalar(b)
    }
}

/// `box_corners` in plain Rust (fourth lanes as `Vec3A` fills them).
#[cfg(any(test, not(target_arch = "x86_64")))]
pub(crate) fn box_corners_scalar(b: &Aabb) -> (Vec3A, Vec3A) {
    (Vec3A::from(b.min), Vec3A::from(b.max))
}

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
#[cfg(any(test, not(target_arch = "x86_64")))]
pub(crate) fn truncate_lanes_scalar(v: Vec3A) -> [usize; 3] {
    [v.x as usize, v.y as usize, v.z as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_corners_agree_with_the_scalar_conversion_in_three_lanes() {
        let boxes = [
            Aabb::new(Vec3::new(-1.0, 2.0, -3.5), Vec3::new(4.0, 5.25, 6.0)),
            Aabb::new(Vec3::splat(f32::MIN_POSITIVE), Vec3::splat(f32::MAX)),
            Aabb::new(Vec3::new(1e-30, -0.0, 7.0), Vec3::new(1e30, 0.0, 7.0)),
        ];
        for b in &boxes {
            let ((min, max), (min_s, max_s)) = (box_corners(b), box_corners_scalar(b));
            assert_eq!(Vec3::from(min), Vec3::from(min_s), "{b:?}");
            assert_eq!(Vec3::from(max), Vec3::from(max_s), "{b:?}");
            assert_eq!(Vec3::from(min), b.min);
            assert_eq!(Vec3::from(max), b.max);
        }
    }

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
