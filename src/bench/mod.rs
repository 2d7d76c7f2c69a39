//! `snell bench`: speed paired with the error it buys, measured in one run on this machine.
//!
//! One call of [`run`]:
//! 1. renders (or reuses from `OUT/refs/`) a high-spp snell reference of every benchmark scene;
//! 2. renders each scene with snell (Whitted where it applies, path) and with Mitsuba 3
//!    (`scalar_rgb`, and `llvm_ad_rgb` when Dr.Jit finds `libLLVM-19.so`) at a ladder of spp,
//!    every rung `runs` times with the renderers interleaved, and measures each image against
//!    the reference with [`crate::compare`] (relMSE, 8×8 block error);
//! 3. times closest-hit and shadow rays on the ≈1 M triangle mesh through [`Accel`] and raw
//!    obvhs on the same rays and tree, and BVH build time against traversal speed per preset;
//! 4. renders a scaling series (1e3 … 1e6 triangles) and measures resident memory in fresh
//!    child processes;
//! 5. writes `OUT/bench.csv` (+ `traversal.csv`, `presets.csv`, `scaling.csv`), PNG charts
//!    and `OUT/summary.md` with medians, ratios and PASS/MISS per target.
//!
//! Timings are medians of `runs` repetitions; comparisons are ratios of medians taken in the
//! same run. Mitsuba is optional: without it the bench says so and charts snell alone.

pub mod font;
pub mod memory;
pub mod mitsuba;
pub mod plot;
pub mod scenes;
pub mod traversal;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::accel::Accel;
use crate::compare::{compare, read_rgb_exr, Metrics};
use crate::output::exr::{write_exr, Aovs};
use crate::render::{self, IntegratorKind, RenderOptions, Setup, SetupOptions};
use crate::sampling::Pattern;
use crate::scene::Scene;
use crate::{Error, Result};
use plot::{Chart, HLine, Series};

/// What `snell bench` does; see the module docs.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Small images, fewer rungs and rays: the whole run in a few minutes.
    pub quick: bool,
    /// Output directory (created): CSVs, charts, summary, `refs/`, `mitsuba/`, `images/`.
    pub out: PathBuf,
    /// Python interpreter with `mitsuba` and `numpy`; default: `SNELL_MITSUBA_PYTHON`, the
    /// repository's `.venv/bin/python`, then `python3`.
    pub mitsuba_python: Option<PathBuf>,
    /// Skip Mitsuba even when it is installed.
    pub no_mitsuba: bool,
    /// Re-render the cached references.
    pub regen: bool,
    /// Repetitions of every timing (median reported); default 3, at least 1.
    pub runs: Option<u32>,
    /// Worker threads for snell (default: all cores). Mitsuba uses all cores.
    pub threads: Option<usize>,
    /// Only these sections (comma-separated: `render`, `traversal`, `scaling`, `simd`);
    /// default all.
    pub only: Option<String>,
    /// Arguments that make this executable call [`run`] again, for the memory probes run in
    /// child processes (`current_exe() ARGS…` with `SNELL_BENCH_PROBE` set). Default `["bench"]`.
    pub probe_args: Option<Vec<String>>,
    /// Another build of snell (e.g. `-C target-cpu=native`) to compare speed with: the bench
    /// runs the same speed probe in this executable and in that one and reports the ratio.
    pub native_exe: Option<PathBuf>,
    /// Only these render-ladder scenes (comma-separated: `room-whitted`, `room-path`,
    /// `room-emissive`, `mesh-1m`); default all. For a subset that fits a time budget.
    pub scenes: Option<String>,
    /// Replaces every scene's spp ladder (e.g. `[4, 16, 64]`).
    pub ladder: Option<Vec<u32>>,
    /// Replaces every scene's reference spp (the cache file names carry it).
    pub ref_spp: Option<u32>,
    /// snell's sample pattern on the ladder (the references always use the default).
    pub sampler: Pattern,
}

impl Default for BenchOptions {
    fn default() -> Self {
        BenchOptions {
            quick: false,
            out: PathBuf::from("bench-out"),
            mitsuba_python: None,
            no_mitsuba: false,
            regen: false,
            runs: None,
            threads: None,
            only: None,
            probe_args: None,
            native_exe: None,
            scenes: None,
            ladder: None,
            ref_spp: None,
            sampler: Pattern::default(),
        }
    }
}

/// Sizes of one bench mode.
#[derive(Clone, Debug)]
struct Config {
    /// The emissive room (the speed target's scene).
    room_size: u32,
    /// The point-light room (Whitted and path).
    path_size: u32,
    ladder: Vec<u32>,
    ref_spp: u32,
    whitted_ref_spp: u32,
    mesh_size: u32,
    mesh_ladder: Vec<u32>,
    mesh_ref_spp: u32,
    mesh_tris: usize,
    scaling: Vec<usize>,
    scaling_size: u32,
    scaling_spp: u32,
    traversal_rays: usize,
    runs: u32,
    quick: bool,
}

impl Config {
    fn new(o: &BenchOptions) -> Config {
        let runs = o.runs.unwrap_or(3).max(1);
        if o.quick {
            Config {
                room_size: 128,
                path_size: 128,
                ladder: vec![4, 16, 64],
                ref_spp: 512,
                whitted_ref_spp: 256,
                mesh_size: 96,
                mesh_ladder: vec![4, 16],
                mesh_ref_spp: 256,
                mesh_tris: 1_000_000,
                scaling: vec![1_000, 10_000, 100_000, 1_000_000],
                scaling_size: 96,
                scaling_spp: 16,
                traversal_rays: 200_000,
                runs,
                quick: true,
            }
        } else {
            Config {
                room_size: 512,
                path_size: 256,
                ladder: vec![4, 16, 64, 256],
                ref_spp: 2048,
                whitted_ref_spp: 1024,
                mesh_size: 256,
                mesh_ladder: vec![4, 16, 64],
                mesh_ref_spp: 1024,
                mesh_tris: 1_000_000,
                scaling: vec![1_000, 10_000, 100_000, 1_000_000],
                scaling_size: 256,
                scaling_spp: 16,
                traversal_rays: 1_000_000,
                runs,
                quick: false,
            }
        }
    }
}

/// One benchmark scene of the render ladder.
struct BenchScene {
    name: &'static str,
    scene: Scene,
    load_seconds: f64,
    integrator: IntegratorKind,
    max_depth: u32,
    size: u32,
    ladder: Vec<u32>,
    ref_spp: u32,
    /// Render it with Mitsuba too (Mitsuba's Whitted is a Python integrator: not timed).
    mitsuba: bool,
}

/// One row of `bench.csv`: a renderer at one spp on one scene (medians over `runs`).
#[derive(Clone, Debug)]
pub struct Row {
    pub scene: String,
    pub renderer: String,
    pub spp: u32,
    pub width: u32,
    pub height: u32,
    pub seconds: f64,
    pub seconds_min: f64,
    pub seconds_max: f64,
    pub runs: u32,
    pub samples_per_second: f64,
    /// CPU seconds of the render, all threads (median): what the work costs, whatever else
    /// runs on the machine.
    pub cpu_seconds: f64,
    pub rays_per_second: Option<f64>,
    pub rel_mse: f64,
    pub block_error: f64,
    pub brightness: f64,
    pub load_seconds: f64,
}

