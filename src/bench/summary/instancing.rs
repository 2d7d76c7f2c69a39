//! The instancing part of the summary: time and BVH memory against the instance count, a
//! table and a chart.

use std::fmt::Write as _;
use std::path::Path;

use super::{save, Summary};
use crate::bench::instancing::InstancingResult;
use crate::bench::{Config, Results};
use crate::plot::{Chart, Series};
use crate::Result;

pub(super) fn section(s: &mut Summary, out: &Path, res: &Results, cfg: &Config) -> Result<()> {
    let series = &res.instancing;
    if series.is_empty() {
        return Ok(());
    }
    let md = &mut s.md;
    let _ = writeln!(
        md,
        "## Instancing (the forest: trees of {} triangles; {}×{}, path depth 8, {} spp)\n",
        cfg.instance_tris, cfg.scaling_size, cfg.scaling_size, cfg.scaling_spp
    );
    let _ = writeln!(md, "Each tree is two instances (crown and trunk) of two shared meshes; *load* makes the scene (generation and the builder's placement), *BVH MiB* is `Accel::memory_bytes` (both levels and their slot data).\n");
    let _ = writeln!(
        md,
        "| trees | triangles seen | triangles stored | load s | build s | render s | BVH MiB |"
    );
    let _ = writeln!(md, "|---:|---:|---:|---:|---:|---:|---:|");
    for r in series {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.1} |",
            r.trees,
            r.seen_triangles,
            r.stored_triangles,
            r.load_seconds,
            r.build_seconds,
            r.render_seconds,
            r.accel_bytes as f64 / (1024.0 * 1024.0)
        );
    }
    let line = |name: &str, f: fn(&InstancingResult) -> f64| Series {
        name: name.into(),
        points: series.iter().map(|r| (r.trees as f64, f(r))).collect(),
        ..Default::default()
    };
    let chart = Chart {
        title: "Instancing: time against the number of trees".into(),
        x_label: "trees (two instances each)".into(),
        y_label: "seconds (median)".into(),
        x_log: true,
        y_log: true,
        series: vec![
            line("load", |r| r.load_seconds),
            line("BVH build", |r| r.build_seconds),
            line("render", |r| r.render_seconds),
        ],
        ..Default::default()
    };
    save(out, "instancing-time.png", &chart)?;
    let _ = writeln!(md, "\n![instancing time](instancing-time.png)\n");
    Ok(())
}
