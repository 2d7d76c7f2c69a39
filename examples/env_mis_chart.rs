//! The environment light's variance chart (`docs/environment.md`): relMSE against spp of the
//! sky room (`models/room-sky.gltf` under `models/sky.hdr`), with the environment sampled as a
//! light and combined with BSDF sampling by MIS, and with BSDF sampling alone.
//!
//! `cargo run --release --example env_mis_chart [-- OUT.png]` (default
//! `docs/images/env_mis.png`); about two minutes on two cores. Prints the table the doc quotes.

use std::path::PathBuf;

use snell::plot::{Chart, Series};

#[path = "../tests/support/env_mis.rs"]
mod env_mis;

/// Image side, reference spp and the spp ladder.
const SIZE: u32 = 96;
const REFERENCE_SPP: u32 = 4096;
const LADDER: [u32; 5] = [4, 16, 64, 256, 1024];

fn main() -> snell::Result<()> {
    let out = std::env::args_os().nth(1).map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/images/env_mis.png"),
        PathBuf::from,
    );
    // The reference's own streams (seed 1) are independent of the ladder's (seed 11).
    let reference = env_mis::render_rgb(&env_mis::sky_room(SIZE, REFERENCE_SPP, 1), false);
    let (mut mis, mut bsdf) = (Vec::new(), Vec::new());
    println!("| spp | relMSE, MIS | relMSE, BSDF sampling alone | ratio |");
    println!("|---:|---:|---:|---:|");
    for spp in LADDER {
        let (m, b) = env_mis::rel_mse_pair(SIZE, spp, &reference);
        println!("| {spp} | {m:.3e} | {b:.3e} | {:.1}× |", b / m);
        mis.push((spp as f64, m));
        bsdf.push((spp as f64, b));
    }
    let chart = Chart {
        title: format!(
            "Sky room under sky.hdr, {SIZE}² px: error against a {REFERENCE_SPP}-spp reference"
        ),
        x_label: "samples per pixel".into(),
        y_label: "relMSE".into(),
        x_log: true,
        y_log: true,
        series: vec![
            Series {
                name: "MIS (light + BSDF)".into(),
                points: mis,
                ..Default::default()
            },
            Series {
                name: "BSDF alone".into(),
                points: bsdf,
                ..Default::default()
            },
        ],
        ..Default::default()
    };
    chart.save(&out, 900, 520)?;
    println!("wrote {}", out.display());
    Ok(())
}
