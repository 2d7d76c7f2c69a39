//! The light-path passes against Cycles': the Blender scene of `models/blender-passes/` (its
//! `make_scene.py`, Blender 5 with the stock glTF exporter) rendered by snell at 256 spp with
//! `--aov light`, each pass's mean brightness within 3 % of Cycles' pass of the same meaning
//! in the committed reference `cycles_passes.exr` (2048 spp, the settings of
//! `models/blender_common.py`).

use std::path::{Path, PathBuf};
use std::process::Command;

use snell::film::LIGHT_PASSES;

#[path = "support/scratch.rs"]
mod scratch;

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/blender-passes")
}

/// The tolerance on each pass's mean brightness.
const TOLERANCE: f64 = 0.03;

/// Blender 5's names for the passes in a multilayer EXR (`ViewLayer.<name>.R`).
fn blender_name(pass: &str) -> &'static str {
    match pass {
        "DiffDir" => "Diffuse Direct",
        "DiffInd" => "Diffuse Indirect",
        "DiffCol" => "Diffuse Color",
        "GlossDir" => "Glossy Direct",
        "GlossInd" => "Glossy Indirect",
        "GlossCol" => "Glossy Color",
        "TransDir" => "Transmission Direct",
        "TransInd" => "Transmission Indirect",
        "TransCol" => "Transmission Color",
        "Emit" => "Emission",
        "Env" => "Environment",
        "Combined" => "Combined",
        _ => unreachable!("{pass}"),
    }
}

/// The mean over pixels and R, G, B of the layer `layer` (channels `layer.R` …, or `R` … for
/// the top level) of an EXR, in whichever part holds it (Blender writes a part per pass).
fn mean(path: &Path, layer: &str) -> f64 {
    let image = exr::prelude::read_all_flat_layers_from_file(path).unwrap();
    let first = if layer.is_empty() {
        "R".to_string()
    } else {
        format!("{layer}.R")
    };
    let l = image
        .layer_data
        .iter()
        .find(|l| {
            l.channel_data
                .list
                .iter()
                .any(|c| c.name.eq(first.as_str()))
        })
        .unwrap_or_else(|| panic!("{}: no channel {first}", path.display()));
    let mut sum = 0.0f64;
    let mut n = 0usize;
    for c in ["R", "G", "B"] {
        let name = if layer.is_empty() {
            c.to_string()
        } else {
            format!("{layer}.{c}")
        };
        let ch = l
            .channel_data
            .list
            .iter()
            .find(|ch| ch.name.eq(name.as_str()))
            .unwrap_or_else(|| panic!("{}: no channel {name}", path.display()));
        for v in ch.sample_data.values_as_f32() {
            sum += v as f64;
            n += 1;
        }
    }
    sum / n as f64
}

#[test]
fn each_light_path_pass_matches_cycles() {
    let out = scratch::fresh("snell-blender-passes").join("passes.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("render")
        .arg(models().join("scene.gltf"))
        .arg("-o")
        .arg(&out)
        .args([
            "--width",
            "160",
            "--height",
            "120",
            "--spp",
            "256",
            "--quiet",
            "--background",
            "0.25,0.35,0.55",
            "--aov",
            "light",
        ])
        .output()
        .expect("run snell");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let reference = models().join("cycles_passes.exr");
    let mut failures = Vec::new();
    for pass in ["Combined"].into_iter().chain(LIGHT_PASSES) {
        let ours = mean(&out, if pass == "Combined" { "" } else { pass });
        let theirs = mean(&reference, &format!("ViewLayer.{}", blender_name(pass)));
        let ratio = ours / theirs;
        eprintln!("{pass:9} snell {ours:.5}  Cycles {theirs:.5}  ratio {ratio:.4}");
        assert!(theirs > 1e-3, "{pass}: Cycles' pass is black");
        if (ratio - 1.0).abs() > TOLERANCE {
            failures.push(format!("{pass} {ratio:.4}"));
        }
    }
    assert!(
        failures.is_empty(),
        "passes off Cycles' by more than 3 %: {failures:?}"
    );
}
