//! Wavefront OBJ through `tobj`, with MTL materials mapped onto glint's
//! surfaces (Rayshade's attributes, spec 8.1).
//!
//! Before `tobj` sees the text, one pass of our own checks what it would
//! refuse without saying where, and what it would take on trust: every
//! `v`, `vt` and `vn` is numbers, and every index of every `f` names a
//! vertex, texture vertex or normal that exists (1-based, or negative
//! from the end). So errors carry line and column, and `tobj` only reads
//! text that is well-formed.
//!
//! MTL: `Kd` → diffuse, `Ka` → ambient, `Ks` → specular, `Ns` → Phong
//! exponent, `d` → transparency 1 − d (`Tr` → transparency as it is), `Ni`
//! → index of refraction, `illum` 3 or more → a mirror (reflect 1, filtered
//! by the specular colour). What a material leaves out keeps white
//! plastic's value (Rayshade's default surface). A material library that
//! cannot be read is a warning, and its faces get the default surface.
//! Groups and objects are read in file order into one list of faces: the
//! definition is the whole file. Points and lines are ignored.

use std::cell::RefCell;
use std::path::{Path, PathBuf};

use super::mesh::{columns, mean_colour, object_name, MeshBuilder, MeshScene};
use super::nff::quote;
use crate::error::Error;
use crate::math::{Color, Vec3};
use crate::scene::{Surface, SurfaceId};

pub fn read_path(path: &Path) -> crate::Result<MeshScene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse(
        &text,
        &path.display().to_string(),
        &object_name(path),
        Some(&dir),
    )
}

/// Reads OBJ text; `mtl_dir` is where material libraries are looked for
/// (`None`: they are not read, and their faces get the default surface).
pub fn parse(
    text: &str,
    file: &str,
    name: &str,
    mtl_dir: Option<&Path>,
) -> crate::Result<MeshScene> {
    check(text, file)?;
    let failed: RefCell<Vec<String>> = RefCell::new(Vec::new());
    let load_mtl = |p: &Path| -> tobj::MTLLoadResult {
        let Some(dir) = mtl_dir else {
            failed
                .borrow_mut()
                .push(format!("{}: not read", p.display()));
            return Err(tobj::LoadError::OpenFileFailed);
        };
        let full: PathBuf = dir.join(p);
        let result = std::fs::File::open(&full)
            .map_err(|e| format!("{}: {e}", full.display()))
            .and_then(|f| {
                tobj::load_mtl_buf(&mut std::io::BufReader::new(f))
                    .map_err(|e| format!("{}: {e}", full.display()))
            });
        result.map_err(|why| {
            failed.borrow_mut().push(why);
            tobj::LoadError::OpenFileFailed
        })
    };
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, materials) = tobj::load_obj_buf(
        &mut std::io::Cursor::new(text.as_bytes()),
        &options,
        load_mtl,
    )
    .map_err(|e| Error::Invalid(format!("{file}: {e}")))?;
    let mut mesh = MeshBuilder::new(file);
    for why in failed.into_inner() {
        mesh.warnings.push(format!(
            "{file}: cannot read the material library {why}; its faces get the default surface"
        ));
    }
    let materials = materials.unwrap_or_default();
    let mut surfaces: Vec<Option<SurfaceId>> = vec![None; materials.len()];
    let mut uneven = 0usize;
    let mut face_number = 0usize;
    for model in &models {
        let m = &model.mesh;
        let vertex = |i: u32| -> Option<Vec3> {
            let i = i as usize * 3;
            m.positions
                .get(i..i + 3)
                .map(|p| Vec3::new(p[0], p[1], p[2]))
        };
        let smooth = !m.normals.is_empty() && m.normals.len() == m.positions.len();
        uneven += (!m.normals.is_empty() && !smooth) as usize;
        let coloured = !m.vertex_color.is_empty() && m.vertex_color.len() == m.positions.len();
        let material = m
            .material_id
            .and_then(|k| materials.get(k).map(|mat| (k, mat)))
            .map(|(k, mat)| *surfaces[k].get_or_insert_with(|| mesh.surface(surface_of(mat))));
        let mut start = 0usize;
        let arities: Vec<u32> = if m.face_arities.is_empty() {
            vec![3; m.indices.len() / 3]
        } else {
            m.face_arities.clone()
        };
        for arity in arities {
            let end = start + arity as usize;
            let Some(indices) = m.indices.get(start..end) else {
                break;
            };
            start = end;
            face_number += 1;
            let Some(points) = indices
                .iter()
                .map(|&i| vertex(i))
                .collect::<Option<Vec<_>>>()
            else {
                continue;
            };
            let normals = smooth.then(|| {
                indices
                    .iter()
                    .map(|&i| {
                        let i = i as usize * 3;
                        m.normals
                            .get(i..i + 3)
                            .map_or(Vec3::ZERO, |n| Vec3::new(n[0], n[1], n[2]))
                    })
                    .collect()
            });
            let surface = match material {
                Some(s) => s,
                None if coloured => {
                    let colours = indices.iter().filter_map(|&i| {
                        let i = i as usize * 3;
                        m.vertex_color
                            .get(i..i + 3)
                            .map(|c| Color::new(c[0], c[1], c[2]))
                    });
                    match mean_colour(colours) {
                        Some(c) => mesh.colour(c),
                        None => mesh.default_surface(),
                    }
                }
                None => mesh.default_surface(),
            };
            mesh.face(points, normals, surface, face_number);
        }
    }
    if uneven > 0 {
        mesh.warnings.push(format!(
            "{file}: {uneven} group{} normals on some vertices only: shaded flat",
            if uneven == 1 { " has" } else { "s have" }
        ));
    }
    Ok(mesh.finish(name, "face"))
}

