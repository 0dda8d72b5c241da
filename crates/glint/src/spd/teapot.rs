//! teapot (spd-generators.md §3.5): the Newell teapot, its 32 Bézier
//! patches each cut into n × n quads of two smooth-shaded triangles, on an
//! n × n checkerboard.
//!
//! Patches are evaluated in the power basis, [s³ s² s 1]·M·G·Mᵀ·[t³ t² t 1]ᵀ
//! with the Bézier basis matrix M, as the original does (§2.11): it is the
//! same surface as the Bernstein sum, and this order of operations gives the
//! reference files' last digits and the noise of normals that should be 0.

use glam::DVec3;

use super::common::{normalize, Emitter, Surface, View, SKY_BLUE};
use super::teapot_data::{PATCHES, VERTICES};
use super::Census;

const WHITE: Surface = Surface {
    color: [1.0, 1.0, 1.0],
    kd: 0.5,
    ks: 0.5,
    highlight_deg: 30.0,
    kt: 0.0,
    ior: 0.0,
};

const GREY: Surface = Surface {
    color: [0.5, 0.5, 0.5],
    ..WHITE
};

const TEAPOT: Surface = Surface {
    color: [1.0, 0.5, 0.1],
    kd: 0.75,
    ks: 0.25,
    highlight_deg: 37.0,
    kt: 0.0,
    ior: 0.0,
};

/// The cubic Bézier basis in power form.
const BEZIER: [[f64; 4]; 4] = [
    [-1.0, 3.0, -3.0, 1.0],
    [3.0, -6.0, 3.0, 0.0],
    [-3.0, 3.0, 0.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

type Mat4 = [[f64; 4]; 4];

/// One coordinate of a patch in power form, K = (M·G)·Mᵀ.
fn power_form(g: &Mat4) -> Mat4 {
    let m = &BEZIER;
    let mut mg = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            mg[r][c] =
                m[r][0] * g[0][c] + m[r][1] * g[1][c] + m[r][2] * g[2][c] + m[r][3] * g[3][c];
        }
    }
    let mut k = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            k[r][c] =
                mg[r][0] * m[c][0] + mg[r][1] * m[c][1] + mg[r][2] * m[c][2] + mg[r][3] * m[c][3];
        }
    }
    k
}

/// `s · K · t` for row and column parameter vectors.
fn bilinear(s: &[f64; 4], k: &Mat4, t: &[f64; 4]) -> f64 {
    let row = |c: usize| s[0] * k[0][c] + s[1] * k[1][c] + s[2] * k[2][c] + s[3] * k[3][c];
    row(0) * t[0] + row(1) * t[1] + row(2) * t[2] + row(3) * t[3]
}

fn powers(u: f64) -> [f64; 4] {
    [(u * u) * u, u * u, u, 1.0]
}

fn derivative_powers(u: f64) -> [f64; 4] {
    [(u * u) * 3.0, 2.0 * u, 1.0, 0.0]
}

/// A bicubic Bézier patch ready for evaluation.
struct BezierPatch {
    /// Power-form matrices of x, y and z.
    k: [Mat4; 3],
}

impl BezierPatch {
    fn new(indices: &[[u16; 4]; 4]) -> BezierPatch {
        let k = [0, 1, 2].map(|axis| {
            let g = indices.map(|row| row.map(|i| VERTICES[usize::from(i)][axis]));
            power_form(&g)
        });
        BezierPatch { k }
    }

    fn eval(&self, s: &[f64; 4], t: &[f64; 4]) -> DVec3 {
        DVec3::new(
            bilinear(s, &self.k[0], t),
            bilinear(s, &self.k[1], t),
            bilinear(s, &self.k[2], t),
        )
    }

    /// Position and unit normal (zero where the tangents are parallel).
    fn point(&self, s: f64, t: f64) -> (DVec3, DVec3) {
        let (ps, pt) = (powers(s), powers(t));
        let position = self.eval(&ps, &pt);
        let along_s = self.eval(&derivative_powers(s), &pt);
        let along_t = self.eval(&ps, &derivative_powers(t));
        (position, normalize(along_t.cross(along_s)))
    }
}

