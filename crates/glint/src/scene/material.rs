//! NFF surface properties (`f r g b Kd Ks Shine T ior`).

use crate::math::Color;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub color: Color,
    /// Diffuse coefficient.
    pub kd: f32,
    /// Specular coefficient: scales the Phong highlight and mirror reflection.
    pub ks: f32,
    /// Phong cosine exponent.
    pub shine: f32,
    /// Transmittance: the weight of the refracted ray.
    pub transmittance: f32,
    /// Index of refraction of the inside (outside is 1).
    pub ior: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material::DEFAULT
    }
}

impl Material {
    /// A matte white, used for objects declared before any `f`.
    pub const DEFAULT: Material = Material {
        color: Color::ONE,
        kd: 1.0,
        ks: 0.0,
        shine: 0.0,
        transmittance: 0.0,
        ior: 1.0,
    };

    pub fn is_transmitter(&self) -> bool {
        self.transmittance > 0.0
    }
}
