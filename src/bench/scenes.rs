//! The benchmark scenes, made in code: the two built-in rooms (embedded, so the bench needs no
//! files), a displaced sphere of any triangle count for the heavy-mesh and scaling runs, and
//! the product shot (that sphere in rough metal under an HDRI) and the forest (one tree mesh
//! instanced thousands of times under the same sky).

use std::path::Path;
use std::sync::Arc;

use glam::{DMat4, DVec3, Vec3};

use crate::render::{self, IntegratorKind, Setup, SetupOptions};
use crate::sampling::Pattern;
use crate::scene::builder::{LocalMesh, SphereHint};
use crate::scene::{
    self, Bsdf, Coat, EnvMap, Environment, GgxMode, Light, LoadOptions, Material, Mesh, Metal,
    Scene, SceneBuilder,
};
use crate::Result;

const ROOM_GLTF: &[u8] = include_bytes!("../../models/room.gltf");
const ROOM_BIN: &[u8] = include_bytes!("../../models/room.bin");
const EMISSIVE_GLTF: &[u8] = include_bytes!("../../models/room-emissive.gltf");
const EMISSIVE_BIN: &[u8] = include_bytes!("../../models/room-emissive.bin");
const SKY_HDR: &[u8] = include_bytes!("../../models/sky.hdr");

/// The default room (models/room.gltf): point light, mirror and glass spheres.
pub fn room() -> Result<Scene> {
    builtin("room", ROOM_GLTF, ROOM_BIN)
}

/// The room lit only by an emissive ceiling quad (models/room-emissive.gltf).
pub fn room_emissive() -> Result<Scene> {
    builtin("room-emissive", EMISSIVE_GLTF, EMISSIVE_BIN)
}

/// The embedded `NAME.gltf` with its buffer `NAME.bin`.
fn builtin(name: &str, gltf: &[u8], bin: &'static [u8]) -> Result<Scene> {
    let bin_uri = format!("{name}.bin");
    scene::gltf::load_from_memory(
        &format!("built-in {name}.gltf"),
        gltf,
        &|uri| (uri == bin_uri).then(|| bin.to_vec()),
        &LoadOptions::default(),
    )
}

/// A bench render of `scene`: a square image of `size` pixels at `spp`, with `integrator` to
/// `max_depth` bounces, sample stream `seed` and sample pattern `sampler`.
pub fn square_setup(
    scene: Scene,
    (size, spp): (u32, u32),
    (integrator, max_depth): (IntegratorKind, u32),
    seed: u64,
    sampler: Pattern,
) -> Result<Setup> {
    render::resolve(
        scene,
        &SetupOptions {
            width: Some(size),
            height: Some(size),
            spp: Some(spp),
            integrator,
            max_depth: Some(max_depth),
            seed,
            sampler,
            ..Default::default()
        },
    )
}

/// Rings of the UV sphere whose triangle count is closest to `n` (segments = 2·rings,
/// triangles = 4·rings·(rings − 1)).
pub fn rings_for(n: usize) -> u32 {
    let r = (1.0 + (1.0 + n as f64).sqrt()) / 2.0;
    (r.round() as u32).max(3)
}

/// Radial displacement of the unit direction `n`: a few octaves of smooth waves, independent
/// of the tessellation so every size of the scaling series shows the same surface.
fn displacement(n: DVec3) -> f64 {
    let w =
        |f: f64, p: DVec3| (f * n.x + p.x).sin() * (f * n.y + p.y).sin() * (f * n.z + p.z).sin();
    0.10 * w(5.0, DVec3::new(0.3, 1.1, 2.0))
        + 0.04 * w(13.0, DVec3::new(1.7, 0.2, 0.9))
        + 0.015 * w(37.0, DVec3::new(0.5, 2.3, 1.3))
        + 0.006 * w(97.0, DVec3::new(2.9, 0.7, 0.1))
}

/// A displaced UV sphere of about `n` triangles (radius ≈ 1 at the origin) with smooth
/// area-weighted vertex normals.
pub fn displaced_sphere(n: usize) -> LocalMesh {
    let rings = rings_for(n);
    let (pos, dirs, idx) = scene::spheres::uv_sphere(DVec3::ZERO, 1.0, rings * 2, rings);
    let positions: Vec<Vec3> = pos
        .iter()
        .zip(&dirs)
        .map(|(_, d)| (*d * (1.0 + displacement(*d))).as_vec3())
        .collect();
    let mut acc = vec![Vec3::ZERO; positions.len()];
    for t in &idx {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let fn_ = (b - a).cross(c - a);
        for &i in t {
            acc[i as usize] += fn_;
        }
    }
    // Seam vertices (first and last column of a ring) share a position: share their normals.
    let row = (rings * 2 + 1) as usize;
    for j in 0..=rings as usize {
        let (a, b) = (j * row, j * row + row - 1);
        let s = acc[a] + acc[b];
        acc[a] = s;
        acc[b] = s;
    }
    // Pole rows: every vertex of the first and last ring is the pole.
    for j in [0usize, rings as usize] {
        let s: Vec3 = acc[j * row..(j + 1) * row].iter().copied().sum();
        for v in &mut acc[j * row..(j + 1) * row] {
            *v = s;
        }
    }
    let normals = acc
        .iter()
        .zip(&dirs)
        .map(|(a, d)| a.try_normalize().unwrap_or(d.as_vec3()))
        .collect();
    LocalMesh {
        name: format!("displaced_sphere_{}", idx.len()),
        positions,
        normals,
        uvs: Vec::new(),
        tangents: Vec::new(),
        indices: idx,
        material: 0,
    }
}

