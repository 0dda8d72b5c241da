//! Where a pixel's samples go and how they are weighed (Rayshade 6.1,
//! 6.2). A pixel of `n` samples is a `cols × rows` grid of sub-cells over
//! the filter's square (the pixel itself for a box of width 1); each
//! sample lies in its own sub-cell, jittered, and takes a stratum of the
//! secondary effects through a per-pixel shuffle so that lens, light and
//! shutter positions do not line up with screen positions. The box filter
//! weighs samples equally, the Gaussian by exp(−r²/2) at each sub-cell's
//! centre.
//!
//! Rayshade's conventions apply to its scenes: a lone sample is jittered
//! over the pixel too, and without jitter a sample sits at its sub-cell's
//! lower-left corner (6.1's quirk). NFF scenes keep a lone sample at the
//! pixel centre, as the SPD images are made.

use super::sample_stream::SampleStream;
use super::sampling::{permute, random_pair, strata};
use super::RenderSettings;
use crate::scene::Filter;

/// A pixel filter: its kind and width in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelFilter {
    pub kind: Filter,
    pub width: f32,
}

impl PixelFilter {
    pub const BOX: PixelFilter = PixelFilter {
        kind: Filter::Box,
        width: 1.0,
    };

    /// The form front ends take, `KIND[:WIDTH]` (`box`, `gauss:1.5`): the
    /// width in pixels, above 0 and at most 16.
    pub fn parse(text: &str) -> Result<PixelFilter, String> {
        let (name, width) = match text.split_once(':') {
            Some((k, w)) => (k, Some(w)),
            None => (text, None),
        };
        let kind =
            Filter::named(name).ok_or_else(|| format!("unknown filter '{name}': box or gauss"))?;
        let width = match width {
            None => None,
            Some(w) => match w.parse::<f64>() {
                Ok(v) if v > 0.0 && v <= 16.0 => Some(v),
                _ => {
                    return Err(format!(
                        "the filter width '{w}' is not a number of pixels above 0 and at most 16"
                    ))
                }
            },
        };
        Ok(PixelFilter::rayshade(kind, width))
    }

    /// Rayshade's `filter KIND [width]` (6.2): box 1 and gauss 1.8 by default.
    pub fn rayshade(kind: Filter, width: Option<f64>) -> PixelFilter {
        let default = match kind {
            Filter::Box => 1.0,
            Filter::Gauss => 1.8,
        };
        PixelFilter {
            kind,
            width: width.map_or(default, |w| w as f32),
        }
    }
}

#[derive(Clone, Debug)]
pub struct PixelSampler {
    seed: u64,
    cols: u32,
    rows: u32,
    jitter: bool,
    rayshade: bool,
    width: f32,
    /// The filter's weight of each sub-cell, summing to 1.
    weights: Vec<f32>,
    /// The frame's start and shutter length; `None` without motion blur.
    shutter: Option<(f64, f64)>,
}

impl PixelSampler {
    /// The sampler of a render; `rayshade` for Rayshade's conventions,
    /// `shutter` as (frame start, open time) when the shutter is open.
    pub fn new(
        settings: &RenderSettings,
        rayshade: bool,
        shutter: Option<(f64, f64)>,
    ) -> PixelSampler {
        let (cols, rows) = strata(settings.samples.max(1));
        let width = settings.filter.width.max(1e-3);
        let mut weights: Vec<f32> = (0..cols * rows)
            .map(|c| match settings.filter.kind {
                Filter::Box => 1.0,
                Filter::Gauss => {
                    let x = ((c % cols) as f32 + 0.5) / cols as f32 - 0.5;
                    let y = ((c / cols) as f32 + 0.5) / rows as f32 - 0.5;
                    (-(x * x + y * y) * width * width / 2.0).exp()
                }
            })
            .collect();
        let sum: f32 = weights.iter().sum();
        weights.iter_mut().for_each(|w| *w /= sum);
        PixelSampler {
            seed: settings.seed,
            cols,
            rows,
            jitter: settings.jitter,
            rayshade,
            width,
            weights,
            shutter: shutter.filter(|s| s.1 > 0.0),
        }
    }

    /// Samples of a fully sampled pixel.
    pub fn cells(&self) -> u32 {
        self.cols * self.rows
    }

    pub fn weight(&self, cell: u32) -> f32 {
        self.weights[cell as usize]
    }

    /// The sub-cell of a pixel's first (and, adaptively, maybe only)
    /// sample: one chosen at random, as Rayshade does.
    pub fn first_cell(&self, x: u32, y: u32) -> u32 {
        let r = random_pair(self.seed ^ 0x7f4a_7c15, x, y, 0).0;
        ((r * self.cells() as f32) as u32).min(self.cells() - 1)
    }

    /// The image point of sample `cell` of pixel `(x, y)` (image rows run
    /// down, `cell` counts across then down).
    pub fn position(&self, x: u32, y: u32, cell: u32) -> (f32, f32) {
        let n = self.cells();
        if n == 1 && !self.rayshade {
            return (x as f32 + 0.5, y as f32 + 0.5);
        }
        let (u, v) = (cell % self.cols, cell / self.cols);
        let (jx, jy) = if self.jitter {
            random_pair(self.seed, x, y, cell)
        } else {
            // The sub-cell's lower-left corner: left, and the bottom of a
            // downward row.
            (0.0, 1.0)
        };
        let at = |pixel: u32, k: u32, count: u32, j: f32| {
            pixel as f32 + 0.5 + ((k as f32 + j) / count as f32 - 0.5) * self.width
        };
        (at(x, u, self.cols, jx), at(y, v, self.rows, jy))
    }

