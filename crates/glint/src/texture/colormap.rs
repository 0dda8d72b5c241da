//! Colormap files (spec 13.4): up to 256 lines of three integers 0–255,
//! entries 0, 1, 2, … divided by 255, missing entries black; and the
//! conversion of a texture value to an entry index, C's truncation then a
//! clamp, with x86-64's answer (index 0) where C leaves it undefined.

use std::path::Path;

use crate::math::Color;

#[derive(Clone, Debug, PartialEq)]
pub struct Colormap {
    pub entries: [Color; 256],
}

impl Colormap {
    /// Reads `path`; a line without three integers 0–255, or more than 256
    /// lines, is an error naming the file and line.
    pub fn read(path: &Path) -> crate::Result<Colormap> {
        let text = std::fs::read_to_string(path).map_err(|e| crate::Error::io(path, e))?;
        Colormap::parse(&text).map_err(|(line, why)| {
            crate::Error::Invalid(format!("{}:{line}: colormap {why}", path.display()))
        })
    }

    /// The entries of a colormap's text; on failure the 1-based line and
    /// what is wrong with it.
    pub fn parse(text: &str) -> Result<Colormap, (usize, String)> {
        let mut entries = [Color::ZERO; 256];
        let mut k = 0;
        for (n, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            if k == 256 {
                return Err((n + 1, "has more than 256 entries".into()));
            }
            let v: Vec<Option<u8>> = line.split_whitespace().map(|w| w.parse().ok()).collect();
            match v.as_slice() {
                [Some(r), Some(g), Some(b), ..] => {
                    // Rayshade multiplies by the reciprocal (textaux.c), not divides.
                    let c = |v: u8| (v as f64 * (1.0 / 255.0)) as f32;
                    entries[k] = Color::new(c(*r), c(*g), c(*b));
                    k += 1;
                }
                _ => return Err((n + 1, "line is not three integers 0–255".into())),
            }
        }
        Ok(Colormap { entries })
    }

    pub fn entry(&self, index: usize) -> Color {
        self.entries[index.min(255)]
    }
}

/// C's `(int)x` clamped to 0…255: NaN and values out of int range give 0
/// (x86-64 converts them to INT_MIN, which the clamp takes to 0).
pub fn index(x: f64) -> usize {
    if x.is_nan() || x >= 2147483648.0 || x <= -2147483649.0 {
        return 0;
    }
    (x as i64).clamp(0, 255) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_are_divided_by_255_and_missing_ones_are_black() {
        let c = Colormap::parse("255 0 51\n0 255 0\n").unwrap();
        assert_eq!(c.entry(0), Color::new(1.0, 0.0, 0.2));
        assert_eq!(c.entry(1), Color::new(0.0, 1.0, 0.0));
        assert_eq!(c.entry(2), Color::ZERO);
        assert_eq!(Colormap::parse("1 2\n").unwrap_err().0, 1);
        assert_eq!(Colormap::parse("1 2 3\n1 2 x\n").unwrap_err().0, 2);
    }

    #[test]
    fn indices_truncate_and_clamp_as_rayshade_does() {
        assert_eq!(index(254.99), 254);
        assert_eq!(index(-0.5), 0);
        assert_eq!(index(300.0), 255);
        assert_eq!(index(f64::NAN), 0);
        assert_eq!(index(3e9), 0);
    }
}
