//! Wireframe rendering: no rays at all. The scene tree's edges and
//! outlines (`outlines.rs`) are projected through the same camera model
//! as the eye rays (`EyeRays::project`, NFF's and Rayshade's projections
//! alike) and drawn as one-pixel lines, without antialiasing, in each
//! primitive's diffuse colour (white where it has none or it is black), on
//! the scene's background.
//!
//! Segments are clipped in 3D against a near plane just in front of the
//! eye, so nothing behind it wraps around through the projection, then in
//! 2D to the image. Lines are rasterised in whole-image coordinates (a DDA
//! with one sample per step along the major axis, at pixel centres'
//! spacing) and only then cut to the window, so a crop draws exactly the
//! pixels of the full image. Later segments are drawn over earlier ones,
//! in the tree's order.

mod outlines;

use super::{EyeRays, Image, RenderOutput, RenderSettings, Window};
use crate::math::{Color, Vec3};
use crate::scene::Scene;
use crate::stats::Counters;

/// The near plane, in units of the eye's distance to the image plane:
/// close enough to keep what is in view, far enough from 0 to keep
/// projected coordinates finite.
const NEAR: f32 = 1e-4;

/// Draws the window of the scene's wireframe.
pub fn draw(scene: &Scene, settings: &RenderSettings, window: Window) -> RenderOutput {
    let eye = EyeRays::new(&scene.camera, settings.width, settings.height);
    let mut canvas = Canvas {
        eye,
        width: settings.width,
        height: settings.height,
        window,
        image: Image::new(window.width(), window.height()),
        drawn: vec![false; window.width() as usize * window.height() as usize],
        counters: Counters::default(),
    };
    canvas.image.pixels.fill(scene.background);
    outlines::each_segment(scene, &mut |a, b, color| canvas.segment(a, b, color));
    canvas.counters.line_pixels = canvas.drawn.iter().filter(|&&d| d).count() as u64;
    RenderOutput {
        image: canvas.image,
        counters: canvas.counters,
        tiles: 0,
        tiles_resumed: 0,
    }
}

struct Canvas {
    eye: EyeRays,
    width: u32,
    height: u32,
    window: Window,
    image: Image,
    drawn: Vec<bool>,
    counters: Counters,
}

impl Canvas {
    /// Draws the world-space segment `a`–`b`.
    fn segment(&mut self, a: Vec3, b: Vec3, color: Color) {
        let Some((a, b)) = clip_near(&self.eye, a, b) else {
            return;
        };
        let (p, q) = (self.eye.project(a), self.eye.project(b));
        let image = (self.width as f32, self.height as f32);
        let Some((p, q)) = clip_to_image(p, q, image) else {
            return;
        };
        self.counters.segments += 1;
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let steps = dx.abs().max(dy.abs()).ceil().max(1.0) as u32;
        for i in 0..=steps {
            let s = i as f32 / steps as f32;
            self.plot(p.0 + dx * s, p.1 + dy * s, color);
        }
    }

    fn plot(&mut self, x: f32, y: f32, color: Color) {
        // Floor: the pixel whose square holds the point; the image's own
        // right and bottom edges belong to its last column and row.
        let x = (x.floor() as i64).clamp(0, self.width as i64 - 1) as u32;
        let y = (y.floor() as i64).clamp(0, self.height as i64 - 1) as u32;
        let w = self.window;
        if x < w.x0 || x >= w.x1 || y < w.y0 || y >= w.y1 {
            return;
        }
        let i = ((y - w.y0) * w.width() + (x - w.x0)) as usize;
        self.image.pixels[i] = color;
        self.drawn[i] = true;
    }
}

/// The part of `a`–`b` in front of the near plane.
fn clip_near(eye: &EyeRays, a: Vec3, b: Vec3) -> Option<(Vec3, Vec3)> {
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (da, db) = (eye.depth(a) - NEAR, eye.depth(b) - NEAR);
    match (da > 0.0, db > 0.0) {
        (true, true) => Some((a, b)),
        (false, false) => None,
        (true, false) => Some((a, a + (b - a) * (da / (da - db)))),
        (false, true) => Some((a + (b - a) * (da / (da - db)), b)),
    }
}

/// Liang–Barsky: the part of `p`–`q` inside `[0, w] × [0, h]`.
fn clip_to_image(
    p: (f32, f32),
    q: (f32, f32),
    (w, h): (f32, f32),
) -> Option<((f32, f32), (f32, f32))> {
    if ![p.0, p.1, q.0, q.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for (den, num) in [(-dx, p.0), (dx, w - p.0), (-dy, p.1), (dy, h - p.1)] {
        if den == 0.0 {
            if num < 0.0 {
                return None;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f32| (p.0 + dx * t, p.1 + dy * t);
    Some((at(t0), at(t1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The eye rays of a 10 × 10 image from z = 10, looking down −z.
    fn eye_above_origin() -> EyeRays {
        let camera = crate::scene::Camera {
            from: Vec3::new(0.0, 0.0, 10.0),
            at: Vec3::ZERO,
            up: Vec3::Y,
            angle: 45.0,
            ..crate::scene::Camera::default()
        };
        EyeRays::new(&camera, 10, 10)
    }

    #[test]
    fn a_segment_with_an_end_not_finite_is_not_drawn() {
        // Points at infinity (an unbounded shape's outline, a degenerate
        // transform) would project to NaN: such a segment is dropped
        // whole, whichever end it is.
        let eye = eye_above_origin();
        let (a, far) = (Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0));
        assert!(clip_near(&eye, a, far).is_some());
        for bad in [
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            Vec3::new(0.0, f32::NAN, 0.0),
        ] {
            assert!(clip_near(&eye, a, bad).is_none(), "{bad}");
            assert!(clip_near(&eye, bad, a).is_none(), "{bad}");
        }
    }

    #[test]
    fn a_segment_through_the_eye_plane_is_cut_at_the_near_plane_from_either_end() {
        // Depth is 10 - z.
        let eye = eye_above_origin();
        let (front, behind) = (Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 2.0, 20.0));
        let cut = |(a, b): (Vec3, Vec3)| [a, b];
        for (a, b) in [(front, behind), (behind, front)] {
            let ends = cut(clip_near(&eye, a, b).unwrap());
            // The end in front is kept; the other lies on the near plane,
            // on the segment.
            assert!(ends.contains(&front), "{ends:?}");
            let new = if ends[0] == front { ends[1] } else { ends[0] };
            assert!((eye.depth(new) - NEAR).abs() < 1e-4, "{new}");
            let t = (new.z - front.z) / (behind.z - front.z);
            assert!(
                (new - (front + (behind - front) * t)).length() < 1e-4,
                "{new}"
            );
        }
        assert!(clip_near(&eye, behind, behind + Vec3::X).is_none());
    }

    #[test]
    fn image_clipping_keeps_the_inside_part() {
        let image = (10.0, 10.0);
        let (p, q) = clip_to_image((-5.0, 5.0), (15.0, 5.0), image).unwrap();
        assert_eq!((p, q), ((0.0, 5.0), (10.0, 5.0)));
        assert!(clip_to_image((-5.0, -1.0), (15.0, -1.0), image).is_none());
        assert!(clip_to_image((f32::NAN, 0.0), (1.0, 1.0), image).is_none());
        let inside = clip_to_image((1.0, 2.0), (3.0, 4.0), image).unwrap();
        assert_eq!(inside, ((1.0, 2.0), (3.0, 4.0)));
    }
}