/// Writes one triangle of a patch, unless it has collapsed onto the Z axis.
/// A triangle with one vertex on the axis (the lid knob or the bottom
/// centre) gets the axis direction as that vertex's normal, where the patch
/// itself has none.
fn triangle(e: &mut Emitter, patch: &BezierPatch, params: [(f64, f64); 3]) {
    let mut positions = [DVec3::ZERO; 3];
    let mut normals = [DVec3::ZERO; 3];
    let mut on_axis = None;
    let mut count = 0;
    for (k, &(s, t)) in params.iter().enumerate() {
        (positions[k], normals[k]) = patch.point(s, t);
        if positions[k].x.abs() <= 0.0001 && positions[k].y.abs() <= 0.0001 {
            count += 1;
            on_axis = Some(k);
        }
    }
    if count >= 2 {
        return;
    }
    if let Some(k) = on_axis {
        // (0, 0, −1), not −Z: negating +Z would give −0 in x and y, which
        // the original does not write.
        normals[k] = if positions[k].z > 1.5 {
            DVec3::Z
        } else {
            DVec3::new(0.0, 0.0, -1.0)
        };
    }
    e.patch(positions, normals);
}

pub(crate) fn emit(e: &mut Emitter, size: u32) {
    e.background(SKY_BLUE);
    e.view(&View {
        from: DVec3::new(4.86, 7.2, 5.4),
        at: DVec3::ZERO,
        up: DVec3::Z,
        angle: 45.0,
        hither: 1.0,
        resolution: 512,
    });
    e.light(DVec3::new(-3.1, 9.8, 12.1));
    e.light(DVec3::new(11.3, 5.1, 8.8));

    let n = size as f64;
    let board = |k: u32| 4.0 * (2.0 * k as f64 / n - 1.0);
    for (surface, parity) in [(&WHITE, 1), (&GREY, 0)] {
        e.surface(surface);
        for a in 0..size {
            for b in 0..size {
                if (a + b) % 2 == parity {
                    let (x0, x1) = (board(a), board(a + 1));
                    let (y0, y1) = (board(b), board(b + 1));
                    e.polygon(&[
                        DVec3::new(x0, y0, 0.0),
                        DVec3::new(x1, y0, 0.0),
                        DVec3::new(x1, y1, 0.0),
                        DVec3::new(x0, y1, 0.0),
                    ]);
                }
            }
        }
    }

    e.surface(&TEAPOT);
    let param = |i: u32| i as f64 / n;
    for indices in &PATCHES {
        let patch = BezierPatch::new(indices);
        for i in 0..size {
            for j in 0..size {
                let q00 = (param(i), param(j));
                let q01 = (param(i), param(j + 1));
                let q11 = (param(i + 1), param(j + 1));
                let q10 = (param(i + 1), param(j));
                triangle(e, &patch, [q00, q01, q11]);
                triangle(e, &patch, [q11, q10, q00]);
            }
        }
    }
}

pub(crate) fn census(size: u32) -> Census {
    let n = u64::from(size);
    // The first triangle of the first row of each of the eight patches
    // that start at a point on the axis (lid top, bottom) collapses.
    Census {
        polygons: n * n,
        patches: 64 * n * n - 8 * n,
        ..Census::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_form_agrees_with_the_bernstein_sum() {
        let patch = BezierPatch::new(&PATCHES[5]);
        let bernstein = |u: f64| {
            let v = 1.0 - u;
            [v * v * v, 3.0 * u * v * v, 3.0 * u * u * v, u * u * u]
        };
        for (s, t) in [(0.0, 0.0), (0.3, 0.7), (1.0, 0.5)] {
            let (bs, bt) = (bernstein(s), bernstein(t));
            let mut want = DVec3::ZERO;
            for r in 0..4 {
                for c in 0..4 {
                    let v = VERTICES[usize::from(PATCHES[5][r][c])];
                    want += DVec3::from(v) * (bs[r] * bt[c]);
                }
            }
            assert!((patch.point(s, t).0 - want).length() < 1e-12);
        }
    }
}
