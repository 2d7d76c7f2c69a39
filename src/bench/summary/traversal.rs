//! The traversal and BVH-preset parts of the summary, with their targets (closest hit within
//! 1.3× of raw obvhs, 1 M-triangle build within a second).

use std::fmt::Write as _;
use std::path::Path;

use super::{save, short_by, Summary};
use crate::bench::csv::{write_presets_csv, write_traversal_csv};
use crate::bench::traversal::{PresetResult, TraversalResult};
use crate::bench::{Config, Results};
use crate::plot::{Chart, Series};
use crate::Result;

pub(super) fn section(s: &mut Summary, out: &Path, res: &Results, cfg: &Config) -> Result<()> {
    if let Some(t) = &res.traversal {
        write_traversal_csv(&out.join("traversal.csv"), t)?;
        traversal(s, t);
    }
    if !res.presets.is_empty() {
        write_presets_csv(&out.join("presets.csv"), &res.presets)?;
        presets(&mut s.md, out, &res.presets, cfg)?;
    }
    Ok(())
}

fn traversal(s: &mut Summary, t: &TraversalResult) {
    let md = &mut s.md;
    let _ = writeln!(
        md,
        "## Traversal on the {}-triangle mesh ({} threads, {} preset)\n",
        t.triangles,
        t.threads,
        crate::accel::DEFAULT_PRESET
    );
    let _ = writeln!(
        md,
        "Rays: {} camera rays, {} cosine bounce rays from their hits (closest hit on both), \
         {} shadow rays to the point light. Raw obvhs = `CwBvh::ray_traverse` with \
         `obvhs::triangle::Triangle::intersect` (Möller–Trumbore), triangles in leaf order, \
         tree built from the same boxes with the same preset.\n",
        t.primary, t.bounce, t.shadow
    );
    let _ = writeln!(
        md,
        "| query | snell M rays/s | raw obvhs M rays/s | raw / snell | hits snell / raw |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---|");
    for (query, snell, raw, snell_hits, raw_hits) in [
        (
            "closest hit",
            t.snell_closest,
            t.raw_closest,
            t.snell_closest_hits,
            t.raw_closest_hits,
        ),
        (
            "shadow",
            t.snell_shadow,
            t.raw_shadow,
            t.snell_shadow_hits,
            t.raw_shadow_hits,
        ),
    ] {
        let _ = writeln!(
            md,
            "| {query} | {:.2} | {:.2} | {:.2}× | {snell_hits} / {raw_hits} |",
            snell / 1e6,
            raw / 1e6,
            raw / snell,
        );
    }
    let _ = writeln!(
        md,
        "\nBuild ({}): snell Accel {:.3} s, raw obvhs {:.3} s; BVH + primitive data: snell {:.1} B/triangle, raw {:.1} B/triangle.\n",
        crate::accel::DEFAULT_PRESET,
        t.snell_build,
        t.raw_build,
        t.snell_bytes as f64 / t.triangles as f64,
        t.raw_bytes as f64 / t.triangles as f64
    );
    let q = t.raw_closest / t.snell_closest;
    s.target(
        "closest hit on the 1 M mesh within 1.3× of raw obvhs",
        Some(q <= 1.3),
        format!(
            "raw obvhs is {q:.2}× snell ({:.2} vs {:.2} M rays/s){}",
            t.raw_closest / 1e6,
            t.snell_closest / 1e6,
            short_by(q <= 1.3, q / 1.3 - 1.0)
        ),
    );
    s.target(
        format!("BVH build for 1 M triangles ≤ 1 s on {} threads", t.threads),
        Some(t.snell_build <= 1.0),
        format!(
            "{:.3} s ({} preset, Accel::build)",
            t.snell_build,
            crate::accel::DEFAULT_PRESET
        ),
    );
}

fn presets(md: &mut String, out: &Path, presets: &[PresetResult], cfg: &Config) -> Result<()> {
    let _ = writeln!(md, "## BVH presets (1 M triangles)\n");
    let _ = writeln!(
        md,
        "snell = `Accel::build_with` (boxes; `pre_split` ignored), raw = `build_cwbvh_from_tris` (honours `pre_split`); closest-hit rays on the same ray set; {}.\n",
        if cfg.quick {
            "one run per preset (`--quick`)".to_string()
        } else {
            format!("medians of {} runs", cfg.runs)
        }
    );
    let _ = writeln!(
        md,
        "| preset | snell build s | snell M rays/s | raw build s | raw M rays/s |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|");
    for p in presets {
        let _ = writeln!(
            md,
            "| {} | {:.3} | {:.2} | {:.3} | {:.2} |",
            p.name,
            p.snell_build,
            p.snell_closest / 1e6,
            p.raw_build,
            p.raw_closest / 1e6
        );
    }
    let series = |name: &str, f: fn(&PresetResult) -> (f64, f64)| Series {
        name: name.into(),
        points: presets.iter().map(f).collect(),
        labels: presets.iter().map(|p| p.name.to_string()).collect(),
        markers_only: true,
    };
    let chart = Chart {
        title: "BVH presets, 1M triangles: build time against closest-hit speed".into(),
        x_label: "build seconds (median)".into(),
        y_label: "closest hit, M rays/s".into(),
        x_log: true,
        y_log: false,
        y_from_zero: true,
        series: vec![
            series("snell Accel", |p| (p.snell_build, p.snell_closest / 1e6)),
            series("raw obvhs", |p| (p.raw_build, p.raw_closest / 1e6)),
        ],
        ..Default::default()
    };
    save(out, "presets.png", &chart)?;
    let _ = writeln!(md, "\n![presets](presets.png)\n");
    Ok(())
}
