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
    let states: Vec<Padded<Mutex<TraceState>>> = (0..pool.current_num_threads().max(1))
        .map(|_| Padded(Mutex::new(tracer.new_state())))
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
                let mut state = states[thread].0.lock().unwrap_or_else(|e| e.into_inner());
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
    let mut counters = Counters::default();
    for (_, c) in &results {
        counters += *c;
    }
    let image = pool.install(|| paste(grid, tiles, &results));
    (image, counters)
}

/// A worker's trace state on cache lines of its own: the states sit side
/// by side in one list, and each is written on every ray (its counters,
/// its caches), so two sharing a line would make the cores trade it back
/// and forth. (Measured on spd:tree, two threads against one: a gain of
/// 0.1× in two runs, none in a third, within that machine's noise;
/// docs/performance.md.)
#[repr(align(128))]
struct Padded<T>(T);

/// One image of `grid` from the traced tiles, row by row in parallel.
/// Tiles come in bands (a row of tiles with the same top and bottom, as
/// `tiles_of` makes them); each image row takes its pieces from the band
/// that covers it.
fn paste(grid: Window, tiles: &[Window], results: &[(Vec<Color>, Counters)]) -> Image {
    let mut bands: Vec<(u32, u32, std::ops::Range<usize>)> = Vec::new();
    for (i, tile) in tiles.iter().enumerate() {
        // The last band always ends at the tile before this one.
        match bands.last_mut() {
            Some((y0, y1, range)) if (*y0, *y1) == (tile.y0, tile.y1) => range.end = i + 1,
            _ => bands.push((tile.y0, tile.y1, i..i + 1)),
        }
    }
    bands.sort_by_key(|band| band.0);
    let mut image = Image::new(grid.width(), grid.height());
    let width = grid.width() as usize;
    image
        .pixels
        .par_chunks_mut(width.max(1))
        .enumerate()
        .for_each(|(row, pixels)| {
            let y = grid.y0 + row as u32;
            let first = bands.partition_point(|band| band.1 <= y);
            for (_, _, range) in bands[first..].iter().take_while(|band| band.0 <= y) {
                for (tile, (colors, _)) in tiles[range.clone()].iter().zip(&results[range.clone()])
                {
                    let w = tile.width() as usize;
                    let from = (y - tile.y0) as usize * w;
                    let to = (tile.x0 - grid.x0) as usize;
                    if let (Some(piece), Some(out)) =
                        (colors.get(from..from + w), pixels.get_mut(to..to + w))
                    {
                        out.copy_from_slice(piece);
                    }
                }
            }
        });
    image
}

/// Pixels from a grid of corner samples one larger in each direction,
/// row by row in parallel (on the pool it is called in).
pub(crate) fn average_corners(corners: &Image) -> Image {
    let (w, h) = (
        corners.width.saturating_sub(1),
        corners.height.saturating_sub(1),
    );
    let mut image = Image::new(w, h);
    let stride = corners.width as usize;
    image
        .pixels
        .par_chunks_mut((w as usize).max(1))
        .enumerate()
        .for_each(|(y, out)| {
            let above = &corners.pixels[y * stride..(y + 1) * stride];
            let below = &corners.pixels[(y + 1) * stride..(y + 2) * stride];
            for (x, pixel) in out.iter_mut().enumerate() {
                let sum = above[x] + above[x + 1] + below[x] + below[x + 1];
                *pixel = sum * 0.25;
            }
        });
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
    fn pasted_tiles_land_where_they_were_traced() {
        // A window off the origin with ragged right and bottom tiles; each
        // tile's colours name their pixel, so a misplaced piece shows.
        let grid = Window {
            x0: 2,
            y0: 3,
            x1: 39,
            y1: 24,
        };
        let tiles = tiles_of(grid, 8);
        let code = |x: u32, y: u32| Color::new(x as f32, y as f32, 1.0);
        let results: Vec<(Vec<Color>, Counters)> = tiles
            .iter()
            .map(|t| {
                let colors = (t.y0..t.y1)
                    .flat_map(|y| (t.x0..t.x1).map(move |x| code(x, y)))
                    .collect();
                (colors, Counters::default())
            })
            .collect();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let image = pool.install(|| paste(grid, &tiles, &results));
        assert_eq!((image.width, image.height), (37, 21));
        for y in 0..image.height {
            for x in 0..image.width {
                assert_eq!(image.get(x, y), code(x + 2, y + 3), "pixel {x}, {y}");
            }
        }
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
