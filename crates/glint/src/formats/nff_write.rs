//! NFF writer: prints a `Scene` as NFF that the SPD tools and other NFF
//! readers accept (nff.md, "Writing NFF"), and that `formats::nff` reads
//! back into an equal `Scene`.
//!
//! Layout follows the SPD programs' output: `b`, the `v` block with one
//! sub-keyword per line, the lights, then the objects, with an `f` line
//! wherever the material changes. Every number is printed in the shortest
//! form that reads back to the same `f32`, so nothing is lost. Polyhedra,
//! which NFF lacks, are written as glint's extension `ph`
//! (docs/nff-extensions.md), which only glint reads.

use std::fmt;
use std::io::{self, Write};

use crate::math::Vec3;
use crate::scene::{Camera, Light, Material, Node, PrimitiveNode, Scene, SceneSink};
use crate::shapes::Shape;

/// Writes `scene` as NFF to `out`.
///
/// Non-finite numbers, which no NFF reader accepts, are printed as Rust
/// spells them (`NaN`, `inf`) and so fail on reading, not here.
pub fn write(scene: &Scene, out: &mut impl Write) -> io::Result<()> {
    // Callers may hand in an unbuffered file; NFF is many tiny writes.
    let mut out = io::BufWriter::new(out);
    write_background(&mut out, scene.background)?;
    write_view(&mut out, &scene.camera)?;
    for light in &scene.lights {
        write_light(&mut out, light)?;
    }

    // The reader adds a material per `f`, in file order. Materials are
    // therefore written in table order, including any no object uses (as
    // after two `f` in a row), so that a read scene reads back with the same
    // table and indices. Only an object whose material comes earlier in the
    // table than one already written needs that `f` repeated.
    let mut written = 0usize;
    let mut current: Option<u32> = None;
    for object in flat_primitives(scene)? {
        let material = object.surface.unwrap_or(0);
        if current != Some(material) {
            let index = material as usize;
            match scene.materials.get(index) {
                // Past the table: a bug in whoever made the scene; the
                // default is what a reader would have used.
                None => write_material(&mut out, &Material::default())?,
                Some(_) if index >= written => {
                    for material in &scene.materials[written..=index] {
                        write_material(&mut out, material)?;
                    }
                    written = index + 1;
                }
                Some(material) => write_material(&mut out, material)?,
            }
            current = Some(material);
        }
        write_shape(&mut out, &object.shape)?;
    }
    for material in scene.materials.get(written..).unwrap_or_default() {
        write_material(&mut out, material)?;
    }
    out.flush()
}

/// The world's primitives in order, aggregates opened; an error for what
/// NFF cannot express (instances, CSG, primitives other than its own).
fn flat_primitives(scene: &Scene) -> io::Result<Vec<&PrimitiveNode>> {
    let mut out = Vec::new();
    let mut stack: Vec<&Node> = scene.world.iter().rev().collect();
    while let Some(node) = stack.pop() {
        match node {
            Node::Primitive(p) if p.shape.keyword().is_some() => out.push(p),
            Node::Aggregate(a) => stack.extend(a.children.iter().rev()),
            other => {
                let what = match other {
                    Node::Primitive(p) => p.shape.name(),
                    Node::Csg(_) => "a CSG operation",
                    _ => "an instance",
                };
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    format!("NFF cannot express {what}"),
                ));
            }
        }
    }
    Ok(out)
}

/// The NFF text of `scene`.
pub fn to_string(scene: &Scene) -> String {
    let mut bytes = Vec::new();
    // Writing to memory cannot fail, and every byte written is UTF-8.
    let _ = write(scene, &mut bytes);
    String::from_utf8(bytes).unwrap_or_default()
}

fn write_background(out: &mut impl Write, bg: Vec3) -> io::Result<()> {
    writeln!(out, "b {}", Xyz(bg))
}

fn write_view(out: &mut impl Write, c: &Camera) -> io::Result<()> {
    writeln!(out, "v")?;
    writeln!(out, "from {}", Xyz(c.from))?;
    writeln!(out, "at {}", Xyz(c.at))?;
    writeln!(out, "up {}", Xyz(c.up))?;
    writeln!(out, "angle {}", Num(c.angle))?;
    writeln!(out, "hither {}", Num(c.hither))?;
    writeln!(out, "resolution {} {}", c.width, c.height)
}

fn write_light(out: &mut impl Write, light: &Light) -> io::Result<()> {
    let Some(position) = light.position() else {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "NFF cannot express a directional light",
        ));
    };
    if light.color == Vec3::ONE {
        writeln!(out, "l {}", Xyz(position))
    } else {
        writeln!(out, "l {} {}", Xyz(position), Xyz(light.color))
    }
}