/// The heavy-mesh scene: a displaced sphere of about `n` triangles (diffuse), a floor quad,
/// one point light and a camera that frames the sphere. Kept as a mesh (no sphere detection).
pub fn mesh_scene(n: usize) -> Result<Scene> {
    let clay = Material {
        name: "clay".into(),
        bsdf: Bsdf::Diffuse {
            albedo: Vec3::new(0.7, 0.55, 0.45),
        },
        ..Material::default_grey()
    };
    let mut b = sphere_on_floor(n, "bench displaced sphere", clay, GgxMode::default());
    b.add_light(
        Light::Point {
            position: Vec3::new(2.0, 3.0, 3.0),
            intensity: Vec3::splat(25.0),
        },
        DMat4::IDENTITY,
    );
    b.finish()
}

/// The product shot: the displaced sphere of about `n` triangles in a rough copper (GGX,
/// roughness 0.3) on the same floor, lit by `models/sky.hdr` alone (written to `dir` for the
/// loader and for Mitsuba's export). Single-scatter GGX, the model Mitsuba renders, so that its
/// anchors converge to the same image.
pub fn product_scene(n: usize, dir: &Path) -> Result<Scene> {
    let copper = Material {
        name: "copper".into(),
        bsdf: Bsdf::Conductor(Metal {
            f0: Vec3::new(0.955, 0.638, 0.538),
            roughness: 0.3,
            ggx: GgxMode::Single,
            coat: Coat::NONE,
        }),
        ..Material::default_grey()
    };
    let b = sphere_on_floor(n, "bench product shot", copper, GgxMode::Single);
    let mut scene = b.finish()?;
    scene.environment = Environment::Map(Arc::new(EnvMap::load(&write_sky(dir)?, 1.0, 0.0)?));
    Ok(scene)
}

/// Writes `models/sky.hdr` into `dir` (created); returns its path.
pub fn write_sky(dir: &Path) -> Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, e))?;
    let sky = dir.join("sky.hdr");
    std::fs::write(&sky, SKY_HDR).map_err(|e| crate::Error::io(&sky, e))?;
    Ok(sky)
}

/// A bench scene as a user's file gives it: `gltf` loaded with `ggx` for every rough material,
/// under the environment map `env` (file, Background strength, turn in degrees), as
/// `snell render FILE --env …` would render it.
pub fn from_file(gltf: &Path, ggx: GgxMode, env: (&Path, f32, f32)) -> Result<Scene> {
    let opts = LoadOptions {
        ggx,
        ..Default::default()
    };
    let mut scene = scene::load(gltf, &opts)?;
    scene.environment = Environment::Map(Arc::new(EnvMap::load(env.0, env.1, env.2)?));
    Ok(scene)
}

/// A scene a generator made in Blender into `dir` (the interior): `scene.gltf` under the world
/// that `world.json` names (sky file, Background strength, Mapping Z turn in degrees).
pub fn made_in_blender(dir: &Path) -> Result<Scene> {
    let world = dir.join("world.json");
    let text = std::fs::read_to_string(&world).map_err(|e| crate::Error::io(&world, e))?;
    let j: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| crate::Error::bad(&world, "JSON", e.to_string()))?;
    let field = |k: &str| {
        j.get(k)
            .ok_or_else(|| crate::Error::bad(&world, k, "missing"))
    };
    let num = |k: &str| {
        field(k)?
            .as_f64()
            .map(|v| v as f32)
            .ok_or_else(|| crate::Error::bad(&world, k, "not a number"))
    };
    let sky = field("sky")?
        .as_str()
        .ok_or_else(|| crate::Error::bad(&world, "sky", "not a file name"))?;
    let env = (Path::new(sky), num("strength")?, num("rotation_degrees")?);
    from_file(&dir.join("scene.gltf"), GgxMode::default(), env)
}

/// Trees in the bench's forest, and triangles per tree as a fraction of the heavy mesh's.
pub const FOREST_TREES: usize = 10_000;
pub const FOREST_TREE_SHARE: usize = 10;

