//! What a scene holds, as text: the report of `glint info` (and of
//! Python's `Scene.info()`), from the scene alone, without compiling it.

use std::fmt::Write as _;

use super::{LightKind, Node, Scene, ShadingRules};
use crate::math::Vec3;

fn v3(v: Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// The report, a line per fact, ending in a newline.
pub fn describe(s: &Scene) -> String {
    let p = s.primitive_counts();
    let mut text = String::new();
    let _ = writeln!(text, "scene       {}", s.name);
    let _ = write!(
        text,
        "primitives  {} total: {} spheres, {} polygons, {} patches, {} cones",
        p.total, p.sphere, p.polygon, p.patch, p.cone
    );
    if p.polyhedron > 0 {
        let _ = write!(text, ", {} polyhedra", p.polyhedron);
    }
    for (kind, n) in &p.others {
        let _ = write!(text, ", {n} {kind}");
    }
    text.push('\n');
    let t = s.tree_counts();
    if t.instances + t.csg + t.definitions > 0 {
        let _ = writeln!(
            text,
            "tree        {} definitions, {} instances, {} CSG operations, {} aggregates",
            t.definitions, t.instances, t.csg, t.aggregates
        );
    }
    let b = s.bounds();
    if b.is_empty() {
        let _ = writeln!(text, "bounds      (empty)");
    } else {
        let _ = writeln!(text, "bounds      {}  to  {}", v3(b.min), v3(b.max));
    }
    let c = &s.camera;
    let _ = writeln!(
        text,
        "camera      from {}  at {}  up {}",
        v3(c.from),
        v3(c.at),
        v3(c.up)
    );
    let _ = writeln!(
        text,
        "            angle {}°  hither {}  resolution {} x {}",
        c.angle, c.hither, c.width, c.height
    );
    // The part of the picture a file's `window` and `crop` select.
    match crate::render::Window::of_scene(&s.options, c.width, c.height) {
        Ok(Some(w)) => {
            let _ = writeln!(
                text,
                "            renders {} x {} pixels of it: x {}..{}, y {}..{} (window and crop)",
                w.width(),
                w.height(),
                w.x0,
                w.x1,
                w.y0,
                w.y1
            );
        }
        Ok(None) => {}
        Err(e) => {
            let _ = writeln!(text, "            {e}");
        }
    }
    let _ = writeln!(text, "background  {}", v3(s.background));
    if s.rules == ShadingRules::Rayshade {
        let _ = writeln!(
            text,
            "lights      {} (ambient {}); {} surfaces",
            s.lights.len(),
            v3(s.ambient),
            s.surfaces.len()
        );
    } else {
        let _ = writeln!(
            text,
            "lights      {} (each and the ambient at intensity {:.4})",
            s.lights.len(),
            s.light_intensity()
        );
    }
    for (i, l) in s.lights.iter().enumerate() {
        let place = match l.kind {
            LightKind::Directional { direction } => {
                format!("towards {}", v3(direction))
            }
            _ => format!("at {}", v3(l.position().unwrap_or_default())),
        };
        let _ = writeln!(text, "  {:>3}  {}  colour {}", i, place, v3(l.color));
    }
    let mut used = vec![0u64; s.materials.len()];
    let mut stack: Vec<&Node> = s.world.iter().collect();
    while let Some(node) = stack.pop() {
        match node {
            Node::Primitive(p) => {
                if let Some(u) = p.surface.and_then(|m| used.get_mut(m as usize)) {
                    *u += 1;
                }
            }
            Node::Aggregate(a) => stack.extend(&a.children),
            _ => {}
        }
    }
    if s.rules == ShadingRules::Rayshade {
        return text;
    }
    let _ = writeln!(text, "materials   {}", s.materials.len());
    for (i, (m, n)) in s.materials.iter().zip(&used).enumerate() {
        let _ = writeln!(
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
    text
}
