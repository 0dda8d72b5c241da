//! C's `printf("%g")` at its default precision of six significant digits,
//! as the original SPD programs print every real number (spd-generators.md
//! §2.3), so that glint can write their files byte for byte.
//!
//! The rules: round to six significant digits (correctly, ties to even, as
//! glibc does); if the decimal exponent X of the rounded value lies in
//! −4 ≤ X < 6 print it plainly with 5 − X decimals, otherwise as
//! `d.ddddde±XX`; then drop trailing zeros and a bare decimal point. Zero is
//! `0`, and negative zero keeps its sign (`-0`).
//!
//! Rust's `{:.5e}` rounds the exact binary value to six digits with ties to
//! even, which gives both the digits and X; everything is formatted into a
//! small stack buffer, because `glint gen` prints millions of numbers.

use std::fmt;
use std::io::Write;

/// A real number as C's `%g` prints it.
#[derive(Clone, Copy, Debug)]
pub struct PrintfG(pub f64);

/// Significant digits of `%g` without a precision.
const PRECISION: i32 = 6;

impl fmt::Display for PrintfG {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let v = self.0;
        if v == 0.0 {
            return f.write_str(if v.is_sign_negative() { "-0" } else { "0" });
        }
        if !v.is_finite() {
            // C's spelling; no valid SPD output holds these.
            return f.write_str(match v {
                v if v.is_nan() => "nan",
                v if v > 0.0 => "inf",
                _ => "-inf",
            });
        }
        // "-d.ddddde-308" is the longest text either form can take.
        let mut buf = [0u8; 40];
        let scientific = format_into(
            &mut buf,
            format_args!("{:.*e}", (PRECISION - 1) as usize, v),
        );
        let (mantissa, exponent) = scientific.split_once('e').ok_or(fmt::Error)?;
        let exponent: i32 = exponent.parse().map_err(|_| fmt::Error)?;
        if (-4..PRECISION).contains(&exponent) {
            // Rounding at 5 − X decimals is rounding at the same sixth
            // significant digit, so this agrees with the exponent found.
            let decimals = (PRECISION - 1 - exponent) as usize;
            let mut buf = [0u8; 40];
            let plain = format_into(&mut buf, format_args!("{v:.decimals$}"));
            f.write_str(strip_zeros(plain))
        } else {
            let sign = if exponent < 0 { '-' } else { '+' };
            write!(
                f,
                "{}e{sign}{:02}",
                strip_zeros(mantissa),
                exponent.unsigned_abs()
            )
        }
    }
}

/// Formats into `buf` and returns the text; empty if it did not fit, which
/// the buffer's size rules out for any `f64`.
fn format_into<'a>(buf: &'a mut [u8], args: fmt::Arguments) -> &'a str {
    let capacity = buf.len();
    let mut cursor = &mut buf[..];
    let written = match cursor.write_fmt(args) {
        Ok(()) => capacity - cursor.len(),
        Err(_) => 0,
    };
    std::str::from_utf8(&buf[..written]).unwrap_or_default()
}

/// Trailing zeros of a fraction go, and so does a decimal point with
/// nothing after it; a number without a point is left alone.
fn strip_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(v: f64) -> String {
        PrintfG(v).to_string()
    }

    // Every expected text below is worked out from C's rules by hand: round
    // to six significant digits, find X, pick the notation, strip zeros.

    #[test]
    fn zero_keeps_its_sign() {
        assert_eq!(g(0.0), "0");
        assert_eq!(g(-0.0), "-0");
    }

    #[test]
    fn plain_notation_from_ten_to_the_minus_four_to_below_a_million() {
        assert_eq!(g(1.0), "1");
        assert_eq!(g(45.0), "45");
        assert_eq!(g(0.5), "0.5");
        assert_eq!(g(-0.375), "-0.375");
        assert_eq!(g(0.078), "0.078");
        // X = −4 is still plain.
        assert_eq!(g(0.0001), "0.0001");
        assert_eq!(g(0.000123456), "0.000123456");
        assert_eq!(g(-0.00012345678), "-0.000123457");
        // X = 5 is plain: 100000 is 1e5.
        assert_eq!(g(100000.0), "100000");
        assert_eq!(g(123456.0), "123456");
        assert_eq!(g(-999999.0), "-999999");
        // Six digits, the seventh rounds: 3.082699... → 3.0827.
        assert_eq!(g(3.082_699_887), "3.0827");
        assert_eq!(g(101.1477), "101.148");
        assert_eq!(g(2.613_125_929_8), "2.61313");
    }

    #[test]
    fn scientific_notation_outside_that_range() {
        assert_eq!(g(0.00001), "1e-05");
        assert_eq!(g(0.00009), "9e-05");
        assert_eq!(g(1234567.0), "1.23457e+06");
        assert_eq!(g(1000000.0), "1e+06");
        assert_eq!(g(-2500000.0), "-2.5e+06");
        assert_eq!(g(1.110_223_024_625_156_5e-16), "1.11022e-16");
        assert_eq!(g(-1.241_94e-14), "-1.24194e-14");
        // At least two exponent digits, more when needed.
        assert_eq!(g(1e100), "1e+100");
        assert_eq!(g(-1.5e-300), "-1.5e-300");
        assert_eq!(g(f64::MAX), "1.79769e+308");
        assert_eq!(g(5e-324), "4.94066e-324");
    }

    #[test]
    fn the_exponent_is_that_of_the_rounded_value() {
        // 999999.5 rounds up to 1.00000e6: X = 6, so scientific.
        assert_eq!(g(999_999.5), "1e+06");
        // 0.00009999995 rounds to 1.00000e-4: X = −4, so plain.
        assert_eq!(g(0.000_099_999_95), "0.0001");
        // 0.0000999999 keeps X = −5.
        assert_eq!(g(0.000_099_999_9), "9.99999e-05");
        assert_eq!(g(9.999_996), "10");
        assert_eq!(g(-99_999.96), "-100000");
    }

    #[test]
    fn exact_ties_round_to_even() {
        // Each of these is exactly representable and exactly halfway
        // between two six-digit values.
        assert_eq!(g(100000.5), "100000");
        assert_eq!(g(100001.5), "100002");
        assert_eq!(g(1234565.0), "1.23456e+06");
        assert_eq!(g(1234575.0), "1.23458e+06");
        // 2⁻¹⁴ = 0.00006103515625 exactly: after the sixth digit comes
        // 5625, above the tie, so it rounds up.
        assert_eq!(g(2f64.powi(-14)), "6.10352e-05");
        // Decimal ties that are not binary fractions go by where their
        // double lies: 1.000005 is 1.00000500000000003..., above the tie.
        assert_eq!(g(1.000005), "1.00001");
        // 1.000025 is 1.00002499999999994..., below it.
        assert_eq!(g(1.000025), "1.00002");
        // 0.0000500000500 is 5.00000499999999999...e-05: down, and the
        // zeros go.
        assert_eq!(g(0.000_050_000_05), "5e-05");
        assert_eq!(g(12.34565), "12.3456");
    }

    #[test]
    fn non_finite_values_print_as_c_spells_them() {
        assert_eq!(g(f64::NAN), "nan");
        assert_eq!(g(f64::INFINITY), "inf");
        assert_eq!(g(f64::NEG_INFINITY), "-inf");
    }
}
