//! Agreement with the real Mitsuba 3, statistically.
//!
//! Each test renders a scene with snell and with Mitsuba (through `snell export-mitsuba` and
//! `scripts/mitsuba_render.py`), each as K independent passes (distinct seeds) of N/K samples
//! per pixel, and compares the two N-sample means block by block:
//! - mean brightness within 1 %;
//! - per 8×8 block (channel-averaged), the difference of the two means in units of its
//!   standard error, z = (S − M) / √(var S + var M), with each variance estimated from that
//!   renderer's K passes. Unbiased renderers give z of mean square ≈ 1 (a little above: the
//!   variances are estimates); a bias anywhere raises the mean of z² or one |z|.
//!   This is the Z-test of Mitsuba's own render tests, on blocks instead of pixels so that a
//!   small bias over a region is visible and the variance estimates pool 64 pixels.
//!
//! The figures (8×8-block mean relative error, relMSE) are printed for the record.
//! Mitsuba is required, never skipped: `bash scripts/test.sh` installs it and sets
//! `SNELL_MITSUBA_PYTHON`. Images, heat maps and the numbers (`summary.txt`) are kept under
//! `target/tmp/mitsuba/TEST/` (`CARGO_TARGET_TMPDIR`) for inspection.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use glam::{Vec2, Vec3};
use snell::bsdf::microfacet::Ggx;
use snell::render::{IntegratorKind, Setup};
use snell::scene::texture::{linear_to_srgb, srgb_to_linear, Channel, Encoding};
use snell::scene::{
    Alpha, Bsdf, ChannelRef, Coat, GgxMode, Light, Material, MaterialTextures, Mesh, Metal,
    NormalMap, Pbr, RoughGlass, Scene, Sphere, SpotLight, Texture, TextureRef,
};

#[path = "support/geometry.rs"]
mod geometry;
#[path = "support/metrics.rs"]
mod metrics;
#[path = "support/mitsuba.rs"]
mod mitsuba;
#[path = "support/scratch.rs"]
mod scratch;

use mitsuba::*;

/// Renders `scene` with snell and, through `export-mitsuba`, with Mitsuba; asserts agreement.
fn snell_vs_mitsuba(label: &str, scene: &Path, flags: &[&str], spp: u32) {
    let _ = mitsuba_python();
    eprintln!("{label}:");
    let dir = work_dir(label);
    let snell = snell_passes(scene, flags, spp, 1, &dir);
    let xml = snell_export(scene, flags, spp, &dir.join("export"));
    let mitsuba = mitsuba_passes(&xml, spp, 1, &[], &dir);
    let a = agreement(label, &dir, &snell, &mitsuba);
    assert_agree(label, &a);
}

// Whitted in Mitsuba runs as per-ray Python (scripts/snell_whitted.py, ≈20 k samples/s), so
// its images stay small; the path tracer runs Mitsuba's native `path`.
const WHITTED_FLAGS: &[&str] = &[
    "--width",
    "64",
    "--height",
    "64",
    "--integrator",
    "whitted",
    "--max-depth",
    "8",
];
const WHITTED_SPP: u32 = 64;
const PATH_FLAGS: &[&str] = &["--width", "128", "--height", "128", "--integrator", "path"];
const PATH_SPP: u32 = 256;

#[test]
fn room_point_light_whitted() {
    snell_vs_mitsuba(
        "room_whitted",
        &model("room.gltf"),
        WHITTED_FLAGS,
        WHITTED_SPP,
    );
}

#[test]
fn room_point_light_path() {
    snell_vs_mitsuba("room_path", &model("room.gltf"), PATH_FLAGS, PATH_SPP);
}

#[test]
fn room_emissive_path() {
    // Spheres as smooth meshes (PLY with vertex normals in the export), not analytic.
    let flags = [PATH_FLAGS, &["--no-auto-spheres"]].concat();
    snell_vs_mitsuba(
        "room_emissive_path",
        &model("room-emissive.gltf"),
        &flags,
        PATH_SPP,
    );
}

// ---------------------------------------------------------------------------------------------
// Mitsuba's own Cornell box (../shared/scenes/mitsuba-cbox, RGB variant) re-expressed as
// OBJ + MTL, rendered by snell and compared with Mitsuba rendering the original XML.

fn shared_scenes() -> PathBuf {
    let dir = std::env::var_os("SNELL_SHARED_SCENES")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(ROOT).join("../shared/scenes"));
    assert!(
        dir.join("mitsuba-cbox/cbox-rgb.xml").is_file(),
        "{} has no mitsuba-cbox/cbox-rgb.xml; set SNELL_SHARED_SCENES to the shared scenes folder",
        dir.display()
    );
    dir
}

/// The objects of `cbox-rgb.xml`: mesh file, material, and the y offset its `to_world` applies.
const CBOX_SHAPES: &[(&str, &str, f64)] = &[
    ("cbox_luminaire", "light", -0.5),
    ("cbox_floor", "white", 0.0),
    ("cbox_ceiling", "white", 0.0),
    ("cbox_back", "white", 0.0),
    ("cbox_greenwall", "green", 0.0),
    ("cbox_redwall", "red", 0.0),
    ("cbox_smallbox", "box", 0.0),
    ("cbox_largebox", "box", 0.0),
];

