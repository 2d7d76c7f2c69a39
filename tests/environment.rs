//! The environment light: furnaces (a white sphere under a uniform environment gives 1),
//! maps read from `.exr` and `.hdr` files with their strength and turn, and the errors a bad
//! map gives.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::{DMat4, DVec3, Vec3};
use snell::render::{self, IntegratorKind, RenderOptions, Setup};
use snell::scene::{Bsdf, Camera, EnvMap, Environment, GgxMode, Material, Scene};

#[path = "support/geometry.rs"]
mod geometry;
#[path = "support/images.rs"]
mod images;
#[path = "support/scratch.rs"]
mod scratch;

use images::write_exr;

fn material(bsdf: Bsdf) -> Material {
    Material {
        name: "white".into(),
        bsdf,
        ..Material::default_grey()
    }
}

/// A unit sphere of `bsdf` at the origin, 15 pixels across the middle of a 24² image.
fn sphere(bsdf: Bsdf, env: Environment) -> Setup {
    let mut b = geometry::builder();
    let m = b.add_material(material(bsdf));
    geometry::add_sphere(
        &mut b,
        geometry::SphereModel::Analytic,
        DMat4::IDENTITY,
        DVec3::ZERO,
        1.0,
        m,
    );
    let mut scene: Scene = b.finish().unwrap();
    // The builder applies the load options' GGX mode to every material: set it after.
    scene.materials[m as usize].bsdf = bsdf;
    scene.environment = env;
    let camera =
        Camera::look_at("cam", Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, Vec3::Y, 0.8).unwrap();
    Setup {
        scene,
        camera,
        width: 24,
        height: 24,
        spp: 64,
        integrator: IntegratorKind::Path,
        max_depth: 64,
        seed: 7,
        sampler: Default::default(),
    }
}

/// Mean of the pixels whose centre sees the sphere (the inner 8 × 8), and the largest
/// deviation of one of them from `target`.
fn sphere_pixels(s: &Setup, target: f32) -> (f32, f32) {
    let (film, _) = render::render(s, &RenderOptions::default()).unwrap();
    let (mut sum, mut worst, mut n) = (0.0f32, 0.0f32, 0);
    for y in 8..16 {
        for x in 8..16 {
            let p = film.beauty[(y * film.width() + x) as usize];
            for c in &p[..3] {
                sum += c;
                worst = worst.max((c - target).abs());
                n += 1;
            }
        }
    }
    (sum / n as f32, worst)
}

/// A scratch directory of the test's own (tests run in parallel; each empties its own).
fn dir(test: &str) -> PathBuf {
    scratch::fresh(&format!("environment-{test}"))
}

#[test]
fn white_diffuse_sphere_in_a_uniform_environment_is_one_everywhere() {
    let white = Bsdf::Diffuse { albedo: Vec3::ONE };
    let (mean, worst) = sphere_pixels(&sphere(white, Environment::Constant(Vec3::ONE)), 1.0);
    println!("constant: mean {mean:.5}, worst pixel off by {worst:.5}");
    // A convex white Lambertian reflects once and escapes: 1, up to the noise of weighing
    // light and BSDF samples against each other.
    assert!((mean - 1.0).abs() < 3e-3 && worst < 0.05, "{mean} {worst}");

    // The same through a map file: uniform radiance 0.5 at strength 2.
    let d = dir("uniform");
    let file = d.join("uniform.exr");
    write_exr(&file, 32, 16, |_, _| [0.5; 3]);
    let map = EnvMap::load(&file, 2.0, 30.0).unwrap();
    assert_eq!((map.width, map.height, map.strength), (32, 16, 2.0));
    let (mean, worst) = sphere_pixels(&sphere(white, Environment::Map(Arc::new(map))), 1.0);
    println!("map: mean {mean:.5}, worst pixel off by {worst:.5}");
    assert!((mean - 1.0).abs() < 3e-3 && worst < 0.05, "{mean} {worst}");
}

