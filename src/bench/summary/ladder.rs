//! The render ladder's part of the summary: the table of every row, an error–time chart per
//! scene, speed ratios against Mitsuba at equal spp, and the targets: speed against Mitsuba,
//! snell's error–time line below Mitsuba's, and the new snell against `--baseline` at equal
//! error.

use std::fmt::Write as _;
use std::path::Path;

use super::{save, short_by, Summary};
use crate::bench::csv::write_bench_csv;
use crate::bench::ladder::Row;
use crate::bench::stats::{interp_loglog, time_at_error};
use crate::bench::{Config, Results};
use crate::plot::{Chart, Series};
use crate::Result;

/// The slowest the new snell may be against the baseline at equal error.
const BASELINE_TIME_RATIO: f64 = 1.05;

/// Equal-error speed targets (issue 27): on `scene`, snell reaches each rung's relMSE of
/// `anchor` in at most 1/`factor` of the anchor's time.
const EQUAL_ERROR_TARGETS: [(&str, &str, f64); 12] = [
    ("room-path", "mitsuba scalar_rgb", 4.0),
    ("room-path", "mitsuba llvm_ad_rgb", 2.0),
    ("room-emissive", "mitsuba scalar_rgb", 4.0),
    ("room-emissive", "mitsuba llvm_ad_rgb", 2.0),
    ("product", "mitsuba scalar_rgb", 4.0),
    ("product", "mitsuba llvm_ad_rgb", 2.0),
    ("product", "cycles cpu", 2.0),
    ("interior", "mitsuba scalar_rgb", 4.0),
    ("interior", "mitsuba llvm_ad_rgb", 2.0),
    ("interior", "cycles cpu", 2.0),
    ("mesh-1m", "cycles cpu", 2.0),
    ("forest", "cycles cpu", 1.0),
];

/// The scenes whose peak resident memory may be no more than Mitsuba's (the users' scenes; on
/// the rooms Python and Mitsuba's libraries alone outweigh snell).
const MEMORY_TARGET_SCENES: [&str; 2] = ["product", "interior"];

/// The longest the product shot may take from its file to the first sample (load, tangents,
/// BVH build).
const FIRST_SAMPLE_SECONDS: f64 = 1.0;

pub(super) fn section(s: &mut Summary, out: &Path, res: &Results, cfg: &Config) -> Result<()> {
    if res.rows.is_empty() {
        return Ok(());
    }
    write_bench_csv(&out.join("bench.csv"), &res.rows)?;
    table(&mut s.md, &res.rows);
    let scenes = distinct(res.rows.iter().map(|r| &r.scene));
    for scene in &scenes {
        chart(&mut s.md, out, &res.rows, scene)?;
    }
    ratios(&mut s.md, &res.rows);
    mitsuba_speed_targets(s, &res.rows, cfg);
    for scene in &scenes {
        mitsuba_error_target(s, &res.rows, scene);
        for (_, anchor, factor) in EQUAL_ERROR_TARGETS.iter().filter(|t| t.0 == scene) {
            equal_error_target(s, &res.rows, scene, anchor, *factor);
        }
        baseline_target(s, &res.rows, scene);
        if MEMORY_TARGET_SCENES.contains(&scene.as_str()) {
            memory_target(s, &res.rows, scene);
        }
        if scene == "forest" {
            forest_targets(s, &res.rows);
        }
        if scene == "product" {
            first_sample_target(s, &res.rows);
        }
    }
    // Statistical agreement, for the record.
    let _ = writeln!(
        s.md,
        "Brightness of each image relative to the reference is in the table above; \
         Mitsuba's relMSE at equal spp next to snell's shows whether the images are \
         statistically equal (same noise, no bias).\n"
    );
    Ok(())
}

/// The values of `it` without repeats, in first-seen order.
fn distinct<'a>(it: impl Iterator<Item = &'a String>) -> Vec<String> {
    let mut v: Vec<String> = Vec::new();
    for x in it {
        if !v.contains(x) {
            v.push(x.clone());
        }
    }
    v
}

/// The rows of `renderer` on `scene`, in ladder order.
fn rows_of<'a>(rows: &'a [Row], scene: &str, renderer: &str) -> Vec<&'a Row> {
    rows.iter()
        .filter(|r| r.scene == scene && r.renderer == renderer)
        .collect()
}

/// The snell under test's (seconds, relMSE) line on `scene`, sorted by time.
fn snell_line(rows: &[Row], scene: &str) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.scene == scene && r.is_snell())
        .map(|r| (r.seconds, r.rel_mse))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

