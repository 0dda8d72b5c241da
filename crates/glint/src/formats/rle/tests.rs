//! The RLE reader and writer against each other and against bytes that
//! netpbm's `pnmtorle` wrote (the round trips through netpbm itself are in
//! crates/glint/tests/rle_netpbm.rs).

use std::path::Path;

use super::*;

fn back(r: &Raster) -> Raster {
    decode(&encode(r).unwrap(), Path::new("t.rle")).unwrap()
}

fn error(bytes: &[u8]) -> String {
    decode(bytes, Path::new("bad.rle")).unwrap_err().to_string()
}

/// `pnmtorle` of a 3x2 PPM, rows (16,32,48)x3 over (255,0,128) (1,2,3)
/// (4,5,6), with its HISTORY comment shortened to "H=x".
const PNMTORLE_3X2: &[u8] = &[
    0x52, 0xcc, 0, 0, 0, 0, 3, 0, 2, 0, 0x0a, 3, 8, 0, 8, 0, // header, filler
    4, 0, b'H', b'=', b'x', 0, // comments
    2, 0, 5, 2, 0xff, 1, 4, 0, 2, 1, 5, 2, 0, 2, 5, 0, 2, 2, 5, 2, 0x80, 3, 6, 0, // bottom
    1, 1, 2, 0, 5, 2, 0x10, 0x10, 0x10, 0, 2, 1, 5, 2, 0x20, 0x20, 0x20, 0, 2, 2, 5, 2, 0x30, 0x30,
    0x30, 0, 7, 0,
];

#[test]
fn reads_what_pnmtorle_writes() {
    let r = decode(PNMTORLE_3X2, Path::new("a.rle")).unwrap();
    assert_eq!((r.width, r.height, r.channels), (3, 2, 3));
    assert_eq!(
        r.samples,
        [16, 32, 48, 16, 32, 48, 16, 32, 48, 255, 0, 128, 1, 2, 3, 4, 5, 6]
    );
    assert_eq!(r.comments, ["H=x"]);
    assert_eq!((r.alpha, r.background), (None, None));
}

#[test]
fn round_trips_colour_grey_alpha_background_and_comments() {
    let mut r = Raster::from_fn(7, 5, 3, |x, y, c| {
        ((x * 40 + y * 7 + c as u32 * 90) % 256) as u8
    });
    assert_eq!(back(&r), r);
    r.background = Some(vec![0, 40, 180]);
    r.comments = vec!["image_gamma=1.0".into(), "HISTORY=glint".into()];
    r.alpha = Some((0..35).map(|i| (i * 9) as u8).collect());
    assert_eq!(back(&r), r);
    let mut g = Raster::from_fn(4, 3, 1, |x, y, _| (x * y) as u8);
    g.background = Some(vec![0]);
    assert_eq!(back(&g), g);
}

#[test]
fn background_pixels_and_lines_are_skipped() {
    // A 300 x 300 black image with one grey pixel: no pixel data but its own.
    let mut r = Raster::from_fn(
        300,
        300,
        1,
        |x, y, _| if (x, y) == (299, 0) { 9 } else { 0 },
    );
    r.background = Some(vec![0]);
    let bytes = encode(&r).unwrap();
    // header 15 + background 1, long SkipLines 299 (4), SetColor (2),
    // long SkipPixels 299 (4), ByteData 1 (4), EOF (2).
    assert_eq!(bytes.len(), 16 + 4 + 2 + 4 + 4 + 2, "{bytes:?}");
    assert_eq!(&bytes[16..20], &[SKIP_LINES | LONG, 0, 43, 1]);
    assert_eq!(back(&r), r);
}

#[test]
fn long_lines_runs_and_single_pixels() {
    // 900 wide: a run of 300, single pixels between distinct neighbours,
    // a run of exactly 256 and byte data longer than 255.
    let r = Raster::from_fn(900, 2, 3, |x, y, c| match x {
        0..300 => 7 + c,
        300..556 => 200,
        _ => ((x * 3 + y + c as u32) % 251) as u8,
    });
    let bytes = encode(&r).unwrap();
    assert!(
        bytes.windows(4).any(|w| w == [RUN_DATA | LONG, 0, 43, 1]),
        "run of 300"
    );
    // 256 is the longest run of the short form (the operand is count - 1).
    assert!(
        bytes.windows(4).any(|w| w == [RUN_DATA, 255, 200, 0]),
        "run of 256"
    );
    assert!(
        bytes
            .windows(4)
            .any(|w| w == [BYTE_DATA | LONG, 0, 0x57, 1]),
        "344 bytes"
    );
    assert_eq!(back(&r), r);
    let one = Raster::from_fn(1, 1, 3, |_, _, c| c * 100);
    assert_eq!(back(&one), one);
}

#[test]
fn runs_are_used_only_where_they_pay() {
    let r = Raster::from_fn(
        10,
        1,
        1,
        |x, _, _| if (3..6).contains(&x) { 5 } else { x as u8 },
    );
    let bytes = encode(&r).unwrap();
    // No background: SetColor then one ByteData of ten.
    assert_eq!(&bytes[16..20], &[SET_COLOR, 0, BYTE_DATA, 9]);
    let r = Raster::from_fn(20, 1, 1, |x, _, _| if x < 12 { 5 } else { x as u8 });
    let bytes = encode(&r).unwrap();
    assert_eq!(&bytes[18..22], &[RUN_DATA, 11, 5, 0]);
    assert_eq!(back(&r), r);
}

