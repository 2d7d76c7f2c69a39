//! `snell bench`: speed paired with the error it buys, measured in one run on this machine.
//!
//! One call of [`run`]:
//! 1. renders (or reuses from `OUT/refs/`) a high-spp snell reference of every benchmark scene;
//! 2. renders each scene with snell (Whitted where it applies, path), with the `--baseline`
//!    snell executable if given, with Mitsuba 3 (`scalar_rgb`, and `llvm_ad_rgb` when
//!    Dr.Jit finds `libLLVM-19.so` and the scene has at most 1 000 instances) and with Cycles
//!    (Blender 5's `bpy`, on the path-traced scenes) at a ladder of spp, every rung `runs`
//!    times with the renderers interleaved, and
//!    measures each image against the reference with [`crate::compare`] (relMSE, 8×8 block
//!    error) (`ladder`, `baseline`, `mitsuba`, `cycles`);
//! 3. renders every ladder scene on one thread and on all of them, for the speed-up per
//!    thread, beside a register-only loop for what the host gives (`threads`);
//! 4. times closest-hit and shadow rays on the ≈1 M triangle mesh through snell's `Accel` and
//!    raw obvhs on the same rays and tree, and BVH build time against traversal speed per
//!    preset (`traversal`);
//! 5. renders a scaling series (1e3 … 1e7 triangles, 1e6 with `--quick`) and measures resident memory in fresh
//!    child processes (`scaling`, `memory`);
//!    It places the forest's tree 1 … 100 000 times (10 000 with `--quick`) for time and BVH
//!    memory against the instance count (`instancing`);
//! 6. loads an 8192 × 4096 environment map and builds its sampling tables in a fresh child
//!    process, measuring time and resident memory (`envmap`);
//! 7. compares the portable and the dispatched kernels, and `--native-exe`, in speed probes run
//!    as child processes (`probe`);
//! 8. writes `OUT/bench.csv` (+ `traversal.csv`, `presets.csv`, `scaling.csv`: `csv`), PNG
//!    charts and `OUT/summary.md` with medians, ratios and PASS/MISS per target (`summary`).
//!
//! Timings are medians of `runs` repetitions; comparisons are ratios of medians taken in the
//! same run. Mitsuba and Cycles are optional: without them the bench says so and charts the
//! renderers it has.

mod baseline;
mod csv;
mod cycles;
mod envmap;
mod host;
mod instancing;
mod ladder;
pub mod memory;
pub mod mitsuba;
mod peak;
mod probe;
mod scaling;
pub mod scenes;
mod stats;
mod summary;
mod threads;
pub mod traversal;

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::sampling::Pattern;
use crate::{simd, Error, Result};
pub use host::process_cpu_seconds;
pub use ladder::Row;
pub use probe::SpeedProbe;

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
    /// Python interpreter with `bpy` (Blender 5) for the Cycles anchors; default:
    /// `SNELL_BPY_PYTHON`, the repository's `.venv-bpy/bin/python`, then `python3`.
    pub bpy_python: Option<PathBuf>,
    /// Skip Cycles even when it is installed.
    pub no_cycles: bool,
    /// Re-render the cached references.
    pub regen: bool,
    /// Repetitions of every timing (median reported); default 3, at least 1.
    pub runs: Option<u32>,
    /// Worker threads for snell (default: all cores). Mitsuba uses all cores.
    pub threads: Option<usize>,
    /// Only these sections (comma-separated: `render`, `threads`, `traversal`, `scaling`, `env`,
    /// `simd`);
    /// default all.
    pub only: Option<String>,
    /// Arguments that make this executable call [`run`] again, for the memory probes run in
    /// child processes (`current_exe() ARGS…` with `SNELL_BENCH_PROBE` set). Default `["bench"]`.
    pub probe_args: Option<Vec<String>>,
    /// Another build of snell (e.g. `-C target-cpu=native`) to compare speed with: the bench
    /// runs the same speed probe in this executable and in that one and reports the ratio.
    pub native_exe: Option<PathBuf>,
    /// Only these render-ladder scenes (comma-separated: `room-whitted`, `room-path`,
    /// `room-emissive`, `mesh-1m`, `product`, `interior`, `forest`); default all but `forest`,
    /// which runs only when named, and `interior` where there is no `bpy` to make it. For a
    /// subset that fits a time budget.
    pub scenes: Option<String>,
    /// Replaces every scene's spp ladder (e.g. `[4, 16, 64]`).
    pub ladder: Option<Vec<u32>>,
    /// Replaces every scene's reference spp (the cache file names carry it).
    pub ref_spp: Option<u32>,
    /// snell's sample pattern on the ladder (the references always use the default).
    pub sampler: Pattern,
    /// Another snell executable (e.g. the previous release) to render the same ladder in the
    /// same run, interleaved with this one; compared at equal error (see `bench/baseline.rs`).
    pub baseline: Option<PathBuf>,
}

