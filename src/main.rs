//! The `snell` command line: render, info, export-mitsuba, compare.

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN, which must be rejected too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::Context as _;
use clap::{Args, Parser, Subcommand, ValueEnum};
use glam::{DVec3, Vec3};

use snell::output::exr::Aovs;
use snell::render::{IntegratorKind, RenderOptions, SetupOptions};
use snell::sampling::Pattern;
use snell::scene::{self, GgxMode, LightUnits, LoadOptions, Scene};

/// The default scene, embedded so that `snell` works from any directory.
const DEFAULT_GLTF: &[u8] = include_bytes!("../models/room.gltf");
const DEFAULT_BIN: &[u8] = include_bytes!("../models/room.bin");

#[derive(Parser)]
#[command(
    name = "snell",
    version,
    about = "A CPU raytracer for glTF and OBJ scenes that writes linear HDR EXR",
    long_about = "A CPU raytracer for glTF and OBJ scenes that writes linear HDR EXR.\n\n\
                  Without a subcommand, renders the built-in default scene to render.exr and render.png."
)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand)]
enum Cmd {
    /// Render a scene to EXR (and optionally PNG).
    Render(RenderArgs),
    /// Print what snell reads from a scene: counts, bounds, cameras, lights, materials, spheres.
    Info(InfoArgs),
    /// Write the scene as Mitsuba 3 XML + PLY meshes, describing exactly what snell renders.
    ExportMitsuba(ExportArgs),
    /// Compare two EXRs (beauty R,G,B): RMSE, relMSE, MAE, brightness ratio, block error.
    Compare(CompareArgs),
    /// Assemble tiles and sample batches rendered separately into one EXR.
    Merge(MergeArgs),
    /// Measure speed against accuracy (snell and Mitsuba 3), traversal, BVH build, memory.
    Bench(BenchArgs),
}

#[derive(Copy, Clone, ValueEnum, PartialEq, Eq)]
enum IntegratorArg {
    Whitted,
    Path,
}

#[derive(Copy, Clone, ValueEnum)]
enum SamplerArg {
    Sobol,
    Independent,
}

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
enum ProgressArg {
    /// A progress bar (hidden when stderr is not a terminal, or with --quiet).
    Bar,
    /// JSON lines on stderr, for programs that run snell: {"event":"progress","done":D,
    /// "total":T,"spp_done":S,"spp":N} (done and total in pixel samples), then
    /// {"event":"done",...} once the EXR is written. Printed with --quiet too.
    Json,
}

#[derive(Copy, Clone, ValueEnum)]
enum GgxArg {
    Multiscatter,
    Single,
}

#[derive(Copy, Clone, ValueEnum)]
enum UnitsArg {
    Photometric,
    Radiometric,
}

/// Which messages go to stderr besides errors; `--quiet` is separate (the progress bar and the
/// summary line).
#[derive(Copy, Clone, Debug, ValueEnum, PartialEq, Eq, PartialOrd, Ord)]
enum LogLevel {
    /// Errors only.
    Error,
    /// Also warnings: what a loader dropped, replaced or could not honour.
    Warn,
    /// Also what was loaded, and how long it took.
    Info,
}

/// What to load and how to see it: shared by `render`, `info` and `export-mitsuba`.
#[derive(Args, Clone)]
struct SceneArgs {
    /// Scene file (.gltf, .glb, .obj). Default: the built-in room.
    scene: Option<PathBuf>,
    /// glTF scene index (default: the file's default scene).
    #[arg(long = "scene")]
    scene_index: Option<usize>,
    /// How to read light intensities: photometric (cd, lux; glTF's units) or radiometric (W/sr, W/m²).
    #[arg(long, value_enum, default_value = "photometric")]
    light_units: UnitsArg,
    /// Keep sphere-shaped meshes as meshes.
    #[arg(long)]
    no_auto_spheres: bool,
    /// Rough (GGX) materials: multiscatter adds back the energy single scattering loses, as
    /// Cycles' default "Multiscatter GGX"; single is plain GGX (Blender's "GGX", Mitsuba's ggx),
    /// except for clear coats, which Cycles compensates in both.
    #[arg(long, value_enum, default_value = "multiscatter")]
    ggx: GgxArg,
    /// OBJ emitters emit from both faces (default: from the front face only, by winding, as
    /// pbrt and Mitsuba; glTF follows each material's doubleSided).
    #[arg(long)]
    two_sided_emitters: bool,
    /// Messages on stderr: error (errors only), warn (also warnings, such as a missing .mtl or
    /// dropped faces), info (also a line saying what was loaded). Independent of --quiet.
    #[arg(long, value_enum, default_value = "warn")]
    log_level: LogLevel,
}

