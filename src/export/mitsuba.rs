//! `snell export-mitsuba`: a [`Setup`] as a Mitsuba 3 scene (`scene.xml` + binary PLY meshes +
//! the images textured materials read).
//!
//! The export describes exactly what snell renders, so that Mitsuba's image is a reference
//! for snell's: the same camera, film (box filter, float32), materials, lights and integrator.
//! Coordinates are written as they are in the [`crate::scene::Scene`], i.e. relative to its
//! `world_offset`: both renderers then work with the same (re-centred) numbers.
//!
//! Mapping of snell's model onto Mitsuba plugins:
//! - Diffuse → `diffuse`; Mirror → `conductor` with `material="none"`; both wrapped in
//!   `twosided` when the material is double-sided (Mitsuba's BSDFs are black from the back,
//!   as snell's one-sided materials are). Dielectric → `dielectric` (two-sided by nature).
//! - Textures → `bitmap` textures of images written under `textures/` (`images.rs`):
//!   base colour, emission, roughness, clear coat and its roughness; a glTF material whose
//!   metalness or transmission texture crosses snell's switch at 0.5 → `blendbsdf` of the two
//!   models, weighted by a 0/1 image of the switch. Normal map → `normalmap`; alpha MASK and
//!   BLEND → `mask` (with `volpath`, whose shadow rays pass it as snell's do). Texture
//!   coordinates are written as snell keeps them (v down the image), which is also how
//!   Mitsuba's `bitmap` reads them (its `ply` does not flip v); a texture transform → `to_uv`.
//! - Emission → an `area` emitter on the shape, which emits from its front side only. A
//!   double-sided emitting mesh (snell emits from both sides) gets a reversed copy just behind
//!   it with its own emitter.
//! - Point / spot / directional lights → `point` / `spot` / `directional` in W/sr and W/m².
//!   Mitsuba's spot falls off linearly in angle between `beam_width` and `cutoff_angle`, snell's
//!   (Cycles') as a smoothstep in the cosine ([`crate::light::spot_falloff`]): a soft spot is
//!   written with `beam_width` = `cutoff_angle` = its outer cone (a hard edge) and a `texture`,
//!   a float image of snell's profile over the spot's image plane (`textures/N_spot.exr`,
//!   [`images::spot_profile`]), which Mitsuba multiplies in; a hard-edged spot has no texture.
//!   A non-black background → `constant` emitter.
//! - `path` → Mitsuba's `path` with the same `max_depth` (path segments from the camera:
//!   1 = emitters seen directly, 2 = direct light) and `rr_depth` 5 (`volpath` with the same
//!   rule when a material is partly covered). Whitted → the `snell_whitted` integrator that
//!   `scripts/mitsuba_render.py` registers.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::Path;

use glam::{Vec2, Vec3};

use super::images::{self, DataMap, Images};
use crate::output::atomic_write;
use crate::render::{IntegratorKind, Setup};
use crate::scene::texture::{Channel, Filter, Wrap};
use crate::scene::{
    Alpha, Bsdf, ChannelRef, Coat, Environment, GgxMode, Light, Material, Mesh, Metal, NonMetal,
    Pbr, RoughGlass, Scene, TextureRef, SMOOTH_ROUGHNESS,
};
use crate::{Error, Result};

/// Russian roulette start depth written for `path`, equal to snell's (Mitsuba's default).
pub const RR_DEPTH: u32 = 5;

/// What the export cannot carry over exactly, one line each (the CLI prints them).
pub fn export_limits(setup: &Setup) -> Vec<String> {
    let mut out = Vec::new();
    let scene = &setup.scene;
    // Materials with 8-bit colour textures: one line for all.
    let mut encoded = Vec::new();
    for (i, m) in scene.materials.iter().enumerate() {
        if m.absorption != Vec3::ZERO {
            out.push(format!(
                "material '{}' absorbs inside (KHR_materials_volume): not exported, Mitsuba \
                 renders clear glass",
                m.name
            ));
        }
        out.extend(texture_limits(setup, i, m));
        if filters_encoded(scene, m) {
            encoded.push(format!("'{}'", m.name));
        }
        let models = models(scene, m).unwrap_or_else(|_| vec![m.bsdf]);
        let rough = models.iter().any(|b| {
            matches!(
                b,
                Bsdf::Conductor(..) | Bsdf::RoughDielectric(..) | Bsdf::Layered(..)
            )
        });
        if rough {
            let ms = models.iter().any(|b| {
                matches!(
                    b,
                    Bsdf::Conductor(Metal {
                        ggx: GgxMode::Multiscatter,
                        ..
                    }) | Bsdf::RoughDielectric(RoughGlass {
                        ggx: GgxMode::Multiscatter,
                        ..
                    }) | Bsdf::Layered(NonMetal {
                        ggx: GgxMode::Multiscatter,
                        ..
                    })
                )
            });
            out.push(format!(
                "material '{}' is rough GGX: Mitsuba's masking is separable where snell's is \
                 height-correlated{}",
                m.name,
                if ms {
                    ", and Mitsuba has no multiscatter energy compensation (render snell with \
                     --ggx single to compare)"
                } else {
                    ""
                }
            ));
        }
    }
    if !encoded.is_empty() {
        let n = encoded.len();
        let mut names = encoded[..n.min(4)].join(", ");
        if n > 4 {
            let _ = write!(names, " and {} more", n - 4);
        }
        out.push(format!(
            "8-bit colour textures (material{} {names}) are filtered before sRGB decoding in \
             snell, as in Cycles, and after it in Mitsuba: where a texture is magnified, texels \
             of different colours blend differently",
            if n > 1 { "s" } else { "" }
        ));
    }
    out.extend(spot_limits(scene));
    out.extend(open_glass_limits(scene));
    out
}

/// Glass objects that do not enclose a volume (a one-sheet pane): Mitsuba scales radiance by
/// 1/η² inside glass and snell, as Cycles, does not (`docs/design/thin-glass.md`), so what is
/// seen through them renders 1/η² as bright in Mitsuba. The meshes of one object (one glTF
/// node: its primitives, one per material) are checked together, and so is a shared mesh
/// (in its object space: whether it closes up does not depend on where it is placed).
fn open_glass_limits(scene: &Scene) -> Vec<String> {
    let transmits = |m: &Material| {
        models(scene, m)
            .unwrap_or_else(|_| vec![m.bsdf])
            .iter()
            .any(|b| b.transmits())
    };
    let mut objects: BTreeMap<&str, Vec<&Mesh>> = BTreeMap::new();
    for mesh in scene
        .meshes
        .iter()
        .chain(placed_prototypes(scene).map(|(_, p)| p))
    {
        if scene
            .materials
            .get(mesh.material as usize)
            .is_some_and(transmits)
        {
            objects.entry(mesh.name.as_str()).or_default().push(mesh);
        }
    }
    objects
        .into_iter()
        .filter(|(_, meshes)| !encloses_volume(meshes))
        .map(|(name, _)| {
            format!(
                "'{name}' is glass that does not enclose a volume (a one-sheet pane): Mitsuba \
                 scales radiance by 1/η² inside glass and snell, as Cycles, does not, so what \
                 is seen through it is 1/η² as bright in Mitsuba (model it as a closed slab \
                 to compare)"
            )
        })
        .collect()
}

/// Whether the triangles of `meshes` close up: every edge, between vertices welded by
/// position (UV and normal seams split vertices that are one point), is shared by exactly two
/// triangles.
fn encloses_volume(meshes: &[&Mesh]) -> bool {
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for p in meshes.iter().flat_map(|m| &m.positions) {
        (lo, hi) = (lo.min(*p), hi.max(*p));
    }
    // Positions closer than a millionth of the object's size are one point.
    let cell = ((hi - lo).max_element() * 1e-6).max(f32::MIN_POSITIVE);
    let mut ids: HashMap<[i64; 3], u32> = HashMap::new();
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for m in meshes {
        let weld: Vec<u32> = m
            .positions
            .iter()
            .map(|p| {
                let k = ((*p - lo) / cell).round().to_array().map(|v| v as i64);
                let n = ids.len() as u32;
                *ids.entry(k).or_insert(n)
            })
            .collect();
        for t in &m.indices {
            let v = t.map(|i| weld[i as usize]);
            for (a, b) in [(v[0], v[1]), (v[1], v[2]), (v[2], v[0])] {
                if a != b {
                    *edges.entry((a.min(b), a.max(b))).or_default() += 1;
                }
            }
        }
    }
    !edges.is_empty() && edges.values().all(|&n| n == 2)
}

/// Soft spots whose profile image Mitsuba reads more than 0.5 % off in power: cones so
/// wide (towards 90°) that the image plane crowds the profile into a few central texels.
fn spot_limits(scene: &Scene) -> Vec<String> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    for light in &scene.lights {
        let Light::Spot(s) = light else { continue };
        if !soft_spot(s) || !seen.insert((s.inner.to_bits(), s.outer.to_bits())) {
            continue;
        }
        let (power, _) = images::spot_error(s.inner, s.outer, images::SPOT_SIDE);
        if !(power < 0.005) {
            out.push(format!(
                "spot light with cones {:.2}° / {:.2}°: Mitsuba reads its profile from a {}² \
                 image, {:.1} % off in power for a cone this wide",
                s.inner.to_degrees(),
                s.outer.to_degrees(),
                images::SPOT_SIDE,
                100.0 * power
            ));
        }
    }
    out
}

/// Whether `m` has a bilinearly filtered 8-bit (sRGB-encoded) colour texture.
fn filters_encoded(scene: &Scene, m: &Material) -> bool {
    [m.textures.base_color, m.textures.emission]
        .iter()
        .flatten()
        .any(|r| {
            r.filter == Filter::Bilinear
                && scene
                    .textures
                    .get(r.texture as usize)
                    .is_some_and(|t| t.encoding == crate::scene::texture::Encoding::Srgb)
        })
}

/// What of material `i`'s textures and coverage Mitsuba renders differently, one line each.
fn texture_limits(setup: &Setup, i: usize, m: &Material) -> Vec<String> {
    let scene = &setup.scene;
    let t = &m.textures;
    let name = &m.name;
    let mut out = Vec::new();
    if m.pbr.is_some() {
        if t.specular.is_some() {
            out.push(format!(
                "material '{name}': its specular texture is not exported (Mitsuba's principled \
                 takes one specular level): Mitsuba renders the factor"
            ));
        }
        if t.specular_color.is_some() {
            out.push(format!(
                "material '{name}': its specular colour texture is not exported (Mitsuba's \
                 principled has none)"
            ));
        }
    }
    if t.coat_normal.is_some() {
        out.push(format!(
            "material '{name}': its clear-coat normal texture is not exported (Mitsuba's \
             principled coat follows the base's normal)"
        ));
    }
    for (slot, r, _) in t.slots() {
        if r.wrap[0] != r.wrap[1] {
            out.push(format!(
                "material '{name}': the {slot} texture wraps u and v differently; Mitsuba's \
                 bitmap has one wrap mode: u's ({:?}) is used",
                r.wrap[0]
            ));
        }
    }
    if t.normal.is_some() {
        // As placed: a mirroring instance flips its prototype's bitangent signs.
        let mirrored_in = |mesh: &Mesh, flip: bool| -> usize {
            if mesh.material as usize != i {
                return 0;
            }
            mesh.tangents.iter().filter(|t| (t.w < 0.0) != flip).count()
        };
        let mirrored: usize = scene
            .meshes
            .iter()
            .map(|mesh| mirrored_in(mesh, false))
            .chain(scene.instances.iter().map(|inst| {
                let flip = inst.to_world.matrix3.determinant() < 0.0;
                scene
                    .prototypes
                    .get(inst.mesh as usize)
                    .map_or(0, |p| mirrored_in(p, flip))
            }))
            .sum();
        if mirrored > 0 {
            out.push(format!(
                "material '{name}': {mirrored} vertices have mirrored texture coordinates \
                 (tangent w = -1); Mitsuba's normalmap takes the bitangent as n × dp/du, so there \
                 the map's y (green) bends the other way"
            ));
        }
    }
    if m.alpha != Alpha::Opaque {
        if m.is_emissive() && m.alpha != Alpha::Light {
            out.push(format!(
                "material '{name}' emits and is partly covered: Mitsuba's area emitter also \
                 emits where the mask lets light through"
            ));
        }
        if setup.integrator == IntegratorKind::Whitted {
            out.push(format!(
                "material '{name}' is partly covered: the Whitted integrator for Mitsuba \
                 (scripts/snell_whitted.py) stops shadow rays at it"
            ));
        }
    }
    if scene.film_transparent && !transparent_film(setup) {
        out.push(
            "--film-transparent: Mitsuba's only way to leave the background out of camera \
             rays, hide_emitters, would also hide the emitting surfaces (and snell_whitted has \
             none), so the export shows the environment"
                .into(),
        );
    }
    out
}