impl Default for BenchOptions {
    fn default() -> Self {
        BenchOptions {
            quick: false,
            out: PathBuf::from("bench-out"),
            mitsuba_python: None,
            no_mitsuba: false,
            bpy_python: None,
            no_cycles: false,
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
            baseline: None,
        }
    }
}

/// Sizes of one bench mode.
#[derive(Clone, Debug)]
pub(crate) struct Config {
    /// The emissive room (the speed target's scene).
    pub room_size: u32,
    /// The point-light room (Whitted and path).
    pub path_size: u32,
    pub ladder: Vec<u32>,
    pub ref_spp: u32,
    pub whitted_ref_spp: u32,
    pub mesh_size: u32,
    pub mesh_ladder: Vec<u32>,
    pub mesh_ref_spp: u32,
    pub mesh_tris: usize,
    pub scaling: Vec<usize>,
    /// The instancing series' tree counts, and triangles per tree.
    pub instances: Vec<usize>,
    pub instance_tris: usize,
    pub scaling_size: u32,
    pub scaling_spp: u32,
    /// The thread-scaling renders' spp.
    pub threads_spp: u32,
    pub traversal_rays: usize,
    pub runs: u32,
    pub quick: bool,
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
                instances: vec![1, 10, 100, 1_000, 10_000],
                instance_tris: 10_000,
                scaling_size: 96,
                scaling_spp: 16,
                threads_spp: 4,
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
                scaling: vec![1_000, 10_000, 100_000, 1_000_000, 10_000_000],
                instances: vec![1, 10, 100, 1_000, 10_000, 100_000],
                instance_tris: 10_000,
                scaling_size: 256,
                scaling_spp: 16,
                threads_spp: 16,
                traversal_rays: 1_000_000,
                runs,
                quick: false,
            }
        }
    }
}

/// Everything measured, for the summary and the targets.
#[derive(Default)]
pub(crate) struct Results {
    pub rows: Vec<Row>,
    pub traversal: Option<traversal::TraversalResult>,
    pub presets: Vec<traversal::PresetResult>,
    pub scaling: Vec<scaling::ScalingResult>,
    pub instancing: Vec<instancing::InstancingResult>,
    pub threads: Vec<threads::ThreadsResult>,
    pub native: Option<(SpeedProbe, SpeedProbe)>,
    /// The kernels forced to the portable copy, and as dispatched at run time (x86-64-v3 or
    /// v4 where the CPU has it), with the copy that was dispatched.
    pub simd: Option<(SpeedProbe, SpeedProbe, simd::Level)>,
    pub env: Option<envmap::EnvProbe>,
    pub notes: Vec<String>,
}

/// The sections `--only` accepts.
const SECTIONS: [&str; 6] = ["render", "threads", "traversal", "scaling", "env", "simd"];

