//! The checking pass over OBJ and MTL text, before `tobj` sees it.
//!
//! Every statement is validated (numbers, finite coordinates, face indices against the
//! vertices defined so far), so that errors name their line, and the legal forms `tobj`
//! rejects, misreads or panics on are rewritten (inline comments, `vt u`, `Kd r`, vertex
//! colours, `l` polylines, which `tobj` would turn into faces).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::{Error, Result};

/// The OBJ after the checking pass.
pub(super) struct ObjScan {
    /// The text for tobj: one line per input line, so its model order matches the file.
    pub(super) text: String,
    /// `mtllib` names with their line.
    pub(super) mtllibs: Vec<(String, usize)>,
    /// `usemtl` names with their line.
    pub(super) usemtl: Vec<(String, usize)>,
    pub(super) warnings: Vec<String>,
}

/// Counts statements that are skipped, for one warning each: (count, first line).
#[derive(Default)]
struct Skipped(BTreeMap<String, (usize, usize)>);

impl Skipped {
    fn add(&mut self, what: impl Into<String>, line: usize) {
        self.0.entry(what.into()).or_insert((0, line)).0 += 1;
    }
}

/// Parses a coordinate: a finite number that fits in f32 (the scene stores f32).
fn coord(file: &Path, line: usize, key: &str, tok: &str) -> Result<f64> {
    let x: f64 = tok.parse().map_err(|_| {
        Error::bad(
            file,
            format!("line {line}"),
            format!("'{key}': '{tok}' is not a number"),
        )
    })?;
    if !x.is_finite() || x.abs() > f64::from(f32::MAX) {
        return Err(Error::bad(
            file,
            format!("line {line}"),
            format!("'{key}': '{tok}' is not a finite number"),
        ));
    }
    Ok(x)
}

/// A name without a trailing ` # comment` (a `#` inside a name is kept).
fn strip_comment(s: &str) -> &str {
    let cut = s
        .char_indices()
        .find(|&(i, c)| c == '#' && s[..i].ends_with(char::is_whitespace))
        .map_or(s.len(), |(i, _)| i);
    s[..cut].trim_end()
}

/// The statement of a data line without its trailing comment.
fn data_tokens(line: &str) -> impl Iterator<Item = &str> {
    line.split('#').next().unwrap_or("").split_whitespace()
}

