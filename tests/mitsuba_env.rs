//! The environment light against Mitsuba 3 on snell's export (`envmap` emitter, `envmap.exr`):
//! - orientation: a map black but for one small blob, seen in a mirror sphere, for several
//!   `--env-rotate` turns; the blob's image lands on the same pixel in both renderers and where
//!   the reflection law puts it;
//! - agreement: spheres on a plane lit only by a generated high-contrast sky (gradient, small
//!   very bright sun, darker ground), at a strength ≠ 1 and a turn ≠ 0: mean brightness within
//!   1 %, the block z-test of `tests/mitsuba.rs`, and 8×8 block error below 2 % (the issue's).
//!
//! Mitsuba is required, never skipped (`SNELL_MITSUBA_PYTHON`, as for `tests/mitsuba.rs`).
//! Images, previews and numbers are kept under `target/tmp/mitsuba/TEST/`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

use glam::{DVec3, Vec2, Vec3};
use snell::render::Setup;
use snell::scene::{Bsdf, Camera, EnvMap, Environment, Material, Mesh, Scene, Sphere};

#[path = "support/images.rs"]
mod images;
#[path = "support/metrics.rs"]
mod metrics;
#[path = "support/mitsuba.rs"]
mod mitsuba;
#[path = "support/scratch.rs"]
mod scratch;

use images::write_exr;
use mitsuba::*;

/// An sRGB PNG of `img` scaled by `exposure`, for looking at.
fn preview(img: &Image, exposure: f32, path: &Path) {
    let enc = |v: f32| {
        (snell::output::png::srgb_encode((v * exposure).clamp(0.0, 1.0)) * 255.0).round() as u8
    };
    let out = image::RgbImage::from_fn(img.w, img.h, |x, y| {
        let p = img.px[(y * img.w + x) as usize];
        image::Rgb([enc(p[0]), enc(p[1]), enc(p[2])])
    });
    out.save(path).unwrap();
}

// ---------------------------------------------------------------------------------------------
// Orientation: a 2×2 blob off every axis (u ≈ 0.3, v ≈ 0.36, so that a mirrored u or v, a
// turn the wrong way or a quarter turn off all move it), in a mirror sphere seen from above.
// Through the CLI, so that `export-mitsuba` is shown to take --env, --env-strength and
// --env-rotate as `render` does.

const BLOB_MAP: (usize, usize) = (128, 64);
/// The blob's top-left texel (column, row); its centre is at texel corner (39, 23).
const BLOB_AT: (usize, usize) = (38, 22);
const BLOB_RADIANCE: f32 = 40.0;
const ORIENT_STRENGTH: f32 = 2.5;
const ORIENT_SIZE: u32 = 96;
const ORIENT_FROM: Vec3 = Vec3::new(0.0, 4.0, 1.2);
const ORIENT_FOV_DEG: f32 = 32.0;

/// A mirror sphere of radius 1 at the origin as OBJ + MTL (a smooth UV sphere, which the
/// loader turns into an analytic sphere).
fn write_mirror_sphere_obj(dir: &Path) -> PathBuf {
    let (pos, nrm, tris) = snell::scene::spheres::uv_sphere(DVec3::ZERO, 1.0, 96, 48);
    let mut obj = String::from("mtllib mirror.mtl\no mirror_ball\nusemtl mirror\n");
    for p in &pos {
        let _ = writeln!(obj, "v {} {} {}", p.x, p.y, p.z);
    }
    for n in &nrm {
        let _ = writeln!(obj, "vn {} {} {}", n.x, n.y, n.z);
    }
    for t in &tris {
        let [a, b, c] = t.map(|i| i + 1);
        let _ = writeln!(obj, "f {a}//{a} {b}//{b} {c}//{c}");
    }
    std::fs::write(
        dir.join("mirror.mtl"),
        "newmtl mirror\nKd 0 0 0\nKs 1 1 1\nillum 3\n",
    )
    .unwrap();
    let path = dir.join("mirror.obj");
    std::fs::write(&path, obj).unwrap();
    path
}

/// The luminance-weighted centroid (pixel units, origin at the top-left corner) of the pixels
/// whose luminance exceeds a tenth of the brightest, and the luminance summed over the image.
fn highlight(img: &Image) -> (Vec2, f32) {
    let lum = |p: [f32; 3]| 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    let peak = img.px.iter().map(|p| lum(*p)).fold(0.0f32, f32::max);
    let (mut sum, mut at) = (0.0f64, glam::DVec2::ZERO);
    for (i, p) in img.px.iter().enumerate() {
        let l = lum(*p);
        if l > 0.1 * peak {
            let (x, y) = ((i as u32 % img.w) as f64, (i as u32 / img.w) as f64);
            at += glam::DVec2::new(x + 0.5, y + 0.5) * l as f64;
            sum += l as f64;
        }
    }
    let total = img.px.iter().map(|p| lum(*p)).sum();
    ((at / sum.max(f64::MIN_POSITIVE)).as_vec2(), total)
}

