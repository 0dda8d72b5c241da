//! The five rendering techniques Real3d offered (seed text, "Real3d"), as
//! one setting of a render. `Full` is the ray tracer as it is; the others
//! trade picture for speed and are chosen once per render, never per ray:
//! `NoShadows` and `Quick` configure the same tracers (no shadow test; one
//! light and no secondary rays), `HiddenLine` traces eye rays for
//! visibility only (`hidden_line.rs`), and `Wireframe` traces nothing at
//! all: it projects the scene tree's edges (`wireframe/`).

use std::str::FromStr;

use crate::math::Color;
use crate::scene::Light;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RenderMode {
    /// Whitted ray tracing with shadows, reflection and refraction.
    #[default]
    Full,
    /// Full recursion, every light unoccluded: no shadow rays.
    NoShadows,
    /// A preview: the brightest light only (with its shadow), no
    /// reflection or refraction rays; ambient as usual.
    Quick,
    /// Visible edges and silhouettes, white on black, found with one eye
    /// ray per pixel.
    HiddenLine,
    /// Every primitive's edges and outlines projected, no rays.
    Wireframe,
}

impl RenderMode {
    pub const ALL: [RenderMode; 5] = [
        RenderMode::Full,
        RenderMode::NoShadows,
        RenderMode::Quick,
        RenderMode::HiddenLine,
        RenderMode::Wireframe,
    ];

    pub fn name(self) -> &'static str {
        match self {
            RenderMode::Full => "full",
            RenderMode::NoShadows => "no-shadows",
            RenderMode::Quick => "quick",
            RenderMode::HiddenLine => "hidden-line",
            RenderMode::Wireframe => "wireframe",
        }
    }

    /// Whether the tracers test shadow rays in this mode.
    pub fn shadows(self) -> bool {
        self != RenderMode::NoShadows
    }

    /// The ray-tree depth the tracers get: `Quick` stops at the eye ray
    /// (its shadow rays still go).
    pub fn max_depth(self, asked: u32) -> u32 {
        if self == RenderMode::Quick {
            1
        } else {
            asked
        }
    }

    /// The lights the tracers see: `Quick` keeps only the brightest.
    pub fn lights(self, lights: &[Light]) -> &[Light] {
        match (self, brightest_light(lights)) {
            (RenderMode::Quick, Some(i)) => &lights[i..=i],
            _ => lights,
        }
    }
}

impl std::fmt::Display for RenderMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for RenderMode {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<RenderMode> {
        RenderMode::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                crate::Error::Invalid(format!(
                    "unknown render mode '{s}' (expected full, no-shadows, quick, hidden-line or wireframe)"
                ))
            })
    }
}

/// Rec. 601 luma of a light's colour: how bright it looks, not how much
/// energy it carries, which is what a preview should keep.
fn luminance(c: Color) -> f32 {
    0.299 * c.x + 0.587 * c.y + 0.114 * c.z
}

/// The index of the brightest light, the first of equals; `None` without
/// lights. A NaN colour never wins.
pub fn brightest_light(lights: &[Light]) -> Option<usize> {
    let mut best: Option<(usize, f32)> = None;
    for (i, l) in lights.iter().enumerate() {
        let y = luminance(l.color);
        if best.is_none_or(|(_, b)| y > b) {
            best = Some((i, if y.is_nan() { f32::NEG_INFINITY } else { y }));
        }
    }
    best.map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    fn light(r: f32, g: f32, b: f32) -> Light {
        Light::point(Vec3::ZERO, Color::new(r, g, b))
    }

    #[test]
    fn names_round_trip() {
        for m in RenderMode::ALL {
            assert_eq!(m.name().parse::<RenderMode>().unwrap(), m);
        }
        assert!("fast".parse::<RenderMode>().is_err());
    }

    #[test]
    fn the_brightest_light_is_chosen_by_luminance_first_on_ties() {
        // Pure blue carries as much as pure green but looks far darker.
        let lights = [
            light(0.0, 0.0, 1.0),
            light(0.0, 1.0, 0.0),
            light(0.0, 1.0, 0.0),
        ];
        assert_eq!(brightest_light(&lights), Some(1));
        assert_eq!(RenderMode::Quick.lights(&lights).len(), 1);
        assert_eq!(RenderMode::Full.lights(&lights).len(), 3);
        assert_eq!(brightest_light(&[]), None);
        let nan = [light(f32::NAN, 0.0, 0.0), light(0.1, 0.1, 0.1)];
        assert_eq!(brightest_light(&nan), Some(1));
        // A grey of 0.7 looks brighter than full green (luma 0.587).
        let lights = [light(0.0, 1.0, 0.0), light(0.7, 0.7, 0.7)];
        assert_eq!(brightest_light(&lights), Some(1));
    }

    #[test]
    fn luminance_weighs_the_channels_as_rec_601() {
        for (c, y) in [
            (Color::new(1.0, 0.0, 0.0), 0.299),
            (Color::new(0.0, 1.0, 0.0), 0.587),
            (Color::new(0.0, 0.0, 1.0), 0.114),
            (Color::new(0.5, 0.5, 0.5), 0.5),
        ] {
            assert!((luminance(c) - y).abs() < 1e-6, "{c:?}: {}", luminance(c));
        }
    }
}
