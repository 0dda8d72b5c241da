//! The Standard Procedural Databases (Eric Haines, SPD 3.14): eleven
//! generators of benchmark scenes whose purpose is that everyone renders the
//! same scenes. Each generator lives in its own file and reproduces the
//! original program's output entity for entity, in the same order and with
//! the same numbers, as specified in `spec/spd-generators.md`.
//!
//! A generator streams its entities, in double precision, to a
//! `DatabaseSink`: rounded to `f32` into a `SceneSink` (`Generator::emit`),
//! so that huge sizes need not fit in memory, and collected into a `Scene`
//! by `Generator::generate`; or printed as the original programs print them
//! (`Generator::emit_original`), which reproduces their files byte for byte.
//!
//! Beside the eleven, glint has generators of its own for scenes that the
//! literature describes but the SPD does not hold (`extras`: `jitter`, the
//! shadow-cache article's polygon field). `find` knows them all;
//! `generators` lists only the SPD's, which the reference files check.

mod common;
mod database_sink;
mod original_text;
mod tessellate;

mod balls;
mod gears;
mod jacks;
mod jitter;
mod lattice;
mod mount;
mod rings;
mod shells;
mod sombrero;
mod teapot;
mod teapot_data;
mod tetra;
mod tree;

pub use crate::scene::{SceneSink, TreeBuilder};
pub use jitter::DEFAULT_SEED;
pub use original_text::OriginalNffStream;

use crate::error::{Error, Result};
use crate::scene::{PrimitiveCounts, Scene};
use common::Emitter;
use database_sink::{DatabaseSink, SceneOutput};

/// What a generator writes in curves mode, by kind (spd-generators.md §4).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Census {
    pub spheres: u64,
    pub cones: u64,
    pub polygons: u64,
    pub patches: u64,
}

/// One SPD database program.
pub struct Generator {
    pub name: &'static str,
    pub description: &'static str,
    /// The size factor the original program uses when given none.
    pub default_size: u32,
    /// The largest size accepted: where the database would pass 2⁴⁰
    /// primitives, or (mount) where the original arithmetic stops being
    /// defined.
    pub max_size: u32,
    /// The tessellation resolution of `--tessellate`: the SPD default 3,
    /// except that jacks always uses 2.
    tessellation: u32,
    /// Random (seeded) generators, for which `GenOptions::scale` and
    /// `GenOptions::seed` mean something; the SPD's ignore them.
    pub seeded: bool,
    run: fn(&mut Emitter, &GenOptions),
    census: fn(u32) -> Census,
}

impl std::fmt::Debug for Generator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Generator")
            .field("name", &self.name)
            .field("default_size", &self.default_size)
            .field("max_size", &self.max_size)
            .finish_non_exhaustive()
    }
}

/// How to run a generator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenOptions {
    /// The SPD size factor; what it controls differs per generator (its
    /// recursion depth, grid size, number of steps...).
    pub size: u32,
    /// Spheres and cones as smooth-shaded triangles instead of true
    /// primitives (the SPD's `-t`).
    pub tessellate: bool,
    /// Seeded generators only: the size of each object (jitter: a
    /// polygon's side, 0.2 for the article's "sparse" field, 1 "dense").
    pub scale: f64,
    /// Seeded generators only: the seed of their random numbers.
    pub seed: u64,
}

impl Default for GenOptions {
    /// Size 1, no tessellation, scale 1 and the default seed. A generator's
    /// own defaults are `Generator::default_options`.
    fn default() -> GenOptions {
        GenOptions {
            size: 1,
            tessellate: false,
            scale: 1.0,
            seed: DEFAULT_SEED,
        }
    }
}

/// The range of `GenOptions::scale` a seeded generator accepts: beyond it
/// the room or the polygons would be too large or too small for `f32`
/// geometry (and for the clean-up rule to keep every triangle).
pub const SCALE_RANGE: std::ops::RangeInclusive<f64> = 1e-3..=1e3;

