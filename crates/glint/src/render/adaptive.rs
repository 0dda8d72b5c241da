//! Adaptive supersampling (Rayshade 6.1, 6.3): every pixel first gets one
//! sample; a pixel gets all of them when it is on the image's edge, or
//! when it or one of its four neighbours differs from its own four
//! neighbours by more than the contrast, in some channel:
//! (max − min)/(max + min) over the five first samples.
//!
//! Unlike Rayshade, which refines scanline by scanline and tests again
//! with refined values until nothing changes, the decision here reads the
//! first samples only, so a pixel's colour depends on nothing but the
//! first samples around it: the same whatever the tiles, threads or
//! window (the edges that are always sampled fully are the image's, not
//! the window's). The first samples of a window are traced over the
//! window and a ring of two pixels around it, which the contrast test of
//! its border pixels reads.

use super::Window;
use crate::math::Color;
use crate::scene::EPS;

/// The first sample of every pixel of `window`, and where the contrast
/// test fires, worked out once per pixel (each pixel's decision reads the
/// tests of five pixels).
pub struct FirstSamples {
    window: Window,
    colors: Vec<Color>,
    /// Per pixel of `window`: an interior pixel of the image whose test
    /// fires. False at the window's own edge, whose neighbours it does not
    /// hold (a render reads the tests of its window and one pixel around,
    /// inside the ring).
    fires: Vec<bool>,
}

/// The pixels whose first samples a render of `window` reads: the window
/// and two pixels around it, inside the `width × height` image.
pub fn ring(window: Window, width: u32, height: u32) -> Window {
    Window {
        x0: window.x0.saturating_sub(2),
        y0: window.y0.saturating_sub(2),
        x1: (window.x1 + 2).min(width),
        y1: (window.y1 + 2).min(height),
    }
}

impl FirstSamples {
    /// The first samples `colors` of `window` (row by row) of a
    /// `width × height` image, tested against `contrast`.
    pub fn new(
        window: Window,
        colors: Vec<Color>,
        contrast: Color,
        width: u32,
        height: u32,
    ) -> FirstSamples {
        let mut first = FirstSamples {
            window,
            colors,
            fires: Vec::new(),
        };
        let w = window;
        let holds_neighbours =
            |x: u32, y: u32| x > w.x0 && y > w.y0 && x + 1 < w.x1 && y + 1 < w.y1;
        let fires = (w.y0..w.y1)
            .flat_map(|y| (w.x0..w.x1).map(move |x| (x, y)))
            .map(|(x, y)| {
                interior(x, y, width, height)
                    && holds_neighbours(x, y)
                    && first.contrast_exceeds(x, y, contrast)
            })
            .collect();
        first.fires = fires;
        first
    }

    fn index(&self, x: u32, y: u32) -> usize {
        let w = &self.window;
        ((y - w.y0) * w.width() + (x - w.x0)) as usize
    }

    pub fn get(&self, x: u32, y: u32) -> Color {
        self.colors[self.index(x, y)]
    }

    /// Whether pixel `(x, y)` of the image gets all its samples; it and
    /// its four neighbours must lie in the window.
    pub fn needs_all(&self, x: u32, y: u32, width: u32, height: u32) -> bool {
        if !interior(x, y, width, height) {
            return true;
        }
        let fires = |x: u32, y: u32| self.fires[self.index(x, y)];
        fires(x, y) || fires(x - 1, y) || fires(x + 1, y) || fires(x, y - 1) || fires(x, y + 1)
    }

    /// Rayshade's test at an interior pixel: its first sample and its four
    /// neighbours'.
    fn contrast_exceeds(&self, x: u32, y: u32, contrast: Color) -> bool {
        let five = [
            self.get(x, y),
            self.get(x - 1, y),
            self.get(x + 1, y),
            self.get(x, y - 1),
            self.get(x, y + 1),
        ];
        let max = five.iter().fold(Color::splat(f32::MIN), |a, c| a.max(*c));
        let min = five.iter().fold(Color::splat(f32::MAX), |a, c| a.min(*c));
        let (sum, diff) = (max + min, max - min);
        (0..3).any(|k| sum[k] > EPS && diff[k] / sum[k] > contrast[k])
    }
}

/// Not on the edge of the `width × height` image.
fn interior(x: u32, y: u32, width: u32, height: u32) -> bool {
    x > 0 && y > 0 && x + 1 < width && y + 1 < height
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat_with(spot: Option<(u32, u32, f32)>, contrast: Color) -> FirstSamples {
        let window = Window::full(8, 8);
        let mut colors = vec![Color::splat(0.5); 64];
        if let Some((x, y, v)) = spot {
            colors[(y * 8 + x) as usize] = Color::splat(v);
        }
        FirstSamples::new(window, colors, contrast, 8, 8)
    }

    #[test]
    fn edges_always_and_flat_interiors_never_get_all_samples() {
        let c = Color::new(0.2, 0.15, 0.3);
        let f = flat_with(None, c);
        assert!(f.needs_all(0, 4, 8, 8) && f.needs_all(7, 7, 8, 8) && f.needs_all(3, 0, 8, 8));
        assert!(!f.needs_all(3, 3, 8, 8));
    }

    #[test]
    fn a_contrasting_pixel_refines_itself_and_its_neighbours_only() {
        // 0.5 against 0.7: (0.7 − 0.5)/1.2 = 0.167, above green's 0.15 only.
        let c = Color::new(0.2, 0.15, 0.3);
        let f = flat_with(Some((4, 4, 0.7)), c);
        for (x, y) in [(4, 4), (3, 4), (5, 4), (4, 3), (4, 5)] {
            assert!(f.needs_all(x, y, 8, 8), "{x} {y}");
        }
        // Diagonal and two away: their own tests and their neighbours'
        // tests do not involve the spot... except through a neighbour:
        // (3, 3)'s neighbour (4, 3) has the spot as its neighbour.
        assert!(f.needs_all(3, 3, 8, 8));
        assert!(!f.needs_all(2, 2, 8, 8));
        assert!(!f.needs_all(6, 6, 8, 8));
        // Above every threshold: nothing refines.
        let f = flat_with(Some((4, 4, 0.7)), Color::splat(0.2));
        assert!(!f.needs_all(4, 4, 8, 8));
    }

    #[test]
    fn the_contrast_test_reads_the_pixel_and_its_four_neighbours_only() {
        let c = Color::new(0.2, 0.15, 0.3);
        for (dx, dy) in [(0, 0), (-1, 0), (1, 0), (0, -1), (0, 1)] {
            let f = flat_with(Some(((4 + dx) as u32, (4 + dy) as u32, 0.7)), c);
            assert!(f.contrast_exceeds(4, 4, c), "spot at {dx}, {dy}");
        }
        for (dx, dy) in [(-1, -1), (1, 1), (2, 0), (0, -2)] {
            let f = flat_with(Some(((4 + dx) as u32, (4 + dy) as u32, 0.7)), c);
            assert!(!f.contrast_exceeds(4, 4, c), "spot at {dx}, {dy}");
        }
    }

    #[test]
    fn the_ring_is_two_pixels_inside_the_image() {
        let w = Window {
            x0: 1,
            y0: 5,
            x1: 4,
            y1: 9,
        };
        assert_eq!(
            ring(w, 5, 10),
            Window {
                x0: 0,
                y0: 3,
                x1: 5,
                y1: 10
            }
        );
    }
}
