//! `snell export-mitsuba`: a [`Setup`] as a Mitsuba 3 scene (`scene.xml` + binary PLY meshes).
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
//! - Emission → an `area` emitter on the shape, which emits from its front side only. A
//!   double-sided emitting mesh (snell emits from both sides) gets a reversed copy just behind
//!   it with its own emitter.
//! - Point / spot / directional lights → `point` / `spot` / `directional` in W/sr and W/m²;
//!   Mitsuba's spot falls off linearly in angle between `beam_width` and `cutoff_angle`, which is
//!   snell's model. A non-black background → `constant` emitter.
//! - `path` → Mitsuba's `path` with the same `max_depth` (path segments from the camera:
//!   1 = emitters seen directly, 2 = direct light) and `rr_depth` 5. Whitted → the
//!   `snell_whitted` integrator that `scripts/mitsuba_render.py` registers.

use std::fmt::Write as _;
use std::path::Path;

use glam::{Vec2, Vec3};

use crate::output::atomic_write;
use crate::render::{IntegratorKind, Setup};
use crate::scene::{Bsdf, Coat, Environment, GgxMode, Light, Material, Mesh};
use crate::{Error, Result};

/// Russian roulette start depth written for `path`, equal to snell's (Mitsuba's default).
pub const RR_DEPTH: u32 = 5;

