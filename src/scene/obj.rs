//! The OBJ + MTL loader: Wavefront geometry and materials, read through `tobj`, fed to a
//! [`SceneBuilder`].
//!
//! `tobj` only ever sees text this module has checked. A first pass over each file validates
//! every statement (numbers, finite coordinates, face indices against the vertices defined so
//! far), so that errors name their line, and rewrites the legal forms `tobj` rejects, misreads or
//! panics on (inline comments, `vt u`, `Kd r`, vertex colours, `l` polylines, which `tobj` would
//! turn into faces). OBJ has no cameras or lights; how materials map onto [`Bsdf`] is described
//! on `map_material`.

use std::cell::RefCell;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DMat4, DVec3, Vec2, Vec3};

use super::builder::{LocalMesh, SceneBuilder, SphereHint};
use super::texture::{check_image, load_texture, ImageCheck, Wrap};
use super::{Bsdf, LoadOptions, Material, MaterialTextures, Scene, Texture, TextureRef};
use crate::{Error, Result};

/// Loads an `.obj` file with the `.mtl` libraries it names.
///
/// Geometry is taken as world space. Every object/material group becomes one mesh, offered to
/// sphere detection. A missing `.mtl`, an unknown `usemtl` name and faces without a material
/// give a grey diffuse default and a warning.
pub fn load(path: &Path, opts: &LoadOptions) -> Result<Scene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    load_with(path, bytes, &|p: &Path| std::fs::read(p), opts)
}

/// Loads OBJ text held in memory, as [`load`] would load it from `path` (which names it in
/// messages and locates relative `.mtl` files). `read` returns the bytes of a material
/// library path, or an I/O error (`NotFound` for a missing one, which is a warning).
pub fn load_from_memory(
    path: &Path,
    bytes: &[u8],
    read: &dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    opts: &LoadOptions,
) -> Result<Scene> {
    load_with(path, bytes.to_vec(), read, opts)
}