#[derive(Args, Clone)]
struct ViewArgs {
    /// Image width (alone: the height follows the camera's aspect ratio).
    #[arg(long)]
    width: Option<u32>,
    /// Image height.
    #[arg(long)]
    height: Option<u32>,
    /// Samples per pixel [default: 256].
    #[arg(long)]
    spp: Option<u32>,
    /// Light transport algorithm.
    #[arg(long, value_enum, default_value = "path")]
    integrator: IntegratorArg,
    /// Whitted: specular bounces (default 8). Path: longest path in segments (default 16).
    #[arg(long)]
    max_depth: Option<u32>,
    /// Seed of the sample streams.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// How the samples' random numbers are made: Sobol' points, stratified per pixel, for the
    /// pixel position and the first bounce (less noise at equal samples), or independent
    /// uniforms throughout.
    #[arg(long, value_enum, default_value = "sobol")]
    sampler: SamplerArg,
    /// Camera by name or index.
    #[arg(long)]
    camera: Option<String>,
    /// Camera position X,Y,Z (with --look-at).
    #[arg(long, value_parser = parse_dvec3, allow_hyphen_values = true)]
    look_from: Option<DVec3>,
    /// Point the camera looks at X,Y,Z.
    #[arg(long, value_parser = parse_dvec3, allow_hyphen_values = true)]
    look_at: Option<DVec3>,
    /// Camera up vector X,Y,Z (default 0,1,0).
    #[arg(long, value_parser = parse_dvec3, allow_hyphen_values = true)]
    up: Option<DVec3>,
    /// Vertical field of view in degrees.
    #[arg(long)]
    fov: Option<f32>,
    /// Add a point light X,Y,Z,I or X,Y,Z,R,G,B in W/sr (repeatable).
    #[arg(long, value_parser = parse_point_light, allow_hyphen_values = true)]
    point_light: Vec<(DVec3, Vec3)>,
    #[command(flatten)]
    env: EnvArgs,
    /// Camera rays that see only the environment leave RGB 0 and alpha 0 (Blender's Film ▸
    /// Transparent), for compositing over a backplate; the environment still lights the scene
    /// and shows in reflections and refractions.
    #[arg(long)]
    film_transparent: bool,
}

/// The environment (`render`, `export-mitsuba` and `info`).
#[derive(Args, Clone)]
struct EnvArgs {
    /// Constant environment radiance R,G,B (also a light for the path tracer).
    #[arg(long, value_parser = parse_vec3, allow_hyphen_values = true)]
    background: Option<Vec3>,
    /// Environment map: an equirectangular (lat-long) .exr or .hdr of linear radiance, placed
    /// as Cycles places it in a Blender world (replaces --background).
    #[arg(long, value_name = "FILE")]
    env: Option<PathBuf>,
    /// Multiplies the environment map (Blender's Background strength).
    #[arg(long, default_value_t = 1.0, requires = "env")]
    env_strength: f32,
    /// Turns the environment map about the up axis, in degrees (a Z rotation on Blender's
    /// Mapping node).
    #[arg(
        long,
        default_value_t = 0.0,
        requires = "env",
        allow_hyphen_values = true
    )]
    env_rotate: f32,
}

impl EnvArgs {
    fn options(&self) -> (Option<Vec3>, Option<snell::render::EnvOptions>) {
        let env = self.env.as_ref().map(|file| snell::render::EnvOptions {
            file: file.clone(),
            strength: self.env_strength,
            rotate_deg: self.env_rotate,
        });
        (self.background, env)
    }
}

