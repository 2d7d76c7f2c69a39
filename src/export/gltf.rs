//! A render setup written as glTF 2.0 (`scene.gltf` and `scene.bin`), for Blender's stock
//! importer: the bench's Cycles anchor (`bench::cycles`) imports it, so that Cycles renders
//! the scene snell renders. The materials are written as the glTF loader reads them (the
//! inverse of its mapping, so loading the file back gives the same models), shared meshes stay
//! shared (one glTF mesh, a node per instance, which Blender imports as linked duplicates and
//! Cycles instances), analytic spheres become smooth UV spheres, and the world goes into the
//! root's `extras.snell_world` (glTF has no environment), an environment map beside the file
//! as `environment.exr`. Textures are not written: a textured material is an error.

use std::path::{Path, PathBuf};

use glam::{DVec3, Mat3, Mat4, Quat, Vec2, Vec3, Vec4};
use serde_json::{json, Map, Value};

use crate::output::atomic_write;
use crate::render::Setup;
use crate::scene::{Alpha, Bsdf, Coat, Environment, Light, Material, Mesh, Scene};
use crate::{Error, Result};

/// The files the export writes into its directory.
pub const GLTF_FILE: &str = "scene.gltf";
const BIN_FILE: &str = "scene.bin";
pub const ENV_FILE: &str = "environment.exr";

/// glTF's lumens per watt (`KHR_lights_punctual` is photometric; the loader divides by it).
const LUMENS_PER_WATT: f32 = 683.0;

/// Rings of the UV sphere that stands for an analytic sphere (segments = 2 × rings): 32 768
/// triangles, within 0.05 % of the radius everywhere.
const SPHERE_RINGS: u32 = 64;

