//! `glint bench`: each scene rendered several times in one process after a
//! warm-up, medians reported as a table or JSON. Parsing is timed once.

use std::time::Instant;

use clap::Args;
use glint::render::NoProgress;
use glint::stats::{StatsReport, Times};
use glint::Error;
use serde_json::json;

use crate::options::TraceOptions;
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

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) * 0.5
    }
}

struct Row {
    report: StatsReport,
    build_ms: Vec<f64>,
    trace_ms: Vec<f64>,
}

pub fn run(args: &BenchArgs) -> Result<(), crate::Failure> {
    args.trace.validate()?;
    let mut rows = Vec::new();
    args.trace.apply_threads();
    for name in &args.scenes {
        let loaded = source::load(Some(name), &args.trace.reading.nff())?;
        let scene = loaded.scene;
        let settings = args.trace.settings(&scene);
        let mut build_ms = Vec::new();
        let mut trace_ms = Vec::new();
        let mut last = None;
        for run in 0..=args.runs {
            let prepared = glint::pipeline::prepare_with(
                &scene,
                args.trace.accel,
                args.trace.compile(),
                &args.trace.accel_options(),
            );
            let start = Instant::now();
            let out = glint::render(
                &scene,
                &prepared.geometry,
                &prepared.accel,
                &settings,
                None,
                &NoProgress,
            )?;
            let trace = start.elapsed().as_secs_f64();
            if run > 0 {
                build_ms.push(prepared.build_seconds * 1e3);
                trace_ms.push(trace * 1e3);
            }
            let section = prepared.accel.stats_section(&out.counters);
            last = Some((out.counters, prepared.build_seconds, trace, section));
        }
        let (counters, build, trace, (name, section)) = last.expect("at least one run");
        let mut report = StatsReport::new(
            scene.name.clone(),
            (settings.width, settings.height),
            args.trace.report(&settings),
            scene.primitive_counts(),
            &counters,
            Times {
                parse: loaded.seconds,
                build,
                trace,
                write: 0.0,
                total: loaded.seconds + build + trace,
            },
        );
        report.sections.insert(name.to_string(), section);
        if let Some((name, section)) =
            glint::render::shadow_cache::stats_section(settings.shadow_cache, &counters)
        {
            report.sections.insert(name.to_string(), section);
        }
        rows.push(Row {
            report,
            build_ms,
            trace_ms,
        });
    }
    if args.json {
        let list: Vec<_> = rows
            .iter_mut()
            .map(|r| {
                let build = median(&mut r.build_ms.clone());
                let trace = median(&mut r.trace_ms.clone());
                json!({
                    "scene": r.report.scene,
                    "primitives": r.report.primitives.total,
                    "parse_ms": r.report.time_s.parse * 1e3,
                    "build_ms": build,
                    "trace_ms": trace,
                    "build_ms_runs": r.build_ms,
                    "trace_ms_runs": r.trace_ms,
                    "rays": r.report.rays.total,
                    "mrays_per_s": r.report.rays.total as f64 / trace / 1e3,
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
    for r in &mut rows {
        let build = median(&mut r.build_ms);
        let trace = median(&mut r.trace_ms);
        outln!(
            text,
            "{:<28} {:>10} {:>10.1} {:>10.1} {:>14} {:>9.2}",
            r.report.scene,
            r.report.primitives.total,
            build,
            trace,
            r.report.rays.total,
            r.report.rays.total as f64 / trace / 1e3
        );
    }
    crate::emit(&text)
}

#[cfg(test)]
mod tests {
    use super::median;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
