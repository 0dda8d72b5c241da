//! Reading a big NFF text on every core. The text is cut at lines that
//! start with an object's keyword; the first piece (the view, lights and
//! the first objects) is read as usual, the others by readers that take
//! only objects and materials, all at once; then the pieces' objects and
//! materials are joined in order, each object's material renumbered.
//!
//! Why the cuts are safe: a keyword is never a number, so in a text that
//! reads without error every keyword at the start of a line starts an
//! entity, and a piece from there reads as the whole would. Where the
//! text has an error, some piece may read differently, or fail, or not
//! notice: so the pieces are trusted only when every one reads without
//! error, and otherwise the whole text is read again on one thread, which
//! gives exactly its error. What a piece after the first cannot place by
//! itself (a view, background or light, which are errors or belong at the
//! top; lenient mode's warnings) also sends the text back to be read whole.

use rayon::prelude::*;

use super::super::nff_tokens::ends_token;
use super::{parse_whole_bytes, NffOptions, NffScene, Reader};
use crate::scene::{Material, Node, Scene};

/// Texts shorter than this are read whole.
const PARALLEL_MIN: usize = 8 << 20;
/// About how long the pieces are (a fixed size: the same pieces on any
/// number of cores).
const PIECE: usize = 2 << 20;

pub(super) fn parse(text: &str, file: &str, options: &NffOptions) -> crate::Result<NffScene> {
    parse_bytes(text.as_bytes(), file, options)
}

/// `parse` of a file's bytes, which need not be UTF-8 (see
/// `parse_whole_bytes`); each piece is checked on its own core.
pub(super) fn parse_bytes(
    bytes: &[u8],
    file: &str,
    options: &NffOptions,
) -> crate::Result<NffScene> {
    if bytes.len() < PARALLEL_MIN {
        return parse_whole_bytes(bytes, file, options);
    }
    parse_in_pieces(bytes, file, options, PIECE)
}

/// `parse_bytes` with pieces of about `piece` bytes, whatever their size.
pub(super) fn parse_in_pieces(
    bytes: &[u8],
    file: &str,
    options: &NffOptions,
    piece: usize,
) -> crate::Result<NffScene> {
    let whole = || parse_whole_bytes(bytes, file, options);
    // Lenient mode's warnings are the whole read's to give.
    if options.lenient {
        return whole();
    }
    let cuts = cuts(bytes, piece);
    if cuts.len() < 3 {
        return whole();
    }
    // Each piece ends after a newline, so none splits a character; one
    // that is not UTF-8 has the whole text read as its lossy form.
    let read: Vec<Option<crate::Result<NffScene>>> = cuts
        .par_windows(2)
        .enumerate()
        .map(|(k, w)| {
            let piece = std::str::from_utf8(&bytes[w[0]..w[1]]).ok()?;
            Some(if k == 0 {
                Reader::new(piece, file, options).read()
            } else {
                Reader::continuing(piece, file, options).read()
            })
        })
        .collect();
    let Some(Ok(pieces)) = read
        .into_iter()
        .collect::<Option<crate::Result<Vec<NffScene>>>>()
    else {
        return whole();
    };
    match join(pieces.into_iter().map(|p| p.scene).collect()) {
        Some(scene) => Ok(NffScene {
            scene,
            warnings: Vec::new(),
        }),
        // More materials than a surface index holds: the whole read
        // refuses the file where it passes the limit.
        None => whole(),
    }
}

/// Where the pieces start and end: 0, the start of the first line at or
/// after each multiple of `piece` that begins with an object's keyword,
/// and the end of the text.
fn cuts(bytes: &[u8], piece: usize) -> Vec<usize> {
    let mut cuts = vec![0];
    let mut from = piece;
    while from < bytes.len() {
        let Some(cut) = next_object_line(bytes, from) else {
            break;
        };
        cuts.push(cut);
        from = cut + piece;
    }
    cuts.push(bytes.len());
    cuts
}

/// The start of the first line at or after `from` whose first token is an
/// object's keyword (`s`, `c`, `p`, `pp`, `ph`).
fn next_object_line(bytes: &[u8], from: usize) -> Option<usize> {
    let mut at = from;
    loop {
        let newline = at + bytes[at..].iter().position(|&b| b == b'\n')?;
        let line = newline + 1;
        let word_end = bytes[line..]
            .iter()
            .position(|&b| ends_token(b))
            .map_or(bytes.len(), |n| line + n);
        if matches!(&bytes[line..word_end], b"s" | b"c" | b"p" | b"pp" | b"ph") {
            return Some(line);
        }
        at = line;
    }
}

/// The scene of the first piece with the objects and materials of the
/// others after it, in order; `None` without pieces or past 2^32
/// materials.
fn join(mut pieces: Vec<Scene>) -> Option<Scene> {
    let mut rest = pieces.split_off(pieces.len().min(1));
    let mut scene = pieces.pop()?;
    // Which pieces have objects before their first material (which take
    // the material current where the piece starts), over every core.
    let uses_current: Vec<bool> = rest
        .par_iter()
        .map(|p| p.world.iter().any(|n| surface_of(n) == Some(0)))
        .collect();
    // Each piece's (current material, index of its own first): as the
    // whole read does, an object before any material gets the default
    // one, put first in the table.
    let mut renumber = Vec::with_capacity(rest.len());
    for (piece, &uses_current) in rest.iter_mut().zip(&uses_current) {
        if uses_current && scene.materials.is_empty() {
            scene.materials.push(Material::default());
        }
        let current = scene.materials.len().saturating_sub(1) as u32;
        let base = scene.materials.len() as u32;
        scene.materials.extend(piece.materials.drain(1..));
        if scene.materials.len() > u32::MAX as usize {
            return None;
        }
        renumber.push((current, base));
    }
    rest.par_iter_mut()
        .zip(&renumber)
        .for_each(|(piece, &(current, base))| {
            for node in &mut piece.world {
                if let Node::Primitive(p) = node {
                    p.surface = p.surface.map(|local| match local {
                        0 => current,
                        own => base + own - 1,
                    });
                }
            }
        });
    scene
        .world
        .reserve(rest.iter().map(|p| p.world.len()).sum());
    for piece in rest {
        scene.world.extend(piece.world);
    }
    Some(scene)
}

fn surface_of(node: &Node) -> Option<u32> {
    match node {
        Node::Primitive(p) => p.surface,
        _ => None,
    }
}

#[cfg(test)]
#[path = "pieces_tests.rs"]
mod tests;