/// CPU seconds (user + system) this process has used so far, all threads
/// (`/proc/self/stat`, clock ticks of 10 ms); NaN where unavailable.
pub fn process_cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let Some(rest) = stat.rfind(')').map(|i| &stat[i + 2..]) else {
        return f64::NAN;
    };
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok());
    match (tick(11), tick(12)) {
        (Some(u), Some(s)) => (u + s) / 100.0,
        _ => f64::NAN,
    }
}

fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return f64::NAN;
    }
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        })
}

fn integrator_name(k: IntegratorKind) -> &'static str {
    match k {
        IntegratorKind::Whitted => "whitted",
        IntegratorKind::Path => "path",
    }
}

fn mkdir(p: &Path) -> Result<()> {
    std::fs::create_dir_all(p).map_err(|e| Error::io(p, e))
}

fn write_text(p: &Path, s: &str) -> Result<()> {
    crate::output::atomic_write(p, |tmp| std::fs::write(tmp, s).map_err(|e| Error::io(p, e)))
}

/// Seed of the references: far from the ladder's seed 0, so their noise is independent.
const REF_SEED: u64 = 0x0005_eed0_f4ef;

/// Everything measured, for the summary and the targets.
#[derive(Default)]
struct Results {
    rows: Vec<Row>,
    traversal: Option<TraversalResult>,
    presets: Vec<PresetResult>,
    scaling: Vec<ScalingResult>,
    native: Option<(SpeedProbe, SpeedProbe)>,
    /// This build's render loop forced to the portable baseline, and as dispatched at run
    /// time (x86-64-v3 or v4 where the CPU has it), with the level that was dispatched.
    simd: Option<(SpeedProbe, SpeedProbe, crate::simd::Level)>,
    notes: Vec<String>,
}

#[derive(Clone, Debug)]
struct TraversalResult {
    triangles: usize,
    threads: usize,
    primary: usize,
    bounce: usize,
    shadow: usize,
    snell_closest: f64,
    raw_closest: f64,
    snell_shadow: f64,
    raw_shadow: f64,
    snell_closest_hits: usize,
    raw_closest_hits: usize,
    snell_shadow_hits: usize,
    raw_shadow_hits: usize,
    snell_build: f64,
    raw_build: f64,
    snell_bytes: usize,
    raw_bytes: usize,
}

#[derive(Clone, Debug)]
struct PresetResult {
    name: &'static str,
    snell_build: f64,
    snell_closest: f64,
    raw_build: f64,
    raw_closest: f64,
}

#[derive(Clone, Debug)]
struct ScalingResult {
    triangles: usize,
    build_seconds: f64,
    render_seconds: f64,
    mem: Option<memory::MemoryProbe>,
}

/// What the speed probe measures in a child (this build or a native one).
#[derive(Clone, Copy, Debug, Default)]
pub struct SpeedProbe {
    pub samples_per_second: f64,
    pub closest_rays_per_second: f64,
}

/// Runs the benchmark; see [`BenchOptions`] and the module docs.
pub fn run(opts: &BenchOptions) -> Result<()> {
    // Child-process modes (memory and speed probes) come first: nothing else is touched.
    if let Some(spec) = std::env::var_os(memory::PROBE_ENV) {
        let spec = spec.to_string_lossy().to_string();
        if let Some(rest) = spec.strip_prefix("speed:") {
            return speed_probe_main(rest);
        }
        return memory::probe_main(&spec);
    }
    let cfg = Config::new(opts);
    let sections: Vec<String> = match &opts.only {
        Some(s) => s
            .split(',')
            .map(|t| t.trim().to_ascii_lowercase())
            .filter(|t| !t.is_empty())
            .collect(),
        None => vec![
            "render".into(),
            "traversal".into(),
            "scaling".into(),
            "simd".into(),
        ],
    };
    for s in &sections {
        if !["render", "traversal", "scaling", "simd"].contains(&s.as_str()) {
            return Err(Error::Usage(format!(
                "--only {s}: sections are render, traversal, scaling, simd"
            )));
        }
    }
    let out = opts.out.clone();
    mkdir(&out)?;
    let t_all = Instant::now();
    let load_start = loadavg();
    let threads = opts.threads.unwrap_or_else(rayon::current_num_threads);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Other(format!("cannot start worker threads: {e}")))?;
    eprintln!(
        "snell bench{}: {} → {} (load average {load_start})",
        if opts.quick { " --quick" } else { "" },
        machine(),
        out.display()
    );

    let mut res = Results::default();

    // The heavy mesh is shared by the render ladder, the traversal benchmark and the scaling
    // series.
    let t = Instant::now();
    let heavy = scenes::mesh_scene(cfg.mesh_tris)?;
    let heavy_load = t.elapsed().as_secs_f64();

    if sections.iter().any(|s| s == "render") {
        let mi = if opts.no_mitsuba {
            res.notes.push("Mitsuba skipped (--no-mitsuba).".into());
            None
        } else {
            match mitsuba::detect(opts.mitsuba_python.as_deref(), &out.join("mitsuba"))? {
                Ok(m) => {
                    eprintln!(
                        "Mitsuba {} via {}: variants {}",
                        m.version,
                        m.python.display(),
                        m.variants.join(", ")
                    );
                    for n in &m.notes {
                        eprintln!("  {n}");
                        res.notes.push(format!("Mitsuba {n}"));
                    }
                    res.notes.push(format!(
                        "Mitsuba {} ({}), variants: {}.",
                        m.version,
                        m.python.display(),
                        m.variants.join(", ")
                    ));
                    Some(m)
                }
                Err(why) => {
                    eprintln!("Mitsuba not available: {why}; charting snell alone");
                    res.notes
                        .push(format!("Mitsuba not available: {why}. Snell alone."));
                    None
                }
            }
        };
        let mut list = Vec::new();
        let t = Instant::now();
        let room = scenes::room()?;
        let room_load = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let emissive = scenes::room_emissive()?;
        let emissive_load = t.elapsed().as_secs_f64();
        list.push(BenchScene {
            name: "room-whitted",
            scene: room.clone(),
            load_seconds: room_load,
            integrator: IntegratorKind::Whitted,
            max_depth: 8,
            size: cfg.path_size,
            ladder: cfg.ladder.clone(),
            ref_spp: cfg.whitted_ref_spp,
            mitsuba: false,
        });
        list.push(BenchScene {
            name: "room-path",
            scene: room,
            load_seconds: room_load,
            integrator: IntegratorKind::Path,
            max_depth: 8,
            size: cfg.path_size,
            ladder: cfg.ladder.clone(),
            ref_spp: cfg.ref_spp,
            mitsuba: true,
        });
        list.push(BenchScene {
            name: "room-emissive",
            scene: emissive,
            load_seconds: emissive_load,
            integrator: IntegratorKind::Path,
            max_depth: 8,
            size: cfg.room_size,
            ladder: cfg.ladder.clone(),
            ref_spp: cfg.ref_spp,
            mitsuba: true,
        });
        list.push(BenchScene {
            name: "mesh-1m",
            scene: heavy.clone(),
            load_seconds: heavy_load,
            integrator: IntegratorKind::Path,
            max_depth: 8,
            size: cfg.mesh_size,
            ladder: cfg.mesh_ladder.clone(),
            ref_spp: cfg.mesh_ref_spp,
            // Quick: Mitsuba would spend most of its time loading the 1 M triangle PLY.
            mitsuba: !opts.quick,
        });
        if let Some(names) = &opts.scenes {
            let want: Vec<&str> = names.split(',').map(str::trim).collect();
            for w in &want {
                if !list.iter().any(|bs| bs.name == *w) {
                    return Err(Error::Usage(format!(
                        "--scenes {w}: scenes are room-whitted, room-path, room-emissive, mesh-1m"
                    )));
                }
            }
            list.retain(|bs| want.contains(&bs.name));
        }
        for bs in &mut list {
            if let Some(l) = &opts.ladder {
                bs.ladder = l.clone();
            }
            if let Some(r) = opts.ref_spp {
                bs.ref_spp = r;
            }
        }
        if opts.scenes.is_some() || opts.ladder.is_some() || opts.ref_spp.is_some() {
            res.notes.push(format!(
                "Subset: scenes {}, spp ladder {}, reference spp {}.",
                opts.scenes.as_deref().unwrap_or("all"),
                opts.ladder
                    .as_ref()
                    .map(|l| l
                        .iter()
                        .map(|v| v.to_string())
                        .collect::<Vec<_>>()
                        .join(", "))
                    .unwrap_or_else(|| "default".into()),
                opts.ref_spp
                    .map(|v| v.to_string())
                    .unwrap_or_else(|| "default".into())
            ));
        }
        for bs in &list {
            let t = Instant::now();
            let rows = bench_scene(bs, &cfg, opts, mi.as_ref(), &out)?;
            eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
            res.rows.extend(rows);
            write_bench_csv(&out.join("bench.csv"), &res.rows)?;
        }
    }

    if sections.iter().any(|s| s == "traversal") {
        let t = Instant::now();
        let (tr, pr) = bench_traversal(&heavy, &cfg, &pool)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
        res.traversal = Some(tr);
        res.presets = pr;
    }

    if sections.iter().any(|s| s == "scaling") {
        let t = Instant::now();
        res.scaling = bench_scaling(&cfg, opts, &heavy)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
    }

    if sections.iter().any(|s| s == "simd") {
        eprintln!("\nrender loop: portable baseline against run-time dispatch");
        let me = std::env::current_exe().map_err(|e| Error::Other(format!("current_exe: {e}")))?;
        let (a, b) = probe_pair(&cfg, opts, (&me, Some("baseline")), (&me, None))?;
        eprintln!(
            "  emissive room: {:.3} → {:.3} M samples/s ({:.2}×, {:?})",
            a.samples_per_second / 1e6,
            b.samples_per_second / 1e6,
            b.samples_per_second / a.samples_per_second,
            crate::simd::level()
        );
        res.simd = Some((a, b, crate::simd::level()));
    }

    if let Some(native) = &opts.native_exe {
        let me = std::env::current_exe().map_err(|e| Error::Other(format!("current_exe: {e}")))?;
        res.native = Some(probe_pair(&cfg, opts, (&me, None), (native, None))?);
    }

    let load_end = loadavg();
    write_outputs(
        &out,
        &res,
        &cfg,
        opts,
        &load_start,
        &load_end,
        t_all.elapsed().as_secs_f64(),
    )?;
    Ok(())
}

fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let n = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!("{cpu}, {n} threads available")
}

/// Today's date (UTC) as YYYY-MM-DD HH:MM.
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0);
    let days = secs.div_euclid(86_400);
    let rem = secs.rem_euclid(86_400);
    // Civil date from days since 1970-01-01 (proleptic Gregorian).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = if m <= 2 { y + 1 } else { y };
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60
    )
}

fn setup_for(bs: &BenchScene, spp: u32, seed: u64, sampler: Pattern) -> Result<Setup> {
    render::resolve(
        bs.scene.clone(),
        &SetupOptions {
            width: Some(bs.size),
            height: Some(bs.size),
            spp: Some(spp),
            integrator: bs.integrator,
            max_depth: Some(bs.max_depth),
            seed,
            sampler,
            ..Default::default()
        },
    )
}

fn rgb(film: &crate::film::Film) -> Vec<[f32; 3]> {
    film.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect()
}

fn beauty_only() -> Aovs {
    Aovs {
        albedo: false,
        normal: false,
        depth: false,
    }
}

/// The cached reference of `bs` (rendered when missing or with `--regen`).
fn reference(bs: &BenchScene, opts: &BenchOptions, out: &Path) -> Result<Vec<[f32; 3]>> {
    let dir = out.join("refs");
    mkdir(&dir)?;
    let path = dir.join(format!(
        "{}-{}x{}-{}-d{}-{}spp.exr",
        bs.name,
        bs.size,
        bs.size,
        integrator_name(bs.integrator),
        bs.max_depth,
        bs.ref_spp
    ));
    if !opts.regen {
        if let Ok((w, h, px)) = read_rgb_exr(&path) {
            if (w, h) == (bs.size, bs.size) {
                eprintln!("  reference {} (cached)", path.display());
                return Ok(px);
            }
        }
    }
    eprintln!(
        "  reference: {} spp at {}×{} ({}) …",
        bs.ref_spp,
        bs.size,
        bs.size,
        integrator_name(bs.integrator)
    );
    let setup = setup_for(bs, bs.ref_spp, REF_SEED, Pattern::default())?;
    let (film, stats) = render::render(
        &setup,
        &RenderOptions {
            threads: None,
            beauty_only: true,
            ..Default::default()
        },
    )?;
    eprintln!(
        "  reference done in {:.1} s → {}",
        stats.render_seconds,
        path.display()
    );
    write_exr(&path, &film, beauty_only(), false)?;
    Ok(rgb(&film))
}

