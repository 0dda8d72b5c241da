//! The sums Rayshade builds on its noise (`spec/rayshade-noise.md` §8):
//! Chaos, Turbulence, fBm, VfBm, Wrinkled, Windy and Marble, and the ω of
//! the H-parameter textures (§8.8). Points and weights of each octave are
//! formed by repeated multiplication and every sum starts at +0, as the
//! spec requires for bit-exact values.

use glam::DVec3;

use super::noise::{dnoise, noise};

/// Rayshade's `EPSILON` (the double nearest 10⁻⁵).
pub const EPSILON: f64 = 0.00001;

/// ω = pow(λ, −0.5·β) with β = 1 + 2H (§8.8); returns (β, ω).
pub fn omega(h: f64, lambda: f64) -> (f64, f64) {
    let beta = 1.0 + 2.0 * h;
    (beta, lambda.powf(-0.5 * beta))
}

/// Σ 2⁻ᵏ Noise(2ᵏ p), k < n (§8.1).
pub fn chaos(p: DVec3, octaves: u32) -> f64 {
    let (mut t, mut s, mut q) = (0.0, 1.0, p);
    for _ in 0..octaves {
        t += noise(q) * s;
        s *= 0.5;
        q *= 2.0;
    }
    t
}

/// Chaos with the absolute value of each octave (Rayshade's `PAChaos`).
pub fn turbulence(p: DVec3, octaves: u32) -> f64 {
    let (mut t, mut s, mut q) = (0.0, 1.0, p);
    for _ in 0..octaves {
        t += (noise(q) * s).abs();
        s *= 0.5;
        q *= 2.0;
    }
    t
}

/// Σ ωᵏ Noise(λᵏ p), k < n (§8.3).
pub fn fbm(p: DVec3, omega: f64, lambda: f64, octaves: u32) -> f64 {
    let (mut a, mut o, mut q) = (0.0, 1.0, p);
    for _ in 0..octaves {
        a += o * noise(q);
        q *= lambda;
        o *= omega;
    }
    a
}

/// The DNoise sum of fBm, stopping once ωᵏ < EPSILON (§8.4).
pub fn vfbm(p: DVec3, omega: f64, lambda: f64, octaves: u32) -> DVec3 {
    let (mut a, mut o, mut q) = (DVec3::ZERO, 1.0, p);
    for _ in 0..octaves {
        let d = dnoise(q);
        a += DVec3::new(o * d.x, o * d.y, o * d.z);
        o *= omega;
        if o < EPSILON {
            break;
        }
        q *= lambda;
    }
    a
}

/// Σ ωᵏ DNoise(λᵏ p) (§8.5), used by no texture.
pub fn wrinkled(p: DVec3, lambda: f64, omega: f64, octaves: u32) -> DVec3 {
    let (mut r, mut s, mut q) = (DVec3::ZERO, 1.0, p);
    for _ in 0..octaves {
        let d = dnoise(q);
        q *= lambda;
        r += d * s;
        s *= omega;
    }
    r
}

/// The parameters of `windy` that shape its ripples (§8.6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindyParams {
    pub windscale: f64,
    pub chaoscale: f64,
    pub bumpscale: f64,
    pub octaves: u32,
    pub tscale: f64,
    pub hscale: f64,
    pub offset: f64,
}

/// Rayshade's `Windy` (§8.6).
pub fn windy(p: DVec3, w: &WindyParams) -> DVec3 {
    let q = p * w.windscale;
    let wind = if w.chaoscale != 0.0 {
        w.chaoscale * chaos(q, 7)
    } else {
        1.0
    };
    let mut b = dnoise(p) * w.bumpscale;
    let (mut f, mut a) = (1.0, wind);
    for _ in 0..w.octaves {
        f *= w.tscale;
        let d = dnoise(DVec3::new(f * p.x, f * p.y, f * p.z));
        b += DVec3::new(a * d.x, a * d.y, a * d.z);
        a *= w.hscale;
    }
    b * (wind + w.offset)
}

/// Rayshade's `Marble` (§8.7), in [0, 1].
pub fn marble(p: DVec3) -> f64 {
    let c = chaos(p, 6);
    let u = (8.0 * c + 7.0 * p.z).sin() + 1.0;
    (0.5 * u).powf(0.77)
}

