//! The bench's Cycles anchor renders the scene snell renders: a bench scene written by
//! `snell::export::gltf`, made into a `.blend` and rendered by `scripts/cycles_render.py`
//! (Blender 5 as a Python module, `SNELL_BPY_PYTHON`), against snell's own render of the same
//! setup. Fails, never skips, when `SNELL_BPY_PYTHON` is not set.

use std::path::Path;
use std::process::Command;

use snell::compare::{compare, read_rgb_exr};
use snell::render::{self, IntegratorKind, RenderOptions, SetupOptions};
use snell::scene::Scene;

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/bpy.rs"]
mod bpy;

#[path = "support/metrics.rs"]
mod metrics;

const SIZE: u32 = 96;

/// Runs the Cycles script with `args`; panics with its stderr when it fails.
fn script(args: &[&std::ffi::OsStr]) {
    let py = bpy::python();
    let o = Command::new(&py)
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/cycles_render.py"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("run {}: {e}", py.display()));
    assert!(
        o.status.success(),
        "cycles_render.py {:?} failed: {}",
        args,
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Renders `scene` at SIZE² with snell (`snell_spp`) and through the anchor with Cycles
/// (`cycles_spp`), path depth 8, and checks brightness and 8×8-block error.
fn matches_cycles(name: &str, scene: Scene, (snell_spp, cycles_spp): (u32, u32), tol: (f64, f64)) {
    let setup = render::resolve(
        scene,
        &SetupOptions {
            width: Some(SIZE),
            height: Some(SIZE),
            spp: Some(snell_spp),
            integrator: IntegratorKind::Path,
            max_depth: Some(8),
            ..Default::default()
        },
    )
    .unwrap();
    let dir = scratch::fresh(&format!("snell-cycles-anchor-{name}"));
    let gltf = snell::export::gltf::export(&setup, &dir).unwrap();
    let blend = dir.join("scene.blend");
    let size = SIZE.to_string();
    script(&[
        "prepare".as_ref(),
        gltf.as_os_str(),
        blend.as_os_str(),
        "--size".as_ref(),
        size.as_ref(),
        "--depth".as_ref(),
        "8".as_ref(),
    ]);
    let exr = dir.join("cycles.exr");
    let spp = cycles_spp.to_string();
    script(&[
        "render".as_ref(),
        blend.as_os_str(),
        exr.as_os_str(),
        "--spp".as_ref(),
        spp.as_ref(),
    ]);
    let (w, h, cycles) = read_rgb_exr(&exr).unwrap();
    assert_eq!((w, h), (SIZE, SIZE), "{name}: Cycles' image size");
    let (film, _) = render::render(
        &setup,
        &RenderOptions {
            beauty_only: true,
            ..Default::default()
        },
    )
    .unwrap();
    let ours: Vec<[f32; 3]> = film.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect();
    let m = compare(&ours, &cycles, SIZE, SIZE);
    eprintln!(
        "{name}: snell {snell_spp} spp against Cycles {cycles_spp} spp: brightness {:.4}, block error {:.4}, relMSE {:.3e}",
        m.brightness_ratio, m.block_rel_error, m.rel_mse
    );
    metrics::assert_within(name, &m, tol.0, tol.1);
}

/// The emissive room: diffuse walls, glass and mirror spheres (written as UV spheres), an
/// emissive ceiling panel.
#[test]
fn the_emissive_room_renders_alike_in_cycles() {
    let scene = snell::bench::scenes::room_emissive().unwrap();
    matches_cycles("room-emissive", scene, (1024, 1024), (0.02, 0.05));
}

/// The product shot, smaller: rough copper (single-scatter GGX) on a floor under the sky map,
/// which checks the world's orientation and strength.
#[test]
fn the_product_shot_renders_alike_in_cycles() {
    let dir = scratch::fresh("snell-cycles-anchor-product-sky");
    let scene = snell::bench::scenes::product_scene(20_000, &dir).unwrap();
    matches_cycles("product", scene, (1024, 1024), (0.02, 0.05));
}
