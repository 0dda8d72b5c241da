//! Real roots of quadratics, cubics and quartics in `f64`, for the
//! primitives whose ray equation is a polynomial (torus, blob). Each degree
//! has a closed form: the cancellation-free quadratic formula (Numerical
//! Recipes §5.6), Cardano's formula or Viète's trigonometric form for the
//! depressed cubic, and Ferrari's method for the quartic, which splits the
//! depressed quartic into two quadratics through the largest root of its
//! resolvent cubic. Closed forms lose digits near multiple roots and when
//! the roots are spread over many magnitudes, so every root is then polished
//! by Newton's method on the polynomial as given; the result is the distinct
//! real roots in ascending order.
//!
//! Coefficients run from the highest power down:
//! `a·x⁴ + b·x³ + c·x² + d·x + e`. A leading coefficient that is zero drops the degree; so does, for
//! cubics and quartics, one negligible beside the others (its root lies
//! beyond ~10¹⁴ times the others' scale, and is not reported).

/// A leading coefficient is negligible when its term, at the scale of the
/// other roots, is this small beside the next one: its own root then lies
/// beyond ~10¹⁴ times the others, far outside any range a caller searches,
/// and normalising by it would swamp the other roots.
const NEGLIGIBLE_LEAD: f64 = 1e-14;

/// Discriminants this far below zero (relative to the size of their terms)
/// are rounding noise around a double root, not a complex pair.
const DOUBLE_ROOT_SLACK: f64 = 1e-12;

/// Roots closer than this (relative) after polishing are one multiple root.
const SAME_ROOT: f64 = 1e-9;

/// Newton steps are cheap next to a closed form; a few suffice from its
/// estimates (the limit only matters near multiple roots, where Newton is
/// slow).
const POLISH_STEPS: usize = 8;

/// A Newton step this small (relative) ends the polishing.
const CONVERGED: f64 = 1e-12;

/// Up to four real roots, ascending, held inline so that solving allocates
/// nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Roots {
    values: [f64; 4],
    len: usize,
}

impl Roots {
    pub fn as_slice(&self) -> &[f64] {
        self.values.get(..self.len).unwrap_or(&[])
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn iter(&self) -> impl Iterator<Item = f64> + '_ {
        self.as_slice().iter().copied()
    }

    fn push(&mut self, x: f64) {
        if x.is_finite() {
            if let Some(slot) = self.values.get_mut(self.len) {
                *slot = x;
                self.len += 1;
            }
        }
    }
}

/// Real roots of `a·x² + b·x + c`.
pub fn quadratic_roots(a: f64, b: f64, c: f64) -> Roots {
    let coeffs = [a, b, c];
    if !all_finite(&coeffs) {
        return Roots::default();
    }
    // The cancellation-free formula stays exact for any nonzero `a` (a tiny
    // one just gives one huge root), so only zero drops the degree here.
    if a == 0.0 {
        let mut roots = Roots::default();
        // `b = 0` is either no root or every x a root: neither is a crossing.
        if b != 0.0 {
            roots.push(-c / b);
        }
        return roots;
    }
    finish(&coeffs, raw_quadratic(a, b, c))
}

/// Real roots of `a·x³ + b·x² + c·x + d`.
pub fn cubic_roots(a: f64, b: f64, c: f64, d: f64) -> Roots {
    let coeffs = [a, b, c, d];
    if !all_finite(&coeffs) {
        return Roots::default();
    }
    if negligible_lead(a, &[b, c, d]) {
        return quadratic_roots(b, c, d);
    }
    match monic(a, &[b, c, d]) {
        Some([b, c, d]) => finish(&coeffs, raw_cubic(b, c, d)),
        None => quadratic_roots(b, c, d),
    }
}

/// Real roots of `a·x⁴ + b·x³ + c·x² + d·x + e`.
pub fn quartic_roots(a: f64, b: f64, c: f64, d: f64, e: f64) -> Roots {
    let coeffs = [a, b, c, d, e];
    if !all_finite(&coeffs) {
        return Roots::default();
    }
    if negligible_lead(a, &[b, c, d, e]) {
        return cubic_roots(b, c, d, e);
    }
    match monic(a, &[b, c, d, e]) {
        Some([b, c, d, e]) => finish(&coeffs, raw_quartic(b, c, d, e)),
        None => cubic_roots(b, c, d, e),
    }
}

