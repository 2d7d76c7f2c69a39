//! Blender's compositor Cryptomatte node (Blender 5 as a Python module, named by
//! `SNELL_BPY_PYTHON`) pulls the same matte from snell's EXR, by object and by material name,
//! as the matte built from the file's manifest and id/coverage channels. Fails, never skips,
//! when `SNELL_BPY_PYTHON` is not set.

use std::process::Command;

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/bpy.rs"]
mod bpy;
use bpy::python;

#[path = "support/cryptomatte.rs"]
mod crypto;

const REPO: &str = env!("CARGO_MANIFEST_DIR");

fn run(cmd: &mut Command) {
    let out = cmd.output().expect("run");
    assert!(
        out.status.success(),
        "{cmd:?}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The R channel of an RGBA EXR Blender wrote.
fn red(path: &std::path::Path) -> Vec<f32> {
    let image = exr::prelude::read_all_flat_layers_from_file(path).unwrap();
    let layer = &image.layer_data[0];
    let c = layer
        .channel_data
        .list
        .iter()
        .find(|c| c.name.eq("R"))
        .expect("channel R");
    c.sample_data.values_as_f32().collect()
}

#[test]
fn blenders_cryptomatte_node_pulls_the_manifest_matte() {
    let py = python();
    let dir = scratch::fresh("snell-blender-cryptomatte");
    let shot = dir.join("room.exr");
    let (w, h) = (48, 36);
    run(Command::new(env!("CARGO_BIN_EXE_snell")).args([
        "render",
        &format!("{REPO}/models/room.gltf"),
        "--width",
        &w.to_string(),
        "--height",
        &h.to_string(),
        "--spp",
        "16",
        "--quiet",
        "--aov",
        "crypto_object,crypto_material",
        "-o",
        shot.to_str().unwrap(),
    ]));
    for (typename, name) in [
        ("CryptoObject", "mirror_sphere"),
        ("CryptoObject", "glass_sphere"),
        ("CryptoMaterial", "red"),
    ] {
        let out = dir.join(format!("{typename}-{name}.exr"));
        run(Command::new(&py).args([
            format!("{REPO}/models/blender/cryptomatte_matte.py").as_str(),
            shot.to_str().unwrap(),
            typename,
            name,
            out.to_str().unwrap(),
            &w.to_string(),
            &h.to_string(),
        ]));
        let ours = crypto::matte(&crypto::read_type(&shot, typename), name);
        let blender = red(&out);
        assert_eq!(ours.len(), blender.len());
        assert!(ours.contains(&1.0), "{name}: empty matte");
        assert!(ours.iter().any(|&c| c > 0.0 && c < 1.0), "{name}: no edge");
        for (i, (a, b)) in ours.iter().zip(&blender).enumerate() {
            assert!(
                (a - b).abs() < 1e-6,
                "{typename} '{name}': pixel {},{}: manifest matte {a}, Blender's {b}",
                i % w,
                i / w
            );
        }
    }
}
