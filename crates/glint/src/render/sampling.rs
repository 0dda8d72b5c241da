//! Where in a pixel the samples go, and the seeded random numbers that
//! jitter them. Every random number is a hash of (seed, pixel, sample), so a
//! render is the same bit for bit whatever the threads or the tile order.

/// SplitMix64's finaliser: a good 64-bit mix of any input.
#[inline]
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Two uniform numbers in `[0, 1)` for sample `s` of pixel `(x, y)`.
#[inline]
pub fn random_pair(seed: u64, x: u32, y: u32, s: u32) -> (f32, f32) {
    let h = mix(seed ^ mix(((x as u64) << 32 | y as u64) ^ mix(s as u64 + 0x9e37_79b9)));
    let to_unit = |bits: u64| (bits >> 40) as f32 / (1u64 << 24) as f32;
    (to_unit(h), to_unit(h << 24))
}

/// The strata of `n` samples: the most nearly square `columns × rows` grid
/// with `columns · rows = n`.
pub fn strata(n: u32) -> (u32, u32) {
    let n = n.max(1);
    let mut rows = (n as f64).sqrt() as u32;
    while n % rows != 0 {
        rows -= 1;
    }
    (n / rows, rows)
}

/// Offset in `[0,1)²` of sample `s` of `n` within pixel `(x, y)`: one
/// jittered point per stratum; a single sample sits at the pixel centre.
#[inline]
pub fn sample_offset(seed: u64, x: u32, y: u32, s: u32, n: u32) -> (f32, f32) {
    if n <= 1 {
        return (0.5, 0.5);
    }
    let (cols, rows) = strata(n);
    let (jx, jy) = random_pair(seed, x, y, s);
    let (cx, cy) = (s % cols, s / cols);
    (
        (cx as f32 + jx) / cols as f32,
        (cy as f32 + jy) / rows as f32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strata_are_near_square_and_exact() {
        assert_eq!(strata(1), (1, 1));
        assert_eq!(strata(4), (2, 2));
        assert_eq!(strata(6), (3, 2));
        assert_eq!(strata(7), (7, 1));
        assert_eq!(strata(16), (4, 4));
    }

    #[test]
    fn each_sample_lies_in_its_own_stratum() {
        let n = 6;
        let (cols, rows) = strata(n);
        for s in 0..n {
            let (u, v) = sample_offset(7, 3, 4, s, n);
            assert_eq!(
                ((u * cols as f32) as u32, (v * rows as f32) as u32),
                (s % cols, s / cols)
            );
        }
    }

    #[test]
    fn random_numbers_are_reproducible_and_vary() {
        assert_eq!(random_pair(1, 2, 3, 4), random_pair(1, 2, 3, 4));
        assert_ne!(random_pair(1, 2, 3, 4), random_pair(1, 2, 3, 5));
        assert_ne!(random_pair(1, 2, 3, 4), random_pair(2, 2, 3, 4));
        let mean: f32 = (0..10_000).map(|i| random_pair(9, i, 0, 0).0).sum::<f32>() / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02, "{mean}");
    }
}
