//! The scaling series: the displaced-sphere mesh at 1e3 … 1e7 triangles (1e6 with `--quick`), BVH build and render
//! time in this process, resident memory in a fresh child per size ([`super::memory`]).

use super::memory::{self, MemoryProbe};
use super::probe::probe_args;
use super::stats::median;
use super::{host, scenes, BenchOptions, Config};
use crate::render::{self, IntegratorKind, RenderOptions};
use crate::sampling::Pattern;
use crate::scene::Scene;
use crate::Result;

/// One size of the series (medians over `runs`).
#[derive(Clone, Debug)]
pub struct ScalingResult {
    pub triangles: usize,
    pub build_seconds: f64,
    pub render_seconds: f64,
    /// The child's memory probe, unless it failed.
    pub mem: Option<MemoryProbe>,
}

impl ScalingResult {
    /// Resident bytes per triangle: steady, peak, after `malloc_trim`, and accounted by the
    /// arrays; NaN without a memory probe.
    pub fn per_triangle(&self) -> (f64, f64, f64, f64) {
        self.mem
            .map_or((f64::NAN, f64::NAN, f64::NAN, f64::NAN), |m| {
                (
                    m.steady_per_tri(),
                    m.peak_per_tri(),
                    m.trimmed_per_tri(),
                    m.accounted_per_tri(),
                )
            })
    }
}

/// Renders every size of the series and probes its memory; `heavy` is the largest size, made
/// once for the whole bench.
pub fn bench_scaling(
    cfg: &Config,
    opts: &BenchOptions,
    heavy: &Scene,
) -> Result<Vec<ScalingResult>> {
    let exe = host::current_exe()?;
    let args = probe_args(opts);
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
        let triangles = scene.triangle_count();
        let (build_seconds, render_seconds) = timed_renders(scene, cfg, opts)?;
        let mem = match memory::measure(&exe, &args, n, opts.threads) {
            Ok(m) => Some(m),
            Err(e) => {
                eprintln!("  memory probe for {n}: {e}");
                None
            }
        };
        let r = ScalingResult {
            triangles,
            build_seconds,
            render_seconds,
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

/// The medians of BVH build and render seconds over the runs of `scene` at the series' size
/// and spp (path, depth 8, beauty only).
pub(super) fn timed_renders(scene: Scene, cfg: &Config, opts: &BenchOptions) -> Result<(f64, f64)> {
    let setup = scenes::square_setup(
        scene,
        (cfg.scaling_size, cfg.scaling_spp),
        (IntegratorKind::Path, 8),
        0,
        Pattern::default(),
    )?;
    let (mut bt, mut rt) = (Vec::new(), Vec::new());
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
    Ok((median(&bt), median(&rt)))
}
