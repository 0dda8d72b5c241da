//! Tests of the binned and exact SAH splits (`sah.rs`).

use super::*;
use crate::geometry::{PrimId, PrimKind};

fn boxes(n: u32, mut f: impl FnMut(u32) -> Aabb) -> Vec<PrimBox> {
    (0..n)
        .map(|i| PrimBox {
            id: PrimId::new(PrimKind::Sphere, i),
            bounds: f(i),
        })
        .collect()
}

/// Splits down to leaves, checking each split's halves against their
/// items; returns the leaves' groups.
fn leaves(items: &mut [PrimBox]) -> Vec<Group> {
    let mut out = Vec::new();
    let mut todo = vec![Group::of(items, 0, 0)];
    while let Some(g) = todo.pop() {
        let range = g.start..g.start + g.len;
        match split(&mut items[range], &g) {
            None => out.push(g),
            Some((a, b)) => {
                for h in [a, b] {
                    let own = Group::of(&items[h.start..h.start + h.len], h.start, h.depth);
                    assert_eq!(own, h, "a half's boxes are its items'");
                    assert_eq!(h.depth, g.depth + 1);
                    todo.push(h);
                }
                assert_eq!((a.start + a.len, a.len + b.len), (b.start, g.len));
            }
        }
    }
    out
}

#[test]
fn every_primitive_is_in_exactly_one_small_leaf() {
    // 100,000 also takes the parallel binning.
    for n in [3000u32, 100_000] {
        let mut items = boxes(n, |i| {
            let c = Vec3::new((i % 17) as f32, (i % 31) as f32 * 0.5, (i / 97) as f32);
            Aabb::new(c, c + Vec3::splat(0.3))
        });
        let mut seen = vec![0; n as usize];
        for leaf in leaves(&mut items) {
            assert!(leaf.len <= MAX_LEAF * 2);
            for item in &items[leaf.start..leaf.start + leaf.len] {
                seen[item.id.index()] += 1;
            }
        }
        assert!(seen.iter().all(|&s| s == 1), "{n}");
    }
}

#[test]
fn a_chain_of_splits_past_the_depth_limit_still_gives_small_leaves() {
    // Centroids spaced ever wider (1.5^i): each binned split peels off
    // the farthest few, so the depth limit is reached with most of the
    // items still together. A leaf counts its items in a byte.
    let mut items = boxes(400, |i| {
        let c = Vec3::splat(1.5f32.powi(i as i32 - 200));
        Aabb::new(c, c * 1.01)
    });
    let leaves = leaves(&mut items);
    assert!(
        leaves.iter().any(|g| g.depth >= MAX_DEPTH),
        "the limit is reached"
    );
    assert!(
        leaves.iter().all(|g| g.len <= MAX_LEAF * 2),
        "{:?}",
        leaves.iter().map(|g| g.len).max()
    );
    assert_eq!(leaves.iter().map(|g| g.len).sum::<usize>(), 400);
}

#[test]
fn coincident_primitives_still_give_bounded_leaves() {
    let mut items = boxes(100, |_| Aabb::new(Vec3::ZERO, Vec3::ONE));
    let leaves = leaves(&mut items);
    assert!(leaves.iter().all(|g| g.len <= MAX_LEAF * 2));
    assert_eq!(leaves.iter().map(|g| g.len).sum::<usize>(), 100);
}

#[test]
fn parallel_binning_splits_as_one_thread_does() {
    // Items binned in pieces over the cores give the split that one
    // pass over them gives.
    let items = boxes(70_000, |i| {
        let c = Vec3::new(
            (i as f32 * 0.37).sin(),
            (i as f32 * 0.11).cos(),
            i as f32 * 1e-4,
        ) * 10.0;
        Aabb::new(c, c + Vec3::splat(0.01 + (i % 7) as f32 * 0.05))
    });
    assert!(items.len() >= PARALLEL_BINNING);
    let g = Group::of(&items, 0, 0);
    let sequential = items.iter().fold(Aabb::EMPTY, |b, i| b.union(&i.bounds));
    assert_eq!(g.bounds, sequential);
    let scale = Vec3::splat(BINS as f32) / g.centroids.extent();
    let binning = Binning {
        lo: g.centroids.min.into(),
        scale: scale.into(),
    };
    let mut bins = [[Bin::EMPTY; BINS]; 3];
    binning.fill(&items, &mut bins);
    let one_pass = cheapest(&bins, g.centroids.min, scale, g.bounds.surface_area());
    assert!(one_pass.is_some());
    assert_eq!(best_split(&items, &g), one_pass);
}

/// A small generator of boxes for the tests below (xorshift).
fn scattered(n: u32, seed: u64, grid: f32) -> Vec<PrimBox> {
    let mut state = seed;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        // Coarse coordinates make coincident centroids common.
        ((state >> 40) as f32 / (1u64 << 24) as f32 * grid).floor() / grid
    };
    boxes(n, |_| {
        let c = Vec3::new(next(), next(), next()) * 4.0;
        Aabb::new(c, c + Vec3::new(next(), next(), next()) + Vec3::splat(0.1))
    })
}

/// The weight (area × count of each side) of the split of `items`
/// sending those whose centroid lies below `position` on `axis` left,
/// worked out from the items themselves.
fn weight_of(items: &[PrimBox], axis: usize, position: f32) -> (f32, usize) {
    let (left, right): (Vec<_>, Vec<_>) = items
        .iter()
        .partition(|i| i.bounds.centroid()[axis] < position);
    let side = |s: &[&PrimBox]| {
        let b = s.iter().fold(Aabb::EMPTY, |b, i| b.union(&i.bounds));
        b.surface_area() * s.len() as f32
    };
    (side(&left) + side(&right), left.len())
}

