//! The render ladder: every benchmark scene rendered by snell, by the `--baseline` snell and by
//! Mitsuba at a ladder of spp, `runs` times with the renderers interleaved (load drift on a
//! shared machine hits every renderer alike), each image measured against one cached high-spp
//! snell reference with [`crate::compare`].

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::baseline::Baseline;
use super::csv::write_bench_csv;
use super::host::process_cpu_seconds;
use super::stats::{median, min_max};
use super::{cycles, mitsuba, mkdir, scenes, BenchOptions, Config, Results};
use crate::compare::{compare, read_rgb_exr, Metrics};
use crate::output::exr::{write_exr, Aovs};
use crate::render::{self, IntegratorKind, RenderOptions, Setup};
use crate::sampling::Pattern;
use crate::scene::{GgxMode, Scene};
use crate::{Error, Result};

/// Seed of the references: far from the ladder's seed 0, so their noise is independent.
const REF_SEED: u64 = 0x0005_eed0_f4ef;

/// The names `--scenes` accepts, in the order they run.
const SCENES: &str = "room-whitted, room-path, room-emissive, mesh-1m, product, interior, forest";

/// The most instances a scene may have for Mitsuba's `llvm_ad_rgb` to render it: its JIT traces
/// each instance into the kernel, so the first render of a tree of 100 k triangles placed 250,
/// 500 and 1 000 times took 8, 19 and 50 s at 64², and the forest's 20 000 had used 15 GB
/// after 11 minutes (`docs/design/instancing.md`); `scalar_rgb` has no such cost.
const JIT_MAX_INSTANCES: usize = 1_000;

/// One benchmark scene of the render ladder.
pub struct BenchScene {
    pub name: &'static str,
    pub scene: Scene,
    pub load_seconds: f64,
    pub integrator: IntegratorKind,
    pub max_depth: u32,
    pub size: u32,
    pub ladder: Vec<u32>,
    pub ref_spp: u32,
    /// Render it with Mitsuba too (Mitsuba's Whitted is a Python integrator: not timed).
    pub mitsuba: bool,
    /// Render it with Mitsuba's JIT (`llvm_*`) variants too: not for scenes of more than
    /// [`JIT_MAX_INSTANCES`] instances.
    pub mitsuba_jit: bool,
    /// Render it with Cycles too (path-traced scenes: Cycles has no Whitted integrator).
    pub cycles: bool,
    /// For a scene made in Blender, the directory its generator wrote: the `.blend` Cycles
    /// renders as it is (otherwise Cycles renders one made from snell's glTF export), and the
    /// glTF and world the peak-memory child loads.
    pub made_in: Option<PathBuf>,
    /// Render it with the `--baseline` executable too (which knows the scenes it had).
    pub baseline: bool,
    /// Measure snell's peak memory even without Mitsuba: the scene has a limit of its own.
    pub own_peak: bool,
}

impl BenchScene {
    /// snell's setup of this scene at `spp`.
    pub fn setup(&self, spp: u32, seed: u64, sampler: Pattern) -> Result<Setup> {
        scenes::square_setup(
            self.scene.clone(),
            (self.size, spp),
            (self.integrator, self.max_depth),
            seed,
            sampler,
        )
    }

    /// The reference's file name under `refs/`. The `--baseline` executable looks its
    /// reference up by this name, so it must not change.
    pub fn reference_name(&self) -> String {
        format!(
            "{}-{}x{}-{}-d{}-{}spp.exr",
            self.name,
            self.size,
            self.size,
            integrator_name(self.integrator),
            self.max_depth,
            self.ref_spp
        )
    }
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
    /// Peak resident memory of the whole process (median over runs): Mitsuba's script, and
    /// snell's probe child ([`super::peak`]) where the scene has Mitsuba anchors.
    pub peak_bytes: Option<f64>,
}

impl Row {
    /// Whether this row is the snell under test (not the `--baseline` one, nor Mitsuba).
    pub fn is_snell(&self) -> bool {
        self.renderer.starts_with("snell ")
    }
}

