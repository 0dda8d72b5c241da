//! `glint info`: what a scene holds, without rendering it.

use clap::Args;

use crate::options::ReadOptions;
use crate::source;

#[derive(Args, Debug)]
pub struct InfoArgs {
    /// NFF or Rayshade (.ray) file, - for NFF on standard input, or spd:NAME[:SIZE] (default: spd:balls)
    pub scene: Option<String>,
    #[command(flatten)]
    pub reading: ReadOptions,
}

fn v3(v: glint::Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

pub fn run(args: &InfoArgs) -> Result<(), crate::Failure> {
    let loaded = source::load(args.scene.as_deref(), &args.reading.load())?;
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    let s = &loaded.scene;
    let p = s.primitive_counts();
    let mut text = String::new();
    outln!(text, "scene       {}", s.name);
    out!(
        text,
        "primitives  {} total: {} spheres, {} polygons, {} patches, {} cones",
        p.total,
        p.sphere,
        p.polygon,
        p.patch,
        p.cone
    );
    if p.polyhedron > 0 {
        out!(text, ", {} polyhedra", p.polyhedron);
    }
    for (kind, n) in &p.others {
        out!(text, ", {n} {kind}");
    }
    outln!(text);
    let t = s.tree_counts();
    if t.instances + t.csg + t.definitions > 0 {
        outln!(
            text,
            "tree        {} definitions, {} instances, {} CSG operations, {} aggregates",
            t.definitions,
            t.instances,
            t.csg,
            t.aggregates
        );
    }
    let b = s.bounds();
    if b.is_empty() {
        outln!(text, "bounds      (empty)");
    } else {
        outln!(text, "bounds      {}  to  {}", v3(b.min), v3(b.max));
    }
    let c = &s.camera;
    outln!(
        text,
        "camera      from {}  at {}  up {}",
        v3(c.from),
        v3(c.at),
        v3(c.up)
    );
    outln!(
        text,
        "            angle {}°  hither {}  resolution {} x {}",
        c.angle,
        c.hither,
        c.width,
        c.height
    );
    outln!(text, "background  {}", v3(s.background));
    if s.rules == glint::scene::ShadingRules::Rayshade {
        outln!(
            text,
            "lights      {} (ambient {}); {} surfaces",
            s.lights.len(),
            v3(s.ambient),
            s.surfaces.len()
        );
    } else {
        outln!(
            text,
            "lights      {} (each and the ambient at intensity {:.4})",
            s.lights.len(),
            s.light_intensity()
        );
    }
    for (i, l) in s.lights.iter().enumerate() {
        let place = match l.kind {
            glint::scene::LightKind::Directional { direction } => {
                format!("towards {}", v3(direction))
            }
            _ => format!("at {}", v3(l.position().unwrap_or_default())),
        };
        outln!(text, "  {:>3}  {}  colour {}", i, place, v3(l.color));
    }
    let mut used = vec![0u64; s.materials.len()];
    let mut stack: Vec<&glint::Node> = s.world.iter().collect();
    while let Some(node) = stack.pop() {
        match node {
            glint::Node::Primitive(p) => {
                if let Some(u) = p.surface.and_then(|m| used.get_mut(m as usize)) {
                    *u += 1;
                }
            }
            glint::Node::Aggregate(a) => stack.extend(&a.children),
            _ => {}
        }
    }
    if s.rules == glint::scene::ShadingRules::Rayshade {
        return crate::emit(&text);
    }
    outln!(text, "materials   {}", s.materials.len());
    for (i, (m, n)) in s.materials.iter().zip(&used).enumerate() {
        outln!(
            text,
            "  {:>3}  colour {}  Kd {} Ks {} Shine {} T {} ior {}  ({} objects)",
            i,
            v3(m.color),
            m.kd,
            m.ks,
            m.shine,
            m.transmittance,
            m.ior,
            n
        );
    }
    crate::emit(&text)
}
