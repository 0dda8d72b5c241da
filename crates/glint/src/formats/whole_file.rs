//! Reading a whole file into memory, a big one on every core: copying a
//! file of hundreds of megabytes out of the page cache (and faulting in
//! the fresh memory it goes to) takes a fifth of a second on one thread,
//! as long as a reader of it then takes on two.

use std::fs::File;
use std::io;
use std::path::Path;

use rayon::prelude::*;

/// Files shorter than this are read by one `read`.
const PARALLEL_MIN: u64 = 16 << 20;
/// The pieces a big file is read in.
const PIECE: usize = 4 << 20;

/// The bytes of the file at `path`.
pub(crate) fn read_whole(path: &Path) -> io::Result<Vec<u8>> {
    let file = File::open(path)?;
    let len = file.metadata()?.len();
    if len < PARALLEL_MIN || usize::try_from(len).is_err() {
        return std::fs::read(path);
    }
    read_in_pieces(&file, len as usize).or_else(|_| std::fs::read(path))
}

#[cfg(unix)]
fn read_in_pieces(file: &File, len: usize) -> io::Result<Vec<u8>> {
    use std::os::unix::fs::FileExt;
    // Zeroed by the kernel as each page is first written, on the thread
    // that writes it.
    let mut bytes = vec![0u8; len];
    bytes
        .par_chunks_mut(PIECE)
        .enumerate()
        .try_for_each(|(k, piece)| file.read_exact_at(piece, (k * PIECE) as u64))?;
    // A file that grew while it was read: what was there at the start is
    // what was asked for, but say so by reading it again whole.
    let mut probe = [0u8; 1];
    if file.read_at(&mut probe, len as u64)? != 0 {
        return Err(io::Error::other("the file grew while it was read"));
    }
    Ok(bytes)
}

#[cfg(not(unix))]
fn read_in_pieces(_file: &File, _len: usize) -> io::Result<Vec<u8>> {
    Err(io::Error::other("read whole"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_big_file_reads_in_pieces_as_in_one_read() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("big.bin");
        // Not a multiple of the piece size, every byte told apart by its
        // offset.
        let len = PARALLEL_MIN as usize + PIECE / 3 + 7;
        let bytes: Vec<u8> = (0..len)
            .map(|i| (i % 251) as u8 ^ (i >> 20) as u8)
            .collect();
        std::fs::write(&path, &bytes).unwrap();
        let file = File::open(&path).unwrap();
        assert!(read_in_pieces(&file, len).unwrap() == bytes);
        assert!(read_whole(&path).unwrap() == bytes);
        // Asked for less than the file holds: refused, so that the caller
        // reads it whole.
        assert!(read_in_pieces(&file, len - 1).is_err());
        let missing = dir.path().join("missing.bin");
        assert_eq!(
            read_whole(&missing).unwrap_err().kind(),
            io::ErrorKind::NotFound
        );
    }
}