/// Whether the export renders snell's `--film-transparent`: as the path tracer's
/// `hide_emitters`, which hides every emitter camera rays see, so only when the environment
/// is the only one.
fn transparent_film(setup: &Setup) -> bool {
    setup.scene.film_transparent
        && setup.integrator == IntegratorKind::Path
        && !setup.scene.materials.iter().any(|m| m.is_emissive())
}

/// Writes `dir/scene.xml`, `dir/meshes/mesh_N.ply` (N = index into `setup.scene.meshes`),
/// `dir/meshes/shared_N.ply` (N = index into `setup.scene.prototypes`, in object space, for
/// Mitsuba's `shapegroup` and `instance`) and the images textured materials read
/// (`dir/textures/`).
///
/// Every file is written atomically, `scene.xml` last; `dir`, `dir/meshes` and `dir/textures`
/// are created when missing.
pub fn export(setup: &Setup, dir: &Path) -> Result<()> {
    let setup = &*emitters_baked(setup);
    let (xml, images) = build(setup)?;
    let mesh_dir = dir.join("meshes");
    std::fs::create_dir_all(&mesh_dir).map_err(|e| Error::io(&mesh_dir, e))?;
    let mut files = Vec::new();
    for (i, mesh) in setup.scene.meshes.iter().enumerate() {
        files.push((format!("meshes/{}", mesh_file_name(i)), ply_bytes(mesh)?));
        if emits_both_sides(&setup.scene, mesh) {
            files.push((
                format!("meshes/{}", back_file_name(i)),
                ply_bytes(&back_copy(&setup.scene, mesh))?,
            ));
        }
    }
    for (i, mesh) in placed_prototypes(&setup.scene) {
        files.push((format!("meshes/{}", shared_file_name(i)), ply_bytes(mesh)?));
    }
    if !images.list.is_empty() {
        let tex_dir = dir.join(images::DIR);
        std::fs::create_dir_all(&tex_dir).map_err(|e| Error::io(&tex_dir, e))?;
    }
    for img in &images.list {
        files.push((img.file.clone(), img.encode()?));
    }
    if let Environment::Map(m) = &setup.scene.environment {
        // The file holds the map as read, the emitter's `scale` the strength (`env_scale`).
        let path = dir.join(ENV_FILE);
        let rows = mitsuba_env_rows(m);
        let unscale = 1.0 / env_scale(m);
        atomic_write(&path, |tmp| {
            exr::prelude::write_rgb_file(tmp, m.width as usize, rows.len(), |x, y| {
                let t = rows[y][x] * unscale;
                (t.x, t.y, t.z)
            })
            .map_err(|e| Error::io(&path, std::io::Error::other(e.to_string())))
        })?;
    }
    files.push(("scene.xml".into(), xml.into_bytes()));
    for (name, bytes) in files {
        let path = dir.join(name);
        atomic_write(&path, |tmp| {
            std::fs::write(tmp, &bytes).map_err(|e| Error::io(&path, e))
        })?;
    }
    Ok(())
}

/// The environment map's file next to `scene.xml`.
const ENV_FILE: &str = "envmap.exr";

/// The `envmap` emitter's `scale`: the strength, which snell's texels carry and the written
/// file does not (a strength of 0 leaves black texels at scale 1).
fn env_scale(m: &crate::scene::EnvMap) -> f32 {
    if m.strength > 0.0 {
        m.strength
    } else {
        1.0
    }
}

/// The rows of `envmap.exr`: snell's map resampled so that Mitsuba's lookup of it is snell's.
///
/// Both interpolate bilinearly and place column i at u = (i + ½)/w, but Mitsuba's `envmap`
/// places row r of an h-row image at v = r/(h − 1) (the first and last rows on the poles),
/// snell row j at (j + ½)/h. Written as is, a map would shift by up to half a texel towards
/// the poles (a sun at 35° elevation by a fifth of a texel). 2h + 1 rows at v = r/(2h) hold
/// snell's lookup exactly: the odd rows are its texels, the even rows the midpoints between
/// them (its lookup is linear there), the first and last copy the polar rows (its lookup is
/// constant between a pole and the first texel centre).
fn mitsuba_env_rows(m: &crate::scene::EnvMap) -> Vec<Vec<Vec3>> {
    let (w, h) = (m.width as usize, m.height as usize);
    let row = |j: usize| &m.texels[j * w..(j + 1) * w];
    (0..=2 * h)
        .map(|r| {
            if r % 2 == 1 {
                row(r / 2).to_vec()
            } else if r == 0 || r == 2 * h {
                row(r / 2 - usize::from(r == 2 * h)).to_vec()
            } else {
                let (a, b) = (row(r / 2 - 1), row(r / 2));
                a.iter().zip(b).map(|(a, b)| (*a + *b) * 0.5).collect()
            }
        })
        .collect()
}

fn mesh_file_name(i: usize) -> String {
    format!("mesh_{i}.ply")
}

fn shared_file_name(i: usize) -> String {
    format!("shared_{i}.ply")
}

/// The prototypes that at least one instance places, with their indices.
fn placed_prototypes(scene: &Scene) -> impl Iterator<Item = (usize, &Mesh)> {
    let mut placed = vec![false; scene.prototypes.len()];
    for inst in &scene.instances {
        if let Some(p) = placed.get_mut(inst.mesh as usize) {
            *p = true;
        }
    }
    (scene.prototypes.iter().enumerate()).filter(move |(i, _)| placed[*i])
}

fn back_file_name(i: usize) -> String {
    format!("mesh_{i}_back.ply")
}

/// Whether a mesh is a double-sided emitter, which Mitsuba's one-sided `area` emitter cannot
/// express on one shape.
fn emits_both_sides(scene: &Scene, mesh: &Mesh) -> bool {
    scene
        .materials
        .get(mesh.material as usize)
        .is_some_and(|m| m.is_emissive() && m.two_sided_emission)
}

/// The back side of a double-sided emitter as its own shape: the same triangles with the
/// winding (and normals) reversed, moved behind the surface by a distance far below any
/// feature of the scene (1e-6 of its size), so that rays from the front meet the original
/// first and rays from the back meet this copy first.
fn back_copy(scene: &Scene, mesh: &Mesh) -> Mesh {
    let size = scene.bounds().map_or(1.0, |(lo, hi)| {
        (hi - lo).max_element().max(f32::MIN_POSITIVE)
    });
    let eps = 1e-6 * size;
    let mut push = vec![Vec3::ZERO; mesh.positions.len()];
    for t in &mesh.indices {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        for &i in t {
            push[i as usize] += n;
        }
    }
    Mesh {
        name: format!("{} (back side)", mesh.name),
        positions: mesh
            .positions
            .iter()
            .zip(&push)
            .map(|(p, n)| *p - n.normalize_or_zero() * eps)
            .collect(),
        normals: mesh.normals.iter().map(|n| -*n).collect(),
        uvs: mesh.uvs.clone(),
        tangents: Vec::new(),
        indices: mesh.indices.iter().map(|t| [t[0], t[2], t[1]]).collect(),
        material: mesh.material,
    }
}

/// The `scene.xml` text of [`export`]; meshes are referenced as `meshes/mesh_N.ply`, images
/// as `textures/…` (not written by this function).
pub fn export_xml_string(setup: &Setup) -> Result<String> {
    build(&emitters_baked(setup)).map(|(xml, _)| xml)
}

/// `setup` with the instances of emitting prototypes copied into world space: Mitsuba's
/// `shapegroup` holds no emitters. snell's loaders never make such prototypes (every copy of
/// an emitting mesh is a light of its own, `docs/design/instancing.md`); a scene built
/// otherwise still exports.
fn emitters_baked(setup: &Setup) -> std::borrow::Cow<'_, Setup> {
    let emits = |mesh: &Mesh| {
        (setup.scene.materials.get(mesh.material as usize)).is_some_and(|m| m.is_emissive())
    };
    let placed_emitter = (setup.scene.instances.iter()).any(|i| {
        setup
            .scene
            .prototypes
            .get(i.mesh as usize)
            .is_some_and(emits)
    });
    if !placed_emitter {
        return std::borrow::Cow::Borrowed(setup);
    }
    std::borrow::Cow::Owned(Setup {
        scene: setup.scene.baked_where(emits),
        ..setup.clone()
    })
}

/// How a material appears on one shape. snell reads textures at a hit's texture coordinates,
/// which spheres and meshes without UVs do not have (they read every texture at (0, 0)), and
/// bends normals only where a mesh has tangents; Mitsuba's spheres have coordinates of their
/// own, so each case gets its own element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Form {
    /// Everything the material has.
    Full,
    /// Without its normal map (UVs but no tangents).
    Unbent,
    /// As at texture coordinates (0, 0): constants, no texture.
    AtOrigin,
}

const FORMS: [Form; 3] = [Form::Full, Form::Unbent, Form::AtOrigin];

/// The form `m` takes on a shape with (or without) texture coordinates and tangents: the
/// simplest element that renders as snell does there.
fn form_of(m: &Material, uvs: bool, tangents: bool) -> Form {
    if m.textures.is_empty() {
        Form::Full
    } else if !uvs {
        Form::AtOrigin
    } else if m.textures.normal.is_some() && !tangents {
        Form::Unbent
    } else {
        Form::Full
    }
}

fn material_id(i: u32, form: Form) -> String {
    match form {
        Form::Full => format!("mat_{i}"),
        Form::Unbent => format!("mat_{i}_unbent"),
        Form::AtOrigin => format!("mat_{i}_uv0"),
    }
}

/// What the XML writer carries along: the scene and the images its materials read.
struct Ctx<'a> {
    scene: &'a Scene,
    images: Images,
}

