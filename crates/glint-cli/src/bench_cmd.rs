//! `glint bench`: each scene rendered several times in one process after a
//! warm-up, medians reported as a table or JSON. Parsing is timed once.
//!
//! `--accel` and `--shadow-cache` take lists: every combination that
//! applies is run (the voxel cache only with the grid), and each scene gets
//! a table in the manner of Havran's comparisons of acceleration schemes:
//! build and trace time, object tests and traversal steps per ray (box,
//! slab-volume or cell visits, by scheme) and the caches' success rates.

use std::time::Instant;

use clap::Args;
use glint::render::NoProgress;
use glint::stats::{StatsReport, Times};
use glint::{Counters, Error, PreparedScene};
use serde_json::json;

use crate::options::{Scheme, TraceOptions};
use crate::source;

#[derive(Args, Debug)]
pub struct BenchArgs {
    /// NFF files or spd:NAME[:SIZE]
    #[arg(required = true)]
    pub scenes: Vec<String>,
    /// Timed runs per scene, after one untimed warm-up
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub runs: u32,
    /// Print JSON instead of a table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub trace: TraceOptions,
}

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) * 0.5
    }
}

/// One scene under one scheme.
struct Row {
    scheme: Scheme,
    report: StatsReport,
    counters: Counters,
    build_ms: Vec<f64>,
    trace_ms: Vec<f64>,
}

impl Row {
    fn trace_ms(&self) -> f64 {
        median(&self.trace_ms)
    }

    fn build_ms(&self) -> f64 {
        median(&self.build_ms)
    }

    fn mrays_per_s(&self) -> f64 {
        self.report.rays.total as f64 / self.trace_ms() / 1e3
    }

    fn per_ray(&self, n: u64) -> f64 {
        n as f64 / self.report.rays.total.max(1) as f64
    }

    /// Steps of the scheme's own traversal: boxes, slab volumes or cells.
    fn steps(&self) -> u64 {
        let c = &self.counters;
        c.bbox_tests + c.volume_tests + c.cells_visited
    }

    fn object_tests(&self) -> u64 {
        let c = &self.counters;
        c.sphere_tests + c.polygon_tests + c.triangle_tests + c.cone_tests + c.polyhedron_tests
    }
}

fn rate(hits: u64, tests: u64) -> String {
    if tests == 0 {
        "-".to_string()
    } else {
        format!("{:.1} %", 100.0 * hits as f64 / tests as f64)
    }
}

fn bench_scene(
    args: &BenchArgs,
    name: &str,
    schemes: &[Scheme],
) -> Result<Vec<Row>, crate::Failure> {
    let loaded = source::load(Some(name), &args.trace.reading.load())?;
    let scene = loaded.scene;
    let mut rows = Vec::new();
    for &scheme in schemes {
        let settings = args.trace.settings(&scene, scheme);
        let mut build_ms = Vec::new();
        let mut trace_ms = Vec::new();
        let mut last = None;
        for run in 0..=args.runs {
            let prepared = PreparedScene::from_scene(
                &scene,
                scheme.accel,
                args.trace.compile(),
                &args.trace.accel_options(),
            )?;
            let start = Instant::now();
            let out = prepared.render(&settings, None, &NoProgress)?;
            let trace = start.elapsed().as_secs_f64();
            if run > 0 {
                build_ms.push(prepared.build_seconds * 1e3);
                trace_ms.push(trace * 1e3);
            }
            last = Some((out.counters, prepared, trace));
        }
        let (counters, prepared, trace) = last.expect("at least one run");
        let report = prepared.stats_report(
            &settings,
            &counters,
            Times {
                parse: loaded.seconds,
                build: prepared.build_seconds,
                trace,
                write: 0.0,
                total: loaded.seconds + prepared.build_seconds + trace,
            },
        );
        rows.push(Row {
            scheme,
            report,
            counters,
            build_ms,
            trace_ms,
        });
    }
    Ok(rows)
}

pub fn run(args: &BenchArgs) -> Result<(), crate::Failure> {
    let schemes = args.trace.schemes()?;
    args.trace.apply_threads();
    let mut scenes = Vec::new();
    for name in &args.scenes {
        scenes.push(bench_scene(args, name, &schemes)?);
    }
    let rows = scenes.iter().flatten();
    if args.json {
        let list: Vec<_> = rows
            .map(|r| {
                json!({
                    "scene": r.report.scene,
                    "scheme": r.scheme.name(),
                    "primitives": r.report.primitives.total,
                    "parse_ms": r.report.time_s.parse * 1e3,
                    "build_ms": r.build_ms(),
                    "trace_ms": r.trace_ms(),
                    "build_ms_runs": r.build_ms,
                    "trace_ms_runs": r.trace_ms,
                    "rays": r.report.rays.total,
                    "mrays_per_s": r.mrays_per_s(),
                    "object_tests_per_ray": r.per_ray(r.object_tests()),
                    "steps_per_ray": r.per_ray(r.steps()),
                    "stats": r.report,
                })
            })
            .collect();
        let mut json =
            serde_json::to_string_pretty(&list).map_err(|e| Error::Invalid(e.to_string()))?;
        json.push('\n');
        return crate::emit(&json);
    }
    let mut text = String::new();
    if schemes.len() == 1 {
        outln!(
            text,
            "{:<28} {:>10} {:>10} {:>10} {:>14} {:>9}",
            "scene",
            "primitives",
            "build ms",
            "trace ms",
            "rays",
            "Mrays/s"
        );
        for r in rows {
            outln!(
                text,
                "{:<28} {:>10} {:>10.1} {:>10.1} {:>14} {:>9.2}",
                r.report.scene,
                r.report.primitives.total,
                r.build_ms(),
                r.trace_ms(),
                r.report.rays.total,
                r.mrays_per_s()
            );
        }
        return crate::emit(&text);
    }
    for scene in &scenes {
        let Some(first) = scene.first() else { continue };
        outln!(
            text,
            "{}: {} primitives, {} rays, medians of {} runs",
            first.report.scene,
            first.report.primitives.total,
            first.report.rays.total,
            args.runs
        );
        outln!(
            text,
            "  {:<12} {:>9} {:>9} {:>8} {:>10} {:>10} {:>10} {:>10}",
            "scheme",
            "build ms",
            "trace ms",
            "Mrays/s",
            "tests/ray",
            "steps/ray",
            "last obj",
            "last voxel"
        );
        for r in scene {
            let c = &r.counters;
            outln!(
                text,
                "  {:<12} {:>9.1} {:>9.1} {:>8.2} {:>10.2} {:>10.2} {:>10} {:>10}",
                r.scheme.name(),
                r.build_ms(),
                r.trace_ms(),
                r.mrays_per_s(),
                r.per_ray(r.object_tests()),
                r.per_ray(r.steps()),
                rate(c.object_hits, c.object_tests),
                rate(c.voxel_hits, c.voxel_tests)
            );
        }
        outln!(text);
    }
    outln!(
        text,
        "tests/ray: object intersection tests; steps/ray: boxes (bvh), slab volumes (slabs) or cells (grid) visited;"
    );
    outln!(text, "last obj / last voxel: shadow-cache success rates.");
    crate::emit(&text)
}

#[cfg(test)]
mod tests {
    use super::median;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
