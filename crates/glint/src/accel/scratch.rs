//! Per-thread state of ray traversal. Each render thread owns one `Scratch`
//! and hands it to every query, so schemes can keep per-ray bookkeeping
//! without shared mutable state: the statistics counters, and the mailboxes
//! of schemes that test a primitive at most once per ray (ray ids, as in the
//! source text's grid).

use crate::stats::Counters;

#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub counters: Counters,
    /// Per primitive slot: the id of the last ray that tested it. Sized and
    /// used by the schemes that mailbox; empty otherwise.
    pub mailbox: Vec<u32>,
    /// Id of the current ray; 0 is never used, so a fresh mailbox is clear.
    pub ray_id: u32,
    /// Traversal stack of the hierarchies, kept between rays so that no
    /// ray pays for setting one up: (node or first primitive, primitive
    /// count or 0 for a node, entry distance).
    pub stack: Vec<(u32, u8, f32)>,
    /// Work list of traversals whose depth has no fixed bound (the slab
    /// hierarchy's priority queue and stack), kept so that no ray allocates.
    /// Empty between queries.
    pub queue: Vec<u64>,
}

impl Scratch {
    pub fn new() -> Scratch {
        Scratch::default()
    }

    /// A new ray id, clearing the mailbox when the ids wrap around.
    #[inline]
    pub fn next_ray_id(&mut self) -> u32 {
        self.ray_id = self.ray_id.wrapping_add(1);
        if self.ray_id == 0 {
            self.mailbox.iter_mut().for_each(|m| *m = 0);
            self.ray_id = 1;
        }
        self.ray_id
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_ids_are_never_zero_and_wrap_clears_the_mailbox() {
        let mut s = Scratch::new();
        assert_eq!(s.next_ray_id(), 1);
        s.mailbox = vec![5, u32::MAX];
        s.ray_id = u32::MAX;
        assert_eq!(s.next_ray_id(), 1);
        assert_eq!(s.mailbox, vec![0, 0]);
    }
}