fn build(setup: &Setup) -> Result<(String, Images)> {
    let mut x = Xml::default();
    let scene = &setup.scene;
    check_finite(setup)?;
    let mut cx = Ctx {
        scene,
        images: Images::default(),
    };

    x.line("<?xml version=\"1.0\" encoding=\"utf-8\"?>");
    x.comment(&format!(
        "Written by snell export-mitsuba from {}. Coordinates are relative to the world offset \
         ({}, {}, {}), as in snell.",
        scene.source, scene.world_offset.x, scene.world_offset.y, scene.world_offset.z
    ));
    x.open("<scene version=\"3.0.0\">");

    integrator(&mut x, setup);
    sensor(&mut x, setup);

    // ---- which form of each material the shapes use ----
    // Untextured materials are all written (the file lists the scene's materials); a
    // textured one only in the forms shapes use, so that no image is written for nothing.
    let mut used: Vec<[bool; 3]> = scene
        .materials
        .iter()
        .map(|m| [m.textures.is_empty(), false, false])
        .collect();
    let mut uses = |index: u32, what: &str, uvs: bool, tangents: bool| -> Result<Form> {
        let m = material_of(scene, index, what)?;
        let form = form_of(m, uvs, tangents);
        used[index as usize][form as usize] = true;
        Ok(form)
    };
    let mut mesh_forms = Vec::new();
    for (i, mesh) in scene.meshes.iter().enumerate() {
        let what = format!("mesh {i}");
        let uvs = !mesh.uvs.is_empty();
        let front = uses(mesh.material, &what, uvs, !mesh.tangents.is_empty())?;
        // The back copy carries no tangents (see `back_copy`).
        let back = emits_both_sides(scene, mesh)
            .then(|| uses(mesh.material, &what, uvs, false))
            .transpose()?;
        mesh_forms.push((front, back));
    }
    let mut sphere_forms = Vec::new();
    for (i, s) in scene.spheres.iter().enumerate() {
        sphere_forms.push(uses(s.material, &format!("sphere {i}"), false, false)?);
    }
    let mut shared_forms = Vec::new();
    for (i, mesh) in placed_prototypes(scene) {
        let what = format!("shared mesh {i}");
        let form = uses(
            mesh.material,
            &what,
            !mesh.uvs.is_empty(),
            !mesh.tangents.is_empty(),
        )?;
        shared_forms.push((i, form));
    }

    // ---- materials, referenced by id ----
    for (i, m) in scene.materials.iter().enumerate() {
        for form in FORMS {
            if used[i][form as usize] {
                material(&mut x, &mut cx, i as u32, m, form)?;
            }
        }
    }

    // ---- shapes ----
    for (i, mesh) in scene.meshes.iter().enumerate() {
        let m = material_of(scene, mesh.material, &format!("mesh {i}"))?;
        let (front, back) = mesh_forms[i];
        x.comment(&format!("mesh {i}: {}", mesh.name));
        ply_shape(&mut x, &mut cx, &mesh_file_name(i), mesh, m, front)?;
        if let Some(back) = back {
            x.comment(&format!(
                "mesh {i}, back side: snell's double-sided emitter also emits backwards"
            ));
            if back != front {
                x.comment("the copy has no tangents: its side is not normal-mapped");
            }
            ply_shape(&mut x, &mut cx, &back_file_name(i), mesh, m, back)?;
        }
    }
    for (i, s) in scene.spheres.iter().enumerate() {
        let m = material_of(scene, s.material, &format!("sphere {i}"))?;
        x.comment(&format!("sphere {i}: {}", s.name));
        x.open("<shape type=\"sphere\">");
        x.line(&format!("<point name=\"center\" {}/>", xyz(s.center)));
        x.param("float", "radius", s.radius);
        x.line(&format!(
            "<ref id=\"{}\"/>",
            material_id(s.material, sphere_forms[i])
        ));
        area_emitter(&mut x, &mut cx, m, sphere_forms[i])?;
        x.close("</shape>");
    }
    // Each shared mesh once, in its object space, and its placements as instances (whose
    // normals Mitsuba, like snell, carries by the inverse transpose).
    for &(i, form) in &shared_forms {
        let mesh = &scene.prototypes[i];
        let m = material_of(scene, mesh.material, &format!("shared mesh {i}"))?;
        x.comment(&format!("shared mesh {i}: {}", mesh.name));
        x.open(&format!("<shape type=\"shapegroup\" id=\"shared_{i}\">"));
        ply_shape(&mut x, &mut cx, &shared_file_name(i), mesh, m, form)?;
        x.close("</shape>");
    }
    for inst in &scene.instances {
        x.open("<shape type=\"instance\">");
        x.line(&format!("<ref id=\"shared_{}\"/>", inst.mesh));
        x.open("<transform name=\"to_world\">");
        x.line(&format!("<matrix value=\"{}\"/>", matrix(&inst.to_world)));
        x.close("</transform>");
        x.close("</shape>");
    }

    // ---- punctual lights and the environment ----
    for light in &scene.lights {
        punctual(&mut x, &mut cx.images, light)?;
    }
    match &scene.environment {
        Environment::Constant(c) if c.max_element() > 0.0 => {
            x.open("<emitter type=\"constant\">");
            x.rgb("radiance", *c);
            x.close("</emitter>");
        }
        Environment::Constant(_) => {}
        Environment::Map(m) => {
            // Mitsuba's lat-long direction at (u, v) is snell's turned by 90° about +Y (its
            // image centre looks along +Z, snell's along +X); snell's own turn follows.
            x.open("<emitter type=\"envmap\">");
            x.line(&format!("<string name=\"filename\" value=\"{ENV_FILE}\"/>"));
            x.param("float", "scale", env_scale(m));
            x.open("<transform name=\"to_world\">");
            x.line(&format!(
                "<rotate y=\"1\" angle=\"{}\"/>",
                90.0 - m.rotation.to_degrees()
            ));
            x.close("</transform>");
            x.close("</emitter>");
        }
    }

    x.close("</scene>");
    Ok((x.out, cx.images))
}

fn check_finite(setup: &Setup) -> Result<()> {
    let scene = &setup.scene;
    let bad = |what: String| {
        Err(Error::bad(
            &scene.source,
            what,
            "non-finite value: cannot be exported to Mitsuba",
        ))
    };
    let c = &setup.camera;
    if !(c.position.is_finite() && c.forward.is_finite() && c.up.is_finite() && c.yfov.is_finite())
    {
        return bad(format!("camera '{}'", c.name));
    }
    let finite = |m: &Mesh| {
        m.positions.iter().all(|p| p.is_finite())
            && m.normals.iter().all(|n| n.is_finite())
            && m.uvs.iter().all(|t| t.is_finite())
    };
    for (i, m) in scene.meshes.iter().enumerate() {
        if !finite(m) {
            return bad(format!("mesh {i} '{}'", m.name));
        }
    }
    for (i, m) in scene.prototypes.iter().enumerate() {
        if !finite(m) {
            return bad(format!("shared mesh {i} '{}'", m.name));
        }
    }
    for (i, inst) in scene.instances.iter().enumerate() {
        if inst.mesh as usize >= scene.prototypes.len() {
            return Err(Error::bad(
                &scene.source,
                format!("instance {i} '{}'", inst.name),
                format!(
                    "shared mesh {} out of range ({} shared meshes)",
                    inst.mesh,
                    scene.prototypes.len()
                ),
            ));
        }
        if !inst.to_world.is_finite() {
            return bad(format!("instance {i} '{}'", inst.name));
        }
    }
    for (i, s) in scene.spheres.iter().enumerate() {
        if !(s.center.is_finite() && s.radius.is_finite()) {
            return bad(format!("sphere {i} '{}'", s.name));
        }
    }
    // Every texture a material reads exists and is whole: the constant forms evaluate
    // snell's own lookups, which index without checking.
    for m in &scene.materials {
        for (_, r, _) in m.textures.slots() {
            images::texture(scene, r.texture)?;
        }
    }
    Ok(())
}

fn material_of<'a>(scene: &'a Scene, index: u32, what: &str) -> Result<&'a Material> {
    scene.materials.get(index as usize).ok_or_else(|| {
        Error::bad(
            &scene.source,
            what.to_string(),
            format!("material index {index} out of range"),
        )
    })
}

fn integrator(x: &mut Xml, setup: &Setup) {
    // Mitsuba reads -1 as "unlimited"; snell's depth is a u32.
    let depth = i32::try_from(setup.max_depth).unwrap_or(-1);
    let covered = setup
        .scene
        .materials
        .iter()
        .any(|m| m.alpha != Alpha::Opaque);
    match setup.integrator {
        IntegratorKind::Path if covered => {
            x.comment(
                "snell --integrator path in a scene with partly covered surfaces: Mitsuba's \
                 volpath, which on surfaces is its path tracer but lets shadow rays through \
                 `mask` BSDFs (path stops them) and counts no bounce for passing one, as snell. \
                 Its Russian roulette starts one bounce later than path's for the same rr_depth \
                 (depth > rr_depth, path's depth >= rr_depth): rr_depth is one less.",
            );
            x.open("<integrator type=\"volpath\">");
            x.param("integer", "max_depth", depth);
            x.param("integer", "rr_depth", RR_DEPTH - 1);
            hide_background(x, setup);
            x.close("</integrator>");
        }
        IntegratorKind::Path => {
            x.comment(
                "snell --integrator path: Mitsuba's path tracer with the same depth convention \
                 (max_depth = path segments from the camera) and Russian roulette rule.",
            );
            x.open("<integrator type=\"path\">");
            x.param("integer", "max_depth", depth);
            x.param("integer", "rr_depth", RR_DEPTH);
            hide_background(x, setup);
            x.close("</integrator>");
        }
        IntegratorKind::Whitted => {
            x.comment(
                "snell --integrator whitted has no stock Mitsuba equivalent. Render this file with \
                 `python scripts/mitsuba_render.py scene.xml out.exr`, which registers the Python \
                 integrator snell_whitted (scripts/snell_whitted.py): emission at every hit, \
                 direct light from punctual and area emitters at diffuse hits (no indirect light), \
                 delta BSDFs followed up to max_depth bounces (glass picks reflection or \
                 refraction with the Fresnel probability, in expectation snell's split).",
            );
            x.open("<integrator type=\"snell_whitted\">");
            x.param("integer", "max_depth", depth);
            x.close("</integrator>");
        }
    }
}

/// snell's `--film-transparent` as Mitsuba's `hide_emitters` (see [`transparent_film`]).
fn hide_background(x: &mut Xml, setup: &Setup) {
    if transparent_film(setup) {
        x.comment("--film-transparent: camera rays that see only the environment are black");
        x.param("boolean", "hide_emitters", "true");
    }
}

fn sensor(x: &mut Xml, setup: &Setup) {
    let c = &setup.camera;
    // Clip planes that never cut into the scene: near far below any feature, far beyond it.
    let (size, reach) = match setup.scene.bounds() {
        Some((lo, hi)) => {
            let size = (hi - lo).length();
            let centre = (lo + hi) * 0.5;
            (size, (centre - c.position).length() + size)
        }
        None => (1.0, 1.0),
    };
    let size = if size > 0.0 { size } else { 1.0 };
    let near = size * 1e-4;
    let far = (reach * 10.0).max(near * 1e4);

    x.open("<sensor type=\"perspective\">");
    x.param("string", "fov_axis", "y");
    x.param("float", "fov", c.yfov.to_degrees());
    x.param("float", "near_clip", near);
    x.param("float", "far_clip", far);
    x.open("<transform name=\"to_world\">");
    x.line(&lookat(c.position, c.position + c.forward, c.up));
    x.close("</transform>");
    // Mitsuba's default whatever `--sampler` says: none of its samplers is snell's Sobol'
    // pattern, and the tests and the bench compare against Mitsuba as users run it.
    x.open("<sampler type=\"independent\">");
    x.param("integer", "sample_count", setup.spp);
    // Mitsuba's seed is a 32-bit integer; the streams differ from snell's anyway.
    x.param("integer", "seed", setup.seed & 0x7fff_ffff);
    x.close("</sampler>");
    x.open("<film type=\"hdrfilm\">");
    x.param("integer", "width", setup.width);
    x.param("integer", "height", setup.height);
    x.line("<rfilter type=\"box\"/>");
    // An alpha channel when it carries the transparent film's coverage.
    let format = if transparent_film(setup) {
        "rgba"
    } else {
        "rgb"
    };
    x.param("string", "pixel_format", format);
    x.param("string", "component_format", "float32");
    x.close("</film>");
    x.close("</sensor>");
}

/// A parameter as Mitsuba gets it: a constant, or a `bitmap` of an image of the export.
#[derive(Clone, Debug, PartialEq)]
enum Value<T> {
    Const(T),
    Map(Bitmap),
}

/// A `bitmap` texture: the image file, how to look it up (the snell texture reference's wrap,
/// filter and uv transform) and whether its values are data (`raw`, no sRGB decoding).
#[derive(Clone, Debug, PartialEq)]
struct Bitmap {
    file: String,
    r: TextureRef,
    raw: bool,
}

fn bitmap(x: &mut Xml, name: &str, b: &Bitmap) {
    x.open(&format!("<texture type=\"bitmap\" name=\"{name}\">"));
    x.param("string", "filename", &b.file);
    if b.raw {
        x.param("boolean", "raw", true);
    }
    if b.r.filter == Filter::Nearest {
        x.param("string", "filter_type", "nearest");
    }
    match b.r.wrap[0] {
        Wrap::Repeat => {}
        Wrap::ClampToEdge => x.param("string", "wrap_mode", "clamp"),
        Wrap::MirroredRepeat => x.param("string", "wrap_mode", "mirror"),
    }
    if b.r.transform != TextureRef::IDENTITY {
        // The same affine map as snell's, applied to the same (v-down) coordinates.
        // (+ 0.0 writes -0 as 0.)
        let [a, c] = b.r.transform.map(|row| row + Vec3::ZERO);
        x.open("<transform name=\"to_uv\">");
        x.line(&format!(
            "<matrix value=\"{} {} {} {} {} {} 0 0 1\"/>",
            a.x, a.y, a.z, c.x, c.y, c.z
        ));
        x.close("</transform>");
    }
    x.close("</texture>");
}