#[test]
fn white_rough_metal_in_a_uniform_environment_keeps_its_energy_with_multiscatter() {
    for roughness in [0.3f32, 0.8] {
        let metal = Bsdf::metal(Vec3::ONE, roughness).with_ggx(GgxMode::Multiscatter);
        let (mean, _) = sphere_pixels(&sphere(metal, Environment::Constant(Vec3::ONE)), 1.0);
        println!("rough metal {roughness}: mean {mean:.5}");
        assert!((mean - 1.0).abs() < 0.01, "roughness {roughness}: {mean}");
        let single = Bsdf::metal(Vec3::ONE, roughness).with_ggx(GgxMode::Single);
        let (lost, _) = sphere_pixels(&sphere(single, Environment::Constant(Vec3::ONE)), 1.0);
        println!("rough metal {roughness}, single scatter: mean {lost:.5}");
        assert!(
            lost < mean - 0.005,
            "single scattering loses energy: {lost} vs {mean}"
        );
    }
}

#[test]
fn a_map_lights_by_direction_and_turns_about_up() {
    // Bright upper half (+Y), dark lower half: a diffuse sphere is brighter on top.
    let d = dir("sky");
    let file = d.join("sky.exr");
    write_exr(
        &file,
        64,
        32,
        |_, y| if y < 16 { [2.0; 3] } else { [0.1; 3] },
    );
    let map = EnvMap::load(&file, 1.0, 0.0).unwrap();
    let s = sphere(
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.8),
        },
        Environment::Map(Arc::new(map)),
    );
    let (film, _) = render::render(&s, &RenderOptions::default()).unwrap();
    let at = |x: u32, y: u32| film.beauty[(y * film.width() + x) as usize][1];
    assert!(
        at(12, 6) > 3.0 * at(12, 18),
        "top {} bottom {}",
        at(12, 6),
        at(12, 18)
    );
    // The direction a texel stands for turns with --env-rotate about +Y.
    let turned = EnvMap::load(&file, 1.0, 90.0).unwrap();
    let uv0 = EnvMap::load(&file, 1.0, 0.0).unwrap().uv(Vec3::NEG_Z);
    let uv1 = turned.uv(Vec3::X);
    assert!((uv0 - uv1).length() < 1e-5, "{uv0} {uv1}");
}

#[test]
fn bad_maps_are_clear_errors() {
    let d = dir("bad");
    let nan = d.join("nan.exr");
    write_exr(&nan, 8, 4, |x, y| {
        if (x, y) == (3, 2) {
            [f32::NAN, 0.0, 0.0]
        } else {
            [1.0; 3]
        }
    });
    let e = EnvMap::load(&nan, 1.0, 0.0).unwrap_err().to_string();
    assert!(e.contains("nan.exr") && e.contains("texel (3, 2)"), "{e}");
    let neg = d.join("neg.exr");
    write_exr(
        &neg,
        8,
        4,
        |x, _| if x == 5 { [-1.0, 0.0, 0.0] } else { [1.0; 3] },
    );
    let e = EnvMap::load(&neg, 1.0, 0.0).unwrap_err().to_string();
    assert!(e.contains("texel (5, 0)") && e.contains("negative"), "{e}");
    let png = d.join("sky.png");
    std::fs::write(&png, b"not a map").unwrap();
    let e = EnvMap::load(&png, 1.0, 0.0).unwrap_err().to_string();
    assert!(e.contains(".exr or .hdr"), "{e}");
    let broken = d.join("broken.hdr");
    std::fs::write(&broken, b"#?RADIANCE\ngarbage").unwrap();
    let e = EnvMap::load(&broken, 1.0, 0.0).unwrap_err().to_string();
    assert!(e.contains("broken.hdr") && e.contains("unreadable"), "{e}");
    let missing = d.join("missing.exr");
    assert!(EnvMap::load(&missing, 1.0, 0.0).is_err());
    assert!(EnvMap::load(&nan, -1.0, 0.0).is_err(), "negative strength");
}

/// EXR and HDR are read for the environment only: as a material texture an EXR stays
/// unsupported (a warning, the factor alone), as glTF allows PNG and JPEG.
#[test]
fn float_images_are_not_material_textures() {
    let d = dir("texture");
    let file = d.join("t.exr");
    write_exr(&file, 4, 2, |_, _| [0.5; 3]);
    let bytes = std::fs::read(&file).unwrap();
    let got = snell::scene::texture::load_texture("t.exr", "t.exr", None, &bytes).unwrap();
    assert!(
        matches!(got, snell::scene::texture::ImageCheck::Unsupported(ref f) if f == "OpenExr"),
        "{got:?}"
    );
}

