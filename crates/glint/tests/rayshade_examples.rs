//! Rayshade 4.0's example scenes (tests/data/rayshade, Appendix A of the
//! spec) through the Rayshade reader: each parses, and what it holds is
//! compared with counts worked out by hand from the source (each number's
//! comment says how), with its camera and a few surfaces. Then thousands
//! of truncated and mangled copies of every example are read: errors are
//! fine, panics are bugs.

use std::path::{Path, PathBuf};

use glint::formats::load::LoadOptions;
use glint::formats::rayshade::{read_path, read_text, RayshadeScene};
use glint::scene::{LightKind, Node, Projection, Scene, Surface};
use glint::{Color, Vec3};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/rayshade")
}

fn read(name: &str, options: &LoadOptions) -> RayshadeScene {
    let path = data().join(name);
    read_path(&path, options).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Counts of a scene as stored: primitives by kind, then instances, CSG
/// nodes, aggregates, definitions, lights, surfaces.
#[derive(Debug, PartialEq, Default)]
struct Counts {
    kinds: Vec<(&'static str, u64)>,
    instances: u64,
    csg: u64,
    aggregates: u64,
    definitions: u64,
    lights: usize,
    surfaces: usize,
}

fn counts(s: &Scene) -> Counts {
    let t = s.tree_counts();
    let p = &t.primitives;
    let mut kinds = vec![
        ("sphere", p.sphere),
        ("polygon", p.polygon),
        ("patch", p.patch),
        ("cone", p.cone),
    ];
    for k in [
        "box",
        "plane",
        "disc",
        "torus",
        "blob",
        "heightfield",
        "hyperboloid",
    ] {
        kinds.push((k, p.others.get(k).copied().unwrap_or(0)));
    }
    kinds.retain(|k| k.1 > 0);
    Counts {
        kinds,
        instances: t.instances,
        csg: t.csg,
        aggregates: t.aggregates,
        definitions: t.definitions,
        lights: s.lights.len(),
        surfaces: s.surfaces.len(),
    }
}

fn camera(s: &Scene) -> (Vec3, Vec3, Vec3, f32, Projection, (u32, u32)) {
    let c = &s.camera;
    (
        c.from,
        c.at,
        c.up,
        c.angle,
        c.projection,
        (c.width, c.height),
    )
}

const RS: Projection = Projection::Rayshade { vertical: None };
const Z: Vec3 = Vec3::Z;

fn grey(v: f32) -> Color {
    Color::splat(v)
}

#[test]
fn balls() {
    let r = read("balls.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                ("sphere", 10), // 1 textured (in its definition) + 9 plain
                ("plane", 1),   // plane s1
            ],
            instances: 1, // the bump-textured sphere
            csg: 0,
            aggregates: 0,
            definitions: 1, // the textured sphere, anonymous
            lights: 3,      // three point lights
            surfaces: 2,    // s1, s2
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(2.1, 1.3, 1.7),
            Vec3::ZERO,
            Z,
            45.0,
            RS,
            (256, 256)
        )
    );
    assert_eq!(s.options.max_depth, Some(3));
    assert_eq!(s.background, Color::new(0.078, 0.361, 0.753));
    let s2 = &s.surfaces[1];
    assert_eq!((s2.specular, s2.specpow, s2.reflect), (grey(0.8), 3.0, 0.5));
    assert_eq!(s2.ambient, Color::new(0.035, 0.0325, 0.025));
    assert_eq!(s.lights[0].color, grey(0.288675));
    // Reversed: the last light written comes first.
    assert_eq!(
        s.lights[0].kind,
        LightKind::Point {
            position: Vec3::new(-3.0, 1.0, 5.0)
        }
    );
    assert!(r.warnings.is_empty(), "{:?}", r.warnings); // its texture bump renders
}

