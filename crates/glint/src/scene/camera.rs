//! The view: eye, look-at point, up vector, image size, and how a pixel
//! becomes a ray. NFF's rule (nff.md) spans the vertical field of view
//! between the centres of the top and bottom rows with square pixels;
//! Rayshade's (spec 5.2) gives the horizontal field of view, derives the
//! vertical one as hfov·yres/xres unless given, and puts pixel centres at
//! integer screen coordinates counted from the bottom-left (a half-pixel
//! offset from a symmetric frustum, kept for pixel-for-pixel comparisons).

use crate::math::Vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// NFF: `angle` is the vertical field of view between row centres.
    Nff,
    /// Rayshade: `angle` is the horizontal field of view, `vertical` the
    /// vertical one when given.
    Rayshade { vertical: Option<f32> },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub from: Vec3,
    pub at: Vec3,
    /// Not necessarily perpendicular to the view direction nor unit length.
    pub up: Vec3,
    /// Field of view in degrees, as `projection` reads it.
    pub angle: f32,
    /// Near clipping distance; ignored for eye rays, as the SPD counts assume.
    pub hither: f32,
    pub width: u32,
    pub height: u32,
    pub projection: Projection,
    /// Lens half-width for depth of field (0: a pinhole), focal distance
    /// (`None`: the distance to `at`), eye separation for stereo. Kept;
    /// rendered with the stochastic effects.
    pub aperture: f32,
    pub focal_distance: Option<f32>,
    pub eye_separation: Option<f32>,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            from: Vec3::new(0.0, 0.0, 5.0),
            at: Vec3::ZERO,
            up: Vec3::Y,
            angle: 45.0,
            hither: 0.0,
            width: 512,
            height: 512,
            projection: Projection::Nff,
            aperture: 0.0,
            focal_distance: None,
            eye_separation: None,
        }
    }
}

impl Camera {
    /// Rayshade's default view (5.1): from (0, −10, 0) at the origin, z up,
    /// 45° across, 512 × 512.
    pub fn rayshade_default() -> Camera {
        Camera {
            from: Vec3::new(0.0, -10.0, 0.0),
            at: Vec3::ZERO,
            up: Vec3::Z,
            angle: 45.0,
            projection: Projection::Rayshade { vertical: None },
            ..Camera::default()
        }
    }
}
