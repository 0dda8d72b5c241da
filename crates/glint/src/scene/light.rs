//! Light sources: NFF's coloured point lights, and Rayshade's point,
//! directional, spot, extended (spherical) and area lights (spec 7). None
//! falls off with distance. NFF gives no intensity; the SPD convention
//! (`Scene::light_intensity`) is applied by its shading rules.

use crate::math::{Color, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    Point {
        position: Vec3,
    },
    /// Infinitely far away along `direction` (from lit points toward the
    /// light, unit length).
    Directional {
        direction: Vec3,
    },
    /// A point light aimed at `at`, scaled by cos^alpha and a smooth ramp
    /// between the inner and outer cone angles (degrees from the axis).
    Spot {
        position: Vec3,
        at: Vec3,
        alpha: f32,
        inner: f32,
        outer: f32,
    },
    /// A sphere of `radius` at `position`: shaded as its centre, shadow
    /// rays sent to a jittered point of a square across it (soft shadows).
    Extended {
        position: Vec3,
        radius: f32,
    },
    /// One cell of a parallelogram light (7.7): Rayshade splits an area
    /// light into `nu × nv` of these, each a share of the colour.
    AreaCell {
        corner: Vec3,
        u: Vec3,
        v: Vec3,
    },
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub color: Color,
    /// False for Rayshade's `noshadow`: no shadow rays are traced to it.
    pub casts_shadows: bool,
}

impl Light {
    pub fn point(position: Vec3, color: Color) -> Light {
        Light {
            kind: LightKind::Point { position },
            color,
            casts_shadows: true,
        }
    }

    /// Where shadow rays go and the lighting direction is taken from, for
    /// lights at a finite position (the centre for extended and area
    /// lights); `None` for directional lights.
    /// Rayshade's area light (7.7) as the lights glint traces: `nu` × `nv`
    /// cells of the parallelogram with corners `p1`, `p2` (along u) and
    /// `p3` (along v), each with its share of `color`, rows of u first.
    pub fn area_cells(
        p1: Vec3,
        p2: Vec3,
        p3: Vec3,
        (nu, nv): (u32, u32),
        color: Color,
        casts_shadows: bool,
    ) -> Vec<Light> {
        let (cu, cv) = ((p2 - p1) / nu as f32, (p3 - p1) / nv as f32);
        let cell_color = color / (nu as f32 * nv as f32);
        let mut cells = Vec::with_capacity(nu as usize * nv as usize);
        for j in 0..nv {
            for i in 0..nu {
                cells.push(Light {
                    kind: LightKind::AreaCell {
                        corner: p1 + cu * i as f32 + cv * j as f32,
                        u: cu,
                        v: cv,
                    },
                    color: cell_color,
                    casts_shadows,
                });
            }
        }
        cells
    }

    /// Rayshade's light for a scene that defines none (7.8): white,
    /// directional, from (1, -1, 1).
    pub fn rayshade_default() -> Light {
        Light {
            kind: LightKind::Directional {
                direction: Vec3::new(1.0, -1.0, 1.0).normalize(),
            },
            color: Color::ONE,
            casts_shadows: true,
        }
    }

    pub fn position(&self) -> Option<Vec3> {
        match self.kind {
            LightKind::Point { position }
            | LightKind::Spot { position, .. }
            | LightKind::Extended { position, .. } => Some(position),
            LightKind::AreaCell { corner, u, v } => Some(corner + (u + v) * 0.5),
            LightKind::Directional { .. } => None,
        }
    }
}