#[derive(Args)]
struct RenderArgs {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    view: ViewArgs,
    /// Output EXR.
    #[arg(short, long, default_value = "render.exr")]
    output: PathBuf,
    /// Also write an sRGB PNG preview.
    #[arg(long)]
    png: Option<PathBuf>,
    /// Worker threads (default: all cores). The image does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Compositing layers besides the beauty: any of albedo,normal,depth,crypto_object,
    /// crypto_material, the light-path passes DiffDir,DiffInd,DiffCol,GlossDir,GlossInd,
    /// GlossCol,TransDir,TransInd,TransCol,Emit,Env (Cycles' names and meaning; `light` for
    /// all eleven; path integrator only), or none. crypto_object and crypto_material are
    /// Cryptomatte ID mattes (layers CryptoObject00…, CryptoMaterial00…, with the manifest in
    /// the header).
    #[arg(long, default_value = "albedo,normal,depth", value_parser = parse_aovs)]
    aov: Aovs,
    /// Cryptomatte ranks (ids per pixel) per type, two per layer.
    #[arg(long, default_value_t = snell::cryptomatte::DEFAULT_RANKS,
          value_parser = clap::value_parser!(u32).range(1..=snell::cryptomatte::MAX_RANKS as i64))]
    cryptomatte_ranks: u32,
    /// Write float16 channels instead of float32.
    #[arg(long)]
    half: bool,
    /// Render only the pixels X0,Y0,X1,Y1 (half-open) of the image.
    #[arg(long, value_parser = parse_crop, conflicts_with = "tile")]
    crop: Option<[u32; 4]>,
    /// Render tile I of N (horizontal bands, I from 0), for render farms.
    #[arg(long, value_parser = parse_tile)]
    tile: Option<(u32, u32)>,
    /// Render only samples A..B of each pixel's sample stream (for splitting samples across
    /// machines). The EXR then also holds the exact sample sums, which `snell merge` adds.
    #[arg(long, value_parser = parse_range)]
    sample_range: Option<(u32, u32)>,
    /// No progress bar and no summary line. Warnings still print (see --log-level).
    #[arg(long, short)]
    quiet: bool,
    /// Progress on stderr: a bar for people, or JSON lines for programs.
    #[arg(long, value_enum, default_value = "bar")]
    progress: ProgressArg,
}

#[derive(Args)]
struct InfoArgs {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    env: EnvArgs,
}

#[derive(Args)]
struct ExportArgs {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    view: ViewArgs,
    /// Output directory (scene.xml + meshes/).
    #[arg(short, long)]
    output: PathBuf,
}

#[derive(Args)]
struct BenchArgs {
    /// Small images and fewer rungs: a few minutes.
    #[arg(long)]
    quick: bool,
    /// Output directory (CSV, charts, summary, cached references).
    #[arg(long, default_value = "bench-out")]
    out: PathBuf,
    /// Python with mitsuba + numpy (default: $SNELL_MITSUBA_PYTHON, .venv/bin/python, python3).
    #[arg(long)]
    mitsuba_python: Option<PathBuf>,
    /// Leave Mitsuba out.
    #[arg(long)]
    no_mitsuba: bool,
    /// Python with bpy, Blender 5 as a module, for the Cycles anchors (default:
    /// $SNELL_BPY_PYTHON, .venv-bpy/bin/python, python3).
    #[arg(long)]
    bpy_python: Option<PathBuf>,
    /// Leave Cycles out.
    #[arg(long)]
    no_cycles: bool,
    /// Re-render the cached high-spp references.
    #[arg(long)]
    regen: bool,
    /// Repetitions of every timing (the median is reported).
    #[arg(long)]
    runs: Option<u32>,
    /// Worker threads for snell.
    #[arg(long)]
    threads: Option<usize>,
    /// Only these sections: render, threads, traversal, scaling, env, simd (comma-separated).
    #[arg(long)]
    only: Option<String>,
    /// Another snell build (e.g. target-cpu=native) whose speed to compare.
    #[arg(long)]
    native_exe: Option<PathBuf>,
    /// Only these render scenes: room-whitted, room-path, room-emissive, mesh-1m, product,
    /// interior, forest (comma-separated; the forest runs only when named, the interior, made
    /// in Blender, only where bpy is).
    #[arg(long)]
    scenes: Option<String>,
    /// Replace every scene's spp ladder, e.g. 4,16,64.
    #[arg(long, value_delimiter = ',')]
    ladder: Option<Vec<u32>>,
    /// Replace every scene's reference spp.
    #[arg(long)]
    ref_spp: Option<u32>,
    /// snell's sample pattern on the ladder (the references use the default, sobol).
    #[arg(long, value_enum, default_value = "sobol")]
    sampler: SamplerArg,
    /// Another snell executable (e.g. the previous release) to render the same ladder,
    /// interleaved, and compare at equal error.
    #[arg(long, value_name = "EXE")]
    baseline: Option<PathBuf>,
}