pub(super) fn scan_obj(file: &Path, text: &str) -> Result<ObjScan> {
    let mut out = String::with_capacity(text.len() + 64);
    let mut mtllibs = Vec::new();
    let mut usemtl = Vec::new();
    let mut skipped = Skipped::default();
    let (mut nv, mut nvt, mut nvn) = (0usize, 0usize, 0usize);
    let mut coloured = 0usize;
    let mut first_coloured = 0usize;
    // tobj gives corners without `vn` no normal at all, so one such face would misalign an
    // object's normals with its vertices. When the file has normals, those corners are pointed
    // at a placeholder normal instead, which `geometry` replaces by the face's own.
    let placeholder = text
        .lines()
        .any(|l| l.split_whitespace().next() == Some("vn"));
    if placeholder {
        let _ = writeln!(out, "vn {NO_NORMAL} {NO_NORMAL} {NO_NORMAL}");
    }

    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let at = || format!("line {n}");
        let mut words = raw.split_whitespace();
        let key = words.next().unwrap_or("");
        match key {
            "v" => {
                let t: Vec<&str> = data_tokens(raw).skip(1).collect();
                let mut xyz = [0f64; 3];
                if t.len() < 3 {
                    return Err(Error::bad(
                        file,
                        at(),
                        "'v' needs 3 coordinates (x y z [w] or x y z r g b)",
                    ));
                }
                for k in 0..3 {
                    xyz[k] = coord(file, n, "v", t[k])?;
                }
                match t.len() {
                    3 => {}
                    4 => {
                        let w = coord(file, n, "v", t[3])?;
                        if w == 0.0 {
                            return Err(Error::bad(file, at(), "'v' has weight w = 0"));
                        }
                        xyz = xyz.map(|x| x / w);
                    }
                    6 => {
                        for tok in &t[3..] {
                            coord(file, n, "v", tok)?;
                        }
                        coloured += 1;
                        if first_coloured == 0 {
                            first_coloured = n;
                        }
                    }
                    _ => {
                        return Err(Error::bad(
                            file,
                            at(),
                            format!(
                                "'v' has {} numbers; expected x y z, x y z w or x y z r g b",
                                t.len()
                            ),
                        ))
                    }
                }
                nv += 1;
                // Rewritten without colours: tobj fails when only some vertices carry them.
                if t.len() == 3 {
                    let _ = writeln!(out, "v {} {} {}", t[0], t[1], t[2]);
                } else {
                    let _ = writeln!(out, "v {} {} {}", xyz[0], xyz[1], xyz[2]);
                }
                continue;
            }
            "vt" => {
                let t: Vec<&str> = data_tokens(raw).skip(1).collect();
                if t.is_empty() || t.len() > 3 {
                    return Err(Error::bad(
                        file,
                        at(),
                        "'vt' needs 1 to 3 numbers (u [v [w]])",
                    ));
                }
                for tok in &t {
                    coord(file, n, "vt", tok)?;
                }
                nvt += 1;
                let v = t.get(1).copied().unwrap_or("0");
                let _ = writeln!(out, "vt {} {v}", t[0]);
                continue;
            }
            "vn" => {
                let t: Vec<&str> = data_tokens(raw).skip(1).collect();
                if t.len() != 3 {
                    return Err(Error::bad(file, at(), "'vn' needs 3 numbers"));
                }
                for tok in &t {
                    coord(file, n, "vn", tok)?;
                }
                nvn += 1;
                let _ = writeln!(out, "vn {} {} {}", t[0], t[1], t[2]);
                continue;
            }
            "f" => {
                let t: Vec<&str> = data_tokens(raw).skip(1).collect();
                for tok in &t {
                    check_face_vertex(file, n, tok, [nv, nvt, nvn])?;
                }
                if t.len() < 3 {
                    skipped.add("faces with fewer than 3 vertices", n);
                    out.push('\n');
                } else if placeholder {
                    let corners: Vec<String> = t.iter().map(|c| placeholder_corner(c)).collect();
                    let _ = writeln!(out, "f {}", corners.join(" "));
                } else {
                    let _ = writeln!(out, "f {}", t.join(" "));
                }
                continue;
            }
            // tobj reads `l` as a face: a 3-point polyline would become a triangle.
            "l" => {
                skipped.add("line elements ('l')", n);
                out.push('\n');
                continue;
            }
            "p" => skipped.add("point elements ('p')", n),
            "mtllib" | "usemtl" => {
                let name = strip_comment(raw.trim_start()[key.len()..].trim());
                if name.is_empty() {
                    return Err(Error::bad(file, at(), format!("'{key}' without a name")));
                }
                if key == "usemtl" {
                    usemtl.push((name.to_owned(), n));
                    // Normalised to one space: tobj splits the name off at the first space.
                    let _ = writeln!(out, "usemtl {name}");
                    continue;
                }
                // `mtllib a.mtl b.mtl` names two libraries, unless one file has that name.
                let dir = file.parent().unwrap_or(Path::new(""));
                let names: Vec<&str> = if dir.join(name).exists() {
                    vec![name]
                } else {
                    name.split_whitespace().collect()
                };
                for lib in names {
                    mtllibs.push((lib.to_owned(), n));
                    // Extra lines are harmless: tobj reports no line numbers.
                    let _ = writeln!(out, "mtllib {lib}");
                }
                continue;
            }
            "" | "o" | "g" | "s" => {}
            k if k.starts_with('#') => {}
            "vp" | "cstype" | "deg" | "bmat" | "step" | "curv" | "curv2" | "surf" | "parm"
            | "trim" | "hole" | "scrv" | "sp" | "end" | "con" => {
                skipped.add("free-form geometry statements (curves, surfaces)", n)
            }
            k => skipped.add(format!("'{k}' statements"), n),
        }
        out.push_str(raw);
        out.push('\n');
    }

    let mut warnings = Vec::new();
    if coloured > 0 {
        warnings.push(format!(
            "{coloured} vertices carry colours (first at line {first_coloured}): not supported, ignored"
        ));
    }
    for (what, (count, first)) in skipped.0 {
        warnings.push(format!(
            "{count} {what} skipped (first at line {first}): not supported"
        ));
    }
    Ok(ObjScan {
        text: out,
        mtllibs,
        usemtl,
        warnings,
    })
}

