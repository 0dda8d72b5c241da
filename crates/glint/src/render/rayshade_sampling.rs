//! Rayshade's own sampler, the reference algorithm of spec 6.1, for
//! comparisons: with it a jittered picture takes Rayshade's random numbers
//! in Rayshade's order, so it can match Rayshade's picture pixel for pixel
//! where glint's shading agrees to the last bit.
//!
//! One `drand48` sequence, seeded with 1 and past the 4095 numbers that
//! Rayshade's noise set-up takes, feeds every random choice in program
//! order: the sub-cell of a single sample and its vertical and horizontal
//! offsets; the horizontal and vertical offsets of each sample of a fully
//! sampled pixel; the shutter time; then whatever shading draws while the
//! sample is traced (lens, extended and area lights, gloss; the sample's
//! `SampleStream` holds the generator meanwhile). Scanlines go bottom to
//! top, three at a time, and adaptive refinement repeats along a row until
//! nothing changes, testing refined values, so the order of everything
//! depends on everything before: this sampler runs on one thread, and a
//! pixel depends on the whole picture below it. The window is Rayshade's
//! crop window: its edges are always fully sampled.
//!
//! A sample's number (its stratum of lens, lights, gloss and shutter) is
//! Rayshade's table entry, literally: for 6 × 6 samples and more the
//! tables run 1 … n², and the last number falls just outside the square
//! (6.1's quirk), as in Rayshade.
//!
//! Not modelled: the numbers Rayshade draws while bounding animated
//! objects at set-up, so a scene with animated transforms starts from
//! another point of the sequence; and the frames of an animation, which
//! Rayshade renders from one sequence in turn, where every render here
//! starts it afresh.

use super::any_tracer::AnyTracer;
use super::camera::EyeRays;
use super::image::Image;
use super::pixel_sampler::PixelSampler;
use super::sample_stream::SampleStream;
use super::trace_state::TraceState;
use super::{Progress, Window};
use crate::math::Color;
use crate::scene::EPS;
use crate::stats::Counters;
use crate::texture::noise::Drand48;

/// Rayshade's sample numbers: entry `v·n + u` is the number of sub-cell
/// `(u, v)` (u across, v up) of an `n × n` pixel (6.1).
const SAMPLE_NUMBERS: [&[u8]; 8] = [
    &[0],
    &[0, 2, 3, 1],
    &[0, 2, 7, 6, 5, 1, 3, 8, 4],
    &[0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5],
    &[
        0, 8, 23, 17, 2, 19, 12, 4, 20, 15, 3, 21, 16, 9, 6, 14, 10, 24, 1, 13, 22, 7, 18, 11, 5,
    ],
    &[
        6, 32, 3, 34, 35, 1, 7, 11, 27, 28, 8, 30, 24, 14, 16, 15, 23, 19, 13, 20, 22, 21, 17, 18,
        25, 29, 10, 9, 26, 12, 36, 5, 33, 4, 2, 31,
    ],
    &[
        22, 47, 16, 41, 10, 35, 4, 5, 23, 48, 17, 42, 11, 29, 30, 6, 24, 49, 18, 36, 12, 13, 31, 7,
        25, 43, 19, 37, 38, 14, 32, 1, 26, 44, 20, 21, 39, 8, 33, 2, 27, 45, 46, 15, 40, 9, 34, 3,
        28,
    ],
    &[
        8, 58, 59, 5, 4, 62, 63, 1, 49, 15, 14, 52, 53, 11, 10, 56, 41, 23, 22, 44, 45, 19, 18, 48,
        32, 34, 35, 29, 28, 38, 39, 25, 40, 26, 27, 37, 36, 30, 31, 33, 17, 47, 46, 20, 21, 43, 42,
        24, 9, 55, 54, 12, 13, 51, 50, 16, 64, 2, 3, 61, 60, 6, 7, 57,
    ],
];

/// How many numbers Rayshade's noise set-up draws before anything else
/// (the shuffle of its 4096-entry table, rayshade-noise.md §3).
const NOISE_SETUP_DRAWS: usize = 4095;

/// The generator as Rayshade's first sample finds it.
pub(crate) fn rayshade_generator() -> Drand48 {
    let mut g = Drand48::new(1);
    for _ in 0..NOISE_SETUP_DRAWS {
        g.next_state();
    }
    g
}

/// The side `n` of an `n × n` pixel for `samples`, if Rayshade can take
/// it (`sample 1` … `sample 8`).
pub(crate) fn side_of(samples: u32) -> Option<u32> {
    (1..=8).find(|n| n * n == samples)
}