/// Renders the ladder of one scene with every renderer; returns one row per renderer and spp.
fn bench_scene(
    bs: &BenchScene,
    cfg: &Config,
    opts: &BenchOptions,
    mi: Option<&mitsuba::Mitsuba>,
    out: &Path,
) -> Result<Vec<Row>> {
    eprintln!(
        "scene {} ({} triangles, {} spheres, {}×{}, {} depth {})",
        bs.name,
        bs.scene.triangle_count(),
        bs.scene.spheres.len(),
        bs.size,
        bs.size,
        integrator_name(bs.integrator),
        bs.max_depth
    );
    let reference = reference(bs, opts, out)?;
    let n = bs.size;
    let img_dir = out.join("images");
    mkdir(&img_dir)?;

    // Mitsuba: export once, warm up every variant (fills Dr.Jit's kernel cache; untimed).
    let mut variants: Vec<String> = Vec::new();
    let mi_dir = out.join("mitsuba").join(bs.name);
    if let (Some(m), true) = (mi, bs.mitsuba) {
        let setup = setup_for(bs, 1, 0, opts.sampler)?;
        crate::export::mitsuba::export(&setup, &mi_dir)?;
        for v in &m.variants {
            match m.render(
                v,
                &mi_dir.join("scene.xml"),
                &mi_dir.join(format!("warmup-{v}.exr")),
                1,
            ) {
                Ok(_) => variants.push(v.clone()),
                Err(e) => eprintln!("  mitsuba {v}: {e} (left out)"),
            }
        }
    }

    let snell_name = format!("snell {}", integrator_name(bs.integrator));
    let mut rows = Vec::new();
    let render_opts = RenderOptions {
        threads: opts.threads,
        beauty_only: true,
        ..Default::default()
    };
    for &spp in &bs.ladder {
        let setup = setup_for(bs, spp, 0, opts.sampler)?;
        let mut snell_t = Vec::new();
        let mut snell_cpu = Vec::new();
        let mut snell_build = Vec::new();
        let mut snell_rays = Vec::new();
        let mut snell_metrics: Option<Metrics> = None;
        let mut mi_t: Vec<Vec<f64>> = vec![Vec::new(); variants.len()];
        let mut mi_cpu: Vec<Vec<f64>> = vec![Vec::new(); variants.len()];
        let mut mi_load: Vec<Vec<f64>> = vec![Vec::new(); variants.len()];
        let mut mi_metrics: Vec<Option<Metrics>> = vec![None; variants.len()];
        for run in 0..cfg.runs {
            // Interleaved: load drift on the shared machine hits every renderer alike.
            let c0 = process_cpu_seconds();
            let (film, stats) = render::render(&setup, &render_opts)?;
            // Includes the BVH build, a few milliseconds for these scenes.
            snell_cpu.push(process_cpu_seconds() - c0);
            snell_t.push(stats.render_seconds);
            snell_build.push(stats.build_seconds);
            snell_rays.push(stats.rays as f64 / stats.render_seconds.max(1e-12));
            if run == 0 {
                let img = rgb(&film);
                snell_metrics = Some(compare(&img, &reference, n, n));
                write_exr(
                    &img_dir.join(format!(
                        "{}-{}-{spp}spp.exr",
                        bs.name,
                        snell_name.replace(' ', "-")
                    )),
                    &film,
                    beauty_only(),
                    false,
                )?;
            }
            if let Some(m) = mi {
                for (k, v) in variants.iter().enumerate() {
                    let img_path = mi_dir.join(format!("{v}-{spp}spp.exr"));
                    let r = m.render(v, &mi_dir.join("scene.xml"), &img_path, spp)?;
                    mi_t[k].push(r.render_seconds);
                    mi_cpu[k].push(r.render_cpu_seconds);
                    mi_load[k].push(r.load_seconds);
                    if run == 0 {
                        let (w, h, img) = read_rgb_exr(&img_path)?;
                        if (w, h) != (n, n) {
                            return Err(Error::Other(format!(
                                "{}: Mitsuba wrote {w}×{h}, expected {n}×{n}",
                                img_path.display()
                            )));
                        }
                        mi_metrics[k] = Some(compare(&img, &reference, n, n));
                    }
                }
            }
        }
        let samples = n as f64 * n as f64 * spp as f64;
        let sm = snell_metrics.expect("one run at least");
        let t = median(&snell_t);
        let (lo, hi) = min_max(&snell_t);
        rows.push(Row {
            scene: bs.name.into(),
            renderer: snell_name.clone(),
            spp,
            width: n,
            height: n,
            seconds: t,
            seconds_min: lo,
            seconds_max: hi,
            runs: cfg.runs,
            samples_per_second: samples / t,
            cpu_seconds: median(&snell_cpu),
            rays_per_second: Some(median(&snell_rays)),
            rel_mse: sm.rel_mse,
            block_error: sm.block_rel_error,
            brightness: sm.brightness_ratio,
            load_seconds: bs.load_seconds + median(&snell_build),
        });
        eprintln!(
            "  {spp:>5} spp  {:<22} {:>8.3} s  {:>6.2} M samples/s  relMSE {:.3e}  block {:.4}",
            snell_name,
            t,
            samples / t / 1e6,
            sm.rel_mse,
            sm.block_rel_error
        );
        for (k, v) in variants.iter().enumerate() {
            let mm = mi_metrics[k].clone().expect("one run at least");
            let t = median(&mi_t[k]);
            let (lo, hi) = min_max(&mi_t[k]);
            let name = format!("mitsuba {v}");
            rows.push(Row {
                scene: bs.name.into(),
                renderer: name.clone(),
                spp,
                width: n,
                height: n,
                seconds: t,
                seconds_min: lo,
                seconds_max: hi,
                runs: cfg.runs,
                samples_per_second: samples / t,
                cpu_seconds: median(&mi_cpu[k]),
                rays_per_second: None,
                rel_mse: mm.rel_mse,
                block_error: mm.block_rel_error,
                brightness: mm.brightness_ratio,
                load_seconds: median(&mi_load[k]),
            });
            eprintln!(
                "  {spp:>5} spp  {:<22} {:>8.3} s  {:>6.2} M samples/s  relMSE {:.3e}  block {:.4}",
                name,
                t,
                samples / t / 1e6,
                mm.rel_mse,
                mm.block_rel_error
            );
        }
    }
    Ok(rows)
}

fn bench_traversal(
    heavy: &Scene,
    cfg: &Config,
    pool: &rayon::ThreadPool,
) -> Result<(TraversalResult, Vec<PresetResult>)> {
    use traversal::*;
    eprintln!(
        "traversal: {} triangles, {} camera rays",
        heavy.triangle_count(),
        cfg.traversal_rays
    );
    // The preset Accel::build uses, so that these figures are the renderer's.
    let preset = crate::accel::default_build_params();
    let accel = Accel::build_with(heavy, preset);
    let rays = make_rays(&accel, heavy, cfg.traversal_rays);
    let closest = rays.closest();
    let tris = obvhs_triangles(heavy);
    let raw = RawBvh::build(&tris, preset, false);

    let mut sc = Vec::new();
    let mut rc = Vec::new();
    let mut ss = Vec::new();
    let mut rs = Vec::new();
    let mut hits = (0, 0, 0, 0);
    for _ in 0..cfg.runs {
        let a = snell_closest(pool, &accel, &closest);
        let b = raw_closest(pool, &raw, &closest);
        let c = snell_shadow(pool, &accel, &rays.shadow);
        let d = raw_shadow(pool, &raw, &rays.shadow);
        sc.push(a.rays_per_second);
        rc.push(b.rays_per_second);
        ss.push(c.rays_per_second);
        rs.push(d.rays_per_second);
        hits = (a.hits, b.hits, c.hits, d.hits);
    }
    let mut sb = Vec::new();
    let mut rb = Vec::new();
    for _ in 0..cfg.runs {
        sb.push(Accel::build_with(heavy, preset).build_time.as_secs_f64());
        rb.push(RawBvh::build(&tris, preset, false).build_seconds);
    }
    let tr = TraversalResult {
        triangles: heavy.triangle_count(),
        threads: pool.current_num_threads(),
        primary: rays.primary.len(),
        bounce: rays.bounce.len(),
        shadow: rays.shadow.len(),
        snell_closest: median(&sc),
        raw_closest: median(&rc),
        snell_shadow: median(&ss),
        raw_shadow: median(&rs),
        snell_closest_hits: hits.0,
        raw_closest_hits: hits.1,
        snell_shadow_hits: hits.2,
        raw_shadow_hits: hits.3,
        snell_build: median(&sb),
        raw_build: median(&rb),
        snell_bytes: accel.memory_bytes(),
        raw_bytes: raw.memory_bytes(),
    };
    eprintln!(
        "  closest hit: snell {:.2} M rays/s, raw obvhs {:.2} M rays/s (×{:.2}); shadow: snell {:.2}, raw {:.2} (×{:.2})",
        tr.snell_closest / 1e6,
        tr.raw_closest / 1e6,
        tr.raw_closest / tr.snell_closest,
        tr.snell_shadow / 1e6,
        tr.raw_shadow / 1e6,
        tr.raw_shadow / tr.snell_shadow
    );
    drop(raw);
    drop(accel);

    let mut presets_out = Vec::new();
    let preset_runs = if cfg.quick { 1 } else { cfg.runs };
    for (name, p) in presets() {
        let mut sbt = Vec::new();
        let mut sct = Vec::new();
        let mut rbt = Vec::new();
        let mut rct = Vec::new();
        for _ in 0..preset_runs {
            let a = Accel::build_with(heavy, p);
            sbt.push(a.build_time.as_secs_f64());
            sct.push(snell_closest(pool, &a, &closest).rays_per_second);
            drop(a);
            let r = RawBvh::build(&tris, p, true);
            rbt.push(r.build_seconds);
            rct.push(raw_closest(pool, &r, &closest).rays_per_second);
        }
        let pr = PresetResult {
            name,
            snell_build: median(&sbt),
            snell_closest: median(&sct),
            raw_build: median(&rbt),
            raw_closest: median(&rct),
        };
        eprintln!(
            "  preset {name:<10} snell build {:.3} s, {:.2} M rays/s; raw obvhs build {:.3} s, {:.2} M rays/s",
            pr.snell_build,
            pr.snell_closest / 1e6,
            pr.raw_build,
            pr.raw_closest / 1e6
        );
        presets_out.push(pr);
    }
    Ok((tr, presets_out))
}

