//! The variance study of the environment light, shared by `tests/environment.rs` and
//! `examples/env_mis_chart.rs`: the sky room of `models/` (`room-sky.gltf` under `sky.hdr`, a
//! small sun of 1.5° radius that gives most of the light) rendered with the environment
//! sampled as a light and combined with BSDF sampling by MIS, and with BSDF sampling alone,
//! each against a high-spp MIS reference.
//!
//! Its mirror sphere is roughened (GGX, roughness 0.3) and its glass sphere made diffuse:
//! light that reaches a diffuse surface through a delta lobe (a caustic of the sun) is found
//! by BSDF sampling in both estimators alike, and its noise would only blur the comparison.

use std::path::Path;

use glam::Vec3;
use snell::film::Film;
use snell::render::{self, EnvOptions, RenderOptions, Setup, SetupOptions};
use snell::scene::{Bsdf, GgxMode, LoadOptions};

/// The sky room at `size`² pixels and `spp`, sample streams from `seed`.
pub fn sky_room(size: u32, spp: u32, seed: u64) -> Setup {
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let mut scene = snell::scene::load(&models.join("room-sky.gltf"), &LoadOptions::default())
        .expect("models/room-sky.gltf loads");
    for m in &mut scene.materials {
        let bsdf = match m.name.as_str() {
            "mirror" => Bsdf::metal(Vec3::splat(0.95), 0.3).with_ggx(GgxMode::Multiscatter),
            "glass" => Bsdf::Diffuse {
                albedo: Vec3::splat(0.8),
            },
            _ => continue,
        };
        m.bsdf = bsdf;
        m.pbr = None;
    }
    let o = SetupOptions {
        width: Some(size),
        height: Some(size),
        spp: Some(spp),
        seed,
        env: Some(EnvOptions {
            file: models.join("sky.hdr"),
            strength: 1.0,
            rotate_deg: 0.0,
        }),
        ..Default::default()
    };
    render::resolve(scene, &o).expect("the sky room resolves")
}

/// The beauty's RGB of `setup` rendered with MIS (`bsdf_only` false) or BSDF sampling alone.
pub fn render_rgb(setup: &Setup, bsdf_only: bool) -> Vec<[f32; 3]> {
    let opts = RenderOptions {
        env_bsdf_only: bsdf_only,
        beauty_only: true,
        ..Default::default()
    };
    let (film, _): (Film, _) = render::render(setup, &opts).expect("render");
    film.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect()
}

/// relMSE against `reference` of the sky room at `spp`, with MIS and with BSDF sampling alone.
pub fn rel_mse_pair(size: u32, spp: u32, reference: &[[f32; 3]]) -> (f64, f64) {
    let s = sky_room(size, spp, 11);
    let m = |bsdf_only| snell::compare::compare(&render_rgb(&s, bsdf_only), reference, size, size);
    (m(false).rel_mse, m(true).rel_mse)
}