/// Whether a render can use this sampler: the side of its `n × n` pixels,
/// or why not.
pub(crate) fn check(settings: &super::RenderSettings, checkpointed: bool) -> crate::Result<u32> {
    let refuse = |why: String| Err(crate::Error::Invalid(format!("--rayshade-sampling: {why}")));
    if settings.spd {
        return refuse("the SPD procedure shoots its own rays (one per pixel corner)".into());
    }
    if checkpointed {
        return refuse(
            "Rayshade's sampler renders the picture in one pass; it cannot be checkpointed".into(),
        );
    }
    if settings.seed != 0 {
        return refuse(
            "Rayshade's random numbers always start from the same seed; --seed does not apply"
                .into(),
        );
    }
    match side_of(settings.samples) {
        Some(n) => Ok(n),
        None => refuse(format!(
            "Rayshade samples n x n a pixel, n from 1 to 8 (1, 4, 9, ... 64 samples), not {}",
            settings.samples
        )),
    }
}

/// How far a pixel has been sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Sampled {
    Not,
    /// One sample, in this sub-cell.
    Once(u32),
    Fully,
}

/// A scanline of the window: each pixel's value so far and how it was
/// sampled.
#[derive(Clone)]
struct Scanline {
    pix: Vec<Color>,
    samp: Vec<Sampled>,
}

impl Scanline {
    fn new(width: usize) -> Scanline {
        Scanline {
            pix: vec![Color::ZERO; width],
            samp: vec![Sampled::Not; width],
        }
    }
}

/// What the sampler needs of the render.
pub(crate) struct RayshadeSampling<'a> {
    pub tracer: &'a AnyTracer<'a>,
    pub eye: &'a EyeRays,
    /// The filter's weights (and nothing else) are taken from it.
    pub sampler: &'a PixelSampler,
    /// The side of a pixel's `n × n` samples.
    pub n: u32,
    pub jitter: bool,
    /// The filter's width in pixels.
    pub filter_width: f64,
    /// `None` samples every pixel fully.
    pub contrast: Option<Color>,
    /// The frame's start and the shutter's open time, when it is open.
    pub shutter: Option<(f64, f64)>,
    /// The image's height, to turn Rayshade's rows (up) into glint's.
    pub height: u32,
}

/// The sampler at work on one window.
struct Run<'a> {
    s: &'a RayshadeSampling<'a>,
    rng: Drand48,
    numbers: &'static [u8],
    /// Rayshade's `minx` and `miny`: the window's lower-left pixel, rows
    /// counted from the bottom of the image.
    min_x: f64,
    min_y: f64,
    state: TraceState,
}

impl RayshadeSampling<'_> {
    /// Renders `window` (on the calling thread), reporting each finished
    /// scanline to `progress` as a tile.
    pub fn render(&self, window: Window, progress: &dyn Progress) -> (Image, Counters) {
        let (w, h) = (window.width() as usize, window.height() as usize);
        let mut run = Run {
            s: self,
            rng: rayshade_generator(),
            numbers: SAMPLE_NUMBERS[(self.n.clamp(1, 8) - 1) as usize],
            min_x: window.x0 as f64,
            min_y: (self.height - window.y1) as f64,
            state: self.tracer.new_state(),
        };
        let mut image = Image::new(w as u32, h as u32);
        // Rayshade's row y (from the window's bottom) is image row h−1−y.
        let mut put = |y: usize, line: &Scanline, run: &mut Run| {
            image.pixels[(h - 1 - y) * w..(h - y) * w].copy_from_slice(&line.pix);
            progress.tile_done(std::mem::take(&mut run.state.scratch.counters).total_rays());
        };
        progress.start(h);
        let mut counters = Counters::default();
        let mut take = |run: &mut Run| counters += run.state.scratch.counters;
        if self.contrast.is_none() {
            for y in 0..h {
                let mut line = Scanline::new(w);
                run.fully_sample_scanline(y, &mut line);
                take(&mut run);
                put(y, &line, &mut run);
            }
            return (image, counters);
        }
        let mut scan0 = Scanline::new(w);
        let mut scan1 = Scanline::new(w);
        let mut scan2 = Scanline::new(w);
        run.fully_sample_scanline(0, &mut scan0);
        run.single_sample_scanline(1, &mut scan1);
        run.fully_sample_pixel(0, 1, &mut scan1);
        run.fully_sample_pixel(w - 1, 1, &mut scan1);
        for y in 1..h {
            // The row above, whose values the contrast test of row y reads;
            // for the last row it lies above the window and is dropped.
            run.single_sample_scanline(y + 1, &mut scan2);
            run.fully_sample_pixel(0, y + 1, &mut scan2);
            run.fully_sample_pixel(w - 1, y + 1, &mut scan2);
            if self.n > 1 {
                run.refine_scanline(y, &mut scan0, &mut scan1, &mut scan2);
            }
            take(&mut run);
            put(y - 1, &scan0, &mut run);
            // Rotate: the rows move down one.
            std::mem::swap(&mut scan0, &mut scan1);
            std::mem::swap(&mut scan1, &mut scan2);
        }
        for x in 1..w.saturating_sub(1) {
            if scan0.samp[x] != Sampled::Fully {
                run.fully_sample_pixel(x, h - 1, &mut scan0);
            }
        }
        take(&mut run);
        put(h - 1, &scan0, &mut run);
        (image, counters)
    }
}