static GENERATORS: [Generator; 11] = [
    Generator {
        name: "balls",
        description: "sphereflake: a fractal of spheres on spheres (depth)",
        default_size: 4,
        max_size: 12,
        tessellation: 3,
        seeded: false,
        run: |e, o| balls::emit(e, o.size),
        census: balls::census,
    },
    Generator {
        name: "gears",
        description: "an n × n × n array of glass and opaque gears",
        default_size: 4,
        max_size: 1960,
        tessellation: 3,
        seeded: false,
        run: |e, o| gears::emit(e, o.size),
        census: gears::census,
    },
    Generator {
        name: "mount",
        description: "fractal mountain with four glass spheres (levels)",
        default_size: 6,
        max_size: 15,
        tessellation: 3,
        seeded: false,
        run: |e, o| mount::emit(e, o.size),
        census: mount::census,
    },
    Generator {
        name: "rings",
        description: "a pyramid of rings of cylinders and spheres (layers)",
        default_size: 7,
        max_size: 3801,
        tessellation: 3,
        seeded: false,
        run: |e, o| rings::emit(e, o.size),
        census: rings::census,
    },
    Generator {
        name: "teapot",
        description: "the Newell teapot on a checkerboard (steps per patch)",
        default_size: 6,
        max_size: 130059,
        tessellation: 3,
        seeded: false,
        run: |e, o| teapot::emit(e, o.size),
        census: teapot::census,
    },
    Generator {
        name: "tetra",
        description: "Sierpinski tetrahedron of triangles (depth)",
        default_size: 6,
        max_size: 20,
        tessellation: 3,
        seeded: false,
        run: |e, o| tetra::emit(e, o.size),
        census: tetra::census,
    },
    Generator {
        name: "tree",
        description: "a branching tree of cones and spheres (depth)",
        default_size: 11,
        max_size: 38,
        tessellation: 3,
        seeded: false,
        run: |e, o| tree::emit(e, o.size),
        census: tree::census,
    },
    Generator {
        name: "shells",
        description: "a seashell spiral of spheres (steps 180·2^n)",
        default_size: 5,
        max_size: 32,
        tessellation: 3,
        seeded: false,
        run: |e, o| shells::emit(e, o.size),
        census: shells::census,
    },
    Generator {
        name: "lattice",
        description: "a cubic lattice of spheres joined by cylinders (cells)",
        default_size: 12,
        max_size: 6501,
        tessellation: 3,
        seeded: false,
        run: |e, o| lattice::emit(e, o.size),
        census: lattice::census,
    },
    Generator {
        name: "jacks",
        description: "recursive jacks of cylinders and spheres (levels)",
        default_size: 1,
        max_size: 13,
        tessellation: 2,
        seeded: false,
        run: |e, o| jacks::emit(e, o.size),
        census: jacks::census,
    },
    Generator {
        name: "sombrero",
        description: "a height field of triangles (grid 32·2^(n−1))",
        default_size: 1,
        max_size: 15,
        tessellation: 3,
        seeded: false,
        run: |e, o| sombrero::emit(e, o.size),
        census: sombrero::census,
    },
];

/// glint's own generators, which are not part of the SPD.
static EXTRAS: [Generator; 1] = [Generator {
    name: "jitter",
    description: "the shadow-cache article's field of n³ jittered polygons in a room with 15 lights (n per side)",
    default_size: 40,
    // 8·n³ + 6 polygons stays within 2⁴⁰ up to here.
    max_size: 5160,
    tessellation: 3,
    seeded: true,
    run: jitter::emit,
    census: jitter::census,
}];

/// Every SPD generator, in the SPD's order: the seven benchmark databases
/// first.
pub fn generators() -> &'static [Generator] {
    &GENERATORS
}

/// glint's own generators, which are not in the SPD (and have no reference
/// files).
pub fn extras() -> &'static [Generator] {
    &EXTRAS
}

/// The generator called `name` (ASCII case ignored), the SPD's or glint's.
pub fn find(name: &str) -> Option<&'static Generator> {
    GENERATORS
        .iter()
        .chain(&EXTRAS)
        .find(|g| g.name.eq_ignore_ascii_case(name))
}

/// Above this many objects `generate` lets the object list grow as it goes
/// instead of reserving it all up front.
const MAX_RESERVE: u64 = 1 << 26;

impl Generator {
    /// The options the original program runs with when given none.
    pub fn default_options(&self) -> GenOptions {
        GenOptions {
            size: self.default_size,
            ..GenOptions::default()
        }
    }