/// Writes entities as a generator sends them, without holding a `Scene`:
/// how `glint gen` prints databases larger than memory. A `SceneSink`
/// cannot fail, so the first write error is kept and returned by `finish`,
/// and nothing more is written after it.
pub struct NffStream<W: Write> {
    out: io::BufWriter<W>,
    error: Option<io::Error>,
}

impl<W: Write> NffStream<W> {
    pub fn new(out: W) -> NffStream<W> {
        NffStream {
            out: io::BufWriter::with_capacity(1 << 16, out),
            error: None,
        }
    }

    fn put(&mut self, f: impl FnOnce(&mut io::BufWriter<W>) -> io::Result<()>) {
        if self.error.is_none() {
            if let Err(e) = f(&mut self.out) {
                self.error = Some(e);
            }
        }
    }

    /// Flushes and returns the writer, or the first error met.
    pub fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.into_inner().map_err(|e| e.into_error())
    }
}

impl<W: Write> SceneSink for NffStream<W> {
    fn background(&mut self, color: Vec3) {
        self.put(|o| write_background(o, color));
    }
    fn view(&mut self, camera: &Camera) {
        self.put(|o| write_view(o, camera));
    }
    fn light(&mut self, light: &Light) {
        self.put(|o| write_light(o, light));
    }
    fn material(&mut self, material: &Material) {
        self.put(|o| write_material(o, material));
    }
    fn object(&mut self, shape: Shape) {
        self.put(|o| write_shape(o, &shape));
    }
}

fn write_material(out: &mut impl Write, m: &Material) -> io::Result<()> {
    writeln!(
        out,
        "f {} {} {} {} {} {}",
        Xyz(m.color),
        Num(m.kd),
        Num(m.ks),
        Num(m.shine),
        Num(m.transmittance),
        Num(m.ior)
    )
}

fn write_shape(out: &mut impl Write, shape: &Shape) -> io::Result<()> {
    match shape {
        Shape::Sphere(s) => {
            let r = if s.inside_only { -s.radius } else { s.radius };
            writeln!(out, "s {} {}", Xyz(s.center), Num(r))
        }
        Shape::Cone(c) => {
            // Both radii negative mark an inside-only cone.
            let sign = if c.inside_only { -1.0 } else { 1.0 };
            writeln!(
                out,
                "c {} {} {} {}",
                Xyz(c.base),
                Num(sign * c.base_radius),
                Xyz(c.apex),
                Num(sign * c.apex_radius)
            )
        }
        Shape::Polygon(p) => {
            writeln!(out, "p {}", p.vertices.len())?;
            for &v in &p.vertices {
                writeln!(out, "{}", Xyz(v))?;
            }
            Ok(())
        }
        Shape::Patch(p) => {
            writeln!(out, "pp {}", p.vertices.len())?;
            for (&v, &n) in p.vertices.iter().zip(&p.normals) {
                writeln!(out, "{} {}", Xyz(v), Xyz(n))?;
            }
            Ok(())
        }
        // glint's extension (docs/nff-extensions.md), one plane a line.
        Shape::Polyhedron(p) => {
            writeln!(out, "ph {}", p.planes().len())?;
            for plane in p.planes() {
                writeln!(out, "{} {}", Xyz(plane.normal), Num(plane.offset))?;
            }
            Ok(())
        }
        #[allow(unreachable_patterns)]
        other => Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("NFF cannot express a {}", other.name()),
        )),
    }
}

/// An `f32` in the shortest text that reads back to the same value. Plain
/// `{}` for ordinary magnitudes, as the SPD files print them; exponent form
/// far from 1, where `{}` would spell out dozens of zeros (`1e-30`).
pub(crate) struct Num(pub(crate) f32);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let magnitude = self.0.abs();
        if magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// Three numbers separated by spaces: a point, vector or colour.
pub(crate) struct Xyz(pub(crate) Vec3);

