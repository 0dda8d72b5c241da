//! Surfaces with Rayshade's attributes (spec 8.1): ambient, diffuse and
//! specular colours, the Phong exponent, mirror reflectivity,
//! transparency with its body colour, extinction and index, translucency,
//! and whether shadows fall on it. Two starting points differ (8.2): the
//! default surface, white plastic, for what ends up with none, and the
//! fresh attribute list, black, that every written surface starts from.
//!
//! NFF's six numbers map into these (`Surface::from_nff`); NFF scenes keep
//! their `Material`s too, because the SPD shading rules (nff.md) are worked
//! out from the numbers themselves, in their own order, so that NFF images
//! stay bit for bit what they were.

use super::material::Material;
use crate::math::Color;

#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    pub ambient: Color,
    pub diffuse: Color,
    /// The highlight colour, and the filter on mirror reflections.
    pub specular: Color,
    pub specpow: f32,
    pub reflect: f32,
    pub transp: f32,
    /// Filter on light transmitted through the surface.
    pub body: Color,
    /// Transmission per unit distance inside the object.
    pub extinct: f32,
    pub index: f32,
    /// Translucency: its weight, the transmitted diffuse colour and the
    /// transmitted highlight exponent.
    pub translucency: f32,
    pub translucent_color: Color,
    pub translucent_power: f32,
    /// No shadows are cast onto this surface.
    pub noshadow: bool,
}

/// Rayshade's tolerance (`EPS`).
pub const EPS: f32 = 1e-5;

impl Surface {
    /// The default surface (8.2 a): white plastic.
    pub fn default_surface() -> Surface {
        Surface {
            ambient: Color::splat(0.1),
            diffuse: Color::splat(0.6),
            specular: Color::splat(0.5),
            specpow: 12.0,
            translucent_power: 12.0,
            ..Surface::fresh()
        }
    }

    /// A fresh attribute list (8.2 b): black, exponent 15, body 1.
    pub fn fresh() -> Surface {
        Surface {
            ambient: Color::ZERO,
            diffuse: Color::ZERO,
            specular: Color::ZERO,
            specpow: 15.0,
            reflect: 0.0,
            transp: 0.0,
            body: Color::ONE,
            extinct: 1.0,
            index: 1.0,
            translucency: 0.0,
            translucent_color: Color::ZERO,
            translucent_power: 15.0,
            noshadow: false,
        }
    }

    /// An NFF material under SPD lighting of `intensity` per light (the
    /// ambient term is the diffuse colour at that intensity; highlights are
    /// white; a reflector's mirror weight is Ks).
    pub fn from_nff(m: &Material, intensity: f32) -> Surface {
        Surface {
            ambient: m.color * (m.kd * intensity),
            diffuse: m.color * m.kd,
            specular: Color::splat(m.ks),
            specpow: m.shine,
            reflect: if m.ks > 0.0 { 1.0 } else { 0.0 },
            transp: m.transmittance,
            index: m.ior,
            ..Surface::fresh()
        }
    }

    /// Whether rays pass through it (`transp` above EPS).
    pub fn is_transparent(&self) -> bool {
        self.transp > EPS
    }
}
