//! Rayshade 4.0's lattice noise, bit for bit (`spec/rayshade-noise.md`
//! §§1–7): a 4096-entry hash permutation shuffled by `drand48` seeded with
//! 1, a 267-entry value table built from CRC-16/ARC checksums, and the
//! scalar `noise` and vector `dnoise` that blend value-plus-gradient
//! corners with smoothstep weights. Everything is binary64 with every
//! operation rounded separately, in the order the spec fixes (no `mul_add`
//! anywhere), so the values equal Rayshade's on any IEEE-754 machine.

use std::sync::OnceLock;

use glam::DVec3;

const TABLE: usize = 4096;
const VALUES: usize = 267;

struct Tables {
    perm: [u16; TABLE],
    values: [f64; VALUES],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| Tables {
        perm: permutation(),
        values: value_table(),
    })
}

/// `drand48` (§2): a 48-bit linear congruential generator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drand48 {
    state: u64,
}

impl Drand48 {
    const MASK: u64 = (1 << 48) - 1;

    /// `srand48(seed)`.
    pub fn new(seed: u32) -> Drand48 {
        Drand48 {
            state: ((seed as u64) << 16) | 0x330E,
        }
    }

    /// A generator in state `state` (mod 2⁴⁸), for tests that need a
    /// particular next number.
    #[cfg(test)]
    pub(crate) fn with_state(state: u64) -> Drand48 {
        Drand48 {
            state: state & Self::MASK,
        }
    }

    /// Advances, then returns the new state as X·2⁻⁴⁸.
    pub fn next_state(&mut self) -> u64 {
        self.state = (self.state.wrapping_mul(0x5DEE_CE66D).wrapping_add(0xB)) & Self::MASK;
        self.state
    }

    pub fn next_f64(&mut self) -> f64 {
        self.next_state() as f64 / (1u64 << 48) as f64
    }
}

/// §3: not Fisher–Yates: every step swaps with any entry of the table.
fn permutation() -> [u16; TABLE] {
    let mut p = [0u16; TABLE];
    for (i, e) in p.iter_mut().enumerate() {
        *e = i as u16;
    }
    let mut rng = Drand48::new(1);
    for i in (1..TABLE).rev() {
        let j = (rng.next_state() >> 36) as usize;
        p.swap(i, j);
    }
    p
}

/// CRC-16/ARC, bitwise (reflected 0x8005, init 0, no final XOR).
pub fn crc16(bytes: &[u8]) -> u16 {
    let mut crc: u16 = 0;
    for &b in bytes {
        crc ^= b as u16;
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xA001
            } else {
                crc >> 1
            };
        }
    }
    crc
}

/// §4: the CRC of three little-endian copies of i·0.12345, scaled to
/// [−1, 1).
fn value_table() -> [f64; VALUES] {
    let mut v = [0.0; VALUES];
    for (i, e) in v.iter_mut().enumerate() {
        let d = i as f64 * 0.12345;
        let b = d.to_le_bytes();
        let mut bytes = [0u8; 24];
        for k in 0..3 {
            bytes[8 * k..8 * k + 8].copy_from_slice(&b);
        }
        *e = crc16(&bytes) as f64 * (1.0 / 32768.0) - 1.0;
    }
    v
}

/// §5: the lattice hash, reduced to the 8 bits the noise uses, as the
/// spec writes it (`cell` shares its inner lookups between corners).
#[cfg(test)]
fn hash(t: &Tables, a: i32, b: i32, c: i32) -> usize {
    let p = &t.perm;
    let h =
        p[(p[(p[(a & 4095) as usize] as i32 ^ (b & 4095)) as usize] as i32 ^ (c & 4095)) as usize];
    (h & 255) as usize
}

/// One axis of §6 steps 1–4: the two lattice neighbours, the offsets from
/// each, and the weights (lower, upper).
#[derive(Clone, Copy)]
struct Axis {
    cell: [i32; 2],
    offset: [f64; 2],
    weight: [f64; 2],
}

#[inline]
fn axis(x: f64) -> Axis {
    let shifted = x + 1_000_000.0;
    // `as` saturates (and maps NaN to 0) where C is undefined: garbage
    // values out of the domain, never a crash (§10).
    let i = shifted as i32;
    let i1 = i.wrapping_add(1);
    let f = shifted - i as f64;
    let g = shifted - i1 as f64;
    let u = f * f;
    let v = 3.0 - 2.0 * f;
    let s = u * v;
    Axis {
        cell: [i, i1],
        offset: [f, g],
        weight: [1.0 - s, s],
    }
}

/// A corner (cx, cy, cz), each 0 (lower) or 1 (upper).
type Corner = [usize; 3];

const DNOISE_ORDER: [Corner; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 1, 1],
    [1, 1, 1],
    [1, 0, 1],
    [0, 0, 1],
];

/// The eight corners of a lattice cell: hash, weight and offsets, indexed
/// [cx][cy][cz]. The hash of §5 nests three lookups, so the two x lookups
/// and four xy lookups are shared by the corners that have them, 14
/// lookups instead of 24; the weight keeps its product order (x·y)·z.
struct Cell {
    hash: [[[usize; 2]; 2]; 2],
    weight: [[[f64; 2]; 2]; 2],
    offset: [[f64; 2]; 3],
}