/// Mitsuba refuses reflectances outside [0, 1]; snell's loaders produce none, but a clamped
/// value keeps the file loadable and the comment says what changed. (Baked images are clamped
/// as they are written.)
fn reflectance(x: &mut Xml, name: &str, v: &Value<Vec3>) {
    match v {
        Value::Const(v) => {
            let c = v.clamp(Vec3::ZERO, Vec3::ONE);
            if c != *v {
                x.comment(&format!(
                    "{name} ({}, {}, {}) clamped to [0, 1]",
                    v.x, v.y, v.z
                ));
            }
            x.rgb(name, c);
        }
        Value::Map(b) => bitmap(x, name, b),
    }
}

fn float(x: &mut Xml, name: &str, v: &Value<f32>) {
    match v {
        Value::Const(v) => x.param("float", name, v),
        Value::Map(b) => bitmap(x, name, b),
    }
}

/// The attributes of a BSDF element: its id when it is the material's outermost element, its
/// name when it is one of a `blendbsdf`'s two (which Mitsuba orders by name).
#[derive(Clone, Copy, Default)]
struct Attrs<'a> {
    id: Option<&'a str>,
    name: Option<&'a str>,
}

impl<'a> Attrs<'a> {
    fn id(id: &'a str) -> Self {
        Attrs {
            id: Some(id),
            name: None,
        }
    }
}

fn open_bsdf(kind: &str, a: Attrs) -> String {
    let mut s = format!("<bsdf type=\"{kind}\"");
    if let Some(id) = a.id {
        let _ = write!(s, " id=\"{id}\"");
    }
    if let Some(name) = a.name {
        let _ = write!(s, " name=\"{name}\"");
    }
    s.push('>');
    s
}

/// A material as `form`: from the outside in, `mask` (coverage), `normalmap`, then the model
/// (a `blendbsdf` where a texture switches it), the outermost element carrying the id.
fn material(x: &mut Xml, cx: &mut Ctx, i: u32, m: &Material, form: Form) -> Result<()> {
    let id = material_id(i, form);
    x.comment(&format!("material {i}: {}", m.name));
    let constant;
    let m = match form {
        Form::AtOrigin => {
            x.comment(
                "for shapes without texture coordinates (spheres, meshes without UVs), where \
                 snell reads every texture at (0, 0): the material's values there",
            );
            constant = at_origin(cx.scene, m);
            &constant
        }
        Form::Unbent => {
            x.comment("for meshes without tangents, which snell does not normal-map");
            m
        }
        Form::Full => m,
    };
    let mut attrs = Attrs::id(&id);
    let mut closes = 0;
    if let Some(opacity) = opacity(cx, m)? {
        match m.alpha {
            Alpha::Light => x.comment(
                "a light's surface: only its emission is there; the mask of opacity 0 lets \
                 every ray through, as snell does (volpath also passes it with shadow rays)",
            ),
            Alpha::Mask { cutoff, .. } => x.comment(&format!(
                "alpha MASK (cut-off {cutoff}): snell passes the surface where alpha < cut-off; \
                 Mitsuba's mask blends by opacity, here 0/1 where snell's filtered alpha falls \
                 below or reaches the cut-off"
            )),
            _ => {
                x.comment("alpha BLEND: light passes with probability 1 - alpha in both renderers")
            }
        }
        x.open(&open_bsdf("mask", attrs));
        float(x, "opacity", &opacity);
        attrs = Attrs::default();
        closes += 1;
    }
    if let (Form::Full, Some(n)) = (form, m.textures.normal) {
        let file = cx.images.normal(cx.scene, &n.r, n.scale)?;
        x.comment(&format!(
            "normal map{}: tangent frame from dp/du (per triangle) where snell interpolates the \
             mesh's tangents, the same on flat UV layouts. Invalid bent normals: Mitsuba flips \
             them (flip_invalid_normals), snell corrects them as Cycles does; the two differ \
             only where a bent normal turns the view's reflection below the surface.",
            if n.scale != 1.0 {
                format!(" (strength {} applied to the written image)", n.scale)
            } else {
                String::new()
            }
        ));
        x.open(&open_bsdf("normalmap", attrs));
        bitmap(
            x,
            "normalmap",
            &Bitmap {
                file,
                r: n.r,
                raw: true,
            },
        );
        // Mitsuba's default darkens light grazing the bent surface (a shadow-terminator
        // term) that snell has not.
        x.param("boolean", "use_shadowing_function", false);
        attrs = Attrs::default();
        closes += 1;
    }
    model(x, cx, m, attrs)?;
    for _ in 0..closes {
        x.close("</bsdf>");
    }
    Ok(())
}

/// `m` as snell renders it at texture coordinates (0, 0), without textures. The caller has
/// checked the texture references ([`check_finite`]).
fn at_origin(scene: &Scene, m: &Material) -> Material {
    let uv = Vec2::ZERO;
    let a = scene.opacity_at(m, uv);
    Material {
        bsdf: scene.bsdf_at(m, uv),
        emission: scene.emission_at(m, uv),
        alpha: if m.alpha == Alpha::Light {
            Alpha::Light
        } else if a >= 1.0 {
            Alpha::Opaque
        } else {
            Alpha::Blend { factor: a }
        },
        textures: Default::default(),
        pbr: None,
        ..m.clone()
    }
}

/// The `mask` opacity of `m`, `None` when it is opaque everywhere. snell's alpha is the factor
/// times the base-colour texture's alpha.
fn opacity(cx: &mut Ctx, m: &Material) -> Result<Option<Value<f32>>> {
    let texture = m.textures.base_color.filter(|r| {
        cx.scene
            .textures
            .get(r.texture as usize)
            .is_some_and(|t| t.alphas.is_some())
    });
    Ok(match (m.alpha, texture) {
        (Alpha::Opaque, _) => None,
        (Alpha::Light, _) => Some(Value::Const(0.0)),
        (Alpha::Mask { factor, cutoff }, None) => (factor < cutoff).then_some(Value::Const(0.0)),
        (Alpha::Blend { factor }, None) => {
            (factor < 1.0).then_some(Value::Const(factor.clamp(0.0, 1.0)))
        }
        (Alpha::Mask { factor, cutoff }, Some(r)) => {
            let c = ChannelRef {
                r,
                channel: Channel::A,
            };
            let file = cx.images.cutoff(cx.scene, &c, factor, cutoff)?;
            Some(Value::Map(Bitmap { file, r, raw: true }))
        }
        (Alpha::Blend { factor }, Some(r)) => {
            let file = cx.images.opacity(cx.scene, &r, factor)?;
            Some(Value::Map(Bitmap { file, r, raw: true }))
        }
    })
}

/// Which sides of snell's switches at 0.5 a glTF material shows: glass or not
/// (transmission), metal or not (metalness), each the factor times its texture.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sides {
    glass: bool,
    opaque: bool,
    metal: bool,
    dielectric: bool,
}

fn sides(scene: &Scene, m: &Material, p: &Pbr) -> Result<Sides> {
    let side = |c: Option<ChannelRef>, f: f32| -> Result<(bool, bool)> {
        Ok(match c {
            Some(c) => images::sides(images::texture(scene, c.r.texture)?, c.channel, f, 0.5),
            None => (f >= 0.5, f < 0.5),
        })
    };
    let (glass, opaque) = side(m.textures.transmission, p.transmission)?;
    let (metal, dielectric) = side(m.textures.metallic, p.metallic)?;
    Ok(Sides {
        glass,
        opaque,
        metal,
        dielectric,
    })
}

/// The factors of one side of the switches (`Pbr::model` compares with 0.5 only).
fn side_of(p: &Pbr, glass: bool, metal: bool) -> Pbr {
    Pbr {
        transmission: if glass { 1.0 } else { 0.0 },
        metallic: if metal { 1.0 } else { 0.0 },
        ..*p
    }
}

/// The models `m` shows somewhere on its surface.
fn models(scene: &Scene, m: &Material) -> Result<Vec<Bsdf>> {
    let Some(p) = &m.pbr else {
        return Ok(vec![m.bsdf]);
    };
    let s = sides(scene, m, p)?;
    let mut out = Vec::new();
    if s.glass {
        out.push(side_of(p, true, false).model());
    }
    if s.opaque && s.dielectric {
        out.push(side_of(p, false, false).model());
    }
    if s.opaque && s.metal {
        out.push(side_of(p, false, true).model());
    }
    Ok(out)
}

/// The model of `m`: one BSDF, or where a texture switches between glass and not, or metal and
/// not, a `blendbsdf` of both weighted by a 0/1 image of the switch.
fn model(x: &mut Xml, cx: &mut Ctx, m: &Material, attrs: Attrs) -> Result<()> {
    let Some(p) = m.pbr else {
        return leaf(x, cx, m, m.bsdf, None, attrs);
    };
    let s = sides(cx.scene, m, &p)?;
    let opaque = |x: &mut Xml, cx: &mut Ctx, attrs: Attrs| -> Result<()> {
        match (s.dielectric, s.metal, m.textures.metallic) {
            (true, true, Some(c)) => {
                let weight = cx.images.cutoff(cx.scene, &c, p.metallic, 0.5)?;
                x.comment(
                    "snell renders a metal where metalness (factor × texture) reaches 0.5, \
                     else a non-metal: Mitsuba blends the two by a 0/1 image of that switch",
                );
                blend(
                    x,
                    cx,
                    m,
                    &p,
                    attrs,
                    c.r,
                    weight,
                    [(false, false), (false, true)],
                )
            }
            (_, metal, _) => leaf(x, cx, m, side_of(&p, false, metal).model(), Some(&p), attrs),
        }
    };
    match (s.opaque, s.glass, m.textures.transmission) {
        (true, true, Some(c)) => {
            let weight = cx.images.cutoff(cx.scene, &c, p.transmission, 0.5)?;
            x.comment(
                "snell renders glass where transmission (factor × texture) reaches 0.5, else \
                 the opaque model: Mitsuba blends the two by a 0/1 image of that switch",
            );
            x.open(&open_bsdf("blendbsdf", attrs));
            bitmap(
                x,
                "weight",
                &Bitmap {
                    file: weight,
                    r: c.r,
                    raw: true,
                },
            );
            opaque(x, cx, named("bsdf_0"))?;
            let glass = side_of(&p, true, false).model();
            leaf(x, cx, m, glass, Some(&p), named("bsdf_1"))?;
            x.close("</bsdf>");
            Ok(())
        }
        (_, true, _) => leaf(x, cx, m, side_of(&p, true, false).model(), Some(&p), attrs),
        _ => opaque(x, cx, attrs),
    }
}

fn named(name: &str) -> Attrs<'_> {
    Attrs {
        id: None,
        name: Some(name),
    }
}

/// A `blendbsdf` by `weight` (an image read through `r`) of the two sides (glass, metal) of
/// the switches: weight 0 shows the first, 1 the second.
#[allow(clippy::too_many_arguments)]
fn blend(
    x: &mut Xml,
    cx: &mut Ctx,
    m: &Material,
    p: &Pbr,
    attrs: Attrs,
    r: TextureRef,
    weight: String,
    sides: [(bool, bool); 2],
) -> Result<()> {
    x.open(&open_bsdf("blendbsdf", attrs));
    bitmap(
        x,
        "weight",
        &Bitmap {
            file: weight,
            r,
            raw: true,
        },
    );
    for (k, (glass, metal)) in sides.into_iter().enumerate() {
        let name = format!("bsdf_{k}");
        leaf(
            x,
            cx,
            m,
            side_of(p, glass, metal).model(),
            Some(p),
            named(&name),
        )?;
    }
    x.close("</bsdf>");
    Ok(())
}