#[test]
fn boxball() {
    let r = read("boxball.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                ("sphere", 1), // the CSG's operand A
                ("box", 27),   // 3 x 3 x 3 boxes in the grid
                ("plane", 1),  // the marbled plane
            ],
            instances: 2,   // the textured plane, the wood-textured grid
            csg: 1,         // difference
            aggregates: 1,  // grid 3 3 3
            definitions: 2, // plane and grid, anonymous
            lights: 1,      // directional
            surfaces: 1,    // the grid's applysurf list
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(4.0, 3.0, 5.0),
            Vec3::ZERO,
            Z,
            15.0,
            RS,
            (320, 256)
        )
    );
    assert_eq!(
        (s.options.samples, s.options.report_verbose),
        (Some(1), true)
    );
    let box_surface = &s.surfaces[0];
    assert_eq!(
        (box_surface.diffuse, box_surface.specpow),
        (Color::new(0.8, 0.1, 0.05), 20.0)
    );
    // Every box of the grid carries the applysurf surface.
    let Node::Csg(c) = &s.world[1] else {
        panic!("{:?}", s.world[1])
    };
    let Node::Instance(grid) = &c.operands[1] else {
        panic!()
    };
    let Node::Aggregate(g) = &s.objects[grid.object.0 as usize].root else {
        panic!()
    };
    assert!(g.children.iter().all(|b| b.surface() == Some(0)));
    assert_eq!(g.children.len(), 27);
}

#[test]
fn csg() {
    let r = read("csg.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                // letter_c 2, s1 2, s3 2, g3 1, letter_g 1
                ("cone", 8),
                // letter_c 1, s3 1, letter_s 3, g3 1, letter_g 1
                ("box", 7),
                ("plane", 3), // three walls
                // two per cylinder: letter_c 4, s1 4, s3 4, g3 2, letter_g 2
                ("disc", 16),
            ],
            // letter_s: s1, s3; letter_g: g3; csg: 3; the world: 1
            instances: 7,
            // letter_c 2, s3 1, letter_s 4, g3 1, letter_g 2, csg 2
            csg: 12,
            // letter_c 2, s1 1, s3 1, g3 1, letter_g 1
            aggregates: 6,
            definitions: 7, // letter_c, s1, s3, letter_s, g3, letter_g, csg
            lights: 3,      // three directional
            surfaces: 3,    // white, s1, lgreen
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(10.0, -13.0, 8.0),
            Vec3::new(0.0, 0.0, -0.3),
            Z,
            20.0,
            RS,
            (512, 512)
        )
    );
    // `object s1 csg`: the surface s1 on the object csg.
    let Node::Instance(i) = &s.world[3] else {
        panic!()
    };
    assert_eq!(s.objects[i.object.0 as usize].name.as_deref(), Some("csg"));
    assert_eq!(
        s.surfaces[i.surface.unwrap() as usize].ambient,
        Color::new(0.5, 0.4, 0.3)
    );
    assert_eq!(
        s.lights[0].kind,
        LightKind::Directional { direction: Vec3::X }
    );
    assert_eq!(s.lights[0].color, grey(0.6));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn mtv() {
    let r = read("mtv.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                ("cone", 1),  // general_cyl's cylinder
                ("box", 4),   // m legs 2, difference 2
                ("plane", 1), // the checkered floor
                ("disc", 2),  // general_cyl's caps
            ],
            // the plane; the difference's 2 transformed boxes; 4 general_cyl
            // references; object thingy
            instances: 8,
            csg: 2,         // union, difference
            aggregates: 3,  // general_cyl list, m legs list, grid 6 6 6
            definitions: 5, // plane, 2 boxes (anonymous), general_cyl, thingy
            lights: 1,
            surfaces: 10, // 9 named + the checker's attribute list
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(0.0, 20.0, 8.0),
            Vec3::new(0.0, 0.0, 3.5),
            Z,
            30.0,
            RS,
            (100, 100)
        )
    );
    assert_eq!(s.options.max_depth, Some(10));
    let m = &s.surfaces[7]; // m_surf
    assert_eq!(
        (m.specpow, m.specular, m.transp, m.reflect, m.index),
        (20.0, grey(1.0), 0.8, 0.1, 1.4)
    );
    let glass = &s.surfaces[4];
    assert_eq!(
        (glass.specpow, glass.transp, glass.index),
        (200.0, 1.0, 1.5)
    );
    // (-4.5^0.5): ^ binds tighter than the minus.
    let shapes: Vec<_> = s
        .objects
        .iter()
        .filter_map(|o| match &o.root {
            Node::Primitive(p) => Some(p.shape.bounds()),
            _ => None,
        })
        .collect();
    let h = 4.5f32.sqrt();
    assert!(
        shapes
            .iter()
            .any(|b| (b.min - Vec3::new(-h, -1.0, -h)).length() < 1e-6),
        "{shapes:?}"
    );
}

