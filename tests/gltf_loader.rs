//! Integration tests of the glTF 2.0 loader (`snell::scene::gltf`), on small assets built in
//! memory with serde_json, plus the Khronos sample models under `../shared/scenes`.

use std::path::{Path, PathBuf};

use glam::{DVec3, Vec3};
use serde_json::{json, Value};
use snell::scene::gltf::{load, load_from_memory};
use snell::scene::{
    spheres, Bsdf, GgxMode, Light, LightUnits, LoadOptions, Material, Mesh, Metal, NonMetal, Scene,
    SpotLight,
};

#[path = "support/scratch.rs"]
mod scratch;

const FLOAT: u32 = 5126;
const U8: u32 = 5121;
const U16: u32 = 5123;
const U32: u32 = 5125;

/// A glTF asset under construction: the JSON root and one binary buffer.
struct Asset {
    root: Value,
    bin: Vec<u8>,
}

impl Asset {
    fn new() -> Self {
        Asset {
            root: json!({
                "asset": {"version": "2.0", "generator": "snell tests"},
                "scenes": [{"nodes": []}],
                "scene": 0,
                "nodes": [], "meshes": [], "accessors": [], "bufferViews": [], "materials": [],
            }),
            bin: Vec::new(),
        }
    }

    fn push(&mut self, array: &str, value: Value) -> usize {
        let a = self.root[array]
            .as_array_mut()
            .expect("array in test asset");
        a.push(value);
        a.len() - 1
    }

    /// Appends bytes as a new buffer view (4-byte aligned) and returns its index.
    fn view(&mut self, bytes: &[u8], stride: Option<usize>) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        let mut v = json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len()});
        if let Some(s) = stride {
            v["byteStride"] = json!(s);
        }
        self.push("bufferViews", v)
    }

    fn accessor(&mut self, view: usize, comp: u32, count: usize, ty: &str) -> usize {
        self.push(
            "accessors",
            json!({"bufferView": view, "componentType": comp, "count": count, "type": ty}),
        )
    }

    fn vec3s(&mut self, v: &[[f32; 3]], with_bounds: bool) -> usize {
        let bytes: Vec<u8> = v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, None);
        let a = self.accessor(view, FLOAT, v.len(), "VEC3");
        if with_bounds {
            let mut lo = [f32::INFINITY; 3];
            let mut hi = [f32::NEG_INFINITY; 3];
            for p in v {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            if v.iter().flatten().all(|x| x.is_finite()) {
                self.root["accessors"][a]["min"] = json!(lo);
                self.root["accessors"][a]["max"] = json!(hi);
            } else {
                self.root["accessors"][a]["min"] = json!([0, 0, 0]);
                self.root["accessors"][a]["max"] = json!([0, 0, 0]);
            }
        }
        a
    }

    fn positions(&mut self, v: &[[f32; 3]]) -> usize {
        self.vec3s(v, true)
    }

    fn normals(&mut self, v: &[[f32; 3]]) -> usize {
        self.vec3s(v, false)
    }

    fn uvs(&mut self, v: &[[f32; 2]]) -> usize {
        let bytes: Vec<u8> = v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, None);
        self.accessor(view, FLOAT, v.len(), "VEC2")
    }

    fn indices(&mut self, idx: &[u32], comp: u32) -> usize {
        let bytes: Vec<u8> = match comp {
            U8 => idx.iter().map(|&i| i as u8).collect(),
            U16 => idx.iter().flat_map(|&i| (i as u16).to_le_bytes()).collect(),
            _ => idx.iter().flat_map(|&i| i.to_le_bytes()).collect(),
        };
        let view = self.view(&bytes, None);
        self.accessor(view, comp, idx.len(), "SCALAR")
    }

    fn material(&mut self, m: Value) -> usize {
        self.push("materials", m)
    }

    /// A unit quad in the local XY plane facing +Z, u16 indices, with normals and UVs.
    fn quad_mesh(&mut self, material: Option<usize>) -> usize {
        let pos = self.positions(&QUAD);
        let nrm = self.normals(&[[0.0, 0.0, 1.0]; 4]);
        let uv = self.uvs(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        let ind = self.indices(&QUAD_TRIS, U16);
        let mut prim = json!({
            "attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv},
            "indices": ind,
        });
        if let Some(m) = material {
            prim["material"] = json!(m);
        }
        self.push("meshes", json!({"primitives": [prim]}))
    }

    /// Adds a node; with `root`, also lists it in scene 0.
    fn node(&mut self, node: Value, root: bool) -> usize {
        let i = self.push("nodes", node);
        if root {
            self.root["scenes"][0]["nodes"]
                .as_array_mut()
                .expect("scene nodes")
                .push(json!(i));
        }
        i
    }

    fn with_buffer_uri(&self, uri: Option<String>) -> Value {
        let mut root = self.root.clone();
        let mut buffer = json!({"byteLength": self.bin.len()});
        if let Some(uri) = uri {
            buffer["uri"] = json!(uri);
        }
        root["buffers"] = json!([buffer]);
        root
    }

    /// `.gltf` JSON referring to an external `test.bin`.
    fn gltf(&self) -> Vec<u8> {
        serde_json::to_vec_pretty(&self.with_buffer_uri(Some("test.bin".into())))
            .expect("serialise")
    }

    /// `.gltf` JSON with the buffer embedded as a base64 data URI.
    fn gltf_embedded(&self) -> Vec<u8> {
        let uri = format!("data:application/octet-stream;base64,{}", base64(&self.bin));
        serde_json::to_vec(&self.with_buffer_uri(Some(uri))).expect("serialise")
    }

    /// The same asset as a `.glb`.
    fn glb(&self) -> Vec<u8> {
        let mut json = serde_json::to_vec(&self.with_buffer_uri(None)).expect("serialise");
        while !json.len().is_multiple_of(4) {
            json.push(b' ');
        }
        let mut bin = self.bin.clone();
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let total = 12 + 8 + json.len() + 8 + bin.len();
        let mut out = Vec::new();
        out.extend_from_slice(b"glTF");
        out.extend(2u32.to_le_bytes());
        out.extend((total as u32).to_le_bytes());
        out.extend((json.len() as u32).to_le_bytes());
        out.extend(b"JSON");
        out.extend(&json);
        out.extend((bin.len() as u32).to_le_bytes());
        out.extend(b"BIN\0");
        out.extend(&bin);
        out
    }

    fn load_with(&self, opts: &LoadOptions) -> snell::Result<Scene> {
        let bin = self.bin.clone();
        let resources =
            move |uri: &str| -> Option<Vec<u8>> { (uri == "test.bin").then(|| bin.clone()) };
        load_from_memory("test.gltf", &self.gltf(), &resources, opts)
    }

    fn load(&self) -> snell::Result<Scene> {
        self.load_with(&LoadOptions::default())
    }
}

const QUAD: [[f32; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 0.0],
];
const QUAD_TRIS: [u32; 6] = [0, 1, 2, 0, 2, 3];

fn no_resources(_: &str) -> Option<Vec<u8>> {
    None
}

/// A 1×1 RGB PNG, base64-encoded.
const ONE_PIXEL_PNG: &str =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP438AAAAQBAYDFKhhdAAAAAElFTkSuQmCC";

#[path = "support/images.rs"]
#[allow(dead_code)]
mod images;
use images::base64;

