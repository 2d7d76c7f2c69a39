//! What to render (resolved camera, size, sampling) and the parallel pixel loop that renders it.
//!
//! Tiles are rendered in parallel, but every pixel's samples are drawn from streams keyed by
//! (pixel, sample index, seed) and summed exactly in fixed point ([`PixelSums`]), so the image
//! does not depend on the thread count, the tile order, the window or how the sample range is
//! split.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;

use glam::{DVec3, Vec2, Vec3};
use rayon::prelude::*;

use crate::accel::{Accel, Ray, RayOffset, TriangleTest};
use crate::cryptomatte::{IdCounts, Kind, Matte, PixelIds, SceneIds};
use crate::film::{Film, PassSums, PixelSums, Provenance};
pub use crate::integrator::IntegratorKind;
use crate::integrator::{Context, LightPaths};
use crate::sampling::{Pattern, Sampler};
use crate::scene::{Camera, Light, Scene};
use crate::{Error, Result};

/// A scene with everything needed to render it, resolved from files and flags.
#[derive(Clone, Debug)]
pub struct Setup {
    pub scene: Scene,
    pub camera: Camera,
    pub width: u32,
    pub height: u32,
    pub spp: u32,
    pub integrator: IntegratorKind,
    pub max_depth: u32,
    pub seed: u64,
    /// How each sample's random numbers are made.
    pub sampler: Pattern,
}

impl Setup {
    /// What a render of this setup is made from, for the EXR header. Hashes the whole scene:
    /// about 30 ms per million triangles, small beside the BVH build.
    pub fn provenance(&self) -> Provenance {
        Provenance {
            seed: Some(self.seed),
            sampler: Some(self.sampler.name().to_string()),
            integrator: Some(self.integrator.name().to_string()),
            max_depth: Some(self.max_depth),
            camera: Some(crate::fingerprint::camera(&self.camera)),
            scene: Some(crate::fingerprint::scene(&self.scene)),
        }
    }
}

/// Render choices as the user states them; [`resolve`] turns them into a [`Setup`].
#[derive(Clone, Debug, Default)]
pub struct SetupOptions {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub spp: Option<u32>,
    pub integrator: IntegratorKind,
    pub max_depth: Option<u32>,
    pub seed: u64,
    /// `--sampler`.
    pub sampler: Pattern,
    /// Camera by name or index.
    pub camera: Option<String>,
    /// World-space (file) coordinates.
    pub look_from: Option<DVec3>,
    pub look_at: Option<DVec3>,
    pub up: Option<DVec3>,
    /// Vertical field of view [degrees].
    pub fov: Option<f32>,
    /// Extra point lights: world position and radiant intensity [W/sr].
    pub point_lights: Vec<(DVec3, Vec3)>,
    /// Constant environment radiance (`--background`).
    pub background: Option<Vec3>,
    /// An environment map (`--env`), which replaces any background.
    pub env: Option<EnvOptions>,
    /// `--film-transparent` ([`Scene::film_transparent`]).
    pub film_transparent: bool,
}

/// `--env FILE --env-strength S --env-rotate DEG`.
#[derive(Clone, Debug)]
pub struct EnvOptions {
    pub file: std::path::PathBuf,
    /// Blender's Background strength (1 by default).
    pub strength: f32,
    /// Turn about the up axis [degrees], as a Z rotation on Blender's Mapping node.
    pub rotate_deg: f32,
}

/// Default samples per pixel: enough for a path-traced room with glass to come out clean
/// (about 1 % block error against a converged render), so that a plain `snell render` of a
/// Blender export is comparable with Cycles without flags.
pub const DEFAULT_SPP: u32 = 256;
/// Default image width when neither width nor height is given.
pub const DEFAULT_WIDTH: u32 = 512;
/// Bytes per pixel: the film (beauty, albedo, normal, depth), the fixed-point sums it is
/// resolved from, and the output copies.
const BYTES_PER_PIXEL: u64 =
    4 * 4 + 3 * 4 + 3 * 4 + 4 + std::mem::size_of::<PixelSums>() as u64 + 48;
/// Largest film snell agrees to allocate.
const MAX_FILM_BYTES: u64 = 8 << 30;