fn bench_scaling(cfg: &Config, opts: &BenchOptions, heavy: &Scene) -> Result<Vec<ScalingResult>> {
    let exe = std::env::current_exe().map_err(|e| Error::Other(format!("current_exe: {e}")))?;
    let args = opts
        .probe_args
        .clone()
        .unwrap_or_else(|| vec!["bench".into()]);
    let mut out = Vec::new();
    eprintln!(
        "scaling: {}×{} path depth 8, {} spp",
        cfg.scaling_size, cfg.scaling_size, cfg.scaling_spp
    );
    for &n in &cfg.scaling {
        let scene = if n == cfg.mesh_tris {
            heavy.clone()
        } else {
            scenes::mesh_scene(n)?
        };
        let setup = render::resolve(
            scene,
            &SetupOptions {
                width: Some(cfg.scaling_size),
                height: Some(cfg.scaling_size),
                spp: Some(cfg.scaling_spp),
                integrator: IntegratorKind::Path,
                max_depth: Some(8),
                ..Default::default()
            },
        )?;
        let mut bt = Vec::new();
        let mut rt = Vec::new();
        for _ in 0..cfg.runs {
            let (_, st) = render::render(
                &setup,
                &RenderOptions {
                    threads: opts.threads,
                    beauty_only: true,
                    ..Default::default()
                },
            )?;
            bt.push(st.build_seconds);
            rt.push(st.render_seconds);
        }
        let mem = match memory::measure(&exe, &args, n, opts.threads) {
            Ok(m) => Some(m),
            Err(e) => {
                eprintln!("  memory probe for {n}: {e}");
                None
            }
        };
        let r = ScalingResult {
            triangles: setup.scene.triangle_count(),
            build_seconds: median(&bt),
            render_seconds: median(&rt),
            mem,
        };
        eprintln!(
            "  {:>8} triangles: build {:.4} s, render {:.3} s{}",
            r.triangles,
            r.build_seconds,
            r.render_seconds,
            r.mem
                .map(|m| format!(
                    ", resident {:.0} B/triangle steady, {:.0} B/triangle peak",
                    m.steady_per_tri(),
                    m.peak_per_tri()
                ))
                .unwrap_or_default()
        );
        out.push(r);
    }
    Ok(out)
}

/// Child side of the native comparison: `speed:SIZE:SPP` renders the emissive room and times
/// closest-hit rays on the heavy mesh; prints `speed samples_per_second=… closest=…`.
fn speed_probe_main(spec: &str) -> Result<()> {
    let mut it = spec.split(':').map(|s| s.parse::<u32>().ok());
    let (Some(Some(size)), Some(Some(spp))) = (it.next(), it.next()) else {
        return Err(Error::Usage(format!(
            "speed probe {spec}: expected SIZE:SPP"
        )));
    };
    let setup = render::resolve(
        scenes::room_emissive()?,
        &SetupOptions {
            width: Some(size),
            height: Some(size),
            spp: Some(spp),
            integrator: IntegratorKind::Path,
            max_depth: Some(8),
            ..Default::default()
        },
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
fn probe_pair(
    cfg: &Config,
    opts: &BenchOptions,
    first: (&Path, Option<&str>),
    second: (&Path, Option<&str>),
) -> Result<(SpeedProbe, SpeedProbe)> {
    let args = opts
        .probe_args
        .clone()
        .unwrap_or_else(|| vec!["bench".into()]);
    let spec = format!(
        "speed:{}:{}",
        cfg.room_size.min(256),
        if opts.quick { 16 } else { 64 }
    );
    let mut a = Vec::new();
    let mut b = Vec::new();
    for _ in 0..cfg.runs {
        a.push(run_speed_probe(
            first.0,
            &args,
            &spec,
            opts.threads,
            first.1,
        )?);
        b.push(run_speed_probe(
            second.0,
            &args,
            &spec,
            opts.threads,
            second.1,
        )?);
    }
    Ok((median_probe(&a), median_probe(&b)))
}

/// Medians of each field over several probes.
fn median_probe(v: &[SpeedProbe]) -> SpeedProbe {
    SpeedProbe {
        samples_per_second: median(&v.iter().map(|p| p.samples_per_second).collect::<Vec<_>>()),
        closest_rays_per_second: median(
            &v.iter()
                .map(|p| p.closest_rays_per_second)
                .collect::<Vec<_>>(),
        ),
    }
}

/// A speed probe in a child, with `SNELL_SIMD` set to `simd` if given.
fn run_speed_probe(
    exe: &Path,
    args: &[String],
    spec: &str,
    threads: Option<usize>,
    simd: Option<&str>,
) -> Result<SpeedProbe> {
    let mut cmd = std::process::Command::new(exe);
    cmd.args(args).env(memory::PROBE_ENV, spec);
    match simd {
        Some(v) => cmd.env("SNELL_SIMD", v),
        None => cmd.env_remove("SNELL_SIMD"),
    };
    if let Some(t) = threads {
        cmd.env("RAYON_NUM_THREADS", t.to_string());
    }
    let o = cmd
        .output()
        .map_err(|e| Error::Other(format!("speed probe: cannot start {}: {e}", exe.display())))?;
    let s = String::from_utf8_lossy(&o.stdout);
    let line = s.lines().find(|l| l.starts_with("speed ")).ok_or_else(|| {
        Error::Other(format!(
            "speed probe {} printed no result: {}",
            exe.display(),
            String::from_utf8_lossy(&o.stderr).trim()
        ))
    })?;
    let mut p = SpeedProbe::default();
    for kv in line.split_whitespace().skip(1) {
        if let Some((k, v)) = kv.split_once('=') {
            let x = v.parse().unwrap_or(f64::NAN);
            match k {
                "samples_per_second" => p.samples_per_second = x,
                "closest" => p.closest_rays_per_second = x,
                _ => {}
            }
        }
    }
    Ok(p)
}

// ---------------------------------------------------------------- outputs

fn csv_f(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6e}")
    } else {
        String::new()
    }
}