/// The materials of `fragments/bsdfs-rgb.xml` and the area emitter of `cbox-rgb.xml`.
const CBOX_MTL: &str = "\
newmtl box\nKd 0.45 0.30 0.90\nillum 1\n\n\
newmtl white\nKd 0.885809 0.698859 0.666422\nillum 1\n\n\
newmtl red\nKd 0.570068 0.0430135 0.0443706\nillum 1\n\n\
newmtl green\nKd 0.105421 0.37798 0.076425\nillum 1\n\n\
newmtl light\nKd 0.936461 0.740433 0.705267\nKe 18.387 10.9873 2.75357\nillum 1\n";

/// Writes `cbox.obj` + `cbox.mtl` into `dir`: every mesh's vertices and faces, in one file.
fn write_cbox_obj(shared: &Path, dir: &Path) -> PathBuf {
    let mut obj =
        String::from("# Mitsuba's cbox (mitsuba-data scenes/cbox), one OBJ\nmtllib cbox.mtl\n");
    let mut base = 0usize;
    for (name, mat, dy) in CBOX_SHAPES {
        let path = shared.join(format!("mitsuba-cbox/meshes/{name}.obj"));
        let text = std::fs::read_to_string(&path).unwrap();
        let _ = writeln!(obj, "o {name}\nusemtl {mat}");
        let mut count = 0usize;
        for line in text.lines() {
            let mut it = line.split_whitespace();
            match it.next() {
                Some("v") => {
                    let v: Vec<f64> = it.map(|t| t.parse().unwrap()).collect();
                    let _ = writeln!(obj, "v {} {} {}", v[0], v[1] + dy, v[2]);
                    count += 1;
                }
                Some("f") => {
                    // Positions only: the boxes' `vn` equal their face normals.
                    let idx: Vec<usize> = it
                        .map(|t| t.split('/').next().unwrap().parse::<usize>().unwrap() + base)
                        .collect();
                    let list: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
                    let _ = writeln!(obj, "f {}", list.join(" "));
                }
                _ => {}
            }
        }
        base += count;
    }
    // OBJ emitters emit from their front face only, as Mitsuba's luminaire: no cap is needed.
    std::fs::write(dir.join("cbox.mtl"), CBOX_MTL).unwrap();
    let path = dir.join("cbox.obj");
    std::fs::write(&path, obj).unwrap();
    path
}

#[test]
fn mitsuba_cbox_as_obj_path() {
    let _ = mitsuba_python();
    let label = "cbox_obj_path";
    eprintln!("{label}:");
    let shared = shared_scenes();
    let dir = work_dir(label);
    let obj = write_cbox_obj(&shared, &dir);
    let (res, spp, depth) = (128, PATH_SPP, 6);
    // The camera of fragments/base.xml (square image: its `smaller` fov axis is y).
    let flags = [
        "--look-from",
        "278,273,-800",
        "--look-at",
        "278,273,-799",
        "--fov",
        "39.3077",
        "--width",
        &res.to_string(),
        "--height",
        &res.to_string(),
        "--integrator",
        "path",
        "--max-depth",
        &depth.to_string(),
    ]
    .map(String::from);
    let flags: Vec<&str> = flags.iter().map(|s| s.as_str()).collect();

    let snell = snell_passes(&obj, &flags, spp, 1, &dir);
    let original = shared.join("mitsuba-cbox/cbox-rgb.xml");
    let defines = [format!("res={res}"), format!("max_depth={depth}")];
    let mitsuba = mitsuba_passes(&original, spp, 1, &defines, &dir);
    let a = agreement(label, &dir, &snell, &mitsuba);
    assert_agree(label, &a);

    // The export of the re-expressed scene renders in Mitsuba like the original does.
    let label = "cbox_obj_export";
    let dir = work_dir(label);
    let xml = snell_export(&obj, &flags, spp, &dir.join("export"));
    let exported = mitsuba_passes(&xml, spp, 2, &[], &dir);
    let a = agreement(label, &dir, &exported, &mitsuba);
    assert_agree(label, &a);
}

// ---------------------------------------------------------------------------------------------
// A scene built in code with every kind of light and material the exporter maps, rendered by
// the library in-process: spot, directional and point lights, an emissive sphere, a constant
// background, single- and double-sided diffuse, mirror, tinted glass.

fn quad(name: &str, corner: Vec3, u: Vec3, v: Vec3, material: u32, normals: bool) -> Mesh {
    let positions = vec![corner, corner + u, corner + u + v, corner + v];
    let n = u.cross(v).normalize();
    Mesh {
        name: name.into(),
        positions,
        normals: if normals { vec![n; 4] } else { vec![] },
        uvs: if normals {
            vec![Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y]
        } else {
            vec![]
        },
        tangents: Vec::new(),
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material,
    }
}

fn material(name: &str, bsdf: Bsdf, emission: Vec3, double_sided: bool) -> Material {
    Material {
        name: name.into(),
        bsdf,
        emission,
        double_sided,
        two_sided_emission: double_sided,
        absorption: Vec3::ZERO,
        alpha: Default::default(),
        notes: vec![],
        textures: Default::default(),
        pbr: None,
    }
}