/// Gives `scene` the environment of `--background` or `--env` (a map replaces a background;
/// with neither the scene keeps its own, black for every file snell reads).
pub fn apply_environment(
    scene: &mut Scene,
    background: Option<Vec3>,
    env: Option<&EnvOptions>,
) -> Result<()> {
    if let Some(bg) = background {
        scene.environment = crate::scene::Environment::Constant(bg);
    }
    if let Some(e) = env {
        let map = crate::scene::EnvMap::load(&e.file, e.strength, e.rotate_deg)?;
        scene.environment = crate::scene::Environment::Map(std::sync::Arc::new(map));
    }
    Ok(())
}

/// Resolves camera, size and lights for `scene` from the options.
pub fn resolve(mut scene: Scene, o: &SetupOptions) -> Result<Setup> {
    let off = scene.world_offset;
    for (p, i) in &o.point_lights {
        scene.lights.push(Light::Point {
            position: (*p - off).as_vec3(),
            intensity: *i,
        });
    }
    apply_environment(&mut scene, o.background, o.env.as_ref())?;
    scene.film_transparent = o.film_transparent;
    if !scene.has_light() {
        return Err(Error::Usage(format!(
            "{}: the scene has no light and nothing emits: add one with --point-light X,Y,Z,W_PER_SR, \
             --env FILE.exr|.hdr, --background R,G,B, or an emissive material",
            scene.source
        )));
    }

    // ---- camera ----
    let mut camera = match (o.look_from, o.look_at) {
        (Some(from), Some(at)) => {
            let up = o.up.unwrap_or(DVec3::Y).as_vec3();
            Camera::look_at("look-from", (from - off).as_vec3(), (at - off).as_vec3(), up, 40f32.to_radians())
                .ok_or_else(|| Error::Usage("--look-from and --look-at must differ, and --up must not be parallel to the view".into()))?
        }
        (Some(_), None) | (None, Some(_)) => {
            return Err(Error::Usage("--look-from and --look-at go together".into()));
        }
        (None, None) => match &o.camera {
            Some(sel) => {
                let found = match sel.parse::<usize>() {
                    Ok(i) => scene.cameras.get(i),
                    Err(_) => scene.cameras.iter().find(|c| &c.name == sel),
                };
                found.cloned().ok_or_else(|| {
                    let names: Vec<String> = scene
                        .cameras
                        .iter()
                        .map(|c| format!("'{}'", c.name))
                        .collect();
                    Error::Usage(format!(
                        "{}: no camera {sel} (the scene has {})",
                        scene.source,
                        if names.is_empty() {
                            "none".to_string()
                        } else {
                            names.join(", ")
                        }
                    ))
                })?
            }
            None => match scene.cameras.first() {
                Some(c) => c.clone(),
                None => scene.auto_camera().ok_or_else(|| {
                    Error::Usage(format!("{}: cannot frame an empty scene", scene.source))
                })?,
            },
        },
    };
    if let Some(fov) = o.fov {
        if !(fov > 0.0 && fov < 180.0) {
            return Err(Error::Usage(format!(
                "--fov {fov}: must be between 0 and 180 degrees"
            )));
        }
        camera.yfov = fov.to_radians();
    }

    // ---- size: an unspecified side follows the camera's aspect ratio ----
    let aspect = camera
        .aspect
        .filter(|a| a.is_finite() && *a > 0.0)
        .unwrap_or(1.0);
    let (width, height) = match (o.width, o.height) {
        (Some(w), Some(h)) => (w, h),
        (Some(w), None) => (w, ((w as f32 / aspect).round() as u32).max(1)),
        (None, Some(h)) => (((h as f32 * aspect).round() as u32).max(1), h),
        (None, None) => (
            DEFAULT_WIDTH,
            ((DEFAULT_WIDTH as f32 / aspect).round() as u32).max(1),
        ),
    };
    check_size(width, height)?;
    let spp = o.spp.unwrap_or(DEFAULT_SPP);
    if spp == 0 || spp > 1 << 24 {
        return Err(Error::Usage(format!(
            "--spp {spp}: must be between 1 and {}",
            1u32 << 24
        )));
    }
    let max_depth = o.max_depth.unwrap_or(o.integrator.default_max_depth());
    if max_depth == 0 && o.integrator == IntegratorKind::Path {
        return Err(Error::Usage(
            "--max-depth 0: the path tracer needs at least 1 (1 = only directly visible emitters)"
                .into(),
        ));
    }
    if max_depth > 1024 {
        return Err(Error::Usage(format!(
            "--max-depth {max_depth}: at most 1024"
        )));
    }
    Ok(Setup {
        scene,
        camera,
        width,
        height,
        spp,
        integrator: o.integrator,
        max_depth,
        seed: o.seed,
        sampler: o.sampler,
    })
}

