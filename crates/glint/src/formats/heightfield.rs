//! Rayshade's binary heightfield files (spec section 15): a 32-bit integer
//! n ≥ 2, then n × n 32-bit floats running along x first, sample k at
//! x = (k mod n)/(n − 1), y = ⌊k/n⌋/(n − 1). Files are in the byte order of
//! the machine that wrote them, which the file does not record; following
//! the spec's rule, little-endian is tried first and big-endian when the
//! little-endian count is implausible (outside 2 ..= 65536, or not matching
//! the file's length).
//!
//! Every size is checked against the bytes actually present before
//! anything is allocated, so a damaged header claiming 10⁹ samples is an
//! error and not an allocation. Heights at or below −1000 are holes (the
//! triangles touching them are not drawn); a NaN is read as a hole too, and
//! an infinite height is an error, since no terrain is infinitely high and
//! such a sample would make the field's bounds useless.

use std::io::Read;
use std::path::Path;

use crate::{Error, Result};

/// Heights at or below this mark missing samples (spec 15).
pub const HOLE_HEIGHT: f32 = -1000.0;

/// The largest plausible number of samples along a side (spec 15: larger
/// counts mean the byte order guess was wrong).
pub const MAX_SIZE: u32 = 65536;

/// A square grid of heights as read from a file: `heights[k]` is the
/// height at x = (k mod size)/(size − 1), y = ⌊k/size⌋/(size − 1).
#[derive(Clone, Debug, PartialEq)]
pub struct HeightSamples {
    pub size: u32,
    pub heights: Vec<f32>,
}