    fn check(&self, size: u32) -> Result<()> {
        if (1..=self.max_size).contains(&size) {
            Ok(())
        } else {
            Err(Error::Invalid(format!(
                "spd {}: size {size} is out of range 1..={}",
                self.name, self.max_size
            )))
        }
    }

    fn check_options(&self, options: &GenOptions) -> Result<()> {
        self.check(options.size)?;
        if self.seeded && !SCALE_RANGE.contains(&options.scale) {
            return Err(Error::Invalid(format!(
                "spd {}: scale {} is out of range {}..={}",
                self.name,
                options.scale,
                SCALE_RANGE.start(),
                SCALE_RANGE.end()
            )));
        }
        Ok(())
    }

    /// The database as a `Scene`, named `spd:NAME`, or `spd:NAME:SIZE` for
    /// a size other than the default; a seeded generator's scene with a
    /// scale or seed other than the defaults is `spd:NAME:SIZE:SCALE`, and
    /// `:SEED` after that for another seed.
    pub fn generate(&self, options: &GenOptions) -> Result<Scene> {
        self.check_options(options)?;
        let counts = self.primitive_counts(options)?;
        let defaults = GenOptions::default();
        let name = if self.seeded && options.seed != defaults.seed {
            format!(
                "spd:{}:{}:{}:{}",
                self.name, options.size, options.scale, options.seed
            )
        } else if self.seeded && options.scale != defaults.scale {
            format!("spd:{}:{}:{}", self.name, options.size, options.scale)
        } else if options.size == self.default_size {
            format!("spd:{}", self.name)
        } else {
            format!("spd:{}:{}", self.name, options.size)
        };
        let mut builder = TreeBuilder::new(name);
        builder.reserve(counts.total.min(MAX_RESERVE) as usize);
        self.emit(options, &mut builder)?;
        Ok(builder.finish())
    }

    /// Streams the entities to `sink` in file order without building a
    /// `Scene` (for huge sizes: balls at size 7 has 5.4 million spheres).
    /// Every number is rounded to `f32`, glint's precision.
    pub fn emit(&self, options: &GenOptions, sink: &mut dyn SceneSink) -> Result<()> {
        self.stream_to(options, &mut SceneOutput::new(sink))
    }

    /// Streams the database to `stream` as the original program writes it:
    /// its layout and its double-precision numbers printed with C's `%g`,
    /// the same text as the reference files, byte for byte.
    pub fn emit_original<W: std::io::Write>(
        &self,
        options: &GenOptions,
        stream: &mut OriginalNffStream<W>,
    ) -> Result<()> {
        self.stream_to(options, stream)
    }

    fn stream_to(&self, options: &GenOptions, sink: &mut dyn DatabaseSink) -> Result<()> {
        self.check_options(options)?;
        let tessellation = options.tessellate.then_some(self.tessellation);
        let mut emitter = Emitter::new(sink, tessellation);
        (self.run)(&mut emitter, options);
        Ok(())
    }

    /// The number of primitives (`s`, `c`, `p` and `pp` entities together)
    /// written at `size` in curves mode (spd-generators.md §4); 0 for a size
    /// the generator rejects.
    pub fn primitive_count(&self, size: u32) -> u64 {
        self.primitive_counts(&GenOptions {
            size,
            ..GenOptions::default()
        })
        .map_or(0, |c| c.total)
    }