/// What the export cannot carry over exactly, one line each (the CLI prints them).
pub fn export_limits(setup: &Setup) -> Vec<String> {
    let mut out = Vec::new();
    let scene = &setup.scene;
    for m in &scene.materials {
        if !m.textures.is_empty() {
            out.push(format!(
                "material '{}' is textured; textures are not exported: Mitsuba renders the \
                 material's constant factors",
                m.name
            ));
        }
        if m.absorption != Vec3::ZERO {
            out.push(format!(
                "material '{}' absorbs inside (KHR_materials_volume): not exported, Mitsuba \
                 renders clear glass",
                m.name
            ));
        }
        if m.alpha != crate::scene::Alpha::Opaque {
            out.push(format!(
                "material '{}' is partly covered (alpha): not exported, Mitsuba renders it \
                 opaque",
                m.name
            ));
        }
        let rough = matches!(
            m.bsdf,
            Bsdf::Conductor { .. } | Bsdf::RoughDielectric { .. } | Bsdf::Layered { .. }
        );
        if rough {
            let ms = matches!(
                m.bsdf,
                Bsdf::Conductor {
                    ggx: GgxMode::Multiscatter,
                    ..
                } | Bsdf::RoughDielectric {
                    ggx: GgxMode::Multiscatter,
                    ..
                } | Bsdf::Layered {
                    ggx: GgxMode::Multiscatter,
                    ..
                }
            );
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
    out
}

/// Writes `dir/scene.xml` and `dir/meshes/mesh_N.ply` (N = index into `setup.scene.meshes`).
///
/// Every file is written atomically; `dir` and `dir/meshes` are created when missing.
pub fn export(setup: &Setup, dir: &Path) -> Result<()> {
    let xml = export_xml_string(setup)?;
    let mesh_dir = dir.join("meshes");
    std::fs::create_dir_all(&mesh_dir).map_err(|e| Error::io(&mesh_dir, e))?;
    for (i, mesh) in setup.scene.meshes.iter().enumerate() {
        let mut files = vec![(mesh_file_name(i), ply_bytes(mesh)?)];
        if emits_both_sides(&setup.scene, mesh) {
            files.push((
                back_file_name(i),
                ply_bytes(&back_copy(&setup.scene, mesh))?,
            ));
        }
        for (name, bytes) in files {
            let path = mesh_dir.join(name);
            atomic_write(&path, |tmp| {
                std::fs::write(tmp, &bytes).map_err(|e| Error::io(&path, e))
            })?;
        }
    }
    if let Environment::Map(m) = &setup.scene.environment {
        // The texels already carry the strength: the emitter's scale stays 1.
        let path = dir.join(ENV_FILE);
        atomic_write(&path, |tmp| {
            exr::prelude::write_rgb_file(tmp, m.width as usize, m.height as usize, |x, y| {
                let t = m.texels[y * m.width as usize + x];
                (t.x, t.y, t.z)
            })
            .map_err(|e| Error::io(&path, std::io::Error::other(e.to_string())))
        })?;
    }
    let path = dir.join("scene.xml");
    atomic_write(&path, |tmp| {
        std::fs::write(tmp, xml.as_bytes()).map_err(|e| Error::io(&path, e))
    })
}

/// The environment map's file next to `scene.xml`.
const ENV_FILE: &str = "envmap.exr";

fn mesh_file_name(i: usize) -> String {
    format!("mesh_{i}.ply")
}

fn back_file_name(i: usize) -> String {
    format!("mesh_{i}_back.ply")
}

/// Whether a mesh is a double-sided emitter, which Mitsuba's one-sided `area` emitter cannot
/// express on one shape.
fn emits_both_sides(scene: &crate::scene::Scene, mesh: &Mesh) -> bool {
    scene
        .materials
        .get(mesh.material as usize)
        .is_some_and(|m| m.is_emissive() && m.two_sided_emission)
}

/// The back side of a double-sided emitter as its own shape: the same triangles with the
/// winding (and normals) reversed, moved behind the surface by a distance far below any
/// feature of the scene (1e-6 of its size), so that rays from the front meet the original
/// first and rays from the back meet this copy first.
fn back_copy(scene: &crate::scene::Scene, mesh: &Mesh) -> Mesh {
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

/// The `scene.xml` text of [`export`]; meshes are referenced as `meshes/mesh_N.ply`.
pub fn export_xml_string(setup: &Setup) -> Result<String> {
    let mut x = Xml::default();
    let scene = &setup.scene;
    check_finite(setup)?;

    x.line("<?xml version=\"1.0\" encoding=\"utf-8\"?>");
    x.comment(&format!(
        "Written by snell export-mitsuba from {}. Coordinates are relative to the world offset \
         ({}, {}, {}), as in snell.",
        scene.source, scene.world_offset.x, scene.world_offset.y, scene.world_offset.z
    ));
    x.open("<scene version=\"3.0.0\">");

    integrator(&mut x, setup);
    sensor(&mut x, setup);

    // ---- materials, referenced by id ----
    for (i, m) in scene.materials.iter().enumerate() {
        material(&mut x, i, m);
    }

    // ---- shapes ----
    for (i, mesh) in scene.meshes.iter().enumerate() {
        let m = material_of(scene, mesh.material, &format!("mesh {i}"))?;
        x.comment(&format!("mesh {i}: {}", mesh.name));
        ply_shape(&mut x, &mesh_file_name(i), mesh, m);
        if emits_both_sides(scene, mesh) {
            x.comment(&format!(
                "mesh {i}, back side: snell's double-sided emitter also emits backwards"
            ));
            ply_shape(&mut x, &back_file_name(i), mesh, m);
        }
    }
    for (i, s) in scene.spheres.iter().enumerate() {
        let m = material_of(scene, s.material, &format!("sphere {i}"))?;
        x.comment(&format!("sphere {i}: {}", s.name));
        x.open("<shape type=\"sphere\">");
        x.line(&format!("<point name=\"center\" {}/>", xyz(s.center)));
        x.param("float", "radius", s.radius);
        x.line(&format!("<ref id=\"mat_{}\"/>", s.material));
        area_emitter(&mut x, m);
        x.close("</shape>");
    }

    // ---- punctual lights and the environment ----
    for light in &scene.lights {
        punctual(&mut x, light);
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
    Ok(x.out)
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
    for (i, m) in scene.meshes.iter().enumerate() {
        let ok = m.positions.iter().all(|p| p.is_finite())
            && m.normals.iter().all(|n| n.is_finite())
            && m.uvs.iter().all(|t| t.is_finite());
        if !ok {
            return bad(format!("mesh {i} '{}'", m.name));
        }
    }
    for (i, s) in scene.spheres.iter().enumerate() {
        if !(s.center.is_finite() && s.radius.is_finite()) {
            return bad(format!("sphere {i} '{}'", s.name));
        }
    }
    Ok(())
}

fn material_of<'a>(scene: &'a crate::scene::Scene, index: u32, what: &str) -> Result<&'a Material> {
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
    match setup.integrator {
        IntegratorKind::Path => {
            x.comment(
                "snell --integrator path: Mitsuba's path tracer with the same depth convention \
                 (max_depth = path segments from the camera) and Russian roulette rule.",
            );
            x.open("<integrator type=\"path\">");
            x.param("integer", "max_depth", depth);
            x.param("integer", "rr_depth", RR_DEPTH);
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
    x.param("string", "pixel_format", "rgb");
    x.param("string", "component_format", "float32");
    x.close("</film>");
    x.close("</sensor>");
}

/// Mitsuba refuses reflectances outside [0, 1]; snell's loaders produce none, but a clamped
/// value keeps the file loadable and the comment says what changed.
fn reflectance(x: &mut Xml, name: &str, v: Vec3) {
    let c = v.clamp(Vec3::ZERO, Vec3::ONE);
    if c != v {
        x.comment(&format!(
            "{name} ({}, {}, {}) clamped to [0, 1]",
            v.x, v.y, v.z
        ));
    }
    x.rgb(name, c);
}

fn material(x: &mut Xml, i: usize, m: &Material) {
    x.comment(&format!("material {i}: {}", m.name));
    let id = format!("mat_{i}");
    // Mitsuba's diffuse and conductor are black from the back: a double-sided material wraps
    // them in `twosided`, which then carries the id. The dielectric is two-sided by nature.
    let twosided = m.double_sided && !m.bsdf.transmits();
    if twosided {
        x.open(&open_bsdf("twosided", Some(&id)));
    }
    let bsdf_id = (!twosided).then_some(id.as_str());
    match m.bsdf {
        Bsdf::Diffuse { albedo } => {
            x.open(&open_bsdf("diffuse", bsdf_id));
            reflectance(x, "reflectance", albedo);
        }
        Bsdf::Mirror { color } => {
            x.open(&open_bsdf("conductor", bsdf_id));
            x.param("string", "material", "none");
            reflectance(x, "specular_reflectance", color);
        }
        Bsdf::Dielectric { ior, tint } => {
            // Mitsuba applies specular_transmittance at every refraction (entering and
            // leaving), and scales transmitted radiance by η² as snell does.
            x.open(&open_bsdf("dielectric", bsdf_id));
            x.param("float", "int_ior", ior);
            x.param("float", "ext_ior", "1.0");
            reflectance(x, "specular_transmittance", tint);
        }
        Bsdf::Conductor {
            f0,
            roughness,
            ggx,
            coat,
        } => {
            // Mitsuba's `roughconductor` has no Schlick Fresnel; its `principled` at metallic 1
            // is GGX (α = roughness²) with Schlick's Fresnel of the base colour, as snell.
            ggx_comment(x, ggx);
            x.open(&open_bsdf("principled", bsdf_id));
            reflectance(x, "base_color", f0);
            x.param("float", "metallic", "1.0");
            x.param("float", "roughness", roughness);
            clearcoat(x, coat);
        }
        Bsdf::RoughDielectric {
            ior,
            tint,
            roughness,
            ggx,
        } => {
            ggx_comment(x, ggx);
            x.open(&open_bsdf("roughdielectric", bsdf_id));
            x.param("string", "distribution", "ggx");
            x.param("float", "alpha", roughness * roughness);
            x.param("float", "int_ior", ior);
            x.param("float", "ext_ior", "1.0");
            reflectance(x, "specular_transmittance", tint);
        }
        Bsdf::Layered {
            base,
            ior,
            specular,
            specular_color,
            roughness,
            ggx,
            coat,
        } => {
            // Mitsuba's `principled` at metallic 0 is the nearest: GGX over a diffuse base,
            // but its base is not weighted by the layer's albedo as Cycles' (and snell's) is,
            // and its Fresnel is Schlick's.
            ggx_comment(x, ggx);
            x.comment(
                "a dielectric layer over a diffuse base: Mitsuba's principled layers them \
                 differently (Disney diffuse, no albedo weighting)",
            );
            if specular_color != Vec3::ONE {
                x.comment("the layer's specular colour is not expressible: white used");
            }
            let eta = if specular == 1.0 {
                ior
            } else {
                crate::bsdf::energy::ior_from_f0(crate::bsdf::energy::f0_from_ior(ior) * specular)
            };
            x.open(&open_bsdf("principled", bsdf_id));
            reflectance(x, "base_color", base);
            x.param("float", "metallic", "0.0");
            x.param("float", "roughness", roughness);
            x.param("float", "eta", eta.max(1.0 + 1e-4));
            clearcoat(x, coat);
        }
    }
    x.close("</bsdf>");
    if twosided {
        x.close("</bsdf>");
    }
}

/// A clear coat as `principled`'s: Disney's GTR1 coat, whose gloss maps α = lerp(0.1, 0.001,
/// gloss); an approximation of snell's GGX coat, said in the XML.
fn clearcoat(x: &mut Xml, c: Coat) {
    if !c.is_some() {
        return;
    }
    x.comment("clear coat: Mitsuba's principled coat is Disney's (GTR1), snell's a GGX layer");
    let alpha = c.roughness * c.roughness;
    x.param("float", "clearcoat", c.weight);
    x.param(
        "float",
        "clearcoat_gloss",
        ((0.1 - alpha) / 0.099).clamp(0.0, 1.0),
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

/// A `ply` shape reading `meshes/FILE` with `mesh`'s material and, if it emits, its emitter.
fn ply_shape(x: &mut Xml, file: &str, mesh: &Mesh, m: &Material) {
    x.open("<shape type=\"ply\">");
    x.param("string", "filename", format!("meshes/{file}"));
    // With vertex normals Mitsuba interpolates them, as snell does; without, both shade
    // with the triangle's own normal.
    x.param("boolean", "face_normals", mesh.normals.is_empty());
    x.line(&format!("<ref id=\"mat_{}\"/>", mesh.material));
    area_emitter(x, m);
    x.close("</shape>");
}

fn open_bsdf(kind: &str, id: Option<&str>) -> String {
    match id {
        Some(id) => format!("<bsdf type=\"{kind}\" id=\"{id}\">"),
        None => format!("<bsdf type=\"{kind}\">"),
    }
}

fn area_emitter(x: &mut Xml, m: &Material) {
    if !m.is_emissive() {
        return;
    }
    // Mitsuba's area emitter radiates from the front side (the side the triangle winding or
    // the sphere's outward normal faces) only, as snell's one-sided emitters; a double-sided
    // mesh gets a second, reversed shape just behind it (`back_copy`).
    x.open("<emitter type=\"area\">");
    x.rgb("radiance", m.emission.max(Vec3::ZERO));
    x.close("</emitter>");
}

fn punctual(x: &mut Xml, light: &Light) {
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
            // Mitsuba needs beam_width ≤ cutoff_angle; equal means a hard edge, in both.
            let inner_deg = s.inner.to_degrees().min(outer_deg);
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
        scene.materials = vec![
            Material {
                name: "white -- wall".into(),
                bsdf: Bsdf::Diffuse {
                    albedo: Vec3::new(0.8, 0.7, 0.6),
                },
                emission: Vec3::ZERO,
                double_sided: true,
                two_sided_emission: true,
                absorption: Vec3::ZERO,
                alpha: Default::default(),
                notes: vec![],
                textures: Default::default(),
                pbr: None,
            },
            Material {
                name: "mirror".into(),
                bsdf: Bsdf::Mirror {
                    color: Vec3::splat(0.9),
                },
                emission: Vec3::ZERO,
                double_sided: false,
                two_sided_emission: false,
                absorption: Vec3::ZERO,
                alpha: Default::default(),
                notes: vec![],
                textures: Default::default(),
                pbr: None,
            },
            Material {
                name: "glass".into(),
                bsdf: Bsdf::Dielectric {
                    ior: 1.5,
                    tint: Vec3::ONE,
                },
                emission: Vec3::ZERO,
                double_sided: true,
                two_sided_emission: true,
                absorption: Vec3::ZERO,
                alpha: Default::default(),
                notes: vec![],
                textures: Default::default(),
                pbr: None,
            },
            Material {
                name: "lamp".into(),
                bsdf: Bsdf::Diffuse {
                    albedo: Vec3::splat(1.5),
                },
                emission: Vec3::new(10.0, 9.0, 8.0),
                double_sided: false,
                two_sided_emission: false,
                absorption: Vec3::ZERO,
                alpha: Default::default(),
                notes: vec![],
                textures: Default::default(),
                pbr: None,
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
        assert!(xml.contains("name=\"beam_width\" value=\"17.18"));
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
}
