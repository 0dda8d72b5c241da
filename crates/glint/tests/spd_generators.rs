//! The SPD generators against the reference files written by the original
//! programs (`shared/spd/NAME.nff`, `NAME-s1.nff`, `NAME-s2.nff`): the same
//! sequence of entities (b, v, l, f, s, c, p, pp, in order) and every number
//! equal within 1e-4 relative or 1e-6 absolute, the files holding numbers
//! printed to 6 significant digits (spd-generators.md §2.3, §5).
//!
//! Both sides are reduced to a flat list of (keyword, numbers) entities: the
//! reference text by a small tokenizer here, the generator through a
//! `SceneSink` that records what an NFF writer would print. A mismatch
//! reports the first differing entity.

mod common;

use glint::shapes::Shape;
use glint::spd::{self, GenOptions, SceneSink};
use glint::{Camera, Light, Material, Vec3};

#[derive(Clone, Debug, PartialEq)]
struct Entity {
    keyword: String,
    numbers: Vec<f64>,
}

/// NFF text as entities: a keyword and every number up to the next keyword.
/// The view's sub-keywords (`from`, `at`, ...) are checked and dropped, so
/// that `v` carries its 13 numbers.
fn tokenize(text: &str) -> Result<Vec<Entity>, String> {
    const VIEW: [(&str, usize); 6] = [
        ("from", 3),
        ("at", 3),
        ("up", 3),
        ("angle", 1),
        ("hither", 1),
        ("resolution", 2),
    ];
    let mut tokens = text
        .lines()
        .map(|line| line.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace)
        .peekable();
    let number = |t: &str| {
        t.parse::<f64>()
            .map_err(|_| format!("expected a number, found {t:?}"))
    };
    let mut entities = Vec::new();
    while let Some(keyword) = tokens.next() {
        let mut numbers = Vec::new();
        if keyword == "v" {
            for (sub, count) in VIEW {
                match tokens.next() {
                    Some(t) if t == sub => {}
                    t => return Err(format!("view: expected {sub:?}, found {t:?}")),
                }
                for _ in 0..count {
                    numbers.push(number(tokens.next().unwrap_or(""))?);
                }
            }
        } else {
            if keyword.parse::<f64>().is_ok() {
                return Err(format!("number {keyword:?} where a keyword belongs"));
            }
            while let Some(v) = tokens.peek().and_then(|t| t.parse::<f64>().ok()) {
                numbers.push(v);
                tokens.next();
            }
        }
        entities.push(Entity {
            keyword: keyword.to_string(),
            numbers,
        });
    }
    Ok(entities)
}

/// Records a generator's entities with the numbers an NFF file would hold.
#[derive(Default)]
struct Recorder {
    entities: Vec<Entity>,
}

impl Recorder {
    fn push(&mut self, keyword: &str, numbers: Vec<f64>) {
        self.entities.push(Entity {
            keyword: keyword.to_string(),
            numbers,
        });
    }
}

fn xyz(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z].map(f64::from)
}

impl SceneSink for Recorder {
    fn background(&mut self, color: Vec3) {
        self.push("b", xyz(color).to_vec());
    }

    fn view(&mut self, c: &Camera) {
        let mut n = Vec::new();
        n.extend(xyz(c.from));
        n.extend(xyz(c.at));
        n.extend(xyz(c.up));
        n.extend([c.angle, c.hither].map(f64::from));
        n.extend([c.width, c.height].map(f64::from));
        self.push("v", n);
    }

    fn light(&mut self, light: &Light) {
        // The SPD writes positions only; a light's colour is white then.
        assert_eq!(light.color, Vec3::ONE);
        self.push("l", xyz(light.position().unwrap()).to_vec());
    }

    fn material(&mut self, m: &Material) {
        let mut n = xyz(m.color).to_vec();
        n.extend([m.kd, m.ks, m.shine, m.transmittance, m.ior].map(f64::from));
        self.push("f", n);
    }

    fn object(&mut self, shape: Shape) {
        let mut n = Vec::new();
        match &shape {
            Shape::Sphere(s) => {
                assert!(!s.inside_only);
                n.extend(xyz(s.center));
                n.push(s.radius.into());
            }
            Shape::Cone(c) => {
                assert!(!c.inside_only);
                n.extend(xyz(c.base));
                n.push(c.base_radius.into());
                n.extend(xyz(c.apex));
                n.push(c.apex_radius.into());
            }
            Shape::Polygon(p) => {
                n.push(p.vertices.len() as f64);
                p.vertices.iter().for_each(|&v| n.extend(xyz(v)));
            }
            Shape::Patch(p) => {
                n.push(p.vertices.len() as f64);
                for (&v, &normal) in p.vertices.iter().zip(&p.normals) {
                    n.extend(xyz(v));
                    n.extend(xyz(normal));
                }
            }
            // glint's extension; no SPD generator writes one.
            Shape::Polyhedron(p) => {
                n.push(p.planes().len() as f64);
                for plane in p.planes() {
                    n.extend(xyz(plane.normal));
                    n.push(plane.offset.into());
                }
            }
            other => panic!("no SPD generator makes a {}", other.name()),
        }
        self.push(shape.keyword().unwrap_or("?"), n);
    }
}

fn close(want: f64, got: f64) -> bool {
    let diff = (want - got).abs();
    diff <= 1e-6 || diff <= 1e-4 * want.abs().max(got.abs())
}