fn table(md: &mut String, rows: &[Row]) {
    let _ = writeln!(md, "## Renders against the reference\n");
    let _ = writeln!(
        md,
        "Seconds = the render alone (median; Cycles: first sample to last); load = scene \
         load + BVH build (snell), `load_file` (Mitsuba), or opening the .blend to the first \
         sample (Cycles). Error against a high-spp snell reference of the same scene (other \
         seed, default sampler). Peak = the whole process's peak resident memory (Mitsuba's \
         and Cycles' scripts; snell's in a child making the scene and rendering the first \
         rung), where Mitsuba renders the scene.\n"
    );
    let _ = writeln!(
        md,
        "| scene | renderer | spp | size | seconds | CPU s | M samples/s | M rays/s | relMSE | block error | brightness | load s | peak MiB |"
    );
    let _ = writeln!(
        md,
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in rows {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {}×{} | {:.3} | {:.3} | {:.3} | {} | {:.3e} | {:.4} | {:.4} | {:.3} | {} |",
            r.scene,
            r.renderer,
            r.spp,
            r.width,
            r.height,
            r.seconds,
            r.cpu_seconds,
            r.samples_per_second / 1e6,
            r.rays_per_second
                .map(|v| format!("{:.2}", v / 1e6))
                .unwrap_or_else(|| "–".into()),
            r.rel_mse,
            r.block_error,
            r.brightness,
            r.load_seconds,
            r.peak_bytes
                .map(|v| format!("{:.0}", v / MIB))
                .unwrap_or_else(|| "–".into())
        );
    }
    md.push('\n');
}

/// Error against time on `scene`, one curve per renderer (the baseline's among them).
fn chart(md: &mut String, out: &Path, rows: &[Row], scene: &str) -> Result<()> {
    let renderers = distinct(
        rows.iter()
            .filter(|r| r.scene == scene)
            .map(|r| &r.renderer),
    );
    let Some(first) = rows.iter().find(|r| r.scene == scene) else {
        return Ok(());
    };
    let chart = Chart {
        title: format!(
            "{scene}, {}x{}: error against render time",
            first.width, first.height
        ),
        x_label: "render seconds (median)".into(),
        y_label: "relMSE vs reference".into(),
        x_log: true,
        y_log: true,
        series: renderers
            .iter()
            .map(|name| {
                let pts = rows_of(rows, scene, name);
                Series {
                    name: name.clone(),
                    points: pts.iter().map(|r| (r.seconds, r.rel_mse)).collect(),
                    labels: pts.iter().map(|r| format!("{}", r.spp)).collect(),
                    markers_only: false,
                }
            })
            .collect(),
        ..Default::default()
    };
    let file = format!("error-time-{scene}.png");
    save(out, &file, &chart)?;
    let _ = writeln!(md, "![{scene}]({file})\n");
    Ok(())
}

/// Whether `r` is another renderer's row (Mitsuba's or Cycles').
fn is_anchor(r: &Row) -> bool {
    r.renderer.starts_with("mitsuba") || r.renderer.starts_with("cycles")
}

/// Samples per second against Mitsuba and Cycles at equal spp (left out when neither ran).
fn ratios(md: &mut String, rows: &[Row]) {
    if !rows.iter().any(is_anchor) {
        return;
    }
    let _ = writeln!(md, "## Ratios at equal spp (same run)\n");
    let _ = writeln!(
        md,
        "| scene | spp | snell M samples/s | other renderer | its M samples/s | snell / other | same, per CPU-second |"
    );
    let _ = writeln!(md, "|---|---:|---:|---|---:|---:|---:|");
    for r in rows.iter().filter(|r| is_anchor(r)) {
        let Some(sn) = rows
            .iter()
            .find(|q| q.scene == r.scene && q.spp == r.spp && q.is_snell())
        else {
            continue;
        };
        let _ = writeln!(
            md,
            "| {} | {} | {:.3} | {} | {:.3} | {:.2}× | {:.2}× |",
            r.scene,
            r.spp,
            sn.samples_per_second / 1e6,
            r.renderer,
            r.samples_per_second / 1e6,
            sn.samples_per_second / r.samples_per_second,
            r.cpu_seconds / sn.cpu_seconds
        );
    }
    md.push('\n');
}