// The vectors are the spec's points and its `%.17g` values as printed
// (each reads back as the exact double), not constants to be named.
#[cfg(test)]
#[allow(clippy::excessive_precision, clippy::approx_constant)]
mod tests {
    use super::*;

    /// §12, first table: p, Noise, DNoise x y z, Chaos(p, 4).
    #[rustfmt::skip]
    const VECTORS: [[f64; 8]; 24] = [
        [0.0, 0.0, 0.0, -0.0339202880859375, -0.0339202880859375, -0.0859375, 0.423065185546875, -0.063600540161132812],
        [1.0, 2.0, 3.0, 0.105377197265625, 0.105377197265625, 0.4680633544921875, 0.003265380859375, 0.31715583801269531],
        [-1.0, -2.0, -3.0, 0.1446533203125, 0.1446533203125, 0.1274871826171875, -0.2137298583984375, 0.051700592041015625],
        [-13.0, 17.0, -19.0, -0.1662750244140625, -0.1662750244140625, -0.38323974609375, -0.4854583740234375, -0.17846298217773438],
        [0.5, 0.5, 0.5, 0.2163848876953125, 0.2163848876953125, 0.11994361877441406, 0.33118438720703125, 0.31639480590820312],
        [-0.5, -0.5, -0.5, 0.064884185791015625, 0.064884185791015625, -0.002315521240234375, 0.032743453979492188, 0.19130706787109375],
        [0.1, 0.2, 0.3, 0.08185690310032534, 0.081856903100325354, -0.17903191908892022, 0.40278780805571485, 0.17693088229581297],
        [-0.1, -0.2, -0.3, -0.23636433784953959, -0.23636433784953959, 0.065578464664970845, 0.06089652932648152, -0.12898554686128821],
        [0.25, 0.75, -0.25, 0.14625919004902244, 0.14625919004902244, -0.15325889713130891, -0.027514163637533784, 0.247236134018749],
        [1.5, -2.5, 3.5, 0.17796707153320312, 0.17796707153320312, 0.093973159790039062, -0.29285430908203125, 0.31612968444824219],
        [0.123, 4.56, -7.89, 0.14355732919764877, 0.14355732919764877, -0.17397876951372471, 0.26732548510635346, 0.18619367494103961],
        [3.14159, 2.71828, 1.41421, 0.0069940316929704288, 0.0069940316929704332, 0.13907082518169639, 0.080593037441098234, 0.029807137612381514],
        [-3.14159, -2.71828, -1.41421, -0.094314843905526455, -0.094314843905526455, 0.25034509245173669, -0.0082691691418879387, 0.22488916584024488],
        [1e-9, -1e-9, 1e-9, -0.033920287758999024, -0.033920287758999024, -0.085937501670631633, 0.42306518809667537, -0.063600538903327897],
        [0.999999, 1.000001, -0.999999, -0.41281068220834438, -0.41281068220834438, -0.099137323310787617, 0.10537684445016639, -0.30193959012253685],
        [7.0000001, -7.0000001, 0.5, -0.12995917639826149, -0.12995917639826157, -0.30017853711551057, -0.16427610804892012, 0.042251590838591535],
        [10000.0, 10000.0, 10000.0, -0.3784637451171875, -0.3784637451171875, 0.410491943359375, 0.36846923828125, -0.601806640625],
        [-10000.0, -10000.0, -10000.0, 0.0930938720703125, 0.0930938720703125, -0.430267333984375, -0.1767578125, 0.096364974975585938],
        [12345.678, -23456.789, 34567.891, 0.15433525057282652, 0.15433525057282652, -0.30660896891388206, 0.078061698007947683, 0.23488723760532737],
        [65536.3, -65536.3, 131072.7, -0.032429081042268104, -0.032429081042268104, -0.27551711629444875, 0.288430325711867, 0.07604783098282053],
        [999999.5, -999999.5, 0.5, 0.082208633422851562, 0.082208633422851562, 0.041927337646484375, -0.48262214660644531, -0.068075180053710938],
        [3000000.0, -200000.0, 1500000.0, -0.0118408203125, -0.0118408203125, -0.4909820556640625, -0.3266754150390625, 0.23919868469238281],
        [-1000000.5, 0.5, 0.5, 0.172027587890625, 0.172027587890625, 0.39566802978515625, 0.2763671875, 0.369659423828125],
        [-1500000.25, -1000001.75, -2000000.125, 1.4743695685174316, 1.4743695685174316, -1.9311593060701853, 1.5968041493033525, 2.3996773192193359],
    ];