    /// The stream of secondary random numbers of sample `cell` of pixel
    /// `(x, y)`, with its stratum and, with an open shutter, its time.
    pub fn stream(&self, x: u32, y: u32, cell: u32) -> SampleStream {
        let key = self.seed ^ ((x as u64) << 32 | y as u64);
        let stratum = permute(cell, self.cells(), key);
        let mut s = SampleStream::new(self.seed, (x, y), cell, stratum, (self.cols, self.rows));
        if let Some((start, open)) = self.shutter {
            s.time = start + open * s.shutter_fraction(self.jitter);
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn settings(samples: u32, filter: PixelFilter, jitter: bool) -> RenderSettings {
        RenderSettings {
            samples,
            filter,
            jitter,
            ..RenderSettings::for_scene(&Scene::default())
        }
    }

    #[test]
    fn samples_fill_the_filter_square_one_per_sub_cell() {
        let wide = PixelFilter {
            kind: Filter::Box,
            width: 2.0,
        };
        let p = PixelSampler::new(&settings(4, wide, true), true, None);
        for c in 0..4 {
            let (x, y) = p.position(10, 20, c);
            // The square [9.5, 11.5) × [19.5, 21.5) around the centre (10.5, 20.5) …
            let (u, v) = (x - 9.5, y - 19.5);
            // … in sub-cells of one pixel each, across then down.
            assert_eq!((u as u32, v as u32), (c % 2, c / 2), "{x} {y}");
        }
    }

    #[test]
    fn unjittered_samples_sit_at_lower_left_corners_and_nff_singles_at_the_centre() {
        let p = PixelSampler::new(&settings(4, PixelFilter::BOX, false), true, None);
        assert_eq!(p.position(3, 4, 0), (3.0, 4.5));
        assert_eq!(p.position(3, 4, 3), (3.5, 5.0));
        let nff = PixelSampler::new(&settings(1, PixelFilter::BOX, true), false, None);
        assert_eq!(nff.position(3, 4, 0), (3.5, 4.5));
        let rs = PixelSampler::new(&settings(1, PixelFilter::BOX, true), true, None);
        let (x, y) = rs.position(3, 4, 0);
        assert!((3.0..4.0).contains(&x) && (4.0..5.0).contains(&y) && (x, y) != (3.5, 4.5));
    }

    #[test]
    fn filters_parse_from_their_names_and_widths() {
        assert_eq!(PixelFilter::parse("box"), Ok(PixelFilter::BOX));
        assert_eq!(PixelFilter::parse("gauss").unwrap().width, 1.8);
        assert_eq!(
            PixelFilter::parse("gauss:1.5"),
            Ok(PixelFilter {
                kind: Filter::Gauss,
                width: 1.5
            })
        );
        for bad in ["tent", "box:0", "gauss:17", "gauss:x", ""] {
            assert!(PixelFilter::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn gauss_weights_favour_the_centre_and_sum_to_one() {
        let g = PixelFilter::rayshade(Filter::Gauss, None);
        assert_eq!(g.width, 1.8);
        let p = PixelSampler::new(&settings(9, g, true), true, None);
        let sum: f32 = (0..9).map(|c| p.weight(c)).sum();
        assert!((sum - 1.0).abs() < 1e-6);
        assert!(p.weight(4) > p.weight(1) && p.weight(1) > p.weight(0));
        // A corner sub-cell's centre is 1.8/3 = 0.6 px off in x and in y:
        // weight exp(−(0.6² + 0.6²)/2) = exp(−0.36) against the centre's 1.
        let ratio = p.weight(4) / p.weight(0);
        assert!((ratio - 0.36f32.exp()).abs() < 1e-4, "{ratio}");
        let b = PixelSampler::new(&settings(9, PixelFilter::BOX, true), true, None);
        assert!((0..9).all(|c| (b.weight(c) - 1.0 / 9.0).abs() < 1e-7));
    }

    #[test]
    fn first_samples_fall_in_every_sub_cell_alike() {
        // 900 pixels over 9 sub-cells: about 100 each.
        let p = PixelSampler::new(&settings(9, PixelFilter::BOX, true), true, None);
        let mut counts = [0u32; 9];
        for y in 0..30 {
            for x in 0..30 {
                counts[p.first_cell(x, y) as usize] += 1;
            }
        }
        assert!(
            counts.iter().all(|&n| (65..=135).contains(&n)),
            "{counts:?}"
        );
    }

    #[test]
    fn strata_are_shuffled_per_pixel_and_times_fill_the_shutter() {
        let p = PixelSampler::new(&settings(9, PixelFilter::BOX, true), true, Some((2.0, 0.5)));
        let strata = |x| (0..9).map(|c| p.stream(x, 0, c)).collect::<Vec<_>>();
        assert_ne!(strata(0), strata(1));
        let mut times: Vec<f64> = strata(5).iter().map(|s| s.time).collect();
        times.sort_by(f64::total_cmp);
        for (k, t) in times.iter().enumerate() {
            // One time in each ninth of [2, 2.5).
            assert!(*t >= 2.0 + 0.5 * k as f64 / 9.0 && *t < 2.0 + 0.5 * (k + 1) as f64 / 9.0);
        }
    }
}
