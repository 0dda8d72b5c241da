//! Blob (Rayshade `blob`, spec 11.2): the isosurface where the summed
//! density of metaballs equals a threshold, each ball contributing
//! `s·(1 − R²/r²)²` within its radius and nothing beyond. Along a ray,
//! R² is a quadratic in the distance, so between consecutive entries and
//! exits of the balls' spheres the density is one quartic: the intersection
//! walks those intervals in order and solves each with `polynomial`'s
//! quartic solver, as the spec says Rayshade does.
//!
//! Distances are measured from the point of the ray nearest the blob's
//! centre, in units of the blob's size, so that far-away rays keep their
//! digits (as for the torus). Each interval's quartic is summed afresh from
//! its balls, each expanded about the interval's start, which lies inside
//! every one of them: expanded about a point far away in its own units, a
//! small ball's terms would be huge and cancel, and adding and later
//! subtracting them (a running sum over the crossings) would leave that
//! error behind for its neighbours. The accepted root is polished against the density
//! summed ball by ball.

use super::polynomial::quartic_roots_within;
use super::primitive::{InsideTest, PrimHit, Primitive, SurfaceInteraction};
use crate::math::{Aabb, Ray, Vec3};
use glam::DVec3;

/// Rayshade's EPS: smaller strengths or radii make the blob degenerate.
const MIN_PARAMETER: f32 = 1e-5;

/// Blobs with at most this many balls sort their crossings in a stack
/// buffer; larger ones (rare) allocate.
const INLINE_BALLS: usize = 32;

/// Most blobs have a handful of balls: scratch for these many is a quarter
/// of the largest inline scratch to clear.
const SMALL_BALLS: usize = 8;

/// Roots this close outside an interval (in units of the blob's size) still
/// belong to it: the density and its slope are continuous across interval
/// ends, so rounding can put a root at an end on either side.
const END_SLACK: f64 = 1e-9;

/// How far below the threshold (relative) an interval's bound on the
/// density must lie for the interval to be passed over unsolved: far more
/// than the rounding of the bound and of the quartic's coefficients.
const PEAK_MARGIN: f64 = 1e-6;

/// One ball of a blob: density `strength·(1 − R²/radius²)²` at distance
/// R ≤ radius from `centre`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metaball {
    pub strength: f32,
    pub radius: f32,
    pub centre: Vec3,
}

/// The surface where the balls' summed density equals the threshold; the
/// solid is where it is greater.
#[derive(Clone, Debug, PartialEq)]
pub struct Blob {
    threshold: f32,
    balls: Vec<Metaball>,
    bounds: Aabb,
    /// Centre and radius of a sphere around every ball: the reference point
    /// and unit of length of the ray quartics.
    centre: DVec3,
    size: f64,
}

/// One ball met by the ray: inside it, `1 − R²/r² = a − w·(τ − mid)²`
/// along the ray, where `mid` is the point of the ray nearest its centre
/// and `w` is `1/r²` in the ray's units.
#[derive(Clone, Copy, Debug, Default)]
struct Met {
    strength: f64,
    a: f64,
    w: f64,
    mid: f64,
}

impl Met {
    /// Coefficients of the density `s·(1 − R²/r²)²` in `u = τ − at`,
    /// constant term first. With `at` inside the ball `w·(at − mid)² ≤ a`,
    /// so no term cancels.
    fn density_from(&self, at: f64) -> [f64; 5] {
        let e = at - self.mid;
        let (g0, g1, g2) = (self.a - self.w * e * e, -2.0 * self.w * e, -self.w);
        let s = self.strength;
        [
            s * g0 * g0,
            s * 2.0 * g0 * g1,
            s * (g1 * g1 + 2.0 * g0 * g2),
            s * 2.0 * g1 * g2,
            s * g2 * g2,
        ]
    }

    /// The ball's density at its largest over `[from, to]`: where the
    /// ray comes nearest its centre there.
    fn density_at_most_within(&self, from: f64, to: f64) -> f64 {
        let e = self.mid.clamp(from, to) - self.mid;
        let g = self.a - self.w * e * e;
        self.strength * g * g
    }
}

/// Where the ray enters or leaves ball `met` (an index into the met balls).
#[derive(Clone, Copy, Debug, Default)]
struct Crossing {
    tau: f64,
    met: u32,
    entering: bool,
}

/// Per-ray working space, two crossings per ball.
struct Scratch<'a> {
    met: &'a mut [Met],
    crossings: &'a mut [Crossing],
    inside: &'a mut [u32],
}