/// World position of a scene point (the builder re-centres on `world_offset`).
fn world(scene: &Scene, p: Vec3) -> DVec3 {
    p.as_dvec3() + scene.world_offset
}

fn assert_near(a: DVec3, b: DVec3, what: &str) {
    assert!((a - b).length() < 1e-4, "{what}: got {a}, expected {b}");
}

fn mesh<'s>(scene: &'s Scene, name: &str) -> &'s Mesh {
    scene
        .meshes
        .iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("no mesh named {name}: {:?}", names(scene)))
}

fn names(scene: &Scene) -> Vec<&str> {
    scene.meshes.iter().map(|m| m.name.as_str()).collect()
}

fn material_of<'s>(scene: &'s Scene, node: &str) -> &'s Material {
    &scene.materials[mesh(scene, node).material as usize]
}

fn err_text(r: snell::Result<Scene>) -> String {
    match r {
        Ok(_) => panic!("expected an error, the file loaded"),
        Err(e) => {
            assert!(e.is_bad_input(), "not reported as bad input: {e}");
            e.to_string()
        }
    }
}

fn has_warning(scene: &Scene, needle: &str) -> bool {
    scene.warnings.iter().any(|w| w.contains(needle))
}

fn vclose(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < 1e-6
}

// ---------------------------------------------------------------------------------------------

#[test]
fn nested_trs_and_matrix_nodes_compose() {
    let mut a = Asset::new();
    let pos = a.positions(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    let m = a.push(
        "meshes",
        json!({"primitives": [{"attributes": {"POSITION": pos}}]}),
    );
    let grandchild = a.node(
        json!({"name": "tri", "mesh": m, "translation": [0, 1, 0]}),
        false,
    );
    // Column-major translation by (1, 0, 0).
    let child = a.node(
        json!({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 1,0,0,1], "children": [grandchild]}),
        false,
    );
    let h = std::f32::consts::FRAC_1_SQRT_2;
    a.node(
        json!({
            "translation": [10, 0, 0],
            "rotation": [0, h, 0, h],   // +90° about Y: (x, y, z) → (z, y, −x)
            "scale": [2, 2, 2],
            "children": [child],
        }),
        true,
    );
    let scene = a.load().expect("loads");
    let tri = mesh(&scene, "tri");
    let expect = [
        DVec3::new(10.0, 2.0, -2.0),
        DVec3::new(10.0, 2.0, -4.0),
        DVec3::new(10.0, 4.0, -2.0),
    ];
    for (p, e) in tri.positions.iter().zip(expect) {
        assert_near(world(&scene, *p), e, "vertex");
    }
    assert_eq!(tri.indices, vec![[0, 1, 2]]);
}

#[test]
fn far_node_translations_keep_f64_precision() {
    // 1e5 from the origin f32 steps by 1/128: these two round 0.0078 apart, not 0.004.
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    a.node(
        json!({"name": "a", "mesh": m, "translation": [100000.119, 0, 0]}),
        true,
    );
    let child = a.node(
        json!({"name": "b", "mesh": m, "translation": [0.004, 2, 0]}),
        false,
    );
    a.node(
        json!({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 100000.119,0,-0.3,1], "children": [child]}),
        true,
    );
    // The two nodes share their mesh: they are instances, placed in f32 after re-centring.
    let scene = a.load().expect("loads");
    assert_eq!((scene.instances.len(), scene.prototypes.len()), (2, 1));
    let scene = scene.baked();
    let pa = world(&scene, mesh(&scene, "a").positions[0]);
    let pb = world(&scene, mesh(&scene, "b").positions[0]);
    assert!((pa.x - 100000.119).abs() < 1e-5, "{pa}");
    assert!(
        (pb - pa - DVec3::new(0.004, 2.0, -0.3)).length() < 1e-5,
        "{}",
        pb - pa
    );
}

#[test]
fn every_index_type_and_no_indices() {
    let mut a = Asset::new();
    for (k, comp) in [Some(U8), Some(U16), Some(U32), None]
        .into_iter()
        .enumerate()
    {
        let prim = match comp {
            Some(c) => {
                let pos = a.positions(&QUAD);
                let ind = a.indices(&QUAD_TRIS, c);
                json!({"attributes": {"POSITION": pos}, "indices": ind})
            }
            None => {
                let v: Vec<[f32; 3]> = QUAD_TRIS.iter().map(|&i| QUAD[i as usize]).collect();
                let pos = a.positions(&v);
                json!({"attributes": {"POSITION": pos}})
            }
        };
        let m = a.push("meshes", json!({"primitives": [prim]}));
        a.node(
            json!({"name": format!("q{k}"), "mesh": m, "translation": [2.0 * k as f32, 0, 0]}),
            true,
        );
    }
    let scene = a.load().expect("loads");
    assert_eq!(scene.meshes.len(), 4);
    for k in 0..4 {
        let q = mesh(&scene, &format!("q{k}"));
        assert_eq!(q.indices.len(), 2, "q{k}");
        let corner = |t: usize, c: usize| world(&scene, q.positions[q.indices[t][c] as usize]);
        let off = DVec3::new(2.0 * k as f64, 0.0, 0.0);
        assert_near(
            corner(0, 1),
            off + DVec3::new(1.0, 0.0, 0.0),
            "tri 0 corner 1",
        );
        assert_near(
            corner(1, 2),
            off + DVec3::new(0.0, 1.0, 0.0),
            "tri 1 corner 2",
        );
    }
}

#[test]
fn missing_normals_are_left_empty_with_one_counted_warning() {
    let mut a = Asset::new();
    for k in 0..2 {
        let pos = a.positions(&QUAD);
        let ind = a.indices(&QUAD_TRIS, U16);
        let m = a.push(
            "meshes",
            json!({"primitives": [{"attributes": {"POSITION": pos}, "indices": ind}]}),
        );
        a.node(
            json!({"name": format!("n{k}"), "mesh": m, "translation": [k, 0, 0]}),
            true,
        );
    }
    let with = a.quad_mesh(None);
    a.node(json!({"name": "with", "mesh": with}), true);
    let scene = a.load().expect("loads");
    assert!(mesh(&scene, "n0").normals.is_empty());
    assert!(mesh(&scene, "n1").normals.is_empty());
    assert_eq!(mesh(&scene, "with").normals.len(), 4);
    assert_eq!(mesh(&scene, "with").uvs.len(), 4);
    let w: Vec<_> = scene
        .warnings
        .iter()
        .filter(|w| w.contains("without NORMAL"))
        .collect();
    assert_eq!(w.len(), 1, "{:?}", scene.warnings);
    assert!(w[0].starts_with("2 "), "{}", w[0]);
}

#[test]
fn raw_uvs_are_kept() {
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    a.node(json!({"name": "q", "mesh": m}), true);
    let scene = a.load().expect("loads");
    let q = mesh(&scene, "q");
    assert_eq!(q.uvs[1].to_array(), [1.0, 0.0]);
    assert_eq!(q.uvs[3].to_array(), [0.0, 1.0]);
}