/// The textured parameters of one model of `m`; `p` is `Some` for a glTF material whose data
/// textures snell reads (its factors).
struct Params {
    colour: Option<Value<Vec3>>,
    roughness: Option<Value<f32>>,
    alpha: Option<Value<f32>>,
    coat: Option<Value<f32>>,
    coat_gloss: Option<Value<f32>>,
}

fn params(cx: &mut Ctx, m: &Material, b: &Bsdf, p: Option<&Pbr>) -> Result<Params> {
    let t = &m.textures;
    let colour = match t.base_color {
        Some(r) => {
            let factor = crate::integrator::albedo_of(b);
            let file = cx.images.colour(cx.scene, &r, factor, true)?;
            Some(Value::Map(Bitmap {
                file,
                r,
                raw: false,
            }))
        }
        None => None,
    };
    let mut data = |c: Option<ChannelRef>, map: DataMap| -> Result<Option<Value<f32>>> {
        match (c, p) {
            (Some(c), Some(_)) => {
                let file = cx.images.data(cx.scene, &c, map)?;
                Ok(Some(Value::Map(Bitmap {
                    file,
                    r: c.r,
                    raw: true,
                })))
            }
            _ => Ok(None),
        }
    };
    let (fr, coat) = p.map_or((0.0, Coat::NONE), |p| (p.roughness, p.coat));
    let rough = matches!(b, Bsdf::Conductor(..) | Bsdf::Layered(..));
    let roughness = if rough {
        data(t.roughness, DataMap::ScaleMin(fr, SMOOTH_ROUGHNESS))?
    } else {
        None
    };
    let alpha = if matches!(b, Bsdf::RoughDielectric(..)) {
        data(t.roughness, DataMap::Squared(fr, SMOOTH_ROUGHNESS))?
    } else {
        None
    };
    let coated = rough && coat.is_some();
    let (coat_w, coat_gloss) = if coated {
        (
            data(t.coat, DataMap::Scale(coat.weight))?,
            data(t.coat_roughness, DataMap::CoatGloss(coat.roughness))?,
        )
    } else {
        (None, None)
    };
    Ok(Params {
        colour,
        roughness,
        alpha,
        coat: coat_w,
        coat_gloss,
    })
}

/// One model as a Mitsuba BSDF, in `twosided` when the material is double-sided and the model
/// opaque; its textured parameters as bitmaps.
fn leaf(
    x: &mut Xml,
    cx: &mut Ctx,
    m: &Material,
    b: Bsdf,
    p: Option<&Pbr>,
    attrs: Attrs,
) -> Result<()> {
    let tp = params(cx, m, &b, p)?;
    // Mitsuba's diffuse and conductor are black from the back: a double-sided material wraps
    // them in `twosided`, which then carries the attributes. The dielectric is two-sided by
    // nature.
    let twosided = m.double_sided && !b.transmits();
    if twosided {
        x.open(&open_bsdf("twosided", attrs));
    }
    let attrs = if twosided { Attrs::default() } else { attrs };
    let colour = |v: Vec3| tp.colour.clone().unwrap_or(Value::Const(v));
    match b {
        Bsdf::Diffuse { albedo } => {
            x.open(&open_bsdf("diffuse", attrs));
            reflectance(x, "reflectance", &colour(albedo));
        }
        Bsdf::Mirror { color } => {
            x.open(&open_bsdf("conductor", attrs));
            x.param("string", "material", "none");
            reflectance(x, "specular_reflectance", &colour(color));
        }
        Bsdf::Dielectric { ior, tint } => {
            // Mitsuba applies specular_transmittance at every refraction (entering and
            // leaving). It scales transmitted radiance by η², which snell does not: the same
            // image for closed objects, 1/η² as bright through a one-sheet pane
            // (docs/design/thin-glass.md).
            x.open(&open_bsdf("dielectric", attrs));
            x.param("float", "int_ior", ior);
            x.param("float", "ext_ior", "1.0");
            reflectance(x, "specular_transmittance", &colour(tint));
        }
        Bsdf::Conductor(c) => {
            // Mitsuba's `roughconductor` has no Schlick Fresnel; its `principled` at metallic 1
            // is GGX (α = roughness²) with Schlick's Fresnel of the base colour, as snell.
            ggx_comment(x, c.ggx);
            x.open(&open_bsdf("principled", attrs));
            reflectance(x, "base_color", &colour(c.f0));
            x.param("float", "metallic", "1.0");
            float(
                x,
                "roughness",
                tp.roughness.as_ref().unwrap_or(&Value::Const(c.roughness)),
            );
            clearcoat(x, c.coat, &tp);
        }
        Bsdf::RoughDielectric(g) => {
            ggx_comment(x, g.ggx);
            if tp.alpha.is_some() {
                x.comment(
                    "alpha = roughness² baked texel by texel (snell squares the filtered \
                     roughness)",
                );
            }
            x.open(&open_bsdf("roughdielectric", attrs));
            x.param("string", "distribution", "ggx");
            float(
                x,
                "alpha",
                tp.alpha
                    .as_ref()
                    .unwrap_or(&Value::Const(g.roughness * g.roughness)),
            );
            x.param("float", "int_ior", g.ior);
            x.param("float", "ext_ior", "1.0");
            reflectance(x, "specular_transmittance", &colour(g.tint));
        }
        Bsdf::Layered(p) => {
            // Mitsuba's `principled` at metallic 0 is the nearest: GGX over a diffuse base,
            // but its base is not weighted by the layer's albedo as Cycles' (and snell's) is,
            // and its Fresnel is Schlick's.
            ggx_comment(x, p.ggx);
            x.comment(
                "a dielectric layer over a diffuse base: Mitsuba's principled layers them \
                 differently (Disney diffuse, no albedo weighting)",
            );
            if p.specular_color != Vec3::ONE {
                x.comment("the layer's specular colour is not expressible: white used");
            }
            let eta = if p.specular == 1.0 {
                p.ior
            } else {
                crate::bsdf::energy::ior_from_f0(
                    crate::bsdf::energy::f0_from_ior(p.ior) * p.specular,
                )
            };
            x.open(&open_bsdf("principled", attrs));
            reflectance(x, "base_color", &colour(p.base));
            x.param("float", "metallic", "0.0");
            float(
                x,
                "roughness",
                tp.roughness.as_ref().unwrap_or(&Value::Const(p.roughness)),
            );
            x.param("float", "eta", eta.max(1.0 + 1e-4));
            clearcoat(x, p.coat, &tp);
        }
    }
    x.close("</bsdf>");
    if twosided {
        x.close("</bsdf>");
    }
    Ok(())
}

/// A clear coat as `principled`'s: Disney's GTR1 coat, whose gloss maps α = lerp(0.1, 0.001,
/// gloss); an approximation of snell's GGX coat, said in the XML.
fn clearcoat(x: &mut Xml, c: Coat, tp: &Params) {
    if !c.is_some() {
        return;
    }
    x.comment("clear coat: Mitsuba's principled coat is Disney's (GTR1), snell's a GGX layer");
    float(
        x,
        "clearcoat",
        tp.coat.as_ref().unwrap_or(&Value::Const(c.weight)),
    );
    float(
        x,
        "clearcoat_gloss",
        tp.coat_gloss
            .as_ref()
            .unwrap_or(&Value::Const(images::coat_gloss(c.roughness))),
    );
}

/// What Mitsuba cannot express of a GGX model: its lobes are single-scatter, with Smith's
/// separable masking (G1·G1) where snell's is height-correlated.
fn ggx_comment(x: &mut Xml, mode: GgxMode) {
    x.comment(
        "GGX with separable masking-shadowing in Mitsuba, height-correlated in snell \
         (slightly brighter at grazing angles)",
    );
    if mode == GgxMode::Multiscatter {
        x.comment(
            "snell renders this lobe with multiscatter energy compensation, which Mitsuba \
             cannot express: compare with a render in the single-scatter mode (ggx single)",
        );
    }
}

/// A `ply` shape reading `meshes/FILE` with `mesh`'s material (as `form`) and, if it emits,
/// its emitter.
fn ply_shape(
    x: &mut Xml,
    cx: &mut Ctx,
    file: &str,
    mesh: &Mesh,
    m: &Material,
    form: Form,
) -> Result<()> {
    x.open("<shape type=\"ply\">");
    x.param("string", "filename", format!("meshes/{file}"));
    // With vertex normals Mitsuba interpolates them, as snell does; without, both shade
    // with the triangle's own normal.
    x.param("boolean", "face_normals", mesh.normals.is_empty());
    x.line(&format!(
        "<ref id=\"{}\"/>",
        material_id(mesh.material, form)
    ));
    area_emitter(x, cx, m, form)?;
    x.close("</shape>");
    Ok(())
}

fn area_emitter(x: &mut Xml, cx: &mut Ctx, m: &Material, form: Form) -> Result<()> {
    if !m.is_emissive() {
        return Ok(());
    }
    // Mitsuba's area emitter radiates from the front side (the side the triangle winding or
    // the sphere's outward normal faces) only, as snell's one-sided emitters; a double-sided
    // mesh gets a second, reversed shape just behind it (`back_copy`).
    x.open("<emitter type=\"area\">");
    match (form, m.textures.emission) {
        (Form::AtOrigin, _) | (_, None) => {
            let e = match form {
                Form::AtOrigin => cx.scene.emission_at(m, Vec2::ZERO),
                _ => m.emission,
            };
            x.rgb("radiance", e.max(Vec3::ZERO));
        }
        (_, Some(r)) => {
            let file = cx.images.colour(cx.scene, &r, m.emission, false)?;
            bitmap(
                x,
                "radiance",
                &Bitmap {
                    file,
                    r,
                    raw: false,
                },
            );
        }
    }
    x.close("</emitter>");
    Ok(())
}

/// Whether a spot light has a soft edge (snell's profile, which Mitsuba's spot takes as an
/// image); `inner ≥ outer` is a hard edge in both.
fn soft_spot(s: &crate::scene::SpotLight) -> bool {
    s.inner < s.outer
}

fn punctual(x: &mut Xml, images: &mut Images, light: &Light) -> Result<()> {
    match *light {
        Light::Point {
            position,
            intensity,
        } => {
            x.open("<emitter type=\"point\">");
            x.line(&format!("<point name=\"position\" {}/>", xyz(position)));
            x.rgb("intensity", intensity);
            x.close("</emitter>");
        }
        Light::Spot(s) => {
            let outer_deg = s.outer.to_degrees();
            // Mitsuba needs beam_width ≤ cutoff_angle; equal means a hard edge, in both. A soft
            // edge is snell's (Cycles') profile, not Mitsuba's linear one: a hard-edged
            // Mitsuba spot whose texture is the profile.
            let profile = if soft_spot(&s) {
                Some(images.spot(s.inner, s.outer)?)
            } else {
                None
            };
            let inner_deg = if profile.is_some() {
                outer_deg
            } else {
                s.inner.to_degrees().min(outer_deg)
            };
            let up = if s.direction.y.abs() < 0.9 {
                Vec3::Y
            } else {
                Vec3::X
            };
            x.open("<emitter type=\"spot\">");
            x.open("<transform name=\"to_world\">");
            x.line(&lookat(s.position, s.position + s.direction, up));
            x.close("</transform>");
            x.rgb("intensity", s.intensity);
            x.param("float", "cutoff_angle", outer_deg);
            x.param("float", "beam_width", inner_deg);
            if let Some(file) = profile {
                let r = TextureRef {
                    wrap: [Wrap::ClampToEdge; 2],
                    ..TextureRef::new(0)
                };
                bitmap(x, "texture", &Bitmap { file, r, raw: true });
            }
            x.close("</emitter>");
        }
        Light::Directional {
            direction,
            irradiance,
        } => {
            x.open("<emitter type=\"directional\">");
            x.line(&format!("<vector name=\"direction\" {}/>", xyz(direction)));
            x.rgb("irradiance", irradiance);
            x.close("</emitter>");
        }
    }
    Ok(())
}

