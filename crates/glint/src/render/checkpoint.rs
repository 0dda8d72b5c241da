//! Resumable renders: each finished tile is appended to a checkpoint file
//! as it finishes, and a render started again with the same file renders
//! only the tiles it lacks. The image is bit for bit the uninterrupted one
//! because a tile's pixels depend only on the scene, the settings and the
//! tile (every random number is keyed by pixel and sample), and the file
//! keeps the traced colours as their exact `f32` bits (before the SPD
//! procedure averages corners, so the averaging sees the same inputs).
//!
//! Layout, little-endian. A header, written atomically when the file is
//! created, so that it is whole or absent:
//!
//! ```text
//! "GLINTCKP" version:u32 scene:u64 settings:u64 tiles:u32 fnv:u64
//! ```
//!
//! then one record per finished tile, in the order they finished:
//!
//! ```text
//! "TILE" index:u32 x0:u32 y0:u32 x1:u32 y1:u32 (r:f32 g:f32 b:f32)* fnv:u64
//! ```
//!
//! where each `fnv` is the FNV-1a hash of the bytes before it in the
//! header or record. A process killed mid-write (SIGKILL) leaves a short or
//! mismatched last record; it and anything after it are ignored and cut
//! off when the render resumes. A header naming another scene (`scene`) or
//! other settings (`settings`: everything that changes pixels, and the
//! window and tiling) is refused, never mixed in. Records are not synced
//! to disk: they survive the process, not the machine.

use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use super::fnv::Fnv;
use super::{RenderSettings, Window};
use crate::math::Color;
use crate::scene::Scene;

const MAGIC: &[u8; 8] = b"GLINTCKP";
const VERSION: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 8 + 8 + 4 + 8;
const TILE_TAG: &[u8; 4] = b"TILE";
/// Tag, index and the four corners.
const RECORD_HEAD: usize = 4 + 4 * 5;

/// Where a render keeps its checkpoint, and for which scene.
#[derive(Clone, Debug)]
pub struct CheckpointSpec {
    pub path: PathBuf,
    /// Continue from the file if it exists (else start it afresh); without
    /// this an existing file is replaced.
    pub resume: bool,
    /// `scene_key` of the scene as read, before preparing released its tree.
    pub scene: u64,
    /// The efficiency scheme and how shapes were compiled (`bvh`,
    /// `triangulate`, `badouel`, ...): they may move a hit by an ulp, so a
    /// checkpoint made with another is refused too.
    pub scheme: String,
}

/// A fingerprint of everything a scene holds (camera, lights, surfaces,
/// the tree), from its `Debug` form streamed into the hash: whatever
/// changes in a scene file (an included one, a `-D` definition) changes it.
pub fn scene_key(scene: &Scene) -> u64 {
    let mut h = Fnv::new();
    let _ = std::fmt::write(&mut h, format_args!("{scene:?}"));
    h.0
}

/// A fingerprint of the settings that decide a tile's pixels, with the
/// window and tile size (which decide the tiles): all but the thread count,
/// the one setting that never changes an image.
pub fn settings_key(settings: &RenderSettings, window: Window, scheme: &str) -> u64 {
    let pixels = RenderSettings {
        threads: 0,
        ..settings.clone()
    };
    let mut h = Fnv::new();
    let _ = std::fmt::write(&mut h, format_args!("{pixels:?} {window:?} {scheme}"));
    h.0
}

/// An open checkpoint: the tiles read from it and the file that finished
/// tiles are appended to (from every render thread).
pub struct Checkpoint {
    path: PathBuf,
    done: HashMap<usize, Vec<Color>>,
    file: Mutex<File>,
    /// The first failure to append, reported by `finish`.
    failed: Mutex<Option<std::io::Error>>,
}

impl Checkpoint {
    /// Opens the checkpoint of a render with these settings (`key`) over
    /// `tiles`: reads what a resumed file holds, refusing one of another
    /// scene or other settings, or starts the file.
    pub fn open(spec: &CheckpointSpec, key: u64, tiles: &[Window]) -> crate::Result<Checkpoint> {
        let header = header(spec.scene, key, tiles.len());
        let path = &spec.path;
        if spec.resume && path.exists() {
            let mut file = OpenOptions::new()
                .read(true)
                .append(true)
                .open(path)
                .map_err(|e| crate::Error::io(path, e))?;
            let mut bytes = Vec::new();
            file.read_to_end(&mut bytes)
                .map_err(|e| crate::Error::io(path, e))?;
            check_header(path, &bytes, &header)?;
            let (done, valid) = read_records(&bytes[HEADER_LEN..], tiles);
            // Cut off a torn tail so that new records follow whole ones.
            file.set_len((HEADER_LEN + valid) as u64)
                .and_then(|()| file.seek(SeekFrom::End(0)).map(|_| ()))
                .map_err(|e| crate::Error::io(path, e))?;
            return Ok(Checkpoint::with(path, done, file));
        }
        crate::formats::atomic::write_atomically(path, &header)?;
        let file = OpenOptions::new()
            .append(true)
            .open(path)
            .map_err(|e| crate::Error::io(path, e))?;
        Ok(Checkpoint::with(path, HashMap::new(), file))
    }