/// Where the reflection law puts the blob's centre in the image: the film position whose
/// camera ray, reflected off the unit sphere, leaves along the blob's direction.
fn expected_highlight(rotate_deg: f32) -> Vec2 {
    let (w, h) = BLOB_MAP;
    let map = EnvMap {
        name: "blob".into(),
        width: w as u32,
        height: h as u32,
        texels: vec![Vec3::ZERO; w * h],
        strength: 1.0,
        rotation: rotate_deg.to_radians(),
    };
    let uv = Vec2::new(
        (BLOB_AT.0 + 1) as f32 / w as f32,
        (BLOB_AT.1 + 1) as f32 / h as f32,
    );
    let (target, _) = map.direction(uv);
    let cam = orientation_camera();
    let reflected = |pos: Vec2| -> f32 {
        let ray = snell::render::camera_ray(&cam, ORIENT_SIZE, ORIENT_SIZE, pos);
        let (o, d) = (ray.o, ray.d.normalize());
        // |o + t d| = 1, nearer root.
        let b = o.dot(d);
        let disc = b * b - (o.length_squared() - 1.0);
        if disc <= 0.0 {
            return -2.0;
        }
        let n = (o + d * (-b - disc.sqrt())).normalize();
        (d - 2.0 * d.dot(n) * n).dot(target)
    };
    // The best pixel centre, then a finer grid around it.
    let mut best = (Vec2::ZERO, -3.0f32);
    for y in 0..ORIENT_SIZE {
        for x in 0..ORIENT_SIZE {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let c = reflected(p);
            if c > best.1 {
                best = (p, c);
            }
        }
    }
    let centre = best.0;
    for b in -40..=40 {
        for a in -40..=40 {
            let p = centre + Vec2::new(a as f32, b as f32) * 0.025;
            let c = reflected(p);
            if c > best.1 {
                best = (p, c);
            }
        }
    }
    assert!(
        best.1 > 0.9999,
        "the blob is not seen in the sphere: {best:?}"
    );
    best.0
}

fn orientation_camera() -> Camera {
    camera(ORIENT_FROM, Vec3::ZERO, ORIENT_FOV_DEG)
}