/// `IntegratorKind`'s name in file and renderer names.
pub fn integrator_name(k: IntegratorKind) -> &'static str {
    match k {
        IntegratorKind::Whitted => "whitted",
        IntegratorKind::Path => "path",
    }
}

/// One renderer's runs at one rung.
struct Runs {
    renderer: String,
    seconds: Vec<f64>,
    cpu: Vec<f64>,
    load: Vec<f64>,
    rays: Vec<f64>,
    peak: Vec<f64>,
    /// The first run's image against the reference.
    metrics: Option<Metrics>,
}

impl Runs {
    fn new(renderer: String) -> Runs {
        Runs {
            renderer,
            seconds: Vec::new(),
            cpu: Vec::new(),
            load: Vec::new(),
            rays: Vec::new(),
            peak: Vec::new(),
            metrics: None,
        }
    }

    /// Adds one run: render seconds, CPU seconds, load seconds and rays per second (if known).
    fn push(&mut self, seconds: f64, cpu: f64, load: f64, rays: Option<f64>) {
        self.seconds.push(seconds);
        self.cpu.push(cpu);
        self.load.push(load);
        self.rays.extend(rays);
    }

    /// The medians, as a row of `bench.csv`; printed as it is made.
    fn row(&self, bs: &BenchScene, spp: u32, runs: u32) -> Row {
        let n = bs.size;
        let m = self.metrics.clone().expect("one run at least");
        let t = median(&self.seconds);
        let (lo, hi) = min_max(&self.seconds);
        let samples = n as f64 * n as f64 * spp as f64;
        let r = Row {
            scene: bs.name.into(),
            renderer: self.renderer.clone(),
            spp,
            width: n,
            height: n,
            seconds: t,
            seconds_min: lo,
            seconds_max: hi,
            runs,
            samples_per_second: samples / t,
            cpu_seconds: median(&self.cpu),
            rays_per_second: (!self.rays.is_empty()).then(|| median(&self.rays)),
            rel_mse: m.rel_mse,
            block_error: m.block_rel_error,
            brightness: m.brightness_ratio,
            load_seconds: median(&self.load),
            peak_bytes: (!self.peak.is_empty()).then(|| median(&self.peak)),
        };
        eprintln!(
            "  {spp:>5} spp  {:<22} {:>8.3} s  {:>6.2} M samples/s  relMSE {:.3e}  block {:.4}",
            r.renderer,
            t,
            samples / t / 1e6,
            m.rel_mse,
            m.block_rel_error
        );
        r
    }
}

/// The render section of [`super::run`]: finds Mitsuba, renders every chosen scene's ladder
/// into `res.rows` and rewrites `bench.csv` after each scene (a stopped run keeps what it has).
pub fn run_ladder(
    cfg: &Config,
    opts: &BenchOptions,
    list: &[BenchScene],
    baseline: Option<&Baseline>,
    out: &Path,
    res: &mut Results,
) -> Result<()> {
    let mi = detect_mitsuba(opts, out, &mut res.notes)?;
    let cy = detect_cycles(opts, out, &mut res.notes)?;
    if let Some(b) = baseline {
        res.notes.push(format!(
            "Baseline: `{}` (rows `snell-baseline …`: its own render seconds, its images \
             measured against this run's references).",
            b.exe.display()
        ));
    }
    for bs in list {
        let t = Instant::now();
        let rows = bench_scene(bs, cfg, opts, (mi.as_ref(), cy.as_ref()), baseline, out)?;
        eprintln!("  ({:.0} s)", t.elapsed().as_secs_f64());
        res.rows.extend(rows);
        write_bench_csv(&out.join("bench.csv"), &res.rows)?;
    }
    Ok(())
}

/// Mitsuba, unless `--no-mitsuba` or it is not installed (then the reason goes to `notes`).
fn detect_mitsuba(
    opts: &BenchOptions,
    out: &Path,
    notes: &mut Vec<String>,
) -> Result<Option<mitsuba::Mitsuba>> {
    if opts.no_mitsuba {
        notes.push("Mitsuba skipped (--no-mitsuba).".into());
        return Ok(None);
    }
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
                notes.push(format!("Mitsuba {n}"));
            }
            notes.push(format!(
                "Mitsuba {} ({}), variants: {}.",
                m.version,
                m.python.display(),
                m.variants.join(", ")
            ));
            Ok(Some(m))
        }
        Err(why) => {
            eprintln!("Mitsuba not available: {why}; charting snell alone");
            notes.push(format!("Mitsuba not available: {why}. Snell alone."));
            Ok(None)
        }
    }
}

