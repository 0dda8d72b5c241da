//! A positional (point) light with a colour; NFF gives no intensity, the
//! renderer applies the SPD convention (see `Scene::light_intensity`).

use crate::math::{Color, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub position: Vec3,
    pub color: Color,
}
