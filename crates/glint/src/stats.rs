//! Statistics of a render, as ray tracing research reports them (SPD
//! procedure, items 12–14): rays by kind, intersection tests and hits per
//! primitive type, bounding-box tests, and times.
//!
//! Each render thread counts into its own `Counters` (plain integers, no
//! atomics, so counting costs next to nothing) and the counters are summed
//! at the end. `StatsReport` is the JSON schema of DESIGN.md; its key names
//! are part of the interface.

use serde::Serialize;
use std::collections::BTreeMap;
use std::ops::AddAssign;

use crate::scene::PrimitiveCounts;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counters {
    pub eye: u64,
    pub eye_hit: u64,
    pub reflect: u64,
    pub refract: u64,
    pub shadow: u64,
    pub shadow_blocked: u64,
    /// Hits on transmitters where no refraction ray could leave.
    pub total_internal: u64,
    pub sphere_tests: u64,
    pub polygon_tests: u64,
    pub triangle_tests: u64,
    pub cone_tests: u64,
    pub polyhedron_tests: u64,
    pub bbox_tests: u64,
    /// Ray/bounding-volume tests of the slab hierarchy (seven slab pairs
    /// each; boxes are counted in `bbox_tests`).
    pub volume_tests: u64,
    pub sphere_hits: u64,
    pub polygon_hits: u64,
    pub triangle_hits: u64,
    pub cone_hits: u64,
    pub polyhedron_hits: u64,
    /// Grid cells entered by rays (uniform grid).
    pub cells_visited: u64,
    /// References skipped because the primitive was already tested by the
    /// same ray (ray-id mailboxes).
    pub mailbox_skips: u64,
    /// Shadow rays tested first against the light's last blocker, and how
    /// many it blocked (shadow cache).
    pub object_tests: u64,
    pub object_hits: u64,
    /// Shadow rays tested against the other objects of the last blocker's
    /// voxel after the last blocker missed, and how many they blocked.
    pub voxel_tests: u64,
    pub voxel_hits: u64,
    /// Rays moved into an instance's object, and those that hit in it.
    pub instance_tests: u64,
    pub instance_hits: u64,
    /// CSG operations tested, and those that reported a surface.
    pub csg_tests: u64,
    pub csg_hits: u64,
    /// Operand crossings the CSG walks asked for (one nearest-hit query
    /// of an operand each): what a CSG test costs.
    pub csg_crossings: u64,
    /// Tests and hits of the primitives of `simple_primitives!`, by
    /// `SimpleKind`.
    pub simple_tests: [u64; 16],
    pub simple_hits: [u64; 16],
    /// Wireframe mode: projected segments drawn (after clipping).
    pub segments: u64,
    /// Wireframe and hidden-line modes: pixels drawn as lines.
    pub line_pixels: u64,
}

impl AddAssign for Counters {
    fn add_assign(&mut self, o: Counters) {
        self.eye += o.eye;
        self.eye_hit += o.eye_hit;
        self.reflect += o.reflect;
        self.refract += o.refract;
        self.shadow += o.shadow;
        self.shadow_blocked += o.shadow_blocked;
        self.total_internal += o.total_internal;
        self.sphere_tests += o.sphere_tests;
        self.polygon_tests += o.polygon_tests;
        self.triangle_tests += o.triangle_tests;
        self.cone_tests += o.cone_tests;
        self.polyhedron_tests += o.polyhedron_tests;
        self.bbox_tests += o.bbox_tests;
        self.volume_tests += o.volume_tests;
        self.sphere_hits += o.sphere_hits;
        self.polygon_hits += o.polygon_hits;
        self.triangle_hits += o.triangle_hits;
        self.cone_hits += o.cone_hits;
        self.polyhedron_hits += o.polyhedron_hits;
        self.cells_visited += o.cells_visited;
        self.mailbox_skips += o.mailbox_skips;
        self.object_tests += o.object_tests;
        self.object_hits += o.object_hits;
        self.voxel_tests += o.voxel_tests;
        self.voxel_hits += o.voxel_hits;
        self.instance_tests += o.instance_tests;
        self.instance_hits += o.instance_hits;
        self.csg_tests += o.csg_tests;
        self.csg_hits += o.csg_hits;
        self.csg_crossings += o.csg_crossings;
        self.segments += o.segments;
        self.line_pixels += o.line_pixels;
        for k in 0..16 {
            self.simple_tests[k] += o.simple_tests[k];
            self.simple_hits[k] += o.simple_hits[k];
        }
    }
}

