//! The bench's CSV files: `bench.csv` (render ladder), `traversal.csv`, `presets.csv` and
//! `scaling.csv`, one row per measurement, numbers in `%.6e` (empty where not measured).

use std::fmt::Write as _;
use std::path::Path;

use super::ladder::Row;
use super::scaling::ScalingResult;
use super::traversal::{PresetResult, TraversalResult};
use super::write_text;
use crate::Result;

/// A number as the CSVs write it: empty when not finite.
pub fn csv_f(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6e}")
    } else {
        String::new()
    }
}

/// `bench.csv`: one row per scene, renderer and spp.
pub fn write_bench_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut s = String::from(
        "scene,renderer,spp,seconds,samples_per_s,rays_per_s,rel_mse,block_error,load_seconds,\
         width,height,runs,seconds_min,seconds_max,brightness_ratio,cpu_seconds,samples_per_cpu_s,peak_bytes\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.scene,
            r.renderer,
            r.spp,
            csv_f(r.seconds),
            csv_f(r.samples_per_second),
            r.rays_per_second.map(csv_f).unwrap_or_default(),
            csv_f(r.rel_mse),
            csv_f(r.block_error),
            csv_f(r.load_seconds),
            r.width,
            r.height,
            r.runs,
            csv_f(r.seconds_min),
            csv_f(r.seconds_max),
            csv_f(r.brightness),
            csv_f(r.cpu_seconds),
            csv_f(r.spp as f64 * r.width as f64 * r.height as f64 / r.cpu_seconds),
            r.peak_bytes.map(csv_f).unwrap_or_default(),
        );
    }
    write_text(path, &s)
}

/// `traversal.csv`: closest-hit and shadow queries through snell and raw obvhs.
pub fn write_traversal_csv(path: &Path, t: &TraversalResult) -> Result<()> {
    let mut csv =
        String::from("query,implementation,rays,rays_per_s,hits,build_seconds,bvh_bytes\n");
    let nc = t.primary + t.bounce;
    #[rustfmt::skip]
    let rows = [
        ("closest", "snell", nc, t.snell_closest, t.snell_closest_hits, t.snell_build, t.snell_bytes),
        ("closest", "raw_obvhs", nc, t.raw_closest, t.raw_closest_hits, t.raw_build, t.raw_bytes),
        ("shadow", "snell", t.shadow, t.snell_shadow, t.snell_shadow_hits, t.snell_build, t.snell_bytes),
        ("shadow", "raw_obvhs", t.shadow, t.raw_shadow, t.raw_shadow_hits, t.raw_build, t.raw_bytes),
    ];
    for (query, imp, rays, rps, hits, build, bytes) in rows {
        let _ = writeln!(
            csv,
            "{query},{imp},{rays},{},{hits},{},{bytes}",
            csv_f(rps),
            csv_f(build)
        );
    }
    write_text(path, &csv)
}

/// `presets.csv`: build time and closest-hit speed per obvhs preset.
pub fn write_presets_csv(path: &Path, presets: &[PresetResult]) -> Result<()> {
    let mut csv = String::from(
        "preset,snell_build_seconds,snell_closest_rays_per_s,raw_build_seconds,raw_closest_rays_per_s\n",
    );
    for p in presets {
        let _ = writeln!(
            csv,
            "{},{},{},{},{}",
            p.name,
            csv_f(p.snell_build),
            csv_f(p.snell_closest),
            csv_f(p.raw_build),
            csv_f(p.raw_closest)
        );
    }
    write_text(path, &csv)
}

/// `scaling.csv`: build and render time and resident memory per triangle count.
pub fn write_scaling_csv(path: &Path, scaling: &[ScalingResult]) -> Result<()> {
    let mut csv = String::from(
        "triangles,build_seconds,render_seconds,rss_steady_bytes_per_tri,rss_peak_bytes_per_tri,rss_trimmed_bytes_per_tri,accounted_bytes_per_tri,rss_base,hwm_load,rss_scene,hwm_build,rss_steady,rss_trimmed\n",
    );
    for s in scaling {
        let (st, pk, tr, ac) = s.per_triangle();
        let m = s.mem.unwrap_or_default();
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
            s.triangles,
            csv_f(s.build_seconds),
            csv_f(s.render_seconds),
            csv_f(st),
            csv_f(pk),
            csv_f(tr),
            csv_f(ac),
            m.rss_base,
            m.hwm_load,
            m.rss_scene,
            m.hwm_build,
            m.rss_steady,
            m.rss_trimmed
        );
    }
    write_text(path, &csv)
}
