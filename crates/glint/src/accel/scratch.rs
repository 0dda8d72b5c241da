//! Per-thread state of ray traversal. Each render thread owns one `Scratch`
//! and hands it to every query, so schemes can keep per-ray bookkeeping
//! without shared mutable state: the statistics counters, and the mailboxes
//! of schemes that test a primitive at most once per ray (ray ids, as in the
//! source text's grid).

use crate::geometry::PathArena;
use crate::stats::Counters;

#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub counters: Counters,
    /// The time of the rays being traced (16): moving instances take
    /// their transforms at it.
    pub time: f32,
    /// The paths of the hits of the current top-level query (instances
    /// and CSG operands passed), which its hits refer to.
    pub paths: PathArena,
    /// Per primitive slot: the id of the last ray that tested it. Sized and
    /// used by the schemes that mailbox; empty otherwise.
    pub mailbox: Vec<u32>,
    /// Id of the current ray; 0 is never used, so a fresh mailbox is clear.
    /// A traversal nested in another (an instance's object) takes an id of
    /// its own and gives the outer one back when it returns.
    pub ray_id: u32,
    /// The last id handed out: ids are never reused until they wrap.
    last_id: u32,
    /// Traversal stacks of the hierarchies, kept between rays so that no
    /// ray pays for setting one up: (node or first primitive, primitive
    /// count or 0 for a node, entry distance). One per traversal in
    /// progress: a nested traversal takes another.
    stacks: Vec<Vec<(u32, u8, f32)>>,
    /// Work lists of traversals whose depth has no fixed bound (the slab
    /// hierarchy's priority queue and stack), likewise.
    queues: Vec<Vec<u64>>,
}

impl Scratch {
    pub fn new() -> Scratch {
        Scratch::default()
    }

    /// A new ray id, clearing the mailbox when the ids wrap around.
    #[inline]
    pub fn next_ray_id(&mut self) -> u32 {
        self.last_id = self.last_id.wrapping_add(1);
        if self.last_id == 0 {
            self.mailbox.iter_mut().for_each(|m| *m = 0);
            self.last_id = 1;
        }
        self.ray_id = self.last_id;
        self.ray_id
    }

    /// A traversal stack, empty, for the duration of one query.
    #[inline]
    pub fn take_stack(&mut self) -> Vec<(u32, u8, f32)> {
        // Stacks come back empty (traversals end by popping them dry or
        // clear them), so none needs clearing here.
        self.stacks.pop().unwrap_or_default()
    }

    #[inline]
    pub fn give_stack(&mut self, mut stack: Vec<(u32, u8, f32)>) {
        stack.clear();
        self.stacks.push(stack);
    }

    /// A work list, empty, for the duration of one query.
    #[inline]
    pub fn take_queue(&mut self) -> Vec<u64> {
        let mut queue = self.queues.pop().unwrap_or_default();
        queue.clear();
        queue
    }

    #[inline]
    pub fn give_queue(&mut self, queue: Vec<u64>) {
        self.queues.push(queue);
    }

    /// Gives the mailbox a slot for each of `prims` primitives; done on a
    /// thread's first query, after which it is a length check.
    #[inline]
    pub fn ensure_mailbox(&mut self, prims: usize) {
        if self.mailbox.len() < prims {
            self.mailbox.resize(prims, 0);
        }
    }

    /// Whether the current ray has not yet tested the primitive in `slot`;
    /// marks it as tested. A slot beyond the mailbox is always tested (the
    /// mailbox only saves work, it never decides a hit).
    #[inline(always)]
    pub fn first_test(&mut self, slot: usize) -> bool {
        match self.mailbox.get_mut(slot) {
            Some(m) if *m == self.ray_id => false,
            Some(m) => {
                *m = self.ray_id;
                true
            }
            None => true,
        }
    }

    /// Marks the primitive in `slot` as tested by the current ray, so that a
    /// traversal continuing this ray skips it (the shadow cache's tests).
    /// Does nothing while the mailbox is unused, as with schemes that test
    /// each primitive once anyway.
    #[inline]
    pub fn mark_tested(&mut self, slot: usize) {
        if let Some(m) = self.mailbox.get_mut(slot) {
            *m = self.ray_id;
        }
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
        s.last_id = u32::MAX;
        assert_eq!(s.next_ray_id(), 1);
        assert_eq!(s.mailbox, vec![0, 0]);
    }

    #[test]
    fn a_slot_is_tested_once_per_ray() {
        let mut s = Scratch::new();
        s.ensure_mailbox(3);
        s.next_ray_id();
        assert!(s.first_test(1));
        assert!(!s.first_test(1));
        s.mark_tested(2);
        assert!(!s.first_test(2));
        assert!(s.first_test(0));
        // Beyond the mailbox: always tested, never a panic.
        assert!(s.first_test(7) && s.first_test(7));
        s.next_ray_id();
        assert!(s.first_test(1) && s.first_test(2));
    }
}
