//! The tile driver: a window cut into tiles, traced in parallel on the
//! render's pool (each worker with a trace state of its own), pasted back
//! into one image; and the SPD procedure's corner samples averaged into
//! pixels.

use rayon::prelude::*;
use std::sync::Mutex;

use super::any_tracer::AnyTracer;
use super::checkpoint::Checkpoint;
use super::image::Image;
use super::trace_state::TraceState;
use super::{Progress, Window};
use crate::math::Color;
use crate::stats::Counters;

/// Traces `tiles` of `grid` in parallel, `pixel` colouring each pixel,
/// and pastes them into one image of the grid; tiles a checkpoint holds
/// are taken from it instead, and finished ones recorded in it.
pub(crate) fn trace_tiles(
    pool: &rayon::ThreadPool,
    tracer: &AnyTracer,
    grid: Window,
    tiles: &[Window],
    progress: &dyn Progress,
    saved: Option<&Checkpoint>,
    pixel: impl Fn(u32, u32, &mut TraceState) -> Color + Sync,
) -> (Image, Counters) {
    // One state per worker thread, made once: a state can hold a mailbox
    // slot for every primitive, too big to make per piece of work. Tiles
    // are handed out one at a time, so that a thread left with costly
    // tiles (glass, say) can give them away to an idle one.
    let states: Vec<Mutex<TraceState>> = (0..pool.current_num_threads().max(1))
        .map(|_| Mutex::new(tracer.new_state()))
        .collect();
    let results: Vec<(Vec<Color>, Counters)> = pool.install(|| {
        tiles
            .par_iter()
            .with_max_len(1)
            .enumerate()
            .map(|(index, tile)| {
                let thread = rayon::current_thread_index().unwrap_or(0) % states.len();
                // Only this thread takes its state: never contended. A
                // panic elsewhere cannot leave it half-updated in a way
                // that matters (caches start over each scanline).
                let mut state = states[thread].lock().unwrap_or_else(|e| e.into_inner());
                let state = &mut *state;
                if let Some(colors) = saved.and_then(|s| s.tile(index)) {
                    progress.tile_done(0);
                    return (colors.to_vec(), Counters::default());
                }
                let mut colors = Vec::with_capacity((tile.width() * tile.height()) as usize);
                for y in tile.y0..tile.y1 {
                    // A tile's row is a piece of a scanline: caches start empty.
                    state.start_scanline();
                    for x in tile.x0..tile.x1 {
                        colors.push(pixel(x, y, state));
                    }
                }
                if let Some(s) = saved {
                    s.record(index, tile, &colors);
                }
                let c = std::mem::take(&mut state.scratch.counters);
                progress.tile_done(c.total_rays());
                (colors, c)
            })
            .collect()
    });
    let mut image = Image::new(grid.width(), grid.height());
    let mut counters = Counters::default();
    for (tile, (colors, c)) in tiles.iter().zip(results) {
        counters += c;
        for (row, chunk) in colors.chunks(tile.width() as usize).enumerate() {
            let start = (tile.y0 - grid.y0 + row as u32) as usize * grid.width() as usize
                + (tile.x0 - grid.x0) as usize;
            image.pixels[start..start + chunk.len()].copy_from_slice(chunk);
        }
    }
    (image, counters)
}

/// Pixels from a grid of corner samples one larger in each direction.
pub(crate) fn average_corners(corners: &Image) -> Image {
    let (w, h) = (corners.width - 1, corners.height - 1);
    let mut image = Image::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let sum = corners.get(x, y)
                + corners.get(x + 1, y)
                + corners.get(x, y + 1)
                + corners.get(x + 1, y + 1);
            image.pixels[(y * w + x) as usize] = sum * 0.25;
        }
    }
    image
}

/// Tiles covering `w` in rows from the top.
pub(crate) fn tiles_of(w: Window, size: u32) -> Vec<Window> {
    let mut tiles = Vec::new();
    let mut y = w.y0;
    while y < w.y1 {
        let mut x = w.x0;
        while x < w.x1 {
            tiles.push(Window {
                x0: x,
                y0: y,
                x1: (x + size).min(w.x1),
                y1: (y + size).min(w.y1),
            });
            x += size;
        }
        y += size;
    }
    tiles
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_the_window_once() {
        let w = Window {
            x0: 3,
            y0: 5,
            x1: 40,
            y1: 22,
        };
        let tiles = tiles_of(w, 16);
        let area: u32 = tiles.iter().map(|t| t.width() * t.height()).sum();
        assert_eq!(area, w.width() * w.height());
        assert!(tiles
            .iter()
            .all(|t| t.x0 >= 3 && t.x1 <= 40 && t.y0 >= 5 && t.y1 <= 22));
    }

    #[test]
    fn corners_average_into_pixels() {
        let mut corners = Image::new(3, 2);
        for (i, p) in corners.pixels.iter_mut().enumerate() {
            *p = Color::splat(i as f32);
        }
        let img = average_corners(&corners);
        assert_eq!((img.width, img.height), (2, 1));
        assert_eq!(img.get(0, 0), Color::splat((0.0 + 1.0 + 3.0 + 4.0) / 4.0));
        assert_eq!(img.get(1, 0), Color::splat((1.0 + 2.0 + 4.0 + 5.0) / 4.0));
    }
}
