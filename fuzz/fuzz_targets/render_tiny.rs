//! Whatever parses is rendered at 4 × 4 pixels, one sample, depth 2, with
//! every acceleration scheme, then once more with the hierarchy at 2 × 2
//! samples, adaptively (Rayshade scenes), so that the stochastic paths
//! (adaptive refinement, filters, lens, soft shadows, motion) run too.
//! The first byte picks the reader (even: NFF, odd: Rayshade); the rest is
//! the scene.
//!
//! The schemes must agree on which eye rays hit something: they run the
//! same primitive tests on the same rays (tests/grid.rs asserts the same
//! of random rays on the SPD scenes). Pixel colours are not compared: at a
//! tie between coincident surfaces — common in made-up input — each
//! scheme may legitimately shade a different one of them. Nor are hits
//! compared in scenes more than `AGREE_EXTENT` across: geometry is f32,
//! and far from where a shape is defined its test loses digits, so the
//! list can report a hit that the hierarchies' boxes cull (this target
//! found one: a cone 31 000 long and 0.05 wide, since solved in f64).
#![no_main]

use glint::accel::AccelOptions;
use glint::render::{NoProgress, RenderSettings};
use glint::{AccelKind, PolygonMode, PreparedScene};
use glint_fuzz::{read_nff, read_rayshade, text};
use libfuzzer_sys::fuzz_target;

/// Scenes wider than this are rendered but their schemes not compared.
const AGREE_EXTENT: f32 = 1000.0;

const SCHEMES: [AccelKind; 4] = [
    AccelKind::Bvh,
    AccelKind::List,
    AccelKind::Slabs,
    AccelKind::Grid,
];

fuzz_target!(|data: &[u8]| {
    let Some((&pick, scene)) = data.split_first() else {
        return;
    };
    let text = text(scene);
    let parsed = match pick % 2 {
        0 => read_nff(&text, &Default::default()),
        _ => read_rayshade(&text),
    };
    let Ok(scene) = parsed else {
        return;
    };
    let settings = RenderSettings {
        width: 4,
        height: 4,
        samples: 1,
        max_depth: 2,
        threads: 1,
        ..RenderSettings::for_scene(&scene)
    };
    let mut eye_hits = Vec::new();
    let mut moderate = true;
    let mut hierarchy = None;
    for scheme in SCHEMES {
        let prepared = match PreparedScene::from_scene(
            &scene,
            scheme,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        ) {
            Ok(p) => p,
            Err(_) => return,
        };
        let Ok(out) = prepared.render(&settings, None, &NoProgress) else {
            return;
        };
        assert_eq!(out.image.pixels.len(), 16);
        // Infinite when the scene has unbounded shapes (planes): those
        // are not compared either.
        let bounds = prepared.root().bounds;
        moderate &= (bounds.max - bounds.min).max_element() <= AGREE_EXTENT;
        eye_hits.push(out.counters.eye_hit);
        if scheme == AccelKind::Bvh {
            hierarchy = Some(prepared);
        }
    }
    if let Some(prepared) = hierarchy {
        let sampled = RenderSettings {
            samples: 4,
            ..settings.clone()
        };
        if let Ok(out) = prepared.render(&sampled, None, &NoProgress) {
            assert_eq!(out.image.pixels.len(), 16);
        }
    }
    assert!(
        !moderate || eye_hits.iter().all(|&n| n == eye_hits[0]),
        "eye hits differ between {SCHEMES:?}: {eye_hits:?}"
    );
});
