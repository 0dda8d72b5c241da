//! The medium around everything (Rayshade 9): its index of refraction and
//! the effects applied to rays travelling through it, kept in the order
//! written (Rayshade applies them last first). The Rayshade tracer
//! renders them (`render/atmosphere.rs`).

use crate::math::Color;

#[derive(Clone, Debug, PartialEq)]
pub struct Atmosphere {
    pub index: f64,
    pub effects: Vec<AtmosphereEffect>,
}

impl Default for Atmosphere {
    fn default() -> Atmosphere {
        Atmosphere {
            index: 1.0,
            effects: Vec::new(),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum AtmosphereEffect {
    Fog {
        color: Color,
        thinness: Color,
    },
    Mist {
        color: Color,
        thinness: Color,
        zero: f64,
        scale: f64,
    },
    FogDeck {
        altitude: f64,
        offset: f64,
        scale: [f64; 3],
        chaoscale: f64,
        octaves: i32,
        color: Color,
        thinness: Color,
    },
}

impl AtmosphereEffect {
    pub fn name(&self) -> &'static str {
        match self {
            AtmosphereEffect::Fog { .. } => "fog",
            AtmosphereEffect::Mist { .. } => "mist",
            AtmosphereEffect::FogDeck { .. } => "fogdeck",
        }
    }
}
