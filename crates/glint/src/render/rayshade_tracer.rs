//! Rayshade's shading model (spec 10): ambient light on every surface,
//! Lambert and Phong (with the reflected view vector) per light, lights of
//! every kind (no falloff; spots shaped by cos^alpha and a smooth ramp),
//! translucency for lights behind the surface, shadows that pass through
//! transparent surfaces attenuated by their transparency, body colour and
//! extinction, mirror reflection filtered by the specular colour, and
//! refraction by Heckbert's formula with a stack of media, each secondary
//! ray traced only while its contribution to the pixel exceeds the cutoff.
//!
//! Two of Rayshade's quirks are fixed as the spec recommends: a spotlight
//! without angles lights its whole hemisphere (7.5), and translucency
//! scales only the translucent light, not what earlier lights gave (10.1).
//!
//! Soft shadows come from the sample being traced (`TraceState::sample`):
//! an extended light shades from its centre but sends its shadow ray to a
//! point of the sample's stratum of a square across it (7.6); an area
//! light's cell is lit and shadowed from a fresh random point of the cell
//! each time (7.7); `gloss` tilts the normal by the sample's stratified
//! point (13.5).

use super::mode::RenderMode;
use super::rayshade_lights::{extended_shadow_ray, incidence};
use super::trace_state::TraceState;
use crate::geometry::{CompiledObject, SurfacePoint};
use crate::math::{leave, Color, Ray, Vec3};
use crate::scene::{Light, LightKind, Scene, Surface, EPS};

/// Rayshade's "infinite" distance.
pub const FAR: f32 = 1e14;

/// The deepest stack of nested transparent objects a ray keeps track of.
const MAX_MEDIA: usize = 16;

pub struct RayshadeTracer<'a> {
    scene: &'a Scene,
    root: &'a CompiledObject,
    default_surface: Surface,
    /// Eye rays have depth 0; a hit at this depth spawns no more rays.
    max_depth: u32,
    cutoff: Color,
    /// Shadows through transparent surfaces (the default) where the scene
    /// has any; else opaque, and a shadow ray stops at its first blocker.
    transparent_shadows: bool,
    /// The lights shaded: the scene's, or the brightest one (quick mode).
    lights: &'a [Light],
    /// False in `RenderMode::NoShadows`: no shadow rays, lights unoccluded.
    shadows: bool,
}

/// The media a ray travels through, innermost last: (index, extinction).
#[derive(Clone, Copy)]
struct Media {
    len: usize,
    stack: [(f32, f32); MAX_MEDIA],
}

impl Media {
    fn outside() -> Media {
        Media {
            len: 0,
            stack: [(1.0, 1.0); MAX_MEDIA],
        }
    }

    fn top(&self, atmosphere: f32) -> (f32, f32) {
        if self.len == 0 {
            (atmosphere, 1.0)
        } else {
            self.stack[self.len - 1]
        }
    }

    fn pushed(&self, m: (f32, f32)) -> Media {
        let mut out = *self;
        if out.len < MAX_MEDIA {
            out.stack[out.len] = m;
            out.len += 1;
        }
        out
    }

    fn popped(&self) -> Media {
        let mut out = *self;
        out.len = out.len.saturating_sub(1);
        out
    }
}