#[test]
fn a_mesh_reused_by_two_nodes_gives_two_instances() {
    let mut a = Asset::new();
    let mat = a.material(json!({"name": "red", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 0, 0, 1], "metallicFactor": 0}}));
    let m = a.quad_mesh(Some(mat));
    a.node(json!({"name": "a", "mesh": m}), true);
    a.node(
        json!({"name": "b", "mesh": m, "translation": [0, 0, -3]}),
        true,
    );
    let scene = a.load().expect("loads");
    // One mesh in object space, placed twice: no copy.
    assert_eq!(scene.meshes.len(), 0);
    assert_eq!(scene.prototypes.len(), 1);
    assert_eq!(scene.instances.len(), 2);
    assert_eq!(
        (scene.triangle_count(), scene.seen_triangle_count()),
        (2, 4)
    );
    assert_eq!(scene.materials.len(), 1, "the material is converted once");
    let scene = scene.baked();
    let (ma, mb) = (mesh(&scene, "a"), mesh(&scene, "b"));
    assert_eq!(ma.material, mb.material);
    for (pa, pb) in ma.positions.iter().zip(&mb.positions) {
        assert_near(
            world(&scene, *pb) - world(&scene, *pa),
            DVec3::new(0.0, 0.0, -3.0),
            "instance offset",
        );
    }
}

/// `EXT_mesh_gpu_instancing` (which Blender's exporter can write): each placement is an
/// instance of the node's mesh, under the node's transform, with the rotation read from a
/// normalized short accessor.
#[test]
fn gpu_instancing_places_one_mesh_many_times() {
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    let t = a.vec3s(&[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 3.0, 0.0]], false);
    let s = a.vec3s(&[[1.0, 1.0, 1.0], [2.0, 2.0, 2.0], [1.0, 1.0, 1.0]], false);
    // A quarter turn about z for the third, as normalized i16 (32767 = 1).
    let h = (32767.0 * std::f64::consts::FRAC_1_SQRT_2).round() as i16;
    let q: Vec<i16> = vec![0, 0, 0, 32767, 0, 0, 0, 32767, 0, 0, h, h];
    let bytes: Vec<u8> = q.iter().flat_map(|v| v.to_le_bytes()).collect();
    let view = a.view(&bytes, None);
    let r = a.accessor(view, 5122, 3, "VEC4");
    a.root["accessors"][r]["normalized"] = json!(true);
    a.root["extensionsUsed"] = json!(["EXT_mesh_gpu_instancing"]);
    a.node(
        json!({"name": "grass", "mesh": m, "translation": [0, 0, -5],
               "extensions": {"EXT_mesh_gpu_instancing": {"attributes":
                   {"TRANSLATION": t, "ROTATION": r, "SCALE": s}}}}),
        true,
    );
    let scene = a.load().expect("loads");
    assert!(
        !has_warning(&scene, "EXT_mesh_gpu_instancing"),
        "{:?}",
        scene.warnings
    );
    assert_eq!((scene.prototypes.len(), scene.instances.len()), (1, 3));
    let names: Vec<&str> = scene.instances.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(names, ["grass/0", "grass/1", "grass/2"]);
    let scene = scene.baked();
    let p = |name: &str, k: usize| world(&scene, mesh(&scene, name).positions[k]);
    let q0 = mesh(&scene, "grass/0").positions.clone();
    // Placement 1 is twice the size, 2 along x; placement 2 is turned a quarter about z.
    for k in 0..q0.len() {
        let base = p("grass/0", k);
        let local = base - DVec3::new(0.0, 0.0, -5.0);
        assert_near(
            p("grass/1", k),
            DVec3::new(0.0, 0.0, -5.0) + local * 2.0 + DVec3::X * 2.0,
            "scaled",
        );
        let turned = DVec3::new(-local.y, local.x, local.z);
        let got = p("grass/2", k) - DVec3::new(0.0, 3.0, -5.0);
        assert!((got - turned).length() < 1e-4, "{got} vs {turned}");
    }
}

