//! The progress bar of `render`: tiles done, elapsed time, time left and
//! rays per second, on standard error, only when it is a terminal.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

pub struct Bar {
    bar: ProgressBar,
    rays: AtomicU64,
    start: Instant,
}

impl Bar {
    /// A bar that draws only on a terminal and when not `quiet`.
    pub fn new(quiet: bool) -> Bar {
        let target = if quiet || !std::io::stderr().is_terminal() {
            ProgressDrawTarget::hidden()
        } else {
            ProgressDrawTarget::stderr()
        };
        let bar = ProgressBar::with_draw_target(Some(0), target);
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:40.cyan/blue} {pos}/{len} tiles  {elapsed} elapsed, {eta} left  {msg}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        Bar {
            bar,
            rays: AtomicU64::new(0),
            start: Instant::now(),
        }
    }

    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl glint::render::Progress for Bar {
    fn start(&self, tiles: usize) {
        self.bar.set_length(tiles as u64);
        self.bar.reset();
    }

    fn tile_done(&self, rays: u64) {
        let total = self.rays.fetch_add(rays, Ordering::Relaxed) + rays;
        let secs = self.start.elapsed().as_secs_f64().max(1e-9);
        self.bar
            .set_message(format!("{:.2} Mrays/s", total as f64 / secs / 1e6));
        self.bar.inc(1);
    }
}