/// Writes `setup` (its scene and camera) into `dir` as [`GLTF_FILE`], its buffer and, for an
/// environment map, [`ENV_FILE`]. Returns the glTF's path.
pub fn export(setup: &Setup, dir: &Path) -> Result<PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let scene = &setup.scene;
    let mut doc = Buffers::default();
    let mut extensions: Vec<&'static str> = Vec::new();
    let materials = scene
        .materials
        .iter()
        .map(|m| material(m, &mut extensions))
        .collect::<Result<Vec<_>>>()?;
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    for m in &scene.meshes {
        nodes.push(json!({"name": m.name, "mesh": meshes.len()}));
        meshes.push(doc.mesh(m));
    }
    let first_prototype = meshes.len();
    for m in &scene.prototypes {
        meshes.push(doc.mesh(m));
    }
    for inst in &scene.instances {
        nodes.push(json!({
            "name": inst.name,
            "mesh": first_prototype + inst.mesh as usize,
            "matrix": Mat4::from(inst.to_world).to_cols_array(),
        }));
    }
    // One unit sphere per material of the spheres, each sphere a node that places it.
    let mut sphere_meshes: Vec<(u32, usize)> = Vec::new();
    for s in &scene.spheres {
        let mesh = match sphere_meshes.iter().find(|(m, _)| *m == s.material) {
            Some(&(_, k)) => k,
            None => {
                sphere_meshes.push((s.material, meshes.len()));
                meshes.push(doc.mesh(&unit_sphere(s.material)));
                meshes.len() - 1
            }
        };
        nodes.push(json!({
            "name": s.name,
            "mesh": mesh,
            "translation": s.center.to_array(),
            "scale": [s.radius, s.radius, s.radius],
            "extras": {"sphere": 1},
        }));
    }
    let mut lights = Vec::new();
    for l in &scene.lights {
        let (node, light) = punctual(l, lights.len());
        nodes.push(node);
        lights.push(light);
    }
    if !lights.is_empty() {
        extensions.push("KHR_lights_punctual");
    }
    let c = &setup.camera;
    nodes.push(json!({
        "name": c.name,
        "camera": 0,
        "translation": c.position.to_array(),
        "rotation": facing(c.forward, c.up).to_array(),
    }));
    let camera = json!({
        "name": c.name,
        "type": "perspective",
        "perspective": {
            "yfov": c.yfov,
            "aspectRatio": setup.width as f32 / setup.height as f32,
            "znear": 1e-3,
        },
    });

    let bin = std::mem::take(&mut doc.bin);
    let bin_path = dir.join(BIN_FILE);
    atomic_write(&bin_path, |tmp| {
        std::fs::write(tmp, &bin).map_err(|e| Error::io(tmp, e))
    })?;
    let mut root = json!({
        "asset": {"version": "2.0", "generator": "snell (glTF export for the bench's Cycles anchor)"},
        "scene": 0,
        "scenes": [{"name": scene.source, "nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "cameras": [camera],
        "buffers": [{"uri": BIN_FILE, "byteLength": bin.len()}],
        "bufferViews": doc.views,
        "accessors": doc.accessors,
        "extras": {"snell_world": world(scene, dir)?},
    });
    extensions.sort_unstable();
    extensions.dedup();
    if !extensions.is_empty() {
        root["extensionsUsed"] = json!(extensions);
    }
    if !lights.is_empty() {
        root["extensions"] = json!({"KHR_lights_punctual": {"lights": lights}});
    }
    let path = dir.join(GLTF_FILE);
    let text = serde_json::to_string_pretty(&root)
        .map_err(|e| Error::Other(format!("{}: cannot encode: {e}", path.display())))?;
    atomic_write(&path, |tmp| {
        std::fs::write(tmp, text.as_bytes()).map_err(|e| Error::io(tmp, e))
    })?;
    Ok(path)
}

/// A glTF binary buffer and its buffer views and accessors, as they are appended; also what
/// `examples/gen_models.rs` writes the built-in rooms with.
#[derive(Default)]
pub struct Buffers {
    pub bin: Vec<u8>,
    pub views: Vec<Value>,
    pub accessors: Vec<Value>,
}

const FLOAT: u32 = 5126;
const UNSIGNED_SHORT: u32 = 5123;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

impl Buffers {
    /// Appends one buffer view of `bytes` (4-byte aligned, as every accessor here needs at
    /// most that); returns its index.
    pub fn view(&mut self, bytes: &[u8], target: u32) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.views.push(json!({
            "buffer": 0,
            "byteOffset": self.bin.len(),
            "byteLength": bytes.len(),
            "target": target,
        }));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    /// Appends `floats`, `width` per element, as an accessor of type `kind` (`VEC2`, …);
    /// `bounds` adds min/max (required for POSITION). Returns the accessor's index.
    pub fn floats(&mut self, floats: &[f32], width: usize, kind: &str, bounds: bool) -> usize {
        let view = self.view(bytemuck::cast_slice(floats), ARRAY_BUFFER);
        let mut a = json!({
            "bufferView": view,
            "componentType": FLOAT,
            "count": floats.len() / width,
            "type": kind,
        });
        if bounds {
            let (mut lo, mut hi) = (vec![f32::INFINITY; width], vec![f32::NEG_INFINITY; width]);
            for e in floats.chunks_exact(width) {
                for k in 0..width {
                    lo[k] = lo[k].min(e[k]);
                    hi[k] = hi[k].max(e[k]);
                }
            }
            a["min"] = json!(lo);
            a["max"] = json!(hi);
        }
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    /// A VEC3 accessor of `v`.
    pub fn vec3(&mut self, v: &[Vec3], bounds: bool) -> usize {
        let flat: Vec<f32> = v.iter().flat_map(|p| p.to_array()).collect();
        self.floats(&flat, 3, "VEC3", bounds)
    }

    /// An index accessor of `tris`: u16 when every index fits, as Blender's exporter writes
    /// them, else u32.
    pub fn indices(&mut self, tris: &[[u32; 3]]) -> usize {
        let flat = tris.as_flattened();
        let (view, kind) = if flat.iter().all(|&i| i <= u16::MAX as u32) {
            let short: Vec<u16> = flat.iter().map(|&i| i as u16).collect();
            (
                self.view(bytemuck::cast_slice(&short), ELEMENT_ARRAY_BUFFER),
                UNSIGNED_SHORT,
            )
        } else {
            (
                self.view(bytemuck::cast_slice(flat), ELEMENT_ARRAY_BUFFER),
                UNSIGNED_INT,
            )
        };
        self.accessors.push(json!({
            "bufferView": view,
            "componentType": kind,
            "count": flat.len(),
            "type": "SCALAR",
        }));
        self.accessors.len() - 1
    }

    /// One glTF mesh of one triangle primitive.
    fn mesh(&mut self, m: &Mesh) -> Value {
        let mut attributes = Map::new();
        attributes.insert("POSITION".into(), json!(self.vec3(&m.positions, true)));
        if !m.normals.is_empty() {
            attributes.insert("NORMAL".into(), json!(self.vec3(&m.normals, false)));
        }
        if !m.uvs.is_empty() {
            let uv: Vec<f32> = m.uvs.iter().flat_map(|t: &Vec2| t.to_array()).collect();
            attributes.insert(
                "TEXCOORD_0".into(),
                json!(self.floats(&uv, 2, "VEC2", false)),
            );
        }
        if !m.tangents.is_empty() {
            let t: Vec<f32> = m
                .tangents
                .iter()
                .flat_map(|t: &Vec4| t.to_array())
                .collect();
            attributes.insert("TANGENT".into(), json!(self.floats(&t, 4, "VEC4", false)));
        }
        json!({
            "name": m.name,
            "primitives": [{
                "attributes": attributes,
                "indices": self.indices(&m.indices),
                "material": m.material,
            }],
        })
    }
}

/// A smooth unit UV sphere at the origin in `material`.
fn unit_sphere(material: u32) -> Mesh {
    let (pos, dirs, indices) =
        crate::scene::spheres::uv_sphere(DVec3::ZERO, 1.0, 2 * SPHERE_RINGS, SPHERE_RINGS);
    Mesh {
        name: "sphere".into(),
        positions: pos.iter().map(|p| p.as_vec3()).collect(),
        normals: dirs.iter().map(|d| d.as_vec3()).collect(),
        uvs: Vec::new(),
        tangents: Vec::new(),
        indices,
        material,
    }
}

/// The rotation of a glTF camera or light node, which looks down its local −Z with +Y up,
/// that looks along `forward` with `up` (orthogonalised).
fn facing(forward: Vec3, up: Vec3) -> Quat {
    let back = -forward.normalize();
    let right = up
        .cross(back)
        .try_normalize()
        .unwrap_or_else(|| back.any_orthonormal_vector());
    Quat::from_mat3(&Mat3::from_cols(right, back.cross(right), back)).normalize()
}

/// A `KHR_lights_punctual` light and the node that places it (light number `index`): the
/// loader's photometric reading inverted (W/sr and W/m² × 683).
fn punctual(l: &Light, index: usize) -> (Value, Value) {
    let colour = |c: Vec3| {
        let peak = c.max_element().max(0.0);
        let rgb = if peak > 0.0 { c / peak } else { Vec3::ONE };
        (rgb.to_array(), peak * LUMENS_PER_WATT)
    };
    let node = |position: Vec3, direction: Option<Vec3>| {
        let mut n = json!({
            "name": format!("light {index}"),
            "translation": position.to_array(),
            "extensions": {"KHR_lights_punctual": {"light": index}},
        });
        if let Some(d) = direction {
            n["rotation"] = json!(Quat::from_rotation_arc(Vec3::NEG_Z, d.normalize()).to_array());
        }
        n
    };
    match *l {
        Light::Point {
            position,
            intensity,
        } => {
            let (color, intensity) = colour(intensity);
            (
                node(position, None),
                json!({"type": "point", "color": color, "intensity": intensity}),
            )
        }
        Light::Spot(s) => {
            let (color, intensity) = colour(s.intensity);
            (
                node(s.position, Some(s.direction)),
                json!({"type": "spot", "color": color, "intensity": intensity,
                       "spot": {"innerConeAngle": s.inner, "outerConeAngle": s.outer}}),
            )
        }
        Light::Directional {
            direction,
            irradiance,
        } => {
            let (color, intensity) = colour(irradiance);
            (
                node(Vec3::ZERO, Some(direction)),
                json!({"type": "directional", "color": color, "intensity": intensity}),
            )
        }
    }
}

/// A glTF material that the loader maps back onto `m`'s model; extensions it needs go to
/// `used`. The GGX treatment, which glTF cannot say, is `extras.snell_ggx` (Blender imports
/// extras as custom properties; the Cycles script sets the Principled distribution from it).
fn material(m: &Material, used: &mut Vec<&'static str>) -> Result<Value> {
    if !m.textures.is_empty() {
        return Err(Error::Other(format!(
            "glTF export: material '{}' has textures, which the export does not write",
            m.name
        )));
    }
    let mut ext = Map::new();
    let mut ext_use = |name: &'static str, v: Value| {
        used.push(name);
        ext.insert(name.into(), v);
    };
    let specular = |ext_use: &mut dyn FnMut(&'static str, Value), f: f32, c: Vec3| {
        ext_use(
            "KHR_materials_specular",
            json!({"specularFactor": f, "specularColorFactor": c.to_array()}),
        )
    };
    let glass = |ext_use: &mut dyn FnMut(&'static str, Value), ior: f32| {
        ext_use(
            "KHR_materials_transmission",
            json!({"transmissionFactor": 1.0}),
        );
        ext_use("KHR_materials_ior", json!({"ior": ior}));
    };
    // (base colour, metallic, roughness, coat, GGX treatment)
    let (base, metallic, roughness, coat, ggx) = match m.bsdf {
        Bsdf::Diffuse { albedo } => {
            specular(&mut ext_use, 0.0, Vec3::ONE);
            (albedo, 0.0, 1.0, Coat::NONE, None)
        }
        Bsdf::Mirror { color } => (color, 1.0, 0.0, Coat::NONE, None),
        Bsdf::Dielectric { ior, tint } => {
            glass(&mut ext_use, ior);
            (tint, 0.0, 0.0, Coat::NONE, None)
        }
        Bsdf::RoughDielectric(g) => {
            glass(&mut ext_use, g.ior);
            (g.tint, 0.0, g.roughness, Coat::NONE, Some(g.ggx))
        }
        Bsdf::Conductor(c) => (c.f0, 1.0, c.roughness, c.coat, Some(c.ggx)),
        Bsdf::Layered(l) => {
            specular(&mut ext_use, l.specular, l.specular_color);
            ext_use("KHR_materials_ior", json!({"ior": l.ior}));
            (l.base, 0.0, l.roughness, l.coat, Some(l.ggx))
        }
    };
    if coat.is_some() {
        ext_use(
            "KHR_materials_clearcoat",
            json!({"clearcoatFactor": coat.weight, "clearcoatRoughnessFactor": coat.roughness}),
        );
    }
    if m.is_emissive() {
        let peak = m.emission.max_element();
        ext_use(
            "KHR_materials_emissive_strength",
            json!({"emissiveStrength": peak}),
        );
    }
    if m.absorption != Vec3::ZERO {
        // σ = −ln(attenuationColor) / attenuationDistance, at a distance of 1.
        let colour = (-m.absorption).exp();
        ext_use(
            "KHR_materials_volume",
            json!({"attenuationColor": colour.to_array(), "attenuationDistance": 1.0}),
        );
    }
    let alpha = match m.alpha {
        Alpha::Opaque | Alpha::Light => 1.0,
        Alpha::Mask { factor, .. } | Alpha::Blend { factor } => factor,
    };
    let mut out = json!({
        "name": m.name,
        "doubleSided": m.double_sided,
        "pbrMetallicRoughness": {
            "baseColorFactor": [base.x, base.y, base.z, alpha],
            "metallicFactor": metallic,
            "roughnessFactor": roughness,
        },
    });
    if m.is_emissive() {
        out["emissiveFactor"] = json!((m.emission / m.emission.max_element()).to_array());
    }
    match m.alpha {
        Alpha::Mask { cutoff, .. } => {
            out["alphaMode"] = json!("MASK");
            out["alphaCutoff"] = json!(cutoff);
        }
        Alpha::Blend { .. } => out["alphaMode"] = json!("BLEND"),
        Alpha::Opaque | Alpha::Light => {}
    }
    let mut extras = Map::new();
    if let Some(g) = ggx {
        extras.insert("snell_ggx".into(), json!(g.name()));
    }
    if m.alpha == Alpha::Light {
        extras.insert("snell_light".into(), json!(1));
    }
    if !extras.is_empty() {
        out["extras"] = Value::Object(extras);
    }
    if !ext.is_empty() {
        out["extensions"] = Value::Object(ext);
    }
    Ok(out)
}

/// The world for `extras.snell_world`: `{"color": [r, g, b]}`, `{"map": FILE, "strength": S,
/// "rotation_degrees": R}` as Blender's Background strength and Mapping Z rotation (the
/// Blender add-on's reading of a world, inverted), or `{}` for black. Writes the map's image
/// (its texels without the strength) to [`ENV_FILE`] in `dir`.
fn world(scene: &Scene, dir: &Path) -> Result<Value> {
    Ok(match &scene.environment {
        Environment::Constant(c) if c.max_element() > 0.0 => json!({"color": c.to_array()}),
        Environment::Constant(_) => json!({}),
        Environment::Map(m) => {
            let strength = if m.strength > 0.0 { m.strength } else { 1.0 };
            let path = dir.join(ENV_FILE);
            let w = m.width as usize;
            atomic_write(&path, |tmp| {
                exr::prelude::write_rgb_file(tmp, w, m.height as usize, |x, y| {
                    let t = m.texels[y * w + x] / strength;
                    (t.x, t.y, t.z)
                })
                .map_err(|e| Error::Other(format!("{}: {e}", tmp.display())))
            })?;
            json!({
                "map": ENV_FILE,
                "strength": strength,
                "rotation_degrees": m.rotation.to_degrees(),
            })
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{self, SetupOptions};
    use crate::scene::{LoadOptions, Material};

    /// The built-in room, written and read back with snell's own glTF loader, has the same
    /// materials, lights, camera and geometry.
    #[test]
    fn a_written_room_loads_back_as_the_same_scene() {
        let scene = crate::scene::load(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("models/room.gltf"),
            &LoadOptions::default(),
        )
        .unwrap();
        let setup = render::resolve(
            scene,
            &SetupOptions {
                width: Some(64),
                height: Some(64),
                ..Default::default()
            },
        )
        .unwrap();
        let dir = std::env::temp_dir().join(format!("snell-gltf-export-{}", std::process::id()));
        let path = export(&setup, &dir).unwrap();
        let back = crate::scene::load(&path, &LoadOptions::default()).unwrap();
        let a = &setup.scene;
        let models = |s: &Scene| s.materials.iter().map(|m| m.bsdf).collect::<Vec<_>>();
        assert_eq!(models(&back), models(a));
        let emission = |s: &Scene| {
            s.materials
                .iter()
                .map(|m: &Material| m.emission)
                .collect::<Vec<_>>()
        };
        for (x, y) in emission(&back).iter().zip(emission(a)) {
            assert!((*x - y).abs().max_element() <= 1e-6 * y.max_element().max(1.0));
        }
        assert_eq!(back.lights.len(), a.lights.len());
        for (x, y) in back.lights.iter().zip(&a.lights) {
            let (
                Light::Point {
                    position: p,
                    intensity: i,
                },
                Light::Point {
                    position: q,
                    intensity: j,
                },
            ) = (x, y)
            else {
                panic!("{x:?} against {y:?}");
            };
            assert!(
                (*p - *q).length() < 1e-5 && (*i - *j).abs().max_element() < 1e-4 * j.max_element()
            );
        }
        assert_eq!(back.spheres.len(), a.spheres.len());
        for (x, y) in back.spheres.iter().zip(&a.spheres) {
            assert!(
                (x.center - y.center).length() < 1e-4 && (x.radius / y.radius - 1.0).abs() < 1e-3
            );
            assert_eq!(x.material, y.material);
        }
        assert_eq!(back.world_triangle_count(), a.world_triangle_count());
        let cam = back.cameras.first().unwrap();
        assert!((cam.position - setup.camera.position).length() < 1e-5);
        assert!(cam.forward.dot(setup.camera.forward) > 1.0 - 1e-6);
        assert!(cam.up.dot(setup.camera.up) > 1.0 - 1e-6);
        assert!((cam.yfov - setup.camera.yfov).abs() < 1e-6);
        std::fs::remove_dir_all(&dir).ok();
    }
}