#[derive(Args)]
struct MergeArgs {
    /// Part files written by `snell render --tile/--crop/--sample-range`.
    #[arg(required = true)]
    parts: Vec<PathBuf>,
    /// The merged EXR.
    #[arg(short, long)]
    output: PathBuf,
    /// Write float16 channels instead of float32.
    #[arg(long)]
    half: bool,
    /// Keep the exact sample sums in the output (when every part has them), so that it can be
    /// merged again with further sample batches.
    #[arg(long)]
    keep_sums: bool,
}

#[derive(Args)]
struct CompareArgs {
    /// The image under test.
    test: PathBuf,
    /// The reference image.
    reference: PathBuf,
    /// Print the metrics as JSON.
    #[arg(long)]
    json: bool,
    /// Write a false-colour PNG of the per-pixel relative error.
    #[arg(long)]
    heatmap: Option<PathBuf>,
    /// Exit with code 3 when the relative MSE exceeds this.
    #[arg(long)]
    max_relmse: Option<f64>,
}

fn parse_floats(s: &str, n: &[usize]) -> Result<Vec<f64>, String> {
    let v: Result<Vec<f64>, _> = s.split(',').map(|t| t.trim().parse::<f64>()).collect();
    let v = v.map_err(|_| format!("'{s}': expected comma-separated numbers"))?;
    if !n.contains(&v.len()) {
        return Err(format!(
            "'{s}': expected {} numbers",
            n.iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(" or ")
        ));
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(format!("'{s}': numbers must be finite"));
    }
    Ok(v)
}

fn parse_dvec3(s: &str) -> Result<DVec3, String> {
    let v = parse_floats(s, &[3])?;
    Ok(DVec3::new(v[0], v[1], v[2]))
}

fn parse_vec3(s: &str) -> Result<Vec3, String> {
    let v = parse_floats(s, &[3])?;
    if v.iter().any(|x| *x < 0.0) {
        return Err(format!("'{s}': must not be negative"));
    }
    Ok(Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32))
}

fn parse_aovs(s: &str) -> Result<Aovs, String> {
    let mut a = Aovs::NONE;
    for t in s.split(',').map(str::trim).filter(|t| !t.is_empty()) {
        match t {
            "albedo" => a.albedo = true,
            "normal" => a.normal = true,
            "depth" => a.depth = true,
            "crypto_object" => a.crypto_object = true,
            "crypto_material" => a.crypto_material = true,
            "light" => a.light_passes = Aovs::ALL_LIGHT_PASSES,
            "none" => {}
            _ => match snell::film::LIGHT_PASSES.iter().position(|p| *p == t) {
                Some(i) => a.light_passes |= 1 << i,
                None => {
                    return Err(format!(
                        "unknown layer '{t}' (expected albedo, normal, depth, crypto_object, \
                         crypto_material, {}, light or none)",
                        snell::film::LIGHT_PASSES.join(", ")
                    ))
                }
            },
        }
    }
    Ok(a)
}