#[test]
fn env_orientation_mirror_sphere() {
    let python = mitsuba_python();
    let dir = work_dir("env_orientation");
    let (w, h) = BLOB_MAP;
    let map = dir.join("blob.exr");
    let blob = |x: usize, y: usize| {
        (BLOB_AT.0..BLOB_AT.0 + 2).contains(&x) && (BLOB_AT.1..BLOB_AT.1 + 2).contains(&y)
    };
    write_exr(&map, w, h, |x, y| {
        if blob(x, y) {
            [BLOB_RADIANCE; 3]
        } else {
            [0.0; 3]
        }
    });
    let obj = write_mirror_sphere_obj(&dir);
    let size = ORIENT_SIZE.to_string();
    let from = format!("{},{},{}", ORIENT_FROM.x, ORIENT_FROM.y, ORIENT_FROM.z);
    let strength = ORIENT_STRENGTH.to_string();
    let fov = ORIENT_FOV_DEG.to_string();
    // snell's stratified pixel samples find the blob's flux to 0.05 % at 32 spp; Mitsuba's
    // independent ones to about 1 % (one σ) at 512.
    let (spp, mitsuba_spp) = (32u32, 512u32);
    let mut worst = (0.0f32, 0.0f32);
    for (k, rot) in [0.0f32, 40.0, 135.0, -70.0].into_iter().enumerate() {
        let rot_s = rot.to_string();
        let flags = [
            "--width",
            &size,
            "--height",
            &size,
            "--look-from",
            &from,
            "--look-at",
            "0,0,0",
            "--fov",
            &fov,
            "--integrator",
            "path",
            "--max-depth",
            "4",
            "--env",
            map.to_str().unwrap(),
            "--env-strength",
            &strength,
            "--env-rotate",
            &rot_s,
        ];
        let out = dir.join(format!("snell_{rot}.exr"));
        run(
            Command::new(SNELL)
                .arg("render")
                .arg(&obj)
                .arg("-o")
                .arg(&out)
                .args(flags)
                .args(["--spp", &spp.to_string(), "--aov", "none", "--quiet"]),
            &format!("snell render, turn {rot}°"),
        );
        let s = load(&out);
        let export = dir.join(format!("export_{rot}"));
        let xml = snell_export(&obj, &flags, spp, &export);
        let text = std::fs::read_to_string(&xml).unwrap();
        assert!(
            text.contains("<shape type=\"sphere\">"),
            "the ball is not an analytic sphere"
        );
        assert!(
            text.contains(&format!("<rotate y=\"1\" angle=\"{}\"/>", 90.0 - rot)),
            "turn {rot}°: the emitter's rotation is not 90 − {rot}"
        );
        if rot == 0.0 {
            // The map goes over as read, the strength as the emitter's `scale`, its rows
            // resampled for Mitsuba's row placement (odd rows are snell's texels;
            // `export::mitsuba` has the why).
            let (ew, eh, ex) = snell::compare::read_rgb_exr(export.join("envmap.exr")).unwrap();
            assert_eq!((ew as usize, eh as usize), (w, 2 * h + 1));
            for (y, x) in [
                (BLOB_AT.1, BLOB_AT.0),
                (BLOB_AT.1 + 1, BLOB_AT.0 + 1),
                (3, 7),
            ] {
                let want = if blob(x, y) { BLOB_RADIANCE } else { 0.0 };
                let got = ex[(2 * y + 1) * w + x];
                assert!(
                    got.iter().all(|c| (c - want).abs() <= 1e-6 * want),
                    "texel ({x}, {y}): {got:?}, want {want}"
                );
            }
            assert!(
                text.contains(&format!(
                    "<float name=\"scale\" value=\"{ORIENT_STRENGTH}\"/>"
                )),
                "the emitter's scale is not the strength"
            );
        }
        let m_out = dir.join(format!("mitsuba_{rot}.exr"));
        run(
            Command::new(&python)
                .arg(Path::new(ROOT).join("scripts/mitsuba_render.py"))
                .arg(&xml)
                .arg(&m_out)
                .args(["--spp", &mitsuba_spp.to_string()])
                .args(["--seed", &(k + 1).to_string()]),
            &format!("mitsuba, turn {rot}°"),
        );
        let m = load(&m_out);
        preview(&s, 1.0, &dir.join(format!("snell_{rot}.png")));
        preview(&m, 1.0, &dir.join(format!("mitsuba_{rot}.png")));

        let (cs, es) = highlight(&s);
        let (cm, em) = highlight(&m);
        let want = expected_highlight(rot);
        eprintln!(
            "turn {rot:>5}°: blob at snell {cs:.2}, mitsuba {cm:.2}, reflection law {want:.2}; \
             image sums {es:.3} / {em:.3}"
        );
        assert!(es > 0.0 && em > 0.0, "turn {rot}°: no blob in an image");
        assert!(
            cs.distance(cm) <= 1.0,
            "turn {rot}°: the blob is at {cs} in snell's image, at {cm} in Mitsuba's"
        );
        assert!(
            cs.distance(want) <= 1.0,
            "turn {rot}°: the blob is at {cs} in snell's image, the reflection law puts it at \
             {want}"
        );
        // The same light arrives (the strength applied once, as the emitter's scale): the blob's flux
        // through the mirror matches, up to Mitsuba's noise.
        assert!(
            (es / em - 1.0).abs() < 0.05,
            "turn {rot}°: the blob's summed luminance is {es} in snell, {em} in Mitsuba"
        );
        worst.0 = worst.0.max(cs.distance(cm));
        worst.1 = worst.1.max(cs.distance(want));
    }
    eprintln!(
        "orientation: largest offset snell–Mitsuba {:.2} px, snell–reflection law {:.2} px",
        worst.0, worst.1
    );
}

// ---------------------------------------------------------------------------------------------
// Agreement under a high-contrast sky.

const SKY_MAP: (usize, usize) = (256, 128);
const SKY_STRENGTH: f32 = 1.7;
const SKY_ROTATE_DEG: f32 = 60.0;
/// The sun's centre (u, v) and angular radius.
const SUN_UV: (f32, f32) = (0.62, 0.3);
const SUN_RADIUS_DEG: f32 = 2.5;
const SUN_RADIANCE: f32 = 3000.0;
/// snell's samples per pixel (the figure); Mitsuba's reference takes more.
const SKY_SPP: u32 = 256;
const SKY_REFERENCE_SPP: u32 = 1024;
const SKY_BLOCK_TOL: f64 = 0.02;