/// The components tobj reads for a corner without `vn` when the file has normals: not a
/// number, which no checked `vn` is, so `geometry` can tell the two apart.
pub(super) const NO_NORMAL: f32 = f32::NAN;

/// A checked face corner rewritten for a text that starts with the [`NO_NORMAL`] placeholder:
/// positive `vn` indices move up by one, a corner without `vn` points at the placeholder.
/// (Negative indices count back from the current normal and stay as they are.)
fn placeholder_corner(corner: &str) -> String {
    let mut parts = corner.split('/');
    let v = parts.next().unwrap_or("");
    let vt = parts.next().unwrap_or("");
    match parts.next().filter(|vn| !vn.is_empty()) {
        Some(vn) => match vn.parse::<i64>() {
            Ok(k) if k > 0 => format!("{v}/{vt}/{}", k + 1),
            _ => corner.to_owned(),
        },
        None => format!("{v}/{vt}/1"),
    }
}

/// Checks one `v/vt/vn` corner of a face against the counts of each kind defined so far.
fn check_face_vertex(file: &Path, line: usize, tok: &str, counts: [usize; 3]) -> Result<()> {
    const KINDS: [&str; 3] = ["vertex", "texture coordinate", "normal"];
    let at = || format!("line {line}");
    let parts: Vec<&str> = tok.split('/').collect();
    if parts.len() > 3 || parts[0].is_empty() {
        return Err(Error::bad(
            file,
            at(),
            format!("face corner '{tok}' is not v, v/vt, v//vn or v/vt/vn"),
        ));
    }
    for (k, part) in parts.iter().enumerate() {
        if part.is_empty() {
            continue;
        }
        let idx: i64 = part.parse().map_err(|_| {
            Error::bad(
                file,
                at(),
                format!("face corner '{tok}': '{part}' is not an index"),
            )
        })?;
        let have = counts[k] as i64;
        let kind = KINDS[k];
        let ok = if idx > 0 {
            idx <= have
        } else {
            idx < 0 && have + idx >= 0
        };
        if !ok {
            let msg = if idx == 0 {
                format!("face references {kind} 0 (OBJ indices start at 1)")
            } else {
                format!(
                    "face references {kind} {idx}, but only {have} {kind}s are defined before this line"
                )
            };
            return Err(Error::bad(file, at(), msg));
        }
    }
    Ok(())
}

/// An MTL file after the checking pass.
pub(super) struct MtlScan {
    pub(super) text: String,
    pub(super) warnings: Vec<String>,
    /// Texture files the materials name (`map_Kd` …).
    pub(super) textures: Vec<MtlTexture>,
}

/// A texture statement of an MTL file.
pub(super) struct MtlTexture {
    /// The file name: the statement's last token.
    pub(super) file: String,
    pub(super) line: usize,
    /// The material it belongs to.
    pub(super) material: String,
    /// The statement's keyword as written (`map_Kd`, `bump`…).
    pub(super) key: String,
    /// A map snell renders (the others are only checked): see [`is_sampled`].
    pub(super) sampled: bool,
}

/// Statements that name a texture file (its name is the last token, after any options).
fn is_texture_statement(key: &str) -> bool {
    let k = key.to_ascii_lowercase();
    k.starts_with("map_") || matches!(k.as_str(), "bump" | "disp" | "decal" | "refl" | "norm")
}

/// The texture statements whose image a material samples: colour, roughness, metalness,
/// coverage and the normal map (`map_Bump`/`bump` as Blender writes it, or `norm`).
pub(super) fn is_sampled(key: &str) -> bool {
    matches!(
        key.to_ascii_lowercase().as_str(),
        "map_kd" | "map_pr" | "map_pm" | "map_d" | "map_bump" | "bump" | "norm"
    )
}