fn parse_crop(s: &str) -> Result<[u32; 4], String> {
    let v: Result<Vec<u32>, _> = s.split(',').map(|t| t.trim().parse::<u32>()).collect();
    match v.as_deref() {
        Ok([x0, y0, x1, y1]) if x0 < x1 && y0 < y1 => Ok([*x0, *y0, *x1, *y1]),
        _ => Err(format!(
            "'{s}': expected X0,Y0,X1,Y1 with X0 < X1 and Y0 < Y1"
        )),
    }
}

fn parse_tile(s: &str) -> Result<(u32, u32), String> {
    let (i, n) = s
        .split_once('/')
        .ok_or_else(|| format!("'{s}': expected I/N"))?;
    match (i.trim().parse::<u32>(), n.trim().parse::<u32>()) {
        (Ok(i), Ok(n)) if n > 0 && i < n => Ok((i, n)),
        _ => Err(format!("'{s}': expected I/N with 0 <= I < N")),
    }
}

fn parse_range(s: &str) -> Result<(u32, u32), String> {
    let (a, b) = s
        .split_once("..")
        .ok_or_else(|| format!("'{s}': expected A..B"))?;
    match (a.trim().parse::<u32>(), b.trim().parse::<u32>()) {
        (Ok(a), Ok(b)) if a < b => Ok((a, b)),
        _ => Err(format!("'{s}': expected A..B with A < B")),
    }
}

fn parse_point_light(s: &str) -> Result<(DVec3, Vec3), String> {
    let v = parse_floats(s, &[4, 6])?;
    let p = DVec3::new(v[0], v[1], v[2]);
    let i = if v.len() == 4 {
        Vec3::splat(v[3] as f32)
    } else {
        Vec3::new(v[3] as f32, v[4] as f32, v[5] as f32)
    };
    if i.min_element() < 0.0 {
        return Err(format!("'{s}': intensity must not be negative"));
    }
    Ok((p, i))
}

/// Loads the scene and says on stderr what `--log-level` asks for: its warnings (`warn`, unless
/// `warnings` is false because the caller shows them otherwise) and a line on what was loaded
/// (`info`).
fn load_scene(a: &SceneArgs, warnings: bool) -> snell::Result<Scene> {
    let start = std::time::Instant::now();
    let scene = read_scene(a)?;
    if warnings && a.log_level >= LogLevel::Warn {
        for w in &scene.warnings {
            eprintln!("warning: {}: {w}", scene.source);
        }
    }
    if a.log_level >= LogLevel::Info {
        let instances = if scene.instances.is_empty() {
            String::new()
        } else {
            format!(
                ", {} instances of {} shared meshes ({} triangles as seen)",
                scene.instances.len(),
                scene.prototypes.len(),
                scene.seen_triangle_count()
            )
        };
        eprintln!(
            "info: {}: {} meshes ({} triangles{instances}), {} spheres, {} materials, {} lights, \
             {} cameras in {:.3} s",
            scene.source,
            scene.meshes.len(),
            scene.triangle_count(),
            scene.spheres.len(),
            scene.materials.len(),
            scene.lights.len(),
            scene.cameras.len(),
            start.elapsed().as_secs_f64()
        );
    }
    Ok(scene)
}

fn read_scene(a: &SceneArgs) -> snell::Result<Scene> {
    let opts = LoadOptions {
        scene_index: a.scene_index,
        light_units: match a.light_units {
            UnitsArg::Photometric => LightUnits::Photometric,
            UnitsArg::Radiometric => LightUnits::Radiometric,
        },
        auto_spheres: !a.no_auto_spheres,
        ggx: match a.ggx {
            GgxArg::Multiscatter => GgxMode::Multiscatter,
            GgxArg::Single => GgxMode::Single,
        },
        two_sided_emitters: a.two_sided_emitters,
    };
    match &a.scene {
        Some(p) => scene::load(p, &opts),
        None => scene::gltf::load_from_memory(
            "built-in room.gltf",
            DEFAULT_GLTF,
            &|uri| (uri == "room.bin").then(|| DEFAULT_BIN.to_vec()),
            &opts,
        ),
    }
}

fn pattern(a: SamplerArg) -> Pattern {
    match a {
        SamplerArg::Sobol => Pattern::Sobol,
        SamplerArg::Independent => Pattern::Independent,
    }
}