/// Speed on the emissive room at its highest spp rendered by both.
fn mitsuba_speed_targets(s: &mut Summary, rows: &[Row], cfg: &Config) {
    for (variant, factor) in [("scalar_rgb", 4.0), ("llvm_ad_rgb", 2.0)] {
        let name = format!(
            "emissive room path, {}², depth 8: snell samples/s ≥ {factor}× Mitsuba {variant}",
            cfg.room_size
        );
        let best = rows_of(rows, "room-emissive", &format!("mitsuba {variant}"))
            .into_iter()
            .max_by_key(|r| r.spp);
        let sn = best.and_then(|b| {
            rows.iter().find(|q| {
                q.scene == "room-emissive" && q.spp == b.spp && q.renderer == "snell path"
            })
        });
        let (Some(m), Some(sn)) = (best, sn) else {
            s.target(
                name,
                None,
                format!(
                    "not measured (room-emissive not rendered in this run, or Mitsuba {variant} unavailable)"
                ),
            );
            continue;
        };
        let ratio = sn.samples_per_second / m.samples_per_second;
        let pass = ratio >= factor;
        s.target(
            name,
            Some(pass),
            format!(
                "{ratio:.2}× at {} spp ({:.2} vs {:.2} M samples/s; per CPU-second {:.2}×){}",
                m.spp,
                sn.samples_per_second / 1e6,
                m.samples_per_second / 1e6,
                m.cpu_seconds / sn.cpu_seconds,
                short_by(pass, 1.0 - ratio / factor)
            ),
        );
    }
}

/// snell's error–time line below every Mitsuba point of `scene` (when Mitsuba rendered it).
fn mitsuba_error_target(s: &mut Summary, rows: &[Row], scene: &str) {
    let line = snell_line(rows, scene);
    let worst = rows
        .iter()
        .filter(|r| r.scene == scene && r.renderer.starts_with("mitsuba"))
        .map(|r| (interp_loglog(&line, r.seconds) / r.rel_mse, r))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((q, r)) = worst {
        s.target(
            format!("{scene}: snell's error–time line below Mitsuba's at every point"),
            Some(q < 1.0),
            format!(
                "worst point: {} at {} spp, snell's error at the same time is {q:.2}× Mitsuba's",
                r.renderer, r.spp
            ),
        );
    }
}

/// snell's speed over `anchor`'s on `scene` at equal error: at each of the anchor's rungs, its
/// seconds over the time snell's error–time line needs for the same relMSE. The target holds
/// when the slowest rung is at least `factor`; every rung is listed.
fn equal_error_target(s: &mut Summary, rows: &[Row], scene: &str, anchor: &str, factor: f64) {
    let line = snell_line(rows, scene);
    let ratios: Vec<(f64, &Row)> = rows_of(rows, scene, anchor)
        .into_iter()
        .map(|r| (r.seconds / time_at_error(&line, r.rel_mse), r))
        .filter(|(q, _)| q.is_finite())
        .collect();
    let Some(&(q, worst)) = ratios.iter().min_by(|a, b| a.0.total_cmp(&b.0)) else {
        return;
    };
    let pass = q >= factor;
    let all = per_rung(&ratios);
    s.target(
        format!("{scene}: at equal error, snell ≥ {factor}× as fast as {anchor}"),
        Some(pass),
        format!(
            "slowest rung {} spp: {q:.2}× ({} takes {:.3} s for relMSE {:.3e}; all rungs: {all}){}",
            worst.spp,
            anchor,
            worst.seconds,
            worst.rel_mse,
            short_by(pass, 1.0 - q / factor)
        ),
    );
}