#[test]
fn planet() {
    let r = read("planet.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![("sphere", 1)],
            instances: 1,   // the fbm-textured sphere
            definitions: 1, // the sphere
            lights: 1,
            surfaces: 1, // the sphere's attribute list
            ..Counts::default()
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(0.0, -4.0, 0.0),
            Vec3::ZERO,
            Z,
            45.0,
            RS,
            (256, 256)
        )
    );
    assert_eq!(s.lights[0].color, Color::new(1.0, 0.9, 0.8));
    let sphere = &s.surfaces[0];
    assert_eq!(
        *sphere,
        Surface {
            ambient: Color::new(0.06, 0.05, 0.04),
            diffuse: Color::new(0.9, 0.85, 0.8),
            ..Surface::fresh()
        }
    );
    let Node::Instance(i) = &s.world[0] else {
        panic!()
    };
    let t = &i.textures[0];
    match &t.kind {
        glint::scene::texture::TextureKind::Fbm {
            lambda,
            octaves,
            threshold,
            colormap,
            ..
        } => {
            assert_eq!((*lambda, *octaves, *threshold), (2.0, 6, -0.2));
            assert_eq!(
                colormap.as_deref(),
                Some(data().join("planet.map").as_path())
            );
        }
        k => panic!("{k:?}"),
    }
    // EXPAND(0.7): scale 0.7 0.7 0.7.
    assert!((t.transform.matrix.matrix3.x_axis.x - 0.7).abs() < 1e-12);
}

/// Writes a small PPM image for ashtray's IMAGEFILE.
fn image_file(dir: &Path) -> PathBuf {
    let path = dir.join("stand-in.ppm");
    std::fs::write(
        &path,
        b"P3\n2 2\n255\n255 0 0 0 255 0 0 0 255 255 255 255\n",
    )
    .unwrap();
    path
}

#[test]
fn ashtray_needs_its_image_file() {
    let dir = tempfile::tempdir().unwrap();
    let image = image_file(dir.path());
    let options = LoadOptions {
        defines: vec![("IMAGEFILE".into(), format!("\"{}\"", image.display()))],
        ..LoadOptions::default()
    };
    let r = read("ashtray.ray", &options);
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                ("cone", 3),  // indent_proto's three cylinders
                ("box", 1),   // the ashtray's block
                ("plane", 1), // plane white
                ("disc", 6),  // two caps per cylinder
                ("torus", 1), // the ashtray's hollow
            ],
            instances: 6,  // rests: 4 x indent_proto; ashtray: rests; the world: ashtray
            csg: 2,        // two differences
            aggregates: 2, // the grids indent_proto and rests
            definitions: 3, // indent_proto, rests, ashtray
            lights: 1,
            surfaces: 1, // white
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(5.0, -15.0, 13.0),
            Vec3::ZERO,
            Z,
            45.0,
            RS,
            (256, 256)
        )
    );
    assert_eq!(s.surfaces[0].specular, grey(0.4));
    let Node::Instance(i) = &s.world[1] else {
        panic!()
    };
    let glint::scene::texture::TextureKind::Image(im) = &i.textures[0].kind else {
        panic!()
    };
    assert_eq!(im.file, image);
    assert_eq!(im.mapping, glint::scene::texture::Mapping::Planar(None));

    // Without IMAGEFILE the default names an RLE file that is not there.
    let e = read_path(&data().join("ashtray.ray"), &LoadOptions::default())
        .err()
        .unwrap()
        .to_string();
    let at = format!(
        "{}:17:16: cannot open image file '/usr/u/utah/img/mandrill.rle': not found",
        data().join("ashtray.ray").display()
    );
    assert_eq!(e, at);
}

#[test]
fn blob() {
    let r = read("blob.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![("plane", 1), ("blob", 1)],
            instances: 1,   // the marbled blob
            definitions: 1, // the blob
            lights: 2,
            surfaces: 1, // white
            ..Counts::default()
        }
    );
    let vertical = Projection::Rayshade {
        vertical: Some(45.0),
    };
    assert_eq!(
        camera(s),
        (
            Vec3::new(0.0, -6.0, 1.0),
            Vec3::ZERO,
            Z,
            45.0,
            vertical,
            (240, 240)
        )
    );
    assert_eq!(s.surfaces[0].specpow, 32.0);
}

