//! Short decimal numerals (`-0.272166`, `12`, `.5`) read without the
//! general parser: the SPD files and most scenes are made of them, and
//! `str::parse::<f32>` spent about 200 instructions on each, half of the
//! time of reading a big NFF file.
//!
//! A numeral whose digits, read as one integer `m`, make at most 2²⁴, with
//! `f` of them after the point (at most 10), is `m / 10^f`: both are exact
//! in f32, so the one division rounds the true value correctly, as the
//! general parser does (Clinger's fast path). Anything else (exponents,
//! longer numerals, `inf`, stray characters) is left to the general
//! parser, which gives the same value or the error.

/// Powers of ten exact in f32 (5¹⁰ < 2²⁴).
const POW10: [f32; 11] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10];

/// The value of `text` if it is a short plain decimal numeral (see the
/// module's comment), exactly as `text.parse::<f32>()` gives it; `None`
/// when it is not one (and perhaps not a number at all).
#[inline]
pub fn short_decimal(text: &str) -> Option<f32> {
    let bytes = text.as_bytes();
    let (negative, digits) = match bytes.first() {
        Some(b'-') => (true, &bytes[1..]),
        Some(b'+') => (false, &bytes[1..]),
        _ => (false, bytes),
    };
    // Nineteen digits cannot overflow a u64: the loop needs no check of
    // its own, and what is past 2²⁴ is refused at the end.
    if digits.len() > 19 {
        return None;
    }
    let mut m: u64 = 0;
    let mut point = None;
    for (i, &b) in digits.iter().enumerate() {
        match b {
            b'0'..=b'9' => m = m * 10 + u64::from(b - b'0'),
            b'.' if point.is_none() => point = Some(i),
            _ => return None,
        }
    }
    let count = digits.len() - usize::from(point.is_some());
    let after = point.map_or(0, |p| digits.len() - 1 - p);
    if count == 0 || m > 1 << 24 || after >= POW10.len() {
        return None;
    }
    let value = m as f32 / POW10[after];
    Some(if negative { -value } else { value })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every numeral `short_decimal` reads, it reads as the general parser
    /// does, to the bit; what it leaves is what it must leave.
    fn agrees(text: &str) {
        if let Some(v) = short_decimal(text) {
            let p = text
                .parse::<f32>()
                .unwrap_or_else(|e| panic!("{text}: {e}"));
            assert_eq!(v.to_bits(), p.to_bits(), "{text}: {v} against {p}");
        }
    }

    #[test]
    fn short_numerals_read_as_the_general_parser_reads_them() {
        for text in [
            "0",
            "-0",
            "+0",
            "0.0",
            "-0.0",
            "1",
            "12",
            "-12.375",
            ".5",
            "-.5",
            "5.",
            "0.272166",
            "-0.272166",
            "3.0827",
            "16777216",
            "0.000001",
            "1.0000001",
            "0.16777216",
        ] {
            agrees(text);
            assert!(short_decimal(text).is_some(), "{text} is short");
        }
        // Signs of zero kept.
        assert!(short_decimal("-0").unwrap().is_sign_negative());
        assert!(short_decimal("0.0").unwrap().is_sign_positive());
        assert_eq!(short_decimal("-12.375"), Some(-12.375));
    }

    #[test]
    fn what_is_not_short_is_left_to_the_general_parser() {
        for text in [
            "",
            "-",
            "+",
            ".",
            "-.",
            "1e5",
            "1E5",
            "1.5e-3",
            "inf",
            "nan",
            "1..2",
            "1.2.3",
            "--1",
            "1-",
            "0x10",
            "1_0",
            " 1",
            "1 ",
            "16777217",
            "123456789012",
            "0.00000000001",
            "1234567890",
            "1.000000001",
            "9.99999999",
        ] {
            assert_eq!(short_decimal(text), None, "{text}");
        }
    }

    #[test]
    fn random_numerals_agree_with_the_general_parser() {
        // Every length up to ten characters, the point anywhere, digits
        // from a xorshift generator: 200,000 numerals.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut read = 0;
        for _ in 0..200_000 {
            let r = next();
            let len = 1 + (r % 10) as usize;
            let point = (r >> 8) as usize % (len + 2);
            let mut text = String::new();
            if r >> 20 & 1 == 1 {
                text.push('-');
            }
            for i in 0..len {
                if i == point {
                    text.push('.');
                }
                text.push(char::from(b'0' + (next() % 10) as u8));
            }
            agrees(&text);
            read += short_decimal(&text).is_some() as usize;
        }
        assert!(read > 100_000, "most are short: {read}");
    }
}