fn load_with(
    path: &Path,
    bytes: Vec<u8>,
    read: &dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    opts: &LoadOptions,
) -> Result<Scene> {
    let text = lossy_text(bytes);
    let scan = scan_obj(path, &text)?;
    drop(text);

    let mut builder = SceneBuilder::new(path.display().to_string(), opts);
    for w in &scan.warnings {
        builder.warn(w.clone());
    }

    let dir = path.parent().unwrap_or(Path::new(""));
    let libs = RefCell::new(MtlLibs {
        read,
        warnings: Vec::new(),
        error: None,
        textures: HashMap::new(),
    });
    let mut reader = scan.text.as_bytes();
    let loaded = tobj::load_obj_buf(&mut reader, &tobj::GPU_LOAD_OPTIONS, |name| {
        libs.borrow_mut().load(dir, name, &scan.mtllibs)
    });
    let MtlLibs {
        warnings: lib_warnings,
        error,
        textures: mut decoded,
        ..
    } = libs.into_inner();
    if let Some(e) = error {
        return Err(e);
    }
    for w in lib_warnings {
        builder.warn(w);
    }
    // The scan rejects everything tobj would; an error here is a gap in the scan.
    let (models, materials) =
        loaded.map_err(|e| Error::bad(path, "file", format!("OBJ parser: {e}")))?;
    // A missing library was already reported by `MtlLibs::load`.
    let materials = materials.unwrap_or_default();

    let known: HashSet<&str> = materials.iter().map(|m| m.name.as_str()).collect();
    let mut unknown: Vec<String> = Vec::new();
    let mut seen = HashSet::new();
    for (name, line) in &scan.usemtl {
        if !known.contains(name.as_str()) && seen.insert(name.as_str()) {
            unknown.push(format!("'{name}' (line {line})"));
        }
    }
    if !unknown.is_empty() {
        builder.warn(format!(
            "{} usemtl name(s) not found in the material libraries, grey diffuse default used: {}",
            unknown.len(),
            list_some(&unknown)
        ));
    }

    let mut warnings = Vec::new();
    let mut images: HashMap<PathBuf, u32> = HashMap::new();
    for m in &materials {
        let mut mapped = map_material(m, &mut warnings);
        if let Some(spec) = &m.diffuse_texture {
            mapped.textures.base_color = diffuse_texture(
                path,
                dir,
                &m.name,
                spec,
                &mut images,
                &mut decoded,
                &mut builder,
            )?;
        }
        builder.add_material(mapped);
    }
    for w in warnings.drain(..) {
        builder.warn(w);
    }

    let mut name_count: HashMap<&str, usize> = HashMap::new();
    for m in &models {
        *name_count.entry(m.name.as_str()).or_insert(0) += 1;
    }
    let mut default_material = None;
    let mut name_seen: HashMap<&str, usize> = HashMap::new();
    let mut no_normals = 0usize;
    for model in &models {
        let k = name_seen.entry(model.name.as_str()).or_insert(0);
        *k += 1;
        let name = if name_count[model.name.as_str()] > 1 {
            format!("{}#{}", model.name, k)
        } else {
            model.name.clone()
        };
        let material = match model.mesh.material_id.filter(|&i| i < materials.len()) {
            Some(i) => i as u32,
            None => *default_material
                .get_or_insert_with(|| builder.add_material(Material::default_grey())),
        };
        if let Some(mesh) = convert_mesh(&model.mesh, &name, material, &mut warnings) {
            if model.mesh.normals.is_empty() {
                no_normals += 1;
            }
            // Positions are stored relative to the mesh centre and placed by a translation, so
            // coordinates far from the origin keep what precision the parser gave them.
            let centre = mesh.1;
            builder.add_mesh(
                Arc::new(mesh.0),
                DMat4::from_translation(centre),
                name,
                SphereHint::Detect,
            );
        }
    }
    if no_normals > 0 {
        warnings.push(format!(
            "{no_normals} object(s) without vn normals: shaded with flat geometric normals"
        ));
    }
    for w in warnings {
        builder.warn(w);
    }
    builder.finish()
}

/// A text file's contents; bytes that are not UTF-8 (Latin-1 comments are common) are
/// replaced rather than rejected.
fn lossy_text(bytes: Vec<u8>) -> String {
    match String::from_utf8(bytes) {
        Ok(s) => s,
        Err(e) => String::from_utf8_lossy(e.as_bytes()).into_owned(),
    }
}

/// Up to five items of a list, then a count of the rest.
fn list_some(items: &[String]) -> String {
    let mut s = items.iter().take(5).cloned().collect::<Vec<_>>().join(", ");
    if items.len() > 5 {
        let _ = write!(s, " and {} more", items.len() - 5);
    }
    s
}

// ---------------------------------------------------------------------------------------------
// The checking pass over the OBJ text
// ---------------------------------------------------------------------------------------------

