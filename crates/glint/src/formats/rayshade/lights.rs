//! `light` (spec 7): the ambient intensity, point, directional, spot,
//! extended and area lights, each with an optional `noshadow`. Lights are
//! kept in the order written and handed over reversed at the end (7.1).
//! An area light becomes nu × nv cells, each with I/(nu·nv), in the order
//! u fastest, then v (so after the reversal its last cell comes first). A
//! spotlight without angles gets 180° for both, the documented intent
//! (7.5; Rayshade itself makes such a light black).

use super::lexer::Kw;
use super::parser::{PResult, Parser};
use crate::scene::{Light, LightKind};

/// The most cells an area light may be split into (refused before any is
/// made: each is a light that every shaded point visits).
pub const MAX_AREA_CELLS: i64 = 65536;

/// The most lights a scene may have in all (area cells counted).
pub const MAX_LIGHTS: usize = 1 << 20;

impl Parser<'_> {
    pub(super) fn light_statement(&mut self) -> PResult<()> {
        self.bump();
        let color = self.intensity("light intensity")?;
        let at = self.offset();
        let Some(k) = self.peek_kw() else {
            return Err(self
                .unexpected("a light kind (ambient, point, directional, extended, spot or area)"));
        };
        self.bump();
        let mut kinds = Vec::new();
        let mut area = None;
        match k {
            Kw::Ambient => {
                self.b.ambient(color);
                return Ok(());
            }
            Kw::Point => kinds.push(LightKind::Point {
                position: self.vec3("light position")?,
            }),
            Kw::Directional => {
                let d = self.vec3("light direction")?;
                let Some(direction) = d.try_normalize() else {
                    return Err(
                        self.error_at(at, "the direction of a directional light must not be zero")
                    );
                };
                kinds.push(LightKind::Directional { direction });
            }
            Kw::Extended => {
                let radius = self.real32("extended light radius")?;
                let position = self.vec3("extended light position")?;
                kinds.push(LightKind::Extended { position, radius });
            }
            Kw::Spot => {
                let position = self.vec3("spotlight position")?;
                let target = self.vec3("spotlight target")?;
                let alpha = self.real32("spotlight exponent")?;
                let (mut inner, mut outer) = (180.0, 180.0);
                if self.at_real() {
                    let a_at = self.offset();
                    inner = self.real32("spotlight inner angle")?;
                    outer = self.real32("spotlight outer angle")?;
                    if inner > outer {
                        return Err(self.error_at(a_at, format!("the spotlight's inner angle {inner} exceeds its outer angle {outer}")));
                    }
                }
                if (target - position).length() == 0.0 {
                    return Err(self.error_at(
                        at,
                        "a spotlight must point somewhere: its target equals its position",
                    ));
                }
                kinds.push(LightKind::Spot {
                    position,
                    at: target,
                    alpha,
                    inner,
                    outer,
                });
            }
            Kw::Area => {
                let p1 = self.vec3("area light corner")?;
                let p2 = self.vec3("area light second corner")?;
                let nu_at = self.offset();
                let nu = self.int("area light cells along u")?;
                let p3 = self.vec3("area light third corner")?;
                let nv_at = self.offset();
                let nv = self.int("area light cells along v")?;
                for (n, o) in [(nu, nu_at), (nv, nv_at)] {
                    if n < 1 {
                        return Err(self.error_at(
                            o,
                            format!("an area light needs at least 1 cell along each edge, not {n}"),
                        ));
                    }
                }
                if nu.saturating_mul(nv) > MAX_AREA_CELLS {
                    return Err(self.error_at(nu_at, format!("an area light of {nu} x {nv} cells is more than {MAX_AREA_CELLS} lights")));
                }
                let (u, v) = (p2 - p1, p3 - p1);
                if u.cross(v).length() == 0.0 {
                    return Err(self.error_at(
                        at,
                        "the area light is degenerate (its edges are zero or parallel)",
                    ));
                }
                area = Some((p1, p2, p3, (nu as u32, nv as u32)));
            }
            _ => {
                self.pos -= 1;
                return Err(self.unexpected(
                    "a light kind (ambient, point, directional, extended, spot or area)",
                ));
            }
        }
        let count = area.map_or(kinds.len(), |(_, _, _, (nu, nv))| nu as usize * nv as usize);
        if self.lights.len() + count > MAX_LIGHTS {
            return Err(self.error_at(at, format!("more than {MAX_LIGHTS} lights in all")));
        }
        let casts_shadows = !self.eat(Kw::Noshadow);
        match area {
            Some((p1, p2, p3, cells)) => {
                self.lights
                    .extend(Light::area_cells(p1, p2, p3, cells, color, casts_shadows))
            }
            None => self.lights.extend(kinds.into_iter().map(|kind| Light {
                kind,
                color,
                casts_shadows,
            })),
        }
        Ok(())
    }
}