/// `None` when equal, else a description of the first difference.
fn first_difference(want: &[Entity], got: &[Entity]) -> Option<String> {
    for (i, (w, g)) in want.iter().zip(got).enumerate() {
        let equal = w.keyword == g.keyword
            && w.numbers.len() == g.numbers.len()
            && w.numbers.iter().zip(&g.numbers).all(|(&a, &b)| close(a, b));
        if !equal {
            return Some(format!(
                "entity {i}: expected {} {:?}, got {} {:?}",
                w.keyword, w.numbers, g.keyword, g.numbers
            ));
        }
    }
    if want.len() != got.len() {
        let n = want.len().min(got.len());
        let next = |e: &[Entity]| {
            e.get(n)
                .map_or("nothing".to_string(), |e| e.keyword.clone())
        };
        return Some(format!(
            "expected {} entities, got {}; at entity {n} expected {}, got {}",
            want.len(),
            got.len(),
            next(want),
            next(got)
        ));
    }
    None
}

/// The largest relative difference between numbers of magnitude above
/// 10⁻⁶, for the report of how much of the tolerance is used.
fn worst_relative(want: &[Entity], got: &[Entity]) -> f64 {
    want.iter()
        .zip(got)
        .flat_map(|(w, g)| w.numbers.iter().zip(&g.numbers))
        .filter(|(w, _)| w.abs() > 1e-6)
        .map(|(w, g)| ((w - g) / w).abs())
        .fold(0.0, f64::max)
}

/// Compares `name` at its default size and at sizes 1 and 2 with the
/// reference files; panics listing every mismatch.
fn check(name: &str) {
    let dir = common::spd_dir();
    let generator = spd::find(name).unwrap();
    let cases = [
        (name.to_string(), generator.default_size),
        (format!("{name}-s1"), 1),
        (format!("{name}-s2"), 2),
    ];
    let mut failures = Vec::new();
    for (file, size) in cases {
        let path = dir.join(format!("{file}.nff"));
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let want = tokenize(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut recorder = Recorder::default();
        let options = GenOptions {
            size,
            ..GenOptions::default()
        };
        generator.emit(&options, &mut recorder).unwrap();
        match first_difference(&want, &recorder.entities) {
            None => eprintln!(
                "{file}: equal ({} entities, worst relative difference {:.1e})",
                want.len(),
                worst_relative(&want, &recorder.entities)
            ),
            Some(d) => failures.push(format!("{file} (size {size}): {d}")),
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn balls() {
    check("balls");
}

#[test]
fn gears() {
    check("gears");
}

#[test]
fn mount() {
    check("mount");
}

#[test]
fn rings() {
    check("rings");
}

#[test]
fn teapot() {
    check("teapot");
}

#[test]
fn tetra() {
    check("tetra");
}

#[test]
fn tree() {
    check("tree");
}

#[test]
fn shells() {
    check("shells");
}

#[test]
fn lattice() {
    check("lattice");
}

#[test]
fn jacks() {
    check("jacks");
}

#[test]
fn sombrero() {
    check("sombrero");
}

#[test]
fn tokenizer_reads_views_multi_line_entities_and_comments() {
    let text = "b 0 0 0\nv\nfrom 1 2 3\nat 0 0 0\nup 0 0 1\nangle 45\nhither 0.01\n\
                resolution 512 512\n# comment\nc 0 0 0 1\n0 0 1 0.5 p 3\n0 0 0\n1 0 0\n0 1 -0\n";
    let e = tokenize(text).unwrap();
    let keywords: Vec<_> = e.iter().map(|e| e.keyword.as_str()).collect();
    assert_eq!(keywords, ["b", "v", "c", "p"]);
    assert_eq!(e[1].numbers.len(), 13);
    assert_eq!(e[2].numbers, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5]);
    assert_eq!(e[3].numbers.len(), 10);
    assert!(tokenize("v\nfrom 1 2 3\nup 0 0 1\n").is_err());
}

#[test]
fn comparison_reports_the_first_difference() {
    let e = |k: &str, n: &[f64]| Entity {
        keyword: k.into(),
        numbers: n.to_vec(),
    };
    let want = [e("s", &[0.0, 0.0, 0.0, 0.5]), e("s", &[1.0, 0.0, 0.0, 0.5])];
    assert_eq!(first_difference(&want, &want), None);
    // Printing precision and "zero" noise are tolerated.
    let noisy = [e("s", &[1e-16, 0.0, 0.0, 0.500001]), want[1].clone()];
    assert_eq!(first_difference(&want, &noisy), None);
    let off = [want[0].clone(), e("s", &[1.001, 0.0, 0.0, 0.5])];
    assert!(first_difference(&want, &off)
        .unwrap()
        .starts_with("entity 1:"));
    assert!(first_difference(&want, &want[..1]).is_some());
}

#[test]
fn generated_scene_holds_what_was_emitted() {
    let g = spd::find("rings").unwrap();
    let options = GenOptions {
        size: 2,
        ..GenOptions::default()
    };
    let scene = g.generate(&options).unwrap();
    let mut recorder = Recorder::default();
    g.emit(&options, &mut recorder).unwrap();
    let count = |k: &str| recorder.entities.iter().filter(|e| e.keyword == k).count();
    assert_eq!(scene.materials.len(), count("f"));
    assert_eq!(scene.lights.len(), count("l"));
    assert_eq!(scene.world.len(), count("s") + count("c") + count("p"));
    assert_eq!(scene.name, "spd:rings:2");
}