/// Bad `EXT_mesh_gpu_instancing` data is a located error, not a panic.
#[test]
fn gpu_instancing_errors_name_the_attribute() {
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    let t = a.vec3s(&[[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]], false);
    let s = a.vec3s(&[[1.0, 1.0, 1.0]], false);
    a.node(
        json!({"mesh": m, "extensions": {"EXT_mesh_gpu_instancing": {"attributes":
                   {"TRANSLATION": t, "SCALE": s}}}}),
        true,
    );
    let e = err_text(a.load());
    assert!(
        e.contains("EXT_mesh_gpu_instancing") && e.contains("different counts"),
        "{e}"
    );
    a.root["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] =
        json!({"TRANSLATION": 99});
    let e = err_text(a.load());
    assert!(
        e.contains("attributes.TRANSLATION") && e.contains("does not exist"),
        "{e}"
    );
}

#[test]
fn multi_primitive_meshes_keep_one_material_per_primitive() {
    let mut a = Asset::new();
    let m0 = a.material(json!({"name": "m0", "pbrMetallicRoughness": {"metallicFactor": 0}}));
    let m1 = a.material(json!({"name": "m1"}));
    let p0 = a.positions(&QUAD);
    let i0 = a.indices(&QUAD_TRIS, U16);
    let p1 = a.positions(&[[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0]]);
    let mesh_i = a.push(
        "meshes",
        json!({"name": "two", "primitives": [
            {"attributes": {"POSITION": p0}, "indices": i0, "material": m0},
            {"attributes": {"POSITION": p1}, "material": m1},
        ]}),
    );
    a.node(json!({"name": "n", "mesh": mesh_i}), true);
    let scene = a.load().expect("loads");
    assert_eq!(scene.meshes.len(), 2);
    // Both are named after the node (the object a Cryptomatte matte selects), one per material.
    assert!(scene.meshes.iter().all(|m| m.name == "n"));
    let mut names: Vec<&str> = scene
        .meshes
        .iter()
        .map(|m| scene.materials[m.material as usize].name.as_str())
        .collect();
    names.sort();
    assert_eq!(names, ["m0", "m1"]);
}

#[test]
fn perspective_cameras_with_names_yfov_and_aspect() {
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    a.node(json!({"mesh": m}), true);
    a.root["cameras"] = json!([
        {"name": "main", "type": "perspective",
         "perspective": {"yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1}},
        {"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}},
        {"type": "perspective", "perspective": {"yfov": 0.4, "znear": 0.1}},
        {"type": "orthographic",
         "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}},
    ]);
    a.node(json!({"camera": 0, "translation": [0, 0, 5]}), true);
    a.node(json!({"camera": 1, "name": "cam node"}), true);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    // −90° about X: looks down −Y.
    a.node(
        json!({"camera": 2, "rotation": [-h, 0, 0, h], "translation": [0, 4, 0]}),
        true,
    );
    a.node(json!({"camera": 3}), true);
    let scene = a.load().expect("loads");
    assert_eq!(scene.cameras.len(), 3, "orthographic is skipped");
    let c = &scene.cameras[0];
    assert_eq!(c.name, "main");
    assert!((c.yfov - 0.7).abs() < 1e-6);
    assert_eq!(c.aspect, Some(1.5));
    assert_near(
        world(&scene, c.position),
        DVec3::new(0.0, 0.0, 5.0),
        "camera position",
    );
    assert!(vclose(c.forward, Vec3::NEG_Z), "{}", c.forward);
    assert!(vclose(c.up, Vec3::Y), "{}", c.up);
    assert_eq!(scene.cameras[1].name, "cam node");
    assert_eq!(scene.cameras[1].aspect, None);
    assert_eq!(scene.cameras[2].name, "camera 2");
    assert!((scene.cameras[2].forward - Vec3::NEG_Y).length() < 1e-5);
    assert!(has_warning(&scene, "orthographic"), "{:?}", scene.warnings);
}

#[test]
fn bad_yfov_is_an_error() {
    for yfov in [0.0, -0.1, 3.2] {
        let mut a = Asset::new();
        let m = a.quad_mesh(None);
        a.node(json!({"mesh": m}), true);
        a.root["cameras"] =
            json!([{"type": "perspective", "perspective": {"yfov": yfov, "znear": 0.1}}]);
        a.node(json!({"camera": 0}), true);
        let e = err_text(a.load());
        assert!(e.contains("cameras[0].perspective.yfov"), "{e}");
        assert!(e.contains("test.gltf"), "{e}");
    }
}

fn lights_asset() -> Asset {
    let mut a = Asset::new();
    let m = a.quad_mesh(None);
    a.node(json!({"mesh": m}), true);
    a.root["extensionsUsed"] = json!(["KHR_lights_punctual"]);
    a.root["extensionsRequired"] = json!(["KHR_lights_punctual"]);
    a.root["extensions"] = json!({"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1.0, 0.5, 0.25], "intensity": 683.0},
        {"type": "spot", "intensity": 1366.0, "range": 10.0,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}},
        {"type": "spot", "intensity": 683.0, "spot": {}},
        {"type": "directional", "intensity": 683.0, "color": [0.5, 1.0, 1.0]},
    ]}});
    let h = std::f32::consts::FRAC_1_SQRT_2;
    a.node(
        json!({"translation": [1, 2, 3],
        "extensions": {"KHR_lights_punctual": {"light": 0}}}),
        true,
    );
    a.node(
        json!({"translation": [0, 5, 0], "rotation": [-h, 0, 0, h],
        "extensions": {"KHR_lights_punctual": {"light": 1}}}),
        true,
    );
    a.node(
        json!({"extensions": {"KHR_lights_punctual": {"light": 2}}}),
        true,
    );
    a.node(
        json!({"rotation": [-h, 0, 0, h],
        "extensions": {"KHR_lights_punctual": {"light": 3}}}),
        true,
    );
    a
}

#[test]
fn punctual_lights_in_photometric_units() {
    let scene = lights_asset().load().expect("loads");
    assert_eq!(scene.lights.len(), 4);
    match scene.lights[0] {
        Light::Point {
            position,
            intensity,
        } => {
            assert_near(world(&scene, position), DVec3::new(1.0, 2.0, 3.0), "point");
            assert!(vclose(intensity, Vec3::new(1.0, 0.5, 0.25)), "{intensity}");
        }
        ref l => panic!("expected a point light, got {l:?}"),
    }
    match scene.lights[1] {
        Light::Spot(SpotLight {
            position,
            direction,
            intensity,
            inner,
            outer,
        }) => {
            assert_near(world(&scene, position), DVec3::new(0.0, 5.0, 0.0), "spot");
            assert!((direction - Vec3::NEG_Y).length() < 1e-5, "{direction}");
            assert!(vclose(intensity, Vec3::splat(2.0)), "{intensity}");
            assert_eq!((inner, outer), (0.2, 0.5));
        }
        ref l => panic!("expected a spot light, got {l:?}"),
    }
    match scene.lights[2] {
        Light::Spot(SpotLight {
            direction,
            inner,
            outer,
            ..
        }) => {
            assert!((direction - Vec3::NEG_Z).length() < 1e-6);
            assert_eq!(inner, 0.0);
            assert!((outer - std::f32::consts::FRAC_PI_4).abs() < 1e-6);
        }
        ref l => panic!("expected a spot light, got {l:?}"),
    }
    match scene.lights[3] {
        Light::Directional {
            direction,
            irradiance,
        } => {
            assert!((direction - Vec3::NEG_Y).length() < 1e-5, "{direction}");
            assert!(vclose(irradiance, Vec3::new(0.5, 1.0, 1.0)), "{irradiance}");
        }
        ref l => panic!("expected a directional light, got {l:?}"),
    }
    assert!(has_warning(&scene, "range"), "{:?}", scene.warnings);
}

#[test]
fn punctual_lights_in_radiometric_units() {
    let opts = LoadOptions {
        light_units: LightUnits::Radiometric,
        ..LoadOptions::default()
    };
    let scene = lights_asset().load_with(&opts).expect("loads");
    match scene.lights[0] {
        Light::Point { intensity, .. } => {
            assert!(
                vclose(intensity, Vec3::new(683.0, 341.5, 170.75)),
                "{intensity}"
            )
        }
        ref l => panic!("{l:?}"),
    }
    match scene.lights[3] {
        Light::Directional { irradiance, .. } => {
            assert!(
                vclose(irradiance, Vec3::new(341.5, 683.0, 683.0)),
                "{irradiance}"
            )
        }
        ref l => panic!("{l:?}"),
    }
}

#[test]
fn material_mapping() {
    let mut a = Asset::new();
    a.root["extensionsUsed"] = json!([
        "KHR_materials_transmission",
        "KHR_materials_ior",
        "KHR_materials_emissive_strength",
        "KHR_materials_specular",
        "KHR_materials_volume"
    ]);
    // Accepted when required, although the gltf crate itself refuses the last two.
    a.root["extensionsRequired"] = json!([
        "KHR_materials_transmission",
        "KHR_materials_specular",
        "KHR_materials_volume"
    ]);
    // A real 1×1 PNG: images are decoded at load time even though textures are not rendered yet.
    a.root["images"] = json!([{"uri": format!("data:image/png;base64,{ONE_PIXEL_PNG}")}]);
    a.root["textures"] = json!([{"source": 0}]);
    let mats = [
        (
            "diffuse",
            json!({"pbrMetallicRoughness": {
            "baseColorFactor": [0.2, 0.4, 0.6, 1.0], "metallicFactor": 0.0},
            "extensions": {"KHR_materials_specular": {"specularFactor": 0.0}}}),
        ),
        (
            "semi",
            json!({"pbrMetallicRoughness": {"metallicFactor": 0.3}}),
        ),
        (
            "mirror",
            json!({"pbrMetallicRoughness": {
            "baseColorFactor": [0.9, 0.8, 0.7, 1.0], "roughnessFactor": 0.0}}),
        ),
        (
            "rough mirror",
            json!({"pbrMetallicRoughness": {"roughnessFactor": 0.4}}),
        ),
        (
            "glass",
            json!({"pbrMetallicRoughness": {"roughnessFactor": 0.0},
            "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0}}}),
        ),
        (
            "water",
            json!({"pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.9, 1.0, 1.0], "roughnessFactor": 0.0},
            "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0},
                           "KHR_materials_ior": {"ior": 1.33},
                           "KHR_materials_volume": {"thicknessFactor": 1.0}}}),
        ),
        (
            "lamp",
            json!({"pbrMetallicRoughness": {"metallicFactor": 0.0},
            "emissiveFactor": [1.0, 0.5, 0.0], "doubleSided": true,
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 10.0}}}),
        ),
        (
            "textured",
            json!({"pbrMetallicRoughness": {"metallicFactor": 0.0,
            "baseColorFactor": [0.5, 0.5, 0.5, 1.0], "baseColorTexture": {"index": 0}}}),
        ),
    ];
    for (k, (name, mut m)) in mats.into_iter().enumerate() {
        m["name"] = json!(name);
        let mi = a.material(m);
        let mesh_i = a.quad_mesh(Some(mi));
        a.node(
            json!({"name": name, "mesh": mesh_i, "translation": [2 * k, 0, 0]}),
            true,
        );
    }
    let plain = a.quad_mesh(None);
    a.node(
        json!({"name": "plain", "mesh": plain, "translation": [0, 3, 0]}),
        true,
    );
    let plain2 = a.quad_mesh(None);
    a.node(
        json!({"name": "plain2", "mesh": plain2, "translation": [0, 5, 0]}),
        true,
    );
    let scene = a.load().expect("loads");

    let notes = |n: &str| material_of(&scene, n).notes.join(" | ");
    let d = material_of(&scene, "diffuse");
    assert_eq!(
        d.bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::new(0.2, 0.4, 0.6)
        }
    );
    assert!(!d.double_sided);
    assert!(!d.is_emissive());
    assert!(
        notes("diffuse").contains("specularFactor 0"),
        "{}",
        notes("diffuse")
    );

    assert!(matches!(
        material_of(&scene, "semi").bsdf,
        Bsdf::Layered(..)
    ));
    assert!(notes("semi").contains("metallic 0.30 below 0.5: rendered as a non-metal"));

    assert_eq!(
        material_of(&scene, "mirror").bsdf,
        Bsdf::Mirror {
            color: Vec3::new(0.9, 0.8, 0.7)
        }
    );
    assert!(
        material_of(&scene, "mirror").notes.is_empty(),
        "{}",
        notes("mirror")
    );
    assert_eq!(
        material_of(&scene, "rough mirror").bsdf,
        Bsdf::Conductor(Metal {
            f0: Vec3::ONE,
            roughness: 0.4,
            ggx: GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    assert!(
        material_of(&scene, "rough mirror").notes.is_empty(),
        "{}",
        notes("rough mirror")
    );

    assert_eq!(
        material_of(&scene, "glass").bsdf,
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE
        }
    );
    assert_eq!(
        material_of(&scene, "water").bsdf,
        Bsdf::Dielectric {
            ior: 1.33,
            tint: Vec3::new(0.8, 0.9, 1.0)
        }
    );

    let lamp = material_of(&scene, "lamp");
    assert!(
        vclose(lamp.emission, Vec3::new(10.0, 5.0, 0.0)),
        "{}",
        lamp.emission
    );
    assert!(lamp.double_sided);

    // Textured: mapped per hit from the factors; untextured, the default specular layer
    // (F0 0.04, roughness 1) over the base.
    let textured = material_of(&scene, "textured");
    assert!(textured.textures.base_color.is_some());
    assert!(textured.pbr.is_some());
    assert_eq!(
        textured.bsdf,
        Bsdf::Layered(NonMetal {
            base: Vec3::splat(0.5),
            ior: 1.5,
            specular: 1.0,
            specular_color: Vec3::ONE,
            roughness: 1.0,
            ggx: GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    assert!(
        !has_warning(&scene, "baseColorTexture"),
        "textures are supported: {:?}",
        scene.warnings
    );

    let grey = material_of(&scene, "plain");
    assert_eq!(grey.name, Material::default_grey().name);
    assert_eq!(grey.bsdf, Material::default_grey().bsdf);
    assert_eq!(
        mesh(&scene, "plain").material,
        mesh(&scene, "plain2").material,
        "one default material"
    );
}

/// `extras.snell_light` (what the Blender add-on writes on an area light's emitter) makes the
/// material a light's surface; on a material that emits nothing it warns.
#[test]
fn extras_snell_light_makes_a_light_surface() {
    let mut a = Asset::new();
    a.root["materials"] = json!([
        {"name": "panel", "emissiveFactor": [1.0, 0.9, 0.8], "extras": {"snell_light": true}},
        {"name": "dark", "extras": {"snell_light": 1}},
        {"name": "plain", "emissiveFactor": [1.0, 1.0, 1.0], "extras": {"snell_light": false}},
    ]);
    for (i, name) in ["panel", "dark", "plain"].into_iter().enumerate() {
        let m = a.quad_mesh(Some(i));
        a.node(json!({"name": name, "mesh": m}), true);
    }
    let scene = a.load().unwrap();
    assert_eq!(
        material_of(&scene, "panel").alpha,
        snell::scene::Alpha::Light
    );
    assert_eq!(
        material_of(&scene, "dark").alpha,
        snell::scene::Alpha::Light
    );
    assert_eq!(
        material_of(&scene, "plain").alpha,
        snell::scene::Alpha::Opaque
    );
    assert!(has_warning(&scene, "does not emit"), "{:?}", scene.warnings);
}

#[test]
fn extras_sphere_tag_makes_an_analytic_sphere() {
    let mut a = Asset::new();
    let (p, n, t) = spheres::uv_sphere(DVec3::ZERO, 1.0, 24, 12);
    let f =
        |v: &Vec<DVec3>| -> Vec<[f32; 3]> { v.iter().map(|x| x.as_vec3().to_array()).collect() };
    let pos = a.positions(&f(&p));
    let nrm = a.normals(&f(&n));
    let flat: Vec<u32> = t.iter().flatten().copied().collect();
    let ind = a.indices(&flat, U32);
    let m = a.push(
        "meshes",
        json!({"primitives": [
        {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": ind}]}),
    );
    for (k, tag) in [json!(1), json!(true), json!("1"), json!(2.5)]
        .into_iter()
        .enumerate()
    {
        a.node(
            json!({"name": format!("s{k}"), "mesh": m, "translation": [3 * k, 0, 0],
                   "scale": [2, 2, 2], "extras": {"sphere": tag}}),
            true,
        );
    }
    a.node(
        json!({"name": "untagged", "mesh": m, "translation": [0, 5, 0], "extras": {"sphere": 0}}),
        true,
    );
    a.node(
        json!({"name": "other extras", "mesh": m, "translation": [0, 9, 0], "extras": [1, 2]}),
        true,
    );
    let opts = LoadOptions {
        auto_spheres: false,
        ..LoadOptions::default()
    };
    let scene = a.load_with(&opts).expect("loads");
    assert_eq!(scene.spheres.len(), 4, "{:?}", names(&scene));
    for (k, s) in scene.spheres.iter().enumerate() {
        assert_eq!(s.name, format!("s{k}"));
        assert!((s.radius - 2.0).abs() < 1e-3, "radius {}", s.radius);
        assert_near(
            world(&scene, s.center),
            DVec3::new(3.0 * k as f64, 0.0, 0.0),
            "centre",
        );
    }
    // The untagged nodes share the mesh: instances of it.
    assert_eq!((scene.meshes.len(), scene.instances.len()), (0, 2));
    // With detection on, the untagged ones become spheres too.
    let scene = a.load().expect("loads");
    assert_eq!(scene.spheres.len(), 6);
}

fn simple_asset() -> Asset {
    let mut a = Asset::new();
    let mat = a.material(json!({"pbrMetallicRoughness": {"metallicFactor": 0}}));
    let m = a.quad_mesh(Some(mat));
    a.node(
        json!({"name": "q", "mesh": m, "translation": [1, 2, 3]}),
        true,
    );
    a
}

#[test]
fn glb_and_data_uri_variants_load_the_same_scene() {
    let a = simple_asset();
    let reference = a.load().expect("external .bin loads");
    let glb = load_from_memory("test.glb", &a.glb(), &no_resources, &LoadOptions::default())
        .expect("glb loads");
    let embedded = load_from_memory(
        "test.gltf",
        &a.gltf_embedded(),
        &no_resources,
        &LoadOptions::default(),
    )
    .expect("data URI loads");
    for s in [&glb, &embedded] {
        assert_eq!(s.meshes.len(), 1);
        assert_eq!(s.meshes[0].indices, reference.meshes[0].indices);
        for (p, q) in s.meshes[0]
            .positions
            .iter()
            .zip(&reference.meshes[0].positions)
        {
            assert_near(world(s, *p), world(&reference, *q), "vertex");
        }
    }
}

#[test]
fn load_reads_the_bin_next_to_the_file_and_names_a_missing_one() {
    let dir = temp_dir("external");
    let a = simple_asset();
    std::fs::write(dir.join("scene.gltf"), a.gltf()).expect("write");
    std::fs::write(dir.join("test.bin"), &a.bin).expect("write");
    let scene = load(&dir.join("scene.gltf"), &LoadOptions::default()).expect("loads");
    assert_eq!(scene.triangle_count(), 2);
    assert!(scene.source.ends_with("scene.gltf"));
    std::fs::remove_file(dir.join("test.bin")).expect("remove");
    let e = err_text(load(&dir.join("scene.gltf"), &LoadOptions::default()));
    assert!(
        e.contains("scene.gltf") && e.contains("buffers[0]") && e.contains("test.bin"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

fn temp_dir(tag: &str) -> PathBuf {
    scratch::fresh(&format!("snell-gltf-{tag}"))
}

#[test]
fn unsupported_required_extension_is_an_error() {
    let mut a = simple_asset();
    a.root["extensionsUsed"] = json!(["KHR_lights_punctual", "KHR_draco_mesh_compression"]);
    a.root["extensionsRequired"] = json!(["KHR_lights_punctual", "KHR_draco_mesh_compression"]);
    let e = err_text(a.load());
    assert!(
        e.contains("extensionsRequired[1]") && e.contains("KHR_draco_mesh_compression"),
        "{e}"
    );
}

#[test]
fn used_but_unsupported_extension_is_a_warning() {
    let mut a = simple_asset();
    a.root["extensionsUsed"] = json!(["KHR_materials_sheen"]);
    let scene = a.load().expect("loads");
    assert!(
        has_warning(&scene, "KHR_materials_sheen"),
        "{:?}",
        scene.warnings
    );
}

#[test]
fn node_cycles_and_shared_children_are_errors() {
    let mut a = simple_asset();
    a.node(json!({"name": "x", "children": [2]}), false); // node 1
    a.node(json!({"name": "y", "children": [1]}), false); // node 2
    let e = err_text(a.load());
    assert!(e.contains("cycle"), "{e}");

    let mut a = simple_asset();
    a.node(json!({"children": [0]}), true); // node 1 adopts the root node 0
    let e = err_text(a.load());
    assert!(
        e.contains("scenes[0].nodes[0]") && e.contains("child of node 1"),
        "{e}"
    );

    let mut a = simple_asset();
    let leaf = a.node(json!({}), false); // node 1
    a.node(json!({"children": [leaf]}), true);
    a.node(json!({"children": [leaf]}), true);
    let e = err_text(a.load());
    assert!(e.contains("two parents"), "{e}");

    let mut a = simple_asset();
    a.root["nodes"][0]["children"] = json!([0]);
    let e = err_text(a.load());
    assert!(e.contains("nodes[0]") && e.contains("cycle"), "{e}");
}

#[test]
fn truncated_and_invalid_json_are_errors() {
    let a = simple_asset();
    let bytes = a.gltf();
    let half = &bytes[..bytes.len() / 2];
    let e = load_from_memory("cut.gltf", half, &no_resources, &LoadOptions::default())
        .map(|_| ())
        .expect_err("truncated JSON");
    let e = e.to_string();
    assert!(
        e.starts_with("cut.gltf: JSON:") && e.contains("line"),
        "{e}"
    );
    for bad in [
        &b""[..],
        b"{",
        b"[1, 2]",
        b"{\"asset\": {\"version\": \"1.0\"}}",
        b"\x00\x01garbage",
    ] {
        let r = load_from_memory("bad.gltf", bad, &no_resources, &LoadOptions::default());
        let e = err_text(r);
        assert!(e.starts_with("bad.gltf: "), "{e}");
    }
}

#[test]
fn bad_glb_containers_are_errors() {
    let glb = simple_asset().glb();
    let opts = LoadOptions::default();
    // Truncated file: the header length exceeds the data.
    let e = err_text(load_from_memory(
        "t.glb",
        &glb[..glb.len() - 8],
        &no_resources,
        &opts,
    ));
    assert!(e.contains("GLB header") && e.contains("truncated"), "{e}");
    // Chunk length beyond the end.
    let mut bad = glb.clone();
    bad[12..16].copy_from_slice(&100_000u32.to_le_bytes());
    let e = err_text(load_from_memory("t.glb", &bad, &no_resources, &opts));
    assert!(e.contains("GLB chunk 0"), "{e}");
    // Version 1.
    let mut bad = glb.clone();
    bad[4..8].copy_from_slice(&1u32.to_le_bytes());
    let e = err_text(load_from_memory("t.glb", &bad, &no_resources, &opts));
    assert!(e.contains("version"), "{e}");
    // Header length smaller than the header itself.
    let mut bad = glb.clone();
    bad[8..12].copy_from_slice(&3u32.to_le_bytes());
    err_text(load_from_memory("t.glb", &bad, &no_resources, &opts));
    // Only the magic.
    err_text(load_from_memory("t.glb", b"glTF", &no_resources, &opts));
    // No BIN chunk although buffer 0 needs it.
    let json_len = u32::from_le_bytes([glb[12], glb[13], glb[14], glb[15]]) as usize;
    let mut no_bin = glb[..20 + json_len].to_vec();
    let total = no_bin.len() as u32;
    no_bin[8..12].copy_from_slice(&total.to_le_bytes());
    let e = err_text(load_from_memory("t.glb", &no_bin, &no_resources, &opts));
    assert!(e.contains("buffers[0]"), "{e}");
}

#[test]
fn short_buffers_and_accessors_outside_their_view_are_errors() {
    // The .bin is shorter than byteLength.
    let a = simple_asset();
    let short = a.bin[..a.bin.len() - 4].to_vec();
    let res = move |_: &str| Some(short.clone());
    let e = err_text(load_from_memory(
        "s.gltf",
        &a.gltf(),
        &res,
        &LoadOptions::default(),
    ));
    assert!(e.contains("buffers[0]") && e.contains("truncated"), "{e}");

    // An accessor whose count runs past its buffer view.
    let mut a = simple_asset();
    a.root["accessors"][0]["count"] = json!(5);
    let e = err_text(a.load());
    assert!(
        e.contains("accessor 0") && e.contains("buffer view 0"),
        "{e}"
    );

    // A buffer view past the end of its buffer.
    let mut a = simple_asset();
    a.root["bufferViews"][1]["byteLength"] = json!(100_000);
    let e = err_text(a.load());
    assert!(e.contains("bufferViews[1]"), "{e}");

    // A huge count (would be gigabytes) is refused before allocating.
    let mut a = simple_asset();
    a.root["accessors"][0]["count"] = json!(4_000_000_000u64);
    err_text(a.load());

    // A stride smaller than the element.
    let mut a = simple_asset();
    a.root["bufferViews"][0]["byteStride"] = json!(4);
    let e = err_text(a.load());
    assert!(e.contains("byteStride"), "{e}");
}

#[test]
fn index_out_of_range_is_an_error() {
    let mut a = Asset::new();
    let pos = a.positions(&QUAD);
    let ind = a.indices(&[0, 1, 2, 0, 2, 7], U8);
    let m = a.push(
        "meshes",
        json!({"name": "bad", "primitives": [
        {"attributes": {"POSITION": pos}, "indices": ind}]}),
    );
    a.node(json!({"mesh": m}), true);
    let e = err_text(a.load());
    assert!(
        e.contains("meshes[0].primitives[0].indices")
            && e.contains("accessor 1")
            && e.contains("index 7")
            && e.contains("'bad'"),
        "{e}"
    );
}

#[test]
fn non_finite_positions_and_normals_are_errors() {
    let mut a = Asset::new();
    let pos = a.positions(&[[0.0, 0.0, 0.0], [1.0, f32::NAN, 0.0], [0.0, 1.0, 0.0]]);
    let m = a.push(
        "meshes",
        json!({"primitives": [{"attributes": {"POSITION": pos}}]}),
    );
    a.node(json!({"mesh": m}), true);
    let e = err_text(a.load());
    assert!(
        e.contains("POSITION") && e.contains("accessor 0") && e.contains("position 1"),
        "{e}"
    );

    let mut a = Asset::new();
    let pos = a.positions(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
    let nrm = a.normals(&[[0.0, 0.0, 1.0], [0.0, 0.0, f32::INFINITY], [0.0, 0.0, 1.0]]);
    let m = a.push(
        "meshes",
        json!({"primitives": [
        {"attributes": {"POSITION": pos, "NORMAL": nrm}}]}),
    );
    a.node(json!({"mesh": m}), true);
    let e = err_text(a.load());
    assert!(e.contains("NORMAL") && e.contains("accessor 1"), "{e}");
}

#[test]
fn lines_and_points_are_skipped_strips_and_fans_converted() {
    let mut a = Asset::new();
    let pos = a.positions(&QUAD);
    let strip = a.indices(&[0, 1, 3, 2], U16);
    let fan = a.indices(&[0, 1, 2, 3], U16);
    let m = a.push(
        "meshes",
        json!({"primitives": [
            {"attributes": {"POSITION": pos}, "indices": strip, "mode": 5},
            {"attributes": {"POSITION": pos}, "indices": fan, "mode": 6},
            {"attributes": {"POSITION": pos}, "mode": 1},
            {"attributes": {"POSITION": pos}, "mode": 0},
        ]}),
    );
    a.node(json!({"name": "n", "mesh": m}), true);
    let scene = a.load().expect("loads");
    assert_eq!(scene.meshes.len(), 2);
    for m in &scene.meshes {
        assert_eq!(m.indices.len(), 2);
        // Both triangles face +Z like the quad (counter-clockwise seen from +Z).
        for t in &m.indices {
            let [p0, p1, p2] = t.map(|i| m.positions[i as usize]);
            assert!((p1 - p0).cross(p2 - p0).z > 0.0, "winding of {t:?}");
        }
    }
    assert!(
        has_warning(&scene, "2 point/line primitive(s) skipped"),
        "{:?}",
        scene.warnings
    );
}

#[test]
fn sparse_accessors_patch_their_base() {
    let mut a = simple_asset();
    // Move vertex 2 of the quad to z = 1 through a sparse substitution.
    let idx_view = a.view(&2u16.to_le_bytes(), None);
    let val: Vec<u8> = [1.0f32, 1.0, 1.0]
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    let val_view = a.view(&val, None);
    a.root["accessors"][0]["sparse"] = json!({"count": 1,
        "indices": {"bufferView": idx_view, "componentType": U16},
        "values": {"bufferView": val_view}});
    let scene = a.load().expect("loads");
    let q = mesh(&scene, "q");
    assert_near(
        world(&scene, q.positions[2]),
        DVec3::new(2.0, 3.0, 4.0),
        "patched vertex",
    );
    assert_near(
        world(&scene, q.positions[1]),
        DVec3::new(2.0, 2.0, 3.0),
        "kept vertex",
    );
}

#[test]
fn scene_selection() {
    let mut a = simple_asset();
    let m = a.quad_mesh(None);
    let other = a.node(json!({"name": "other", "mesh": m}), false);
    a.root["scenes"] = json!([{"nodes": [0]}, {"nodes": [other]}]);
    a.root["scene"] = json!(1);
    let scene = a.load().expect("loads");
    assert_eq!(names(&scene), vec!["other"]);
    let pick = |i| LoadOptions {
        scene_index: Some(i),
        ..LoadOptions::default()
    };
    assert_eq!(names(&a.load_with(&pick(0)).expect("loads")), vec!["q"]);
    let e = err_text(a.load_with(&pick(5)));
    assert!(e.contains("scene 5") && e.contains("2 scene"), "{e}");
}

#[test]
fn validation_errors_name_the_json_path() {
    let mut a = simple_asset();
    a.root["meshes"][0]["primitives"][0]["material"] = json!(9);
    let e = err_text(a.load());
    assert!(e.contains("meshes[0].primitives[0].material"), "{e}");

    let mut a = simple_asset();
    a.root["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = json!(99);
    let e = err_text(a.load());
    assert!(e.contains("POSITION"), "{e}");

    let mut a = simple_asset();
    a.root["nodes"][0]["mesh"] = json!(7);
    let e = err_text(a.load());
    assert!(e.contains("nodes[0].mesh"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// Khronos sample models

fn shared(rel: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/scenes")
        .join(rel);
    assert!(p.exists(), "sample model missing: {}", p.display());
    p
}

#[test]
fn khronos_box_in_all_three_containers() {
    let mut counts = Vec::new();
    for rel in [
        "gltf-Box/glTF/Box.gltf",
        "gltf-Box/glTF-Binary/Box.glb",
        "gltf-Box/glTF-Embedded/Box.gltf",
    ] {
        let scene =
            load(&shared(rel), &LoadOptions::default()).unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert_eq!(scene.meshes.len(), 1, "{rel}");
        assert_eq!(scene.triangle_count(), 12, "{rel}");
        assert_eq!(scene.meshes[0].normals.len(), 24, "{rel}");
        let (lo, hi) = scene.bounds().expect("bounds");
        assert!(
            ((hi - lo) - Vec3::ONE).abs().max_element() < 1e-5,
            "{rel}: {lo} {hi}"
        );
        assert_eq!(scene.materials.len(), 1);
        assert!(matches!(scene.materials[0].bsdf, Bsdf::Layered(..)));
        counts.push(scene.triangle_count());
    }
    assert_eq!(counts, vec![12, 12, 12]);
}

#[test]
fn khronos_simple_meshes_reuse_one_mesh() {
    let scene = load(
        &shared("gltf-SimpleMeshes/glTF/SimpleMeshes.gltf"),
        &LoadOptions::default(),
    )
    .expect("loads");
    assert_eq!((scene.prototypes.len(), scene.instances.len()), (1, 2));
    assert_eq!(scene.triangle_count(), 1);
    let scene = scene.baked();
    assert_eq!(scene.meshes.len(), 2);
    assert_eq!(scene.triangle_count(), 2);
    let a = world(&scene, scene.meshes[0].positions[0]);
    let b = world(&scene, scene.meshes[1].positions[0]);
    assert_near(b - a, DVec3::new(1.0, 0.0, 0.0), "second instance");
}

// ---------------------------------------------------------------------------------------------
// Robustness: deterministic mutations of valid assets must give Ok or a located error, never
// a panic (a smoke test; `cargo fuzz` goes further).

struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Every number and object slot of a JSON tree, as JSON pointers.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            out.push(at.clone());
            for (k, x) in m {
                pointers(x, format!("{at}/{k}"), out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                pointers(x, format!("{at}/{i}"), out);
            }
        }
        _ => out.push(at),
    }
}

fn rich_asset() -> Asset {
    let mut a = lights_asset();
    let mat = a.material(json!({"pbrMetallicRoughness": {"metallicFactor": 0.2},
        "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1.0}}}));
    let m = a.quad_mesh(Some(mat));
    a.node(json!({"name": "child", "mesh": m}), false);
    a.node(
        json!({"children": [a.root["nodes"].as_array().map_or(0, |n| n.len() - 1)],
        "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}),
        true,
    );
    a.root["cameras"] =
        json!([{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}]);
    a.node(json!({"camera": 0}), true);
    let idx_view = a.view(&1u16.to_le_bytes(), None);
    let val_view = a.view(&[0u8; 12], None);
    a.root["accessors"][0]["sparse"] = json!({"count": 1,
        "indices": {"bufferView": idx_view, "componentType": U16},
        "values": {"bufferView": val_view}});
    a
}

#[test]
fn mutated_assets_never_panic() {
    let base = rich_asset();
    base.load().expect("the unmutated asset loads");
    let opts = LoadOptions::default();
    // SNELL_FUZZ_ROUNDS / SNELL_FUZZ_SEED widen the search when run by hand.
    let env = |k: &str, d: u64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let rounds = env("SNELL_FUZZ_ROUNDS", 1500) as usize;
    let mut rng = XorShift(env("SNELL_FUZZ_SEED", 0x9E37_79B9_7F4A_7C15) | 1);
    let mut slots = Vec::new();
    pointers(&base.root, String::new(), &mut slots);
    slots.retain(|s| !s.is_empty()); // the root itself must stay an object for the helper
    let weird = [
        json!(-1),
        json!(0),
        json!(1),
        json!(2),
        json!(3),
        json!(7),
        json!(255),
        json!(65535),
        json!(4_294_967_295u64),
        json!(1e30),
        json!(-1e30),
        json!(0.5),
        json!("x"),
        json!(null),
        json!([]),
        json!({}),
        json!([0, 0]),
    ];
    for round in 0..rounds {
        let mut a = Asset {
            root: base.root.clone(),
            bin: base.bin.clone(),
        };
        for _ in 0..1 + rng.below(3) {
            let slot = &slots[rng.below(slots.len())];
            if let Some(v) = a.root.pointer_mut(slot) {
                *v = weird[rng.below(weird.len())].clone();
            }
        }
        if round % 3 == 0 && !a.bin.is_empty() {
            let k = rng.below(a.bin.len());
            a.bin[k] = rng.next() as u8;
        }
        let r = std::panic::catch_unwind(|| {
            let _ = a.load_with(&opts);
            let glb = a.glb();
            let _ = load_from_memory("m.glb", &glb, &no_resources, &opts);
        });
        assert!(
            r.is_ok(),
            "panic in round {round}: {}",
            serde_json::to_string(&a.root).unwrap_or_default()
        );
    }
    // Byte-level damage to the GLB container and its JSON.
    let glb = base.glb();
    for round in 0..rounds {
        let mut g = glb.clone();
        for _ in 0..1 + rng.below(4) {
            let k = rng.below(g.len());
            g[k] = rng.next() as u8;
        }
        if round % 5 == 0 {
            g.truncate(rng.below(g.len()));
        }
        let r = std::panic::catch_unwind(|| {
            let _ = load_from_memory("m.glb", &g, &no_resources, &opts);
        });
        assert!(r.is_ok(), "panic in byte round {round}");
    }
}

#[test]
fn every_shared_gltf_sample_loads() {
    for rel in [
        "gltf-BoxTextured/glTF/BoxTextured.gltf",
        "gltf-BoxTextured/glTF-Binary/BoxTextured.glb",
        "gltf-Cameras/glTF/Cameras.gltf",
        "gltf-Cameras/glTF-Embedded/Cameras.gltf",
        "gltf-ClearCoatTest/ClearCoatTest.gltf",
        "gltf-Duck/glTF/Duck.gltf",
        "gltf-Duck/glTF-Binary/Duck.glb",
        "gltf-Suzanne/glTF/Suzanne.gltf",
        "gltf-TextureTransformTest/TextureTransformTest.gltf",
        "gltf-TransmissionTest/TransmissionTest.glb",
        "gltf-WaterBottle/WaterBottle.gltf",
    ] {
        let scene =
            load(&shared(rel), &LoadOptions::default()).unwrap_or_else(|e| panic!("{rel}: {e}"));
        eprintln!(
            "{rel}: {} meshes, {} triangles, {} spheres, {} materials, {} cameras; warnings: {:?}",
            scene.meshes.len(),
            scene.triangle_count(),
            scene.spheres.len(),
            scene.materials.len(),
            scene.cameras.len(),
            scene.warnings
        );
        assert!(
            scene.triangle_count() > 0 || !scene.spheres.is_empty(),
            "{rel}"
        );
    }
}

#[test]
fn missing_corrupt_and_unsupported_images() {
    let with_image = |uri: &str, res: Option<Vec<u8>>| {
        let mut a = simple_asset();
        a.root["images"] = json!([{ "uri": uri }]);
        a.root["textures"] = json!([{ "source": 0 }]);
        let uri = uri.to_string();
        let bin = a.bin.clone();
        let resources = move |u: &str| {
            if u == uri {
                res.clone()
            } else {
                (u == "test.bin").then(|| bin.clone())
            }
        };
        load_from_memory("img.gltf", &a.gltf(), &resources, &LoadOptions::default())
    };
    let e = err_text(with_image("gone.png", None));
    assert!(
        e.contains("img.gltf: images[0]") && e.contains("gone.png"),
        "{e}"
    );
    let e = err_text(with_image(
        "bad.png",
        Some(b"\x89PNG\r\n\x1a\n\0\0".to_vec()),
    ));
    assert!(e.contains("images[0]") && e.contains("unreadable"), "{e}");
    let e = err_text(with_image("text.jpg", Some(b"hello".to_vec())));
    assert!(e.contains("images[0]"), "{e}");
    let s = with_image("old.tga", Some(vec![0u8; 64])).expect("an unsupported format is a warning");
    assert!(has_warning(&s, "images[0]"), "{:?}", s.warnings);
}