/// Refuses sizes that are zero or whose film would not fit in memory, before allocating.
pub fn check_size(width: u32, height: u32) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::Usage(format!(
            "image size {width}×{height}: both sides must be at least 1"
        )));
    }
    let bytes = width as u64 * height as u64 * BYTES_PER_PIXEL;
    if width > 1 << 16 || height > 1 << 16 || bytes > MAX_FILM_BYTES {
        return Err(Error::Usage(format!(
            "image size {width}×{height} would need {:.1} GiB for the film (limit {} GiB, sides at most 65536)",
            bytes as f64 / (1u64 << 30) as f64,
            MAX_FILM_BYTES >> 30
        )));
    }
    Ok(())
}

/// The window of tile `i` of `n`: horizontal bands of whole rows, as even as possible.
pub fn tile_window(width: u32, height: u32, i: u32, n: u32) -> Result<[u32; 4]> {
    if n == 0 || i >= n || n > height {
        return Err(Error::Usage(format!(
            "tile {i}/{n}: need 0 <= I < N <= image height {height}"
        )));
    }
    let y0 = (height as u64 * i as u64 / n as u64) as u32;
    let y1 = (height as u64 * (i as u64 + 1) / n as u64) as u32;
    Ok([0, y0, width, y1])
}

/// Progress reporting on stderr.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Progress {
    #[default]
    Hidden,
    /// A progress bar (hidden anyway when stderr is not a terminal).
    Bar,
    /// One JSON object per line, for programs that run snell (the Blender add-on):
    /// `{"event":"progress","done":D,"total":T,"spp_done":S,"spp":N}` with `done` and `total`
    /// in pixel samples, at most every [`JSON_PROGRESS_INTERVAL`] and after every sample pass.
    Json,
}

/// Lines often enough for a smooth bar in a host program, rarely enough not to flood its pipe.
pub const JSON_PROGRESS_INTERVAL: std::time::Duration = std::time::Duration::from_millis(250);

/// Writes one `progress` line (whole, so that lines from two threads never interleave).
fn json_progress(done: u64, total: u64, spp_done: u32, spp: u32) {
    use std::io::Write;
    let line = format!(
        "{{\"event\":\"progress\",\"done\":{done},\"total\":{total},\"spp_done\":{spp_done},\"spp\":{spp}}}\n"
    );
    let _ = std::io::stderr().lock().write_all(line.as_bytes());
}

/// How to run a render (not what it shows).
#[derive(Clone, Debug, Default)]
pub struct RenderOptions {
    /// Worker threads; `None` = all cores.
    pub threads: Option<usize>,
    /// What to show on stderr while rendering.
    pub progress: Progress,
    pub offset: RayOffset,
    pub triangle_test: TriangleTest,
    /// Render only this window `[x0, y0, x1, y1)` of the image.
    pub window: Option<[u32; 4]>,
    /// Render only samples `a..b` of each pixel's stream (default `0..spp`).
    pub sample_range: Option<(u32, u32)>,
    /// When set (e.g. by Ctrl-C), the render stops after the current sample pass.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Keep the exact per-pixel sums in [`Film::sums`] (sample batches, so that `snell merge`
    /// adds them exactly).
    pub keep_sums: bool,
    /// Accumulate the beauty and alpha only, leaving the albedo, normal and depth layers empty:
    /// for renders that write none of them (`--aov none`; the benchmark, since Mitsuba renders
    /// the beauty alone). Their fixed-point sums cost about 5 % of the emissive room's time.
    pub beauty_only: bool,
    /// The Cryptomatte types to collect (their per-pixel id tables are allocated only then).
    pub mattes: Vec<crate::cryptomatte::Kind>,
    /// Split the radiance into the light-path passes ([`crate::film::LIGHT_PASSES`]; the
    /// path integrator only).
    pub light_passes: bool,
    /// The path tracer reaches the environment by BSDF sampling alone, never sampling it as
    /// a light: the same image in expectation, the estimator that multiple importance
    /// sampling is measured against (`docs/environment.md`). Off by default.
    pub env_bsdf_only: bool,
}

/// What a render measured.
#[derive(Clone, Copy, Debug, Default)]
pub struct RenderStats {
    pub build_seconds: f64,
    pub render_seconds: f64,
    /// Rays traced (camera, secondary and shadow).
    pub rays: u64,
    /// Camera samples whose radiance was not finite and was dropped.
    pub dropped_samples: u64,
    /// The render was stopped early; the film holds the samples taken.
    pub interrupted: bool,
}