#[inline(always)]
fn cell(t: &Tables, p: DVec3) -> Cell {
    let [x, y, z] = [axis(p.x), axis(p.y), axis(p.z)];
    let perm = &t.perm;
    // Entries of the permutation are below 4096: masking them again
    // changes nothing and lets the lookups go unchecked.
    let at = |i: i32| perm[(i & 4095) as usize] as i32;
    let mut hash = [[[0; 2]; 2]; 2];
    let mut weight = [[[0.0; 2]; 2]; 2];
    for i in 0..2 {
        let px = at(x.cell[i]);
        for j in 0..2 {
            let pxy = at(px ^ (y.cell[j] & 4095));
            let wxy = x.weight[i] * y.weight[j];
            for k in 0..2 {
                hash[i][j][k] = (at(pxy ^ (z.cell[k] & 4095)) & 255) as usize;
                weight[i][j][k] = wxy * z.weight[k];
            }
        }
    }
    Cell {
        hash,
        weight,
        offset: [x.offset, y.offset, z.offset],
    }
}

#[inline(always)]
fn term(v: &[f64; VALUES], base: usize, w: f64, d: [f64; 3]) -> f64 {
    w * (((v[base] * 0.5 + v[base + 1] * d[0]) + v[base + 2] * d[1]) + v[base + 3] * d[2])
}

/// Rayshade's `Noise3` (§6): the corners summed x fastest, then y, then z.
pub fn noise(p: DVec3) -> f64 {
    let t = tables();
    let c = cell(t, p);
    let o = &c.offset;
    let mut sum = 0.0;
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..2 {
                let x = term(
                    &t.values,
                    c.hash[i][j][k],
                    c.weight[i][j][k],
                    [o[0][i], o[1][j], o[2][k]],
                );
                sum = if i + j + k == 0 { x } else { sum + x };
            }
        }
    }
    sum
}

/// Rayshade's `DNoise3` (§7): three sums, over the table from h, h + 4
/// and h + 8, in their own corner order.
pub fn dnoise(p: DVec3) -> DVec3 {
    let t = tables();
    let c = cell(t, p);
    let o = &c.offset;
    let mut sum = [0.0; 3];
    for (k, &[i, j, l]) in DNOISE_ORDER.iter().enumerate() {
        let (h, w, d) = (
            c.hash[i][j][l],
            c.weight[i][j][l],
            [o[0][i], o[1][j], o[2][l]],
        );
        for (axis, s) in sum.iter_mut().enumerate() {
            let x = term(&t.values, h + 4 * axis, w, d);
            *s = if k == 0 { x } else { *s + x };
        }
    }
    DVec3::new(sum[0], sum[1], sum[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drand48_matches_the_spec_check_values() {
        let mut r = Drand48::new(1);
        assert_eq!(r.next_state(), 0x0AA8_4949_5101);
        assert_eq!(r.next_state(), 0x7459_9DEA_6378);
        let mut r = Drand48::new(1);
        assert_eq!(r.next_f64(), 0.041630344771878214);
        assert_eq!(r.next_f64(), 0.45449244472862915);
        assert_eq!(r.next_f64(), 0.8348172181669149);
        let mut r = Drand48::new(1);
        let last = (0..4096).map(|_| r.next_f64()).last();
        assert_eq!(last, Some(0.23937073262919029));
    }

    #[test]
    fn the_permutation_matches_the_spec() {
        let p = &tables().perm;
        let head = [
            2682, 395, 1334, 1921, 537, 217, 1855, 1283, 605, 1305, 3607, 3664, 795, 1388, 1546,
            2346,
        ];
        let tail = [
            3888, 3127, 262, 2722, 3433, 1438, 3183, 3583, 1580, 45, 7, 3848, 1376, 3980, 1861, 170,
        ];
        assert_eq!(p[..16], head);
        assert_eq!(p[4080..], tail);
        let sum: u64 = p
            .iter()
            .enumerate()
            .map(|(i, &x)| i as u64 * x as u64)
            .sum();
        assert_eq!(sum, 17677383943);
    }

    #[test]
    fn the_crc_and_value_table_match_the_spec() {
        assert_eq!(crc16(b"123456789"), 0xBB3D);
        assert_eq!(crc16(&[0; 24]), 0);
        let v = &tables().values;
        assert_eq!(v[0], -1.0);
        assert_eq!(v[1], -0.20843505859375);
        assert_eq!(v[2], -0.332550048828125);
        assert_eq!(v[3], 0.859344482421875);
        // Appendix A: the CRCs sum to 8627911, and V = crc·2⁻¹⁵ − 1 exactly.
        let crcs: f64 = v.iter().map(|x| (x + 1.0) * 32768.0).sum();
        assert_eq!(crcs, 8627911.0);
        assert_eq!((v[266] + 1.0) * 32768.0, 7960.0);
    }

    #[test]
    fn shared_lookups_give_each_corner_its_hash() {
        let t = tables();
        for p in [
            DVec3::new(0.5, -2.25, 7.0),
            DVec3::new(-4095.5, 4096.25, 1e5),
            DVec3::new(-1e6, 3.0, -0.1),
        ] {
            let c = cell(t, p);
            let a = [axis(p.x), axis(p.y), axis(p.z)];
            for i in 0..2 {
                for j in 0..2 {
                    for k in 0..2 {
                        let h = hash(t, a[0].cell[i], a[1].cell[j], a[2].cell[k]);
                        assert_eq!(c.hash[i][j][k], h, "{p} corner {i}{j}{k}");
                    }
                }
            }
        }
    }

    #[test]
    fn out_of_domain_points_do_not_panic() {
        for x in [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            3e9,
            -3e9,
            2146483647.5,
        ] {
            let p = DVec3::new(x, 0.5, x);
            let _ = noise(p);
            let _ = dnoise(p);
        }
    }
}