/// Runs the benchmark; see [`BenchOptions`] and the module docs.
pub fn run(opts: &BenchOptions) -> Result<()> {
    // Child-process modes (memory and speed probes) come first: nothing else is touched.
    if let Some(spec) = std::env::var_os(memory::PROBE_ENV) {
        let spec = spec.to_string_lossy().to_string();
        if let Some(rest) = spec.strip_prefix("speed:") {
            return probe::speed_probe_main(rest);
        }
        if let Some(rest) = spec.strip_prefix("peak:") {
            return peak::probe_main(rest);
        }
        if let Some(file) = spec.strip_prefix("env:") {
            return envmap::probe_main(file);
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
        None => SECTIONS.iter().map(|s| s.to_string()).collect(),
    };
    for s in &sections {
        if !SECTIONS.contains(&s.as_str()) {
            return Err(Error::Usage(format!(
                "--only {s}: sections are {}",
                SECTIONS.join(", ")
            )));
        }
    }
    let wants = |s: &str| sections.iter().any(|t| t == s);
    let out = opts.out.clone();
    // Checked before the heavy mesh is made, so that a wrong path fails at once.
    let baseline = match &opts.baseline {
        Some(exe) => Some(baseline::Baseline::new(exe, &out.join("baseline"))?),
        None => None,
    };
    mkdir(&out)?;
    let t_all = Instant::now();
    let load_start = host::loadavg();
    let threads = opts.threads.unwrap_or_else(rayon::current_num_threads);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Other(format!("cannot start worker threads: {e}")))?;
    eprintln!(
        "snell bench{}: {} → {} (load average {load_start})",
        if opts.quick { " --quick" } else { "" },
        host::machine(),
        out.display()
    );

    let mut res = Results::default();

    // The heavy mesh is shared by the render ladder, the traversal benchmark and the scaling
    // series.
    let t = Instant::now();
    let heavy = scenes::mesh_scene(cfg.mesh_tris)?;
    let heavy_load = t.elapsed().as_secs_f64();

    // The ladder's scenes, made once for the render ladder and the thread scaling.
    let list = if wants("render") || wants("threads") {
        ladder::scene_list(&cfg, opts, (&heavy, heavy_load), &out, &mut res.notes)?
    } else {
        Vec::new()
    };

    if wants("render") {
        ladder::run_ladder(&cfg, opts, &list, baseline.as_ref(), &out, &mut res)?;
    }

    if wants("threads") {
        let t = Instant::now();
        res.threads = threads::bench_threads(&cfg, opts, &list)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
    }

    if wants("traversal") {
        let t = Instant::now();
        let (tr, pr) = traversal::bench_traversal(&heavy, &cfg, &pool)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
        res.traversal = Some(tr);
        res.presets = pr;
    }

    if wants("scaling") {
        let t = Instant::now();
        res.scaling = scaling::bench_scaling(&cfg, opts, &heavy)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
        let t = Instant::now();
        res.instancing = instancing::bench_instancing(&cfg, opts, &out)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
    }

    if wants("env") {
        let w = if cfg.quick { 2048 } else { 8192 };
        eprintln!(
            "\nenvironment map: {w} × {} EXR, load and sampling tables",
            w / 2
        );
        let file = out.join(format!("env-{w}.exr"));
        envmap::write_map(&file, w)?;
        let p = envmap::measure(&host::current_exe()?, &probe::probe_args(opts), &file)?;
        let _ = std::fs::remove_file(&file);
        eprintln!(
            "  load {:.2} s + tables {:.2} s; peak {:.0} MB, steady {:.0} MB (texels + tables {:.0} MB)",
            p.load_seconds,
            p.table_seconds,
            p.peak() as f64 / 1e6,
            p.steady() as f64 / 1e6,
            p.allowed() as f64 / 1e6
        );
        res.env = Some(p);
    }

    if wants("simd") {
        eprintln!("\nkernels: portable baseline against run-time dispatch");
        let me = host::current_exe()?;
        let (a, b) = probe::probe_pair(&cfg, opts, (&me, Some("baseline")), (&me, None))?;
        // The parent runs unforced, so its level is the dispatched child's (unless the bench
        // itself runs under SNELL_SIMD=baseline, which the child does not inherit).
        let level = simd::level();
        eprintln!(
            "  emissive room: {:.3} → {:.3} M samples/s ({:.2}×, {})",
            a.samples_per_second / 1e6,
            b.samples_per_second / 1e6,
            b.samples_per_second / a.samples_per_second,
            level.name()
        );
        res.simd = Some((a, b, level));
    }

    if let Some(native) = &opts.native_exe {
        let me = host::current_exe()?;
        res.native = Some(probe::probe_pair(&cfg, opts, (&me, None), (native, None))?);
    }

    let load_end = host::loadavg();
    summary::write_outputs(
        &out,
        &res,
        &cfg,
        opts,
        (&load_start, &load_end),
        t_all.elapsed().as_secs_f64(),
    )
}

fn mkdir(p: &Path) -> Result<()> {
    std::fs::create_dir_all(p).map_err(|e| Error::io(p, e))
}

fn write_text(p: &Path, s: &str) -> Result<()> {
    crate::output::atomic_write(p, |tmp| std::fs::write(tmp, s).map_err(|e| Error::io(p, e)))
}