    /// The primitives `generate` would produce, by kind; with `tessellate`,
    /// every sphere counts as 12·U² patches and every cone as 8·U.
    pub fn primitive_counts(&self, options: &GenOptions) -> Result<PrimitiveCounts> {
        self.check(options.size)?;
        let c = (self.census)(options.size);
        let counts = if options.tessellate {
            let u = self.tessellation;
            PrimitiveCounts {
                polygon: c.polygons,
                patch: c.patches
                    + c.spheres * tessellate::sphere_triangles(u)
                    + c.cones * tessellate::cone_triangles(u),
                ..PrimitiveCounts::default()
            }
        } else {
            PrimitiveCounts {
                sphere: c.spheres,
                polygon: c.polygons,
                patch: c.patches,
                cone: c.cones,
                ..PrimitiveCounts::default()
            }
        };
        Ok(PrimitiveCounts {
            total: counts.sphere + counts.polygon + counts.patch + counts.cone,
            ..counts
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::Shape;

    fn gen(name: &str) -> &'static Generator {
        find(name).unwrap()
    }

    fn options(size: u32, tessellate: bool) -> GenOptions {
        GenOptions {
            size,
            tessellate,
            ..GenOptions::default()
        }
    }

    #[test]
    fn registry_lists_the_eleven_in_spd_order() {
        let names: Vec<_> = generators().iter().map(|g| g.name).collect();
        assert_eq!(
            names,
            [
                "balls", "gears", "mount", "rings", "teapot", "tetra", "tree", "shells", "lattice",
                "jacks", "sombrero"
            ]
        );
        assert_eq!(find("Teapot").map(|g| g.name), Some("teapot"));
        assert!(find("sphereflake").is_none());
        assert!(generators().iter().all(|g| !g.seeded));
    }

    #[test]
    fn glint_generators_are_found_but_not_listed_with_the_spd() {
        let names: Vec<_> = extras().iter().map(|g| g.name).collect();
        assert_eq!(names, ["jitter"]);
        let jitter = find("JITTER").unwrap();
        assert!(jitter.seeded);
        assert!(generators().iter().all(|g| g.name != "jitter"));
        // The SPD generators take no scale, so any scale leaves them alone.
        let tetra = gen("tetra");
        let odd = GenOptions {
            scale: -3.0,
            seed: 5,
            ..tetra.default_options()
        };
        assert_eq!(
            tetra.generate(&odd).unwrap(),
            tetra.generate(&tetra.default_options()).unwrap()
        );
    }

    /// spd-generators.md §4, "Concrete values": (name, size, spheres,
    /// cones, polygons, patches).
    const TABLE: &[(&str, u32, u64, u64, u64, u64)] = &[
        ("balls", 1, 10, 0, 1, 0),
        ("balls", 2, 91, 0, 1, 0),
        ("balls", 3, 820, 0, 1, 0),
        ("balls", 4, 7381, 0, 1, 0),
        ("gears", 1, 0, 0, 147, 0),
        ("gears", 2, 0, 0, 1169, 0),
        ("gears", 3, 0, 0, 3943, 0),
        ("gears", 4, 0, 0, 9345, 0),
        ("mount", 1, 4, 0, 8, 0),
        ("mount", 3, 4, 0, 128, 0),
        ("mount", 6, 4, 0, 8192, 0),
        ("rings", 1, 30, 30, 1, 0),
        ("rings", 3, 420, 420, 1, 0),
        ("rings", 7, 4200, 4200, 1, 0),
        ("teapot", 1, 0, 0, 1, 56),
        ("teapot", 2, 0, 0, 4, 240),
        ("teapot", 3, 0, 0, 9, 552),
        ("teapot", 6, 0, 0, 36, 2256),
        ("tetra", 1, 0, 0, 4, 0),
        ("tetra", 3, 0, 0, 64, 0),
        ("tetra", 6, 0, 0, 4096, 0),
        ("tree", 1, 3, 3, 1, 0),
        ("tree", 3, 15, 15, 1, 0),
        ("tree", 11, 4095, 4095, 1, 0),
        ("shells", 1, 361, 0, 0, 0),
        ("shells", 3, 1441, 0, 0, 0),
        ("shells", 5, 5761, 0, 0, 0),
        ("lattice", 1, 8, 12, 0, 0),
        ("lattice", 3, 64, 144, 0, 0),
        ("lattice", 12, 2197, 6084, 0, 0),
        ("jacks", 1, 6, 3, 0, 0),
        ("jacks", 2, 54, 27, 0, 0),
        ("jacks", 3, 438, 219, 0, 0),
        ("sombrero", 1, 0, 0, 1922, 0),
        ("sombrero", 2, 0, 0, 7938, 0),
        ("sombrero", 3, 0, 0, 32258, 0),
    ];

    #[test]
    fn counts_follow_the_spd_table_and_the_generated_scenes() {
        for &(name, size, sphere, cone, polygon, patch) in TABLE {
            let g = gen(name);
            let total = sphere + cone + polygon + patch;
            assert_eq!(g.primitive_count(size), total, "{name} {size}");
            let scene = g.generate(&options(size, false)).unwrap();
            let got = scene.primitive_counts();
            assert_eq!(
                (got.sphere, got.cone, got.polygon, got.patch, got.total),
                (sphere, cone, polygon, patch, total),
                "{name} {size}"
            );
        }
    }

    #[test]
    fn sizes_out_of_range_are_rejected() {
        for g in generators() {
            for size in [0, g.max_size + 1] {
                assert!(
                    matches!(g.generate(&options(size, false)), Err(Error::Invalid(_))),
                    "{} {size}",
                    g.name
                );
                assert_eq!(g.primitive_count(size), 0);
            }
        }
        assert!(gen("mount").primitive_counts(&options(16, false)).is_err());
    }

    #[test]
    fn size_limits_sit_where_the_database_passes_two_to_the_forty() {
        for g in generators() {
            let at_max = (g.census)(g.max_size);
            let total = at_max.spheres + at_max.cones + at_max.polygons + at_max.patches;
            assert!(total <= 1 << 40, "{}", g.name);
            if g.name != "mount" {
                let over = (g.census)(g.max_size + 1);
                let total = over.spheres + over.cones + over.polygons + over.patches;
                assert!(total > 1 << 40, "{}", g.name);
            }
        }
    }

    #[test]
    fn tessellated_balls_and_tree_are_only_polygons_and_patches() {
        for (name, size, spheres, cones) in [("balls", 2, 91, 0), ("tree", 3, 15, 15)] {
            let o = options(size, true);
            let scene = gen(name).generate(&o).unwrap();
            let c = scene.primitive_counts();
            assert_eq!((c.sphere, c.cone, c.polygon), (0, 0, 1), "{name}");
            // Resolution 3: 12·3² triangles per sphere, 8·3 per cone.
            assert_eq!(c.patch, spheres * 108 + cones * 24, "{name}");
            assert_eq!(gen(name).primitive_counts(&o).unwrap(), c);
            for o in scene.flat_primitives() {
                if let Shape::Patch(p) = &o.shape {
                    assert_eq!(p.vertices.len(), 3);
                    assert!(p.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-5));
                }
            }
        }
    }

    #[test]
    fn tessellation_keeps_each_sphere_on_its_sphere() {
        let curves = gen("balls").generate(&options(1, false)).unwrap();
        let tess = gen("balls").generate(&options(1, true)).unwrap();
        let spheres: Vec<_> = curves
            .flat_primitives()
            .into_iter()
            .filter_map(|o| match &o.shape {
                Shape::Sphere(s) => Some(*s),
                _ => None,
            })
            .collect();
        let patches: Vec<_> = tess.flat_primitives().into_iter().skip(1).collect();
        for (k, chunk) in patches.chunks(108).enumerate() {
            let s = spheres[k];
            for o in chunk {
                let Shape::Patch(p) = &o.shape else {
                    panic!("not a patch")
                };
                for v in &p.vertices {
                    assert!(((*v - s.center).length() - s.radius).abs() < 1e-5);
                }
            }
        }
        // The same materials, in the same places.
        assert_eq!(curves.materials, tess.materials);
    }

    #[test]
    fn tessellated_jacks_uses_resolution_two() {
        let scene = gen("jacks").generate(&options(1, true)).unwrap();
        assert_eq!(scene.primitive_counts().patch, 6 * 48 + 3 * 16);
    }

    #[test]
    fn scene_names_mention_sizes_other_than_the_default() {
        let g = gen("tetra");
        assert_eq!(g.generate(&g.default_options()).unwrap().name, "spd:tetra");
        assert_eq!(g.generate(&options(2, false)).unwrap().name, "spd:tetra:2");
    }

    #[test]
    fn materials_mirror_the_f_lines() {
        // rings: one wall material and six per ring object.
        let scene = gen("rings").generate(&options(2, false)).unwrap();
        assert_eq!(scene.materials.len(), 1 + 6 * 5);
        // lattice: one per primitive.
        let scene = gen("lattice").generate(&options(2, false)).unwrap();
        assert_eq!(scene.materials.len(), scene.world.len());
        assert!(scene
            .flat_primitives()
            .into_iter()
            .enumerate()
            .all(|(i, o)| o.material() as usize == i));
    }
}