/// Cycles, unless `--no-cycles` or `bpy` is not installed (then the reason goes to `notes`).
fn detect_cycles(
    opts: &BenchOptions,
    out: &Path,
    notes: &mut Vec<String>,
) -> Result<Option<cycles::Cycles>> {
    if opts.no_cycles {
        notes.push("Cycles skipped (--no-cycles).".into());
        return Ok(None);
    }
    match cycles::detect(opts.bpy_python.as_deref(), &out.join("cycles"))? {
        Ok(c) => {
            eprintln!("Cycles (Blender {}) via {}", c.version, c.python.display());
            notes.push(format!(
                "Cycles: Blender {} as a Python module ({}), CPU, the reference settings of \
                 docs/blender.md (no denoising, no adaptive sampling, no clamping, box filter); \
                 it renders snell's glTF export imported by Blender's importer. Its seconds \
                 run from the first sample to the last (Cycles' status messages); its load is \
                 opening the .blend, the scene sync and the BVH build.",
                c.version,
                c.python.display()
            ));
            Ok(Some(c))
        }
        Err(why) => {
            eprintln!("Cycles not available: {why}");
            notes.push(format!("Cycles not available: {why}."));
            Ok(None)
        }
    }
}

/// The scenes of this run: all five, or the `--scenes` subset, with `--ladder` and `--ref-spp`
/// applied (and noted).
pub(super) fn scene_list(
    cfg: &Config,
    opts: &BenchOptions,
    (heavy, heavy_load): (&Scene, f64),
    out: &Path,
    notes: &mut Vec<String>,
) -> Result<Vec<BenchScene>> {
    let t = Instant::now();
    let room = scenes::room()?;
    let room_load = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let emissive = scenes::room_emissive()?;
    let emissive_load = t.elapsed().as_secs_f64();
    let scene = |name, scene, load_seconds, integrator, size, ladder: &[u32], ref_spp, mitsuba| {
        BenchScene {
            name,
            scene,
            load_seconds,
            integrator,
            max_depth: 8,
            size,
            ladder: ladder.to_vec(),
            ref_spp,
            mitsuba,
            mitsuba_jit: true,
            cycles: integrator == IntegratorKind::Path,
            made_in: None,
            baseline: true,
            own_peak: false,
        }
    };
    use IntegratorKind::{Path, Whitted};
    #[rustfmt::skip]
    let mut list = vec![
        scene("room-whitted", room.clone(), room_load, Whitted, cfg.path_size, &cfg.ladder, cfg.whitted_ref_spp, false),
        scene("room-path", room, room_load, Path, cfg.path_size, &cfg.ladder, cfg.ref_spp, true),
        scene("room-emissive", emissive, emissive_load, Path, cfg.room_size, &cfg.ladder, cfg.ref_spp, true),
        // Quick: Mitsuba would spend most of its time loading the 1 M triangle PLY.
        scene("mesh-1m", heavy.clone(), heavy_load, Path, cfg.mesh_size, &cfg.mesh_ladder, cfg.mesh_ref_spp, !opts.quick),
    ];
    let want: Option<Vec<&str>> = opts
        .scenes
        .as_deref()
        .map(|s| s.split(',').map(str::trim).collect());
    if want.as_ref().is_none_or(|w| w.contains(&"product")) {
        // Made, written as glTF, and loaded from that file as a user's would be: its load
        // time is the time to the first sample from a file.
        let dir = out.join("product");
        let made = scenes::product_scene(cfg.mesh_tris, &dir)?;
        let setup = scenes::square_setup(made, (cfg.mesh_size, 1), (Path, 8), 0, opts.sampler)?;
        let gltf = crate::export::gltf::export(&setup, &dir)?;
        let t = Instant::now();
        let product = scenes::from_file(
            &gltf,
            GgxMode::Single,
            (&scenes::write_sky(&dir)?, 1.0, 0.0),
        )?;
        let load = t.elapsed().as_secs_f64();
        #[rustfmt::skip]
        list.push(scene("product", product, load, Path, cfg.mesh_size, &cfg.mesh_ladder, cfg.mesh_ref_spp, !opts.quick));
    }
    // The interior is made in Blender, so only where bpy is; left out with a note otherwise,
    // unless it was asked for.
    let interior_named = want.as_ref().is_some_and(|w| w.contains(&"interior"));
    if want.is_none() || interior_named {
        match interior(cfg, opts, out) {
            Ok((made, load)) => {
                #[rustfmt::skip]
                let mut bs = scene("interior", made, load, Path, cfg.mesh_size, &cfg.mesh_ladder, cfg.mesh_ref_spp, !opts.quick);
                bs.made_in = Some(out.join("interior"));
                list.push(bs);
            }
            Err(e) if !interior_named => {
                eprintln!("interior left out: {e}");
                notes.push(format!("The interior was left out: {e}."));
            }
            Err(e) => return Err(e),
        }
    }
    // The forest only when asked for: it adds minutes of Mitsuba and Cycles (each renders
    // it through instances, as snell does), and older snells have no such scene.
    if want.as_ref().is_some_and(|w| w.contains(&"forest")) {
        let t = Instant::now();
        let trees = scenes::forest_scene(
            cfg.mesh_tris / scenes::FOREST_TREE_SHARE,
            scenes::FOREST_TREES,
            out,
        )?;
        let load = t.elapsed().as_secs_f64();
        #[rustfmt::skip]
        let mut forest = scene("forest", trees, load, Path, cfg.mesh_size, &cfg.mesh_ladder, cfg.mesh_ref_spp, true);
        (forest.baseline, forest.own_peak) = (false, true);
        list.push(forest);
    }
    if let Some(want) = &want {
        for w in want {
            if !list.iter().any(|bs| bs.name == *w) {
                return Err(Error::Usage(format!("--scenes {w}: scenes are {SCENES}")));
            }
        }
        list.retain(|bs| want.contains(&bs.name));
    }
    for bs in &mut list {
        let placed = bs.scene.instances.len();
        if bs.mitsuba && placed > JIT_MAX_INSTANCES {
            bs.mitsuba_jit = false;
            notes.push(format!(
                "{}: Mitsuba's llvm_ad_rgb was left out. Its JIT traces every instance into \
                 the kernel (mitsuba3 issue 1017), and the scene has {placed} \
                 (docs/design/instancing.md).",
                bs.name
            ));
        }
        if let Some(l) = &opts.ladder {
            bs.ladder = l.clone();
        }
        if let Some(r) = opts.ref_spp {
            bs.ref_spp = r;
        }
    }
    if opts.scenes.is_some() || opts.ladder.is_some() || opts.ref_spp.is_some() {
        let list = |v: &[u32]| {
            v.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        notes.push(format!(
            "Subset: scenes {}, spp ladder {}, reference spp {}.",
            opts.scenes.as_deref().unwrap_or("all"),
            opts.ladder
                .as_deref()
                .map(list)
                .unwrap_or_else(|| "default".into()),
            opts.ref_spp
                .map(|v| v.to_string())
                .unwrap_or_else(|| "default".into())
        ));
    }
    Ok(list)
}

/// The interior, made in `OUT/interior` (`scripts/interior_scene.py`, through bpy): the scene
/// loaded from its glTF export under its world, and the load time.
fn interior(cfg: &Config, opts: &BenchOptions, out: &Path) -> Result<(Scene, f64)> {
    let c = cycles::detect(opts.bpy_python.as_deref(), &out.join("cycles"))?
        .map_err(|why| Error::Other(format!("the interior is made in Blender: {why}")))?;
    let dir = out.join("interior");
    let sky = scenes::write_sky(&dir)?;
    eprintln!("making the interior in Blender {} …", c.version);
    c.make_interior(&dir, &sky, cfg.mesh_size, 8)?;
    let t = Instant::now();
    let scene = scenes::made_in_blender(&dir)?;
    Ok((scene, t.elapsed().as_secs_f64()))
}

fn rgb(film: &crate::film::Film) -> Vec<[f32; 3]> {
    film.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect()
}

fn beauty_only() -> Aovs {
    Aovs::NONE
}

/// The cached reference of `bs` (rendered when missing or with `--regen`): its path and pixels.
fn reference(bs: &BenchScene, opts: &BenchOptions, out: &Path) -> Result<(PathBuf, Vec<[f32; 3]>)> {
    let dir = out.join("refs");
    mkdir(&dir)?;
    let path = dir.join(bs.reference_name());
    if !opts.regen {
        if let Ok((w, h, px)) = read_rgb_exr(&path) {
            if (w, h) == (bs.size, bs.size) {
                eprintln!("  reference {} (cached)", path.display());
                return Ok((path, px));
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
    let setup = bs.setup(bs.ref_spp, REF_SEED, Pattern::default())?;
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
    Ok((path, rgb(&film)))
}

/// An image of `n`×`n` pixels read from `path` (written by another renderer) against the
/// reference.
fn measure_file(path: &Path, n: u32, reference: &[[f32; 3]]) -> Result<Metrics> {
    let (w, h, img) = read_rgb_exr(path)?;
    if (w, h) != (n, n) {
        return Err(Error::Other(format!(
            "{}: {w}×{h} pixels, expected {n}×{n}",
            path.display()
        )));
    }
    Ok(compare(&img, reference, n, n))
}

/// Renders the ladder of one scene with every renderer; returns one row per renderer and spp.
fn bench_scene(
    bs: &BenchScene,
    cfg: &Config,
    opts: &BenchOptions,
    (mi, cy): (Option<&mitsuba::Mitsuba>, Option<&cycles::Cycles>),
    baseline: Option<&Baseline>,
    out: &Path,
) -> Result<Vec<Row>> {
    eprintln!(
        "scene {} ({} triangles, {} as seen, {} spheres, {}×{}, {} depth {})",
        bs.name,
        bs.scene.triangle_count(),
        bs.scene.seen_triangle_count(),
        bs.scene.spheres.len(),
        bs.size,
        bs.size,
        integrator_name(bs.integrator),
        bs.max_depth
    );
    let (ref_path, reference) = reference(bs, opts, out)?;
    let n = bs.size;
    let img_dir = out.join("images");
    mkdir(&img_dir)?;
    let mut baseline = match baseline {
        Some(b) if bs.baseline => Some(b.for_scene(bs, &ref_path)?),
        _ => None,
    };

    // Mitsuba: export once, warm up every variant (fills Dr.Jit's kernel cache; untimed).
    let mut variants: Vec<String> = Vec::new();
    let mi_dir = out.join("mitsuba").join(bs.name);
    if let (Some(m), true) = (mi, bs.mitsuba) {
        let setup = bs.setup(1, 0, opts.sampler)?;
        crate::export::mitsuba::export(&setup, &mi_dir)?;
        for v in &m.variants {
            if v.starts_with("llvm") && !bs.mitsuba_jit {
                eprintln!("  mitsuba {v}: left out, {JIT_MAX_INSTANCES}+ instances");
                continue;
            }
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

    // Cycles: the scene as a .blend once (glTF export, Blender's import), warmed up at 1 spp.
    let cy_dir = out.join("cycles").join(bs.name);
    let blend = match (cy, bs.cycles) {
        (Some(c), true) => {
            let setup = bs.setup(1, 0, opts.sampler)?;
            let blend = match &bs.made_in {
                Some(d) => Ok(d.join("scene.blend")),
                None => c.prepare(&setup, bs.max_depth, &cy_dir),
            };
            let made = blend.and_then(|blend| {
                std::fs::create_dir_all(&cy_dir).map_err(|e| Error::io(&cy_dir, e))?;
                c.render(&blend, &cy_dir.join("warmup.exr"), 1, opts.threads)?;
                Ok(blend)
            });
            match made {
                Ok(b) => Some((c, b)),
                Err(e) => {
                    eprintln!("  cycles: {e} (left out)");
                    None
                }
            }
        }
        _ => None,
    };

    let snell_name = format!("snell {}", integrator_name(bs.integrator));
    let mut rows = Vec::new();
    let render_opts = RenderOptions {
        threads: opts.threads,
        beauty_only: true,
        ..Default::default()
    };
    for &spp in &bs.ladder {
        let setup = bs.setup(spp, 0, opts.sampler)?;
        let mut snell = Runs::new(snell_name.clone());
        if (!variants.is_empty() || bs.own_peak) && spp == bs.ladder[0] {
            // Beside Mitsuba's peaks, or for the forest's own limit: once per scene, in a
            // child of its own.
            let exe = super::host::current_exe()?;
            let args = super::probe::probe_args(opts);
            let dir = bs.made_in.clone().unwrap_or_else(|| out.join("peak"));
            mkdir(&dir)?;
            snell.peak.push(super::peak::measure(
                &exe,
                &args,
                bs,
                (spp, cfg.mesh_tris),
                &dir,
                opts.threads,
            )?);
        }
        let mut base = baseline.as_ref().map(|b| Runs::new(b.renderer.clone()));
        let mut mis: Vec<Runs> = variants
            .iter()
            .map(|v| Runs::new(format!("mitsuba {v}")))
            .collect();
        let mut cycles_runs = blend.as_ref().map(|_| Runs::new("cycles cpu".into()));
        for run in 0..cfg.runs {
            // Interleaved: load drift on the shared machine hits every renderer alike.
            let c0 = process_cpu_seconds();
            let (film, stats) = render::render(&setup, &render_opts)?;
            // Includes the BVH build, a few milliseconds for these scenes.
            let cpu = process_cpu_seconds() - c0;
            snell.push(
                stats.render_seconds,
                cpu,
                bs.load_seconds + stats.build_seconds,
                Some(stats.rays as f64 / stats.render_seconds.max(1e-12)),
            );
            if run == 0 {
                let img = rgb(&film);
                snell.metrics = Some(compare(&img, &reference, n, n));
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
            if let (Some(b), Some(r)) = (&baseline, &mut base) {
                match b.render(bs, spp, opts) {
                    Ok(o) => {
                        r.push(o.seconds, o.cpu_seconds, o.load_seconds, o.rays_per_second);
                        if run == 0 {
                            r.metrics = Some(measure_file(&o.image, n, &reference)?);
                        }
                    }
                    // An older baseline may not know the scene: the scene goes on without it.
                    Err(e) if run == 0 && spp == bs.ladder[0] => {
                        eprintln!("  baseline left out on {}: {e}", bs.name);
                        baseline = None;
                        base = None;
                    }
                    Err(e) => return Err(e),
                }
            }
            if let Some(m) = mi {
                for (v, r) in variants.iter().zip(&mut mis) {
                    let img_path = mi_dir.join(format!("{v}-{spp}spp.exr"));
                    let o = m.render(v, &mi_dir.join("scene.xml"), &img_path, spp)?;
                    r.push(o.render_seconds, o.render_cpu_seconds, o.load_seconds, None);
                    r.peak.extend(o.peak_bytes);
                    if run == 0 {
                        r.metrics = Some(measure_file(&img_path, n, &reference)?);
                    }
                }
            }
            if let (Some((c, blend)), Some(r)) = (&blend, &mut cycles_runs) {
                let img_path = cy_dir.join(format!("cycles-{spp}spp.exr"));
                let o = c.render(blend, &img_path, spp, opts.threads)?;
                r.push(o.render_seconds, o.render_cpu_seconds, o.load_seconds, None);
                r.peak.extend(o.peak_bytes);
                if run == 0 {
                    r.metrics = Some(measure_file(&img_path, n, &reference)?);
                }
            }
        }
        rows.push(snell.row(bs, spp, cfg.runs));
        rows.extend(base.map(|r| r.row(bs, spp, cfg.runs)));
        rows.extend(mis.iter().map(|r| r.row(bs, spp, cfg.runs)));
        rows.extend(cycles_runs.map(|r| r.row(bs, spp, cfg.runs)));
    }
    Ok(rows)
}