/// An affine map as Mitsuba's `matrix` value: 4×4, row by row.
fn matrix(a: &glam::Affine3A) -> String {
    let m = glam::Mat4::from(*a);
    (0..4)
        .flat_map(|r| m.row(r).to_array())
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn xyz(v: Vec3) -> String {
    format!("x=\"{}\" y=\"{}\" z=\"{}\"", v.x, v.y, v.z)
}

fn triple(v: Vec3) -> String {
    format!("{}, {}, {}", v.x, v.y, v.z)
}

fn lookat(origin: Vec3, target: Vec3, up: Vec3) -> String {
    format!(
        "<lookat origin=\"{}\" target=\"{}\" up=\"{}\"/>",
        triple(origin),
        triple(target),
        triple(up)
    )
}

/// An indenting XML text builder.
#[derive(Default)]
struct Xml {
    out: String,
    indent: usize,
}

impl Xml {
    fn line(&mut self, s: &str) {
        let _ = writeln!(self.out, "{:width$}{s}", "", width = self.indent * 4);
    }
    fn open(&mut self, s: &str) {
        self.line(s);
        self.indent += 1;
    }
    fn close(&mut self, s: &str) {
        self.indent = self.indent.saturating_sub(1);
        self.line(s);
    }
    /// A parameter: `<KIND name="NAME" value="VALUE"/>`.
    fn param(&mut self, kind: &str, name: &str, value: impl std::fmt::Display) {
        self.line(&format!("<{kind} name=\"{name}\" value=\"{value}\"/>"));
    }
    /// An RGB parameter.
    fn rgb(&mut self, name: &str, v: Vec3) {
        self.param("rgb", name, triple(v));
    }
    /// A comment; `--` may not appear inside one, and names come from user files.
    fn comment(&mut self, text: &str) {
        let mut t = text.replace("--", "- -");
        if t.ends_with('-') {
            t.push(' ');
        }
        self.line(&format!("<!-- {t} -->"));
    }
}

/// A mesh as binary little-endian PLY: `x y z [nx ny nz] [u v]` floats per vertex and
/// `list uchar int vertex_indices` faces, in snell's counter-clockwise winding.
pub fn ply_bytes(mesh: &Mesh) -> Result<Vec<u8>> {
    let n = mesh.positions.len();
    let has_n = !mesh.normals.is_empty();
    let has_uv = !mesh.uvs.is_empty();
    if (has_n && mesh.normals.len() != n) || (has_uv && mesh.uvs.len() != n) {
        return Err(Error::Other(format!(
            "mesh '{}': {} positions but {} normals and {} uvs",
            mesh.name,
            n,
            mesh.normals.len(),
            mesh.uvs.len()
        )));
    }
    if i32::try_from(n).is_err() || mesh.indices.iter().flatten().any(|&i| i as usize >= n) {
        return Err(Error::Other(format!(
            "mesh '{}': vertex index out of range for PLY",
            mesh.name
        )));
    }
    let mut header = String::from("ply\nformat binary_little_endian 1.0\n");
    header.push_str("comment written by snell export-mitsuba\n");
    let _ = writeln!(header, "element vertex {n}");
    for p in ["x", "y", "z"] {
        let _ = writeln!(header, "property float {p}");
    }
    if has_n {
        for p in ["nx", "ny", "nz"] {
            let _ = writeln!(header, "property float {p}");
        }
    }
    if has_uv {
        for p in ["u", "v"] {
            let _ = writeln!(header, "property float {p}");
        }
    }
    let _ = writeln!(header, "element face {}", mesh.indices.len());
    header.push_str("property list uchar int vertex_indices\nend_header\n");

    let per_vertex = 4 * (3 + if has_n { 3 } else { 0 } + if has_uv { 2 } else { 0 });
    let mut out = Vec::with_capacity(header.len() + n * per_vertex + mesh.indices.len() * 13);
    out.extend_from_slice(header.as_bytes());
    let put3 = |out: &mut Vec<u8>, v: Vec3| {
        for c in v.to_array() {
            out.extend_from_slice(&c.to_le_bytes());
        }
    };
    let put2 = |out: &mut Vec<u8>, v: Vec2| {
        for c in v.to_array() {
            out.extend_from_slice(&c.to_le_bytes());
        }
    };
    for i in 0..n {
        put3(&mut out, mesh.positions[i]);
        if has_n {
            put3(&mut out, mesh.normals[i]);
        }
        if has_uv {
            put2(&mut out, mesh.uvs[i]);
        }
    }
    for t in &mesh.indices {
        out.push(3);
        for &i in t {
            out.extend_from_slice(&(i as i32).to_le_bytes());
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Camera, Scene, Sphere, SpotLight};

    fn setup(kind: IntegratorKind) -> Setup {
        let mut scene = Scene {
            source: "test.gltf".into(),
            ..Default::default()
        };
        // Two-sided unless said otherwise, as `Material::default_grey`.
        let m = |name: &str, bsdf, two_sided: bool| Material {
            name: name.into(),
            bsdf,
            double_sided: two_sided,
            two_sided_emission: two_sided,
            ..Material::default_grey()
        };
        scene.materials = vec![
            m(
                "white -- wall",
                Bsdf::Diffuse {
                    albedo: Vec3::new(0.8, 0.7, 0.6),
                },
                true,
            ),
            m(
                "mirror",
                Bsdf::Mirror {
                    color: Vec3::splat(0.9),
                },
                false,
            ),
            m(
                "glass",
                Bsdf::Dielectric {
                    ior: 1.5,
                    tint: Vec3::ONE,
                },
                true,
            ),
            Material {
                emission: Vec3::new(10.0, 9.0, 8.0),
                ..m(
                    "lamp",
                    Bsdf::Diffuse {
                        albedo: Vec3::splat(1.5),
                    },
                    false,
                )
            },
        ];
        scene.meshes = vec![
            Mesh {
                name: "floor".into(),
                positions: vec![
                    Vec3::new(-1.0, 0.0, -1.0),
                    Vec3::new(-1.0, 0.0, 1.0),
                    Vec3::new(1.0, 0.0, 1.0),
                ],
                normals: vec![Vec3::Y; 3],
                uvs: vec![Vec2::ZERO, Vec2::X, Vec2::ONE],
                tangents: Vec::new(),
                indices: vec![[0, 1, 2]],
                material: 0,
            },
            Mesh {
                name: "lamp".into(),
                positions: vec![
                    Vec3::new(-0.2, 1.0, -0.2),
                    Vec3::new(0.2, 1.0, -0.2),
                    Vec3::new(0.2, 1.0, 0.2),
                ],
                indices: vec![[0, 1, 2]],
                material: 3,
                ..Default::default()
            },
        ];
        scene.spheres = vec![
            Sphere {
                name: "ball".into(),
                center: Vec3::new(0.3, 0.25, 0.0),
                radius: 0.25,
                material: 1,
            },
            Sphere {
                name: "glass".into(),
                center: Vec3::new(-0.3, 0.25, 0.0),
                radius: 0.25,
                material: 2,
            },
        ];
        scene.lights = vec![
            Light::Point {
                position: Vec3::new(0.0, 0.9, 0.0),
                intensity: Vec3::splat(2.0),
            },
            Light::Spot(SpotLight {
                position: Vec3::new(0.0, 0.9, 0.5),
                direction: Vec3::NEG_Y,
                intensity: Vec3::ONE,
                inner: 0.3,
                outer: 0.5,
            }),
            Light::Directional {
                direction: Vec3::new(0.0, -1.0, 0.0),
                irradiance: Vec3::splat(0.5),
            },
        ];
        scene.environment = Environment::Constant(Vec3::splat(0.1));
        let camera = Camera::look_at(
            "cam",
            Vec3::new(0.0, 0.5, 3.0),
            Vec3::new(0.0, 0.5, 0.0),
            Vec3::Y,
            40f32.to_radians(),
        )
        .unwrap();
        Setup {
            scene,
            camera,
            width: 64,
            height: 48,
            spp: 16,
            integrator: kind,
            max_depth: 6,
            seed: 7,
            sampler: Default::default(),
        }
    }

    /// A one-sheet glass pane gets a limit line; a closed glass object whose faces have their
    /// own vertices (split at every edge, as UV and normal seams split them) does not.
    #[test]
    fn open_glass_is_named_and_closed_glass_is_not() {
        let mut s = setup(IntegratorKind::Path);
        let quad = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        s.scene.meshes.push(Mesh {
            name: "pane".into(),
            positions: quad.iter().map(|p| Vec3::from_array(*p)).collect(),
            indices: vec![[0, 1, 2], [0, 2, 3]],
            material: 2,
            ..Default::default()
        });
        // A tetrahedron, every face with its own three vertices.
        let v = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        s.scene.meshes.push(Mesh {
            name: "gem".into(),
            positions: faces
                .iter()
                .flatten()
                .map(|&i| Vec3::from_array(v[i]))
                .collect(),
            indices: (0..4).map(|f| [3 * f, 3 * f + 1, 3 * f + 2]).collect(),
            material: 2,
            ..Default::default()
        });
        let limits = export_limits(&s).join("\n");
        assert!(
            limits.contains("'pane' is glass that does not enclose a volume"),
            "{limits}"
        );
        assert!(!limits.contains("'gem'"), "{limits}");
        assert!(!limits.contains("'floor'"), "{limits}");
    }

    #[test]
    fn xml_describes_camera_film_and_integrator() {
        let xml = export_xml_string(&setup(IntegratorKind::Path)).unwrap();
        assert!(xml.contains("<scene version=\"3.0.0\">"));
        assert!(xml.trim_end().ends_with("</scene>"));
        assert!(xml.contains("<integrator type=\"path\">"));
        assert!(xml.contains("<integer name=\"max_depth\" value=\"6\"/>"));
        assert!(xml.contains("<integer name=\"rr_depth\" value=\"5\"/>"));
        assert!(xml.contains("<string name=\"fov_axis\" value=\"y\"/>"));
        assert!(xml.contains("<float name=\"fov\" value=\"40"));
        assert!(xml.contains("<lookat origin=\"0, 0.5, 3\" target=\"0, 0.5, 2\" up=\"0, 1, 0\"/>"));
        assert!(xml.contains("<integer name=\"sample_count\" value=\"16\"/>"));
        assert!(xml.contains("<integer name=\"seed\" value=\"7\"/>"));
        assert!(xml.contains("<integer name=\"width\" value=\"64\"/>"));
        assert!(xml.contains("<integer name=\"height\" value=\"48\"/>"));
        assert!(xml.contains("<rfilter type=\"box\"/>"));
        assert!(xml.contains("<string name=\"component_format\" value=\"float32\"/>"));
        let whitted = export_xml_string(&setup(IntegratorKind::Whitted)).unwrap();
        assert!(whitted.contains("<integrator type=\"snell_whitted\">"));
        assert!(whitted.contains("scripts/mitsuba_render.py"));
    }

    /// `--film-transparent` is Mitsuba's `hide_emitters` with an alpha channel, but only when
    /// the environment is the one emitter camera rays could see; otherwise a limit says so.
    #[test]
    fn a_transparent_film_hides_emitters_only_where_that_means_the_same() {
        let mut s = setup(IntegratorKind::Path);
        s.scene.film_transparent = true;
        let has_emitter = export_xml_string(&s).unwrap();
        assert!(!has_emitter.contains("hide_emitters"));
        assert!(has_emitter.contains("<string name=\"pixel_format\" value=\"rgb\"/>"));
        assert!(export_limits(&s)
            .iter()
            .any(|l| l.contains("--film-transparent")));
        for m in &mut s.scene.materials {
            m.emission = Vec3::ZERO;
        }
        let xml = export_xml_string(&s).unwrap();
        assert!(xml.contains("<boolean name=\"hide_emitters\" value=\"true\"/>"));
        assert!(xml.contains("<string name=\"pixel_format\" value=\"rgba\"/>"));
        assert!(!export_limits(&s)
            .iter()
            .any(|l| l.contains("--film-transparent")));
        s.scene.film_transparent = false;
        assert!(!export_xml_string(&s).unwrap().contains("hide_emitters"));
    }

    #[test]
    fn a_double_sided_emitter_gets_a_reversed_copy_just_behind_it() {
        let mut s = setup(IntegratorKind::Path);
        let lamp = s.scene.meshes.iter().position(|m| m.material == 3).unwrap();
        let one_sided = export_xml_string(&s).unwrap();
        assert!(!one_sided.contains("_back.ply"));
        s.scene.materials[3].two_sided_emission = true;
        let xml = export_xml_string(&s).unwrap();
        assert!(xml.contains(&format!("meshes/mesh_{lamp}_back.ply")));
        assert_eq!(xml.matches("<emitter type=\"area\">").count(), 2);
        let mesh = &s.scene.meshes[lamp];
        let back = back_copy(&s.scene, mesh);
        assert_eq!(
            back.indices[0],
            [mesh.indices[0][0], mesh.indices[0][2], mesh.indices[0][1]]
        );
        let n = |m: &Mesh| {
            let [a, b, c] = m.indices[0].map(|i| m.positions[i as usize]);
            (b - a).cross(c - a).normalize()
        };
        assert!(
            n(&back).dot(n(mesh)) < -0.999,
            "the copy faces the other way"
        );
        let gap = (back.positions[0] - mesh.positions[0]).dot(n(mesh));
        assert!(gap < 0.0 && gap > -1e-4, "just behind: {gap}");
    }

    #[test]
    fn xml_materials_shapes_and_lights() {
        let xml = export_xml_string(&setup(IntegratorKind::Path)).unwrap();
        // Double-sided diffuse is wrapped, single-sided mirror is not.
        assert!(
            xml.contains("<bsdf type=\"twosided\" id=\"mat_0\">\n        <bsdf type=\"diffuse\">")
        );
        assert!(xml.contains("<bsdf type=\"conductor\" id=\"mat_1\">"));
        assert!(xml.contains("<string name=\"material\" value=\"none\"/>"));
        assert!(xml.contains("<rgb name=\"specular_reflectance\" value=\"0.9, 0.9, 0.9\"/>"));
        assert!(xml.contains("<bsdf type=\"dielectric\" id=\"mat_2\">"));
        assert!(xml.contains("<float name=\"int_ior\" value=\"1.5\"/>"));
        assert!(xml.contains("<float name=\"ext_ior\" value=\"1.0\"/>"));
        // Albedo above 1 is clamped (Mitsuba refuses it) and says so.
        assert!(xml.contains("clamped"));
        assert!(xml.contains("<bsdf type=\"diffuse\" id=\"mat_3\">"));
        // Meshes: normals → interpolated, none → face normals; the lamp emits.
        assert!(xml.contains("meshes/mesh_0.ply"));
        assert!(xml.contains("<boolean name=\"face_normals\" value=\"false\"/>"));
        assert!(xml.contains("<boolean name=\"face_normals\" value=\"true\"/>"));
        assert_eq!(xml.matches("<emitter type=\"area\">").count(), 1);
        assert!(xml.contains("<rgb name=\"radiance\" value=\"10, 9, 8\"/>"));
        assert_eq!(xml.matches("<shape type=\"sphere\">").count(), 2);
        assert!(xml.contains("<float name=\"radius\" value=\"0.25\"/>"));
        assert!(xml.contains("<point name=\"center\" x=\"0.3\" y=\"0.25\" z=\"0\"/>"));
        // Lights.
        assert!(xml.contains("<emitter type=\"point\">"));
        assert!(xml.contains("<rgb name=\"intensity\" value=\"2, 2, 2\"/>"));
        assert!(xml.contains("<emitter type=\"spot\">"));
        assert!(xml.contains("name=\"cutoff_angle\" value=\"28.64"));
        // Soft: a hard edge at the outer cone, the profile in the texture.
        assert!(xml.contains("name=\"beam_width\" value=\"28.64"));
        assert!(xml.contains("<texture type=\"bitmap\" name=\"texture\">"));
        assert!(xml.contains("<emitter type=\"directional\">"));
        assert!(xml.contains("<vector name=\"direction\" x=\"0\" y=\"-1\" z=\"0\"/>"));
        assert!(xml.contains("<emitter type=\"constant\">"));
        // User names cannot break comments.
        assert!(!xml.contains("white -- wall"));
        // Balanced elements.
        for tag in ["shape", "bsdf", "emitter", "sensor", "film", "sampler"] {
            let opened = xml.matches(&format!("<{tag} ")).count();
            let closed = xml.matches(&format!("</{tag}>")).count();
            let empty = xml
                .lines()
                .filter(|l| l.trim_start().starts_with(&format!("<{tag} ")) && l.ends_with("/>"))
                .count();
            assert_eq!(opened, closed + empty, "{tag}");
        }
    }

    #[test]
    fn a_soft_spot_is_a_hard_edged_mitsuba_spot_with_the_profile_as_texture() {
        let mut s = setup(IntegratorKind::Path);
        let Light::Spot(soft) = s.scene.lights[1] else {
            panic!()
        };
        // A second spot with the same cones shares the image; a hard-edged one has none.
        s.scene.lights.push(Light::Spot(soft));
        s.scene
            .lights
            .push(Light::Spot(SpotLight { inner: 0.5, ..soft }));
        let (xml, images) = build(&s).unwrap();
        let spots: Vec<&str> = xml
            .split("<emitter type=\"spot\">")
            .skip(1)
            .map(|e| e.split("</emitter>").next().unwrap())
            .collect();
        assert_eq!(spots.len(), 3);
        let file = "textures/0_spot.exr";
        for e in &spots[..2] {
            assert!(
                e.contains("<float name=\"cutoff_angle\" value=\"28.64"),
                "{e}"
            );
            assert!(
                e.contains("<float name=\"beam_width\" value=\"28.64"),
                "{e}"
            );
            assert!(
                e.contains("<texture type=\"bitmap\" name=\"texture\">"),
                "{e}"
            );
            assert!(
                e.contains(&format!("name=\"filename\" value=\"{file}\"")),
                "{e}"
            );
            assert!(e.contains("<boolean name=\"raw\" value=\"true\"/>"), "{e}");
            assert!(e.contains("name=\"wrap_mode\" value=\"clamp\""), "{e}");
            assert!(
                !e.contains("filter_type"),
                "bilinear, Mitsuba's default: {e}"
            );
        }
        assert!(!spots[2].contains("<texture"), "{}", spots[2]);
        assert!(spots[2].contains("<float name=\"beam_width\" value=\"28.64"));
        assert_eq!(images.list.len(), 1);
        let img = &images.list[0];
        assert_eq!(img.file, file);
        let n = images::SPOT_SIDE as usize;
        assert_eq!((img.width as usize, img.height as usize), (n, n));
        let images::Pixels::Y(px) = &img.pixels else {
            panic!("{:?}", img.pixels)
        };
        // Full at the centre (inside the inner cone), nothing at the rim (the inscribed
        // circle; the edge texels' centres lie half a texel inside it) and beyond.
        for (i, j) in [(n / 2, n / 2), (n / 2 - 1, n / 2), (n / 2 - 1, n / 2 - 1)] {
            assert_eq!(px[j * n + i], 1.0);
        }
        for (i, j) in [(0, n / 2), (n - 1, n / 2), (n / 2, 0), (n / 2, n - 1)] {
            assert!(px[j * n + i] < 1e-3, "{}", px[j * n + i]);
        }
        for (i, j) in [(0, 0), (n - 1, n - 1), (0, n / 4), (n / 4, n - 1)] {
            assert_eq!(px[j * n + i], 0.0);
        }
        assert!(img.encode().is_ok());
        // Exported beside the XML.
        let dir = std::env::temp_dir().join(format!("snell-mi-spot-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        export(&s, &dir).unwrap();
        assert!(dir.join(file).is_file());
        let _ = std::fs::remove_dir_all(&dir);
        // Cones this narrow are read well: no limit line; a 90° cone is not.
        assert!(!export_limits(&s).join("\n").contains("spot"));
        s.scene.lights[1] = Light::Spot(SpotLight {
            inner: 0.0,
            outer: std::f32::consts::FRAC_PI_2,
            ..soft
        });
        let limits = export_limits(&s).join("\n");
        assert!(
            limits.contains("spot light with cones 0.00° / 90.00°"),
            "{limits}"
        );
    }

    #[test]
    fn ply_layout() {
        let s = setup(IntegratorKind::Path);
        let with = ply_bytes(&s.scene.meshes[0]).unwrap();
        let header_end = with.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
        let header = std::str::from_utf8(&with[..header_end]).unwrap();
        assert!(header.starts_with("ply\nformat binary_little_endian 1.0\n"));
        assert!(header.contains("element vertex 3\n"));
        assert!(header.contains("property float nx\n"));
        assert!(header.contains("property float u\n"));
        assert!(header.contains("element face 1\nproperty list uchar int vertex_indices\n"));
        assert_eq!(with.len() - header_end, 3 * 8 * 4 + 1 + 12);
        // First vertex x, then the face record.
        let x = f32::from_le_bytes(with[header_end..header_end + 4].try_into().unwrap());
        assert_eq!(x, -1.0);
        let face = &with[with.len() - 13..];
        assert_eq!(face[0], 3);
        assert_eq!(i32::from_le_bytes(face[9..13].try_into().unwrap()), 2);

        let without = ply_bytes(&s.scene.meshes[1]).unwrap();
        let text = String::from_utf8_lossy(&without);
        assert!(!text.contains("property float nx"));
        assert!(!text.contains("property float u"));
    }

    #[test]
    fn export_writes_scene_and_meshes() {
        let dir = std::env::temp_dir().join(format!("snell-mi-export-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        export(&setup(IntegratorKind::Path), &dir).unwrap();
        assert!(dir.join("scene.xml").is_file());
        assert!(dir.join("meshes/mesh_0.ply").is_file());
        assert!(dir.join("meshes/mesh_1.ply").is_file());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Shared meshes become one `shapegroup` each and their placements `instance`s whose
    /// matrix is the placement; an emitting shared mesh (which Mitsuba cannot group) is
    /// written as copies, and a bad placement is an error.
    #[test]
    fn instances_become_shapegroups_except_emitters() {
        let mut s = setup(IntegratorKind::Path);
        let (floor, lamp) = (s.scene.meshes[0].clone(), s.scene.meshes[1].clone());
        s.scene.prototypes = vec![floor, lamp];
        let turn = glam::Affine3A::from_scale_rotation_translation(
            Vec3::new(-0.5, 1.0, 2.0),
            glam::Quat::from_rotation_y(0.3),
            Vec3::new(0.1, 0.2, 0.3),
        );
        let place = |name: &str, mesh, to_world| crate::scene::Instance {
            name: name.into(),
            mesh,
            to_world,
        };
        s.scene.instances = vec![
            place("a", 0, glam::Affine3A::IDENTITY),
            place("b", 0, turn),
            place("lamp a", 1, glam::Affine3A::from_translation(Vec3::X)),
            place("lamp b", 1, glam::Affine3A::from_translation(Vec3::NEG_X)),
        ];
        let xml = export_xml_string(&s).unwrap();
        assert_eq!(xml.matches("<shape type=\"shapegroup\"").count(), 1);
        assert_eq!(xml.matches("<shape type=\"instance\">").count(), 2);
        assert!(xml.contains("meshes/shared_0.ply"));
        assert!(
            !xml.contains("shared_1"),
            "the lamp's copies are world meshes"
        );
        // The two world meshes, then the lamp's two copies.
        assert!(xml.contains("meshes/mesh_3.ply") && !xml.contains("meshes/mesh_4.ply"));
        // Row by row, read back to the same placement.
        let values: Vec<f32> = xml
            .lines()
            .filter_map(|l| l.trim().strip_prefix("<matrix value=\""))
            .nth(1)
            .unwrap()
            .trim_end_matches("\"/>")
            .split(' ')
            .map(|v| v.parse().unwrap())
            .collect();
        let back = glam::Mat4::from_cols_array(&values.try_into().unwrap()).transpose();
        assert_eq!(back, glam::Mat4::from(turn));

        let dir = std::env::temp_dir().join(format!("snell-mi-shared-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        export(&s, &dir).unwrap();
        assert!(dir.join("meshes/shared_0.ply").is_file());
        assert!(!dir.join("meshes/shared_1.ply").exists());
        let _ = std::fs::remove_dir_all(&dir);

        s.scene.instances[1].mesh = 7;
        assert!(export_xml_string(&s).is_err());
        s.scene.instances[1].mesh = 0;
        s.scene.instances[1].to_world.translation.x = f32::NAN;
        assert!(export_xml_string(&s).is_err());
    }

    #[test]
    fn bad_values_are_errors() {
        let mut s = setup(IntegratorKind::Path);
        s.scene.meshes[0].positions[0].x = f32::NAN;
        assert!(export_xml_string(&s).is_err());
        let mut s = setup(IntegratorKind::Path);
        s.scene.meshes[0].indices[0][1] = 99;
        assert!(ply_bytes(&s.scene.meshes[0]).is_err());
        let mut s = setup(IntegratorKind::Path);
        s.scene.spheres[0].material = 42;
        assert!(export_xml_string(&s).is_err());
    }

    /// The setup's scene with three textured materials: a diffuse card (colour texture with a
    /// transform, clamped, nearest; BLEND alpha from it), a glTF metal/non-metal with a
    /// roughness texture and a normal map, and glass whose transmission texture switches it off.
    fn textured() -> Setup {
        use crate::scene::texture::Encoding;
        use crate::scene::{MaterialTextures, NormalMap, Texture};
        let mut s = setup(IntegratorKind::Path);
        let tex = |name: &str, alphas: Option<Vec<f32>>, f: fn(usize) -> Vec3| Texture {
            name: name.into(),
            width: 2,
            height: 2,
            texels: (0..4).map(f).collect(),
            encoding: Encoding::Srgb,
            average: Vec3::splat(0.5),
            alphas,
        };
        s.scene.textures = vec![
            tex("card", Some(vec![1.0, 0.0, 0.5, 1.0]), |k| {
                Vec3::splat(k as f32 / 3.0)
            }),
            // Data: G roughness, B metalness (two texels metal), R transmission.
            Texture {
                encoding: Encoding::Linear,
                ..tex("data", None, |k| {
                    Vec3::new((k % 2) as f32, 0.5, (k / 2) as f32)
                })
            },
            Texture {
                encoding: Encoding::Linear,
                ..tex("normal", None, |_| Vec3::new(0.6, 0.5, 0.9))
            },
        ];
        let r = TextureRef::new;
        let card = &mut s.scene.materials[0];
        card.textures.base_color = Some(TextureRef {
            wrap: [Wrap::ClampToEdge; 2],
            filter: Filter::Nearest,
            ..r(0).with_transform(Vec2::new(0.5, 0.0), 0.0, Vec2::new(2.0, 1.0))
        });
        card.alpha = Alpha::Blend { factor: 0.8 };
        let pbr = |metallic, transmission| Pbr {
            base: Vec3::new(0.9, 0.8, 0.7),
            metallic,
            roughness: 0.6,
            ior: 1.5,
            transmission,
            specular: 1.0,
            specular_color: Vec3::ONE,
            coat: Coat::NONE,
            ggx: GgxMode::Single,
        };
        let data = |channel| Some(ChannelRef { r: r(1), channel });
        let metal = pbr(1.0, 0.0);
        s.scene.materials[1] = Material {
            name: "metal".into(),
            bsdf: metal.model(),
            pbr: Some(metal),
            textures: MaterialTextures {
                roughness: data(Channel::G),
                metallic: data(Channel::B),
                normal: Some(NormalMap {
                    r: r(2),
                    scale: 0.5,
                }),
                ..Default::default()
            },
            ..s.scene.materials[1].clone()
        };
        let glass = pbr(0.0, 1.0);
        s.scene.materials[2] = Material {
            name: "glass".into(),
            bsdf: glass.model(),
            pbr: Some(glass),
            textures: MaterialTextures {
                roughness: data(Channel::G),
                transmission: data(Channel::R),
                ..Default::default()
            },
            ..s.scene.materials[2].clone()
        };
        // The floor is the card; copies of it in the metal (with tangents and without) and in
        // the glass.
        let mut bent = s.scene.meshes[0].clone();
        bent.material = 1;
        bent.tangents = vec![glam::Vec4::new(1.0, 0.0, 0.0, 1.0); 3];
        let mut unbent = bent.clone();
        unbent.tangents.clear();
        let mut glass_mesh = s.scene.meshes[0].clone();
        glass_mesh.material = 2;
        s.scene.meshes.push(bent);
        s.scene.meshes.push(unbent);
        s.scene.meshes.push(glass_mesh);
        s
    }

    #[test]
    fn textures_become_bitmaps_masks_normal_maps_and_blends() {
        let s = textured();
        let (xml, images) = build(&s).unwrap();
        // The card: colour bitmap with its lookup, BLEND opacity from its alpha.
        assert!(xml.contains("<bsdf type=\"mask\" id=\"mat_0\">"));
        assert!(xml.contains("<texture type=\"bitmap\" name=\"opacity\">"));
        assert!(xml.contains("<texture type=\"bitmap\" name=\"reflectance\">"));
        assert!(xml.contains("<string name=\"filter_type\" value=\"nearest\"/>"));
        assert!(xml.contains("<string name=\"wrap_mode\" value=\"clamp\"/>"));
        assert!(xml.contains("<matrix value=\"2 0 0.5 0 1 0 0 0 1\"/>"));
        // Partly covered: volpath, with path's roulette rule.
        assert!(xml.contains("<integrator type=\"volpath\">"));
        assert!(xml.contains("<integer name=\"rr_depth\" value=\"4\"/>"));
        // The metal: normal-mapped where the mesh has tangents, a blend of the non-metal and
        // the metal by a 0/1 image, roughness from the texture.
        assert!(xml.contains("<bsdf type=\"normalmap\" id=\"mat_1\">"));
        assert!(xml.contains("<boolean name=\"use_shadowing_function\" value=\"false\"/>"));
        assert!(xml.contains("id=\"mat_1_unbent\""));
        assert!(xml.contains("<ref id=\"mat_1_unbent\"/>"));
        assert!(xml.matches("<bsdf type=\"blendbsdf\"").count() >= 3);
        assert!(xml.contains("name=\"bsdf_0\"") && xml.contains("name=\"bsdf_1\""));
        assert!(xml.contains("<texture type=\"bitmap\" name=\"roughness\">"));
        // The mirror ball is a sphere: the metal as at uv (0, 0), where the repeat wrap
        // blends all four texels to a metalness of 0.5: one constant metal.
        assert!(xml.contains("<ref id=\"mat_1_uv0\"/>"));
        let uv0 = &xml[xml.find("id=\"mat_1_uv0\"").unwrap()..];
        let uv0 = &uv0[..uv0.find("<!-- material").unwrap_or(uv0.len())];
        assert!(
            uv0.contains("<float name=\"metallic\" value=\"1.0\"/>"),
            "{uv0}"
        );
        assert!(
            !uv0.contains("bitmap") && !uv0.contains("blendbsdf"),
            "{uv0}"
        );
        // The glass: switched off by its transmission texture (a blend with a rough
        // dielectric whose α is baked); on its sphere only as at uv (0, 0).
        let glass = &xml[xml.find("<bsdf type=\"blendbsdf\" id=\"mat_2\">").unwrap()..];
        let glass = &glass[..glass.find("<!-- material").unwrap()];
        assert!(
            glass.contains("<texture type=\"bitmap\" name=\"alpha\">"),
            "{glass}"
        );
        assert!(xml.contains("<ref id=\"mat_2_uv0\"/>"));
        // Every bitmap names an image the export writes.
        for file in texture_files(&xml) {
            assert!(images.list.iter().any(|i| i.file == file), "{file}");
        }
        for tag in ["bsdf", "texture", "transform"] {
            let opened = xml.matches(&format!("<{tag} ")).count();
            let closed = xml.matches(&format!("</{tag}>")).count();
            assert_eq!(opened, closed, "{tag}");
        }
        // Said on stderr: the GGX masking, and that the floor, glass where its transmission
        // texture says so, is one open triangle (Mitsuba's 1/η² inside glass). (The card's
        // 8-bit texture is looked up nearest, where filtering before or after decoding is the
        // same.)
        let limits = export_limits(&s);
        assert_eq!(limits.len(), 3, "{limits:?}");
        assert!(
            limits[..2].iter().all(|l| l.contains("rough GGX")),
            "{limits:?}"
        );
        assert!(
            limits[2].starts_with("'floor' is glass that does not enclose"),
            "{limits:?}"
        );
    }

    /// The `textures/…` files the XML names, in order.
    fn texture_files(xml: &str) -> Vec<&str> {
        xml.lines()
            .filter_map(|l| l.split("value=\"").nth(1))
            .filter_map(|v| v.split('"').next())
            .filter(|f| f.starts_with("textures/"))
            .collect()
    }

    #[test]
    fn export_writes_the_images() {
        let dir = std::env::temp_dir().join(format!("snell-mi-tex-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let s = textured();
        export(&s, &dir).unwrap();
        let xml = std::fs::read_to_string(dir.join("scene.xml")).unwrap();
        let mut n = 0;
        for file in texture_files(&xml) {
            assert!(dir.join(file).is_file(), "{file}");
            n += 1;
        }
        assert!(n >= 4, "{n}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn limits_say_what_textures_do_not_carry() {
        let mut s = textured();
        let m = &mut s.scene.materials[1];
        m.textures.specular = m.textures.roughness;
        m.textures.coat_normal = m.textures.normal;
        s.scene.meshes[2].tangents[0].w = -1.0;
        s.scene.materials[0].emission = Vec3::ONE;
        if let Some(r) = &mut s.scene.materials[0].textures.base_color {
            r.filter = Filter::Bilinear;
        }
        let limits = export_limits(&s).join("\n");
        assert!(
            limits.contains("8-bit colour textures (material 'white -- wall')"),
            "{limits}"
        );
        assert!(
            limits.contains("specular texture is not exported"),
            "{limits}"
        );
        assert!(limits.contains("clear-coat normal"), "{limits}");
        assert!(limits.contains("1 vertices have mirrored"), "{limits}");
        assert!(limits.contains("emits and is partly covered"), "{limits}");
        s.integrator = IntegratorKind::Whitted;
        assert!(export_limits(&s).join("\n").contains("snell_whitted.py"));
        // A texture that is not there is an error, not a panic.
        s.scene.materials[1].textures.metallic = Some(ChannelRef {
            r: TextureRef::new(9),
            channel: Channel::B,
        });
        assert!(export_xml_string(&s).is_err());
    }

    #[test]
    fn mitsuba_reads_the_exported_map_as_snell_reads_its_own() {
        let (w, h) = (6u32, 5u32);
        let m = crate::scene::EnvMap {
            name: "m".into(),
            width: w,
            height: h,
            texels: (0..w * h)
                .map(|i| Vec3::new((i * 7 % 11) as f32, (i % 3) as f32, i as f32))
                .collect(),
            strength: 1.0,
            rotation: 0.0,
        };
        let rows = mitsuba_env_rows(&m);
        assert_eq!(
            (rows.len(), rows[0].len()),
            (2 * h as usize + 1, w as usize)
        );
        // Mitsuba's `envmap` lookup (eval_spectrum): the image gains a copy of its first
        // column on the right, u moves back half a texel and wraps, then row r sits at
        // v = r/(rows − 1).
        let mitsuba = |u: f32, v: f32| {
            let (cols, n) = (w as usize + 1, rows.len());
            let at = |i: usize, j: usize| rows[j][i % w as usize];
            let mut u = u - 0.5 / w as f32;
            u -= u.floor();
            let (x, y) = (u * (cols - 1) as f32, v * (n - 1) as f32);
            let (i, j) = ((x as usize).min(cols - 2), (y as usize).min(n - 2));
            let (fx, fy) = (x - i as f32, y - j as f32);
            let top = at(i, j).lerp(at(i + 1, j), fx);
            top.lerp(at(i, j + 1).lerp(at(i + 1, j + 1), fx), fy)
        };
        for a in 0..=40 {
            for b in 0..=40 {
                let (u, v) = (a as f32 / 40.0, b as f32 / 40.0);
                let (ours, theirs) = (m.lookup(Vec2::new(u, v)), mitsuba(u, v));
                assert!(
                    (ours - theirs).abs().max_element() < 1e-4,
                    "({u}, {v}): {ours} vs {theirs}"
                );
            }
        }
    }
}
