//! How close two pictures of one scene are: the peak signal-to-noise ratio
//! after an optional N×N box downsample, the largest channel difference,
//! the share of pixels alike (every channel within one level), and how
//! often the two agree on which pixels show the background. One
//! implementation for `glint compare` and for the test that holds glint's
//! renders of Rayshade's examples against Rayshade's own pictures
//! (tests/rayshade_references.rs), so that the figures docs/rayshade.md
//! quotes and the ones the test asserts are the same computation.
//!
//! Everything is measured on 8-bit levels, as image files hold them: a
//! rendered image is quantised as glint writes it (`Image::to_rgb8`,
//! round(255·v)), and an 8-bit file read back gives its own levels again.
//! PSNR is 10·log10(255² / MSE), the mean taken over every channel of
//! every (downsampled) pixel, and infinite when the two are equal.
//!
//! Why the downsample: two correct renders jitter their samples
//! differently (Rayshade's are adaptive and come from its own random
//! numbers), so edges and noisy textures differ pixel by pixel even between
//! two runs of Rayshade itself with different seeds; averaging N×N blocks
//! keeps shapes and shading and drops most of that noise.
//!
//! Why the background test and "alike" allow one level: Rayshade writes
//! floor(255·v) (spec 10.5) where glint rounds, so the same colour comes
//! out one level apart in the two files.

use crate::math::Color;
use crate::render::Image;
use crate::{Error, Result};

/// What to measure beyond PSNR and the largest difference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompareOptions {
    /// Side of the square blocks averaged before PSNR (1: none).
    pub downsample: u32,
    /// The scene's background colour, to compare the two images'
    /// background masks (at full resolution).
    pub background: Option<Color>,
}

impl Default for CompareOptions {
    fn default() -> CompareOptions {
        CompareOptions {
            downsample: 1,
            background: None,
        }
    }
}

/// The result of `compare`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Comparison {
    pub width: u32,
    pub height: u32,
    pub downsample: u32,
    /// Mean squared difference of the downsampled 8-bit values.
    pub mse: f64,
    /// 10·log10(255² / MSE) in dB; `f64::INFINITY` when MSE is 0.
    pub psnr_db: f64,
    /// The largest difference of one channel of one pixel, in 8-bit
    /// levels, at full resolution.
    pub max_difference: u8,
    /// Percentage of pixels alike at full resolution: every channel within
    /// one level.
    pub alike: f64,
    /// Percentage of pixels that both images call background, or both
    /// not, when a background was given.
    pub mask_agreement: Option<f64>,
    /// Percentage of each image's pixels that are background: where
    /// neither shows any (a scene closed by a floor or walls), agreement
    /// is 100 % and says nothing.
    pub background_share: Option<(f64, f64)>,
}

/// Compares two images of the same size.
pub fn compare(a: &Image, b: &Image, options: &CompareOptions) -> Result<Comparison> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(Error::Invalid(format!(
            "the images differ in size: {}×{} and {}×{}",
            a.width, a.height, b.width, b.height
        )));
    }
    if a.pixels.is_empty() {
        return Err(Error::Invalid("the images have no pixels".into()));
    }
    if options.downsample == 0 {
        return Err(Error::Invalid(
            "the downsample factor must be at least 1".into(),
        ));
    }
    let (la, lb) = (a.to_rgb8(), b.to_rgb8());
    let max_difference = la
        .iter()
        .zip(&lb)
        .map(|(&x, &y)| x.abs_diff(y))
        .max()
        .unwrap_or(0);
    let n = options.downsample;
    let da = box_downsample(&la, a.width, a.height, n);
    let db = box_downsample(&lb, a.width, a.height, n);
    let mse = da
        .iter()
        .zip(&db)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        / da.len() as f64;
    let masks = options.background.map(|c| {
        let levels = background_levels(c);
        (mask(&la, levels), mask(&lb, levels))
    });
    let percent = |count: usize| 100.0 * count as f64 / a.pixels.len() as f64;
    let alike = percent(
        la.chunks_exact(3)
            .zip(lb.chunks_exact(3))
            .filter(|(p, q)| p.iter().zip(*q).all(|(x, y)| x.abs_diff(*y) <= 1))
            .count(),
    );
    let mask_agreement = masks
        .as_ref()
        .map(|(ma, mb)| percent(ma.iter().zip(mb).filter(|(p, q)| p == q).count()));
    let background_share = masks.as_ref().map(|(ma, mb)| {
        let count = |m: &[bool]| percent(m.iter().filter(|&&p| p).count());
        (count(ma), count(mb))
    });
    Ok(Comparison {
        width: a.width,
        height: a.height,
        downsample: n,
        mse,
        psnr_db: psnr(mse),
        max_difference,
        alike,
        mask_agreement,
        background_share,
    })
}

/// 10·log10(255² / MSE) for 8-bit values; infinite for MSE 0.
pub fn psnr(mse: f64) -> f64 {
    if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    }
}