impl Blob {
    /// `None` without balls, with a strength or radius below Rayshade's EPS
    /// (so no subtracting balls), or with anything not finite. A threshold
    /// above what the balls can reach is accepted (that blob is empty), and
    /// so is one ≤ 0 (all space is inside: no surface either).
    pub fn new(threshold: f32, balls: Vec<Metaball>) -> Option<Blob> {
        if balls.is_empty() || !threshold.is_finite() || u32::try_from(balls.len()).is_err() {
            return None;
        }
        let valid = |b: &Metaball| {
            b.strength >= MIN_PARAMETER
                && b.radius >= MIN_PARAMETER
                && b.strength.is_finite()
                && b.radius.is_finite()
                && b.centre.is_finite()
        };
        if !balls.iter().all(valid) {
            return None;
        }
        let bounds = balls.iter().fold(Aabb::EMPTY, |acc, b| {
            acc.union(&Aabb::new(
                b.centre - Vec3::splat(b.radius),
                b.centre + Vec3::splat(b.radius),
            ))
        });
        if !(bounds.min.is_finite() && bounds.max.is_finite()) {
            return None;
        }
        let centre = bounds.centroid().as_dvec3();
        let size = balls.iter().fold(0.0f64, |m, b| {
            m.max((b.centre.as_dvec3() - centre).length() + b.radius as f64)
        });
        Some(Blob {
            threshold,
            balls,
            bounds,
            centre,
            size,
        })
    }

    pub fn threshold(&self) -> f32 {
        self.threshold
    }

    pub fn balls(&self) -> &[Metaball] {
        &self.balls
    }

    /// The total density at `p` and minus its gradient (the unnormalised
    /// outward normal).
    fn density_at(&self, p: DVec3) -> (f64, DVec3) {
        self.balls.iter().fold((0.0, DVec3::ZERO), |(f, n), b| {
            let q = p - b.centre.as_dvec3();
            let rr = (b.radius as f64).powi(2);
            let g = 1.0 - q.length_squared() / rr;
            if g <= 0.0 {
                return (f, n);
            }
            let s = b.strength as f64;
            (f + s * g * g, n + q * (4.0 * s * g / rr))
        })
    }

    /// `ball` along the ray `base + τ·size·dir` (unit `dir`) with the
    /// distances `τ` where the ray enters and leaves it; `None` if the ray
    /// misses it.
    fn meet(&self, ball: &Metaball, base: DVec3, dir: DVec3) -> Option<(Met, f64, f64)> {
        let c = (ball.centre.as_dvec3() - base) / self.size;
        let rr = (ball.radius as f64 / self.size).powi(2);
        let mid = c.dot(dir);
        let off = (c - dir * mid).length_squared();
        let crosses = off < rr;
        if !crosses {
            return None;
        }
        let met = Met {
            strength: ball.strength as f64,
            a: 1.0 - off / rr,
            w: 1.0 / rr,
            mid,
        };
        let half = (rr - off).sqrt();
        Some((met, mid - half, mid + half))
    }

    /// `first_root` with scratch for up to `N` balls (and `C = 2N`
    /// crossings) on the stack.
    fn first_root_inline<const N: usize, const C: usize>(
        &self,
        base: DVec3,
        dir: DVec3,
        lo: f64,
        hi: f64,
    ) -> Option<f64> {
        let mut met = [Met::default(); N];
        let mut crossings = [Crossing::default(); C];
        let mut inside = [0u32; N];
        let scratch = Scratch {
            met: &mut met,
            crossings: &mut crossings,
            inside: &mut inside,
        };
        self.first_root(scratch, base, dir, lo, hi)
    }

    /// The first `τ` in `(lo, hi)` where the density along
    /// `base + τ·size·dir` crosses the threshold.
    fn first_root(
        &self,
        scratch: Scratch<'_>,
        base: DVec3,
        dir: DVec3,
        lo: f64,
        hi: f64,
    ) -> Option<f64> {
        let Scratch {
            met,
            crossings,
            inside,
        } = scratch;
        let mut n_met = 0usize;
        let mut n_crossings = 0usize;
        for ball in &self.balls {
            let Some((m, enter, leave)) = self.meet(ball, base, dir) else {
                continue;
            };
            // Balls wholly behind the origin or beyond t_max change nothing
            // in between.
            if leave <= lo || enter >= hi {
                continue;
            }
            let (Some(slot), Ok(index)) = (met.get_mut(n_met), u32::try_from(n_met)) else {
                break;
            };
            *slot = m;
            n_met += 1;
            for (tau, entering) in [(enter, true), (leave, false)] {
                if let Some(slot) = crossings.get_mut(n_crossings) {
                    *slot = Crossing {
                        tau,
                        met: index,
                        entering,
                    };
                    n_crossings += 1;
                }
            }
        }
        let met = met.get(..n_met)?;
        let crossings = crossings.get_mut(..n_crossings)?;
        crossings.sort_unstable_by(|a, b| a.tau.total_cmp(&b.tau));

        let threshold = self.threshold as f64;
        let mut n_inside = 0usize;
        for (k, at) in crossings.iter().enumerate() {
            if at.tau >= hi {
                break;
            }
            if at.entering {
                if let Some(slot) = inside.get_mut(n_inside) {
                    *slot = at.met;
                    n_inside += 1;
                }
            } else if let Some(pos) = inside.iter().take(n_inside).position(|&m| m == at.met) {
                n_inside -= 1;
                inside.swap(pos, n_inside);
            }
            let Some(next) = crossings.get(k + 1) else {
                break;
            };
            let (start, end) = (at.tau, next.tau);
            let open = start.max(lo) < end.min(hi);
            if n_inside == 0 || !open {
                continue;
            }
            let mut density = [0.0f64; 5];
            let mut reach = 0.0;
            let mut peak = 0.0;
            let (from, to) = (start - END_SLACK, end + END_SLACK);
            for m in inside
                .iter()
                .take(n_inside)
                .filter_map(|&i| met.get(i as usize))
            {
                for (sum, c) in density.iter_mut().zip(m.density_from(start)) {
                    *sum += c;
                }
                reach += m.strength;
                peak += m.density_at_most_within(from, to);
            }
            // Each ball gives at most its strength.
            if reach < threshold {
                continue;
            }
            // Nor can the density pass the threshold where each ball's
            // share, at its largest over the interval (nearest the ball's
            // centre), sums to less: then there is no root, and no quartic
            // to solve (most rays that miss the surface pass such
            // intervals only). The margin keeps every interval whose
            // quartic could, by rounding, report a root.
            if peak < threshold * (1.0 - PEAK_MARGIN) {
                continue;
            }
            let [c0, c1, c2, c3, c4] = density;
            let width = end - start;
            let roots = quartic_roots_within(
                c4,
                c3,
                c2,
                c1,
                c0 - threshold,
                -END_SLACK,
                width + END_SLACK,
            );
            let found = roots
                .iter()
                .filter(|&u| u >= -END_SLACK && u <= width + END_SLACK)
                .map(|u| start + u)
                .find(|&x| x > lo && x < hi);
            if let Some(x) = found {
                return Some(self.polish(base, dir, x, start - END_SLACK, end + END_SLACK));
            }
        }
        None
    }