fn setup_options(v: &ViewArgs) -> SetupOptions {
    SetupOptions {
        width: v.width,
        height: v.height,
        spp: v.spp,
        integrator: match v.integrator {
            IntegratorArg::Whitted => IntegratorKind::Whitted,
            IntegratorArg::Path => IntegratorKind::Path,
        },
        max_depth: v.max_depth,
        seed: v.seed,
        sampler: pattern(v.sampler),
        camera: v.camera.clone(),
        look_from: v.look_from,
        look_at: v.look_at,
        up: v.up,
        fov: v.fov,
        point_lights: v.point_light.clone(),
        background: v.env.options().0,
        env: v.env.options().1,
        film_transparent: v.film_transparent,
    }
}

fn cmd_render(a: &RenderArgs) -> anyhow::Result<()> {
    let scene = load_scene(&a.scene, true)?;
    let setup = snell::render::resolve(scene, &setup_options(&a.view))?;
    let window = match (a.crop, a.tile) {
        (Some(c), _) => Some(c),
        (None, Some((i, n))) => Some(snell::render::tile_window(setup.width, setup.height, i, n)?),
        (None, None) => None,
    };
    if let Some((_, b)) = a.sample_range {
        if b > setup.spp {
            return Err(snell::Error::Usage(format!(
                "--sample-range ends at {b}, beyond --spp {}",
                setup.spp
            ))
            .into());
        }
    }
    let opts = RenderOptions {
        threads: a.threads,
        progress: match (a.progress, a.quiet) {
            (ProgressArg::Json, _) => snell::render::Progress::Json,
            (ProgressArg::Bar, false) => snell::render::Progress::Bar,
            (ProgressArg::Bar, true) => snell::render::Progress::Hidden,
        },
        window,
        sample_range: a.sample_range,
        keep_sums: a.sample_range.is_some(),
        // A sample batch keeps every layer's sums, whatever this part writes, for the merge.
        beauty_only: !(a.aov.albedo || a.aov.normal || a.aov.depth) && a.sample_range.is_none(),
        interrupt: Some(interrupt_flag(a.scene.log_level)),
        mattes: a.aov.mattes(),
        light_passes: a.aov.light_passes != 0,
        ..Default::default()
    };
    // Before the render, not after it: a long render must not end in "No such file or
    // directory". Missing folders are made, as Blender makes those of its output path.
    for out in std::iter::once(&a.output).chain(a.png.as_ref()) {
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| snell::Error::io(dir, e))?;
        }
    }
    let (film, stats) = snell::render::render(&setup, &opts)?;
    if stats.interrupted {
        eprintln!(
            "interrupted: writing the {} of {} samples per pixel taken",
            film.spp,
            a.sample_range.map_or(setup.spp, |(s0, s1)| s1 - s0)
        );
    }
    let aovs = Aovs {
        crypto_ranks: a.cryptomatte_ranks,
        ..a.aov
    };
    snell::output::exr::write_exr(&a.output, &film, aovs, a.half)?;
    if let Some(png) = &a.png {
        snell::output::png::write_png(png, &film)?;
    }
    if a.progress == ProgressArg::Json {
        // After the EXR is written: a host may read it as soon as it sees this line.
        let done = serde_json::json!({
            "event": "done",
            "output": a.output,
            "spp_done": film.spp,
            "spp": a.sample_range.map_or(setup.spp, |(s0, s1)| s1 - s0),
            "interrupted": stats.interrupted,
            "width": setup.width,
            "height": setup.height,
            "seconds": stats.render_seconds,
        });
        eprintln!("{done}");
    }
    if stats.dropped_samples > 0 && a.scene.log_level >= LogLevel::Warn {
        eprintln!(
            "warning: {} samples with non-finite radiance were dropped",
            stats.dropped_samples
        );
    }
    if !a.quiet {
        let env = if setup.scene.environment.is_black() {
            String::new()
        } else {
            format!(", environment {}", setup.scene.environment.describe())
        };
        eprintln!(
            "{}×{}, {} spp, {}{env}: {:.2} s (BVH {:.2} s), {:.2} M rays/s → {}",
            setup.width,
            setup.height,
            setup.spp,
            setup.integrator.name(),
            stats.render_seconds,
            stats.build_seconds,
            stats.rays as f64 / stats.render_seconds.max(1e-9) / 1e6,
            a.output.display()
        );
    }
    Ok(())
}