/// The real roots of `a·x⁴ + b·x³ + c·x² + d·x + e` that lie in `[lo, hi]`,
/// and perhaps some just outside it: only the closed form's estimates
/// within a thousandth of the range's width of it (more than any
/// estimate is off, but near a root of multiplicity four) are polished,
/// which is most of the cost when a caller wants one short range.
pub fn quartic_roots_within(a: f64, b: f64, c: f64, d: f64, e: f64, lo: f64, hi: f64) -> Roots {
    let coeffs = [a, b, c, d, e];
    if !all_finite(&coeffs) || lo.is_nan() || hi.is_nan() || lo > hi {
        return Roots::default();
    }
    if negligible_lead(a, &[b, c, d, e]) {
        return cubic_roots(b, c, d, e);
    }
    let Some([b, c, d, e]) = monic(a, &[b, c, d, e]) else {
        return cubic_roots(b, c, d, e);
    };
    let margin = 1e-3 * (hi - lo) + 1e-12 * lo.abs().max(hi.abs());
    let mut near = Roots::default();
    for x in raw_quartic(b, c, d, e).iter() {
        if x >= lo - margin && x <= hi + margin {
            near.push(x);
        }
    }
    finish(&coeffs, near)
}

fn all_finite(coeffs: &[f64]) -> bool {
    coeffs.iter().all(|c| c.is_finite())
}

fn negligible_lead(lead: f64, rest: &[f64]) -> bool {
    if lead == 0.0 {
        return true;
    }
    let Some((&next, lower)) = rest.split_first() else {
        return false;
    };
    if next == 0.0 {
        return false;
    }
    // The size of the roots of the polynomial without its leading term.
    let scale = lower.iter().zip(1..).fold(0.0f64, |m, (&c, k)| {
        m.max((c / next).abs().powf(1.0 / k as f64))
    });
    scale > 0.0 && lead.abs() * scale <= NEGLIGIBLE_LEAD * next.abs()
}

/// The coefficients divided by the leading one, or `None` if that
/// overflows (a leading coefficient near the bottom of the `f64` range).
fn monic<const N: usize>(lead: f64, rest: &[f64; N]) -> Option<[f64; N]> {
    let out = rest.map(|c| c / lead);
    all_finite(&out).then_some(out)
}

