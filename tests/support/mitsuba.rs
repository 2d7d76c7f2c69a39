//! The machinery of the Mitsuba agreement tests (`tests/mitsuba.rs`, `tests/mitsuba_env.rs`):
//! renders by snell and by Mitsuba (through `snell export-mitsuba` and
//! `scripts/mitsuba_render.py`) as K independent passes each, and their comparison (block
//! z-test, the metrics). Included with `#[path]`; the including crate also declares
//! `mod scratch` (`support/scratch.rs`) and `mod metrics` (`support/metrics.rs`).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use glam::Vec3;
use snell::compare::{compare, read_rgb_exr, write_heatmap, Metrics};
use snell::render::{IntegratorKind, RenderOptions, Setup};
use snell::scene::{Camera, Scene};

use crate::{metrics, scratch};

pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");
pub const SNELL: &str = env!("CARGO_BIN_EXE_snell");

/// Independent passes per renderer; each pass takes spp / PASSES samples per pixel.
pub const PASSES: u32 = 8;
/// Largest allowed mean of z² over the blocks (≈ 1.2 expected without bias).
pub const Z2_MEAN_MAX: f64 = 1.75;
/// Largest allowed |z| of a single block.
pub const Z_MAX: f64 = 6.0;
/// Largest allowed deviation of the mean brightness ratio from 1.
pub const BRIGHTNESS_TOL: f64 = 0.01;
/// Relative difference of two block means that counts as equal whatever the noise estimate
/// says (noise-free blocks such as a constant background).
pub const BLOCK_REL_FLOOR: f64 = 1e-4;

pub fn mitsuba_python() -> PathBuf {
    match std::env::var_os("SNELL_MITSUBA_PYTHON") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => panic!(
            "SNELL_MITSUBA_PYTHON is not set. These tests compare snell with Mitsuba 3: run \
             `bash scripts/test.sh`, which installs Mitsuba into .venv and sets it (or point \
             SNELL_MITSUBA_PYTHON at a Python that can `import mitsuba`)."
        ),
    }
}

pub fn work_dir(name: &str) -> PathBuf {
    scratch::fresh(&format!("mitsuba/{name}"))
}

pub fn model(name: &str) -> PathBuf {
    let p = Path::new(ROOT).join("models").join(name);
    assert!(p.is_file(), "{} is missing", p.display());
    p
}