/// Reads and checks a heightfield file.
pub fn read_heightfield(path: &Path) -> Result<HeightSamples> {
    let name = path.display().to_string();
    let io = |e| Error::io(path, e);
    let mut file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::with_capacity(4);
    (&mut file).take(4).read_to_end(&mut bytes).map_err(io)?;
    let Ok(header) = <[u8; 4]>::try_from(bytes.as_slice()) else {
        return parse_heightfield(&bytes, &name);
    };
    let claims = [i32::from_le_bytes(header), i32::from_be_bytes(header)];
    // A regular file's length is known before reading it: refuse a layout
    // that does not fit it at once, in terms of the whole file.
    let known = file
        .metadata()
        .ok()
        .filter(|m| m.is_file())
        .map(|m| m.len());
    if let Some(len) = known {
        let fits = claims
            .iter()
            .any(|&n| plausible_size(n).is_some_and(|n| file_length(n) == len));
        if !fits {
            return Err(layout_error(&name, len, claims[0], claims[1]));
        }
    }
    // Read no more than the largest layout the header could describe (plus
    // one byte, to see trailing data): with a wrong header the file's own
    // length, not the header, bounds what is held in memory.
    let limit = claims
        .iter()
        .filter_map(|&n| plausible_size(n))
        .map(file_length)
        .max()
        .unwrap_or(4);
    (&mut file)
        .take(limit - 4 + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    parse_heightfield(&bytes, &name)
}

/// Decodes the contents of a heightfield file; `name` is used in messages.
pub fn parse_heightfield(bytes: &[u8], name: &str) -> Result<HeightSamples> {
    let len = bytes.len() as u64;
    let header: [u8; 4] = bytes
        .get(..4)
        .and_then(|h| h.try_into().ok())
        .ok_or_else(|| {
            invalid(
                name,
                format!("file is {len} bytes, too short for the 4-byte sample count"),
            )
        })?;
    let little = i32::from_le_bytes(header);
    let big = i32::from_be_bytes(header);
    let fits = |n: i32| plausible_size(n).filter(|&n| file_length(n) == len);
    let (size, little_endian) = match (fits(little), fits(big)) {
        (Some(n), _) => (n, true),
        (None, Some(n)) => (n, false),
        (None, None) => return Err(layout_error(name, len, little, big)),
    };
    let decode = |c: &[u8]| -> f32 {
        let b = [c[0], c[1], c[2], c[3]];
        if little_endian {
            f32::from_le_bytes(b)
        } else {
            f32::from_be_bytes(b)
        }
    };
    let mut heights = Vec::with_capacity(size as usize * size as usize);
    for (k, chunk) in bytes[4..].chunks_exact(4).enumerate() {
        let h = decode(chunk);
        if h.is_nan() {
            heights.push(HOLE_HEIGHT);
        } else if h.is_infinite() {
            let n = size as usize;
            return Err(invalid(
                name,
                format!(
                    "sample {k} (column {}, row {}) is {}infinite",
                    k % n,
                    k / n,
                    if h < 0.0 { "minus " } else { "" }
                ),
            ));
        } else {
            heights.push(h);
        }
    }
    Ok(HeightSamples { size, heights })
}

/// The file that `read_heightfield` reads back as `samples`, in either
/// byte order.
pub fn write_heightfield(samples: &HeightSamples, little_endian: bool) -> Vec<u8> {
    let mut out = Vec::with_capacity(4 + 4 * samples.heights.len());
    let encode4 = |out: &mut Vec<u8>, le: [u8; 4], be: [u8; 4]| {
        out.extend_from_slice(if little_endian { &le } else { &be });
    };
    let n = samples.size as i32;
    encode4(&mut out, n.to_le_bytes(), n.to_be_bytes());
    for h in &samples.heights {
        encode4(&mut out, h.to_le_bytes(), h.to_be_bytes());
    }
    out
}

/// `n` as a side length if it is one a real file could have.
fn plausible_size(n: i32) -> Option<u32> {
    u32::try_from(n).ok().filter(|n| (2..=MAX_SIZE).contains(n))
}

/// The length of a file of `n` × `n` samples (at most 16 GiB + 4, so no
/// overflow in u64).
fn file_length(n: u32) -> u64 {
    4 + 4 * n as u64 * n as u64
}

fn invalid(name: &str, what: String) -> Error {
    Error::Invalid(format!("{name}: {what}"))
}

/// Says what is wrong with a file neither byte order fits, in terms of the
/// reading that looks meant (a plausible count, little-endian first).
fn layout_error(name: &str, len: u64, little: i32, big: i32) -> Error {
    let Some(n) = plausible_size(little).or_else(|| plausible_size(big)) else {
        return invalid(
            name,
            format!(
                "the sample count reads {little} (little-endian) or {big} (big-endian); \
                 neither is between 2 and {MAX_SIZE}"
            ),
        );
    };
    let need = file_length(n);
    let samples = n as u64 * n as u64;
    if len < need {
        let have = (len - 4) / 4;
        invalid(
            name,
            format!(
                "{have} samples of {samples} (file is {len} bytes, a {n}×{n} heightfield needs {need})"
            ),
        )
    } else {
        invalid(
            name,
            format!(
                "{} after the {samples} samples (file is {len} bytes, a {n}×{n} heightfield needs {need})",
                match len - need {
                    1 => "1 byte".to_string(),
                    extra => format!("{extra} bytes"),
                }
            ),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples(size: u32) -> HeightSamples {
        let heights = (0..size * size).map(|k| k as f32 * 0.25 - 1.0).collect();
        HeightSamples { size, heights }
    }

    fn message(r: Result<HeightSamples>) -> String {
        match r {
            Err(Error::Invalid(m)) => m,
            other => panic!("expected Error::Invalid, got {other:?}"),
        }
    }

    #[test]
    fn both_byte_orders_read_back() {
        for size in [2, 3, 17] {
            let s = samples(size);
            for le in [true, false] {
                let bytes = write_heightfield(&s, le);
                assert_eq!(bytes.len() as u64, file_length(size));
                assert_eq!(parse_heightfield(&bytes, "t.hf").unwrap(), s, "{size} {le}");
            }
        }
    }

    #[test]
    fn sample_order_runs_along_x_first() {
        // n = 2: corners (0,0), (1,0), (0,1), (1,1) in this order.
        let mut bytes = 2i32.to_le_bytes().to_vec();
        for h in [1.0f32, 2.0, 3.0, 4.0] {
            bytes.extend_from_slice(&h.to_le_bytes());
        }
        let s = parse_heightfield(&bytes, "t.hf").unwrap();
        assert_eq!(s.size, 2);
        assert_eq!(s.heights, vec![1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn short_file_names_file_and_counts() {
        let mut bytes = write_heightfield(&samples(3), true);
        bytes.truncate(20);
        let m = message(parse_heightfield(&bytes, "terrain.hf"));
        assert_eq!(
            m,
            "terrain.hf: 4 samples of 9 (file is 20 bytes, a 3×3 heightfield needs 40)"
        );
        // The same file big-endian is diagnosed the same way.
        let mut bytes = write_heightfield(&samples(3), false);
        bytes.truncate(20);
        assert_eq!(message(parse_heightfield(&bytes, "terrain.hf")), m);
    }

    #[test]
    fn trailing_bytes_and_tiny_files_are_refused() {
        let mut bytes = write_heightfield(&samples(2), true);
        bytes.extend_from_slice(&[0, 0]);
        let m = message(parse_heightfield(&bytes, "a.hf"));
        assert!(m.starts_with("a.hf: 2 bytes after the 4 samples"), "{m}");
        for len in 0..4 {
            let m = message(parse_heightfield(&bytes[..len], "a.hf"));
            assert!(m.contains("too short for the 4-byte sample count"), "{m}");
        }
    }

    #[test]
    fn absurd_counts_are_refused_without_allocating() {
        // 10⁹ claimed samples per side in an 8-byte file: the check is on
        // the length, so this returns at once (an allocation of 4·10¹⁸
        // bytes would abort the test).
        for n in [1_000_000_000i32, -5, 0, 1, 65537, i32::MAX, i32::MIN] {
            let mut bytes = n.to_le_bytes().to_vec();
            bytes.extend_from_slice(&[0; 4]);
            let m = message(parse_heightfield(&bytes, "big.hf"));
            assert!(m.starts_with("big.hf: "), "{m}");
        }
        let m = message(parse_heightfield(&1_000_000_000i32.to_le_bytes(), "big.hf"));
        assert!(m.contains("neither is between 2 and 65536"), "{m}");
    }

    #[test]
    fn nan_is_a_hole_and_infinity_an_error() {
        let mut s = samples(2);
        s.heights[1] = f32::NAN;
        let read = parse_heightfield(&write_heightfield(&s, true), "h.hf").unwrap();
        assert_eq!(read.heights[1], HOLE_HEIGHT);
        s.heights[1] = 3.0;
        s.heights[3] = f32::NEG_INFINITY;
        let m = message(parse_heightfield(&write_heightfield(&s, false), "h.hf"));
        assert_eq!(m, "h.hf: sample 3 (column 1, row 1) is minus infinite");
    }

    #[test]
    fn files_on_disk_and_missing_files() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("terrain.hf");
        let s = samples(5);
        std::fs::write(&path, write_heightfield(&s, false)).unwrap();
        assert_eq!(read_heightfield(&path).unwrap(), s);
        // A header claiming 65536² samples over a short file: reading stops
        // at the file's end and the length check refuses it.
        let mut bytes = 65536i32.to_le_bytes().to_vec();
        bytes.extend_from_slice(&[0; 64]);
        std::fs::write(&path, &bytes).unwrap();
        let m = message(read_heightfield(&path));
        assert!(m.contains("16 samples of 4294967296"), "{m}");
        // Trailing data is seen even though reading is bounded.
        let mut bytes = write_heightfield(&samples(2), true);
        bytes.extend_from_slice(&[1; 9]);
        std::fs::write(&path, &bytes).unwrap();
        let m = message(read_heightfield(&path));
        assert!(
            m.starts_with(&format!("{}: 9 bytes after the 4 samples", path.display())),
            "{m}"
        );
        match read_heightfield(&dir.path().join("missing.hf")) {
            Err(Error::Io { path: p, .. }) => assert!(p.ends_with("missing.hf")),
            other => panic!("expected Error::Io, got {other:?}"),
        }
    }
}