impl Run<'_> {
    fn total(&self) -> u32 {
        self.s.n * self.s.n
    }

    /// The filter's width of one sub-cell, Rayshade's `filterdelta`.
    fn delta(&self) -> f64 {
        self.s.filter_width / self.s.n as f64
    }

    /// The filter weight of sub-cell `(u, v)`, v counted up.
    fn weight(&self, u: u32, v: u32) -> f32 {
        let n = self.s.n;
        self.s.sampler.weight((n - 1 - v) * n + u)
    }

    /// One sample at Rayshade's screen point `(upos, vpos)` with sample
    /// number `number`: its time first, then whatever tracing draws.
    fn sample(&mut self, upos: f64, vpos: f64, number: u32) -> Color {
        let time = match self.s.shutter {
            Some((start, open)) => {
                let jitter = if self.s.jitter {
                    self.rng.next_f64()
                } else {
                    0.0
                };
                start + open / self.total() as f64 * (number as f64 + jitter)
            }
            None => 0.0,
        };
        let state = &mut self.state;
        state.sample = SampleStream::drawing_from(self.rng, number, self.s.n);
        state.sample.time = time;
        state.scratch.time = time as f32;
        // Rayshade's screen point (u, v), rows up, is glint's image point
        // (u + ½, H − ½ − v) (camera.rs).
        let (px, py) = (
            (upos + 0.5) as f32,
            (self.s.height as f64 - 0.5 - vpos) as f32,
        );
        let eye = self.s.eye;
        let ray = if eye.has_lens() {
            let lens = state.sample.in_stratum_signed();
            eye.ray_through_lens(px, py, lens)
        } else {
            eye.ray(px, py)
        };
        let color = self.s.tracer.trace_eye_ray(&ray, state);
        if let Some(rng) = state.sample.into_sequence() {
            self.rng = rng;
        }
        color
    }

    /// Rayshade's `SingleSampleScanline`: one sample a pixel, in a random
    /// sub-cell.
    fn single_sample_scanline(&mut self, y: usize, line: &mut Scanline) {
        let (n, delta) = (self.s.n, self.delta());
        let half = 0.5 * self.s.filter_width;
        let yp = y as f64 + self.min_y - half;
        for x in 0..line.pix.len() {
            let cell = ((self.rng.next_f64() * self.total() as f64) as u32).min(self.total() - 1);
            let (u, v) = (cell % n, cell / n);
            let mut vpos = yp + v as f64 * delta;
            let mut upos = x as f64 + self.min_x - half + u as f64 * delta;
            if self.s.jitter {
                vpos += self.rng.next_f64() * delta;
                upos += self.rng.next_f64() * delta;
            }
            line.samp[x] = Sampled::Once(cell);
            line.pix[x] = self.sample(upos, vpos, self.numbers[cell as usize] as u32);
        }
    }

    fn fully_sample_scanline(&mut self, y: usize, line: &mut Scanline) {
        for x in 0..line.pix.len() {
            line.samp[x] = Sampled::Not;
            self.fully_sample_pixel(x, y, line);
        }
    }

    /// Rayshade's `FullySamplePixel` of pixel `x` of `line` (row `y`):
    /// every sub-cell in index order, keeping the one already sampled.
    fn fully_sample_pixel(&mut self, x: usize, y: usize, line: &mut Scanline) {
        let (n, delta) = (self.s.n, self.delta());
        let prev = match line.samp[x] {
            Sampled::Fully => return,
            Sampled::Once(_) if n == 1 => {
                line.samp[x] = Sampled::Fully;
                return;
            }
            Sampled::Once(c) => {
                line.pix[x] *= self.weight(c % n, c / n);
                Some(c)
            }
            Sampled::Not => {
                line.pix[x] = Color::ZERO;
                None
            }
        };
        let half = 0.5 * self.s.filter_width;
        let mut sum = line.pix[x];
        for v in 0..n {
            let vpos = self.min_y + y as f64 - half + v as f64 * delta;
            for u in 0..n {
                let cell = v * n + u;
                if Some(cell) == prev {
                    continue;
                }
                let upos = x as f64 + self.min_x - half + u as f64 * delta;
                let (su, sv) = if self.s.jitter {
                    let su = upos + self.rng.next_f64() * delta;
                    (su, vpos + self.rng.next_f64() * delta)
                } else {
                    (upos, vpos)
                };
                let c = self.sample(su, sv, self.numbers[cell as usize] as u32);
                sum += c * self.weight(u, v);
            }
        }
        line.pix[x] = sum;
        line.samp[x] = Sampled::Fully;
    }

    /// Rayshade's `AdaptiveRefineScanline` of row `y` (`scan1`), between
    /// the rows below (`scan0`) and above (`scan2`): passes along the row
    /// until no pixel's contrast makes more samples.
    fn refine_scanline(
        &mut self,
        y: usize,
        scan0: &mut Scanline,
        scan1: &mut Scanline,
        scan2: &mut Scanline,
    ) {
        let w = scan1.pix.len();
        let contrast = self.s.contrast.unwrap_or(Color::ZERO);
        loop {
            let mut done = true;
            for x in 1..w.saturating_sub(1) {
                if !excessive_contrast(x, scan0, scan1, scan2, contrast) {
                    continue;
                }
                // Left, below, right, above, then the pixel itself.
                if scan1.samp[x - 1] != Sampled::Fully {
                    done = false;
                    self.fully_sample_pixel(x - 1, y, scan1);
                }
                if scan0.samp[x] != Sampled::Fully {
                    done = false;
                    self.fully_sample_pixel(x, y - 1, scan0);
                }
                if scan1.samp[x + 1] != Sampled::Fully {
                    done = false;
                    self.fully_sample_pixel(x + 1, y, scan1);
                }
                if scan2.samp[x] != Sampled::Fully {
                    done = false;
                    self.fully_sample_pixel(x, y + 1, scan2);
                }
                if scan1.samp[x] != Sampled::Fully {
                    done = false;
                    self.fully_sample_pixel(x, y, scan1);
                }
            }
            if done {
                return;
            }
        }
    }
}