/// Generates primary rays; the per-image constants are computed once.
#[derive(Clone, Copy, Debug)]
pub struct RayGen {
    origin: Vec3,
    forward: Vec3,
    /// Right and up vectors scaled to the film plane at distance 1 per pixel.
    dx: Vec3,
    dy: Vec3,
    /// Film-plane offset of pixel (0, 0)'s corner.
    corner: Vec3,
}

impl RayGen {
    /// The generator for `cam` on a `width`×`height` film (vertical fov, square pixels).
    pub fn new(cam: &Camera, width: u32, height: u32) -> Self {
        let tan = (cam.yfov * 0.5).tan();
        let aspect = width as f32 / height as f32;
        let right = cam.right() * (tan * aspect);
        let up = cam.up * tan;
        RayGen {
            origin: cam.position,
            forward: cam.forward,
            dx: right * (2.0 / width as f32),
            dy: up * (-2.0 / height as f32),
            corner: up - right,
        }
    }

    /// The ray through film position `pos` in pixels (top-left origin).
    #[inline]
    pub fn ray(&self, pos: Vec2) -> Ray {
        let d = (self.forward + self.corner + self.dx * pos.x + self.dy * pos.y).normalize();
        Ray::new(self.origin, d)
    }
}

/// The primary ray through film position `pos` in pixels (top-left origin).
pub fn camera_ray(cam: &Camera, width: u32, height: u32, pos: Vec2) -> Ray {
    RayGen::new(cam, width, height).ray(pos)
}

const TILE: u32 = 16;

