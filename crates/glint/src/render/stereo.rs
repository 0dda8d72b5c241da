//! Stereo pairs and anaglyphs.
//!
//! The two eyes follow Rayshade (spec rayshade.md 5.4, its `-l`/`-r` with
//! `eyesep`): each eye is the camera's eye moved by ∓s/2 along the view's
//! right vector (computed from the original eye), and the look point stays
//! where it is, so the two views converge on it ("toe-in") and a stereo
//! pair of a Rayshade scene is the pair Rayshade renders.
//!
//! An anaglyph combines the pair as the Utah Raster Toolkit's `rlestereo`
//! does: the left eye's luminance (URT's weights, `luminance`), scaled by
//! 0.7, in the red channel, the right eye's, scaled by 1, in the blue or
//! the green channel (or both, red-cyan, which `rlestereo` lacks), the
//! other channel 0. The scales compensate for how bright red looks
//! through the glasses against blue or green. The values stay linear and
//! unclamped until an image is written.

use crate::math::Color;
use crate::render::image::{luminance, Image};
use crate::scene::Camera;
use crate::{Error, Result};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Eye {
    Left,
    Right,
}

/// The camera of one eye, `separation` apart from the other.
pub fn eye_camera(camera: &Camera, eye: Eye, separation: f32) -> Camera {
    let forward = (camera.at - camera.from).normalize_or_zero();
    let right = forward.cross(camera.up).normalize_or_zero();
    let half = match eye {
        Eye::Left => -0.5 * separation,
        Eye::Right => 0.5 * separation,
    };
    Camera {
        from: camera.from + right * half,
        ..*camera
    }
}

/// Which glasses the anaglyph is for: the right eye's colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StereoColors {
    #[default]
    RedBlue,
    RedGreen,
    RedCyan,
}

impl std::str::FromStr for StereoColors {
    type Err = Error;

    fn from_str(s: &str) -> Result<StereoColors> {
        match s {
            "red-blue" => Ok(StereoColors::RedBlue),
            "red-green" => Ok(StereoColors::RedGreen),
            "red-cyan" => Ok(StereoColors::RedCyan),
            _ => Err(Error::Invalid(format!(
                "unknown stereo colours '{s}' (expected red-blue, red-green or red-cyan)"
            ))),
        }
    }
}

/// How the two eyes are combined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anaglyph {
    pub colors: StereoColors,
    /// The factors of the left and right luminances (`rlestereo`'s `-l`
    /// and `-r`, 0.7 and 1 by default).
    pub left_scale: f32,
    pub right_scale: f32,
}

impl Default for Anaglyph {
    fn default() -> Anaglyph {
        Anaglyph {
            colors: StereoColors::RedBlue,
            left_scale: 0.7,
            right_scale: 1.0,
        }
    }
}

impl Anaglyph {
    /// The anaglyph of a pair of the same size.
    pub fn combine(&self, left: &Image, right: &Image) -> Result<Image> {
        if (left.width, left.height) != (right.width, right.height) {
            return Err(Error::Invalid(format!(
                "the left eye's image is {}x{} and the right eye's {}x{}: a stereo pair must be the same size",
                left.width, left.height, right.width, right.height
            )));
        }
        let pixels = left
            .pixels
            .iter()
            .zip(&right.pixels)
            .map(|(&l, &r)| {
                let red = self.left_scale * luminance(l);
                let other = self.right_scale * luminance(r);
                match self.colors {
                    StereoColors::RedBlue => Color::new(red, 0.0, other),
                    StereoColors::RedGreen => Color::new(red, other, 0.0),
                    StereoColors::RedCyan => Color::new(red, other, other),
                }
            })
            .collect();
        Ok(Image {
            width: left.width,
            height: left.height,
            pixels,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    #[test]
    fn eyes_move_along_the_right_vector_and_keep_the_look_point() {
        let camera = Camera {
            from: Vec3::new(0.0, -10.0, 0.0),
            at: Vec3::ZERO,
            up: Vec3::new(0.0, 0.5, 2.0), // not perpendicular, not unit
            ..Camera::default()
        };
        let left = eye_camera(&camera, Eye::Left, 0.5);
        let right = eye_camera(&camera, Eye::Right, 0.5);
        // Looking along +y with z up, right is +x.
        assert!((left.from - Vec3::new(-0.25, -10.0, 0.0)).length() < 1e-6);
        assert!((right.from - Vec3::new(0.25, -10.0, 0.0)).length() < 1e-6);
        assert_eq!((left.at, right.at), (camera.at, camera.at));
        assert_eq!(eye_camera(&camera, Eye::Left, 0.0), camera);
    }

    #[test]
    fn anaglyph_puts_the_left_luminance_in_red_as_rlestereo() {
        let mut left = Image::new(2, 1);
        let mut right = Image::new(2, 1);
        left.pixels[0] = Color::new(1.0, 0.0, 0.0);
        right.pixels[0] = Color::new(0.0, 0.0, 1.0);
        right.pixels[1] = Color::splat(2.0);
        let red_blue = Anaglyph::default().combine(&left, &right).unwrap();
        assert_eq!(red_blue.pixels[0], Color::new(0.7 * 0.30, 0.0, 0.11));
        assert_eq!(red_blue.pixels[1], Color::new(0.0, 0.0, 2.0));
        let cyan = Anaglyph {
            colors: StereoColors::RedCyan,
            ..Anaglyph::default()
        };
        assert_eq!(
            cyan.combine(&left, &right).unwrap().pixels[0],
            Color::new(0.7 * 0.30, 0.11, 0.11)
        );
        let green = Anaglyph {
            colors: StereoColors::RedGreen,
            left_scale: 1.0,
            right_scale: 0.5,
        };
        assert_eq!(
            green.combine(&left, &right).unwrap().pixels[0],
            Color::new(0.30, 0.5 * 0.11, 0.0)
        );
        let err = Anaglyph::default()
            .combine(&left, &Image::new(1, 2))
            .unwrap_err();
        assert!(
            err.to_string().contains("2x1 and the right eye's 1x2"),
            "{err}"
        );
    }
}