fn write_bench_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut s = String::from(
        "scene,renderer,spp,seconds,samples_per_s,rays_per_s,rel_mse,block_error,load_seconds,\
         width,height,runs,seconds_min,seconds_max,brightness_ratio,cpu_seconds,samples_per_cpu_s\n",
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
        );
    }
    write_text(path, &s)
}

/// A renderer's (seconds, relMSE) line, sorted by time.
fn err_line(rows: &[Row], scene: &str, renderer: &str) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.scene == scene && r.renderer == renderer)
        .map(|r| (r.seconds, r.rel_mse))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// Log–log interpolation of `line` at time `t`, extrapolating with the end segments.
fn interp_loglog(line: &[(f64, f64)], t: f64) -> f64 {
    let l: Vec<(f64, f64)> = line
        .iter()
        .filter(|p| p.0 > 0.0 && p.1 > 0.0)
        .map(|p| (p.0.ln(), p.1.ln()))
        .collect();
    if l.is_empty() {
        return f64::NAN;
    }
    if l.len() == 1 {
        // One point: assume the Monte Carlo rate, error ∝ 1/time.
        return (l[0].1 - (t.ln() - l[0].0)).exp();
    }
    let x = t.ln();
    let k = if x <= l[0].0 {
        0
    } else if x >= l[l.len() - 1].0 {
        l.len() - 2
    } else {
        (0..l.len() - 1).find(|&i| x <= l[i + 1].0).unwrap_or(0)
    };
    let (a, b) = (l[k], l[k + 1]);
    let s = if b.0 > a.0 {
        (b.1 - a.1) / (b.0 - a.0)
    } else {
        -1.0
    };
    (a.1 + s * (x - a.0)).exp()
}

struct Target {
    name: String,
    pass: Option<bool>,
    detail: String,
}

