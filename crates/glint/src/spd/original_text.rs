//! NFF text exactly as the original SPD programs print it
//! (spd-generators.md §2.2–§2.4): every real number with C's `%g` from the
//! double the generator computed, integers with `%d`, one space between
//! tokens, the view one sub-keyword a line, a cylinder on one line, and a
//! `\n` after every line. With the generators' evaluation order (§2.11)
//! this reproduces the reference files byte for byte.

use std::io::{self, BufWriter, Write};

use glam::DVec3;

use super::common::{Surface, View};
use super::database_sink::DatabaseSink;
use crate::formats::printf_g::PrintfG;

/// Streams a database as the originals' NFF text. Writing cannot fail
/// midway for a generator, so the first write error is kept and returned by
/// `finish`, and nothing more is written after it.
pub struct OriginalNffStream<W: Write> {
    out: BufWriter<W>,
    error: Option<io::Error>,
}

impl<W: Write> OriginalNffStream<W> {
    pub fn new(out: W) -> OriginalNffStream<W> {
        OriginalNffStream {
            out: BufWriter::with_capacity(1 << 16, out),
            error: None,
        }
    }

    /// Flushes and returns the writer, or the first error met.
    pub fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.into_inner().map_err(|e| e.into_error())
    }

    fn put(&mut self, f: impl FnOnce(&mut BufWriter<W>) -> io::Result<()>) {
        if self.error.is_none() {
            if let Err(e) = f(&mut self.out) {
                self.error = Some(e);
            }
        }
    }
}

/// `x y z`, each with `%g`.
fn xyz(out: &mut impl Write, v: DVec3) -> io::Result<()> {
    write!(out, "{} {} {}", PrintfG(v.x), PrintfG(v.y), PrintfG(v.z))
}

impl<W: Write> DatabaseSink for OriginalNffStream<W> {
    fn background(&mut self, [r, g, b]: [f64; 3]) {
        self.put(|o| writeln!(o, "b {} {} {}", PrintfG(r), PrintfG(g), PrintfG(b)));
    }

    fn view(&mut self, view: &View, width: u32, height: u32) {
        self.put(|o| {
            o.write_all(b"v\nfrom ")?;
            xyz(o, view.from)?;
            o.write_all(b"\nat ")?;
            xyz(o, view.at)?;
            o.write_all(b"\nup ")?;
            xyz(o, view.up)?;
            writeln!(o, "\nangle {}", PrintfG(view.angle))?;
            writeln!(o, "hither {}", PrintfG(view.hither))?;
            writeln!(o, "resolution {width} {height}")
        });
    }

    fn light(&mut self, position: DVec3) {
        self.put(|o| {
            o.write_all(b"l ")?;
            xyz(o, position)?;
            o.write_all(b"\n")
        });
    }

    fn surface(&mut self, s: &Surface) {
        let [r, g, b] = s.color;
        self.put(|o| {
            writeln!(
                o,
                "f {} {} {} {} {} {} {} {}",
                PrintfG(r),
                PrintfG(g),
                PrintfG(b),
                PrintfG(s.kd),
                PrintfG(s.ks),
                PrintfG(s.shine()),
                PrintfG(s.kt),
                PrintfG(s.ior)
            )
        });
    }

    fn sphere(&mut self, center: DVec3, radius: f64) {
        self.put(|o| {
            o.write_all(b"s ")?;
            xyz(o, center)?;
            writeln!(o, " {}", PrintfG(radius))
        });
    }

    fn cone(&mut self, base: DVec3, base_radius: f64, apex: DVec3, apex_radius: f64) {
        self.put(|o| {
            o.write_all(b"c ")?;
            xyz(o, base)?;
            write!(o, " {} ", PrintfG(base_radius))?;
            xyz(o, apex)?;
            writeln!(o, " {}", PrintfG(apex_radius))
        });
    }

    fn polygon(&mut self, vertices: &[DVec3]) {
        self.put(|o| {
            writeln!(o, "p {}", vertices.len())?;
            for &v in vertices {
                xyz(o, v)?;
                o.write_all(b"\n")?;
            }
            Ok(())
        });
    }

    fn patch(&mut self, positions: &[DVec3; 3], normals: &[DVec3; 3]) {
        self.put(|o| {
            o.write_all(b"pp 3\n")?;
            for (&p, &n) in positions.iter().zip(normals) {
                xyz(o, p)?;
                o.write_all(b" ")?;
                xyz(o, n)?;
                o.write_all(b"\n")?;
            }
            Ok(())
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(f: impl FnOnce(&mut OriginalNffStream<Vec<u8>>)) -> String {
        let mut stream = OriginalNffStream::new(Vec::new());
        f(&mut stream);
        String::from_utf8(stream.finish().unwrap()).unwrap()
    }

    #[test]
    fn every_entity_is_laid_out_as_the_originals_write_it() {
        let got = text(|s| {
            s.background([0.078, 0.361, 0.753]);
            s.view(
                &View {
                    from: DVec3::new(1.022846, -3.177154, -2.174512),
                    at: DVec3::ZERO,
                    up: DVec3::Z,
                    angle: 45.0,
                    hither: 0.01,
                    resolution: 99,
                },
                512,
                256,
            );
            s.light(DVec3::new(-100.0, -100.0, 100.0));
            s.surface(&Surface {
                color: [1.0, 0.9, 0.7],
                kd: 0.1,
                ks: 0.1,
                highlight_deg: 6.7,
                kt: 0.9,
                ior: 1.5,
            });
            s.sphere(DVec3::new(0.0, 1e-16, -0.0), 1.0 / 6.0);
            s.cone(DVec3::ZERO, 0.15, DVec3::Z, 0.1005);
            s.polygon(&[DVec3::ZERO, DVec3::X, DVec3::Y]);
            s.patch(
                &[DVec3::X, DVec3::Y, DVec3::Z],
                &[DVec3::new(-0.0, 0.5, 1234567.0); 3],
            );
        });
        let want = "b 0.078 0.361 0.753\n\
            v\nfrom 1.02285 -3.17715 -2.17451\nat 0 0 0\nup 0 0 1\nangle 45\nhither 0.01\n\
            resolution 512 256\n\
            l -100 -100 100\n\
            f 1 0.9 0.7 0.1 0.1 101.148 0.9 1.5\n\
            s 0 1e-16 -0 0.166667\n\
            c 0 0 0 0.15 0 0 1 0.1005\n\
            p 3\n0 0 0\n1 0 0\n0 1 0\n\
            pp 3\n1 0 0 -0 0.5 1.23457e+06\n0 1 0 -0 0.5 1.23457e+06\n0 0 1 -0 0.5 1.23457e+06\n";
        assert_eq!(got, want);
    }

    #[test]
    fn a_stream_keeps_its_first_write_error() {
        // A full disk: a slice takes what fits and then refuses.
        let mut disk = [0u8; 16];
        let mut stream = OriginalNffStream::new(&mut disk[..]);
        // More than the buffer holds, so that a write reaches the slice.
        for _ in 0..10_000 {
            stream.light(DVec3::new(1.5, 2.5, 3.5));
        }
        assert!(stream.error.is_some());
        let error = stream.finish().unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::WriteZero);
    }
}