/// Renders `setup`.
pub fn render(setup: &Setup, opts: &RenderOptions) -> Result<(Film, RenderStats)> {
    let window = opts.window.unwrap_or([0, 0, setup.width, setup.height]);
    let [x0, y0, x1, y1] = window;
    if x0 >= x1 || y0 >= y1 || x1 > setup.width || y1 > setup.height {
        return Err(Error::Usage(format!(
            "window {x0},{y0},{x1},{y1} is empty or outside the {}×{} image",
            setup.width, setup.height
        )));
    }
    let (s0, s1) = opts.sample_range.unwrap_or((0, setup.spp));
    if s0 >= s1 {
        return Err(Error::Usage(format!("sample range {s0}..{s1} is empty")));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.unwrap_or(0))
        .build()
        .map_err(|e| Error::Other(format!("cannot start worker threads: {e}")))?;

    let t_build = Instant::now();
    let mut accel = Accel::build(&setup.scene);
    accel.triangle_test = opts.triangle_test;
    let build_seconds = t_build.elapsed().as_secs_f64();
    let mut ctx = Context::new(&accel, setup.integrator, setup.max_depth);
    ctx.offset = opts.offset;
    if opts.env_bsdf_only {
        ctx.lights = crate::light::LightSet::with(&setup.scene, true, false);
    }
    let raygen = RayGen::new(&setup.camera, setup.width, setup.height);

    let mut tiles = Vec::new();
    for ty in (y0..y1).step_by(TILE as usize) {
        for tx in (x0..x1).step_by(TILE as usize) {
            tiles.push([tx, ty, (tx + TILE).min(x1), (ty + TILE).min(y1)]);
        }
    }
    let total = (s1 - s0) as u64;
    let pixels = ((x1 - x0) * (y1 - y0)) as u64;
    let bar = if opts.progress == Progress::Bar {
        let b = indicatif::ProgressBar::new(total * pixels);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} rendering [{bar:40}] {percent}% {elapsed_precise} (eta {eta})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let json = opts.progress == Progress::Json;
    let json_done = AtomicU64::new(0);
    let json_last = std::sync::Mutex::new(Instant::now());
    if json {
        json_progress(0, total * pixels, 0, s1 - s0);
    }

    // ---- sample passes over the whole window: an interrupt stops between passes ----
    // Fixed-point sums are associative, so the pass size changes nothing.
    let pass = (s1 - s0).div_ceil(16);
    let t_render = Instant::now();
    // Allocated and zeroed by the workers, not by this thread alone: 32 MB at 512². At 512²,
    // 4 spp, the render took 0.97× the wall time (`docs/design/render-loop.md`).
    let mut acc: Vec<Vec<PixelSums>> = pool.install(|| {
        tiles
            .par_iter()
            .map(|t| vec![PixelSums::default(); ((t[2] - t[0]) * (t[3] - t[1])) as usize])
            .collect()
    });
    let scene_ids = (!opts.mattes.is_empty()).then(|| SceneIds::new(&setup.scene));
    let mut id_acc: Vec<Vec<PixelIds>> = tiles
        .iter()
        .map(|t| match scene_ids {
            Some(_) => vec![PixelIds::default(); ((t[2] - t[0]) * (t[3] - t[1])) as usize],
            None => Vec::new(),
        })
        .collect();
    if opts.light_passes && setup.integrator != IntegratorKind::Path {
        return Err(Error::Usage(format!(
            "the light-path passes ({}) need the path integrator: the {} integrator has no \
             indirect light to split",
            crate::film::LIGHT_PASSES.join(", "),
            setup.integrator.name()
        )));
    }
    let mut pass_acc: Vec<Vec<PassSums>> = tiles
        .iter()
        .map(|t| match opts.light_passes {
            true => vec![PassSums::default(); ((t[2] - t[0]) * (t[3] - t[1])) as usize],
            false => Vec::new(),
        })
        .collect();
    let mut done = s0;
    let mut dropped_samples = 0;
    let mut interrupted = false;
    while done < s1 {
        if done > s0
            && opts
                .interrupt
                .as_ref()
                .is_some_and(|f| f.load(Ordering::Relaxed))
        {
            interrupted = true;
            break;
        }
        let (a, b) = (done, (done + pass).min(s1));
        let layers = !opts.beauty_only;
        dropped_samples += pool.install(|| {
            tiles
                .par_iter()
                .zip(acc.par_iter_mut())
                .zip(id_acc.par_iter_mut())
                .zip(pass_acc.par_iter_mut())
                // One tile per job: rayon's default split leaves a thread runs of tiles that
                // the other cannot steal, and one thread waited ~50 ms at the end of every
                // pass (512², 64 spp: 1.92 of 2 CPUs busy; 1.99 with one tile per job;
                // `docs/design/render-loop.md`).
                .with_max_len(1)
                .map(|(((t, acc), ids), passes)| {
                    let dropped = crate::simd::dispatch(Tile {
                        setup,
                        ctx: &ctx,
                        raygen: &raygen,
                        window: *t,
                        samples: (a, b),
                        layers,
                        acc,
                        ids: scene_ids.as_ref().map(|s| (s, &mut ids[..])),
                        passes: opts.light_passes.then_some(&mut passes[..]),
                    });
                    let work = acc.len() as u64 * (b - a) as u64;
                    bar.inc(work);
                    if json {
                        let d = json_done.fetch_add(work, Ordering::Relaxed) + work;
                        // try_lock: a worker never waits for another's line.
                        if let Ok(mut last) = json_last.try_lock() {
                            if last.elapsed() >= JSON_PROGRESS_INTERVAL {
                                *last = Instant::now();
                                json_progress(d, total * pixels, a - s0, s1 - s0);
                            }
                        }
                    }
                    dropped
                })
                .sum::<u64>()
        });
        done = b;
        if json {
            json_progress(
                json_done.load(Ordering::Relaxed),
                total * pixels,
                done - s0,
                s1 - s0,
            );
        }
    }
    let rays: u64 = pool
        .broadcast(|_| crate::accel::take_ray_count())
        .into_iter()
        .sum();
    bar.finish_and_clear();
    let render_seconds = t_render.elapsed().as_secs_f64();

    let mut film = Film::new(setup.width, setup.height, window);
    film.spp = done - s0;
    film.first_sample = s0;
    if interrupted {
        film.requested_spp = Some(s1 - s0);
    }
    film.provenance = setup.provenance();
    if opts.keep_sums {
        film.sums = vec![PixelSums::default(); film.beauty.len()];
    }
    let fw = film.width();
    if let Some(scene_ids) = &scene_ids {
        for kind in Kind::ALL.into_iter().filter(|k| opts.mattes.contains(k)) {
            let mut pixels = vec![IdCounts::default(); film.beauty.len()];
            for (t, ids) in tiles.iter().zip(&id_acc) {
                let mut k = 0;
                for y in t[1]..t[3] {
                    for x in t[0]..t[2] {
                        let p = &ids[k];
                        let mut c = match kind {
                            Kind::Object => p.object.clone(),
                            Kind::Material => p.material.clone(),
                        };
                        c.rank();
                        pixels[((y - y0) * fw + (x - x0)) as usize] = c;
                        k += 1;
                    }
                }
            }
            film.mattes.push(Matte {
                kind,
                manifest: scene_ids.manifests[&kind].clone(),
                pixels,
            });
        }
    }
    if opts.light_passes {
        film.passes = vec![[[0.0; 3]; 11]; film.beauty.len()];
        if opts.keep_sums {
            film.pass_sums = vec![PassSums::default(); film.beauty.len()];
        }
    }
    for ((t, acc), passes) in tiles.iter().zip(&acc).zip(&pass_acc) {
        let mut k = 0;
        for y in t[1]..t[3] {
            for x in t[0]..t[2] {
                let idx = ((y - y0) * fw + (x - x0)) as usize;
                film.resolve_pixel(idx, &acc[k], film.spp);
                if opts.keep_sums {
                    film.sums[idx] = acc[k];
                }
                if let Some(p) = passes.get(k) {
                    let (light, color) = p.to_f64();
                    film.passes[idx] = crate::film::resolve_passes(light, color, film.spp as f64);
                    if opts.keep_sums {
                        film.pass_sums[idx] = *p;
                    }
                }
                k += 1;
            }
        }
    }
    Ok((
        film,
        RenderStats {
            build_seconds,
            render_seconds,
            rays,
            dropped_samples,
            interrupted,
        },
    ))
}