impl Counters {
    /// Every ray traced: eye, reflection, refraction and shadow rays.
    pub fn total_rays(&self) -> u64 {
        self.eye + self.reflect + self.refract + self.shadow
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct SettingsReport {
    /// The render mode: `full`, `no-shadows`, `quick`, `hidden-line` or
    /// `wireframe`.
    pub mode: String,
    pub accel: String,
    pub spd: bool,
    pub max_depth: u32,
    pub threads: usize,
    pub shadow_cache: String,
    pub samples: u32,
    pub two_sided: bool,
    pub polygons: String,
    /// The ray/triangle test: `badouel`, `moller` or `snyder-barr`.
    pub triangle_test: String,
}

#[derive(Clone, Copy, Debug, Serialize)]
pub struct RaysReport {
    pub eye: u64,
    pub eye_hit: u64,
    pub reflect: u64,
    pub refract: u64,
    pub shadow: u64,
    pub shadow_blocked: u64,
    pub total: u64,
    /// Total internal reflections: transmitter hits that spawned no
    /// refraction ray (the SPD reference table counts them as refraction).
    pub total_internal: u64,
}

#[derive(Clone, Debug, Serialize)]
pub struct PerTypeReport {
    pub sphere: u64,
    pub polygon: u64,
    pub triangle: u64,
    pub cone: u64,
    pub polyhedron: u64,
    /// Every other kind that was tested (`box`, `torus`, ..., `instance`,
    /// `csg`), by name.
    #[serde(flatten)]
    pub others: BTreeMap<String, u64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct TestsReport {
    pub sphere: u64,
    pub polygon: u64,
    pub triangle: u64,
    pub cone: u64,
    pub polyhedron: u64,
    /// As in `PerTypeReport`.
    #[serde(flatten)]
    pub others: BTreeMap<String, u64>,
    pub bbox: u64,
    /// Slab-volume tests: reported in the `"slabs"` section, kept here for
    /// the text report.
    #[serde(skip)]
    pub volume: u64,
}

/// Seconds spent in each phase. `parse` includes generating a procedural
/// scene; `build` is the acceleration structure; `write` the image file.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Times {
    pub parse: f64,
    pub build: f64,
    pub trace: f64,
    pub write: f64,
    pub total: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct StatsReport {
    pub scene: String,
    pub width: u32,
    pub height: u32,
    pub settings: SettingsReport,
    pub primitives: PrimitiveCounts,
    pub rays: RaysReport,
    pub tests: TestsReport,
    /// Tests that found an intersection (not necessarily the nearest).
    pub hits: PerTypeReport,
    pub time_s: Times,
    /// Sections of the scheme in use (`"bvh"`, `"grid"`, `"shadow_cache"`,
    /// ...), each an object of counts; written at the top level.
    #[serde(flatten)]
    pub sections: BTreeMap<String, serde_json::Value>,
}

impl StatsReport {
    pub fn new(
        scene: String,
        (width, height): (u32, u32),
        settings: SettingsReport,
        primitives: PrimitiveCounts,
        c: &Counters,
        time_s: Times,
    ) -> StatsReport {
        StatsReport {
            scene,
            width,
            height,
            settings,
            primitives,
            rays: RaysReport {
                eye: c.eye,
                eye_hit: c.eye_hit,
                reflect: c.reflect,
                refract: c.refract,
                shadow: c.shadow,
                shadow_blocked: c.shadow_blocked,
                total: c.total_rays(),
                total_internal: c.total_internal,
            },
            tests: TestsReport {
                sphere: c.sphere_tests,
                polygon: c.polygon_tests,
                triangle: c.triangle_tests,
                cone: c.cone_tests,
                polyhedron: c.polyhedron_tests,
                others: other_kinds(c, true),
                bbox: c.bbox_tests,
                volume: c.volume_tests,
            },
            hits: PerTypeReport {
                sphere: c.sphere_hits,
                polygon: c.polygon_hits,
                triangle: c.triangle_hits,
                cone: c.cone_hits,
                polyhedron: c.polyhedron_hits,
                others: other_kinds(c, false),
            },
            time_s,
            sections: BTreeMap::new(),
        }
    }

    /// Millions of rays per second of tracing time.
    pub fn mrays_per_s(&self) -> f64 {
        if self.time_s.trace > 0.0 {
            self.rays.total as f64 / self.time_s.trace / 1e6
        } else {
            0.0
        }
    }

    /// The readable report of `glint render --stats`.
    pub fn to_text(&self) -> String {
        let r = &self.rays;
        let t = &self.tests;
        let h = &self.hits;
        let p = &self.primitives;
        let s = &self.settings;
        let pct = |a: u64, b: u64| {
            if b == 0 {
                0.0
            } else {
                100.0 * a as f64 / b as f64
            }
        };
        let mut out = String::new();
        use std::fmt::Write;
        let _ = writeln!(
            out,
            "scene        {} ({} x {})",
            self.scene, self.width, self.height
        );
        let _ = writeln!(
            out,
            "settings     mode {}, accel {}{}, {} triangles, {}, depth {}, {} thread(s), {} sample(s){}",
            s.mode,
            s.accel,
            if s.shadow_cache == "off" {
                String::new()
            } else {
                format!(", shadow cache {}", s.shadow_cache)
            },
            s.triangle_test,
            if s.spd {
                "SPD procedure"
            } else {
                "pixel centres"
            },
            s.max_depth,
            s.threads,
            s.samples,
            if s.two_sided { ", two-sided" } else { "" }
        );
        let _ = write!(
            out,
            "primitives   {} total: {} spheres, {} polygons, {} patches, {} cones",
            p.total, p.sphere, p.polygon, p.patch, p.cone
        );
        if p.polyhedron > 0 {
            let _ = write!(out, ", {} polyhedra", p.polyhedron);
        }
        for (kind, n) in &p.others {
            let _ = write!(out, ", {n} {kind}");
        }
        out.push('\n');
        let _ = writeln!(out, "rays         {:>14} total", r.total);
        let _ = writeln!(
            out,
            "  eye        {:>14}   hit {:>12} ({:.1} %)",
            r.eye,
            r.eye_hit,
            pct(r.eye_hit, r.eye)
        );
        let _ = writeln!(out, "  reflection {:>14}", r.reflect);
        let _ = writeln!(
            out,
            "  refraction {:>14}   total internal reflections {}",
            r.refract, r.total_internal
        );
        let _ = writeln!(
            out,
            "  shadow     {:>14}   blocked {:>8} ({:.1} %)",
            r.shadow,
            r.shadow_blocked,
            pct(r.shadow_blocked, r.shadow)
        );
        let _ = writeln!(out, "tests        {:>14}   hits", "");
        for (name, tests, hits) in [
            ("sphere", t.sphere, h.sphere),
            ("polygon", t.polygon, h.polygon),
            ("triangle", t.triangle, h.triangle),
            ("cone", t.cone, h.cone),
            ("polyhedron", t.polyhedron, h.polyhedron),
        ]
        .into_iter()
        .chain(
            t.others
                .iter()
                .map(|(k, &n)| (k.as_str(), n, h.others.get(k).copied().unwrap_or(0))),
        ) {
            if tests > 0 {
                let _ = writeln!(
                    out,
                    "  {name:<10} {tests:>14}   {hits:>12} ({:.1} %)",
                    pct(hits, tests)
                );
            }
        }
        let _ = writeln!(out, "  bbox       {:>14}", t.bbox);
        if t.volume > 0 {
            let _ = writeln!(out, "  volume     {:>14}   (slab volumes)", t.volume);
        }
        let per_ray = |x: u64| {
            if r.total == 0 {
                0.0
            } else {
                x as f64 / r.total as f64
            }
        };
        let _ = writeln!(
            out,
            "per ray      {:.2} object tests, {:.2} box tests{}",
            per_ray(
                t.sphere
                    + t.polygon
                    + t.triangle
                    + t.cone
                    + t.polyhedron
                    + t.others.values().sum::<u64>()
            ),
            per_ray(t.bbox),
            if t.volume > 0 {
                format!(", {:.2} volume tests", per_ray(t.volume))
            } else {
                String::new()
            }
        );
        let tm = &self.time_s;
        let _ = writeln!(
            out,
            "time         preprocessing {:.3} s (parse {:.3}, build {:.3}), ray tracing {:.3} s, write {:.3} s, total {:.3} s",
            tm.parse + tm.build,
            tm.parse,
            tm.build,
            tm.trace,
            tm.write,
            tm.total
        );
        let _ = writeln!(out, "speed        {:.2} Mrays/s", self.mrays_per_s());
        for (name, section) in &self.sections {
            let _ = writeln!(
                out,
                "{:<12} {}",
                name.replace('_', " "),
                section_text(section)
            );
        }
        out
    }
}

/// Tests (or hits) of the kinds beyond the schema's fixed five, by name;
/// kinds never tested are left out.
fn other_kinds(c: &Counters, tests: bool) -> BTreeMap<String, u64> {
    let pick = |t: u64, h: u64| if tests { t } else { h };
    let mut out = BTreeMap::new();
    for &k in crate::geometry::SimpleKind::ALL {
        let i = k as usize;
        if c.simple_tests[i] > 0 {
            out.insert(
                k.name().to_string(),
                pick(c.simple_tests[i], c.simple_hits[i]),
            );
        }
    }
    if c.instance_tests > 0 {
        out.insert("instance".into(), pick(c.instance_tests, c.instance_hits));
    }
    if c.csg_tests > 0 {
        out.insert("csg".into(), pick(c.csg_tests, c.csg_hits));
    }
    out
}

/// A scheme's section as one readable line: words for keys, bare strings,
/// `a x b x c` for a resolution, and each `X_hits` beside its `X_tests` with
/// the success rate.
fn section_text(section: &serde_json::Value) -> String {
    use serde_json::Value;
    let Some(fields) = section.as_object() else {
        return section.to_string();
    };
    let plain = |v: &Value| match v {
        Value::String(s) => s.clone(),
        Value::Array(items) => items
            .iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(" x "),
        other => other.to_string(),
    };
    let mut parts = Vec::new();
    for (key, value) in fields {
        if let Some(stem) = key.strip_suffix("_hits") {
            if fields.contains_key(&format!("{stem}_tests")) {
                continue;
            }
        }
        let mut part = format!("{} {}", key.replace('_', " "), plain(value));
        if let Some(stem) = key.strip_suffix("_tests") {
            if let Some(hits) = fields.get(&format!("{stem}_hits")) {
                let (h, t) = (hits.as_f64().unwrap_or(0.0), value.as_f64().unwrap_or(0.0));
                let rate = if t > 0.0 { 100.0 * h / t } else { 0.0 };
                part = format!("{part}, hits {} ({rate:.1} %)", plain(hits));
            }
        }
        parts.push(part);
    }
    parts.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_read_as_words_with_success_rates() {
        let grid = serde_json::json!({
            "resolution": [35, 35, 24],
            "cells_visited": 120,
            "mode": "voxel",
        });
        assert_eq!(
            section_text(&grid),
            "cells visited 120, mode voxel, resolution 35 x 35 x 24"
        );
        let cache = serde_json::json!({
            "object_tests": 200,
            "object_hits": 50,
            "voxel_tests": 0,
            "voxel_hits": 0,
        });
        assert_eq!(
            section_text(&cache),
            "object tests 200, hits 50 (25.0 %), voxel tests 0, hits 0 (0.0 %)"
        );
        assert_eq!(section_text(&serde_json::json!(3)), "3");
    }
}