    /// Newton's method on the density summed ball by ball, which has none of
    /// the cancellation of the interval's quartic, kept inside the interval
    /// and to steps that bring the density closer to the threshold.
    fn polish(&self, base: DVec3, dir: DVec3, x: f64, start: f64, end: f64) -> f64 {
        let threshold = self.threshold as f64;
        let at = |x: f64| {
            let (f, out) = self.density_at(base + dir * (x * self.size));
            (f - threshold, -out.dot(dir) * self.size)
        };
        let mut x = x;
        let (mut f, mut df) = at(x);
        for _ in 0..4 {
            if f == 0.0 || df == 0.0 {
                break;
            }
            let next = x - f / df;
            if !(next >= start && next <= end) || next == x {
                break;
            }
            let (f_next, df_next) = at(next);
            if f_next.abs() >= f.abs() {
                break;
            }
            (x, f, df) = (next, f_next, df_next);
        }
        x
    }
}

impl Primitive for Blob {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<PrimHit> {
        // With a threshold ≤ 0 every point is inside: no surface.
        let searchable = t_max > 0.0 && self.threshold > 0.0;
        if !searchable {
            return None;
        }
        let dir = ray.dir.as_dvec3().try_normalize()?;
        let origin = ray.origin.as_dvec3();
        let shift = (self.centre - origin).dot(dir);
        let base = origin + dir * shift;
        let in_reach = (base - self.centre).length() <= self.size;
        if !in_reach {
            return None;
        }
        let lo = -shift / self.size;
        let hi = (t_max as f64 - shift) / self.size;
        let n = self.balls.len();
        // Scratch on the stack, no larger than the blob needs: it is
        // zeroed on every call.
        let tau = if n <= SMALL_BALLS {
            self.first_root_inline::<SMALL_BALLS, { 2 * SMALL_BALLS }>(base, dir, lo, hi)
        } else if n <= INLINE_BALLS {
            self.first_root_inline::<INLINE_BALLS, { 2 * INLINE_BALLS }>(base, dir, lo, hi)
        } else {
            let mut met = vec![Met::default(); n];
            let mut crossings = vec![Crossing::default(); 2 * n];
            let mut inside = vec![0u32; n];
            let scratch = Scratch {
                met: &mut met,
                crossings: &mut crossings,
                inside: &mut inside,
            };
            self.first_root(scratch, base, dir, lo, hi)
        }?;
        let t = (shift + tau * self.size) as f32;
        (t > 0.0 && t < t_max).then(|| PrimHit::at(t))
    }

    fn surface(&self, ray: &Ray, hit: &PrimHit) -> SurfaceInteraction {
        let dir = ray.dir.as_dvec3();
        let p = ray.origin.as_dvec3() + dir * hit.t as f64;
        let (f, out) = self.density_at(p);
        let len = out.length();
        let sloped = len > 0.0;
        if !sloped {
            // Only at a point of no slope (never on a surface the ray
            // crosses): face the ray.
            return SurfaceInteraction::flat(p.as_vec3(), -ray.dir);
        }
        let n = out / len;
        // One Newton step along the normal onto the surface, where it is
        // small (the gradient's length is the density's slope there).
        let step = (f - self.threshold as f64) / len;
        let point = if step.abs() < 1e-3 * self.size {
            p + n * step
        } else {
            p
        };
        SurfaceInteraction::flat(point.as_vec3(), n.as_vec3())
    }

    fn is_closed(&self) -> bool {
        true
    }

    fn inside_test(&self) -> InsideTest {
        InsideTest::Normal
    }
}

#[cfg(test)]
#[path = "blob_tests.rs"]
mod tests;