fn every_feature_setup(integrator: IntegratorKind, width: u32, height: u32, spp: u32) -> Setup {
    let diffuse = |r, g, b| Bsdf::Diffuse {
        albedo: Vec3::new(r, g, b),
    };
    let scene = Scene {
        source: "every-feature (built in tests/mitsuba.rs)".into(),
        materials: vec![
            material("floor", diffuse(0.7, 0.7, 0.7), Vec3::ZERO, true),
            material("one-sided", diffuse(0.2, 0.6, 0.3), Vec3::ZERO, false),
            material(
                "mirror",
                Bsdf::Mirror {
                    color: Vec3::new(0.9, 0.8, 0.7),
                },
                Vec3::ZERO,
                false,
            ),
            material(
                "glass",
                Bsdf::Dielectric {
                    ior: 1.5,
                    tint: Vec3::new(1.0, 0.9, 0.8),
                },
                Vec3::ZERO,
                true,
            ),
            material(
                "lamp",
                diffuse(0.5, 0.5, 0.5),
                Vec3::new(2.0, 1.7, 1.4),
                false,
            ),
        ],
        meshes: vec![
            quad(
                "floor",
                Vec3::new(-2.0, 0.0, 2.0),
                Vec3::new(4.0, 0.0, 0.0),
                Vec3::new(0.0, 0.0, -4.0),
                0,
                true,
            ),
            // Faces the camera: lit on its front.
            quad(
                "back wall",
                Vec3::new(-2.0, 0.0, -1.5),
                Vec3::new(4.0, 0.0, 0.0),
                Vec3::new(0.0, 2.5, 0.0),
                1,
                false,
            ),
            // Faces away from the camera: its back is black in both renderers.
            quad(
                "panel",
                Vec3::new(0.9, 0.0, 0.2),
                Vec3::new(0.0, 1.0, 0.0),
                Vec3::new(0.6, 0.0, -0.6),
                1,
                false,
            ),
        ],
        spheres: vec![
            Sphere {
                name: "mirror ball".into(),
                center: Vec3::new(-0.7, 0.45, -0.3),
                radius: 0.45,
                material: 2,
            },
            Sphere {
                name: "glass ball".into(),
                center: Vec3::new(0.2, 0.4, 0.4),
                radius: 0.4,
                material: 3,
            },
            Sphere {
                name: "lamp".into(),
                center: Vec3::new(-1.2, 1.8, 0.2),
                radius: 0.3,
                material: 4,
            },
        ],
        lights: vec![
            Light::Point {
                position: Vec3::new(0.5, 2.0, 1.0),
                intensity: Vec3::new(1.5, 1.5, 1.2),
            },
            Light::Spot(SpotLight {
                position: Vec3::new(0.3, 2.2, -0.6),
                direction: Vec3::new(0.0, -1.0, 0.2).normalize(),
                intensity: Vec3::new(4.0, 3.0, 2.0),
                inner: 0.25,
                outer: 0.45,
            }),
            Light::Directional {
                direction: Vec3::new(0.4, -1.0, -0.3).normalize(),
                irradiance: Vec3::new(0.3, 0.35, 0.4),
            },
        ],
        environment: snell::scene::Environment::Constant(Vec3::new(0.05, 0.06, 0.08)),
        ..Default::default()
    };
    let camera = camera(Vec3::new(0.3, 1.2, 4.0), Vec3::new(0.0, 0.6, 0.0), 45.0);
    Setup {
        integrator,
        max_depth: integrator.default_max_depth(),
        ..path_setup(scene, camera, width, height, spp)
    }
}

fn every_feature(label: &str, setup: Setup) {
    let _ = mitsuba_python();
    eprintln!("{label}:");
    let dir = work_dir(label);
    let snell = snell_passes_in_process(&setup, 1, &dir);
    let mitsuba = mitsuba_passes_of_export(&setup, setup.spp, &dir);
    let a = agreement(label, &dir, &snell, &mitsuba);
    assert_agree(label, &a);
}

// ---------------------------------------------------------------------------------------------
// Instances: shared meshes placed several times (turned, stretched, mirrored), exported as
// Mitsuba `shapegroup`s and `instance`s.