/// A material as a surface (the mapping in the file's comment).
pub fn surface_of(m: &tobj::Material) -> Surface {
    let colour = |c: [f32; 3]| Color::new(c[0], c[1], c[2]);
    let mut s = Surface::default_surface();
    if let Some(kd) = m.diffuse {
        s.diffuse = colour(kd);
    }
    if let Some(ka) = m.ambient {
        s.ambient = colour(ka);
    }
    if let Some(ks) = m.specular {
        s.specular = colour(ks);
    }
    if let Some(ns) = m.shininess {
        s.specpow = ns;
    }
    if let Some(d) = m.dissolve {
        s.transp = (1.0 - d).clamp(0.0, 1.0);
    } else if let Some(tr) = m
        .unknown_param
        .get("Tr")
        .and_then(|t| t.trim().parse::<f32>().ok())
    {
        s.transp = tr.clamp(0.0, 1.0);
    }
    if let Some(ni) = m.optical_density {
        s.index = ni;
    }
    if m.illumination_model.is_some_and(|i| i >= 3) {
        s.reflect = 1.0;
    }
    s
}

/// The pass before `tobj` (see the file's comment).
fn check(text: &str, file: &str) -> crate::Result<()> {
    let error = |line: usize, column: usize, message: String| Error::Parse {
        file: file.to_string(),
        line,
        column,
        message,
    };
    let (mut nv, mut nvt, mut nvn) = (0u64, 0u64, 0u64);
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or_default();
        let tokens = columns(content);
        let Some(&(_, keyword)) = tokens.first() else {
            continue;
        };
        let args = &tokens[1..];
        let numbers = |allowed: &[usize], what: &str| -> crate::Result<()> {
            if !allowed.contains(&args.len()) {
                let col = args
                    .get(*allowed.last().unwrap_or(&0))
                    .map_or(content.len() + 1, |t| t.0);
                return Err(error(
                    line,
                    col,
                    format!(
                        "{keyword}: expected {what}, found {} number{}",
                        args.len(),
                        if args.len() == 1 { "" } else { "s" }
                    ),
                ));
            }
            for &(col, t) in args {
                if !t.parse::<f32>().is_ok_and(f32::is_finite) {
                    return Err(error(
                        line,
                        col,
                        format!("{keyword}: expected a finite number, found {}", quote(t)),
                    ));
                }
            }
            Ok(())
        };
        match keyword {
            "v" => {
                numbers(&[3, 4, 6, 7], "x y z [w] or x y z r g b")?;
                nv += 1;
            }
            "vt" => {
                numbers(&[1, 2, 3], "u [v [w]]")?;
                nvt += 1;
            }
            "vn" => {
                numbers(&[3], "x y z")?;
                nvn += 1;
            }
            "f" => {
                if args.len() < 3 {
                    let col = args.last().map_or(1, |t| t.0);
                    return Err(error(
                        line,
                        col,
                        format!("f: a face needs at least 3 vertices, found {}", args.len()),
                    ));
                }
                for &(col, t) in args {
                    let mut parts = t.split('/');
                    let kinds = [
                        ("vertex", nv, false),
                        ("texture vertex", nvt, true),
                        ("normal", nvn, true),
                    ];
                    for (k, (what, n, optional)) in kinds.into_iter().enumerate() {
                        let Some(part) = parts.next() else { break };
                        if part.is_empty() && (optional || k > 0) {
                            continue;
                        }
                        let ok = match part.parse::<i64>() {
                            Ok(i) if i > 0 => i as u64 <= n,
                            Ok(i) if i < 0 => i.unsigned_abs() <= n,
                            _ => false,
                        };
                        if !ok {
                            return Err(error(line, col, format!(
                                "f: {what} index {} is not one of the {n} defined so far (1 to {n}, or -1 to -{n})",
                                quote(part)
                            )));
                        }
                    }
                    if parts.next().is_some() {
                        return Err(error(
                            line,
                            col,
                            format!("f: expected v, v/vt, v//vn or v/vt/vn, found {}", quote(t)),
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_of(text: &str) -> String {
        match parse(text, "t.obj", "t", None) {
            Ok(_) => panic!("accepted:\n{text}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn bad_indices_and_numbers_are_located() {
        let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        assert_eq!(error_of(&format!("{v}f 1 2 4\n")), "t.obj:4:7: f: vertex index '4' is not one of the 3 defined so far (1 to 3, or -1 to -3)");
        assert!(error_of(&format!("{v}f 1 2 0\n")).starts_with("t.obj:4:7:"));
        assert!(error_of(&format!("{v}f 1 2 3//1\n")).contains("normal index '1'"));
        assert!(error_of("v 0 0 zero\n")
            .starts_with("t.obj:1:7: v: expected a finite number, found 'zero'"));
        assert!(error_of("v 0 0\n").starts_with("t.obj:1:"));
        assert!(error_of(&format!("{v}f 1 2\n")).contains("at least 3 vertices"));
        assert!(error_of(&format!("{v}f 1 2 99999999999999999999999\n")).starts_with("t.obj:4:7:"));
    }

    #[test]
    fn materials_map_onto_surfaces() {
        let mtl = "newmtl glass\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nNs 42\nd 0.25\nNi 1.5\nillum 4\n";
        let (materials, _) = tobj::load_mtl_buf(&mut mtl.as_bytes()).unwrap();
        let s = surface_of(&materials[0]);
        assert_eq!(s.ambient, Color::new(0.1, 0.2, 0.3));
        assert_eq!(s.diffuse, Color::new(0.4, 0.5, 0.6));
        assert_eq!(s.specular, Color::new(0.7, 0.8, 0.9));
        assert_eq!(
            (s.specpow, s.transp, s.index, s.reflect),
            (42.0, 0.75, 1.5, 1.0)
        );
        let (tr, _) = tobj::load_mtl_buf(&mut "newmtl t\nTr 0.3\nillum 2\n".as_bytes()).unwrap();
        let s = surface_of(&tr[0]);
        assert_eq!((s.transp, s.reflect), (0.3, 0.0));
        assert_eq!(s.diffuse, Surface::default_surface().diffuse);
    }

    #[test]
    fn faces_keep_their_order_and_vertex_normals_make_patches() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\ng flat\nf 1 2 4 3\ng smooth\nf 1//1 2//1 3//1\n";
        let read = parse(text, "t.obj", "t", None).unwrap();
        let counts = read.scene.tree_counts().primitives;
        assert_eq!((counts.polygon, counts.patch), (1, 1));
        assert!(read.warnings.is_empty(), "{:?}", read.warnings);
    }
}