impl<'a> RayshadeTracer<'a> {
    /// `max_depth` counts as glint's settings do (the eye ray is depth 1).
    pub fn new(
        scene: &'a Scene,
        root: &'a CompiledObject,
        max_depth: u32,
        cutoff: Color,
        transparent_shadows: bool,
        mode: RenderMode,
    ) -> RayshadeTracer<'a> {
        RayshadeTracer {
            scene,
            root,
            default_surface: Surface::default_surface(),
            max_depth: mode.max_depth(max_depth).saturating_sub(1),
            cutoff,
            // Only a surface's own transparency lets light through (its
            // textures modulate what passes, never open an opaque one), so
            // with no transparent surface the first hit blocks: the walk
            // through every crossing would find just that, at the cost of
            // a nearest-hit search and a surface for each shadow ray.
            transparent_shadows: transparent_shadows
                && scene.surfaces.iter().any(Surface::is_transparent),
            lights: mode.lights(&scene.lights),
            shadows: mode.shadows(),
        }
    }

    /// The colour seen along an eye ray (counted here).
    pub fn trace_eye_ray(&self, ray: &Ray, state: &mut TraceState) -> Color {
        state.scratch.counters.eye += 1;
        self.trace(ray, 0, Color::ONE, &Media::outside(), state).0
    }

    fn surface_of(&self, s: &SurfacePoint) -> &Surface {
        s.surface
            .and_then(|id| self.scene.surfaces.get(id as usize))
            .unwrap_or(&self.default_surface)
    }

    /// The colour along `ray` and the distance to what it hit (FAR if
    /// nothing), with the atmosphere's effects where the ray travels in
    /// the outermost medium (9.1).
    fn trace(
        &self,
        ray: &Ray,
        depth: u32,
        weight: Color,
        media: &Media,
        state: &mut TraceState,
    ) -> (Color, f32) {
        let (color, t) = self.shade(ray, depth, weight, media, state);
        let effects = &self.scene.atmosphere.effects;
        if media.len == 0 && !effects.is_empty() {
            (super::atmosphere::apply(effects, color, ray, t), t)
        } else {
            (color, t)
        }
    }

    /// The colour along `ray`, before the atmosphere.
    fn shade(
        &self,
        ray: &Ray,
        depth: u32,
        weight: Color,
        media: &Media,
        state: &mut TraceState,
    ) -> (Color, f32) {
        let Some(hit) = self.root.nearest(ray, f32::INFINITY, &mut state.scratch) else {
            return (self.scene.background, FAR);
        };
        if depth == 0 {
            state.scratch.counters.eye_hit += 1;
        }
        // Textures (13) work on a copy of the surface, only where a hit
        // has some on its path.
        // `smooth`: the primitive's own shading normal differs from its
        // geometric one (Phong triangles), as Rayshade decides it before
        // any texture bumps the normal.
        let (s, textured, smooth);
        let textures =
            self.root.geometry.is_textured() && self.root.geometry.textures_on_path(&hit);
        let surf = if textures {
            (s, textured, smooth) = self.root.geometry.textured_surface(
                &hit,
                ray,
                &self.scene.surfaces,
                &self.default_surface,
                &mut || state.sample.in_stratum_signed(),
            );
            &textured
        } else {
            s = self.root.geometry.surface(&hit, ray);
            smooth = s.smooth;
            self.surface_of(&s)
        };
        // 10.2: leaving when the ray and the outward normal agree, unless
        // CSG decided; both normals then turn to face the ray. (Rayshade
        // decides this before textures bump the normal, and so does
        // `textured_surface`.)
        let entering = s
            .csg_entering
            .unwrap_or(ray.dir.dot(s.geometric_normal) < 0.0);
        let side = if ray.dir.dot(s.geometric_normal) < 0.0 {
            1.0
        } else {
            -1.0
        };
        let ng = s.geometric_normal * side;
        let mut n = s.shading_normal * side;
        if n == Vec3::ZERO || !n.is_finite() {
            n = ng;
        }
        let p = s.point;
        let d = ray.dir;
        let mirror = d + n * (2.0 * -d.dot(n));

        let mut color = surf.ambient * self.scene.ambient;
        for light in self.lights {
            color += self.light(light, surf, p, n, ng, smooth, mirror, state);
        }

        if depth >= self.max_depth {
            return (color, hit.hit.t);
        }
        let mut kr = specular_reflectance(surf);
        if surf.transp > EPS {
            let kt = surf.body * surf.transp;
            if exceeds(kt * weight, self.cutoff) {
                let atmosphere = self.scene.atmosphere.index as f32;
                let (inner, n_from, n_to) = if entering {
                    let inner = media.pushed((surf.index, surf.extinct));
                    (inner, media.top(atmosphere).0, surf.index)
                } else {
                    let inner = media.popped();
                    (inner, surf.index, inner.top(atmosphere).0)
                };
                let eta = n_from / n_to;
                let c1 = -d.dot(n);
                let c2 = 1.0 - eta * eta * (1.0 - c1 * c1);
                if c2 < 0.0 {
                    // Total internal reflection: the light goes the mirror way.
                    state.scratch.counters.total_internal += 1;
                    kr += kt;
                } else {
                    let dir = (d * eta + n * (eta * c1 - c2.sqrt())).normalize();
                    state.scratch.counters.refract += 1;
                    let bent = Ray {
                        origin: leave(p, ng, dir),
                        dir,
                    };
                    let (c, dist) = self.trace(&bent, depth + 1, kt * weight, &inner, state);
                    let extinct = inner.top(atmosphere).1;
                    color += c * kt * extinct.powf(dist);
                }
            }
        }
        if exceeds(kr, Color::splat(EPS)) && exceeds(kr * weight, self.cutoff) {
            state.scratch.counters.reflect += 1;
            let dir = mirror.normalize();
            let bounced = Ray {
                origin: leave(p, ng, dir),
                dir,
            };
            let (c, _) = self.trace(&bounced, depth + 1, kr * weight, media, state);
            color += c * kr;
        }
        (color, hit.hit.t)
    }

    /// What `light` adds at `p` (10.1).
    #[allow(clippy::too_many_arguments)]
    fn light(
        &self,
        light: &Light,
        surf: &Surface,
        p: Vec3,
        n: Vec3,
        ng: Vec3,
        smooth: bool,
        mirror: Vec3,
        state: &mut TraceState,
    ) -> Color {
        let Some((to_light, distance, intensity)) = incidence(light, p, state) else {
            return Color::ZERO;
        };
        let mut cos = n.dot(to_light);
        // Phong triangles: the geometric normal decides when the smooth one
        // says the light is behind.
        if smooth && cos <= 0.0 && ng.dot(to_light) > 0.0 {
            cos = ng.dot(to_light);
        }
        if cos > 0.0 {
            let lit = self.shadowed(light, surf, p, ng, to_light, distance, intensity, state);
            if lit == Color::ZERO {
                return lit;
            }
            let mut c = lit * surf.diffuse * cos;
            let cos_a = mirror.dot(to_light);
            if surf.specpow >= EPS && cos_a > 0.0 {
                c += lit * surf.specular * cos_a.powf(surf.specpow);
            }
            c
        } else if surf.translucency >= EPS {
            let lit = self.shadowed(light, surf, p, ng, to_light, distance, intensity, state);
            let mut c = lit * surf.translucent_color * -cos;
            let cos_a = -mirror.dot(to_light);
            if surf.translucent_power >= EPS && cos_a > 0.0 {
                c += lit * surf.body * cos_a.powf(surf.translucent_power);
            }
            c * surf.translucency
        } else {
            Color::ZERO
        }
    }

    /// The light that reaches `p` from `light` along `to_light` (7.8): all
    /// of it without shadows, none behind an opaque surface, and through
    /// transparent surfaces their transparency times their body colour at
    /// each crossing and the extinction over each stretch inside.
    // `!(a < b)` on purpose: NaN distances count as misses.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    #[allow(clippy::too_many_arguments)]
    fn shadowed(
        &self,
        light: &Light,
        surf: &Surface,
        p: Vec3,
        ng: Vec3,
        to_light: Vec3,
        distance: f32,
        intensity: Color,
        state: &mut TraceState,
    ) -> Color {
        if !light.casts_shadows || surf.noshadow {
            return intensity;
        }
        // Drawn before the test for shadows switched off, as Rayshade does
        // (its random numbers stay in order in every mode).
        let (to_light, distance) = match light.kind {
            LightKind::Extended { position, radius } => {
                extended_shadow_ray(position - p, radius, state.sample.in_stratum_signed())
            }
            _ => (to_light, distance),
        };
        if !self.shadows {
            return intensity;
        }
        let c = &mut state.scratch.counters;
        c.shadow += 1;
        let origin = leave(p, ng, to_light);
        let mut ray = Ray {
            origin,
            dir: to_light,
        };
        let mut left = if distance >= FAR {
            f32::INFINITY
        } else {
            (p + to_light * distance - origin).length()
        };
        if !self.transparent_shadows {
            let blocked = self.root.blocker(&ray, left, &mut state.scratch).is_some();
            state.scratch.counters.shadow_blocked += blocked as u64;
            return if blocked { Color::ZERO } else { intensity };
        }
        let mut color = intensity;
        // Where the ray entered the transparent objects it is inside.
        let mut inside: Vec<(f32, f32)> = Vec::new();
        let mut travelled = 0.0f32;
        for _ in 0..64 {
            let Some(hit) = self.root.nearest(&ray, left, &mut state.scratch) else {
                return color;
            };
            let s = self.root.geometry.surface(&hit, &ray);
            let mut blocker = self.surface_of(&s);
            // As Rayshade: the untextured surface decides whether light
            // passes at all; textures then modulate what passes.
            if !blocker.is_transparent() {
                state.scratch.counters.shadow_blocked += 1;
                return Color::ZERO;
            }
            let textured;
            if self.root.geometry.is_textured() && self.root.geometry.textures_on_path(&hit) {
                // Shadow rays have no use for a glossy normal, but Rayshade
                // applies a gloss texture here too and draws its point:
                // drawn here as well, the draws stay in Rayshade's order.
                (_, textured, _) = self.root.geometry.textured_surface(
                    &hit,
                    &ray,
                    &self.scene.surfaces,
                    &self.default_surface,
                    &mut || state.sample.in_stratum_signed(),
                );
                blocker = &textured;
            }
            let at = travelled + hit.hit.t;
            let entering = s
                .csg_entering
                .unwrap_or(ray.dir.dot(s.geometric_normal) < 0.0);
            if entering {
                inside.push((blocker.extinct, at));
            } else if let Some((extinct, from)) = inside.pop() {
                color *= extinct.powf(at - from);
            }
            color *= blocker.body * blocker.transp;
            if color.max_element() < EPS {
                state.scratch.counters.shadow_blocked += 1;
                return Color::ZERO;
            }
            let next = leave(s.point, s.geometric_normal, ray.dir);
            let step = (next - ray.origin).length();
            travelled += step;
            left -= step;
            if !(left > 0.0) {
                return color;
            }
            ray.origin = next;
        }
        color
    }
}

/// Kr = reflect · specular (10.3): mirror reflection is filtered by the
/// specular colour.
fn specular_reflectance(surf: &Surface) -> Color {
    surf.specular * surf.reflect
}

/// Whether any channel of `c` exceeds the same channel of `limit`.
fn exceeds(c: Color, limit: Color) -> bool {
    c.x > limit.x || c.y > limit.y || c.z > limit.z
}

#[cfg(test)]
#[path = "rayshade_tracer_tests.rs"]
mod scene_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn media_stack_pushes_and_pops() {
        let m = Media::outside();
        assert_eq!(m.top(1.0), (1.0, 1.0));
        let glass = m.pushed((1.5, 0.9));
        assert_eq!(glass.top(1.0), (1.5, 0.9));
        assert_eq!(glass.popped().top(1.33), (1.33, 1.0));
        assert_eq!(m.popped().len, 0);
    }
}
