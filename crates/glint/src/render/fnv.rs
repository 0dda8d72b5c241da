//! FNV-1a, 64 bits (Fowler, Noll and Vo): the checksum of checkpoint
//! records, the fingerprint of scenes and settings, and the identity of a
//! hit in hidden-line mode. Fast and stable across runs and platforms;
//! not cryptographic: it guards against accidents (torn writes, the wrong
//! file), not against forgery.

#[derive(Clone, Copy, Debug)]
pub(crate) struct Fnv(pub u64);

impl Fnv {
    pub fn new() -> Fnv {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    pub fn bytes(mut self, data: &[u8]) -> Fnv {
        for &b in data {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
        self
    }

    pub fn word(self, v: u64) -> Fnv {
        self.bytes(&v.to_le_bytes())
    }
}

/// Formatting streams into the hash, so that a `Debug` form of any size
/// is fingerprinted without being held in memory.
impl std::fmt::Write for Fnv {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        *self = self.bytes(s.as_bytes());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_published_test_vectors() {
        assert_eq!(Fnv::new().0, 0xcbf2_9ce4_8422_2325);
        assert_eq!(Fnv::new().bytes(b"a").0, 0xaf63_dc4c_8601_ec8c);
        assert_eq!(Fnv::new().bytes(b"foobar").0, 0x8594_4171_f739_67e8);
    }
}