/// Runs a command to success and returns its stdout; failure shows everything.
pub fn run(cmd: &mut Command, what: &str) -> String {
    let t = Instant::now();
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot start {:?}: {e}", cmd.get_program()));
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{:?}\nstdout:\n{}\nstderr:\n{}",
        out.status,
        cmd,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("  {what}: {:.1} s", t.elapsed().as_secs_f64());
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A linear RGB image.
#[derive(Clone)]
pub struct Image {
    pub w: u32,
    pub h: u32,
    pub px: Vec<[f32; 3]>,
}

pub fn load(path: &Path) -> Image {
    let (w, h, px) =
        read_rgb_exr(path).unwrap_or_else(|e| panic!("reading {}: {e}", path.display()));
    Image { w, h, px }
}

pub fn save(img: &Image, path: &Path) {
    let w = img.w as usize;
    exr::prelude::write_rgb_file(path, w, img.h as usize, |x, y| {
        let p = img.px[y * w + x];
        (p[0], p[1], p[2])
    })
    .unwrap();
}

/// K independent renders of one scene by one renderer.
pub struct Passes {
    pub images: Vec<Image>,
}

impl Passes {
    pub fn size(&self) -> (u32, u32) {
        (self.images[0].w, self.images[0].h)
    }

    pub fn mean(&self) -> Image {
        let k = self.images.len() as f64;
        let first = &self.images[0];
        let px = (0..first.px.len())
            .map(|i| {
                [0, 1, 2].map(|c| {
                    (self.images.iter().map(|im| im.px[i][c] as f64).sum::<f64>() / k) as f32
                })
            })
            .collect();
        Image {
            w: first.w,
            h: first.h,
            px,
        }
    }

    /// Per 8×8 block (row-major, partial blocks included): the mean over passes of the
    /// channel-averaged block mean, and the variance of that mean estimated from the passes.
    pub fn block_stats(&self) -> Vec<(f64, f64)> {
        let (w, h) = self.size();
        let (w, h, b) = (w as usize, h as usize, 8usize);
        let k = self.images.len() as f64;
        let mut out = Vec::new();
        for by in (0..h).step_by(b) {
            for bx in (0..w).step_by(b) {
                let per_pass: Vec<f64> = self
                    .images
                    .iter()
                    .map(|im| {
                        let mut sum = 0.0;
                        let mut n = 0usize;
                        for y in by..(by + b).min(h) {
                            for x in bx..(bx + b).min(w) {
                                let p = im.px[y * w + x];
                                sum += (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0;
                                n += 1;
                            }
                        }
                        sum / n as f64
                    })
                    .collect();
                let mean = per_pass.iter().sum::<f64>() / k;
                let var = per_pass.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (k - 1.0);
                out.push((mean, var / k));
            }
        }
        out
    }
}

/// `flags` without `--spp`: every pass gets `--spp spp/PASSES` and its own seed.
pub fn snell_passes(scene: &Path, flags: &[&str], spp: u32, seed0: u64, dir: &Path) -> Passes {
    let per = (spp / PASSES).max(1).to_string();
    let images = (0..PASSES as u64)
        .map(|k| {
            let seed = seed0 + k;
            let out = dir.join(format!("snell_{seed}.exr"));
            run(
                Command::new(SNELL)
                    .arg("render")
                    .arg(scene)
                    .arg("-o")
                    .arg(&out)
                    .args(flags)
                    .args(["--spp", &per, "--seed", &seed.to_string(), "--quiet"]),
                &format!("snell render seed {seed}"),
            );
            load(&out)
        })
        .collect();
    Passes { images }
}

pub fn snell_export(scene: &Path, flags: &[&str], spp: u32, dir: &Path) -> PathBuf {
    run(
        Command::new(SNELL)
            .arg("export-mitsuba")
            .arg(scene)
            .arg("-o")
            .arg(dir)
            .args(flags)
            .args(["--spp", &spp.to_string()]),
        "snell export-mitsuba",
    );
    let xml = dir.join("scene.xml");
    assert!(xml.is_file(), "export wrote no {}", xml.display());
    xml
}

/// Mitsuba's PASSES passes of `spp / PASSES` samples in one process (seeds `seed·PASSES + k`).
pub fn mitsuba_passes(xml: &Path, spp: u32, seed: u64, defines: &[String], dir: &Path) -> Passes {
    let pass_dir = dir.join(format!("mitsuba_passes_{seed}"));
    let mut cmd = Command::new(mitsuba_python());
    cmd.arg(Path::new(ROOT).join("scripts/mitsuba_render.py"))
        .arg(xml)
        .arg(dir.join(format!("mitsuba_{seed}.exr")))
        .args(["--spp", &spp.to_string()])
        .args(["--passes", &PASSES.to_string()])
        .arg("--pass-images")
        .arg(&pass_dir)
        .args(["--seed", &seed.to_string()]);
    for d in defines {
        cmd.args(["-D", d]);
    }
    run(&mut cmd, &format!("mitsuba ({PASSES} passes)"));
    let images = (0..PASSES)
        .map(|k| load(&pass_dir.join(format!("pass_{k}.exr"))))
        .collect();
    Passes { images }
}

/// The verdict of one comparison of two renderers' pass sets.
pub struct Agreement {
    /// Metrics of the test mean against the reference mean (the numbers).
    pub metrics: Metrics,
    pub z2_mean: f64,
    pub z_max: f64,
    /// Pixel position (x, y) of the block with the largest |z|.
    pub z_max_at: (u32, u32),
}

pub fn agreement(label: &str, dir: &Path, test: &Passes, reference: &Passes) -> Agreement {
    let (w, h) = test.size();
    for img in test.images.iter().chain(&reference.images) {
        assert_eq!((img.w, img.h), (w, h), "{label}: image sizes differ");
    }
    let (t, r) = (test.mean(), reference.mean());
    save(&t, &dir.join("test_mean.exr"));
    save(&r, &dir.join("reference_mean.exr"));
    write_heatmap(&t.px, &r.px, w, h, dir.join("heatmap.png")).unwrap();
    let metrics = compare(&t.px, &r.px, w, h);

    let image_mean =
        r.px.iter()
            .map(|p| (p[0] + p[1] + p[2]) as f64 / 3.0)
            .sum::<f64>()
            / r.px.len().max(1) as f64;
    let (st, sr) = (test.block_stats(), reference.block_stats());
    let blocks_x = w.div_ceil(8);
    let (mut z2_sum, mut z_max, mut z_max_at) = (0.0f64, 0.0f64, (0, 0));
    for (i, ((mt, vt), (mr, vr))) in st.iter().zip(&sr).enumerate() {
        let floor = BLOCK_REL_FLOOR * (mr.abs() + 0.01 * image_mean.abs());
        let z = (mt - mr) / (vt + vr + floor * floor).sqrt().max(f64::MIN_POSITIVE);
        z2_sum += z * z;
        if z.abs() > z_max {
            z_max = z.abs();
            z_max_at = ((i as u32 % blocks_x) * 8, (i as u32 / blocks_x) * 8);
        }
    }
    let z2_mean = z2_sum / st.len().max(1) as f64;

    let line = format!(
        "{label}: {w}×{h}, {PASSES} passes each; brightness {:.4}, block z² mean {z2_mean:.3}, \
         max |z| {z_max:.2} at ({}, {}); 8×8 block rel. error {:.4}, relMSE {:.5}",
        metrics.brightness_ratio, z_max_at.0, z_max_at.1, metrics.block_rel_error, metrics.rel_mse
    );
    eprintln!("{line}");
    // Kept beside the images: each test resets its own folder on every run.
    let _ = std::fs::write(dir.join("summary.txt"), format!("{line}\n"));
    Agreement {
        metrics,
        z2_mean,
        z_max,
        z_max_at,
    }
}

pub fn assert_agree(label: &str, a: &Agreement) {
    metrics::assert_finite(label, &a.metrics);
    metrics::assert_brightness(label, &a.metrics, BRIGHTNESS_TOL);
    assert!(
        a.z2_mean <= Z2_MEAN_MAX,
        "{label}: block z² mean {:.3} > {Z2_MEAN_MAX}: the images differ by more than noise \
         (see heatmap.png)",
        a.z2_mean
    );
    assert!(
        a.z_max <= Z_MAX,
        "{label}: block at pixel {:?} differs by {:.2} standard errors (> {Z_MAX})",
        a.z_max_at,
        a.z_max
    );
}

/// Renders with the library, PASSES times with seeds `seed0 + k` at spp / PASSES each.
pub fn snell_passes_in_process(setup: &Setup, seed0: u64, dir: &Path) -> Passes {
    let images = (0..PASSES as u64)
        .map(|k| {
            let mut s = setup.clone();
            s.seed = seed0 + k;
            s.spp = (setup.spp / PASSES).max(1);
            let (film, _) = snell::render::render(&s, &RenderOptions::default()).unwrap();
            let img = Image {
                w: film.width(),
                h: film.height(),
                px: film.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect(),
            };
            save(&img, &dir.join(format!("snell_{}.exr", s.seed)));
            img
        })
        .collect();
    Passes { images }
}

/// Mitsuba's passes of snell's own export of `setup` (written to `dir/export/scene.xml`), at
/// `spp` samples per pixel in all.
pub fn mitsuba_passes_of_export(setup: &Setup, spp: u32, dir: &Path) -> Passes {
    let export = dir.join("export");
    snell::export::mitsuba::export(setup, &export).unwrap();
    mitsuba_passes(&export.join("scene.xml"), spp, 1, &[], dir)
}

/// The camera of the scenes built in code: named `cam`, Y up, at `from` looking at `at`, with
/// a field of view of `fov_deg` degrees.
pub fn camera(from: Vec3, at: Vec3, fov_deg: f32) -> Camera {
    Camera::look_at("cam", from, at, Vec3::Y, fov_deg.to_radians()).unwrap()
}

/// A path-traced `Setup` of depth 16 and seed 0, as the scenes built in code render.
pub fn path_setup(scene: Scene, camera: Camera, width: u32, height: u32, spp: u32) -> Setup {
    Setup {
        scene,
        camera,
        width,
        height,
        spp,
        integrator: IntegratorKind::Path,
        max_depth: 16,
        seed: 0,
        sampler: Default::default(),
    }
}