impl fmt::Display for Xyz {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "{} {} {}", Num(self.0.x), Num(self.0.y), Num(self.0.z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::nff::{parse, NffOptions};
    use crate::math::Color;
    use crate::scene::{Camera, Light, Node};
    use crate::shapes::{Cone, Patch, Polygon, Sphere};

    fn read(text: &str) -> Scene {
        match parse(text, "t.nff", &NffOptions::default()) {
            Ok(s) => s.scene,
            Err(e) => panic!("{e}\n{text}"),
        }
    }

    /// Written and read back, `scene` must come back equal.
    fn assert_round_trip(scene: &Scene) {
        let text = to_string(scene);
        let mut again = read(&text);
        again.name = scene.name.clone();
        assert_eq!(&again, scene, "{text}");
    }

    const EVERYTHING: &str = "b 0.078 0.361 0.753\nv\nfrom 1.02285 -3.17715 -2.17451\nat -0.004103 -0.004103 0.216539\n\
        up -0.816497 -0.816497 0.816497\nangle 45\nhither 1\nresolution 640 480\nl 2 -18 -5\nl 1 1 1 0.5 0.25 0.125\n\
        s 0 0 0 1\nf 1 0.2 0.2 1 0 100000 0 0\ns 1 2 3 -0.5\nc 0 0 0 -1 0 0 2 -0.25\nc 0 0 0 1 0 0 2 0\n\
        f 1 1 1 0.5 0.5 4.81884 0 0\nf 0.5 0.5 0.5 0.5 0.5 4.81884 0.9 1.5\np 4\n-4 -4 0\n4 -4 0\n4 4 0\n-4 4 0\n\
        pp 3\n1.4 0 2.4 -0.902861 -0 -0.429934\n1.3 0.5 2.4 -0.8 0.3 -0.5\n1.4 0.1 2.3 0.1 0.2 0.3\n\
        s 5.14416e-18 1e-30 -3e30 1e-7\nf 0 0 0 0 0 0 0 0\n";

    #[test]
    fn a_read_scene_reads_back_equal() {
        let scene = read(EVERYTHING);
        // The unused material between two `f` lines and the trailing one
        // survive too.
        assert_eq!(scene.materials.len(), 5);
        assert_round_trip(&scene);
    }

    #[test]
    fn writing_is_stable() {
        let once = to_string(&read(EVERYTHING));
        assert_eq!(to_string(&read(&once)), once);
    }

    #[test]
    fn layout_matches_the_spd_programs() {
        let scene = read("b 0.1 0.2 0.3\nv from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 resolution 4 2\nl 1 2 3\n\
             f 1 0.2 0.2 1 0 100000 0 0\ns 0 0 0 -1\nc 0 0 0 1 0 0 1 0.5\np 3 0 0 0 1 0 0 0 1 0\npp 3 0 0 0 0 0 1 1 0 0 0 0 1 0 1 0 0 0 1\n");
        let expected = "b 0.1 0.2 0.3\nv\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 4 2\nl 1 2 3\n\
             f 1 0.2 0.2 1 0 100000 0 0\ns 0 0 0 -1\nc 0 0 0 1 0 0 1 0.5\np 3\n0 0 0\n1 0 0\n0 1 0\npp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n";
        assert_eq!(to_string(&scene), expected);
    }

    #[test]
    fn polyhedra_are_written_as_ph_with_unit_normals_and_read_back_equal() {
        let scene = read(
            "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 resolution 4 2\n\
             ph 5\n0 0 -2 0\n0 -1 0 0\n-1 0 0 0\n3 4 0 5\n1 1 1 3\n",
        );
        let text = to_string(&scene);
        assert!(
            text.contains("ph 5\n0 0 -1 0\n0 -1 0 0\n-1 0 0 0\n0.6 0.8 0 1\n"),
            "{text}"
        );
        assert_round_trip(&scene);
        assert_eq!(to_string(&read(&text)), text);
    }

    #[test]
    fn extreme_magnitudes_use_exponents_and_round_trip() {
        for v in [
            5.14416e-18f32,
            1e-30,
            -3e30,
            f32::MAX,
            f32::MIN_POSITIVE,
            1e-45,
            123456.79,
            0.1,
            -0.0,
        ] {
            let text = Num(v).to_string();
            assert_eq!(
                text.parse::<f32>().unwrap().to_bits(),
                v.to_bits(),
                "{text}"
            );
            assert!(text.len() <= 15, "{text}");
        }
        assert_eq!(Num(0.5).to_string(), "0.5");
        assert_eq!(Num(100000.0).to_string(), "100000");
        assert_eq!(Num(5.14416e-18).to_string(), "5.14416e-18");
    }

    #[test]
    fn a_built_scene_with_inside_only_shapes_and_material_changes_round_trips() {
        let red = Material {
            color: Color::new(1.0, 0.0, 0.0),
            ..Material::default()
        };
        let glass = Material {
            color: Color::ONE,
            kd: 0.1,
            ks: 0.9,
            shine: 30.0,
            transmittance: 0.8,
            ior: 1.52,
        };
        let objects = vec![
            Node::primitive(
                Shape::Sphere(Sphere::new(Vec3::new(1.0, 2.0, 3.0), 0.75, true)),
                0,
            ),
            Node::primitive(
                Shape::Cone(Box::new(Cone::new(
                    Vec3::ZERO,
                    1.0,
                    Vec3::new(0.0, 1.0 / 3.0, 2.0),
                    0.0,
                    true,
                ))),
                0,
            ),
            Node::primitive(
                Shape::Polygon(Polygon::new(vec![
                    Vec3::ZERO,
                    Vec3::X,
                    Vec3::new(0.1, 0.7, 0.0),
                ])),
                1,
            ),
            Node::primitive(
                Shape::Patch(Box::new(Patch::new(
                    vec![Vec3::ZERO, Vec3::X, Vec3::Y],
                    vec![Vec3::new(0.3, 0.1, 1.0), Vec3::Z, Vec3::new(-0.2, 0.4, 0.9)],
                ))),
                1,
            ),
            Node::primitive(Shape::Sphere(Sphere::new(Vec3::ZERO, 0.1, false)), 0),
        ];
        let scene = Scene {
            name: "built".into(),
            camera: Camera {
                width: 320,
                height: 200,
                angle: 30.5,
                ..Camera::default()
            },
            background: Color::new(0.0, 0.25, 1.0 / 3.0),
            lights: vec![
                Light::point(Vec3::new(-1.0, 10.0, 5.5), Color::ONE),
                Light::point(Vec3::new(3.0, 3.0, 3.0), Color::new(0.9, 0.8, 0.7)),
            ],
            materials: vec![red, glass],
            world: objects,
            ..Scene::default()
        };
        // The last object goes back to material 0, which the writer repeats;
        // reading back then adds a third material. Everything but the table
        // layout must survive.
        let again = read(&to_string(&scene));
        assert_eq!(again.camera, scene.camera);
        assert_eq!(again.background, scene.background);
        assert_eq!(again.lights, scene.lights);
        assert_eq!(again.materials, [red, glass, red]);
        for (a, b) in again
            .flat_primitives()
            .into_iter()
            .zip(scene.flat_primitives())
        {
            assert_eq!(a.shape, b.shape);
            assert_eq!(
                again.materials[a.material() as usize],
                scene.materials[b.material() as usize]
            );
        }
        assert_eq!(again.world.len(), scene.world.len());
        // Objects in table order round-trip exactly.
        let mut ordered = scene.clone();
        ordered.world.pop();
        assert_round_trip(&ordered);
    }

    #[test]
    fn streaming_a_generator_writes_what_the_scene_writer_writes() {
        for name in ["balls", "rings", "teapot", "jacks"] {
            let generator = crate::spd::find(name).unwrap();
            let options = generator.default_options();
            let mut stream = NffStream::new(Vec::new());
            generator.emit(&options, &mut stream).unwrap();
            let streamed = String::from_utf8(stream.finish().unwrap()).unwrap();
            let scene = generator.generate(&options).unwrap();
            assert_eq!(streamed, to_string(&scene), "{name}");
        }
    }

    #[test]
    fn a_stream_keeps_its_first_write_error() {
        #[derive(Debug)]
        struct Full;
        impl Write for Full {
            fn write(&mut self, _: &[u8]) -> io::Result<usize> {
                Err(io::Error::other("disk full"))
            }
            fn flush(&mut self) -> io::Result<()> {
                Ok(())
            }
        }
        let mut stream = NffStream::new(Full);
        let generator = crate::spd::find("balls").unwrap();
        generator
            .emit(&generator.default_options(), &mut stream)
            .unwrap();
        assert_eq!(stream.finish().unwrap_err().to_string(), "disk full");
    }

    #[test]
    fn a_material_index_past_the_table_writes_the_default() {
        let scene = Scene {
            world: vec![Node::primitive(
                Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)),
                7,
            )],
            ..Scene::default()
        };
        let again = read(&to_string(&scene));
        assert_eq!(again.materials, [Material::default()]);
    }

    #[test]
    fn what_nff_cannot_express_is_named() {
        use crate::scene::{Csg, CsgOp, Instance, ObjectId};
        use crate::shapes::Torus;
        let ball = || Node::primitive(Shape::Sphere(Sphere::new(Vec3::ZERO, 1.0, false)), 0);
        let csg = Node::Csg(Box::new(Csg {
            op: CsgOp::Union,
            operands: [ball(), ball()],
            surface: None,
        }));
        let instance = Node::Instance(Box::new(Instance {
            object: ObjectId(0),
            transform: Default::default(),
            surface: None,
            textures: Vec::new(),
        }));
        let torus = Node::primitive(
            Shape::Torus(Box::new(Torus::new(Vec3::ZERO, Vec3::Z, 2.0, 0.5).unwrap())),
            0,
        );
        for (node, what) in [
            (csg, "a CSG operation"),
            (instance, "an instance"),
            (torus, "torus"),
        ] {
            let scene = Scene {
                world: vec![ball(), node],
                ..Scene::default()
            };
            let err = write(&scene, &mut Vec::new()).unwrap_err();
            assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
            assert_eq!(err.to_string(), format!("NFF cannot express {what}"));
        }
    }
}