/// The OBJ after the checking pass.
struct ObjScan {
    /// The text for tobj: one line per input line, so its model order matches the file.
    text: String,
    /// `mtllib` names with their line.
    mtllibs: Vec<(String, usize)>,
    /// `usemtl` names with their line.
    usemtl: Vec<(String, usize)>,
    warnings: Vec<String>,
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

fn scan_obj(file: &Path, text: &str) -> Result<ObjScan> {
    let mut out = String::with_capacity(text.len() + 64);
    let mut mtllibs = Vec::new();
    let mut usemtl = Vec::new();
    let mut skipped = Skipped::default();
    let (mut nv, mut nvt, mut nvn) = (0usize, 0usize, 0usize);
    let mut coloured = 0usize;
    let mut first_coloured = 0usize;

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

// ---------------------------------------------------------------------------------------------
// Material libraries
// ---------------------------------------------------------------------------------------------

/// State of the `mtllib` loads tobj asks for while it parses.
struct MtlLibs<'r> {
    /// Reads a library file (the file system, or memory for the fuzzer).
    read: &'r dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    warnings: Vec<String>,
    /// The first fatal problem; tobj is told the load failed and the error is returned after.
    error: Option<Error>,
    /// The `map_Kd` images, decoded while checking (`None`: a format snell does not read),
    /// by path, for `diffuse_texture` to take.
    textures: HashMap<PathBuf, Option<Texture>>,
}

impl MtlLibs<'_> {
    fn load(&mut self, dir: &Path, name: &Path, lines: &[(String, usize)]) -> tobj::MTLLoadResult {
        let fail = Err(tobj::LoadError::OpenFileFailed);
        if self.error.is_some() {
            return fail;
        }
        let line = lines
            .iter()
            .find(|(n, _)| Path::new(n) == name)
            .map(|(_, l)| *l)
            .unwrap_or(0);
        let mut path: PathBuf = dir.join(name);
        let mut read = (self.read)(&path);
        // Files written on Windows may separate directories with backslashes.
        if read
            .as_ref()
            .is_err_and(|e| e.kind() == std::io::ErrorKind::NotFound)
        {
            let alt = dir.join(name.to_string_lossy().replace('\\', "/"));
            if alt != path {
                if let Ok(b) = (self.read)(&alt) {
                    path = alt;
                    read = Ok(b);
                }
            }
        }
        let bytes = match read {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                self.warnings.push(format!(
                    "material library '{}' (mtllib at line {line}) not found: its materials \
                     are replaced by a grey diffuse default",
                    path.display()
                ));
                return fail;
            }
            Err(e) => {
                self.error = Some(Error::io(&path, e));
                return fail;
            }
        };
        let text = lossy_text(bytes);
        let scan = match scan_mtl(&path, &text) {
            Ok(s) => s,
            Err(e) => {
                self.error = Some(e);
                return fail;
            }
        };
        self.warnings.extend(scan.warnings);
        if let Err(e) = self.check_textures(&path, &scan.textures) {
            self.error = Some(e);
            return fail;
        }
        let mut reader = scan.text.as_bytes();
        let result = tobj::load_mtl_buf(&mut reader);
        if let Err(e) = &result {
            self.error = Some(Error::bad(&path, "file", format!("MTL parser: {e}")));
        }
        result
    }
}

impl MtlLibs<'_> {
    /// Reads and decodes each texture a library names (once per file), so that a missing or
    /// corrupt one is reported with its line now. The `map_Kd` images, which are rendered, are
    /// kept in [`MtlLibs::textures`]; the others (`bump`, `map_Ks`, …) are only checked.
    fn check_textures(&mut self, mtl: &Path, textures: &[MtlTexture]) -> Result<()> {
        let dir = mtl.parent().unwrap_or(Path::new(""));
        let sampled: HashSet<&str> = textures
            .iter()
            .filter(|t| t.sampled)
            .map(|t| t.file.as_str())
            .collect();
        let mut seen = HashSet::new();
        for MtlTexture {
            file: name, line, ..
        } in textures
        {
            if !seen.insert(name.as_str()) {
                continue;
            }
            let at = format!("line {line}");
            let path = dir.join(name.replace('\\', "/"));
            if self.textures.contains_key(&path) {
                // Decoded for another library that names it too.
                continue;
            }
            let bytes = match (self.read)(&path) {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}' not found", path.display()),
                    ))
                }
                Err(e) => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}': {e}", path.display()),
                    ))
                }
            };
            let checked = if sampled.contains(name.as_str()) {
                load_texture(name, name, None, &bytes).map(|c| match c {
                    ImageCheck::Readable(t) => ImageCheck::Readable(Some(t)),
                    ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
                })
            } else {
                check_image(name, None, &bytes).map(|c| match c {
                    ImageCheck::Readable(()) => ImageCheck::Readable(None),
                    ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
                })
            };
            match checked {
                Ok(ImageCheck::Readable(Some(t))) => {
                    self.textures.insert(path, Some(t));
                }
                Ok(ImageCheck::Readable(None)) => {}
                Ok(ImageCheck::Unsupported(f)) => {
                    self.warnings.push(format!(
                        "{}: line {line}: texture '{name}': {f} images are not supported: ignored",
                        mtl.display()
                    ));
                    self.textures.insert(path, None);
                }
                Err(e) => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}': {e}", path.display()),
                    ))
                }
            }
        }
        Ok(())
    }
}