/// `--film-transparent`: camera rays that see only the environment leave RGB 0 and alpha 0,
/// while the environment still lights the sphere and shows in a mirror, in both integrators.
#[test]
fn a_transparent_film_hides_the_environment_from_camera_rays_only() {
    let env = Environment::Constant(Vec3::new(0.5, 0.25, 1.0));
    let white = Bsdf::Diffuse { albedo: Vec3::ONE };
    let mirror = Bsdf::Mirror { color: Vec3::ONE };
    for kind in [IntegratorKind::Path, IntegratorKind::Whitted] {
        for (bsdf, what) in [(white, "white"), (mirror, "mirror")] {
            let mut s = sphere(bsdf, env.clone());
            s.integrator = kind;
            s.max_depth = kind.default_max_depth();
            let (shown, _) = render::render(&s, &RenderOptions::default()).unwrap();
            s.scene.film_transparent = true;
            let (film, _) = render::render(&s, &RenderOptions::default()).unwrap();
            let w = film.width();
            let px = |f: &snell::film::Film, x: u32, y: u32| f.beauty[(y * w + x) as usize];
            // A corner sees only the environment; the centre sees the sphere.
            assert_eq!(px(&film, 0, 0), [0.0; 4], "{kind:?} {what}: corner");
            assert_eq!(px(&shown, 0, 0), [0.5, 0.25, 1.0, 0.0], "{kind:?} {what}");
            let (c, c0) = (px(&film, 12, 12), px(&shown, 12, 12));
            assert_eq!(c[3], 1.0, "{kind:?} {what}: the sphere is opaque");
            // The sphere's pixels are what they were: the same sample streams, and the
            // environment still reaches them after a bounce.
            assert_eq!(c, c0, "{kind:?} {what}: centre");
            if what == "mirror" || kind == IntegratorKind::Path {
                assert!(c[2] > 0.5, "{kind:?} {what}: lit by the environment, {c:?}");
            }
        }
    }
}

#[path = "support/env_mis.rs"]
mod env_mis;

/// The variance check on the sky room: a sun of 1.5° radius gives most of the light,
/// which BSDF sampling alone rarely finds. MIS with the environment sampled as a light has at
/// least 10× lower relMSE at the same spp (measured: see `docs/environment.md`).
#[test]
fn sampling_the_environment_beats_bsdf_sampling_alone_tenfold() {
    let size = 48;
    let reference = env_mis::render_rgb(&env_mis::sky_room(size, 1024, 1), false);
    let (mis, bsdf) = env_mis::rel_mse_pair(size, 16, &reference);
    println!(
        "16 spp: relMSE {mis:.3e} with MIS, {bsdf:.3e} with BSDF sampling alone ({:.1}×)",
        bsdf / mis
    );
    assert!(bsdf > 10.0 * mis, "MIS {mis:.3e} vs BSDF alone {bsdf:.3e}");
}

/// The flag end to end: the sky room with `--film-transparent` shows black sky above the back
/// wall, the lit room below it, and the render summary names the environment.
#[test]
fn film_transparent_from_the_command_line() {
    let d = dir("cli");
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let out = d.join("nested/folder/sky.exr");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("render")
        .arg(models.join("room-sky.gltf"))
        .arg("--env")
        .arg(models.join("sky.hdr"))
        .args(["--film-transparent", "--width", "32", "--spp", "8", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("environment 'sky.hdr'"), "{stderr}");
    // `snell info` names the environment it is given, and says how to give one.
    let info = |extra: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_snell"))
            .arg("info")
            .arg(models.join("room-sky.gltf"))
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success());
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let sky = models.join("sky.hdr");
    let named = info(&["--env", sky.to_str().unwrap(), "--env-rotate", "30"]);
    assert!(
        named.contains("environment: 'sky.hdr' (512×256, strength 1, rotation 30.0°)"),
        "{named}"
    );
    assert!(info(&[]).contains("environment: none (glTF and OBJ carry none: --env"));
    let (w, _, px) = snell::compare::read_rgb_exr(&out).unwrap();
    // The middle of the top row sees only the sky (its ends, the tops of the side walls);
    // the middle row sees the room.
    let sky = &px[8..(w - 8) as usize];
    assert!(sky.iter().all(|p| *p == [0.0; 3]), "{sky:?}");
    let mid = &px[(16 * w) as usize..(17 * w) as usize];
    assert!(mid.iter().all(|p| p.iter().sum::<f32>() > 0.0), "{mid:?}");
}
