//! The seeded random numbers of sampling, the strata of a pixel's
//! samples, and the shuffle that pairs them with the secondary strata
//! (`pixel_sampler.rs` places the samples). Every random number is a hash
//! of (seed, pixel, sample), so a render is the same bit for bit whatever
//! the threads or the tile order.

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

/// Two more uniform numbers in `[0, 1)` for sample `s` of pixel `(x, y)`:
/// the `draw`-th pair that shading takes for that sample (lens, lights,
/// gloss, time), from a stream of its own, apart from `random_pair`'s.
#[inline]
pub fn random_draw(seed: u64, x: u32, y: u32, s: u32, draw: u32) -> (f32, f32) {
    random_pair(
        seed ^ 0xd1b5_4a32_d192_ed03,
        x,
        y,
        s ^ draw.wrapping_mul(0x9e37_79b9).rotate_left(16),
    )
}

/// A bijection of `0..n` chosen by `key`: a fixed pseudo-random shuffle
/// that `permute(i, n, key)` evaluates at one index without building it
/// (invertible mixing on the next power of two, walked until it lands
/// inside `0..n`). It keeps a pixel's secondary strata (lens, light,
/// gloss, time) from lining up with its sub-pixel positions, as
/// Rayshade's fixed tables do (6.1), and differs from pixel to pixel.
pub fn permute(i: u32, n: u32, key: u64) -> u32 {
    if n <= 1 {
        return 0;
    }
    let bits = 32 - (n - 1).leading_zeros();
    let mask = (1u64 << bits) - 1;
    let (k0, k1) = (mix(key) & mask, (mix(key ^ 0x5851_f42d) | 1) & mask);
    let mut v = i as u64;
    loop {
        // Each step is a bijection of the `bits`-bit integers: xor with a
        // constant, multiply by an odd number, xor-shift right.
        v ^= k0;
        v = v.wrapping_mul(k1) & mask;
        v ^= v >> (bits / 2 + 1);
        v = v.wrapping_mul(0x2c1b_3c6d | 1) & mask;
        v ^= v >> (bits / 2 + 1);
        if v < n as u64 {
            return v as u32;
        }
    }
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
    fn permutations_are_bijections_that_vary_with_the_key() {
        for n in [1, 2, 3, 7, 9, 16, 64, 100] {
            for key in [0, 1, 12345] {
                let mut seen = vec![false; n as usize];
                for i in 0..n {
                    let p = permute(i, n, key);
                    assert!(p < n && !seen[p as usize], "n {n} key {key} i {i}");
                    seen[p as usize] = true;
                }
            }
        }
        let a: Vec<u32> = (0..16).map(|i| permute(i, 16, 1)).collect();
        let b: Vec<u32> = (0..16).map(|i| permute(i, 16, 2)).collect();
        assert_ne!(a, b);
        assert_ne!(a, (0..16).collect::<Vec<_>>());
        // Over many keys one index lands everywhere: the key reaches every
        // bit of the shuffle (its first xor among them).
        let mut reached = [false; 16];
        for key in 0..256 {
            reached[permute(0, 16, key) as usize] = true;
        }
        assert!(reached.iter().all(|&r| r), "{reached:?}");
    }

    #[test]
    fn draws_are_a_stream_apart_from_the_positions() {
        assert_ne!(random_draw(1, 2, 3, 4, 0), random_pair(1, 2, 3, 4));
        assert_ne!(random_draw(1, 2, 3, 4, 0), random_draw(1, 2, 3, 4, 1));
        assert_eq!(random_draw(1, 2, 3, 4, 5), random_draw(1, 2, 3, 4, 5));
        // Every seed has a stream of its own: no two of these agree.
        let seeds: Vec<(f32, f32)> = (0..16).map(|seed| random_draw(seed, 2, 3, 4, 0)).collect();
        for (i, a) in seeds.iter().enumerate() {
            assert!(seeds[i + 1..].iter().all(|b| b != a), "seed {i}");
        }
        let mean: f32 = (0..10_000)
            .map(|d| random_draw(9, 1, 1, 0, d).1)
            .sum::<f32>()
            / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02, "{mean}");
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
