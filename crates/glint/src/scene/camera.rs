//! The NFF view: eye, look-at point, up vector, field of view and image size.

use crate::math::Vec3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub from: Vec3,
    pub at: Vec3,
    /// Not necessarily perpendicular to the view direction nor unit length.
    pub up: Vec3,
    /// Full field of view in degrees, from the centre of the top pixel row
    /// to the centre of the bottom row (nff.md).
    pub angle: f32,
    /// Near clipping distance; ignored for eye rays, as the SPD counts assume.
    pub hither: f32,
    pub width: u32,
    pub height: u32,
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
        }
    }
}
