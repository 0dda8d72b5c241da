//! Mangled scenes never panic: bytes of a small scene with one of each
//! primitive are replaced, deleted and duplicated at random (seeded), and
//! every variant is parsed; those that parse are compiled, built with every
//! scheme and rendered at a tiny size. Errors are fine, panics are bugs.

use glint::accel::{AccelKind, AccelOptions};
use glint::formats::nff::{parse, NffOptions};
use glint::render::{NoProgress, RenderSettings};
use glint::PreparedScene;
use glint::{PolygonMode, Scene};

const SCENE: &str = "b 0.1 0.2 0.3\nv\nfrom 0 -6 2\nat 0 0 0.5\nup 0 0 1\nangle 40\nhither 1\nresolution 8 8\n\
l 3 -4 5\nl -3 -2 4 0.5 0.6 0.7\nf 1 0.5 0.2 0.7 0.3 20 0 1\np 4\n-3 -3 0\n3 -3 0\n3 3 0\n-3 3 0\n\
f 0.9 0.9 0.9 0.1 0.5 50 0.8 1.5\ns 0 0 1 0.8\ns 1.5 0 0.5 -0.4\nc 0 1.5 0 0.3 0 1.5 1.2 0.1\n\
pp 3\n-1 -1 0.1 0 0 1\n1 -1 0.1 0 0.3 1\n0 1 0.1 0.2 0 1\np 6\n0 0 2\n2 0 2\n2 1 2\n1 1 2\n1 2 2\n0 2 2\n\
ph 6\n1 0 0 2.5\n-1 0 0 -1.5\n0 1 0 1\n0 -1 0 1\n0 0 1 1\n0 0 -1 0\n";

/// A small seeded generator (xorshift), enough for picking bytes.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const REPLACEMENTS: &[&[u8]] = &[
    b"0", b"-", b"1e38", b"-1e38", b"1e-38", b"nan", b" ", b"\n", b"#", b"3", b"1000", b"e", b".",
    b"p", b"s", b"\xff",
];

fn mangle(rng: &mut Rng, text: &[u8]) -> Vec<u8> {
    let mut bytes = text.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(bytes.len());
        match rng.below(3) {
            0 => {
                let with = REPLACEMENTS[rng.below(REPLACEMENTS.len())];
                let len = (1 + rng.below(3)).min(bytes.len() - at);
                bytes.splice(at..at + len, with.iter().copied());
            }
            1 => {
                let len = (1 + rng.below(8)).min(bytes.len() - at);
                bytes.drain(at..at + len);
            }
            _ => {
                let len = (1 + rng.below(16)).min(bytes.len() - at);
                let piece: Vec<u8> = bytes[at..at + len].to_vec();
                bytes.splice(at..at, piece);
            }
        }
        if bytes.is_empty() {
            bytes.push(b'v');
        }
    }
    bytes
}

/// Renders `scene` at 6 × 5 with every scheme, in pixel-centre and SPD
/// mode, and returns how many of the eight renders succeeded. A render
/// that succeeds must deliver the whole picture: 6 × 5 pixels, none NaN
/// (a mangled `1e38` may make one infinite, which the image clamps to 1),
/// from 30 eye rays (42 corner rays in SPD mode).
fn render_everywhere(scene: &Scene) -> usize {
    let settings = RenderSettings {
        width: 6,
        height: 5,
        threads: 1,
        ..RenderSettings::for_scene(scene)
    };
    let mut rendered = 0;
    for kind in [
        AccelKind::Bvh,
        AccelKind::Grid,
        AccelKind::Slabs,
        AccelKind::List,
    ] {
        let p = PreparedScene::from_scene(
            scene,
            kind,
            PolygonMode::Triangulate,
            &AccelOptions::default(),
        )
        .unwrap();
        for (spd, eye_rays) in [(false, 30), (true, 42)] {
            let settings = RenderSettings {
                spd,
                ..settings.clone()
            };
            let Ok(out) = p.render(&settings, None, &NoProgress) else {
                continue;
            };
            assert_eq!((out.image.width, out.image.height), (6, 5), "{kind:?}");
            assert!(
                !out.image.pixels.iter().any(|p| p.is_nan()),
                "{kind:?}, spd {spd}: {:?}",
                out.image.pixels
            );
            assert_eq!(out.counters.eye, eye_rays, "{kind:?}, spd {spd}");
            rendered += 1;
        }
    }
    rendered
}

#[test]
fn the_unmangled_scene_parses_and_renders() {
    let scene = parse(SCENE, "all.nff", &NffOptions::default())
        .unwrap()
        .scene;
    assert_eq!(scene.world.len(), 7);
    assert_eq!(render_everywhere(&scene), 8, "every scheme, both modes");
}

#[test]
fn mangled_scenes_are_rejected_or_rendered_without_panicking() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut parsed, mut rendered) = (0, 0);
    for _ in 0..4000 {
        let bytes = mangle(&mut rng, SCENE.as_bytes());
        let text = String::from_utf8_lossy(&bytes);
        for lenient in [false, true] {
            if let Ok(nff) = parse(
                &text,
                "mangled.nff",
                &NffOptions {
                    lenient,
                    ..NffOptions::default()
                },
            ) {
                parsed += 1;
                rendered += render_everywhere(&nff.scene);
            }
        }
    }
    // Some mangled files are still valid scenes: the renderers are reached,
    // and nearly all of those render (a mangled scene may still be refused
    // at render time, say for a resolution too large).
    assert!(parsed > 100, "{parsed}");
    assert!(
        rendered * 10 >= parsed * 8 * 9,
        "{rendered} of {parsed} × 8"
    );
}