/// An MTL file after the checking pass.
struct MtlScan {
    text: String,
    warnings: Vec<String>,
    /// Texture files the materials name (`map_Kd` …).
    textures: Vec<MtlTexture>,
}

/// A texture statement of an MTL file.
struct MtlTexture {
    /// The file name: the statement's last token.
    file: String,
    line: usize,
    /// A `map_Kd`, which snell renders (the others are only checked).
    sampled: bool,
}

/// Statements that name a texture file (its name is the last token, after any options).
fn is_texture_statement(key: &str) -> bool {
    let k = key.to_ascii_lowercase();
    k.starts_with("map_") || matches!(k.as_str(), "bump" | "disp" | "decal" | "refl" | "norm")
}

fn scan_mtl(file: &Path, text: &str) -> Result<MtlScan> {
    let mut out = String::with_capacity(text.len() + 64);
    let mut warnings = Vec::new();
    let mut textures = Vec::new();
    let mut before_newmtl = Skipped::default();
    let mut in_material = false;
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
            "Ns" | "Ni" | "d" | "Tr" | "Pr" | "Pm" | "illum" => {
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
                    sampled: k.eq_ignore_ascii_case("map_Kd"),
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

// ---------------------------------------------------------------------------------------------
// Material mapping
// ---------------------------------------------------------------------------------------------

fn v3(c: [f32; 3]) -> Vec3 {
    Vec3::from_array(c)
}

/// A number or colour that tobj leaves in `unknown_param` (already checked by [`scan_mtl`]).
fn param(m: &tobj::Material, key: &str) -> Option<Vec<f32>> {
    let v = m.unknown_param.get(key)?;
    v.split_whitespace().map(|t| t.parse().ok()).collect()
}

fn param1(m: &tobj::Material, key: &str) -> Option<f32> {
    param(m, key).and_then(|v| v.first().copied())
}

fn param3(m: &tobj::Material, key: &str) -> Option<Vec3> {
    match param(m, key)?.as_slice() {
        [r, g, b] => Some(Vec3::new(*r, *g, *b)),
        [x] => Some(Vec3::splat(*x)),
        _ => None,
    }
}

/// A colour for display: one number when grey.
fn fmt3(c: Vec3) -> String {
    if c.x == c.y && c.y == c.z {
        format!("{}", c.x)
    } else {
        format!("{} {} {}", c.x, c.y, c.z)
    }
}

/// Clamps a reflectance to [0, 1], noting it when that changes it.
fn unit_colour(c: Vec3, key: &str, notes: &mut Vec<String>) -> Vec3 {
    let k = c.clamp(Vec3::ZERO, Vec3::ONE);
    if k != c {
        notes.push(format!("{key} {} clamped to [0, 1]", fmt3(c)));
    }
    k
}

/// Maps one MTL material onto snell's model.
///
/// - Blender's PBR extension (`Pr` or `Pm` present) decides when present: `Pm` ≥ 0.5 →
///   Mirror(Kd); else a non-zero `Tf` → Dielectric(Ni) tinted by Kd (Blender's base colour,
///   which also tints Cycles' transmission); else Diffuse(Kd).
/// - Classic MTL: `illum` 3 or 5 → Mirror(Ks); 4, 6 or 7 → Dielectric(Ni) tinted by `Tf`
///   (white without); anything else → Diffuse(Kd).
/// - Emission is `Ke`; without a non-zero `Ke`, an ambient `Ka` above 1 is read as emission
///   (some classic scenes mark lights that way), with a warning.
///
/// What the mapping loses goes into [`Material::notes`]; warnings go to `warnings` (a classic
/// material that looks like glass but has no transmission, a black mirror, Ka read as light).
fn map_material(m: &tobj::Material, warnings: &mut Vec<String>) -> Material {
    let name = m.name.clone();
    let mut notes = Vec::new();
    let pr = param1(m, "Pr");
    let pm = param1(m, "Pm");
    let pbr = pr.is_some() || pm.is_some();
    let tf = param3(m, "Tf");
    let ks_raw = m.specular.map(v3);
    let ks = ks_raw.unwrap_or(Vec3::ZERO);
    let kd = match m.diffuse.map(v3) {
        Some(c) => unit_colour(c, "Kd", &mut notes),
        // Blender writes map_Kd without Kd when a texture alone gives the colour.
        None if m.diffuse_texture.is_some() => Vec3::ONE,
        None => {
            notes.push("no Kd: albedo 0.8".into());
            Vec3::splat(0.8)
        }
    };
    let dissolve = m
        .dissolve
        .or_else(|| param1(m, "Tr").map(|tr| 1.0 - tr))
        .unwrap_or(1.0);
    let ior = |notes: &mut Vec<String>, warnings: &mut Vec<String>| match m.optical_density {
        Some(n) if n > 0.0 => n,
        Some(n) => {
            warnings.push(format!(
                "material '{name}': Ni {n} is not a positive index of refraction: 1.5 used"
            ));
            1.5
        }
        None => {
            notes.push("no Ni: ior 1.5".into());
            1.5
        }
    };

    let mut coat = 0.0;
    let bsdf = if pbr {
        let pm = pm.unwrap_or(0.0);
        let pr = pr.unwrap_or(0.0);
        let transmits = tf.is_some_and(|t| t.max_element() > 0.0);
        let smooth_note = |notes: &mut Vec<String>| {
            if pr > 0.0 {
                notes.push(format!("Pr {pr} rendered smooth"));
            }
        };
        if pm >= 0.5 {
            if pm < 1.0 {
                notes.push(format!("Pm {pm} rendered as a full metal"));
            }
            smooth_note(&mut notes);
            Bsdf::Mirror { color: kd }
        } else if transmits {
            let t = tf.unwrap_or(Vec3::ONE);
            if t.min_element() < 1.0 {
                notes.push(format!(
                    "Tf {}: partial transmission rendered as full glass",
                    fmt3(t)
                ));
            }
            if pm > 0.0 {
                notes.push(format!("Pm {pm} ignored: glass"));
            }
            smooth_note(&mut notes);
            Bsdf::Dielectric {
                ior: ior(&mut notes, warnings),
                tint: kd,
            }
        } else {
            if pm > 0.0 {
                notes.push(format!("Pm {pm} below 0.5 rendered as non-metal"));
            }
            // Blender writes Principled's Specular IOR Level as Ks (0.5: F0 from Ni unchanged,
            // 0: none); its dielectric layer is folded into the albedo as for glTF.
            let level = ks.max_element().clamp(0.0, 1.0);
            if level > 0.0 {
                let n = m.optical_density.filter(|n| *n > 0.0).unwrap_or(1.5);
                let f0 = (((n - 1.0) / (n + 1.0)).powi(2) * 2.0 * level).clamp(0.0, 1.0);
                let e = super::coat_albedo(f0, pr);
                notes.push(format!(
                    "specular layer (Ks {}, Pr {pr}) folded into the albedo as its mean \
                     reflectance {e:.3}: albedo E + (1 − E)·Kd",
                    fmt3(ks)
                ));
                // With map_Kd the layer's reflectance is added after the texture multiplies.
                let albedo = if m.diffuse_texture.is_some() {
                    coat = e;
                    (1.0 - e) * kd
                } else {
                    Vec3::splat(e) + (1.0 - e) * kd
                };
                Bsdf::Diffuse { albedo }
            } else {
                Bsdf::Diffuse { albedo: kd }
            }
        }
    } else {
        let illum = m.illumination_model.unwrap_or(2);
        match illum {
            3 | 5 => {
                if ks_raw.is_none() || ks.max_element() <= 0.0 {
                    warnings.push(format!(
                        "material '{name}': illum {illum} (mirror) with a black Ks reflects nothing"
                    ));
                }
                if kd.max_element() > 0.0 {
                    notes.push(format!("Kd {} dropped: mirror (illum {illum})", fmt3(kd)));
                }
                if illum == 5 {
                    notes.push("illum 5 Fresnel reflection rendered as constant Ks".into());
                }
                Bsdf::Mirror {
                    color: unit_colour(ks, "Ks", &mut notes),
                }
            }
            4 | 6 | 7 => {
                if kd.max_element() > 0.0 || ks.max_element() > 0.0 {
                    notes.push(format!(
                        "Kd {} / Ks {} ignored: smooth glass, reflection by Fresnel (illum {illum})",
                        fmt3(kd),
                        fmt3(ks)
                    ));
                }
                Bsdf::Dielectric {
                    ior: ior(&mut notes, warnings),
                    tint: unit_colour(tf.unwrap_or(Vec3::ONE), "Tf", &mut notes),
                }
            }
            _ => {
                if illum == 2 && ks.max_element() > 0.0 {
                    let ns = m.shininess.map(|n| format!(" Ns {n}")).unwrap_or_default();
                    notes.push(format!(
                        "Ks {}{ns} glossy highlight not modelled: diffuse",
                        fmt3(ks)
                    ));
                }
                if illum > 2 {
                    notes.push(format!("illum {illum} not modelled: diffuse"));
                }
                Bsdf::Diffuse { albedo: kd }
            }
        }
    };

    let is_glass = matches!(bsdf, Bsdf::Dielectric { .. });
    if dissolve < 1.0 && !is_glass {
        notes.push(format!(
            "d {dissolve} (partial opacity) not modelled: opaque"
        ));
    }
    if !pbr && !is_glass {
        let named = name.to_ascii_lowercase().contains("glass");
        if named || dissolve < 1.0 {
            let why = if named {
                "its name".to_string()
            } else {
                format!("d {dissolve}")
            };
            warnings.push(format!(
                "material '{name}' looks like glass ({why}) but has no transmission \
                 (illum 4, 6 or 7): rendered opaque. Blender's classic MTL export drops \
                 transmission; export with PBR extensions to keep it"
            ));
        }
    }

    let emission = match m.emissive.map(v3) {
        Some(e) if e.max_element() > 0.0 => e.max(Vec3::ZERO),
        _ => match m.ambient.map(v3) {
            Some(a) if a.max_element() > 1.0 => {
                warnings.push(format!(
                    "material '{name}': Ka {} above 1 with no Ke: interpreted as emission",
                    fmt3(a)
                ));
                a.max(Vec3::ZERO)
            }
            _ => Vec3::ZERO,
        },
    };

    let mut textures: Vec<String> = [
        ("map_Ka", &m.ambient_texture),
        ("map_Ks", &m.specular_texture),
        ("bump", &m.normal_texture),
        ("map_Ns", &m.shininess_texture),
        ("map_d", &m.dissolve_texture),
    ]
    .iter()
    .filter_map(|(k, t)| t.as_ref().map(|t| format!("{k} '{t}'")))
    .collect();
    let mut extra: Vec<_> = m
        .unknown_param
        .iter()
        .filter(|(k, _)| k.starts_with("map_") || matches!(k.as_str(), "disp" | "decal" | "refl"))
        .map(|(k, v)| format!("{k} '{v}'"))
        .collect();
    extra.sort();
    textures.extend(extra);
    if !textures.is_empty() {
        let list = textures.join(", ");
        notes.push(format!("only map_Kd is rendered; ignored: {list}"));
        warnings.push(format!(
            "material '{name}': only map_Kd is rendered; ignored: {list}"
        ));
    }
    for (key, what) in [
        ("Ps", "sheen"),
        ("Pc", "clearcoat"),
        ("aniso", "anisotropy"),
    ] {
        if let Some(v) = param1(m, key).filter(|v| *v > 0.0) {
            notes.push(format!("{key} {v} ({what}) not modelled"));
        }
    }

    Material {
        name,
        bsdf,
        emission,
        double_sided: true,
        notes,
        textures: MaterialTextures {
            coat,
            ..Default::default()
        },
    }
}

// ---------------------------------------------------------------------------------------------
// Geometry
// ---------------------------------------------------------------------------------------------

/// Turns one tobj model into a local mesh centred on its bounds, and the centre (world space).
/// `None` for a model without triangles.
fn convert_mesh(
    mesh: &tobj::Mesh,
    name: &str,
    material: u32,
    warnings: &mut Vec<String>,
) -> Option<(LocalMesh, DVec3)> {
    if mesh.indices.len() < 3 {
        return None;
    }
    let world: Vec<DVec3> = mesh
        .positions
        .chunks_exact(3)
        .map(|p| DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])))
        .collect();
    let (lo, hi) = world.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let centre = (lo + hi) * 0.5;
    let positions: Vec<Vec3> = world.iter().map(|p| (*p - centre).as_vec3()).collect();
    let nverts = positions.len();

    let mut normals = Vec::new();
    if mesh.normals.len() == nverts * 3 {
        normals = mesh
            .normals
            .chunks_exact(3)
            .map(|n| Vec3::new(n[0], n[1], n[2]).normalize_or_zero())
            .collect();
        let zero = normals.iter().filter(|n| **n == Vec3::ZERO).count();
        if zero > 0 {
            warnings.push(format!(
                "mesh '{name}': {zero} zero-length vn normals: its normals are ignored (flat shading)"
            ));
            normals.clear();
        }
    } else if !mesh.normals.is_empty() {
        // tobj gives no normal to corners without `vn`, so the list no longer lines up.
        warnings.push(format!(
            "mesh '{name}': some faces have vn normals and others do not: its normals are \
             ignored (flat shading)"
        ));
    }

    let mut uvs = Vec::new();
    if mesh.texcoords.len() == nverts * 2 {
        // The scene follows glTF: v runs down the image; OBJ's runs up.
        uvs = mesh
            .texcoords
            .chunks_exact(2)
            .map(|t| Vec2::new(t[0], 1.0 - t[1]))
            .collect();
    } else if !mesh.texcoords.is_empty() {
        warnings.push(format!(
            "mesh '{name}': some faces have texture coordinates and others do not: they are dropped"
        ));
    }

    let indices = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    Some((
        LocalMesh {
            name: name.to_owned(),
            positions,
            normals,
            uvs,
            indices,
            material,
        },
        centre,
    ))
}

