//! Writes the built-in scenes into `models/` (or the directory given as the first argument):
//! `room.gltf`/`room.bin` (the default scene, point light), `room-emissive.gltf`/`.bin` (lit by
//! an emissive ceiling quad), `room.obj`/`room.mtl` (the point-light room as OBJ), and
//! `room-sky.gltf`/`.bin` (the room without its ceiling) with `sky.hdr`, the sky that lights
//! it.
//!
//! `cargo run --example gen_models` — the output is byte-identical on every run. The geometry
//! is described in `models/README.md`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use glam::{DVec3, Vec3};
use serde_json::{json, Value};
use snell::export::gltf::Buffers;
use snell::scene::spheres::uv_sphere;

/// One triangle mesh with per-vertex normals, in f32 as the files store it.
struct Geometry {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    indices: Vec<[u32; 3]>,
}

/// The quad `corner`, `corner + u`, `corner + u + v`, `corner + v`, facing `u × v`, with a flat
/// normal.
fn quad(corner: [f64; 3], u: [f64; 3], v: [f64; 3]) -> Geometry {
    let (c, u, v) = (DVec3::from(corner), DVec3::from(u), DVec3::from(v));
    let n = u.cross(v).normalize().as_vec3();
    Geometry {
        positions: [c, c + u, c + u + v, c + v]
            .iter()
            .map(|p| p.as_vec3())
            .collect(),
        normals: vec![n; 4],
        indices: vec![[0, 1, 2], [0, 2, 3]],
    }
}

/// A smooth UV sphere, 64 segments × 32 rings, with radial normals.
fn sphere(centre: DVec3, radius: f64) -> Geometry {
    let (p, n, indices) = uv_sphere(centre, radius, 64, 32);
    Geometry {
        positions: p.iter().map(|q| q.as_vec3()).collect(),
        normals: n.iter().map(|q| q.as_vec3()).collect(),
        indices,
    }
}

const SPHERE_RADIUS: f64 = 0.35;
const MIRROR_CENTRE: [f64; 3] = [-0.45, 0.35, -0.3];
const GLASS_CENTRE: [f64; 3] = [0.45, 0.35, 0.25];
const LIGHT_POSITION: [f64; 3] = [0.0, 1.8, 0.0];
/// Radiant intensity of the point light [W/sr].
const LIGHT_W_PER_SR: f64 = 2.0;
/// glTF lights are photometric: 683 lm/W.
const LUMENS_PER_WATT: f64 = 683.0;
const CAMERA_POSITION: [f64; 3] = [0.0, 1.0, 3.4];
const FOV_DEG: f64 = 40.0;
const EMITTER_SIZE: f64 = 0.5;
const EMITTER_Y: f64 = 1.999;
const EMITTER_STRENGTH: f64 = 15.0;
/// `sky.hdr`: size, the direction towards the sun (snell's Y-up world: above, from the front
/// left of the open room), its angular radius and the irradiance it gives a surface facing it.
const SKY_WIDTH: u32 = 512;
const SKY_HEIGHT: u32 = 256;
const SUN_TOWARDS: [f32; 3] = [-0.5, 0.75, 0.45];
const SUN_RADIUS_DEG: f32 = 1.5;
const SUN_IRRADIANCE: f32 = 3.0;

/// How a variant of the room is lit.
#[derive(Clone, Copy, PartialEq)]
enum Lighting {
    /// `room`: the point light.
    Point,
    /// `room-emissive`: the emissive quad under the ceiling.
    Emissive,
    /// `room-sky`: no ceiling and no light in the file; `--env sky.hdr` lights it.
    Sky,
}

