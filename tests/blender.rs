//! Blender round trip: the scene of `models/blender/` (made by `make_scene.py` with Blender 5
//! and exported with its stock exporters) rendered by snell with no flags beyond the output
//! path, size (320 × 240) and sample count, against the Cycles reference rendered from the same `.blend`.
//!
//! The thresholds are the issue's: mean brightness within 2 % and mean 8×8-block relative error
//! below 2 % at 256 spp, for the glTF and the OBJ+MTL export; the GLB must render exactly as
//! the glTF.

use std::path::{Path, PathBuf};
use std::process::Command;

use snell::compare::{compare_files, Metrics};

#[path = "support/metrics.rs"]
mod metrics;
#[path = "support/scratch.rs"]
mod scratch;

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/blender")
}

fn out_dir() -> PathBuf {
    scratch::shared("snell-blender")
}

/// Renders `file` as a Blender user would and compares it with Cycles.
fn against_cycles(file: &str, reference: &str, spp: u32, flags: &[&str]) -> Metrics {
    let out = out_dir().join(format!("{file}.exr"));
    let o = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args(["render"])
        .arg(models().join(file))
        .args(["-o"])
        .arg(&out)
        .args([
            "--width",
            "320",
            "--height",
            "240",
            "--spp",
            &spp.to_string(),
            "--quiet",
        ])
        .args(flags)
        .output()
        .expect("run snell");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "snell render {file}: {stderr}");
    let m = compare_files(&out, models().join(reference)).unwrap();
    eprintln!(
        "{file} at {spp} spp vs Cycles: brightness ratio {:.4}, block error {:.4}, relMSE {:.3e}\n{stderr}",
        m.brightness_ratio, m.block_rel_error, m.rel_mse
    );
    assert_eq!(
        (m.width, m.height),
        (320, 240),
        "{file}: output size follows the camera"
    );
    m
}

/// The thresholds against Cycles: mean brightness within 2 %, 8×8-block error 2 %.
const BRIGHTNESS_TOL: f64 = 0.02;
const BLOCK_TOL: f64 = 0.02;

fn assert_matches_cycles(file: &str, reference: &str, flags: &[&str]) {
    let m = against_cycles(file, reference, 256, flags);
    metrics::assert_within(file, &m, BRIGHTNESS_TOL, BLOCK_TOL);
}

#[test]
fn gltf_export_matches_cycles() {
    assert_matches_cycles("scene.gltf", "cycles.exr", &[]);
}

/// The GLB holds the same scene as the glTF (texture embedded instead of beside it): the
/// renders must be bit-identical, so the glTF's agreement with Cycles carries over.
#[test]
fn glb_export_renders_exactly_as_the_gltf() {
    let render = |file: &str| {
        let out = out_dir().join(format!("{file}-16.exr"));
        let o = Command::new(env!("CARGO_BIN_EXE_snell"))
            .arg("render")
            .arg(models().join(file))
            .arg("-o")
            .arg(&out)
            .args(["--width", "320", "--spp", "16", "--quiet"])
            .output()
            .expect("run snell");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        snell::compare::read_rgb_exr(&out).unwrap()
    };
    let (a, b) = (render("scene.gltf"), render("scene.glb"));
    assert_eq!(
        (a.0, a.1),
        (320, 240),
        "the size follows the camera's aspect ratio"
    );
    assert!(a == b, "scene.glb renders differently from scene.gltf");
}

/// OBJ carries neither camera nor lights: snell renders the emissive quad alone through its
/// automatic camera, and so does the reference `cycles-obj.exr` (see `make_scene.py`). OBJ
/// says nothing about sides, so snell's emitters emit from their front face unless asked:
/// Cycles emits from both, which `--two-sided-emitters` asks for.
#[test]
fn obj_export_matches_cycles() {
    assert_matches_cycles("scene.obj", "cycles-obj.exr", &["--two-sided-emitters"]);
}