#[test]
fn glass() {
    let r = read("glass.ray", &LoadOptions::default());
    let s = &r.scene;
    assert_eq!(
        counts(s),
        Counts {
            kinds: vec![
                ("cone", 2),  // outer and inner glass
                ("plane", 1), // the checkered plane
                ("disc", 4),  // two caps each
                ("torus", 1), // the rim
            ],
            instances: 2,   // object glass glass; the textured plane
            csg: 2,         // union, difference
            aggregates: 2,  // the two lists
            definitions: 2, // glass; the plane, anonymous
            lights: 1,
            surfaces: 4, // glass, white, red, the plane's attribute list
        }
    );
    assert_eq!(
        camera(s),
        (
            Vec3::new(0.0, -10.0, 7.0),
            Vec3::ZERO,
            Z,
            30.0,
            RS,
            (512, 512)
        )
    );
    let glass = &s.surfaces[0];
    assert_eq!(
        (glass.reflect, glass.transp, glass.body, glass.index),
        (1.0, 1.0, grey(0.8), 1.3)
    );
}

/// Every example's tree is one the renderer takes: prepared and drawn
/// small, something other than the background shows.
#[test]
fn examples_render() {
    let dir = tempfile::tempdir().unwrap();
    let image = image_file(dir.path());
    let options = LoadOptions {
        defines: vec![("IMAGEFILE".into(), format!("\"{}\"", image.display()))],
        ..LoadOptions::default()
    };
    for name in [
        "ashtray", "balls", "blob", "boxball", "csg", "glass", "mtv", "planet",
    ] {
        let mut scene = read(&format!("{name}.ray"), &options).scene;
        scene.camera.width = 24;
        scene.camera.height = 24;
        let mut settings = glint::RenderSettings::for_scene(&scene);
        settings.samples = 1;
        settings.threads = 1;
        let background = scene.background;
        let prepared =
            glint::PreparedScene::with_defaults(scene).unwrap_or_else(|e| panic!("{name}: {e}"));
        let out = prepared
            .render(&settings, None, &glint::render::NoProgress)
            .unwrap();
        let shown = out
            .image
            .pixels
            .iter()
            .filter(|p| (**p - background).abs().max_element() > 1e-3)
            .count();
        assert!(
            shown > 24,
            "{name}: {shown} pixels differ from the background"
        );
    }
}

/// A small seeded generator (xorshift).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const PIECES: &[&[u8]] = &[
    b"0",
    b"-",
    b"(",
    b")",
    b"^",
    b"%",
    b"/",
    b"1e308",
    b"-1e-300",
    b" ",
    b"\n",
    b"#",
    b"end",
    b"list",
    b"grid 9999 9999 9999",
    b"(1/0)",
    b"(time)",
    b"object",
    b"name",
    b"surface",
    b"\"",
    b"/*",
    b"//",
    b"\xff",
    b"capped",
    b"texture",
    b"sphere",
    b"area",
    b"transform 0 0 0 0 0 0 0 0 0",
    b"scale 0 1 1",
    b"define",
    b"union",
    b"poly",
    b"((((((((",
    b"x-1",
];

#[test]
fn mangled_examples_never_panic() {
    let dir = data();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let options = LoadOptions::default();
    let mut inputs = 0;
    let mut parsed = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "ray") {
            continue;
        }
        let text = std::fs::read(&path).unwrap();
        let mut try_one = |bytes: &[u8]| {
            let text = String::from_utf8_lossy(bytes);
            inputs += 1;
            if read_text(&text, "m.ray", &dir, &options).is_ok() {
                parsed += 1;
            }
        };
        for cut in (0..text.len()).step_by(7) {
            try_one(&text[..cut]);
        }
        for _ in 0..300 {
            let mut bytes = text.clone();
            for _ in 0..1 + rng.below(4) {
                let at = rng.below(bytes.len());
                match rng.below(3) {
                    0 => {
                        let with = PIECES[rng.below(PIECES.len())];
                        let len = (1 + rng.below(3)).min(bytes.len() - at);
                        bytes.splice(at..at + len, with.iter().copied());
                    }
                    1 => {
                        let len = (1 + rng.below(8)).min(bytes.len() - at);
                        bytes.drain(at..at + len);
                    }
                    _ => {
                        let len = (1 + rng.below(16)).min(bytes.len() - at);
                        let piece = bytes[at..at + len].to_vec();
                        bytes.splice(at..at, piece);
                    }
                }
                if bytes.is_empty() {
                    bytes.push(b'x');
                }
            }
            try_one(&bytes);
        }
    }
    assert!(inputs > 3000, "{inputs} inputs");
    // Some mutations keep a scene valid (in comments, say); most do not.
    assert!(parsed > 0 && parsed < inputs, "{parsed} of {inputs} parsed");
}
