//! Speed probes in child processes: the emissive room's samples per second and closest-hit rays
//! per second on the heavy mesh, measured by this executable or another build (`--native-exe`)
//! run with `SNELL_BENCH_PROBE=speed:SIZE:SPP`, and with `SNELL_SIMD=baseline` for the portable
//! copy of the kernels (`crate::simd`, `docs/design/cpu-dispatch.md`). A fresh process per probe
//! keeps one build's warm caches and allocator state out of the other's numbers.

use std::path::Path;

use super::memory::PROBE_ENV;
use super::stats::median;
use super::{scenes, traversal, BenchOptions, Config};
use crate::accel::Accel;
use crate::render::{self, IntegratorKind, RenderOptions};
use crate::sampling::Pattern;
use crate::{Error, Result};

/// What the speed probe measures in a child (this build or a native one).
#[derive(Clone, Copy, Debug, Default)]
pub struct SpeedProbe {
    pub samples_per_second: f64,
    pub closest_rays_per_second: f64,
}

/// The arguments that make an executable call `bench::run` again (`--probe-args`, default
/// `bench`): the probes' command line, with the probe itself named in the environment.
pub fn probe_args(opts: &BenchOptions) -> Vec<String> {
    opts.probe_args
        .clone()
        .unwrap_or_else(|| vec!["bench".into()])
}

/// Child side: `speed:SIZE:SPP` renders the emissive room and times closest-hit rays on the
/// heavy mesh; prints `speed samples_per_second=… closest=…`.
pub fn speed_probe_main(spec: &str) -> Result<()> {
    let mut it = spec.split(':').map(|s| s.parse::<u32>().ok());
    let (Some(Some(size)), Some(Some(spp))) = (it.next(), it.next()) else {
        return Err(Error::Usage(format!(
            "speed probe {spec}: expected SIZE:SPP"
        )));
    };
    let setup = scenes::square_setup(
        scenes::room_emissive()?,
        (size, spp),
        (IntegratorKind::Path, 8),
        0,
        Pattern::default(),
    )?;
    let (_, st) = render::render(
        &setup,
        &RenderOptions {
            beauty_only: true,
            ..Default::default()
        },
    )?;
    let sps = size as f64 * size as f64 * spp as f64 / st.render_seconds;
    let heavy = scenes::mesh_scene(1_000_000)?;
    let accel = Accel::build(&heavy);
    let rays = traversal::make_rays(&accel, &heavy, 200_000).closest();
    let pool = rayon::ThreadPoolBuilder::new()
        .build()
        .map_err(|e| Error::Other(e.to_string()))?;
    let mut v = Vec::new();
    for _ in 0..3 {
        v.push(traversal::snell_closest(&pool, &accel, &rays).rays_per_second);
    }
    println!("speed samples_per_second={sps} closest={}", median(&v));
    Ok(())
}

/// Speed probes of two builds or settings (executable, `SNELL_SIMD` value), interleaved
/// `cfg.runs` times: the medians of each.
pub fn probe_pair(
    cfg: &Config,
    opts: &BenchOptions,
    first: (&Path, Option<&str>),
    second: (&Path, Option<&str>),
) -> Result<(SpeedProbe, SpeedProbe)> {
    let args = probe_args(opts);
    let spec = format!(
        "speed:{}:{}",
        cfg.room_size.min(256),
        if opts.quick { 16 } else { 64 }
    );
    let mut a = Vec::new();
    let mut b = Vec::new();
    for _ in 0..cfg.runs {
        for ((exe, simd), v) in [(first, &mut a), (second, &mut b)] {
            v.push(run_speed_probe(exe, &args, &spec, opts.threads, simd)?);
        }
    }
    Ok((median_probe(&a), median_probe(&b)))
}

/// Medians of each field over several probes.
fn median_probe(v: &[SpeedProbe]) -> SpeedProbe {
    let of = |f: fn(&SpeedProbe) -> f64| median(&v.iter().map(f).collect::<Vec<_>>());
    SpeedProbe {
        samples_per_second: of(|p| p.samples_per_second),
        closest_rays_per_second: of(|p| p.closest_rays_per_second),
    }
}

/// Runs `exe args…` with `SNELL_BENCH_PROBE=spec` (and `RAYON_NUM_THREADS` when `threads` is
/// given) and returns the `key=value` pairs of the first stdout line that starts with `tag`.
/// Shared by the speed and memory probes.
pub fn run_child(
    exe: &Path,
    args: &[String],
    spec: &str,
    threads: Option<usize>,
    simd: Option<&str>,
    tag: &str,
) -> Result<Vec<(String, String)>> {
    let mut cmd = std::process::Command::new(exe);
    cmd.args(args).env(PROBE_ENV, spec);
    match simd {
        Some(v) => cmd.env("SNELL_SIMD", v),
        None => cmd.env_remove("SNELL_SIMD"),
    };
    if let Some(t) = threads {
        cmd.env("RAYON_NUM_THREADS", t.to_string());
    }
    let o = cmd
        .output()
        .map_err(|e| Error::Other(format!("probe {spec}: cannot start {}: {e}", exe.display())))?;
    let stdout = String::from_utf8_lossy(&o.stdout);
    let line = stdout
        .lines()
        .find(|l| l.starts_with(tag) && l[tag.len()..].starts_with(' '))
        .ok_or_else(|| {
            Error::Other(format!(
                "probe {spec} ({} {}) printed no `{tag}` line (status {}): {}",
                exe.display(),
                args.join(" "),
                o.status,
                String::from_utf8_lossy(&o.stderr).trim()
            ))
        })?;
    Ok(line
        .split_whitespace()
        .skip(1)
        .filter_map(|kv| kv.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect())
}

/// A speed probe in a child, with `SNELL_SIMD` set to `simd` if given.
fn run_speed_probe(
    exe: &Path,
    args: &[String],
    spec: &str,
    threads: Option<usize>,
    simd: Option<&str>,
) -> Result<SpeedProbe> {
    let mut p = SpeedProbe::default();
    for (k, v) in run_child(exe, args, spec, threads, simd, "speed")? {
        let x = v.parse().unwrap_or(f64::NAN);
        match k.as_str() {
            "samples_per_second" => p.samples_per_second = x,
            "closest" => p.closest_rays_per_second = x,
            _ => {}
        }
    }
    Ok(p)
}