fn write_outputs(
    out: &Path,
    res: &Results,
    cfg: &Config,
    opts: &BenchOptions,
    load_start: &str,
    load_end: &str,
    total_seconds: f64,
) -> Result<()> {
    let mut targets: Vec<Target> = Vec::new();
    let mut md = String::new();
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

    // ---- render ladder ----
    if !res.rows.is_empty() {
        write_bench_csv(&out.join("bench.csv"), &res.rows)?;
        let _ = writeln!(md, "## Renders against the reference\n");
        let _ = writeln!(
            md,
            "Seconds = the render alone (median); load = scene load + BVH build (snell) or \
             `load_file` (Mitsuba). Error against a high-spp snell reference of the same scene \
             (other seed, default sampler).\n"
        );
        let _ = writeln!(
            md,
            "| scene | renderer | spp | size | seconds | CPU s | M samples/s | M rays/s | relMSE | block error | brightness | load s |"
        );
        let _ = writeln!(
            md,
            "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for r in &res.rows {
            let _ =
                writeln!(
                md,
                "| {} | {} | {} | {}×{} | {:.3} | {:.3} | {:.3} | {} | {:.3e} | {:.4} | {:.4} | {:.3} |",
                r.scene,
                r.renderer,
                r.spp,
                r.width,
                r.height,
                r.seconds,
                r.cpu_seconds,
                r.samples_per_second / 1e6,
                r.rays_per_second.map(|v| format!("{:.2}", v / 1e6)).unwrap_or_else(|| "–".into()),
                r.rel_mse,
                r.block_error,
                r.brightness,
                r.load_seconds
            );
        }
        md.push('\n');

        // Charts: error against time per scene.
        let mut scene_names: Vec<String> = Vec::new();
        for r in &res.rows {
            if !scene_names.contains(&r.scene) {
                scene_names.push(r.scene.clone());
            }
        }
        for s in &scene_names {
            let mut renderers: Vec<String> = Vec::new();
            for r in res.rows.iter().filter(|r| &r.scene == s) {
                if !renderers.contains(&r.renderer) {
                    renderers.push(r.renderer.clone());
                }
            }
            let first = res.rows.iter().find(|r| &r.scene == s).expect("rows");
            let chart = Chart {
                title: format!(
                    "{s}, {}x{}: error against render time",
                    first.width, first.height
                ),
                x_label: "render seconds (median)".into(),
                y_label: "relMSE vs reference".into(),
                x_log: true,
                y_log: true,
                series: renderers
                    .iter()
                    .map(|name| {
                        let pts: Vec<&Row> = res
                            .rows
                            .iter()
                            .filter(|r| &r.scene == s && &r.renderer == name)
                            .collect();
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
            chart.save(&out.join(format!("error-time-{s}.png")), 1000, 620)?;
            let _ = writeln!(md, "![{s}](error-time-{s}.png)\n");
        }

        // Ratios at equal spp and the error–time comparison.
        let _ = writeln!(md, "## Ratios (same run)\n");
        let _ = writeln!(
            md,
            "| scene | spp | snell M samples/s | Mitsuba variant | Mitsuba M samples/s | snell / Mitsuba | same, per CPU-second |"
        );
        let _ = writeln!(md, "|---|---:|---:|---|---:|---:|---:|");
        for r in res
            .rows
            .iter()
            .filter(|r| r.renderer.starts_with("mitsuba"))
        {
            let Some(sn) = res
                .rows
                .iter()
                .find(|q| q.scene == r.scene && q.spp == r.spp && q.renderer.starts_with("snell"))
            else {
                continue;
            };
            let _ = writeln!(
                md,
                "| {} | {} | {:.3} | {} | {:.3} | {:.2}× | {:.2}× |",
                r.scene,
                r.spp,
                sn.samples_per_second / 1e6,
                r.renderer.trim_start_matches("mitsuba "),
                r.samples_per_second / 1e6,
                sn.samples_per_second / r.samples_per_second,
                r.cpu_seconds / sn.cpu_seconds
            );
        }
        md.push('\n');

        // Targets: speed on the emissive room at its highest common spp.
        for (variant, factor) in [("scalar_rgb", 4.0), ("llvm_ad_rgb", 2.0)] {
            let name = format!(
                "emissive room path, {}², depth 8: snell samples/s ≥ {factor}× Mitsuba {variant}",
                cfg.room_size
            );
            let mi_rows: Vec<&Row> = res
                .rows
                .iter()
                .filter(|r| {
                    r.scene == "room-emissive" && r.renderer == format!("mitsuba {variant}")
                })
                .collect();
            let best = mi_rows.iter().max_by_key(|r| r.spp);
            let sn = best.and_then(|b| {
                res.rows.iter().find(|q| {
                    q.scene == "room-emissive" && q.spp == b.spp && q.renderer == "snell path"
                })
            });
            match (best, sn) {
                (Some(m), Some(s)) => {
                    let ratio = s.samples_per_second / m.samples_per_second;
                    targets.push(Target {
                        name,
                        pass: Some(ratio >= factor),
                        detail: format!(
                            "{ratio:.2}× at {} spp ({:.2} vs {:.2} M samples/s; per CPU-second {:.2}×){}",
                            m.spp,
                            s.samples_per_second / 1e6,
                            m.samples_per_second / 1e6,
                            m.cpu_seconds / s.cpu_seconds,
                            if ratio >= factor {
                                String::new()
                            } else {
                                format!("; short by {:.0} %", (1.0 - ratio / factor) * 100.0)
                            }
                        ),
                    });
                }
                _ => targets.push(Target {
                    name,
                    pass: None,
                    detail: format!(
                        "not measured (room-emissive not rendered in this run, or Mitsuba {variant} unavailable)"
                    ),
                }),
            }
        }
        // Error–time: snell's line below every Mitsuba point, per scene with Mitsuba.
        for s in &scene_names {
            let snell_name = res
                .rows
                .iter()
                .find(|r| &r.scene == s && r.renderer.starts_with("snell"))
                .map(|r| r.renderer.clone())
                .unwrap_or_default();
            let sl = err_line(&res.rows, s, &snell_name);
            let mut worst: Option<(f64, String, u32)> = None;
            let mut any = false;
            for r in res
                .rows
                .iter()
                .filter(|r| &r.scene == s && r.renderer.starts_with("mitsuba"))
            {
                any = true;
                let e = interp_loglog(&sl, r.seconds);
                let q = e / r.rel_mse;
                if worst.as_ref().is_none_or(|w| q > w.0) {
                    worst = Some((q, r.renderer.clone(), r.spp));
                }
            }
            if any {
                let (q, who, spp) = worst.expect("any");
                targets.push(Target {
                    name: format!("{s}: snell's error–time line below Mitsuba's at every point"),
                    pass: Some(q < 1.0),
                    detail: format!(
                        "worst point: {who} at {spp} spp, snell's error at the same time is {q:.2}× Mitsuba's"
                    ),
                });
            }
        }
        // Statistical agreement, for the record.
        let _ = writeln!(
            md,
            "Brightness of each image relative to the reference is in the table above; \
             Mitsuba's relMSE at equal spp next to snell's shows whether the images are \
             statistically equal (same noise, no bias).\n"
        );
    }

    // ---- traversal ----
    if let Some(t) = &res.traversal {
        let mut csv =
            String::from("query,implementation,rays,rays_per_s,hits,build_seconds,bvh_bytes\n");
        let nc = t.primary + t.bounce;
        let _ = writeln!(
            csv,
            "closest,snell,{nc},{},{},{},{}",
            csv_f(t.snell_closest),
            t.snell_closest_hits,
            csv_f(t.snell_build),
            t.snell_bytes
        );
        let _ = writeln!(
            csv,
            "closest,raw_obvhs,{nc},{},{},{},{}",
            csv_f(t.raw_closest),
            t.raw_closest_hits,
            csv_f(t.raw_build),
            t.raw_bytes
        );
        let _ = writeln!(
            csv,
            "shadow,snell,{},{},{},{},{}",
            t.shadow,
            csv_f(t.snell_shadow),
            t.snell_shadow_hits,
            csv_f(t.snell_build),
            t.snell_bytes
        );
        let _ = writeln!(
            csv,
            "shadow,raw_obvhs,{},{},{},{},{}",
            t.shadow,
            csv_f(t.raw_shadow),
            t.raw_shadow_hits,
            csv_f(t.raw_build),
            t.raw_bytes
        );
        write_text(&out.join("traversal.csv"), &csv)?;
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
        let _ = writeln!(
            md,
            "| closest hit | {:.2} | {:.2} | {:.2}× | {} / {} |",
            t.snell_closest / 1e6,
            t.raw_closest / 1e6,
            t.raw_closest / t.snell_closest,
            t.snell_closest_hits,
            t.raw_closest_hits
        );
        let _ = writeln!(
            md,
            "| shadow | {:.2} | {:.2} | {:.2}× | {} / {} |",
            t.snell_shadow / 1e6,
            t.raw_shadow / 1e6,
            t.raw_shadow / t.snell_shadow,
            t.snell_shadow_hits,
            t.raw_shadow_hits
        );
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
        targets.push(Target {
            name: "closest hit on the 1 M mesh within 1.3× of raw obvhs".into(),
            pass: Some(q <= 1.3),
            detail: format!(
                "raw obvhs is {q:.2}× snell ({:.2} vs {:.2} M rays/s){}",
                t.raw_closest / 1e6,
                t.snell_closest / 1e6,
                if q <= 1.3 {
                    String::new()
                } else {
                    format!("; short by {:.0} %", (q / 1.3 - 1.0) * 100.0)
                }
            ),
        });
        targets.push(Target {
            name: format!("BVH build for 1 M triangles ≤ 1 s on {} threads", t.threads),
            pass: Some(t.snell_build <= 1.0),
            detail: format!(
                "{:.3} s ({} preset, Accel::build)",
                t.snell_build,
                crate::accel::DEFAULT_PRESET
            ),
        });
    }
    if !res.presets.is_empty() {
        let mut csv = String::from("preset,snell_build_seconds,snell_closest_rays_per_s,raw_build_seconds,raw_closest_rays_per_s\n");
        let _ = writeln!(md, "## BVH presets (1 M triangles)\n");
        let _ = writeln!(
            md,
            "snell = `Accel::build_with` (boxes; `pre_split` ignored), raw = `build_cwbvh_from_tris` (honours `pre_split`); closest-hit rays on the same ray set; {}.\n",
            if cfg.quick { "one run per preset (`--quick`)".to_string() } else { format!("medians of {} runs", cfg.runs) }
        );
        let _ = writeln!(
            md,
            "| preset | snell build s | snell M rays/s | raw build s | raw M rays/s |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|");
        for p in &res.presets {
            let _ = writeln!(
                csv,
                "{},{},{},{},{}",
                p.name,
                csv_f(p.snell_build),
                csv_f(p.snell_closest),
                csv_f(p.raw_build),
                csv_f(p.raw_closest)
            );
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
        write_text(&out.join("presets.csv"), &csv)?;
        let chart = Chart {
            title: "BVH presets, 1M triangles: build time against closest-hit speed".into(),
            x_label: "build seconds (median)".into(),
            y_label: "closest hit, M rays/s".into(),
            x_log: true,
            y_log: false,
            y_from_zero: true,
            series: vec![
                Series {
                    name: "snell Accel".into(),
                    points: res
                        .presets
                        .iter()
                        .map(|p| (p.snell_build, p.snell_closest / 1e6))
                        .collect(),
                    labels: res.presets.iter().map(|p| p.name.to_string()).collect(),
                    markers_only: true,
                },
                Series {
                    name: "raw obvhs".into(),
                    points: res
                        .presets
                        .iter()
                        .map(|p| (p.raw_build, p.raw_closest / 1e6))
                        .collect(),
                    labels: res.presets.iter().map(|p| p.name.to_string()).collect(),
                    markers_only: true,
                },
            ],
            ..Default::default()
        };
        chart.save(&out.join("presets.png"), 1000, 620)?;
        let _ = writeln!(md, "\n![presets](presets.png)\n");
    }

    // ---- scaling and memory ----
    if !res.scaling.is_empty() {
        let mut csv = String::from(
            "triangles,build_seconds,render_seconds,rss_steady_bytes_per_tri,rss_peak_bytes_per_tri,rss_trimmed_bytes_per_tri,accounted_bytes_per_tri,rss_base,hwm_load,rss_scene,hwm_build,rss_steady,rss_trimmed\n",
        );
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
        for s in &res.scaling {
            let (st, pk, tr, ac) = s
                .mem
                .map(|m| {
                    (
                        m.steady_per_tri(),
                        m.peak_per_tri(),
                        m.trimmed_per_tri(),
                        (m.accounted_scene + m.accounted_accel) as f64 / m.triangles.max(1) as f64,
                    )
                })
                .unwrap_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN));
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
            let _ = writeln!(
                md,
                "| {} | {:.4} | {:.3} | {:.0} | {:.0} | {:.0} | {:.0} |",
                s.triangles, s.build_seconds, s.render_seconds, st, pk, tr, ac
            );
        }
        write_text(&out.join("scaling.csv"), &csv)?;
        let tris: Vec<f64> = res.scaling.iter().map(|s| s.triangles as f64).collect();
        let time_chart = Chart {
            title: "Scaling: build and render time against triangle count".into(),
            x_label: "triangles".into(),
            y_label: "seconds (median)".into(),
            x_log: true,
            y_log: true,
            series: vec![
                Series {
                    name: "BVH build".into(),
                    points: tris
                        .iter()
                        .zip(&res.scaling)
                        .map(|(t, s)| (*t, s.build_seconds))
                        .collect(),
                    ..Default::default()
                },
                Series {
                    name: "render".into(),
                    points: tris
                        .iter()
                        .zip(&res.scaling)
                        .map(|(t, s)| (*t, s.render_seconds))
                        .collect(),
                    ..Default::default()
                },
            ],
            ..Default::default()
        };
        time_chart.save(&out.join("scaling-time.png"), 1000, 620)?;
        let render_chart = Chart {
            title: "Render time against log triangle count (a straight line = logarithmic)".into(),
            x_label: "triangles (log scale)".into(),
            y_label: "render seconds".into(),
            x_log: true,
            y_log: false,
            y_from_zero: true,
            series: vec![Series {
                name: "render".into(),
                points: tris
                    .iter()
                    .zip(&res.scaling)
                    .map(|(t, s)| (*t, s.render_seconds))
                    .collect(),
                ..Default::default()
            }],
            ..Default::default()
        };
        render_chart.save(&out.join("scaling-render.png"), 1000, 620)?;
        let mem_pts = |f: &dyn Fn(&memory::MemoryProbe) -> f64| -> Vec<(f64, f64)> {
            res.scaling
                .iter()
                .filter_map(|s| s.mem.map(|m| (s.triangles as f64, f(&m))))
                .collect()
        };
        let mem_chart = Chart {
            title: "Resident memory per triangle (scene + BVH)".into(),
            x_label: "triangles".into(),
            y_label: "bytes per triangle".into(),
            x_log: true,
            y_log: true,
            series: vec![
                Series {
                    name: "peak (load, build)".into(),
                    points: mem_pts(&|m| m.peak_per_tri()),
                    ..Default::default()
                },
                Series {
                    name: "steady".into(),
                    points: mem_pts(&|m| m.steady_per_tri()),
                    ..Default::default()
                },
                Series {
                    name: "after malloc_trim".into(),
                    points: mem_pts(&|m| m.trimmed_per_tri()),
                    ..Default::default()
                },
                Series {
                    name: "accounted arrays".into(),
                    points: mem_pts(&|m| {
                        (m.accounted_scene + m.accounted_accel) as f64 / m.triangles.max(1) as f64
                    }),
                    ..Default::default()
                },
            ],
            hlines: vec![HLine {
                y: 100.0,
                name: "target 100 B".into(),
            }],
            ..Default::default()
        };
        mem_chart.save(&out.join("scaling-memory.png"), 1000, 620)?;
        let _ = writeln!(md, "\n![scaling time](scaling-time.png)\n\n![scaling render](scaling-render.png)\n\n![memory](scaling-memory.png)\n");

        if let Some(big) = res.scaling.iter().max_by_key(|s| s.triangles) {
            if let Some(m) = big.mem {
                let st = m.steady_per_tri();
                targets.push(Target {
                    name: "resident memory ≤ 100 B per triangle (scene + BVH, 1 M)".into(),
                    pass: Some(st <= 100.0),
                    detail: format!(
                        "steady {st:.0} B/triangle (after malloc_trim {:.0}), peak during load/build {:.0} B/triangle, arrays {:.0} B/triangle",
                        m.trimmed_per_tri(),
                        m.peak_per_tri(),
                        (m.accounted_scene + m.accounted_accel) as f64 / m.triangles.max(1) as f64
                    ),
                });
            }
        }
        if res.scaling.len() >= 3 {
            // Logarithmic growth: a constant increment per decade. Compare the last decade's
            // increment with the mean of the earlier ones (noise allowance 5 % of the smallest).
            let t: Vec<f64> = res.scaling.iter().map(|s| s.render_seconds).collect();
            let inc: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
            let early = inc[..inc.len() - 1].iter().sum::<f64>() / (inc.len() - 1) as f64;
            let last = inc[inc.len() - 1];
            let allow = early.max(0.0) * 2.0 + 0.05 * t[0];
            targets.push(Target {
                name: "render time grows no faster than log(triangles)".into(),
                pass: Some(last <= allow),
                detail: format!(
                    "per-decade increments {} s; {:.2}× from {} to {} triangles",
                    inc.iter()
                        .map(|d| format!("{d:+.3}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    t[t.len() - 1] / t[0],
                    res.scaling[0].triangles,
                    res.scaling[res.scaling.len() - 1].triangles
                ),
            });
        }
    }

    if let Some((base, disp, level)) = &res.simd {
        let _ = writeln!(
            md,
            "## Render loop: portable baseline and run-time x86-64-v3/v4\n"
        );
        let _ = writeln!(
            md,
            "The render loop is compiled three times (portable, x86-64-v3, x86-64-v4) and picked at run time (`render::accumulate_dispatch`); the small-scene index also tests sixteen triangles at a time on AVX-512 CPUs and eight on AVX2 ones (`accel::flat`). The path tracer runs eight paths at once on the small scenes it serves, the emissive room among them (`integrator::lanes`, the same image bit for bit; `SNELL_LANES=off` runs one path at a time). `SNELL_SIMD=baseline` forces the portable copy, the four-lane test and obvhs's own BVH node test (`accel::traverse`). Emissive room, medians of {} child processes each.\n\n| loop | emissive room M samples/s |\n|---|---:|\n| portable baseline | {:.3} |\n| dispatched ({:?}) | {:.3} |\n| dispatched / baseline | {:.2}× |\n",
            cfg.runs,
            base.samples_per_second / 1e6,
            level,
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

    // ---- targets ----
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(md, "| target | result | numbers |\n|---|---|---|");
    eprintln!("\ntargets:");
    for t in &targets {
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
    write_text(&out.join("summary.md"), &md)?;
    eprintln!("\nwrote {}", out.join("summary.md").display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_interpolation() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        let line = [(1.0, 1.0), (10.0, 0.1)];
        assert!((interp_loglog(&line, 100.0) - 0.01).abs() < 1e-9);
        assert!((interp_loglog(&line, 3.0) - 1.0 / 3.0).abs() < 1e-9);
    }

    #[test]
    fn utc_date_is_plausible() {
        let d = utc_now();
        assert!(d.starts_with("20") && d.ends_with("UTC"), "{d}");
    }
}