/// A white room lit by two lamps that share one emissive quad (world meshes: each is a light),
/// with a flat box placed three times, a glass box twice and a smooth sphere mesh twice, under
/// non-uniform scales and a mirror, so that Mitsuba carries both normals through its instances
/// as snell does.
fn instanced_room_setup(width: u32, height: u32, spp: u32) -> Setup {
    use glam::{DMat4, DQuat, DVec3};
    use snell::scene::builder::SphereHint;
    let mut b = geometry::builder();
    let diffuse = |v| Bsdf::Diffuse {
        albedo: Vec3::splat(v),
    };
    let white = b.add_material(material("white", diffuse(0.7), Vec3::ZERO, true));
    let tan = b.add_material(material(
        "tan",
        Bsdf::Diffuse {
            albedo: Vec3::new(0.7, 0.5, 0.3),
        },
        Vec3::ZERO,
        true,
    ));
    let glass = b.add_material(material(
        "glass",
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE,
        },
        Vec3::ZERO,
        true,
    ));
    let light = b.add_material(material("lamp", diffuse(0.0), Vec3::splat(8.0), false));
    let (lo, hi) = (DVec3::new(-2.0, -1.0, -2.0), DVec3::new(2.0, 3.0, 2.0));
    let room = geometry::cuboid(lo, hi, white, true);
    b.add_mesh(room, DMat4::IDENTITY, "room", SphereHint::Detect);
    // Facing down (u × v = −y).
    let lamp = geometry::quad([-0.3, 2.99, -0.3], [0.6, 0.0, 0.0], [0.0, 0.0, 0.6], light);
    for x in [-0.8, 0.8] {
        let at = DMat4::from_translation(DVec3::new(x, 0.0, 0.0));
        b.add_mesh(lamp.clone(), at, "lamp", SphereHint::Detect);
    }
    let unit = |m| geometry::cuboid(DVec3::splat(-0.5), DVec3::splat(0.5), m, false);
    let (boxes, glass_box) = (unit(tan), unit(glass));
    let place = |scale: [f64; 3], turn: f64, at: [f64; 3]| {
        DMat4::from_scale_rotation_translation(
            DVec3::from(scale),
            DQuat::from_rotation_y(turn),
            DVec3::from(at),
        )
    };
    for xf in [
        place([1.0; 3], 0.0, [-1.0, -0.5, -1.0]),
        place([0.5, 1.5, 0.7], 0.6, [1.0, -0.25, -1.0]),
        place([-0.6, 0.6, 0.6], -0.3, [0.0, -0.7, 0.0]),
    ] {
        b.add_mesh(boxes.clone(), xf, "box", SphereHint::Detect);
    }
    for x in [-0.6, 0.7] {
        let xf = place([0.4; 3], 0.5, [x, 0.6, 0.5]);
        b.add_mesh(glass_box.clone(), xf, "glass box", SphereHint::Detect);
    }
    let ball = geometry::uv_mesh(0.3, 32, 16, white);
    for (scale, at) in [
        ([1.6, 0.8, 1.0], [-1.2, -0.75, 0.6]),
        ([-1.0, 1.4, 1.0], [1.2, -0.4, 0.4]),
    ] {
        b.add_mesh(
            ball.clone(),
            place(scale, 0.4, at),
            "ball",
            SphereHint::Detect,
        );
    }
    let scene = b.finish().unwrap();
    assert_eq!(
        (
            scene.prototypes.len(),
            scene.instances.len(),
            scene.meshes.len()
        ),
        (3, 7, 3),
        "the boxes, the glass boxes and the balls are instances; the room and both lamps not"
    );
    let off = scene.world_offset.as_vec3();
    let cam = camera(
        Vec3::new(0.0, 1.0, 1.9) - off,
        Vec3::new(0.0, 0.0, -0.5) - off,
        70.0,
    );
    path_setup(scene, cam, width, height, spp)
}

#[test]
fn instanced_room_path() {
    let setup = instanced_room_setup(128, 96, 256);
    let _ = mitsuba_python();
    let label = "instanced_room_path";
    eprintln!("{label}:");
    let dir = work_dir(label);
    let snell = snell_passes_in_process(&setup, 1, &dir);
    let mitsuba = mitsuba_passes_of_export(&setup, setup.spp, &dir);
    let xml = std::fs::read_to_string(dir.join("export/scene.xml")).unwrap();
    assert_eq!(xml.matches("<shape type=\"shapegroup\"").count(), 3);
    assert_eq!(xml.matches("<shape type=\"instance\">").count(), 7);
    let a = agreement(label, &dir, &snell, &mitsuba);
    assert_agree(label, &a);
}

#[test]
fn every_feature_whitted() {
    every_feature(
        "every_feature_whitted",
        every_feature_setup(IntegratorKind::Whitted, 64, 48, WHITTED_SPP),
    );
}

#[test]
fn every_feature_path() {
    every_feature(
        "every_feature_path",
        every_feature_setup(IntegratorKind::Path, 128, 96, PATH_SPP),
    );
}