#[test]
fn a_small_group_splits_at_the_cheapest_of_all_its_splits() {
    // Every split between two different centroids along each axis,
    // tried one by one: the exact split finds the lightest.
    for seed in 1..400u64 {
        let n = 3 + (seed % 6) as u32;
        let items = scattered(n, seed, if seed % 2 == 0 { 2.0 } else { 64.0 });
        let g = Group::of(&items, 0, 0);
        let area = g.bounds.surface_area();
        let mut lightest = f32::INFINITY;
        for axis in 0..3 {
            for i in &items {
                let position = i.bounds.centroid()[axis];
                let (w, left) = weight_of(&items, axis, position);
                if left > 0 {
                    lightest = lightest.min(w);
                }
            }
        }
        let found = best_split_exact(&items, g.centroids.extent(), area);
        if lightest == f32::INFINITY {
            assert_eq!(found, None, "seed {seed}: all centroids coincide");
            continue;
        }
        let (axis, position, c) = found.expect("a split exists");
        let (w, left) = weight_of(&items, axis, position);
        assert!(
            left > 0 && left < items.len(),
            "seed {seed}: both sides hold items"
        );
        let tolerance = 1e-5 * lightest.max(1.0);
        assert!(
            (w - lightest).abs() <= tolerance,
            "seed {seed}: {w} against {lightest}"
        );
        assert!(
            (c - cost(w, area)).abs() <= 1e-5 * c,
            "seed {seed}: its cost"
        );
    }
}

#[test]
fn the_bins_sweep_finds_the_cheapest_split_between_bins() {
    // Every split after each bin of each axis, the bins' boxes and
    // counts summed directly, against the sweep over full bins only.
    for seed in 1..200u64 {
        let items = scattered(9 + (seed % 40) as u32, seed, 8.0);
        let g = Group::of(&items, 0, 0);
        let extent = g.centroids.extent();
        let scale = Vec3::select(
            extent.cmpgt(Vec3::ZERO),
            Vec3::splat(BINS as f32) / extent,
            Vec3::ZERO,
        );
        let binning = Binning {
            lo: g.centroids.min.into(),
            scale: scale.into(),
        };
        let mut bins = [[Bin::EMPTY; BINS]; 3];
        binning.fill(&items, &mut bins);
        let mut lightest: Option<(usize, usize, f32)> = None;
        for axis in 0..3 {
            if scale[axis] == 0.0 {
                continue;
            }
            for after in 0..BINS - 1 {
                let side = |range: std::ops::Range<usize>| {
                    let mut s = Span::EMPTY;
                    let mut count = 0;
                    for b in &bins[axis][range] {
                        if b.count > 0 {
                            s.grow(b.min, b.max);
                            count += b.count;
                        }
                    }
                    (s, count)
                };
                let ((l, nl), (r, nr)) = (side(0..after + 1), side(after + 1..BINS));
                if nl == 0 || nr == 0 {
                    continue;
                }
                let w = area(l.min, l.max) * nl as f32 + area(r.min, r.max) * nr as f32;
                if lightest.is_none_or(|(_, _, lw)| w < lw) {
                    lightest = Some((axis, after, w));
                }
            }
        }
        let found = cheapest(&bins, g.centroids.min, scale, g.bounds.surface_area());
        match (lightest, found) {
            (None, None) => {}
            (Some((axis, after, w)), Some((found_axis, position, c))) => {
                assert_eq!(found_axis, axis, "seed {seed}");
                let expected = g.centroids.min[axis] + (after + 1) as f32 / scale[axis];
                assert_eq!(position, expected, "seed {seed}");
                assert_eq!(c, cost(w, g.bounds.surface_area()), "seed {seed}");
            }
            other => panic!("seed {seed}: {other:?}"),
        }
    }
}

#[test]
fn a_partition_keeps_the_front_in_order() {
    // 500 items are partitioned in one piece, the big group in pieces
    // (whose fronts are swapped past the backs before them where the
    // front is small, rotated where it is large).
    for n in [500, PARALLEL_PARTITION as u32 + 12_345] {
        for axis in 0..3 {
            for position in [0.5, 2.0, 4.0] {
                let mut items = scattered(n, 7 + axis as u64, 16.0);
                let (expected, mut expected_back): (Vec<u32>, Vec<u32>) = items
                    .iter()
                    .map(|i| i.id.index() as u32)
                    .partition(|&k| items[k as usize].bounds.centroid()[axis] < position);
                let (at, [(lb, lc), (rb, rc)]) = partition(&mut items, axis, position);
                let front: Vec<u32> = items[..at].iter().map(|i| i.id.index() as u32).collect();
                assert_eq!(front, expected, "{n} items, axis {axis}, at {position}");
                let mut back: Vec<u32> = items[at..].iter().map(|i| i.id.index() as u32).collect();
                back.sort_unstable();
                expected_back.sort_unstable();
                assert_eq!(back, expected_back, "every other item behind");
                assert_eq!((lb, lc), boxes_of(&items[..at]), "the front's boxes");
                assert_eq!((rb, rc), boxes_of(&items[at..]), "the back's boxes");
            }
        }
    }
}