/// The first Ctrl-C, SIGTERM or SIGHUP asks the render to stop after its current sample pass
/// (and write what it has); a second one exits at once.
///
/// SIGTERM counts because it is what Slurm and Kubernetes send to a pre-empted or cancelled job
/// some seconds before SIGKILL: a farm part then leaves a valid, shorter batch instead of
/// nothing. The handler (ctrlc's `termination` feature) cannot tell the signals apart, so the
/// exit codes are the same for all three.
fn interrupt_flag(log_level: LogLevel) -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    let handler = ctrlc::set_handler(move || {
        if f.swap(true, Ordering::SeqCst) {
            eprintln!("\ninterrupted twice: exiting without writing");
            std::process::exit(130);
        }
        eprintln!(
            "\ninterrupt: finishing the current sample pass (Ctrl-C or SIGTERM again to quit now)"
        );
    });
    if let (Err(e), LogLevel::Warn | LogLevel::Info) = (handler, log_level) {
        eprintln!(
            "warning: cannot catch Ctrl-C or SIGTERM ({e}); an interrupt will lose the render"
        );
    }
    flag
}

fn cmd_merge(a: &MergeArgs) -> anyhow::Result<()> {
    let snell::merge::Merged {
        mut film,
        aovs,
        warnings,
    } = snell::merge::merge(&a.parts)?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if !a.keep_sums {
        film.sums.clear();
        film.pass_sums.clear();
    }
    snell::output::exr::write_exr(&a.output, &film, aovs, a.half)?;
    eprintln!(
        "merged {} parts: {}×{} window of {}×{}, {} spp → {}",
        a.parts.len(),
        film.width(),
        film.height(),
        film.full_width,
        film.full_height,
        film.spp,
        a.output.display()
    );
    Ok(())
}

fn cmd_info(a: &InfoArgs) -> anyhow::Result<()> {
    // The report lists the warnings itself (stdout): they are not repeated on stderr.
    let mut scene = load_scene(&a.scene, false)?;
    if a.scene.log_level < LogLevel::Warn {
        scene.warnings.clear();
    }
    let (background, env) = a.env.options();
    snell::render::apply_environment(&mut scene, background, env.as_ref())?;
    print!("{}", snell::scene::info::describe(&scene));
    Ok(())
}

fn cmd_export(a: &ExportArgs) -> anyhow::Result<()> {
    let scene = load_scene(&a.scene, true)?;
    let setup = snell::render::resolve(scene, &setup_options(&a.view))?;
    if a.scene.log_level >= LogLevel::Warn {
        for w in snell::export::mitsuba::export_limits(&setup) {
            eprintln!("warning: {w}");
        }
    }
    snell::export::mitsuba::export(&setup, &a.output)?;
    eprintln!("wrote {}", a.output.join("scene.xml").display());
    Ok(())
}

