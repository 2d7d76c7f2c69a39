//! The scaling part of the summary: time and resident memory against triangle count, three
//! charts, and the targets (≤ 100 B per triangle resident at 1 M, render time growing no faster
//! than log(triangles) over the whole series).

use std::fmt::Write as _;
use std::path::Path;

use super::{save, Summary};
use crate::bench::csv::write_scaling_csv;
use crate::bench::memory::MemoryProbe;
use crate::bench::scaling::ScalingResult;
use crate::bench::{Config, Results};
use crate::plot::{Chart, HLine, Series};
use crate::Result;

pub(super) fn section(s: &mut Summary, out: &Path, res: &Results, cfg: &Config) -> Result<()> {
    let scaling = &res.scaling;
    if scaling.is_empty() {
        return Ok(());
    }
    write_scaling_csv(&out.join("scaling.csv"), scaling)?;
    table(&mut s.md, scaling, cfg);
    charts(out, scaling)?;
    let _ = writeln!(s.md, "\n![scaling time](scaling-time.png)\n\n![scaling render](scaling-render.png)\n\n![memory](scaling-memory.png)\n");
    targets(s, scaling, cfg);
    Ok(())
}

fn table(md: &mut String, scaling: &[ScalingResult], cfg: &Config) {
    let _ = writeln!(
        md,
        "## Scaling ({}×{}, path depth 8, {} spp, {} preset)\n",
        cfg.scaling_size,
        cfg.scaling_size,
        cfg.scaling_spp,
        crate::accel::DEFAULT_PRESET
    );
    let _ = writeln!(md, "Resident memory from `/proc/self/status` of a fresh child process that makes the scene (through `SceneBuilder`, as the loaders do) and builds the BVH: *steady* = VmRSS with scene + BVH minus the baseline; *peak* = highest VmHWM of load and build minus the baseline; *trimmed* = VmRSS after glibc `malloc_trim(0)` (the gap to steady is memory the allocator kept after the build freed it); *accounted* = bytes of the scene arrays + `Accel::memory_bytes`.\n");
    let _ = writeln!(md, "| triangles | build s | render s | steady B/tri | peak B/tri | trimmed B/tri | accounted B/tri |");
    let _ = writeln!(md, "|---:|---:|---:|---:|---:|---:|---:|");
    for s in scaling {
        let (st, pk, tr, ac) = s.per_triangle();
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.3} | {:.0} | {:.0} | {:.0} | {:.0} |",
            s.triangles, s.build_seconds, s.render_seconds, st, pk, tr, ac
        );
    }
}

fn charts(out: &Path, scaling: &[ScalingResult]) -> Result<()> {
    let line = |name: &str, f: fn(&ScalingResult) -> f64| Series {
        name: name.into(),
        points: scaling.iter().map(|s| (s.triangles as f64, f(s))).collect(),
        ..Default::default()
    };
    let time_chart = Chart {
        title: "Scaling: build and render time against triangle count".into(),
        x_label: "triangles".into(),
        y_label: "seconds (median)".into(),
        x_log: true,
        y_log: true,
        series: vec![
            line("BVH build", |s| s.build_seconds),
            line("render", |s| s.render_seconds),
        ],
        ..Default::default()
    };
    save(out, "scaling-time.png", &time_chart)?;
    let render_chart = Chart {
        title: "Render time against log triangle count (a straight line = logarithmic)".into(),
        x_label: "triangles (log scale)".into(),
        y_label: "render seconds".into(),
        x_log: true,
        y_log: false,
        y_from_zero: true,
        series: vec![line("render", |s| s.render_seconds)],
        ..Default::default()
    };
    save(out, "scaling-render.png", &render_chart)?;
    let mem = |name: &str, f: fn(&MemoryProbe) -> f64| Series {
        name: name.into(),
        points: scaling
            .iter()
            .filter_map(|s| s.mem.map(|m| (s.triangles as f64, f(&m))))
            .collect(),
        ..Default::default()
    };
    let mem_chart = Chart {
        title: "Resident memory per triangle (scene + BVH)".into(),
        x_label: "triangles".into(),
        y_label: "bytes per triangle".into(),
        x_log: true,
        y_log: true,
        series: vec![
            mem("peak (load, build)", MemoryProbe::peak_per_tri),
            mem("steady", MemoryProbe::steady_per_tri),
            mem("after malloc_trim", MemoryProbe::trimmed_per_tri),
            mem("accounted arrays", MemoryProbe::accounted_per_tri),
        ],
        hlines: vec![HLine {
            y: 100.0,
            name: "target 100 B".into(),
        }],
        ..Default::default()
    };
    save(out, "scaling-memory.png", &mem_chart)
}

fn targets(s: &mut Summary, scaling: &[ScalingResult], cfg: &Config) {
    // The memory target is set at the heavy mesh's size (1 M); the series may go beyond it.
    let near = |s: &&ScalingResult| (s.triangles as f64 / cfg.mesh_tris as f64).ln().abs();
    if let Some(m) = scaling
        .iter()
        .min_by(|a, b| near(a).total_cmp(&near(b)))
        .and_then(|at| at.mem)
    {
        let st = m.steady_per_tri();
        s.target(
            "resident memory ≤ 100 B per triangle (scene + BVH, 1 M)",
            Some(st <= 100.0),
            format!(
                "steady {st:.0} B/triangle (after malloc_trim {:.0}), peak during load/build {:.0} B/triangle, arrays {:.0} B/triangle",
                m.trimmed_per_tri(),
                m.peak_per_tri(),
                m.accounted_per_tri()
            ),
        );
    }
    if scaling.len() >= 3 {
        // Logarithmic growth: a constant increment per decade. Compare the last decade's
        // increment with the mean of the earlier ones (noise allowance 5 % of the smallest).
        let t: Vec<f64> = scaling.iter().map(|s| s.render_seconds).collect();
        let inc: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let early = inc[..inc.len() - 1].iter().sum::<f64>() / (inc.len() - 1) as f64;
        let last = inc[inc.len() - 1];
        let allow = early.max(0.0) * 2.0 + 0.05 * t[0];
        s.target(
            "render time grows no faster than log(triangles)",
            Some(last <= allow),
            format!(
                "per-decade increments {} s; {:.2}× from {} to {} triangles",
                inc.iter()
                    .map(|d| format!("{d:+.3}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                t[t.len() - 1] / t[0],
                scaling[0].triangles,
                scaling[scaling.len() - 1].triangles
            ),
        );
    }
}