/// Not a check: the block statistics of snell against itself (pure noise), to calibrate
/// Z2_MEAN_MAX and Z_MAX. `cargo test --release --test mitsuba calibrate -- --ignored --nocapture`
#[test]
#[ignore]
fn calibrate_noise_only() {
    for (kind, w, h, spp) in [
        (IntegratorKind::Whitted, 64, 48, WHITTED_SPP),
        (IntegratorKind::Path, 128, 96, PATH_SPP),
    ] {
        let setup = every_feature_setup(kind, w, h, spp);
        let dir = work_dir(&format!("calibrate_{kind:?}"));
        for trial in 0..6u64 {
            let a = snell_passes_in_process(&setup, 1000 * trial + 1, &dir);
            let b = snell_passes_in_process(&setup, 1000 * trial + 501, &dir);
            agreement(&format!("calibrate {kind:?} {trial}"), &dir, &a, &b);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Rough (GGX) spheres, a gold conductor and a glass: snell `--ggx single` against Mitsuba on
// its own export, per roughness.
// Mitsuba's GGX masking is separable (G1·G1), snell's height-correlated; the test measures
// what that changes (the albedo of each lobe under both forms) and prints it beside the
// renderers' difference.

/// The rough spheres' roughness values (α = roughness²).
const ROUGHNESS: [f32; 4] = [0.1, 0.3, 0.5, 0.8];
/// The thresholds for the rough spheres.
const ROUGH_BRIGHTNESS_TOL: f64 = 0.01;
const ROUGH_BLOCK_TOL: f64 = 0.02;
/// Samples per pixel of each renderer: caustics through the smoothest glass onto the floor are
/// found by BSDF sampling alone, and at 256 spp their noise moves the mean by 1 %.
const ROUGH_SPP: u32 = 1024;

fn rough_spheres_setup(roughness: f32, width: u32, height: u32, spp: u32) -> Setup {
    let diffuse = |r, g, b| Bsdf::Diffuse {
        albedo: Vec3::new(r, g, b),
    };
    let materials = vec![
        material("floor", diffuse(0.6, 0.6, 0.6), Vec3::ZERO, true),
        material("stripe a", diffuse(0.7, 0.2, 0.15), Vec3::ZERO, true),
        material("stripe b", diffuse(0.15, 0.3, 0.7), Vec3::ZERO, true),
        material(
            "lamp",
            diffuse(0.0, 0.0, 0.0),
            Vec3::new(6.0, 5.5, 5.0),
            false,
        ),
        material(
            "gold",
            Bsdf::Conductor(Metal {
                f0: Vec3::new(1.0, 0.766, 0.336),
                roughness,
                ggx: GgxMode::Single,
                coat: Default::default(),
            }),
            Vec3::ZERO,
            true,
        ),
        material(
            "glass",
            Bsdf::RoughDielectric(RoughGlass {
                ior: 1.5,
                tint: Vec3::ONE,
                roughness,
                ggx: GgxMode::Single,
            }),
            Vec3::ZERO,
            true,
        ),
    ];
    let mut meshes = vec![quad(
        "floor",
        Vec3::new(-3.0, 0.0, 3.0),
        Vec3::new(6.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, -6.0),
        0,
        true,
    )];
    // A striped back wall, so that the blur of each lobe shows in its reflection.
    for k in 0..6 {
        meshes.push(quad(
            &format!("stripe {k}"),
            Vec3::new(-3.0 + k as f32, 0.0, -1.5),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 2.5, 0.0),
            1 + (k % 2) as u32,
            true,
        ));
    }
    // A lamp facing down, in front of the spheres.
    meshes.push(quad(
        "lamp",
        Vec3::new(-0.6, 2.4, 1.6),
        Vec3::new(0.0, 0.0, -0.8),
        Vec3::new(1.2, 0.0, 0.0),
        3,
        false,
    ));
    let scene = Scene {
        source: "rough spheres (built in tests/mitsuba.rs)".into(),
        materials,
        meshes,
        spheres: vec![
            Sphere {
                name: "gold".into(),
                center: Vec3::new(-0.55, 0.5, 0.0),
                radius: 0.5,
                material: 4,
            },
            Sphere {
                name: "glass".into(),
                center: Vec3::new(0.55, 0.5, 0.0),
                radius: 0.5,
                material: 5,
            },
        ],
        lights: vec![Light::Point {
            position: Vec3::new(1.5, 2.0, 2.0),
            intensity: Vec3::new(2.0, 2.0, 2.0),
        }],
        environment: snell::scene::Environment::Constant(Vec3::new(0.1, 0.1, 0.12)),
        ..Default::default()
    };
    let camera = camera(Vec3::new(0.0, 1.0, 3.5), Vec3::new(0.0, 0.5, 0.0), 40.0);
    path_setup(scene, camera, width, height, spp)
}

/// The albedo of a white GGX conductor lobe at `cos_o` under height-correlated and separable
/// masking (Mitsuba's), by quadrature over the visible-normal samples.
fn masking_albedos(roughness: f32, cos_o: f32) -> (f64, f64) {
    let g = Ggx::from_roughness(roughness);
    let wo = Vec3::new((1.0 - cos_o * cos_o).sqrt(), 0.0, cos_o);
    let n = 256;
    let (mut corr, mut sep) = (0.0f64, 0.0f64);
    for i in 0..n {
        for j in 0..n {
            let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
            let m = g.sample_visible(wo, u);
            let wi = m * (2.0 * wo.dot(m)) - wo;
            if wi.z <= 0.0 {
                continue;
            }
            // weight = G2 / G1(wo) for the sampled visible normal.
            corr += (g.g2(wo, wi) / g.g1(wo)) as f64;
            sep += g.g1(wi) as f64;
        }
    }
    let k = (n * n) as f64;
    (corr / k, sep / k)
}

fn rough_spheres(roughness: f32) {
    let _ = mitsuba_python();
    let label = format!("rough_spheres_{roughness}");
    eprintln!("{label}:");
    let (c60, s60) = masking_albedos(roughness, 0.5);
    let (c85, s85) = masking_albedos(roughness, 85f32.to_radians().cos());
    eprintln!(
        "{label}: white-conductor albedo, height-correlated / separable masking: \
         {c60:.4} / {s60:.4} at 60°, {c85:.4} / {s85:.4} at 85°"
    );
    let setup = rough_spheres_setup(roughness, 128, 96, ROUGH_SPP);
    let dir = work_dir(&label);
    let snell = snell_passes_in_process(&setup, 1, &dir);
    let mitsuba = mitsuba_passes_of_export(&setup, setup.spp, &dir);
    let a = agreement(&label, &dir, &snell, &mitsuba);
    assert_rough_agree(&label, &a);
}

/// The rough-material criteria: no non-finite pixel, brightness within
/// `ROUGH_BRIGHTNESS_TOL` and 8×8 block error within `ROUGH_BLOCK_TOL`.
fn assert_rough_agree(label: &str, a: &Agreement) {
    metrics::assert_within(label, &a.metrics, ROUGH_BRIGHTNESS_TOL, ROUGH_BLOCK_TOL);
}

#[test]
fn rough_spheres_01() {
    rough_spheres(ROUGHNESS[0]);
}

#[test]
fn rough_spheres_03() {
    rough_spheres(ROUGHNESS[1]);
}

#[test]
fn rough_spheres_05() {
    rough_spheres(ROUGHNESS[2]);
}

#[test]
fn rough_spheres_08() {
    rough_spheres(ROUGHNESS[3]);
}

// ---------------------------------------------------------------------------------------------
// Textured materials as Blender exports them (glTF PBR): snell `--ggx single` against Mitsuba
// on its own export, which writes the textures as `bitmap`s, the normal map as `normalmap` and
// the alpha cut-out as `mask`. Judged by the rough spheres' criteria (brightness within 1 %,
// 8×8 block error below 2 %), not the z-test: the GGX masking, the switch between models at a
// texel's edge and, for steeper bumps than these, the correction of invalid bent normals differ
// slightly between the renderers (`normal_map_tilt_sweep` measures the last).

/// Samples per pixel of the textured scenes: enough for a block error well below 2 %.
const TEXTURED_SPP: u32 = 256;
/// The steepest bent normal of the normal-mapped plane, in degrees from the plane's normal.
const NORMAL_TILT: f32 = 20.0;

/// A texture of `w`×`h` texels from `f(u, v)` at texel centres (v down the image), stored as
/// snell stores a decoded image: sRGB-encoded 8-bit values for a colour image, 8-bit values
/// as data otherwise; `alpha` gives the alpha channel (8-bit).
fn texture(
    name: &str,
    (w, h): (u32, u32),
    srgb: bool,
    f: impl Fn(f32, f32) -> Vec3,
    alpha: Option<&dyn Fn(f32, f32) -> f32>,
) -> Texture {
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() / 255.0;
    let at = |k: u32| {
        let (i, j) = (k % w, k / w);
        ((i as f32 + 0.5) / w as f32, (j as f32 + 0.5) / h as f32)
    };
    let texels: Vec<Vec3> = (0..w * h)
        .map(|k| {
            let (u, v) = at(k);
            let c = f(u, v);
            let c = if srgb { c.map(linear_to_srgb) } else { c };
            c.map(byte)
        })
        .collect();
    let alphas = alpha.map(|a| {
        (0..w * h)
            .map(|k| {
                let (u, v) = at(k);
                byte(a(u, v))
            })
            .collect()
    });
    let encoding = if srgb {
        Encoding::Srgb
    } else {
        Encoding::Linear
    };
    let sum: Vec3 = texels
        .iter()
        .map(|c| if srgb { c.map(srgb_to_linear) } else { *c })
        .sum();
    Texture {
        name: name.into(),
        width: w,
        height: h,
        average: sum / (w * h) as f32,
        texels: texels.into(),
        encoding,
        alphas,
    }
}

/// A tangent-space normal map of Gaussian bumps and dents of varied sizes on a 4×4 grid (no
/// symmetry in u or v, so that a flipped axis shows), x along +u, y up the image; the steepest
/// slope (the tangent of the most tilted normal) is `slope`.
fn bump_map(size: u32, slope: f32) -> Texture {
    // (centre u, centre v, σ, signed height), heights scaled below to the tilt.
    let mut bumps = Vec::new();
    for j in 0..4 {
        for i in 0..4 {
            let k = (i * 7 + j * 3) % 5;
            let sigma = 0.025 + 0.008 * k as f32;
            let sign = if (i + 2 * j) % 3 == 0 { -1.0 } else { 1.0 };
            let u = (i as f32 + 0.5 + 0.15 * (j as f32 - 1.5)) / 4.0;
            let v = (j as f32 + 0.5) / 4.0;
            bumps.push((u, v, sigma, sign));
        }
    }
    // A Gaussian's steepest slope is height/σ · e^(-1/2): each bump's height gives `slope`.
    let gradient = |u: f32, v: f32| {
        let mut g = Vec2::ZERO;
        for &(cu, cv, s, sign) in &bumps {
            let height = sign * slope * s * 0.5f32.exp();
            let d = Vec2::new(u - cu, v - cv);
            let e = (-d.length_squared() / (2.0 * s * s)).exp();
            g += -d / (s * s) * height * e;
        }
        g
    };
    texture(
        "bumps",
        (size, size),
        false,
        |u, v| {
            // Height h(u, v): n ∝ (−∂h/∂u, ∂h/∂v, 1), since tangent y runs up the image (−v).
            let g = gradient(u, v);
            let n = Vec3::new(-g.x, g.y, 1.0).normalize();
            (n + Vec3::ONE) * 0.5
        },
        None,
    )
}

/// The normal map's strength (glTF `normalTexture.scale`) in [`normal_mapped_setup`].
const NORMAL_SCALE: f32 = 0.8;

/// A diffuse or metal plane, glTF PBR style: base-colour texture, metallic-roughness texture
/// (a metal disc on a non-metal whose specular factor is 0, i.e. Lambertian; roughness varying
/// across u) and a bump normal map of strength [`NORMAL_SCALE`] whose steepest bent normal
/// leans `tilt` radians from the plane's, lit from the far left by a low point light.
fn normal_mapped_setup(width: u32, height: u32, spp: u32, tilt: f32) -> Setup {
    let mut plane = quad(
        "plane",
        Vec3::new(-2.0, 0.0, 2.0),
        Vec3::new(4.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, -4.0),
        0,
        true,
    );
    // v down the image = towards the camera: seen from above the image is not mirrored.
    plane.uvs = vec![
        Vec2::new(0.0, 1.0),
        Vec2::new(1.0, 1.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 0.0),
    ];
    snell::scene::tangents::generate(&mut plane).unwrap();
    let colour = texture(
        "colour",
        (128, 128),
        true,
        |u, v| Vec3::new(0.75 - 0.35 * u, 0.35 + 0.4 * v, 0.3 + 0.3 * u * v),
        None,
    );
    let metal_rough = texture(
        "metal-rough",
        (128, 128),
        false,
        |u, v| {
            let metal = (Vec2::new(u, v) - Vec2::new(0.68, 0.38)).length() < 0.22;
            Vec3::new(0.0, 0.3 + 0.5 * u, if metal { 1.0 } else { 0.0 })
        },
        None,
    );
    let normals = bump_map(256, tilt.tan() / NORMAL_SCALE);
    let pbr = Pbr {
        base: Vec3::ONE,
        metallic: 1.0,
        roughness: 1.0,
        ior: 1.5,
        transmission: 0.0,
        specular: 0.0,
        specular_color: Vec3::ONE,
        coat: Coat::NONE,
        ggx: GgxMode::Single,
    };
    let r = |i| TextureRef::new(i);
    let mut m = material("bumpy", pbr.model(), Vec3::ZERO, true);
    m.pbr = Some(pbr);
    m.textures = MaterialTextures {
        base_color: Some(r(0)),
        roughness: Some(ChannelRef {
            r: r(1),
            channel: Channel::G,
        }),
        metallic: Some(ChannelRef {
            r: r(1),
            channel: Channel::B,
        }),
        normal: Some(NormalMap {
            r: r(2),
            scale: NORMAL_SCALE,
        }),
        ..Default::default()
    };
    let scene = Scene {
        source: "normal-mapped plane (built in tests/mitsuba.rs)".into(),
        materials: vec![m],
        meshes: vec![plane],
        textures: vec![colour, metal_rough, normals],
        lights: vec![Light::Point {
            position: Vec3::new(-6.0, 2.2, -6.0),
            intensity: Vec3::new(500.0, 480.0, 450.0),
        }],
        environment: snell::scene::Environment::Constant(Vec3::new(0.08, 0.08, 0.09)),
        ..Default::default()
    };
    // Looking down steeply: view rays meet the plane at 42.7° or more. A bent normal turns a
    // view's reflection below the surface (where the renderers correct it differently) only
    // if it leans by more than half the view's elevation, so bumps of up to 20° never do;
    // `normal_map_tilt_sweep` measures steeper ones.
    let camera = camera(Vec3::new(0.0, 3.4, 1.2), Vec3::new(0.0, 0.0, -0.2), 40.0);
    path_setup(scene, camera, width, height, spp)
}

/// The back wall (z = −0.8) and the floor of the alpha card's and the light surface's scenes,
/// with materials `wall` and `floor`.
fn wall(material: u32) -> Mesh {
    quad(
        "wall",
        Vec3::new(-2.0, 0.0, -0.8),
        Vec3::new(4.0, 0.0, 0.0),
        Vec3::new(0.0, 2.5, 0.0),
        material,
        true,
    )
}

fn floor(material: u32) -> Mesh {
    quad(
        "floor",
        Vec3::new(-2.0, 0.0, 2.5),
        Vec3::new(4.0, 0.0, 0.0),
        Vec3::new(0.0, 0.0, -3.3),
        material,
        true,
    )
}

/// A leaf-shaped card cut out by its base-colour alpha (MASK), in front of a lit wall and
/// floor: the wall is seen through the holes and the card's shadow falls on both.
fn alpha_card_setup(width: u32, height: u32, spp: u32) -> Setup {
    let diffuse = |r, g, b| Bsdf::Diffuse {
        albedo: Vec3::new(r, g, b),
    };
    // A leaf: an ellipse tilted 30°, with two round holes, alpha blurred over about a texel
    // as an anti-aliased image is.
    let leaf = |u: f32, v: f32| {
        let p = Vec2::new(u - 0.5, v - 0.5);
        let (s, c) = 0.52f32.sin_cos();
        let q = Vec2::new(c * p.x + s * p.y, -s * p.x + c * p.y);
        let inside = 1.0 - ((q.x / 0.46).powi(2) + (q.y / 0.27).powi(2)).sqrt();
        let hole = |cx: f32, cy: f32, r: f32| (Vec2::new(u, v) - Vec2::new(cx, cy)).length() - r;
        let d = inside
            .min(hole(0.4, 0.45, 0.07))
            .min(hole(0.62, 0.58, 0.05));
        (0.5 + d * 40.0).clamp(0.0, 1.0)
    };
    let colour = texture(
        "leaf",
        (64, 64),
        true,
        |u, v| Vec3::new(0.25 + 0.3 * u, 0.55 + 0.2 * v, 0.15),
        Some(&leaf),
    );
    let mut card = material("leaf", diffuse(1.0, 1.0, 1.0), Vec3::ZERO, true);
    card.textures.base_color = Some(TextureRef::new(0));
    card.alpha = Alpha::Mask {
        factor: 1.0,
        cutoff: 0.5,
    };
    let mut card_mesh = quad(
        "card",
        Vec3::new(-0.7, 0.15, 0.4),
        Vec3::new(1.4, 0.0, 0.0),
        Vec3::new(0.0, 1.4, 0.0),
        2,
        true,
    );
    card_mesh.uvs = vec![
        Vec2::new(0.0, 1.0),
        Vec2::new(1.0, 1.0),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, 0.0),
    ];
    let scene = Scene {
        source: "alpha-masked card (built in tests/mitsuba.rs)".into(),
        materials: vec![
            material("wall", diffuse(0.7, 0.65, 0.6), Vec3::ZERO, true),
            material("floor", diffuse(0.5, 0.55, 0.6), Vec3::ZERO, true),
            card,
        ],
        meshes: vec![wall(0), floor(1), card_mesh],
        textures: vec![colour],
        lights: vec![Light::Point {
            position: Vec3::new(1.0, 2.0, 2.4),
            intensity: Vec3::new(9.0, 8.7, 8.2),
        }],
        environment: snell::scene::Environment::Constant(Vec3::new(0.05, 0.05, 0.06)),
        ..Default::default()
    };
    let camera = camera(Vec3::new(-0.4, 1.0, 3.4), Vec3::new(0.0, 0.75, 0.0), 40.0);
    path_setup(scene, camera, width, height, spp)
}

/// A light's surface (`Alpha::Light`, a Blender area light as the add-on exports it): a panel
/// emitting down, seen from below, with a point light just above it whose light reaches the
/// floor and wall through it. Exported as a `mask` of opacity 0 carrying the area emitter.
fn light_surface_setup(width: u32, height: u32, spp: u32) -> Setup {
    let diffuse = |r, g, b| Bsdf::Diffuse {
        albedo: Vec3::new(r, g, b),
    };
    let mut panel = material(
        "panel",
        diffuse(0.0, 0.0, 0.0),
        Vec3::new(3.0, 2.8, 2.5),
        false,
    );
    panel.alpha = Alpha::Light;
    let scene = Scene {
        source: "a light's surface (built in tests/mitsuba.rs)".into(),
        materials: vec![
            material("wall", diffuse(0.7, 0.65, 0.6), Vec3::ZERO, true),
            material("floor", diffuse(0.5, 0.55, 0.6), Vec3::ZERO, true),
            panel,
        ],
        meshes: vec![
            wall(0),
            floor(1),
            // Front (u × v) facing down.
            quad(
                "panel",
                Vec3::new(-0.5, 1.6, -0.3),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 0.0, 0.8),
                2,
                false,
            ),
        ],
        lights: vec![Light::Point {
            position: Vec3::new(0.0, 1.75, 0.1),
            intensity: Vec3::new(3.0, 2.9, 2.7),
        }],
        ..Default::default()
    };
    let camera = camera(Vec3::new(-0.4, 1.0, 3.4), Vec3::new(0.0, 0.9, 0.0), 45.0);
    path_setup(scene, camera, width, height, spp)
}