    fn with(path: &Path, done: HashMap<usize, Vec<Color>>, file: File) -> Checkpoint {
        Checkpoint {
            path: path.to_path_buf(),
            done,
            file: Mutex::new(file),
            failed: Mutex::new(None),
        }
    }

    /// The colours of tile `index`, if the checkpoint holds it.
    pub fn tile(&self, index: usize) -> Option<&[Color]> {
        self.done.get(&index).map(Vec::as_slice)
    }

    /// Appends a finished tile, in one write so that a kill tears at most
    /// this record. A failure is kept for `finish`: the render goes on.
    pub fn record(&self, index: usize, tile: &Window, colors: &[Color]) {
        let mut r = Vec::with_capacity(RECORD_HEAD + colors.len() * 12 + 8);
        r.extend_from_slice(TILE_TAG);
        for v in [index as u32, tile.x0, tile.y0, tile.x1, tile.y1] {
            r.extend_from_slice(&v.to_le_bytes());
        }
        for c in colors {
            for v in c.to_array() {
                r.extend_from_slice(&v.to_le_bytes());
            }
        }
        let sum = Fnv::new().bytes(&r).0;
        r.extend_from_slice(&sum.to_le_bytes());
        let written = match self.file.lock() {
            Ok(mut f) => f.write_all(&r),
            Err(_) => Ok(()),
        };
        if let (Err(e), Ok(mut failed)) = (written, self.failed.lock()) {
            failed.get_or_insert(e);
        }
    }

    /// The number of tiles that came from the file, or the first error
    /// appending to it.
    pub fn finish(self) -> crate::Result<usize> {
        let failed = self.failed.into_inner().ok().flatten();
        match failed {
            Some(e) => Err(crate::Error::io(&self.path, e)),
            None => Ok(self.done.len()),
        }
    }
}

fn header(scene: u64, settings: u64, tiles: usize) -> Vec<u8> {
    let mut h = Vec::with_capacity(HEADER_LEN);
    h.extend_from_slice(MAGIC);
    h.extend_from_slice(&VERSION.to_le_bytes());
    h.extend_from_slice(&scene.to_le_bytes());
    h.extend_from_slice(&settings.to_le_bytes());
    h.extend_from_slice(&(tiles as u32).to_le_bytes());
    let sum = Fnv::new().bytes(&h).0;
    h.extend_from_slice(&sum.to_le_bytes());
    h
}

/// Refuses a file that is not a whole checkpoint header of this version,
/// or one made for another scene or other settings.
fn check_header(path: &Path, bytes: &[u8], expected: &[u8]) -> crate::Result<()> {
    let refuse = |why: &str| {
        Err(crate::Error::Invalid(format!(
            "{}: {why}; remove it or render without --resume",
            path.display()
        )))
    };
    let Some(got) = bytes.get(..HEADER_LEN) else {
        return refuse("not a glint checkpoint (too short for a header)");
    };
    if &got[..8] != MAGIC {
        return refuse("not a glint checkpoint");
    }
    if Fnv::new().bytes(&got[..HEADER_LEN - 8]).0.to_le_bytes() != got[HEADER_LEN - 8..] {
        return refuse("the checkpoint's header is corrupt");
    }
    if got[8..12] != expected[8..12] {
        return refuse("the checkpoint was written by another version of glint");
    }
    if got[12..20] != expected[12..20] {
        return refuse("the checkpoint belongs to another scene");
    }
    if got[20..32] != expected[20..32] {
        return refuse("the checkpoint was made with other render settings (size, mode, depth, samples, seed, crop or scheme)");
    }
    Ok(())
}

