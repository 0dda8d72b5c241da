//! Whitted ray tracing with the shading model of nff.md: ambient, Lambert
//! and Phong per unshadowed light, mirror reflection weighted by Ks,
//! refraction weighted by T with Snell's law, and the SPD rules for which
//! rays are spawned (spd-procedure.md, items 7–10): every ray that hits a
//! reflector or a transmitter spawns a reflection ray below the depth limit,
//! whatever its weight, and no shadow ray goes to a light behind the normal.
//! Shadow rays go through the thread's shadow cache (`shadow_cache.rs`),
//! keyed by light and position in the ray tree.

use super::mode::RenderMode;
use super::shadow_cache::{Occluders, RayTreeNode, ShadowCacheMode};
use super::trace_state::TraceState;
use crate::geometry::CompiledObject;
use crate::math::{leave, reflect, refract, Color, Ray, Vec3};
use crate::scene::{Material, Scene};

const DEFAULT_MATERIAL: Material = Material::DEFAULT;

pub struct Tracer<'a> {
    scene: &'a Scene,
    root: &'a CompiledObject,
    /// Where each light is (NFF lights are points) and its colour.
    lights: Vec<(Vec3, Color)>,
    /// Eye rays have depth 1; rays at this depth spawn no further rays.
    max_depth: u32,
    two_sided: bool,
    /// The SPD light and ambient intensity.
    intensity: f32,
    shadow_cache: ShadowCacheMode,
    occluders: Occluders<'a>,
    /// False in `RenderMode::NoShadows`: every light reaches every point
    /// that faces it. Fixed per render, so the branch predicts perfectly.
    shadows: bool,
}

impl<'a> Tracer<'a> {
    pub fn new(
        scene: &'a Scene,
        root: &'a CompiledObject,
        max_depth: u32,
        two_sided: bool,
        shadow_cache: ShadowCacheMode,
        mode: RenderMode,
    ) -> Self {
        Tracer {
            scene,
            root,
            // Quick keeps one light, at the intensity of the scene's count:
            // the others are switched off, not removed.
            lights: mode
                .lights(&scene.lights)
                .iter()
                .map(|l| (l.position().unwrap_or(Vec3::ZERO), l.color))
                .collect(),
            max_depth: mode.max_depth(max_depth).max(1),
            two_sided,
            intensity: scene.light_intensity(),
            shadow_cache,
            occluders: Occluders::new(scene, root),
            shadows: mode.shadows(),
        }
    }

    /// A render thread's state for this tracer: scratch and shadow caches.
    pub fn new_state(&self) -> TraceState {
        TraceState::new(self.shadow_cache, self.lights.len(), self.max_depth)
    }

    /// The colour seen along an eye ray (counted here).
    pub fn trace_eye_ray(&self, ray: &Ray, state: &mut TraceState) -> Color {
        state.scratch.counters.eye += 1;
        self.trace(ray, 1, RayTreeNode::EYE, state)
    }

    fn trace(&self, ray: &Ray, depth: u32, node: RayTreeNode, state: &mut TraceState) -> Color {
        let Some(hit) = self.root.nearest(ray, f32::INFINITY, &mut state.scratch) else {
            return self.scene.background;
        };
        let c = &mut state.scratch.counters;
        if depth == 1 {
            c.eye_hit += 1;
        }
        let s = self.root.geometry.surface(&hit, ray);
        // A primitive the scene gave no material (a hand-built tree) shades
        // as NFF's default, matte white.
        let m = self
            .scene
            .materials
            .get(s.material as usize)
            .unwrap_or(&DEFAULT_MATERIAL);
        let transmitter = m.is_transmitter();
        let entering = ray.dir.dot(s.geometric_normal) < 0.0;
        // One-sided opaque surfaces keep their outward normal; transmitters
        // and two-sided surfaces face the normal toward the incoming ray.
        let n = if !entering && (transmitter || self.two_sided) {
            -s.shading_normal
        } else {
            s.shading_normal
        };
        let p = s.point;
        let ng = s.geometric_normal;
        let view = -ray.dir;
        let i = self.intensity;

        let mut color = m.color * (m.kd * i);
        for (light_index, &(position, light_color)) in self.lights.iter().enumerate() {
            let to_light = position - p;
            let distance = to_light.length();
            let l = to_light / distance;
            let n_dot_l = n.dot(l);
            if n_dot_l <= 0.0 {
                continue;
            }
            if self.shadows {
                state.scratch.counters.shadow += 1;
                let origin = leave(p, ng, l);
                let shadow = Ray { origin, dir: l };
                // The light itself is at `distance`; nothing beyond blocks.
                let t_max = (position - origin).length();
                if state.shadow_cache.blocked(
                    light_index,
                    node,
                    &shadow,
                    t_max,
                    &self.occluders,
                    &mut state.scratch,
                ) {
                    state.scratch.counters.shadow_blocked += 1;
                    continue;
                }
            }
            let mut lit = m.color * (m.kd * n_dot_l);
            if m.ks > 0.0 {
                let r = n * (2.0 * n_dot_l) - l;
                let r_dot_v = r.dot(view);
                if r_dot_v > 0.0 {
                    lit += Vec3::splat(m.ks * r_dot_v.powf(m.shine));
                }
            }
            color += light_color * lit * i;
        }

        if depth >= self.max_depth || !(m.ks > 0.0 || transmitter) {
            return color;
        }
        let refracted = if transmitter {
            let eta = if entering { 1.0 / m.ior } else { m.ior };
            refract(ray.dir, n, eta)
        } else {
            None
        };
        let total_internal = transmitter && refracted.is_none();
        state.scratch.counters.total_internal += total_internal as u64;
        let reflect_weight = if total_internal {
            m.ks.max(m.transmittance)
        } else {
            m.ks
        };
        let dir = reflect(ray.dir, n).normalize();
        state.scratch.counters.reflect += 1;
        let bounced = Ray {
            origin: leave(p, ng, dir),
            dir,
        };
        color += self.trace(&bounced, depth + 1, node.reflected(), state) * reflect_weight;
        if let Some(dir) = refracted {
            let dir = dir.normalize();
            state.scratch.counters.refract += 1;
            let bent = Ray {
                origin: leave(p, ng, dir),
                dir,
            };
            color += self.trace(&bent, depth + 1, node.refracted(), state) * m.transmittance;
        }
        color
    }
}