/// The forest: one tree of about `tree_tris` triangles (a displaced sphere stretched into a
/// crown on a trunk, a mesh of its own for each) placed `trees` times on a jittered grid with
/// random turns and sizes, on a ground plane, lit by the product shot's sky (written to `dir`).
/// Every tree is an instance of the same two meshes (`docs/design/instancing.md`).
pub fn forest_scene(tree_tris: usize, trees: usize, dir: &Path) -> Result<Scene> {
    let opts = LoadOptions {
        auto_spheres: false,
        ..Default::default()
    };
    let mut b = SceneBuilder::new(
        format!("bench forest ({trees} trees of {tree_tris} triangles)"),
        &opts,
    );
    let diffuse = |name: &str, c: Vec3| Material {
        name: name.into(),
        bsdf: Bsdf::Diffuse { albedo: c },
        ..Material::default_grey()
    };
    let leaves = b.add_material(diffuse("leaves", Vec3::new(0.10, 0.32, 0.08)));
    let bark = b.add_material(diffuse("bark", Vec3::new(0.30, 0.20, 0.12)));
    let ground = b.add_material(diffuse("ground", Vec3::new(0.35, 0.30, 0.22)));
    let mut crown = displaced_sphere(tree_tris.saturating_sub(64).max(8));
    for p in &mut crown.positions {
        *p = Vec3::new(p.x * 0.9, p.y * 1.4 + 2.4, p.z * 0.9);
    }
    crown.normals.clear();
    crown.material = leaves;
    let crown = Arc::new(crown);
    let trunk = Arc::new(LocalMesh {
        material: bark,
        ..Mesh::cuboid(Vec3::new(-0.12, 0.0, -0.12), Vec3::new(0.12, 1.2, 0.12), 0)
    });
    let side = (trees as f64).sqrt().ceil() as usize;
    let spacing = 2.5;
    let half = side as f64 * spacing * 0.5;
    // A fixed hash of the tree's number: the same forest on every run and machine.
    let unit = |k: usize, salt: u64| {
        let h = (k as u64 ^ salt.wrapping_mul(0x9E37_79B9_7F4A_7C15))
            .wrapping_mul(0xBF58_476D_1CE4_E5B9)
            .rotate_left(31)
            .wrapping_mul(0x94D0_49BB_1331_11EB);
        (h >> 11) as f64 / (1u64 << 53) as f64
    };
    for k in 0..trees {
        let (i, j) = ((k % side) as f64, (k / side) as f64);
        let x = -half + (i + 0.2 + 0.6 * unit(k, 1)) * spacing;
        let z = -(j + 0.2 + 0.6 * unit(k, 2)) * spacing;
        let xf = DMat4::from_scale_rotation_translation(
            DVec3::splat(0.7 + 0.6 * unit(k, 3)),
            glam::DQuat::from_rotation_y(unit(k, 4) * std::f64::consts::TAU),
            DVec3::new(x, 0.0, z),
        );
        let name = format!("tree {k}");
        b.add_mesh(crown.clone(), xf, name.clone(), SphereHint::Detect);
        b.add_mesh(trunk.clone(), xf, name, SphereHint::Detect);
    }
    let s = half + spacing;
    let floor = LocalMesh {
        name: "ground".into(),
        positions: vec![
            Vec3::new(-s as f32, 0.0, s as f32 * 0.1),
            Vec3::new(s as f32, 0.0, s as f32 * 0.1),
            Vec3::new(s as f32, 0.0, -2.0 * s as f32),
            Vec3::new(-s as f32, 0.0, -2.0 * s as f32),
        ],
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material: ground,
        ..Default::default()
    };
    b.add_mesh(
        Arc::new(floor),
        DMat4::IDENTITY,
        "ground",
        SphereHint::Detect,
    );
    // From above the forest's near edge, looking in and down across the trees.
    let xf = looking_at(DVec3::new(0.0, 9.0, 6.0), DVec3::new(0.0, 0.0, -half * 0.6));
    b.add_camera("bench", xf, 50f32.to_radians(), Some(1.0));
    let mut scene = b.finish()?;
    scene.environment = Environment::Map(Arc::new(EnvMap::load(&write_sky(dir)?, 1.0, 0.0)?));
    Ok(scene)
}

/// The ladder scene called `name` (`snell bench --scenes`), its generated meshes of about `n`
/// triangles, the product shot's sky written to `dir`.
pub fn by_name(name: &str, n: usize, dir: &Path) -> Result<Scene> {
    match name {
        "room-whitted" | "room-path" => room(),
        "room-emissive" => room_emissive(),
        "mesh-1m" => mesh_scene(n),
        "product" => product_scene(n, dir),
        "forest" => forest_scene(n / FOREST_TREE_SHARE, FOREST_TREES, dir),
        // Made by the bench into `dir` beforehand (`ladder::BenchScene::made_in`).
        "interior" => made_in_blender(dir),
        _ => Err(crate::Error::Usage(format!("no bench scene {name}"))),
    }
}

