//! The OBJ + MTL loader: Wavefront geometry and materials, read through `tobj`, fed to a
//! [`SceneBuilder`].
//!
//! `tobj` only ever sees text the checking pass (`parse`) has validated and rewritten, so that
//! errors name their line. The material libraries are read by `libraries`, mapped onto
//! [`Material`]s by `materials` (see `map_material`) with their `map_Kd` bound by `textures`;
//! `geometry` turns tobj's models into meshes. OBJ has no cameras or lights.

mod geometry;
mod libraries;
mod materials;
mod parse;
mod textures;

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DMat4;

use geometry::{convert_mesh, has_vn};
use libraries::MtlLibs;
use materials::map_material;
use parse::scan_obj;
use textures::diffuse_texture;

use super::builder::{SceneBuilder, SphereHint};
use super::{LoadOptions, Material, Scene};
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
        mapped.two_sided_emission = builder.options().two_sided_emitters;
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
            if !has_vn(&model.mesh) {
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