#[test]
fn colour_maps_are_applied() {
    let header = |ncolors: u8, ncmap: u8, cmaplen: u8| {
        let mut h = vec![
            0x52,
            0xcc,
            0,
            0,
            0,
            0,
            2,
            0,
            1,
            0,
            FLAG_NO_BACKGROUND,
            ncolors,
            8,
            ncmap,
            cmaplen,
            0,
        ];
        for c in 0..ncmap as u16 {
            for i in 0..(1u16 << cmaplen) {
                h.extend_from_slice(&((c * 80 + i) << 8).to_le_bytes());
            }
        }
        h
    };
    // A palette on a grey image: values 0 and 1.
    let mut f = header(1, 3, 8);
    f.extend_from_slice(&[SET_COLOR, 0, BYTE_DATA, 1, 0, 1, EOF, 0]);
    let r = decode(&f, Path::new("p.rle")).unwrap();
    assert_eq!(r.channels, 3);
    assert_eq!(r.samples, [0, 80, 160, 1, 81, 161]);
    // A short map and a value past its end.
    let mut f = header(1, 3, 1);
    f.extend_from_slice(&[SET_COLOR, 0, BYTE_DATA, 1, 1, 2, EOF, 0]);
    assert!(error(&f).contains("past the end of the 2-entry colour map"));
    let mut f = header(1, 1, 8);
    f.extend_from_slice(&[EOF, 0]);
    assert!(error(&f).contains("1 colour map channels"));
}

#[test]
fn clear_first_fills_with_the_background_else_zero() {
    let file = |flags: u8| {
        vec![
            0x52,
            0xcc,
            0,
            0,
            0,
            0,
            2,
            0,
            1,
            0,
            flags,
            1,
            8,
            0,
            8,
            33,
            SET_COLOR,
            0,
            SKIP_PIXELS,
            1,
            RUN_DATA,
            0,
            5,
            0,
            EOF,
            0,
        ]
    };
    let samples = |flags| decode(&file(flags), Path::new("c.rle")).unwrap().samples;
    assert_eq!(samples(FLAG_CLEAR_FIRST), [33, 5]);
    assert_eq!(samples(0), [0, 5]);
}

#[test]
fn damaged_files_are_refused() {
    let good = encode(&Raster::from_fn(3, 2, 3, |x, _, _| x as u8 * 50)).unwrap();
    assert!(error(b"P6").contains("shorter than its 15-byte header"));
    let mut magic = good.clone();
    magic[0] = 0;
    assert!(error(&magic).contains("magic number"));
    for cut in [16, 20, good.len() - 3, good.len() - 2] {
        let e = error(&good[..cut]);
        assert!(
            e.starts_with("bad.rle: ") && e.contains("truncated"),
            "{cut}: {e}"
        );
    }
    let mut bits = good.clone();
    bits[12] = 16;
    assert!(error(&bits).contains("16 bits a pixel"));
    let mut huge = good.clone();
    huge[6..10].copy_from_slice(&[0xff, 0xff, 0xff, 0xff]);
    assert!(error(&huge).contains("more than the"));
    let ops = |ops: &[u8]| {
        let mut f = good[..16].to_vec();
        f.extend_from_slice(ops);
        error(&f)
    };
    assert!(ops(&[SET_COLOR, 3, EOF, 0]).contains("channel 3"));
    assert!(ops(&[SET_COLOR, 255, EOF, 0]).contains("no alpha flag"));
    assert!(ops(&[RUN_DATA, 0, 1, 0, EOF, 0]).contains("before any channel"));
    assert!(ops(&[SET_COLOR, 0, RUN_DATA, 3, 1, 0, EOF, 0]).contains("outside the 3x2 image"));
    assert!(ops(&[SKIP_LINES, 2, SET_COLOR, 0, RUN_DATA, 0, 1, 0]).contains("outside"));
    assert!(ops(&[9, 0]).contains("unknown instruction 9"));
}

#[test]
fn a_colour_map_length_without_a_map_is_ignored() {
    // Found by fuzzing: cmaplen 255 with no map channels once overflowed.
    let f = [
        0x52,
        0xcc,
        0,
        0,
        0,
        0,
        1,
        0,
        1,
        0,
        FLAG_NO_BACKGROUND,
        1,
        8,
        0,
        255,
        0,
        EOF,
        0,
    ];
    assert_eq!(decode(&f, Path::new("m.rle")).unwrap().samples, [0]);
}

#[test]
fn the_writer_refuses_what_readers_cannot_take() {
    let mut r = Raster::from_fn(2, 1, 3, |_, _, _| 0);
    r.width = MAX_SIDE + 1;
    assert!(encode(&r).is_err());
    let mut r = Raster::from_fn(2, 1, 3, |_, _, _| 0);
    r.samples.pop();
    assert!(encode(&r).is_err());
}

#[test]
fn a_grey_image_with_a_colour_map_has_a_colour_background() {
    // Found by fuzzing: one channel, a three-channel map and a background
    // of one value decoded to three channels but a one-value background,
    // which the writer (rightly) refused.
    let f = [
        0x52, 0xcc, 0, 0, 0, 0, 6, 0, 1, 0, 0, 1, 8, 3, 1, 0, 0, 0x10, 0, 0x20, 0, 0x30, 0, 0x40,
        0, 0x50, 0, 0xff, 7, 0,
    ];
    let r = decode(&f, Path::new("m.rle")).unwrap();
    assert_eq!(r.channels, 3);
    assert_eq!(r.background.as_deref().map(<[u8]>::len), Some(3));
    assert_eq!(
        decode(&encode(&r).unwrap(), Path::new("again.rle"))
            .unwrap()
            .samples,
        r.samples
    );
}
