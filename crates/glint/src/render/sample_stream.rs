//! What one eye sample carries down its ray tree: which stratum of the
//! secondary effects it takes (Rayshade's sample number, 6.1), its random
//! numbers, and its time. The lens point (5.3), the point of an extended
//! light (7.6) and the tilt of a glossy surface (13.5 `gloss`) each take
//! one jittered point of the sample's stratum of the unit square; area
//! light cells (7.7) take fresh uniform points; the shutter (16) takes the
//! stratum as its slot. Reflected, refracted and shadow rays inherit all of
//! it, as in Rayshade.
//!
//! Every number is a hash of (seed, pixel, sample, draw), so a pixel comes
//! out the same whatever thread or tile traces it; except under Rayshade's
//! own sampler (`rayshade_sampling.rs`), where the stream is a stretch of
//! the one `drand48` sequence the whole render draws from, in order.

use super::sampling::random_draw;
use crate::texture::noise::Drand48;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleStream {
    seed: u64,
    x: u32,
    y: u32,
    /// Which sample of the pixel this is (its sub-pixel cell).
    cell: u32,
    /// The stratum of the secondary effects, `0..cols·rows`.
    stratum: u32,
    cols: u32,
    rows: u32,
    draws: u32,
    /// Under Rayshade's sampler: the render's one generator, lent to this
    /// sample while it is traced, drawn from in the order shading asks.
    sequence: Option<Drand48>,
    /// The time of the sample's rays (16).
    pub time: f64,
}

impl SampleStream {
    /// Sample `cell` of pixel `(x, y)`, taking `stratum` of a `cols ×
    /// rows` division of the secondary effects' squares.
    pub fn new(
        seed: u64,
        (x, y): (u32, u32),
        cell: u32,
        stratum: u32,
        (cols, rows): (u32, u32),
    ) -> Self {
        SampleStream {
            seed,
            x,
            y,
            cell,
            stratum,
            cols: cols.max(1),
            rows: rows.max(1),
            draws: 0,
            sequence: None,
            time: 0.0,
        }
    }

    /// A sample of Rayshade's sampler: `stratum` is its sample number (6.1)
    /// in an `n × n` division, and every number comes from `generator`
    /// (given back by `into_sequence`).
    pub fn drawing_from(generator: Drand48, stratum: u32, n: u32) -> Self {
        SampleStream {
            sequence: Some(generator),
            ..SampleStream::new(0, (0, 0), 0, stratum, (n, n))
        }
    }

    /// The generator lent by `drawing_from`, advanced by what was drawn.
    pub fn into_sequence(self) -> Option<Drand48> {
        self.sequence
    }

    /// A lone sample: the whole square is its stratum.
    pub fn single(seed: u64, pixel: (u32, u32)) -> Self {
        SampleStream::new(seed, pixel, 0, 0, (1, 1))
    }

    /// The next pair of uniform numbers in `[0, 1)`.
    #[inline]
    pub fn uniform(&mut self) -> (f32, f32) {
        if let Some(g) = &mut self.sequence {
            // Two draws, the first first: Rayshade's order in every use.
            // (A draw within 2⁻²⁵ of 1 would round up to 1 in f32.)
            let mut next = || (g.next_f64() as f32).min(1.0 - f32::EPSILON / 2.0);
            let a = next();
            return (a, next());
        }
        let r = random_draw(self.seed, self.x, self.y, self.cell, self.draws);
        self.draws = self.draws.wrapping_add(1);
        r
    }

    /// Under Rayshade's sampler, the next `N` numbers of its sequence one by
    /// one, for a use that draws them so (`None` otherwise).
    pub fn sequence_draws<const N: usize>(&mut self) -> Option<[f32; N]> {
        let g = self.sequence.as_mut()?;
        Some(std::array::from_fn(|_| {
            (g.next_f64() as f32).min(1.0 - f32::EPSILON / 2.0)
        }))
    }

    /// A point of `[0, 1)²` inside this sample's stratum, jittered.
    #[inline]
    pub fn in_stratum(&mut self) -> (f32, f32) {
        let (r1, r2) = self.uniform();
        let (u, v) = (self.stratum % self.cols, self.stratum / self.cols);
        (
            (u as f32 + r1) / self.cols as f32,
            (v as f32 + r2) / self.rows as f32,
        )
    }

    /// `in_stratum` stretched over `[−1, 1)²`: the lens and gloss square.
    #[inline]
    pub fn in_stratum_signed(&mut self) -> (f32, f32) {
        let (u, v) = self.in_stratum();
        (u * 2.0 - 1.0, v * 2.0 - 1.0)
    }

    /// The sample's slot of the shutter, `[0, 1)`, jittered within it
    /// when `jitter`, else its start (16).
    pub fn shutter_fraction(&mut self, jitter: bool) -> f64 {
        let r = if jitter { self.uniform().0 as f64 } else { 0.0 };
        (self.stratum as f64 + r) / (self.cols * self.rows) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stratified_points_stay_in_their_stratum_and_vary() {
        for stratum in 0..6 {
            let mut s = SampleStream::new(3, (4, 5), 2, stratum, (3, 2));
            let first = s.in_stratum();
            for _ in 0..50 {
                let (u, v) = s.in_stratum();
                assert_eq!(
                    ((u * 3.0) as u32, (v * 2.0) as u32),
                    (stratum % 3, stratum / 3)
                );
            }
            assert_ne!(first, s.in_stratum());
        }
    }

    #[test]
    fn the_stream_is_a_function_of_pixel_and_sample() {
        let draw = |x, cell| SampleStream::new(1, (x, 0), cell, 0, (1, 1)).uniform();
        assert_eq!(draw(1, 2), draw(1, 2));
        assert_ne!(draw(1, 2), draw(2, 2));
        assert_ne!(draw(1, 2), draw(1, 3));
    }

    #[test]
    fn rayshade_draws_stay_below_one_in_single_precision() {
        // The state before X = 2⁴⁸ − 1, whose draw (1 − 2⁻⁴⁸) rounds to 1
        // in f32: X₀ = a⁻¹·(X − c) mod 2⁴⁸, a⁻¹ by Newton's iteration.
        let a: u64 = 0x5DEE_CE66D;
        let mut inv: u64 = a;
        for _ in 0..6 {
            inv = inv.wrapping_mul(2u64.wrapping_sub(a.wrapping_mul(inv)));
        }
        let last = (1u64 << 48) - 1;
        let before = inv.wrapping_mul(last - 0xB) & last;
        let mut probe = Drand48::with_state(before);
        assert_eq!(probe.next_state(), last);
        let mut s = SampleStream::drawing_from(Drand48::with_state(before), 0, 1);
        let (u, _) = s.uniform();
        assert!(u < 1.0, "{u}");
        let mut s = SampleStream::drawing_from(Drand48::with_state(before), 0, 1);
        let [r, ..] = s.sequence_draws::<2>().unwrap();
        assert!(r < 1.0, "{r}");
    }

    #[test]
    fn shutter_slots_cover_the_interval_once() {
        let mut starts: Vec<f64> = (0..4)
            .map(|k| SampleStream::new(0, (0, 0), 0, k, (2, 2)).shutter_fraction(false))
            .collect();
        starts.sort_by(f64::total_cmp);
        assert_eq!(starts, [0.0, 0.25, 0.5, 0.75]);
        let t = SampleStream::new(0, (0, 0), 0, 3, (2, 2)).shutter_fraction(true);
        assert!((0.75..1.0).contains(&t));
    }
}