// ---------------------------------------------------------------------------------------------
// Textures
// ---------------------------------------------------------------------------------------------

/// Binds a `map_Kd` statement: options `-o` (offset) and `-s` (scale) become the texture
/// transform, `-clamp on` clamps; other options are skipped with a warning. The file is found
/// relative to the OBJ's folder (where Blender writes it); its texture is the one decoded when
/// the library was checked (`decoded`, by path), and is added to the builder once per path.
fn diffuse_texture(
    obj: &Path,
    dir: &Path,
    material: &str,
    spec: &str,
    images: &mut HashMap<PathBuf, u32>,
    decoded: &mut HashMap<PathBuf, Option<Texture>>,
    builder: &mut SceneBuilder,
) -> Result<Option<TextureRef>> {
    let element = format!("material '{material}' map_Kd");
    let bad = |msg: String| Error::bad(obj, &element, msg);
    let words: Vec<&str> = spec.split_whitespace().collect();
    let (mut offset, mut scale, mut clamp) = (Vec2::ZERO, Vec2::ONE, false);
    let mut i = 0;
    let number = |w: Option<&&str>, opt: &str| -> Result<f32> {
        w.and_then(|w| w.parse::<f32>().ok())
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("option {opt} needs finite numbers")))
    };
    while i < words.len() && words[i].starts_with('-') && words.len() - i > 1 {
        let opt = words[i];
        // How many numbers follow each option (at most; -o/-s take 1 to 3).
        let takes = |k: usize| -> usize {
            words[i + 1..]
                .iter()
                .take(k)
                .take_while(|w| w.parse::<f32>().is_ok())
                .count()
        };
        match opt {
            "-o" | "-s" => {
                let n = takes(3).max(1);
                let u = number(words.get(i + 1), opt)?;
                let v = if n >= 2 {
                    number(words.get(i + 2), opt)?
                } else {
                    u
                };
                if opt == "-o" {
                    offset = Vec2::new(u, v);
                } else {
                    scale = Vec2::new(u, v);
                }
                i += 1 + n;
            }
            "-clamp" => {
                clamp = words
                    .get(i + 1)
                    .is_some_and(|w| w.eq_ignore_ascii_case("on"));
                i += 2;
            }
            "-blendu" | "-blendv" | "-cc" | "-imfchan" | "-type" | "-texres" => {
                builder.warn(format!(
                    "{}: {element}: option {opt} ignored",
                    obj.display()
                ));
                i += 2;
            }
            "-mm" => {
                builder.warn(format!("{}: {element}: option -mm ignored", obj.display()));
                i += 3;
            }
            "-bm" | "-t" => {
                builder.warn(format!(
                    "{}: {element}: option {opt} ignored",
                    obj.display()
                ));
                i += 1 + takes(3).max(1);
            }
            _ => break,
        }
    }
    let file = words.get(i..).map(|w| w.join(" ")).unwrap_or_default();
    if file.is_empty() {
        return Err(bad(format!("'{spec}' names no image file")));
    }
    let full = dir.join(file.replace('\\', "/"));
    let texture = match images.get(&full) {
        Some(&k) => k,
        None => {
            let t = match decoded.remove(&full) {
                Some(Some(t)) => t,
                // A format snell does not decode was reported when the library was read.
                Some(None) => return Ok(None),
                // The check resolved the name differently: relative to a library in another
                // folder, or (a name with spaces) its last word only. Read this path now.
                None => {
                    let bytes = std::fs::read(&full)
                        .map_err(|e| bad(format!("cannot read '{}': {e}", full.display())))?;
                    match load_texture(&file, &file, None, &bytes) {
                        Ok(ImageCheck::Readable(t)) => t,
                        Ok(ImageCheck::Unsupported(f)) => {
                            builder.warn(format!(
                                "{}: {element}: {f} images are not supported: ignored",
                                obj.display()
                            ));
                            return Ok(None);
                        }
                        Err(e) => return Err(bad(format!("'{}': {e}", full.display()))),
                    }
                }
            };
            let k = builder.add_texture(t);
            images.insert(full, k);
            k
        }
    };
    // -o and -s act on OBJ's coordinates, whose v runs up; the scene's runs down (v ↦ 1 − v).
    let offset = Vec2::new(offset.x, 1.0 - scale.y - offset.y);
    let mut r = TextureRef::new(texture).with_transform(offset, 0.0, scale);
    if clamp {
        r.wrap = [Wrap::ClampToEdge; 2];
    }
    Ok(Some(r))
}