/// Roots of `a·x² + b·x + c` (`a ≠ 0`) without polishing. The root of larger
/// magnitude comes from `b` and the discriminant adding, never cancelling;
/// the other from the product of the roots, `c / a`.
fn raw_quadratic(a: f64, b: f64, c: f64) -> Roots {
    let mut roots = Roots::default();
    let bb = b * b;
    let ac4 = 4.0 * a * c;
    let disc = bb - ac4;
    if disc < 0.0 {
        if disc >= -DOUBLE_ROOT_SLACK * (bb + ac4.abs()) {
            roots.push(-0.5 * b / a);
        }
        return roots;
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    if q == 0.0 {
        // b = 0 and c = 0: a double root at zero.
        roots.push(0.0);
        return roots;
    }
    roots.push(q / a);
    roots.push(c / q);
    roots
}

/// Roots of the monic `x³ + b·x² + c·x + d`, unpolished. With `x = y − b/3`
/// it becomes `y³ + p·y + q`.
fn raw_cubic(b: f64, c: f64, d: f64) -> Roots {
    let s = b / 3.0;
    let p = c - 3.0 * s * s;
    let q = (2.0 * s * s - c) * s + d;
    let mut roots = Roots::default();
    for y in depressed_cubic(p, q).iter() {
        roots.push(y - s);
    }
    roots
}

/// Roots of `y³ + p·y + q`.
fn depressed_cubic(p: f64, q: f64) -> Roots {
    let mut roots = Roots::default();
    let half_q = 0.5 * q;
    let third_p = p / 3.0;
    let cube = third_p * third_p * third_p;
    let disc = half_q * half_q + cube;
    let noise = DOUBLE_ROOT_SLACK * (half_q * half_q + cube.abs());
    if disc > noise {
        // One real root (Cardano). The cube root is taken of the sum whose
        // terms share a sign, and the second term from u·v = −p/3, so that
        // nothing cancels.
        let u = -(half_q.abs() + disc.sqrt()).cbrt().copysign(q);
        let y = if u == 0.0 { 0.0 } else { u - third_p / u };
        roots.push(y);
    } else if disc >= -noise {
        // A double root (or a triple one at p = q = 0): y = 2u and −u,
        // u³ = −q/2. Rounding decides whether the pair is real; taking it
        // as real and polishing keeps tangencies.
        let u = (-half_q).cbrt();
        roots.push(2.0 * u);
        roots.push(-u);
    } else {
        // Three real roots (Viète): p < 0 here.
        let r = (-third_p).sqrt();
        let cos3 = (half_q / (third_p * r)).clamp(-1.0, 1.0);
        let phi = cos3.acos() / 3.0;
        let turn = 2.0 * std::f64::consts::PI / 3.0;
        for k in 0..3 {
            roots.push(2.0 * r * (phi - turn * k as f64).cos());
        }
    }
    roots
}

/// Roots of the monic `x⁴ + b·x³ + c·x² + d·x + e`, unpolished (Ferrari).
/// With `x = y − b/4` it becomes `y⁴ + p·y² + q·y + r`. For any `m`,
/// `y⁴ + p·y² + q·y + r = (y² + p/2 + m)² − (2m·y² − q·y + (p/2 + m)² − r)`,
/// and the second bracket is a perfect square, `2m·(y − q/4m)²`, when `m` is
/// a root of the resolvent `m³ + p·m² + (p²/4 − r)·m − q²/8`; the quartic
/// then is the product of two quadratics.
fn raw_quartic(b: f64, c: f64, d: f64, e: f64) -> Roots {
    let s = 0.25 * b;
    let ss = s * s;
    let p = c - 6.0 * ss;
    let q = d - 2.0 * c * s + 8.0 * ss * s;
    let r = e - d * s + c * ss - 3.0 * ss * ss;

    // The resolvent is −q²/8 ≤ 0 at m = 0 and grows without bound, so its
    // largest root is ≥ 0; the largest also splits the quartic the most
    // evenly.
    let (r1, r0) = (0.25 * p * p - r, -0.125 * q * q);
    // Only the largest root is wanted: only it is polished.
    let largest = raw_cubic(p, r1, r0)
        .iter()
        .fold(f64::NEG_INFINITY, f64::max);
    let m = if largest.is_finite() {
        polish(&[1.0, p, r1, r0], largest).max(0.0)
    } else {
        0.0
    };
    let h = 0.5 * p + m;
    let root2m = (2.0 * m).sqrt();
    // g = q / (2·sqrt(2m)); g² = h² − r (with the sign of q) stands in
    // where m = 0, which needs q = 0 up to rounding: the quartic is then
    // biquadratic in y.
    let g = if root2m > 0.0 {
        q / (2.0 * root2m)
    } else {
        (h * h - r).max(0.0).sqrt().copysign(q)
    };
    let (c_minus, c_plus) = (h + g, h - g);
    let mut roots = Roots::default();
    // (y² − sqrt(2m)·y + h + g)(y² + sqrt(2m)·y + h − g)
    for y in raw_quadratic(1.0, -root2m, c_minus)
        .iter()
        .chain(raw_quadratic(1.0, root2m, c_plus).iter())
    {
        roots.push(y - s);
    }
    roots
}

/// The polynomial and its derivative at `x` (Horner).
fn eval(coeffs: &[f64], x: f64) -> (f64, f64) {
    let mut f = 0.0;
    let mut df = 0.0;
    for &c in coeffs {
        df = df * x + f;
        f = f * x + c;
    }
    (f, df)
}

/// Newton's method from `x` on the polynomial, taking only steps that bring
/// it closer to zero, so that a good estimate is never made worse.
fn polish(coeffs: &[f64], x: f64) -> f64 {
    let mut x = x;
    let (mut f, mut df) = eval(coeffs, x);
    for _ in 0..POLISH_STEPS {
        if f == 0.0 || df == 0.0 {
            break;
        }
        let next = x - f / df;
        if !next.is_finite() || next == x {
            break;
        }
        let (fn_next, df_next) = eval(coeffs, next);
        if fn_next.abs() >= f.abs() {
            break;
        }
        let step = next - x;
        x = next;
        f = fn_next;
        df = df_next;
        // Newton squares the error: after a step this small the next would
        // be below rounding.
        if step.abs() <= CONVERGED * x.abs() {
            break;
        }
    }
    x
}

/// Polishes, sorts and merges the estimates.
fn finish(coeffs: &[f64], raw: Roots) -> Roots {
    let mut polished = Roots::default();
    for x in raw.iter() {
        polished.push(polish(coeffs, x));
    }
    let values = &mut polished.values;
    let len = polished.len.min(values.len());
    if let Some(live) = values.get_mut(..len) {
        live.sort_unstable_by(f64::total_cmp);
    }
    let mut out = Roots::default();
    for x in polished.iter() {
        let dup = out
            .as_slice()
            .last()
            .is_some_and(|&prev| (x - prev).abs() <= SAME_ROOT * x.abs().max(prev.abs()));
        if !dup {
            out.push(x);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Coefficients (highest power first) of the product of (x − rᵢ), times
    /// `lead`.
    fn from_roots(lead: f64, roots: &[f64]) -> Vec<f64> {
        roots.iter().fold(vec![lead], |c, &r| mul(&c, &[1.0, -r]))
    }

    /// The product of two polynomials (highest power first).
    fn mul(p: &[f64], q: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; p.len() + q.len() - 1];
        for (i, &pi) in p.iter().enumerate() {
            for (j, &qj) in q.iter().enumerate() {
                out[i + j] += pi * qj;
            }
        }
        out
    }

    fn solve(c: &[f64]) -> Roots {
        match *c {
            [a, b, c] => quadratic_roots(a, b, c),
            [a, b, c, d] => cubic_roots(a, b, c, d),
            [a, b, c, d, e] => quartic_roots(a, b, c, d, e),
            _ => panic!("degree 2 to 4 only"),
        }
    }

    /// `got` holds exactly the distinct values of `want`, each within `tol`
    /// relative to max(1, |root|).
    fn assert_roots(got: &Roots, want: &[f64], tol: f64) {
        let mut want = want.to_vec();
        want.sort_by(f64::total_cmp);
        want.dedup();
        assert_eq!(got.len(), want.len(), "got {got:?}, want {want:?}");
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() <= tol * w.abs().max(1.0),
                "got {got:?}, want {want:?}"
            );
        }
    }

    #[test]
    fn quartic_roots_within_a_range_are_the_ones_of_the_whole() {
        // Roots spread out and clustered; ranges around each, and between.
        for roots in [
            [-3.0, -1.0, 0.5, 2.0],
            [0.1, 0.1000001, 5.0, 7.0],
            [-1e3, 1e-3, 2e-3, 40.0],
        ] {
            let c = from_roots(1.5, &roots);
            let all = quartic_roots(c[0], c[1], c[2], c[3], c[4]);
            for (lo, hi) in [
                (-10.0, 10.0),
                (0.0, 1.0),
                (1.9, 2.1),
                (0.05, 0.2),
                (8.0, 9.0),
            ] {
                let some = quartic_roots_within(c[0], c[1], c[2], c[3], c[4], lo, hi);
                let inside =
                    |r: &Roots| r.iter().filter(|&x| x >= lo && x <= hi).collect::<Vec<_>>();
                assert_eq!(inside(&some), inside(&all), "{roots:?} in {lo}..{hi}");
            }
            // Estimates far outside the range are left out.
            let none = quartic_roots_within(c[0], c[1], c[2], c[3], c[4], 100.0, 101.0);
            assert!(none.is_empty(), "{roots:?}: {none:?}");
        }
    }

    #[test]
    fn quadratic_simple_double_and_none() {
        assert_roots(&quadratic_roots(1.0, -3.0, 2.0), &[1.0, 2.0], 1e-15);
        assert_roots(&quadratic_roots(2.0, -4.0, 2.0), &[1.0], 1e-15);
        assert_roots(&quadratic_roots(1.0, 0.0, 1.0), &[], 0.0);
        // A double root whose discriminant rounds below zero (−1.1e-13:
        // a·(x − 5.2755)², the coefficients rounded): still one root.
        let (a, b, c) = (2.6251833548202748, -27.698269566458695, 73.06100501204187);
        assert!(b * b - 4.0 * a * c < 0.0);
        assert_roots(&quadratic_roots(a, b, c), &[5.275492379532281], 1e-6);
        // The textbook formula loses the small root to cancellation here.
        let r = quadratic_roots(1.0, -1e9, 1.0);
        assert_roots(&r, &[1e-9, 1e9], 1e-15);
        assert!((r.as_slice()[0] - 1e-9).abs() < 1e-24);
    }

    #[test]
    fn degenerate_leading_coefficients_drop_the_degree() {
        assert_roots(&quadratic_roots(0.0, 2.0, -1.0), &[0.5], 1e-15);
        assert_roots(&quadratic_roots(0.0, 0.0, 1.0), &[], 0.0);
        assert_roots(&quadratic_roots(0.0, 0.0, 0.0), &[], 0.0);
        assert_roots(&cubic_roots(0.0, 1.0, -3.0, 2.0), &[1.0, 2.0], 1e-15);
        assert_roots(
            &quartic_roots(0.0, 1.0, -6.0, 11.0, -6.0),
            &[1.0, 2.0, 3.0],
            1e-14,
        );
        assert_roots(&quartic_roots(0.0, 0.0, 0.0, 0.0, 0.0), &[], 0.0);
        // A leading coefficient far below the others: its root (~1e20) is
        // dropped, the others stay exact.
        assert_roots(
            &quartic_roots(1e-20, 1.0, -6.0, 11.0, -6.0),
            &[1.0, 2.0, 3.0],
            1e-12,
        );
        // One whose division would overflow.
        assert_roots(&cubic_roots(1e-310, 0.0, 1.0, -1.0), &[1.0], 1e-15);
    }

    #[test]
    fn non_finite_coefficients_give_no_roots() {
        assert!(quadratic_roots(f64::NAN, 1.0, 1.0).is_empty());
        assert!(cubic_roots(1.0, f64::INFINITY, 1.0, 1.0).is_empty());
        assert!(quartic_roots(1.0, 0.0, f64::NAN, 0.0, -1.0).is_empty());
    }

    #[test]
    fn cubic_one_three_double_and_triple_roots() {
        // x³ − 1: one real root.
        assert_roots(&cubic_roots(1.0, 0.0, 0.0, -1.0), &[1.0], 1e-15);
        assert_roots(&cubic_roots(1.0, 0.0, 1.0, 0.0), &[0.0], 1e-15);
        let three = from_roots(2.0, &[-1.5, 0.25, 4.0]);
        assert_roots(&solve(&three), &[-1.5, 0.25, 4.0], 1e-14);
        let double = from_roots(1.0, &[1.0, 1.0, -2.0]);
        assert_roots(&solve(&double), &[1.0, -2.0], 1e-7);
        let double2 = from_roots(-3.0, &[0.3, 0.7, 0.7]);
        assert_roots(&solve(&double2), &[0.3, 0.7], 1e-7);
        assert_roots(&cubic_roots(1.0, -6.0, 12.0, -8.0), &[2.0], 1e-5);
        assert_roots(&cubic_roots(1.0, 0.0, 0.0, 0.0), &[0.0], 0.0);
    }

    #[test]
    fn cubic_widely_spread_roots() {
        let want = [1e-4, 1.0, 1e5];
        assert_roots(&solve(&from_roots(1.0, &want)), &want, 1e-12);
        // Relative accuracy of the smallest root.
        let r = solve(&from_roots(1.0, &want));
        assert!((r.as_slice()[0] - 1e-4).abs() < 1e-15);
    }

    #[test]
    fn quartic_four_two_and_no_real_roots() {
        let four = [-3.0, -0.5, 1.25, 7.0];
        assert_roots(&solve(&from_roots(1.0, &four)), &four, 1e-13);
        assert_roots(&solve(&from_roots(-0.25, &four)), &four, 1e-13);
        // (x² + 1)(x − 2)(x + 5)
        assert_roots(
            &quartic_roots(1.0, 3.0, -9.0, 3.0, -10.0),
            &[-5.0, 2.0],
            1e-14,
        );
        // (x² + 1)(x² + 4)
        assert!(quartic_roots(1.0, 0.0, 5.0, 0.0, 4.0).is_empty());
        // Biquadratic: (x² − 1)(x² − 9)
        assert_roots(
            &quartic_roots(1.0, 0.0, -10.0, 0.0, 9.0),
            &[-3.0, -1.0, 1.0, 3.0],
            1e-15,
        );
        // x⁴ − 1: q = 0 and the resolvent's largest root is 0 (r < 0).
        assert_roots(
            &quartic_roots(1.0, 0.0, 0.0, 0.0, -1.0),
            &[-1.0, 1.0],
            1e-15,
        );
        assert_roots(&quartic_roots(1.0, 0.0, 0.0, 0.0, 0.0), &[0.0], 0.0);
    }

    #[test]
    fn quartic_double_roots() {
        // One double root among simple ones.
        let one = [1.0, 1.0, 2.0, 3.0];
        assert_roots(&solve(&from_roots(1.0, &one)), &one, 1e-7);
        // Two double roots: a ray tangent to a torus at two places.
        let two = [-2.0, -2.0, 2.0, 2.0];
        assert_roots(&solve(&from_roots(1.0, &two)), &two, 1e-7);
        // A double root and a complex pair: (x − 1.5)²(x² + 1).
        let c = mul(&from_roots(1.0, &[1.5, 1.5]), &[1.0, 0.0, 1.0]);
        assert_roots(&solve(&c), &[1.5], 1e-7);
    }

    #[test]
    fn quartic_widely_spread_roots() {
        let want = [1e-3, 1.0, 1e3, 1e5];
        let r = solve(&from_roots(1.0, &want));
        assert_roots(&r, &want, 1e-12);
        assert!((r.as_slice()[0] - 1e-3).abs() < 1e-15, "{r:?}");
        let neg = [-2e4, -1e-2, 0.5, 3e2];
        let r = solve(&from_roots(3.0, &neg));
        assert_roots(&r, &neg, 1e-12);
        assert!((r.as_slice()[1] + 1e-2).abs() < 1e-14, "{r:?}");
    }

    #[test]
    fn quartic_close_pairs() {
        // The pairs of a ray passing 1e-4 inside the top of a tube.
        let want = [-2.01, -1.99, 1.99, 2.01];
        assert_roots(&solve(&from_roots(1.0, &want)), &want, 1e-12);
        let want = [0.5, 0.5 + 1e-5, 3.0, 3.0 + 1e-5];
        assert_roots(&solve(&from_roots(1.0, &want)), &want, 1e-9);
    }

    #[test]
    fn random_quartics_agree_with_their_roots() {
        // Deterministic xorshift: random real roots, some replaced by a
        // complex pair, scaled leading coefficient.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let lead = (next() - 0.5) * 8.0;
            if lead.abs() < 1e-3 {
                continue;
            }
            let mut real: Vec<f64> = (0..4).map(|_| (next() - 0.5) * 20.0).collect();
            let c = if next() < 0.3 {
                // Two of them replaced by the pair re ± i·im.
                let (re, im) = (real[2], 0.05 + next() * 3.0);
                real.truncate(2);
                mul(
                    &from_roots(lead, &real),
                    &[1.0, -2.0 * re, re * re + im * im],
                )
            } else {
                from_roots(lead, &real)
            };
            real.sort_by(f64::total_cmp);
            let gap = real
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::INFINITY, f64::min);
            if gap < 1e-3 {
                continue;
            }
            let got = solve(&c);
            assert_roots(&got, &real, 1e-10);
        }
    }

    #[test]
    fn polishing_fixes_a_poor_estimate_and_never_worsens_a_root() {
        let c = from_roots(1.0, &[1.0, 2.0, 3.0, 4.0]);
        assert!((polish(&c, 3.1) - 3.0).abs() < 1e-13);
        assert_eq!(polish(&c, 2.0), 2.0);
    }
}