#[test]
fn light_surface_panel() {
    textured(
        "light_surface_panel",
        light_surface_setup(128, 96, TEXTURED_SPP),
        &[
            "<integrator type=\"volpath\">",
            "<bsdf type=\"mask\"",
            "<emitter type=\"area\"",
        ],
    );
}

/// snell against Mitsuba on its own export of `setup`, with the rough spheres' criteria.
fn textured(label: &str, setup: Setup, expect_in_xml: &[&str]) {
    let _ = mitsuba_python();
    eprintln!("{label}:");
    let t = Instant::now();
    let dir = work_dir(label);
    let snell = snell_passes_in_process(&setup, 1, &dir);
    let mitsuba = mitsuba_passes_of_export(&setup, setup.spp, &dir);
    let xml = std::fs::read_to_string(dir.join("export/scene.xml")).unwrap();
    for s in expect_in_xml {
        assert!(xml.contains(s), "{label}: the export has no {s}");
    }
    for w in snell::export::mitsuba::export_limits(&setup) {
        eprintln!("{label}: export limit: {w}");
    }
    let a = agreement(label, &dir, &snell, &mitsuba);
    eprintln!("{label}: {:.1} s", t.elapsed().as_secs_f64());
    assert_rough_agree(label, &a);
}

#[test]
fn normal_mapped_plane() {
    let setup = normal_mapped_setup(160, 120, TEXTURED_SPP, NORMAL_TILT.to_radians());
    // MikkTSpace on this layout: bitangent = +normal × tangent, the frame Mitsuba builds.
    assert!(setup.scene.meshes[0].tangents.iter().all(|t| t.w > 0.0));
    textured(
        "normal_mapped_plane",
        setup,
        &[
            "<bsdf type=\"normalmap\"",
            "<bsdf type=\"blendbsdf\"",
            "name=\"roughness\"",
            "name=\"base_color\"",
        ],
    );
}

#[test]
fn alpha_masked_card() {
    textured(
        "alpha_masked_card",
        alpha_card_setup(128, 96, TEXTURED_SPP),
        &[
            "<integrator type=\"volpath\">",
            "<bsdf type=\"mask\"",
            "name=\"opacity\"",
        ],
    );
}

/// Not a check: how far the renderers part as the bumps steepen, through their treatments of
/// bent normals that turn a view's reflection below the surface (Mitsuba flips them, snell
/// corrects them as Cycles does). `cargo test --profile fast-test --test mitsuba
/// normal_map_tilt_sweep -- --ignored --nocapture`
#[test]
#[ignore]
fn normal_map_tilt_sweep() {
    let _ = mitsuba_python();
    for tilt in [10.0f32, 20.0, 30.0, 40.0, 50.0] {
        let label = format!("normal_map_tilt_{tilt}");
        let setup = normal_mapped_setup(160, 120, TEXTURED_SPP, tilt.to_radians());
        let dir = work_dir(&label);
        let snell = snell_passes_in_process(&setup, 1, &dir);
        let mitsuba = mitsuba_passes_of_export(&setup, setup.spp, &dir);
        agreement(&label, &dir, &snell, &mitsuba);
    }
}