/// A sky of w × h texels at texel centres: a gradient from a pale horizon to a deep blue
/// zenith, a darker brown ground, and a sun disc.
fn write_sky(path: &Path) {
    let (w, h) = SKY_MAP;
    // The direction of map coordinates (u, v): `EnvMap::direction` reads only the turn.
    let sun = {
        let m = EnvMap {
            name: String::new(),
            width: 1,
            height: 1,
            texels: vec![],
            strength: 1.0,
            rotation: 0.0,
        };
        move |u: f32, v: f32| m.direction(Vec2::new(u, v)).0
    };
    let sun_dir = sun(SUN_UV.0, SUN_UV.1);
    let cos_sun = SUN_RADIUS_DEG.to_radians().cos();
    write_exr(path, w, h, |x, y| {
        let (u, v) = ((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
        if sun(u, v).dot(sun_dir) >= cos_sun {
            return [SUN_RADIANCE, 0.92 * SUN_RADIANCE, 0.8 * SUN_RADIANCE];
        }
        let elevation = 0.5 - v; // up to 0.5 at the zenith
        if elevation >= 0.0 {
            let t = (2.0 * elevation).powf(0.6);
            let horizon = Vec3::new(0.9, 0.85, 0.8);
            let zenith = Vec3::new(0.12, 0.25, 0.7);
            // A brighter band away from the sun's side, so that the turn shows off the sun too.
            let band = 1.0 + 0.6 * (std::f32::consts::TAU * u).cos().max(0.0);
            (horizon.lerp(zenith, t) * band).to_array()
        } else {
            let t = (-2.0 * elevation).min(1.0);
            Vec3::new(0.12, 0.09, 0.06)
                .lerp(Vec3::new(0.05, 0.04, 0.03), t)
                .to_array()
        }
    });
}

fn quad(name: &str, corner: Vec3, u: Vec3, v: Vec3, material: u32) -> Mesh {
    let n = u.cross(v).normalize();
    Mesh {
        name: name.into(),
        positions: vec![corner, corner + u, corner + u + v, corner + v],
        normals: vec![n; 4],
        uvs: vec![],
        tangents: Vec::new(),
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material,
    }
}

fn material(name: &str, bsdf: Bsdf, double_sided: bool) -> Material {
    Material {
        name: name.into(),
        bsdf,
        double_sided,
        ..Material::default_grey()
    }
}

fn sky_setup(env: EnvMap, width: u32, height: u32, spp: u32) -> Setup {
    let scene = Scene {
        source: "spheres under a sky (built in tests/mitsuba_env.rs)".into(),
        materials: vec![
            material(
                "ground",
                Bsdf::Diffuse {
                    albedo: Vec3::new(0.5, 0.5, 0.45),
                },
                true,
            ),
            material(
                "clay",
                Bsdf::Diffuse {
                    albedo: Vec3::new(0.75, 0.45, 0.3),
                },
                false,
            ),
            material(
                "mirror",
                Bsdf::Mirror {
                    color: Vec3::new(0.95, 0.93, 0.9),
                },
                false,
            ),
        ],
        meshes: vec![quad(
            "ground",
            Vec3::new(-4.0, 0.0, 4.0),
            Vec3::new(8.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -8.0),
            0,
        )],
        spheres: vec![
            Sphere {
                name: "clay".into(),
                center: Vec3::new(-0.6, 0.5, 0.0),
                radius: 0.5,
                material: 1,
            },
            Sphere {
                name: "mirror".into(),
                center: Vec3::new(0.6, 0.5, -0.2),
                radius: 0.5,
                material: 2,
            },
        ],
        environment: Environment::Map(Arc::new(env)),
        ..Default::default()
    };
    let camera = camera(Vec3::new(0.3, 1.4, 3.4), Vec3::new(0.0, 0.45, 0.0), 40.0);
    path_setup(scene, camera, width, height, spp)
}

#[test]
fn env_agreement_spheres_under_a_sky() {
    let _ = mitsuba_python();
    let label = "env_sky_agreement";
    eprintln!("{label}:");
    let dir = work_dir(label);
    let file = dir.join("sky.exr");
    write_sky(&file);
    let env = EnvMap::load(&file, SKY_STRENGTH, SKY_ROTATE_DEG).unwrap();
    let setup = sky_setup(env, 128, 96, SKY_SPP);
    let snell = snell_passes_in_process(&setup, 1, &dir);
    let mitsuba = mitsuba_passes_of_export(&setup, SKY_REFERENCE_SPP, &dir);
    let a = agreement(label, &dir, &snell, &mitsuba);
    preview(&snell.mean(), 0.3, &dir.join("snell.png"));
    preview(&mitsuba.mean(), 0.3, &dir.join("mitsuba.png"));
    // The Mitsuba tests' block z-test (also brightness within 1 %, non-finite pixels), then
    // the block error.
    assert_agree(label, &a);
    metrics::assert_block_error(label, &a.metrics, SKY_BLOCK_TOL);
}