/// Rayshade's `ExcessiveContrast` at pixel `x` of the middle row: over it
/// and its four neighbours, (max − min)/(max + min) above the channel's
/// threshold, in some channel.
fn excessive_contrast(
    x: usize,
    below: &Scanline,
    row: &Scanline,
    above: &Scanline,
    contrast: Color,
) -> bool {
    let five = [
        below.pix[x],
        row.pix[x - 1],
        row.pix[x],
        row.pix[x + 1],
        above.pix[x],
    ];
    (0..3).any(|k| {
        let max = five.iter().map(|c| c[k]).fold(f32::MIN, f32::max);
        let min = five.iter().map(|c| c[k]).fold(f32::MAX, f32::min);
        let (sum, diff) = (max + min, max - min);
        sum > EPS && diff / sum > contrast[k]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_are_rayshades_permutations() {
        for (i, table) in SAMPLE_NUMBERS.iter().enumerate() {
            let n = i + 1;
            let mut sorted: Vec<u8> = table.to_vec();
            sorted.sort_unstable();
            // 0 … n²−1, or 1 … n² for n ≥ 6 (6.1's quirk).
            let first = if n >= 6 { 1 } else { 0 };
            let want: Vec<u8> = (first..first + (n * n) as u8).collect();
            assert_eq!(sorted, want, "n = {n}");
        }
        assert_eq!(SAMPLE_NUMBERS[2], &[0, 2, 7, 6, 5, 1, 3, 8, 4]);
    }

    #[test]
    fn the_generator_starts_past_the_noise_set_up() {
        // drand48 seeded with 1: X₀ = 0x1330E; after 4095 steps the state
        // is what 4095 applications of X ← aX + c (mod 2⁴⁸) give.
        let mut x: u64 = 0x1330E;
        for _ in 0..4095 {
            x = (x.wrapping_mul(0x5DEE_CE66D).wrapping_add(0xB)) & ((1 << 48) - 1);
        }
        let mut g = rayshade_generator();
        let next = (x.wrapping_mul(0x5DEE_CE66D).wrapping_add(0xB)) & ((1 << 48) - 1);
        assert_eq!(g.next_state(), next);
    }

    #[test]
    fn only_square_sample_counts_up_to_64_have_a_side() {
        assert_eq!(side_of(1), Some(1));
        assert_eq!(side_of(9), Some(3));
        assert_eq!(side_of(64), Some(8));
        assert_eq!(side_of(8), None);
        assert_eq!(side_of(81), None);
        assert_eq!(side_of(0), None);
    }
}