/// The five walls of the 2 m room (floor y = 0, ceiling y = 2, x and z from −1 to 1, open
/// towards +z), each facing into the room: (name, material, geometry).
fn walls() -> Vec<(&'static str, &'static str, Geometry)> {
    vec![
        (
            "floor",
            "white",
            quad([-1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [2.0, 0.0, 0.0]),
        ),
        (
            "ceiling",
            "white",
            quad([-1.0, 2.0, -1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0]),
        ),
        (
            "back_wall",
            "white",
            quad([-1.0, 0.0, -1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]),
        ),
        (
            "left_wall",
            "red",
            quad([-1.0, 0.0, -1.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]),
        ),
        (
            "right_wall",
            "green",
            quad([1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0]),
        ),
    ]
}

/// The emissive ceiling quad of `room-emissive`, facing down.
fn emitter() -> Geometry {
    let h = EMITTER_SIZE / 2.0;
    quad(
        [-h, EMITTER_Y, -h],
        [EMITTER_SIZE, 0.0, 0.0],
        [0.0, 0.0, EMITTER_SIZE],
    )
}

// ---------------------------------------------------------------------------------------------
// glTF
// ---------------------------------------------------------------------------------------------

/// The attributes and indices of one primitive of `g`.
fn primitive(buffers: &mut Buffers, g: &Geometry, material: usize) -> Value {
    let position = buffers.vec3(&g.positions, true);
    let normal = buffers.vec3(&g.normals, false);
    let indices = buffers.indices(&g.indices);
    json!({
        "attributes": { "POSITION": position, "NORMAL": normal },
        "indices": indices,
        "material": material,
    })
}

/// A `pbrMetallicRoughness` material, double-sided.
fn material(name: &str, base: [f64; 3], metallic: f64, roughness: f64) -> Value {
    json!({
        "name": name,
        "doubleSided": true,
        "pbrMetallicRoughness": {
            "baseColorFactor": [base[0], base[1], base[2], 1.0],
            "metallicFactor": metallic,
            "roughnessFactor": roughness,
        },
    })
}

/// The glTF JSON and binary buffer of the room variant lit by `lighting`. `bin_name` is the
/// buffer's URI.
fn room_gltf(lighting: Lighting, bin_name: &str) -> (String, Vec<u8>) {
    let mut materials = vec![
        material("white", [0.75; 3], 0.0, 1.0),
        material("red", [0.63, 0.065, 0.05], 0.0, 1.0),
        material("green", [0.14, 0.45, 0.091], 0.0, 1.0),
        material("mirror", [0.95; 3], 1.0, 0.0),
        material("glass", [1.0; 3], 0.0, 0.0),
    ];
    materials[4]["extensions"] = json!({
        "KHR_materials_transmission": { "transmissionFactor": 1.0 },
        "KHR_materials_ior": { "ior": 1.5 },
    });
    // Pure Lambertian walls: without specularFactor 0 glTF puts a dielectric layer on them
    // (which snell folds into the albedo), and the OBJ room's Kd would no longer match.
    for m in &mut materials[..3] {
        m["extensions"] = json!({ "KHR_materials_specular": { "specularFactor": 0.0 } });
    }
    let material_index = |name: &str, mats: &[Value]| {
        mats.iter()
            .position(|m| m["name"] == name)
            .expect("material defined above")
    };

    let mut buffers = Buffers::default();
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    for (name, mat, g) in walls() {
        if lighting == Lighting::Sky && name == "ceiling" {
            continue;
        }
        let prim = primitive(&mut buffers, &g, material_index(mat, &materials));
        meshes.push(json!({ "name": name, "primitives": [prim] }));
        nodes.push(json!({ "name": name, "mesh": meshes.len() - 1 }));
    }

    // One sphere at the origin; both sphere meshes share its accessors, each with its own
    // material, and their nodes place them.
    let ball = sphere(DVec3::ZERO, SPHERE_RADIUS);
    let shared = primitive(&mut buffers, &ball, 0);
    for (name, mat, centre) in [
        ("mirror_sphere", "mirror", MIRROR_CENTRE),
        ("glass_sphere", "glass", GLASS_CENTRE),
    ] {
        let mut prim = shared.clone();
        prim["material"] = json!(material_index(mat, &materials));
        meshes.push(json!({ "name": name, "primitives": [prim] }));
        nodes.push(json!({
            "name": name,
            "mesh": meshes.len() - 1,
            "translation": centre,
            "extras": { "sphere": 1 },
        }));
    }

    let mut extensions_used = vec![
        "KHR_materials_ior",
        "KHR_materials_specular",
        "KHR_materials_transmission",
    ];
    let mut root = json!({});
    if lighting == Lighting::Emissive {
        let mut light = material("light", [0.0; 3], 0.0, 1.0);
        light["emissiveFactor"] = json!([1.0, 1.0, 1.0]);
        // One-sided: the quad lights the room below it, not the ceiling just above it (a
        // double-sided emitter would emit from its back too).
        light["doubleSided"] = json!(false);
        light["extensions"] = json!({
            "KHR_materials_emissive_strength": { "emissiveStrength": EMITTER_STRENGTH },
            "KHR_materials_specular": { "specularFactor": 0.0 },
        });
        materials.push(light);
        let prim = primitive(&mut buffers, &emitter(), materials.len() - 1);
        meshes.push(json!({ "name": "light", "primitives": [prim] }));
        nodes.push(json!({ "name": "light", "mesh": meshes.len() - 1 }));
        extensions_used.push("KHR_materials_emissive_strength");
    } else if lighting == Lighting::Point {
        root["extensions"] = json!({
            "KHR_lights_punctual": { "lights": [{
                "name": "point",
                "type": "point",
                "color": [1.0, 1.0, 1.0],
                "intensity": LIGHT_W_PER_SR * LUMENS_PER_WATT,
            }] },
        });
        nodes.push(json!({
            "name": "Light",
            "translation": LIGHT_POSITION,
            "extensions": { "KHR_lights_punctual": { "light": 0 } },
        }));
        extensions_used.push("KHR_lights_punctual");
        root["extensionsRequired"] = json!(["KHR_lights_punctual"]);
    }
    extensions_used.sort_unstable();

    // Looking from +z at (0, 1, 0) straight down its local −Z: no rotation needed.
    nodes.push(json!({ "name": "Camera", "camera": 0, "translation": CAMERA_POSITION }));

    root["asset"] = json!({ "version": "2.0", "generator": "snell examples/gen_models.rs" });
    root["extensionsUsed"] = json!(extensions_used);
    root["scene"] = json!(0);
    root["scenes"] = json!([{ "name": "room", "nodes": (0..nodes.len()).collect::<Vec<_>>() }]);
    root["nodes"] = json!(nodes);
    root["meshes"] = json!(meshes);
    root["materials"] = json!(materials);
    root["cameras"] = json!([{
        "name": "Camera",
        "type": "perspective",
        "perspective": { "yfov": FOV_DEG.to_radians(), "aspectRatio": 1.0, "znear": 0.01 },
    }]);
    root["buffers"] = json!([{ "uri": bin_name, "byteLength": buffers.bin.len() }]);
    root["bufferViews"] = json!(buffers.views);
    root["accessors"] = json!(buffers.accessors);

    let mut text = serde_json::to_string_pretty(&root).expect("JSON values always serialise");
    text.push('\n');
    (text, buffers.bin)
}

// ---------------------------------------------------------------------------------------------
// OBJ
// ---------------------------------------------------------------------------------------------

/// The point-light room as OBJ + MTL text, in world space.
fn room_obj() -> (String, String) {
    let [cx, cy, cz] = CAMERA_POSITION;
    let [lx, ly, lz] = LIGHT_POSITION;
    let mut obj = String::new();
    let _ = writeln!(
        obj,
        "# The snell default room (models/README.md), written by examples/gen_models.rs.\n\
         # OBJ has no camera or light; render it with:\n\
         #   snell render models/room.obj --look-from {cx},{cy},{cz} --look-at 0,1,0 \
         --fov {FOV_DEG} --point-light {lx},{ly},{lz},{LIGHT_W_PER_SR}\n\
         mtllib room.mtl"
    );
    let mut objects: Vec<(&str, &str, Geometry)> = walls();
    objects.push((
        "mirror_sphere",
        "mirror",
        sphere(DVec3::from(MIRROR_CENTRE), SPHERE_RADIUS),
    ));
    objects.push((
        "glass_sphere",
        "glass",
        sphere(DVec3::from(GLASS_CENTRE), SPHERE_RADIUS),
    ));
    let mut base = 1; // OBJ indices start at 1 and count through the file
    for (name, mat, g) in &objects {
        let _ = writeln!(obj, "o {name}");
        for p in &g.positions {
            let _ = writeln!(obj, "v {} {} {}", p.x, p.y, p.z);
        }
        for n in &g.normals {
            let _ = writeln!(obj, "vn {} {} {}", n.x, n.y, n.z);
        }
        let _ = writeln!(obj, "usemtl {mat}");
        let _ = writeln!(obj, "s {}", if g.positions.len() > 4 { 1 } else { 0 });
        for t in &g.indices {
            let [a, b, c] = t.map(|i| i + base);
            let _ = writeln!(obj, "f {a}//{a} {b}//{b} {c}//{c}");
        }
        base += g.positions.len() as u32;
    }

    let mtl = "\
# Materials of the snell default room (models/README.md), written by examples/gen_models.rs.

newmtl white
Kd 0.75 0.75 0.75
Ks 0 0 0
illum 1

newmtl red
Kd 0.63 0.065 0.05
Ks 0 0 0
illum 1

newmtl green
Kd 0.14 0.45 0.091
Ks 0 0 0
illum 1

newmtl mirror
Kd 0 0 0
Ks 0.95 0.95 0.95
illum 3

newmtl glass
Kd 0 0 0
Ks 0 0 0
Tf 1 1 1
Ni 1.5
illum 7
"
    .to_string();
    (obj, mtl)
}

fn main() -> std::io::Result<()> {
    let dir: PathBuf = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("models"));
    std::fs::create_dir_all(&dir)?;
    let write = |name: &str, bytes: &[u8]| -> std::io::Result<()> {
        let p = dir.join(name);
        std::fs::write(&p, bytes)?;
        println!("wrote {} ({} bytes)", p.display(), bytes.len());
        Ok(())
    };
    for (stem, lighting) in [
        ("room", Lighting::Point),
        ("room-emissive", Lighting::Emissive),
        ("room-sky", Lighting::Sky),
    ] {
        let bin = format!("{stem}.bin");
        let (json, data) = room_gltf(lighting, &bin);
        write(&format!("{stem}.gltf"), json.as_bytes())?;
        write(&bin, &data)?;
    }
    let (obj, mtl) = room_obj();
    write("room.obj", obj.as_bytes())?;
    write("room.mtl", mtl.as_bytes())?;
    write("sky.hdr", &sky_hdr())?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// The sky
// ---------------------------------------------------------------------------------------------

/// Radiance of the sky towards unit direction `d` (Y up), without the sun's disc: a
/// gradient from a pale horizon to a blue zenith, a glow around the sun, a dark ground.
fn sky(d: Vec3, sun: Vec3) -> Vec3 {
    let horizon = Vec3::new(0.55, 0.6, 0.65);
    let zenith = Vec3::new(0.12, 0.25, 0.55);
    let ground = Vec3::new(0.09, 0.08, 0.07);
    let up = d.y.max(0.0).sqrt();
    let air = horizon.lerp(zenith, up);
    // Over the last degree above the horizon the sky fades into the ground, so that no
    // texel row jumps.
    let above = (d.y / 0.02).clamp(0.0, 1.0);
    let glow =
        Vec3::new(1.0, 0.85, 0.6) * 1.5 * (-(d.dot(sun).clamp(-1.0, 1.0).acos()) / 0.15).exp();
    ground.lerp(air + glow, above)
}

/// `sky.hdr`: the sky with a small, very bright sun, as a lat-long Radiance HDR placed as
/// snell places an environment map (`scene::EnvMap::direction`). The sun's disc is
/// supersampled 8 × 8 per texel, so that its edge is anti-aliased the same on every run.
fn sky_hdr() -> Vec<u8> {
    use snell::scene::EnvMap;
    let place = EnvMap {
        name: String::new(),
        width: SKY_WIDTH,
        height: SKY_HEIGHT,
        texels: Vec::new(),
        strength: 1.0,
        rotation: 0.0,
    };
    let sun = Vec3::from(SUN_TOWARDS).normalize();
    let cos_r = SUN_RADIUS_DEG.to_radians().cos();
    let solid_angle = std::f32::consts::TAU * (1.0 - cos_r);
    let sun_radiance = Vec3::new(1.0, 0.92, 0.8) * (SUN_IRRADIANCE / solid_angle);
    const SUB: u32 = 8;
    let mut pixels = Vec::with_capacity((SKY_WIDTH * SKY_HEIGHT) as usize);
    for j in 0..SKY_HEIGHT {
        for i in 0..SKY_WIDTH {
            let at = |di: f32, dj: f32| {
                let uv = glam::Vec2::new(
                    (i as f32 + di) / SKY_WIDTH as f32,
                    (j as f32 + dj) / SKY_HEIGHT as f32,
                );
                place.direction(uv).0
            };
            let centre = at(0.5, 0.5);
            let mut c = sky(centre, sun);
            // Only texels near the sun can hold part of its disc.
            if centre.dot(sun) > (SUN_RADIUS_DEG + 2.0).to_radians().cos() {
                let mut inside = 0;
                for a in 0..SUB {
                    for b in 0..SUB {
                        let d = at((a as f32 + 0.5) / SUB as f32, (b as f32 + 0.5) / SUB as f32);
                        inside += u32::from(d.dot(sun) >= cos_r);
                    }
                }
                c += sun_radiance * (inside as f32 / (SUB * SUB) as f32);
            }
            pixels.push(image::Rgb(c.to_array()));
        }
    }
    let mut out = Vec::new();
    image::codecs::hdr::HdrEncoder::new(&mut out)
        .encode(&pixels, SKY_WIDTH as usize, SKY_HEIGHT as usize)
        .expect("encoding into memory cannot fail");
    out
}
