//! A rectangle of an image's pixels, and the one a Rayshade file asks for
//! with `window` and `crop` (spec 5.5): a part of the same picture, the
//! camera's frustum that of the whole screen, so that parts rendered
//! apart paste together.

use crate::scene::SceneOptions;

/// A rectangle of pixels `[x0, x1) × [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}

impl Window {
    pub fn full(width: u32, height: u32) -> Window {
        Window {
            x0: 0,
            y0: 0,
            x1: width,
            y1: height,
        }
    }

    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    /// An error unless the window is a non-empty part of a `width` ×
    /// `height` image.
    pub fn check_inside(&self, width: u32, height: u32) -> crate::Result<()> {
        if self.x1 > width || self.y1 > height || self.x0 >= self.x1 || self.y0 >= self.y1 {
            return Err(crate::Error::Invalid(format!(
                "window {}..{} x {}..{} is not inside the {width} x {height} image",
                self.x0, self.x1, self.y0, self.y1
            )));
        }
        Ok(())
    }

    /// The region of a `width × height` image that a scene's `window`
    /// (pixel numbers, rows from the bottom; default the whole screen) and
    /// `crop` (fractions of the window, already sorted and clamped as
    /// read) select, as Rayshade computes it (truncating, bounds
    /// inclusive); `None` when the scene sets neither. An error when it
    /// does not lie in the image.
    pub fn of_scene(
        options: &SceneOptions,
        width: u32,
        height: u32,
    ) -> crate::Result<Option<Window>> {
        if options.window.is_none() && options.crop.is_none() {
            return Ok(None);
        }
        let last = |n: u32| n.saturating_sub(1) as f64;
        let [wx0, wx1, wy0, wy1] = options
            .window
            .map_or([0.0, last(width), 0.0, last(height)], |w| w.map(f64::from));
        let [cl, cr, cb, ct] = options.crop.unwrap_or([0.0, 1.0, 0.0, 1.0]);
        let at = |low: f64, high: f64, c: f64| (low + c * (high - low)).floor();
        let (min_x, max_x) = (at(wx0, wx1, cl), at(wx0, wx1, cr));
        let (min_y, max_y) = (at(wy0, wy1, cb), at(wy0, wy1, ct));
        if max_x >= width as f64 || max_y >= height as f64 || min_x < 0.0 || min_y < 0.0 {
            return Err(crate::Error::Invalid(format!(
                "the scene's window and crop select pixels {min_x}..{max_x} x {min_y}..{max_y} \
                 (rows from the bottom), not inside the {width} x {height} image"
            )));
        }
        // Rows from the bottom, inclusive, into glint's rows from the top.
        Ok(Some(Window {
            x0: min_x as u32,
            x1: max_x as u32 + 1,
            y0: height - 1 - max_y as u32,
            y1: height - min_y as u32,
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn region(window: Option<[u32; 4]>, crop: Option<[f64; 4]>) -> Option<Window> {
        let options = SceneOptions {
            window,
            crop,
            ..SceneOptions::default()
        };
        Window::of_scene(&options, 64, 48).unwrap()
    }

    #[test]
    fn a_crop_selects_fractions_of_the_screen_from_the_bottom() {
        assert_eq!(region(None, None), None);
        // x: ⌊0.25·63⌋ = 15 to ⌊0.75·63⌋ = 47; y: ⌊0.2·47⌋ = 9 to
        // ⌊0.8·47⌋ = 37 from the bottom, rows 48−1−37 = 10 to 48−9 = 39
        // from the top: 33 × 29 pixels, as Rayshade writes them.
        let w = region(None, Some([0.25, 0.75, 0.2, 0.8])).unwrap();
        assert_eq!(
            w,
            Window {
                x0: 15,
                x1: 48,
                y0: 10,
                y1: 39
            }
        );
        assert_eq!((w.width(), w.height()), (33, 29));
    }

    #[test]
    fn a_window_is_pixel_numbers_and_a_crop_divides_it() {
        // The bottom-left 10 × 5 pixels.
        let w = region(Some([0, 9, 0, 4]), None).unwrap();
        assert_eq!((w.x0, w.x1, w.y0, w.y1), (0, 10, 43, 48));
        // Its right half: x from ⌊0 + 0.5·9⌋ = 4 to 9.
        let w = region(Some([0, 9, 0, 4]), Some([0.5, 1.0, 0.0, 1.0])).unwrap();
        assert_eq!((w.x0, w.x1), (4, 10));
    }

    #[test]
    fn a_window_outside_the_image_is_an_error() {
        let options = SceneOptions {
            window: Some([0, 64, 0, 10]),
            ..SceneOptions::default()
        };
        let e = Window::of_scene(&options, 64, 48).unwrap_err().to_string();
        assert!(e.contains("not inside the 64 x 48 image"), "{e}");
    }
}