// ---------------------------------------------------------------------------------------------
// The PBR scene of `models/blender-pbr/` (its `make_scene.py`, Blender 5 with the stock glTF
// exporter): a default Principled, rough gold, a metal with a roughness texture, rough glass,
// tinted glass with volume absorption, clear-coated paint, a normal-mapped surface and an
// alpha-masked leaf card, against a 6144-spp Cycles reference, whole image and per object
// (the object-index mask `mask.png`, legend `mask.json`).

fn pbr_models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/blender-pbr")
}

/// Every per-object region must agree within the 3 %.
const PBR_REGION_TOLERANCE: f64 = 0.03;

/// Regions compared with both images clamped per channel, and the clamp. The clear coat
/// (α = 0.0009) holds the highlights of the point light and the sun: each covers about 1/40
/// of a pixel and carries 5 % of the region's light, so at 256 spp a pixel's samples hit it a
/// fraction of a time and the plain region mean is dominated by luck (sd 3.5 % over 32 seeds,
/// 0.949–1.076; seed 0 gives 0.968, while snell at 65536 spp gives 0.993). Clamped at 2 (the
/// rest of the reference's paint is below 1.1 but for one firefly of 1.9), which touches the
/// reference's 2 highlight pixels and 0–5 of snell's, the mean varies by 0.2 % (0.989–1.000).
/// The highlights themselves are checked converged in docs/blender.md.
const PBR_CLAMPED_REGIONS: &[(&str, f32)] = &[("clearcoat_paint", 2.0)];

#[test]
fn pbr_gltf_export_matches_cycles() {
    let out = out_dir().join("pbr.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("render")
        .arg(pbr_models().join("scene.gltf"))
        .arg("-o")
        .arg(&out)
        .args([
            "--width", "320", "--height", "240", "--spp", "256", "--quiet",
        ])
        .output()
        .expect("run snell");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = compare_files(&out, pbr_models().join("cycles.exr")).unwrap();
    eprintln!(
        "blender-pbr at 256 spp vs Cycles: brightness ratio {:.4}, block error {:.4}",
        m.brightness_ratio, m.block_rel_error
    );
    metrics::assert_within("blender-pbr", &m, BRIGHTNESS_TOL, BLOCK_TOL);

    // Per object: mean brightness over the object's pixels.
    let (w, h, test) = snell::compare::read_rgb_exr(&out).unwrap();
    let (_, _, reference) = snell::compare::read_rgb_exr(pbr_models().join("cycles.exr")).unwrap();
    let mask = image::open(pbr_models().join("mask.png"))
        .unwrap()
        .to_luma8();
    assert_eq!((mask.width(), mask.height()), (w, h));
    let legend: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(pbr_models().join("mask.json")).unwrap())
            .unwrap();
    let mut failures = Vec::new();
    for (id, name) in legend["legend"].as_object().unwrap() {
        let id: u8 = id.parse().unwrap();
        let name = name.as_str().unwrap();
        let clamp = PBR_CLAMPED_REGIONS
            .iter()
            .find(|(n, _)| *n == name)
            .map(|&(_, c)| c);
        // snell over Cycles of the region's summed RGB, each channel clamped at `c`.
        let sums = |c: f32| {
            let (mut a, mut b) = (0.0f64, 0.0f64);
            for (i, p) in mask.pixels().enumerate() {
                if p[0] == id {
                    a += test[i].iter().map(|&v| v.min(c) as f64).sum::<f64>();
                    b += reference[i].iter().map(|&v| v.min(c) as f64).sum::<f64>();
                }
            }
            a / b
        };
        let plain = sums(f32::INFINITY);
        let ratio = match clamp {
            Some(c) => {
                let r = sums(c);
                eprintln!("  {name}: snell / Cycles {plain:.4}, clamped at {c}: {r:.4}");
                r
            }
            None => {
                eprintln!("  {name}: snell / Cycles {plain:.4}");
                plain
            }
        };
        if (ratio - 1.0).abs() > PBR_REGION_TOLERANCE {
            failures.push(format!("{name} {ratio:.4}"));
        }
    }
    assert!(
        failures.is_empty(),
        "regions off by more than 3 %: {failures:?}"
    );
}