fn cmd_compare(a: &CompareArgs) -> anyhow::Result<ExitCode> {
    let (w, h, test) = snell::compare::read_rgb_exr(&a.test)?;
    let (rw, rh, reference) = snell::compare::read_rgb_exr(&a.reference)?;
    if (w, h) != (rw, rh) {
        anyhow::bail!(
            "{} is {w}×{h} but {} is {rw}×{rh}: images must have the same size",
            a.test.display(),
            a.reference.display()
        );
    }
    let m = snell::compare::compare(&test, &reference, w, h);
    if a.json {
        println!("{}", m.to_json());
    } else {
        println!("{m}");
    }
    if let Some(hm) = &a.heatmap {
        snell::compare::write_heatmap(&test, &reference, w, h, hm)
            .with_context(|| format!("writing {}", hm.display()))?;
    }
    if let Some(max) = a.max_relmse {
        if !(m.rel_mse <= max) {
            eprintln!("relative MSE {:.6} exceeds --max-relmse {max}", m.rel_mse);
            return Ok(ExitCode::from(3));
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn exit_code(e: &anyhow::Error) -> ExitCode {
    match e.downcast_ref::<snell::Error>() {
        Some(se) if se.is_bad_input() => ExitCode::from(2),
        _ => ExitCode::from(1),
    }
}

fn main() -> ExitCode {
    snell::memory::return_large_frees_to_the_system();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => match e.kind() {
            clap::error::ErrorKind::DisplayHelp
            | clap::error::ErrorKind::DisplayVersion
            | clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => e.exit(),
            // A bad command line is bad input too: one line (without clap's usage block), exit 2.
            _ => {
                let text = e.render().to_string();
                let lines: Vec<&str> = text
                    .lines()
                    .map(str::trim)
                    .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
                    .filter(|l| !l.is_empty())
                    .collect();
                eprintln!("{}", lines.join(" "));
                return ExitCode::from(2);
            }
        },
    };
    let result = match &cli.cmd {
        None => {
            let args = RenderArgs {
                scene: SceneArgs {
                    scene: None,
                    scene_index: None,
                    light_units: UnitsArg::Photometric,
                    no_auto_spheres: false,
                    ggx: GgxArg::Multiscatter,
                    two_sided_emitters: false,
                    log_level: LogLevel::Warn,
                },
                view: ViewArgs {
                    width: None,
                    height: None,
                    spp: None,
                    integrator: IntegratorArg::Path,
                    max_depth: None,
                    seed: 0,
                    sampler: SamplerArg::Sobol,
                    camera: None,
                    look_from: None,
                    look_at: None,
                    up: None,
                    fov: None,
                    point_light: Vec::new(),
                    env: EnvArgs {
                        background: None,
                        env: None,
                        env_strength: 1.0,
                        env_rotate: 0.0,
                    },
                    film_transparent: false,
                },
                output: PathBuf::from("render.exr"),
                png: Some(PathBuf::from("render.png")),
                threads: None,
                aov: Aovs::default(),
                cryptomatte_ranks: snell::cryptomatte::DEFAULT_RANKS,
                half: false,
                crop: None,
                tile: None,
                sample_range: None,
                quiet: false,
                progress: ProgressArg::Bar,
            };
            cmd_render(&args).map(|_| ExitCode::SUCCESS)
        }
        Some(Cmd::Render(a)) => cmd_render(a).map(|_| ExitCode::SUCCESS),
        Some(Cmd::Info(a)) => cmd_info(a).map(|_| ExitCode::SUCCESS),
        Some(Cmd::ExportMitsuba(a)) => cmd_export(a).map(|_| ExitCode::SUCCESS),
        Some(Cmd::Compare(a)) => cmd_compare(a),
        Some(Cmd::Merge(a)) => cmd_merge(a).map(|_| ExitCode::SUCCESS),
        Some(Cmd::Bench(a)) => {
            let opts = snell::bench::BenchOptions {
                quick: a.quick,
                out: a.out.clone(),
                mitsuba_python: a.mitsuba_python.clone(),
                no_mitsuba: a.no_mitsuba,
                bpy_python: a.bpy_python.clone(),
                no_cycles: a.no_cycles,
                regen: a.regen,
                runs: a.runs,
                threads: a.threads,
                only: a.only.clone(),
                native_exe: a.native_exe.clone(),
                scenes: a.scenes.clone(),
                ladder: a.ladder.clone(),
                ref_spp: a.ref_spp,
                sampler: pattern(a.sampler),
                baseline: a.baseline.clone(),
                ..Default::default()
            };
            snell::bench::run(&opts)
                .map(|_| ExitCode::SUCCESS)
                .map_err(Into::into)
        }
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            // One line: the chain of causes joined.
            let msg: Vec<String> = e.chain().map(|c| c.to_string()).collect();
            // Some library messages (image decoders) carry newlines: keep the promise of one line.
            let msg = msg.join(": ");
            let line: Vec<&str> = msg.split_whitespace().collect();
            eprintln!("error: {}", line.join(" "));
            exit_code(&e)
        }
    }
}