/// "4 spp 1.02×, 16 spp 0.97×, …": a ratio per rung.
fn per_rung(ratios: &[(f64, &Row)]) -> String {
    ratios
        .iter()
        .map(|(q, r)| format!("{} spp {q:.2}×", r.spp))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The new snell against `--baseline` at equal error: at each of the baseline's rungs, the time
/// the new snell needs for the baseline's relMSE (read off its log–log error–time line, as
/// [`mitsuba_error_target`] reads error at equal time) over the baseline's time.
fn baseline_target(s: &mut Summary, rows: &[Row], scene: &str) {
    let line = snell_line(rows, scene);
    let ratios: Vec<(f64, &Row)> = rows
        .iter()
        .filter(|r| r.scene == scene && r.renderer.starts_with("snell-baseline"))
        .map(|r| (time_at_error(&line, r.rel_mse) / r.seconds, r))
        .collect();
    let Some(&(q, worst)) = ratios.iter().max_by(|a, b| a.0.total_cmp(&b.0)) else {
        return;
    };
    let pass = q <= BASELINE_TIME_RATIO;
    let all = per_rung(&ratios);
    s.target(
        format!("{scene}: new vs baseline at equal error: time ratio ≤ {BASELINE_TIME_RATIO}"),
        Some(pass),
        format!(
            "worst rung {} spp: the new snell needs {:.2}× the baseline's {:.3} s for its relMSE {:.3e} (all rungs: {all}){}",
            worst.spp,
            q,
            worst.seconds,
            worst.rel_mse,
            short_by(pass, q / BASELINE_TIME_RATIO - 1.0)
        ),
    );
}

const MIB: f64 = 1024.0 * 1024.0;

/// snell's whole-process peak on `scene` no more than that of any Mitsuba variant at the same
/// rung (when both were measured).
fn memory_target(s: &mut Summary, rows: &[Row], scene: &str) {
    let Some((snell, peak)) = rows
        .iter()
        .filter(|r| r.scene == scene && r.is_snell())
        .find_map(|r| r.peak_bytes.map(|p| (r, p)))
    else {
        return;
    };
    let Some((mi, mi_peak)) = rows
        .iter()
        .filter(|r| r.scene == scene && r.spp == snell.spp && r.renderer.starts_with("mitsuba"))
        .filter_map(|r| r.peak_bytes.map(|p| (r, p)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
    else {
        return;
    };
    let pass = peak <= mi_peak;
    s.target(
        format!("{scene}: peak resident memory ≤ Mitsuba's"),
        Some(pass),
        format!(
            "snell {:.0} MiB, {} {:.0} MiB (whole processes, {} spp){}",
            peak / MIB,
            mi.renderer,
            mi_peak / MIB,
            snell.spp,
            short_by(pass, peak / mi_peak - 1.0)
        ),
    );
}

/// The product shot's time to the first sample from its glTF file: snell's load column, the
/// median over the first rung's runs.
fn first_sample_target(s: &mut Summary, rows: &[Row]) {
    if let Some(r) = rows.iter().find(|r| r.scene == "product" && r.is_snell()) {
        let pass = r.load_seconds <= FIRST_SAMPLE_SECONDS;
        s.target(
            format!("product: time to first sample from its file ≤ {FIRST_SAMPLE_SECONDS} s"),
            Some(pass),
            format!(
                "{:.2} s (glTF load, normals, BVH build){}",
                r.load_seconds,
                short_by(pass, r.load_seconds / FIRST_SAMPLE_SECONDS - 1.0)
            ),
        );
    }
}

/// The forest's limits (issue 27): whole-process peak at most 2 GiB, load and build under 5 s.
fn forest_targets(s: &mut Summary, rows: &[Row]) {
    let snell = || rows.iter().filter(|r| r.scene == "forest" && r.is_snell());
    if let Some((r, peak)) = snell().find_map(|r| r.peak_bytes.map(|p| (r, p))) {
        let limit = 2.0 * 1024.0 * MIB;
        s.target(
            "forest: peak resident memory ≤ 2 GiB",
            Some(peak <= limit),
            format!(
                "snell {:.0} MiB (whole process, {} spp){}",
                peak / MIB,
                r.spp,
                short_by(peak <= limit, peak / limit - 1.0)
            ),
        );
    }
    if let Some(r) = snell().next() {
        let pass = r.load_seconds < 5.0;
        s.target(
            "forest: load and BVH build < 5 s",
            Some(pass),
            format!(
                "{:.2} s (generation and both levels of the BVH){}",
                r.load_seconds,
                short_by(pass, r.load_seconds / 5.0 - 1.0)
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(scene: &str, renderer: &str, spp: u32, peak_mib: Option<f64>) -> Row {
        Row {
            scene: scene.into(),
            renderer: renderer.into(),
            spp,
            width: 8,
            height: 8,
            seconds: 1.0,
            seconds_min: 1.0,
            seconds_max: 1.0,
            runs: 1,
            samples_per_second: 64.0 * spp as f64,
            cpu_seconds: 2.0,
            rays_per_second: None,
            rel_mse: 1.0 / spp as f64,
            block_error: 0.1,
            brightness: 1.0,
            load_seconds: 0.1,
            peak_bytes: peak_mib.map(|m| m * MIB),
        }
    }

    /// The memory target compares snell's peak with the smaller Mitsuba peak at the same rung,
    /// and is left out where either was not measured.
    #[test]
    fn memory_target_takes_the_leanest_mitsuba_at_the_same_rung() {
        let verdict = |snell: f64| {
            let rows = vec![
                row("product", "snell path", 4, Some(snell)),
                row("product", "mitsuba scalar_rgb", 4, Some(230.0)),
                row("product", "mitsuba llvm_ad_rgb", 4, Some(240.0)),
                row("product", "snell path", 16, None),
                row("product", "mitsuba scalar_rgb", 16, Some(100.0)),
            ];
            let mut s = Summary {
                md: String::new(),
                targets: Vec::new(),
            };
            memory_target(&mut s, &rows, "product");
            s.targets.pop().map(|t| (t.pass, t.detail))
        };
        let (pass, detail) = verdict(229.0).expect("a target");
        assert_eq!(pass, Some(true));
        assert!(
            detail.starts_with("snell 229 MiB, mitsuba scalar_rgb 230 MiB"),
            "{detail}"
        );
        assert_eq!(verdict(235.0).expect("a target").0, Some(false));
        let mut s = Summary {
            md: String::new(),
            targets: Vec::new(),
        };
        memory_target(
            &mut s,
            &[row("product", "snell path", 4, Some(1.0))],
            "product",
        );
        assert!(s.targets.is_empty());
    }
}