    /// §12, second table: vector number, T4, F1, F2, V.x, V.z, M.
    #[rustfmt::skip]
    const SUMS: [(usize, [f64; 6]); 8] = [
        (1, [0.063600540161132812, -0.066780567169189453, -0.051061176972680145, -0.034262882995605468, 0.42733814392089842, 0.33900768759140892]),
        (5, [0.31639480590820312, 0.31428289413452148, 0.24203373178093582, 0.21818431243896486, 0.33156709289550784, 0.46230963241065837]),
        (7, [0.19729429382390154, 0.19674613667146879, 0.11015568197178437, 0.082924057030989429, 0.40278730604155466, 0.33986293514326338]),
        (10, [0.50536155700683594, 0.34256315231323242, 0.20825429134443635, 0.18154410400390625, -0.2892996139526367, 0.94536491033115999]),
        (12, [0.2879658327732158, 0.014851162838671975, -0.013839715082594907, 0.0096790466290582501, 0.077057926238956576, 0.31204848704877614]),
        (15, [0.67040745800296797, -0.32895483001222192, -0.37807321006117411, -0.41260222610556779, 0.10149018769566376, 0.67713121286692035]),
        (17, [0.6513671875, -0.6177978515625, -0.31421078917888501, -0.38228838653564451, 0.36711072540283202, 0.74504418685735463]),
        (19, [0.46169007081734137, 0.24478361850227953, 0.19421628004286412, 0.15871311975340516, 0.077884044362526383, 0.206102000555835]),
    ];

    fn point(v: &[f64; 8]) -> DVec3 {
        DVec3::new(v[0], v[1], v[2])
    }

    #[test]
    fn noise_dnoise_and_chaos_equal_rayshades_test_vectors_exactly() {
        for (k, v) in VECTORS.iter().enumerate() {
            let p = point(v);
            assert_eq!(
                noise(p).to_bits(),
                v[3].to_bits(),
                "Noise, vector {}",
                k + 1
            );
            let d = dnoise(p);
            assert_eq!(
                [d.x, d.y, d.z],
                [v[4], v[5], v[6]],
                "DNoise, vector {}",
                k + 1
            );
            assert_eq!(chaos(p, 4), v[7], "Chaos, vector {}", k + 1);
        }
    }

    #[test]
    fn dnoise_x_differs_from_noise_where_the_spec_says() {
        // Vectors 12 and 16: the corner orders differ in the last bits.
        for k in [12, 16] {
            let p = point(&VECTORS[k - 1]);
            assert_ne!(noise(p), dnoise(p).x);
        }
    }

    #[test]
    fn the_sums_equal_rayshades_test_vectors_exactly() {
        let (_, w1) = omega(0.5, 2.0);
        let (_, w2) = omega(0.8, 2.3);
        let (_, w3) = omega(1.5, 10.0);
        assert_eq!(w1, 0.5);
        assert_eq!(w2, 0.33865213130237448);
        assert_eq!(w3, 0.01);
        for (k, want) in SUMS {
            let p = point(&VECTORS[k - 1]);
            let v = vfbm(p, w3, 10.0, 6);
            let got = [
                turbulence(p, 4),
                fbm(p, w1, 2.0, 6),
                fbm(p, w2, 2.3, 5),
                v.x,
                v.z,
                marble(p),
            ];
            assert_eq!(got, want, "vector {k}");
        }
    }

    #[test]
    fn zero_octaves_give_zero() {
        let p = DVec3::new(0.3, 0.1, 0.7);
        assert_eq!(chaos(p, 0), 0.0);
        assert_eq!(fbm(p, 0.5, 2.0, 0), 0.0);
        assert_eq!(vfbm(p, 0.5, 2.0, 0), DVec3::ZERO);
        let w = WindyParams {
            windscale: 0.7,
            chaoscale: 0.0,
            bumpscale: 0.2,
            octaves: 0,
            tscale: 2.2,
            hscale: 0.6,
            offset: 0.25,
        };
        // n = 0: bumpscale·DNoise(p)·(W + offset) with W = 1.
        assert_eq!(windy(p, &w), dnoise(p) * 0.2 * 1.25);
    }
}