/// The displaced sphere of about `n` triangles in `material` on a grey diffuse floor, seen by
/// the bench camera: the heavy mesh's and the product shot's geometry.
fn sphere_on_floor(n: usize, name: &str, material: Material, ggx: GgxMode) -> SceneBuilder {
    let opts = LoadOptions {
        auto_spheres: false,
        ggx,
        ..Default::default()
    };
    let mut b = SceneBuilder::new(format!("{name} ({n} triangles)"), &opts);
    let sphere = b.add_material(material);
    let floor = b.add_material(Material {
        name: "floor".into(),
        bsdf: Bsdf::Diffuse {
            albedo: Vec3::splat(0.6),
        },
        ..Material::default_grey()
    });
    let mut m = displaced_sphere(n);
    m.material = sphere;
    b.add_mesh(Arc::new(m), DMat4::IDENTITY, "sphere", SphereHint::Detect);
    let y = -1.2f32;
    let s = 4.0f32;
    let quad = LocalMesh {
        name: "floor".into(),
        positions: vec![
            Vec3::new(-s, y, -s),
            Vec3::new(-s, y, s),
            Vec3::new(s, y, s),
            Vec3::new(s, y, -s),
        ],
        normals: Vec::new(),
        uvs: Vec::new(),
        tangents: Vec::new(),
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material: floor,
    };
    b.add_mesh(Arc::new(quad), DMat4::IDENTITY, "floor", SphereHint::Detect);
    let xf = looking_at(DVec3::new(0.0, 0.4, 3.6), DVec3::new(0.0, -0.1, 0.0));
    b.add_camera("bench", xf, 40f32.to_radians(), Some(1.0));
    b
}

/// The camera → world transform of a camera at `eye` looking at `target` with +Y up (a camera
/// looks down its local −Z with local +Y up).
fn looking_at(eye: DVec3, target: DVec3) -> DMat4 {
    let fwd = (target - eye).normalize();
    let right = fwd.cross(DVec3::Y).normalize();
    let up = right.cross(fwd);
    DMat4::from_cols(
        right.extend(0.0),
        up.extend(0.0),
        (-fwd).extend(0.0),
        eye.extend(1.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_displaced_sphere_has_the_asked_size_and_unit_normals() {
        for n in [1_000usize, 10_000, 100_000] {
            let m = displaced_sphere(n);
            let got = m.indices.len() as f64;
            assert!((got / n as f64 - 1.0).abs() < 0.1, "{n}: {got}");
            assert!(m.normals.iter().all(|v| (v.length() - 1.0).abs() < 1e-3));
        }
    }

    #[test]
    fn the_mesh_scene_stays_a_mesh_and_has_a_camera() {
        let s = mesh_scene(2_000).unwrap();
        assert!(s.spheres.is_empty());
        assert!(s.triangle_count() > 1_800);
        assert_eq!(s.cameras.len(), 1);
    }

    /// Every tree is two instances of the same two meshes: the stored triangles do not grow
    /// with the trees, the seen ones do.
    #[test]
    fn the_forest_stores_one_tree() {
        let dir = std::env::temp_dir().join(format!("snell-forest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let s = forest_scene(2_000, 9, &dir).unwrap();
        assert_eq!((s.prototypes.len(), s.instances.len()), (2, 18));
        assert_eq!(
            (s.meshes.len(), s.spheres.len()),
            (1, 0),
            "the ground alone"
        );
        let tree: usize = s.prototypes.iter().map(|m| m.indices.len()).sum();
        assert_eq!(s.seen_triangle_count(), 2 + 9 * tree);
        assert_eq!(s.triangle_count(), 2 + tree);
        assert!(matches!(s.environment, Environment::Map(_)));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A generator's `world.json` that is missing or lacks a field is an error naming the file
    /// and the field, not a panic.
    #[test]
    fn a_bad_world_file_names_what_is_wrong() {
        let dir = std::env::temp_dir().join(format!("snell-made-in-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let e = made_in_blender(&dir).unwrap_err();
        assert!(matches!(e, crate::Error::Io { .. }), "{e}");
        std::fs::write(
            dir.join("world.json"),
            r#"{"sky": "sky.hdr", "strength": 1}"#,
        )
        .unwrap();
        let e = made_in_blender(&dir).unwrap_err().to_string();
        assert!(
            e.contains("world.json") && e.contains("rotation_degrees"),
            "{e}"
        );
        std::fs::write(dir.join("world.json"), "{").unwrap();
        let e = made_in_blender(&dir).unwrap_err().to_string();
        assert!(e.contains("world.json") && e.contains("JSON"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