/// One tile's samples `a..b`, added to its sums: the work the dispatch point runs in the copy
/// compiled for the CPU (`crate::simd`). Returns how many samples were dropped as non-finite.
struct Tile<'a> {
    setup: &'a Setup,
    ctx: &'a Context<'a>,
    raygen: &'a RayGen,
    window: [u32; 4],
    samples: (u32, u32),
    /// Accumulate the first-hit layers too.
    layers: bool,
    acc: &'a mut [PixelSums],
    /// The Cryptomatte tables to count first hits into, when asked for.
    ids: Option<(&'a SceneIds, &'a mut [PixelIds])>,
    /// The light-path pass sums, when asked for.
    passes: Option<&'a mut [PassSums]>,
}

impl crate::simd::Kernel for Tile<'_> {
    type Output = u64;

    /// Always inlined, with the per-ray functions it calls, so that each copy of the dispatch
    /// point holds a whole copy of the render loop.
    #[inline(always)]
    fn run<I: crate::simd::Isa>(self) -> u64 {
        let [x0, y0, x1, y1] = self.window;
        let (a, b) = self.samples;
        let width = self.setup.width as u64;
        let mut dropped = 0;
        let mut k = 0;
        let mut ids = self.ids;
        let mut passes = self.passes;
        for y in y0..y1 {
            for x in x0..x1 {
                let acc = &mut self.acc[k];
                let i = k;
                k += 1;
                let pixel = y as u64 * width + x as u64;
                for s in a..b {
                    let mut sampler =
                        Sampler::with_pattern(pixel, s as u64, self.setup.seed, self.setup.sampler);
                    let pos = Vec2::new(x as f32, y as f32) + sampler.next_2d();
                    let ray = self.raygen.ray(pos);
                    let r = match passes.as_mut() {
                        None => self.ctx.sample::<I>(ray, &mut sampler),
                        Some(p) => {
                            let mut lp = LightPaths::default();
                            let r = self.ctx.sample_light_paths::<I>(ray, &mut sampler, &mut lp);
                            if r.radiance.is_finite() {
                                let v = |v: Vec3| v.to_array();
                                let [d, g, t] = lp.direct.map(v);
                                let [di, gi, ti] = lp.indirect.map(v);
                                p[i].add(
                                    [d, di, g, gi, t, ti, v(lp.emit), v(lp.env)],
                                    lp.color.map(v),
                                );
                            }
                            r
                        }
                    };
                    if r.radiance.is_finite() {
                        acc.add_radiance(r.radiance.to_array());
                    } else {
                        dropped += 1;
                    }
                    acc.add_alpha(r.alpha);
                    if self.layers && r.alpha > 0.0 {
                        acc.add_hit(r.albedo.to_array(), r.normal.to_array(), r.depth);
                    }
                    if let (Some((table, px)), Some(prim)) = (ids.as_mut(), r.prim) {
                        px[i].object.add(table.object(prim), 1);
                        px[i].material.add(table.material(r.material), 1);
                    }
                }
            }
        }
        dropped
    }
}
