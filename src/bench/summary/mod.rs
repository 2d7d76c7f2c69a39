//! `OUT/summary.md` and the PNG charts: a header (date, machine, load, notes), one section per
//! part of the bench that ran, each adding its PASS/MISS targets, and the targets table last.

mod envmap;
mod instancing;
mod ladder;
mod scaling;
mod threads;
mod traversal;

use std::fmt::Write as _;
use std::path::Path;

use super::host::{machine, utc_now};
use super::{write_text, BenchOptions, Config, Results};
use crate::plot::Chart;
use crate::Result;

/// The summary being written: its Markdown and the targets its sections found.
struct Summary {
    md: String,
    targets: Vec<Target>,
}

/// One row of the targets table; `pass` is `None` when it was not measured.
struct Target {
    name: String,
    pass: Option<bool>,
    detail: String,
}

impl Summary {
    fn target(&mut self, name: impl Into<String>, pass: Option<bool>, detail: impl Into<String>) {
        self.targets.push(Target {
            name: name.into(),
            pass,
            detail: detail.into(),
        });
    }
}

/// Saves `chart` as `OUT/file` at the bench's chart size.
fn save(out: &Path, file: &str, chart: &Chart) -> Result<()> {
    chart.save(&out.join(file), 1000, 620)
}

/// "; short by N %" when `value` misses `target` (by `shortfall`, a fraction), else nothing.
fn short_by(pass: bool, shortfall: f64) -> String {
    if pass {
        String::new()
    } else {
        format!("; short by {:.0} %", shortfall * 100.0)
    }
}

/// Writes the CSVs, charts and `summary.md` of a finished run into `out`.
pub fn write_outputs(
    out: &Path,
    res: &Results,
    cfg: &Config,
    opts: &BenchOptions,
    (load_start, load_end): (&str, &str),
    total_seconds: f64,
) -> Result<()> {
    let mut s = Summary {
        md: String::new(),
        targets: Vec::new(),
    };
    header(
        &mut s.md,
        res,
        cfg,
        opts,
        (load_start, load_end),
        total_seconds,
    );
    ladder::section(&mut s, out, res, cfg)?;
    threads::section(&mut s, res);
    traversal::section(&mut s, out, res, cfg)?;
    scaling::section(&mut s, out, res, cfg)?;
    instancing::section(&mut s, out, res, cfg)?;
    envmap::section(&mut s, res);
    dispatch_sections(&mut s.md, res, cfg);
    targets_table(&mut s, opts);
    write_text(&out.join("summary.md"), &s.md)?;
    eprintln!("\nwrote {}", out.join("summary.md").display());
    Ok(())
}

fn header(
    md: &mut String,
    res: &Results,
    cfg: &Config,
    opts: &BenchOptions,
    (load_start, load_end): (&str, &str),
    total_seconds: f64,
) {
    let _ = writeln!(
        md,
        "# snell bench{}\n",
        if opts.quick { " --quick" } else { "" }
    );
    let _ = writeln!(md, "- Date: {}", utc_now());
    let _ = writeln!(md, "- Machine: {}", machine());
    let _ = writeln!(
        md,
        "- Load average (1, 5, 15 min) at start: {load_start}; at end: {load_end}"
    );
    let _ = writeln!(
        md,
        "- snell threads: {}; snell sampler: {} (Mitsuba: independent); every timing is the median of {} runs (renderers interleaved); total bench time {:.0} s",
        opts.threads.map(|t| t.to_string()).unwrap_or_else(|| "all".into()),
        opts.sampler.name(),
        cfg.runs,
        total_seconds
    );
    for n in &res.notes {
        let _ = writeln!(md, "- {n}");
    }
    md.push('\n');
}

/// The portable-against-dispatched and `--native-exe` speed probes.
fn dispatch_sections(md: &mut String, res: &Results, cfg: &Config) {
    if let Some((base, disp, level)) = &res.simd {
        let _ = writeln!(
            md,
            "## Kernels: portable baseline and run-time x86-64-v3/v4\n"
        );
        let _ = writeln!(
            md,
            "The render tiles and the traversal kernels are compiled three times (portable, x86-64-v3, x86-64-v4) and the widest the CPU supports runs (`simd::dispatch`, see `docs/design/cpu-dispatch.md`). `SNELL_SIMD=baseline` forces the portable copy. Emissive room, medians of {} child processes each.\n\n| loop | emissive room M samples/s |\n|---|---:|\n| portable baseline | {:.3} |\n| dispatched ({}) | {:.3} |\n| dispatched / baseline | {:.2}× |\n",
            cfg.runs,
            base.samples_per_second / 1e6,
            level.name(),
            disp.samples_per_second / 1e6,
            disp.samples_per_second / base.samples_per_second
        );
    }
    if let Some((base, native)) = &res.native {
        let _ = writeln!(md, "## target-cpu=native\n");
        let _ = writeln!(
            md,
            "| build | emissive room M samples/s | closest hit M rays/s |\n|---|---:|---:|\n| this (portable) | {:.3} | {:.2} |\n| native | {:.3} | {:.2} |\n| native / portable | {:.2}× | {:.2}× |\n",
            base.samples_per_second / 1e6,
            base.closest_rays_per_second / 1e6,
            native.samples_per_second / 1e6,
            native.closest_rays_per_second / 1e6,
            native.samples_per_second / base.samples_per_second,
            native.closest_rays_per_second / base.closest_rays_per_second
        );
    }
}

/// The targets table, also printed.
fn targets_table(s: &mut Summary, opts: &BenchOptions) {
    let md = &mut s.md;
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(md, "| target | result | numbers |\n|---|---|---|");
    eprintln!("\ntargets:");
    for t in &s.targets {
        let verdict = match t.pass {
            Some(true) => "PASS",
            Some(false) => "MISS",
            None => "n/a",
        };
        eprintln!("  {verdict:<4} {}: {}", t.name, t.detail);
        let _ = writeln!(md, "| {} | {verdict} | {} |", t.name, t.detail);
    }
    if opts.quick {
        let _ = writeln!(md, "\n(`--quick`: smaller images and fewer samples than the targets name; the full run decides.)");
    }
}