/// The statements tobj stores in one field count as one map: `map_Bump`, `map_bump` and
/// `bump` all set its `normal_texture`, the last one winning.
pub(super) fn map_class(key: &str) -> String {
    let k = key.to_ascii_lowercase();
    if k == "map_bump" {
        "bump".to_owned()
    } else {
        k
    }
}

pub(super) fn scan_mtl(file: &Path, text: &str) -> Result<MtlScan> {
    let mut out = String::with_capacity(text.len() + 64);
    let mut warnings = Vec::new();
    let mut textures = Vec::new();
    let mut before_newmtl = Skipped::default();
    let mut in_material = false;
    let mut material = String::new();
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let at = || format!("line {n}");
        let key = raw.split_whitespace().next().unwrap_or("");
        let t: Vec<&str> = data_tokens(raw).skip(1).collect();
        match key {
            "newmtl" => {
                let name = strip_comment(raw.trim_start()[key.len()..].trim());
                if name.is_empty() {
                    return Err(Error::bad(file, at(), "'newmtl' without a name"));
                }
                in_material = true;
                material = name.to_owned();
                let _ = writeln!(out, "newmtl {name}");
                continue;
            }
            "Ka" | "Kd" | "Ks" | "Ke" | "Tf" => {
                if matches!(t.first(), Some(&"spectral") | Some(&"xyz")) {
                    return Err(Error::bad(
                        file,
                        at(),
                        format!("'{key} {}': only RGB colours are supported", t[0]),
                    ));
                }
                let c: Vec<f64> = t
                    .iter()
                    .map(|tok| coord(file, n, key, tok))
                    .collect::<Result<_>>()?;
                // `Kd r` means grey; tobj wants three numbers (and panics on fewer).
                let (r, g, b) = match (c.len(), t.as_slice()) {
                    (1, [r]) => (*r, *r, *r),
                    (3, [r, g, b]) => (*r, *g, *b),
                    _ => {
                        return Err(Error::bad(
                            file,
                            at(),
                            format!("'{key}' needs 1 or 3 numbers, found {}", c.len()),
                        ))
                    }
                };
                if in_material {
                    let _ = writeln!(out, "{key} {r} {g} {b}");
                } else {
                    before_newmtl.add(key, n);
                    out.push('\n');
                }
                continue;
            }
            // Blender's PBR extension writes one number for each of Ps, Pc, Pcr, aniso, anisor.
            "Ns" | "Ni" | "d" | "Tr" | "Pr" | "Pm" | "Ps" | "Pc" | "Pcr" | "aniso" | "anisor"
            | "illum" => {
                if t.len() != 1 {
                    return Err(Error::bad(
                        file,
                        at(),
                        format!("'{key}' needs one number, found '{}'", t.join(" ")),
                    ));
                }
                if key == "illum" {
                    if t[0].parse::<u8>().map_or(true, |v| v > 10) {
                        return Err(Error::bad(
                            file,
                            at(),
                            format!("'illum {}': expected an integer 0 to 10", t[0]),
                        ));
                    }
                } else {
                    coord(file, n, key, t[0])?;
                }
                if in_material {
                    let _ = writeln!(out, "{key} {}", t[0]);
                } else {
                    before_newmtl.add(key, n);
                    out.push('\n');
                }
                continue;
            }
            "" => {}
            k if k.starts_with('#') => {}
            k if !in_material => before_newmtl.add(k, n),
            k if is_texture_statement(k) => match t.last() {
                Some(f) => textures.push(MtlTexture {
                    file: f.to_string(),
                    line: n,
                    material: material.clone(),
                    key: k.to_owned(),
                    sampled: is_sampled(k),
                }),
                None => {
                    return Err(Error::bad(file, at(), format!("'{k}' without a file name")));
                }
            },
            _ => {}
        }
        out.push_str(raw);
        out.push('\n');
    }
    for (key, (count, first)) in before_newmtl.0 {
        warnings.push(format!(
            "{}: {count} '{key}' statement(s) before any newmtl (first at line {first}): ignored",
            file.display()
        ));
    }
    Ok(MtlScan {
        text: out,
        warnings,
        textures,
    })
}
