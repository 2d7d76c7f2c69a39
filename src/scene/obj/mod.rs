//! The OBJ + MTL loader: Wavefront geometry and materials, read through `tobj`, fed to a
//! [`SceneBuilder`].
//!
//! `tobj` only ever sees text the checking pass (`parse`) has validated and rewritten, so that
//! errors name their line. The material libraries are read by `libraries`, mapped onto
//! [`Material`]s by `materials` (see `map_material`) with their maps (`map_Kd`, `map_Pr`,
//! `map_Pm`, `map_d`, normal maps) bound by `textures`; `geometry` turns tobj's models into
//! meshes, with MikkTSpace tangents under a normal map. OBJ has no cameras or lights.

mod geometry;
mod libraries;
mod materials;
mod parse;
mod textures;

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

use glam::DMat4;

use geometry::{convert_mesh, has_vn};
use libraries::MtlLibs;
use materials::map_material;
use parse::scan_obj;
use textures::{parse_map, set_slot, Images, Map, Slot, Statements};

use super::builder::{SceneBuilder, SphereHint};
use super::tangents::{self, TangentError};
use super::{Alpha, LoadOptions, Material, Scene};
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
        statements: Vec::new(),
    });
    let mut reader = scan.text.as_bytes();
    let loaded = tobj::load_obj_buf(&mut reader, &tobj::GPU_LOAD_OPTIONS, |name| {
        libs.borrow_mut().load(dir, name, &scan.mtllibs)
    });
    let MtlLibs {
        warnings: lib_warnings,
        error,
        textures: decoded,
        statements,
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

    // Materials first (their maps parsed, their images resolved), then the meshes, which get
    // tangents where their material has a normal map; only then are the maps bound, so that an
    // image no mesh can use is not kept.
    let statements = Statements::new(statements);
    let mut images = Images::new(decoded, read);
    let mut warnings = Vec::new();
    let mut mapped: Vec<(Material, Vec<Map>)> = Vec::new();
    for m in &materials {
        let (mut mat, requests) = map_material(m, &mut warnings);
        mat.two_sided_emission = builder.options().two_sided_emitters;
        let mut maps = Vec::new();
        for req in &requests {
            let mut map = parse_map(path, dir, &m.name, req, &statements, &mut builder)?;
            if !images.resolve(&mut map, &mut builder)? {
                continue;
            }
            // A normal map is never grey (a flat normal is (0.5, 0.5, 1)): a grey `bump` is the
            // classic height map, which snell does not render.
            if map.slot == Slot::Normal && map.grey {
                let t = format!(
                    "{} is a grey image, a height map: bump mapping is not rendered",
                    map.what
                );
                warnings.push(format!("material '{}': {t}", m.name));
                mat.notes.push(t);
                continue;
            }
            maps.push(map);
        }
        mapped.push((mat, maps));
    }
    for w in warnings.drain(..) {
        builder.warn(w);
    }

    let mut name_count: HashMap<&str, usize> = HashMap::new();
    for m in &models {
        *name_count.entry(m.name.as_str()).or_insert(0) += 1;
    }
    let default_material = mapped.len() as u32;
    let mut needs_default = false;
    let mut name_seen: HashMap<&str, usize> = HashMap::new();
    let mut no_normals = 0usize;
    let mut meshes = Vec::new();
    // Per material: meshes that got tangents for its normal map, and those that could not.
    let mut tangent_meshes = vec![0usize; mapped.len()];
    let mut untangented: Vec<Vec<String>> = vec![Vec::new(); mapped.len()];
    for model in &models {
        let k = name_seen.entry(model.name.as_str()).or_insert(0);
        *k += 1;
        let name = if name_count[model.name.as_str()] > 1 {
            format!("{}#{}", model.name, k)
        } else {
            model.name.clone()
        };
        let index = model.mesh.material_id.filter(|&i| i < mapped.len());
        let material = match index {
            Some(i) => i as u32,
            None => {
                needs_default = true;
                default_material
            }
        };
        if let Some((mut mesh, centre)) = convert_mesh(&model.mesh, &name, material, &mut warnings)
        {
            if !has_vn(&model.mesh) {
                no_normals += 1;
            }
            let normal_mapped =
                index.is_some_and(|i| mapped[i].1.iter().any(|m| m.slot == Slot::Normal));
            if let (Some(i), true) = (index, normal_mapped) {
                // Blender bakes and reads normal maps in MikkTSpace; OBJ carries no tangents.
                match tangents::generate(&mut mesh) {
                    Ok(()) => tangent_meshes[i] += 1,
                    Err(why) => {
                        let why = match why {
                            TangentError::NoUvs => "no texture coordinates",
                            TangentError::NoNormals => "no vn normals",
                            TangentError::Failed => "no tangent frame (MikkTSpace)",
                        };
                        untangented[i].push(format!("'{name}' ({why})"));
                    }
                }
            }
            meshes.push((mesh, centre, name));
        }
    }

    for (i, (mat, maps)) in mapped.iter_mut().enumerate() {
        if let Some(k) = maps.iter().position(|m| m.slot == Slot::Normal) {
            let missed = &untangented[i];
            if !missed.is_empty() {
                let what = &maps[k].what;
                let t = if tangent_meshes[i] == 0 {
                    format!(
                        "{what} not applied: no mesh using it has texture coordinates and vn \
                         normals"
                    )
                } else {
                    format!(
                        "{what} not applied on {} of {} meshes",
                        missed.len(),
                        missed.len() + tangent_meshes[i]
                    )
                };
                mat.notes.push(t);
                warnings.push(format!(
                    "material '{}': {what} not applied on mesh(es) {}",
                    mat.name,
                    list_some(missed)
                ));
            }
            if tangent_meshes[i] == 0 {
                maps.remove(k);
            }
        }
        // Every use of every image is counted before any is bound (`Images::bind`).
        for map in maps.iter() {
            images.plan(map);
        }
    }
    for (mut mat, maps) in mapped {
        for map in &maps {
            if let Some(r) = images.bind(map, &mut builder) {
                set_slot(&mut mat.textures, map, r);
                if let Some(note) = describe(map, &mat) {
                    mat.notes.push(note);
                }
            }
        }
        // The factors suffice unless a data map makes the model vary.
        if mat.textures.roughness.is_none() && mat.textures.metallic.is_none() {
            mat.pbr = None;
        }
        builder.add_material(mat);
    }
    if needs_default {
        builder.add_material(Material::default_grey());
    }
    for (mesh, centre, name) in meshes {
        // Positions are stored relative to the mesh centre and placed by a translation, so
        // coordinates far from the origin keep what precision the parser gave them.
        builder.add_mesh(
            Arc::new(mesh),
            DMat4::from_translation(centre),
            name,
            SphereHint::Detect,
        );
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

/// What a bound map does, for `snell info` (the slot line names the image and channel).
fn describe(map: &Map, m: &Material) -> Option<String> {
    let what = &map.what;
    let factor = |f: Option<f32>| f.map_or(String::new(), |f| format!("{f} × "));
    Some(match map.slot {
        Slot::BaseColor => return None,
        Slot::Roughness => format!(
            "roughness {}{what} (data), the model chosen per hit",
            factor(m.pbr.map(|p| p.roughness))
        ),
        Slot::Metallic => format!(
            "metalness {}{what} (data), per hit: a metal from 0.5 on, else a non-metal",
            factor(m.pbr.map(|p| p.metallic))
        ),
        Slot::Alpha => {
            let d = match m.alpha {
                Alpha::Blend { factor } | Alpha::Mask { factor, .. } => Some(factor),
                Alpha::Opaque | Alpha::Light => None,
            };
            format!(
                "coverage {}{what} channel {:?} (data)",
                factor(d),
                map.channel
            )
        }
        Slot::Normal => format!(
            "{what}: tangent-space normal map (data, MikkTSpace tangents) of strength {}",
            map.strength
        ),
    })
}