/// The tiles of the records up to the first that is torn, corrupt or not
/// one of `tiles`, and the length of those whole records.
fn read_records(bytes: &[u8], tiles: &[Window]) -> (HashMap<usize, Vec<Color>>, usize) {
    let mut done = HashMap::new();
    let mut at = 0;
    let u32_at = |b: &[u8], i: usize| u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
    while let Some(head) = bytes.get(at..at + RECORD_HEAD) {
        if &head[..4] != TILE_TAG {
            break;
        }
        let index = u32_at(head, 4) as usize;
        let corners = [8, 12, 16, 20].map(|i| u32_at(head, i));
        // The tile must be the one this render has at that index: its
        // size, and so the record's length, follow from it.
        let Some(tile) = tiles.get(index) else { break };
        if corners != [tile.x0, tile.y0, tile.x1, tile.y1] {
            break;
        }
        let n = tile.width() as usize * tile.height() as usize;
        let len = RECORD_HEAD + n * 12 + 8;
        let Some(record) = bytes.get(at..at + len) else {
            break;
        };
        let (body, sum) = record.split_at(len - 8);
        if Fnv::new().bytes(body).0.to_le_bytes() != sum {
            break;
        }
        let colors = body[RECORD_HEAD..]
            .chunks_exact(12)
            .map(|c| {
                let f = |i: usize| f32::from_le_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
                Color::new(f(0), f(4), f(8))
            })
            .collect();
        done.insert(index, colors);
        at += len;
    }
    (done, at)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiles() -> Vec<Window> {
        super::super::tiles_of(Window::full(5, 3), 2)
    }

    fn spec(dir: &tempfile::TempDir, resume: bool, scene: u64) -> CheckpointSpec {
        CheckpointSpec {
            path: dir.path().join("ck"),
            resume,
            scene,
            scheme: "bvh".into(),
        }
    }

    fn colors(tile: &Window, v: f32) -> Vec<Color> {
        vec![Color::new(v, -v, f32::MIN_POSITIVE); (tile.width() * tile.height()) as usize]
    }

    #[test]
    fn tiles_come_back_exactly_and_a_torn_tail_is_cut() {
        let dir = tempfile::tempdir().unwrap();
        let t = tiles();
        let ck = Checkpoint::open(&spec(&dir, false, 7), 9, &t).unwrap();
        ck.record(4, &t[4], &colors(&t[4], 0.1));
        ck.record(1, &t[1], &colors(&t[1], 1e-30));
        ck.record(2, &t[2], &colors(&t[2], 3.0));
        assert_eq!(ck.finish().unwrap(), 0);
        // Tear the last record as a kill mid-write would.
        let path = dir.path().join("ck");
        let len = std::fs::metadata(&path).unwrap().len();
        let f = OpenOptions::new().write(true).open(&path).unwrap();
        f.set_len(len - 5).unwrap();
        let ck = Checkpoint::open(&spec(&dir, true, 7), 9, &t).unwrap();
        assert_eq!(ck.tile(4).unwrap(), colors(&t[4], 0.1).as_slice());
        assert_eq!(ck.tile(1).unwrap(), colors(&t[1], 1e-30).as_slice());
        assert!(ck.tile(2).is_none());
        // The torn bytes are gone: a new record follows the whole ones.
        ck.record(2, &t[2], &colors(&t[2], 3.0));
        assert_eq!(ck.finish().unwrap(), 2);
        let ck = Checkpoint::open(&spec(&dir, true, 7), 9, &t).unwrap();
        assert_eq!(ck.tile(2).unwrap(), colors(&t[2], 3.0).as_slice());
    }

    #[test]
    fn a_flipped_byte_ends_the_valid_records() {
        let dir = tempfile::tempdir().unwrap();
        let t = tiles();
        let ck = Checkpoint::open(&spec(&dir, false, 7), 9, &t).unwrap();
        ck.record(0, &t[0], &colors(&t[0], 0.5));
        ck.record(3, &t[3], &colors(&t[3], 0.5));
        ck.finish().unwrap();
        let path = dir.path().join("ck");
        let mut bytes = std::fs::read(&path).unwrap();
        let last = bytes.len() - 20;
        bytes[last] ^= 1;
        std::fs::write(&path, &bytes).unwrap();
        let ck = Checkpoint::open(&spec(&dir, true, 7), 9, &t).unwrap();
        assert!(ck.tile(0).is_some());
        assert!(ck.tile(3).is_none());
    }

    #[test]
    fn another_scene_or_other_settings_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let t = tiles();
        Checkpoint::open(&spec(&dir, false, 7), 9, &t)
            .unwrap()
            .finish()
            .unwrap();
        let scene = Checkpoint::open(&spec(&dir, true, 8), 9, &t).err().unwrap();
        assert!(scene.to_string().contains("another scene"), "{scene}");
        let settings = Checkpoint::open(&spec(&dir, true, 7), 10, &t)
            .err()
            .unwrap();
        assert!(settings.to_string().contains("other render settings"));
        std::fs::write(dir.path().join("ck"), b"GLINTCKP").unwrap();
        let short = Checkpoint::open(&spec(&dir, true, 7), 9, &t).err().unwrap();
        assert!(short.to_string().contains("too short"), "{short}");
        // Without --resume the file is simply started again.
        assert!(Checkpoint::open(&spec(&dir, false, 8), 10, &t).is_ok());
    }

    #[test]
    fn settings_keys_ignore_threads_only() {
        let s = RenderSettings::for_scene(&Scene::default());
        let w = Window::full(4, 4);
        let threads = RenderSettings {
            threads: 7,
            ..s.clone()
        };
        let key = |s: &RenderSettings, w| settings_key(s, w, "bvh");
        assert_eq!(key(&s, w), key(&threads, w));
        let seed = RenderSettings {
            seed: 1,
            ..s.clone()
        };
        assert_ne!(key(&s, w), key(&seed, w));
        assert_ne!(key(&s, w), key(&s, Window::full(4, 3)));
        assert_ne!(key(&s, w), settings_key(&s, w, "grid"));
    }
}