/// Interleaved RGB levels averaged over `n`×`n` blocks. Blocks at the
/// right and bottom edges of a size that `n` does not divide are averaged
/// over the pixels they hold, so that every pixel counts.
pub fn box_downsample(rgb: &[u8], width: u32, height: u32, n: u32) -> Vec<f64> {
    let (w, h, n) = (width as usize, height as usize, n.max(1) as usize);
    let (bw, bh) = (w.div_ceil(n), h.div_ceil(n));
    let mut sums = vec![0.0f64; bw * bh * 3];
    let mut counts = vec![0u32; bw * bh];
    for y in 0..h {
        for x in 0..w {
            let block = (y / n) * bw + x / n;
            counts[block] += 1;
            for c in 0..3 {
                sums[block * 3 + c] += f64::from(rgb[(y * w + x) * 3 + c]);
            }
        }
    }
    for (i, v) in sums.iter_mut().enumerate() {
        *v /= f64::from(counts[i / 3]);
    }
    sums
}

/// The 8-bit levels a background colour is written as by Rayshade,
/// floor(255·c) per channel (glint's round(255·c) is within one of it).
pub fn background_levels(c: Color) -> [i32; 3] {
    c.to_array()
        .map(|v| (f64::from(v).clamp(0.0, 1.0) * 255.0).floor() as i32)
}

/// Whether an 8-bit pixel is the background: every channel within one
/// level of `levels`.
pub fn is_background(pixel: &[u8], levels: [i32; 3]) -> bool {
    pixel
        .iter()
        .zip(levels)
        .all(|(&v, l)| (i32::from(v) - l).abs() <= 1)
}

/// Which pixels of an interleaved RGB raster are the background.
fn mask(rgb: &[u8], levels: [i32; 3]) -> Vec<bool> {
    rgb.chunks_exact(3)
        .map(|p| is_background(p, levels))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(width: u32, height: u32, level: u8) -> Image {
        let mut image = Image::new(width, height);
        image.pixels.fill(Color::splat(f32::from(level) / 255.0));
        image
    }

    #[test]
    fn identical_images_are_infinitely_close() {
        let a = flat(4, 4, 100);
        let c = compare(&a, &a, &CompareOptions::default()).unwrap();
        assert_eq!(
            (c.mse, c.psnr_db, c.max_difference),
            (0.0, f64::INFINITY, 0)
        );
        assert_eq!((c.mask_agreement, c.background_share), (None, None));
    }

    #[test]
    fn one_changed_channel_by_hand() {
        // 4×4 pixels, one red channel 10 levels up: MSE = 100 / 48.
        let a = flat(4, 4, 100);
        let mut b = a.clone();
        b.pixels[5].x = 110.0 / 255.0;
        let c = compare(&a, &b, &CompareOptions::default()).unwrap();
        assert_eq!(c.max_difference, 10);
        // 15 of the 16 pixels are alike; one level off still is.
        assert_eq!(c.alike, 100.0 * 15.0 / 16.0);
        b.pixels[6].y = 101.0 / 255.0;
        let c = compare(&a, &b, &CompareOptions::default()).unwrap();
        assert_eq!(c.alike, 100.0 * 15.0 / 16.0);
        b.pixels[6].y = 100.0 / 255.0;
        let c = compare(&a, &b, &CompareOptions::default()).unwrap();
        assert!((c.mse - 100.0 / 48.0).abs() < 1e-12);
        let expected = 10.0 * (65025.0f64 * 48.0 / 100.0).log10();
        assert!((c.psnr_db - expected).abs() < 1e-9, "{}", c.psnr_db);
        // Downsampled 2×2: one block's red is 10/4 up; MSE = 6.25 / 12.
        let c = compare(
            &a,
            &b,
            &CompareOptions {
                downsample: 2,
                ..CompareOptions::default()
            },
        )
        .unwrap();
        assert!((c.mse - 6.25 / 12.0).abs() < 1e-12);
        assert_eq!(c.max_difference, 10);
    }

    #[test]
    fn edge_blocks_average_the_pixels_they_hold() {
        // 3×1 in blocks of 2: (0 + 2) / 2 and 4 alone.
        let rgb = [0, 0, 0, 2, 2, 2, 4, 4, 4];
        assert_eq!(
            box_downsample(&rgb, 3, 1, 2),
            vec![1.0, 1.0, 1.0, 4.0, 4.0, 4.0]
        );
    }

    #[test]
    fn background_is_within_one_level_of_floor() {
        // .1 .3 .8: 25.5, 76.5, 204 → 25, 76, 204.
        let levels = background_levels(Color::new(0.1, 0.3, 0.8));
        assert_eq!(levels, [25, 76, 204]);
        assert!(is_background(&[26, 77, 203], levels));
        assert!(!is_background(&[27, 76, 204], levels));
        let mut a = flat(2, 2, 0);
        a.pixels.fill(Color::new(0.1, 0.3, 0.8));
        let mut b = a.clone();
        b.pixels[3] = Color::ONE;
        let options = CompareOptions {
            background: Some(Color::new(0.1, 0.3, 0.8)),
            ..CompareOptions::default()
        };
        let c = compare(&a, &b, &options).unwrap();
        assert_eq!(c.mask_agreement, Some(75.0));
        assert_eq!(c.background_share, Some((100.0, 75.0)));
    }

    #[test]
    fn sizes_must_match() {
        let e = compare(&flat(2, 3, 0), &flat(3, 2, 0), &CompareOptions::default())
            .unwrap_err()
            .to_string();
        assert_eq!(e, "the images differ in size: 2×3 and 3×2");
    }
}
