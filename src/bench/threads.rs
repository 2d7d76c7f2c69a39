//! Thread scaling: every render-ladder scene at one spp on one worker thread and on all of
//! them (or `--threads`), the two alternating, at least [`MIN_RUNS`] times, as samples per
//! second of the render alone (load and BVH build excluded: they are timed elsewhere). The
//! speed-up is the median of the ratios of each pair of neighbouring runs, which share the
//! host's state: this machine's speed drifts by more than the gap to a perfect speed-up
//! (`docs/design/thread-scaling.md`).

use super::ladder::{integrator_name, BenchScene};
use super::stats::median;
use super::{BenchOptions, Config};
use crate::render::{self, RenderOptions};
use crate::Result;

/// Pairs of runs at the least, whatever `--runs` says.
pub const MIN_RUNS: u32 = 5;

/// One scene's samples per second on one thread and on `threads`.
#[derive(Clone, Debug)]
pub struct ThreadsResult {
    pub scene: &'static str,
    pub integrator: &'static str,
    pub size: u32,
    pub spp: u32,
    pub threads: usize,
    /// Median samples per second on one thread.
    pub one: f64,
    /// Median samples per second on `threads`.
    pub many: f64,
    /// `threads`' samples per second over one thread's in each pair of runs.
    pub ratios: Vec<f64>,
}

impl ThreadsResult {
    /// The median of [`Self::ratios`].
    pub fn speedup(&self) -> f64 {
        median(&self.ratios)
    }
}

/// Renders each of `scenes` at `cfg.threads_spp` on 1 and on all threads; empty when this
/// machine (or `--threads`) gives one thread only.
pub fn bench_threads(
    cfg: &Config,
    opts: &BenchOptions,
    scenes: &[BenchScene],
) -> Result<Vec<ThreadsResult>> {
    let threads = opts.threads.unwrap_or_else(rayon::current_num_threads);
    eprintln!(
        "\nthread scaling: 1 against {threads} threads, {} spp",
        cfg.threads_spp
    );
    if threads < 2 {
        eprintln!("  one thread only: nothing to compare");
        return Ok(Vec::new());
    }
    let mut out = Vec::new();
    for bs in scenes {
        let setup = bs.setup(cfg.threads_spp, 0, opts.sampler)?;
        let samples = (bs.size as f64).powi(2) * cfg.threads_spp as f64;
        let (mut one, mut many) = (Vec::new(), Vec::new());
        for _ in 0..cfg.runs.max(MIN_RUNS) {
            for (n, v) in [(1, &mut one), (threads, &mut many)] {
                let (_, stats) = render::render(
                    &setup,
                    &RenderOptions {
                        threads: Some(n),
                        beauty_only: true,
                        ..Default::default()
                    },
                )?;
                v.push(samples / stats.render_seconds.max(1e-12));
            }
        }
        let r = ThreadsResult {
            scene: bs.name,
            integrator: integrator_name(bs.integrator),
            size: bs.size,
            spp: cfg.threads_spp,
            threads,
            one: median(&one),
            many: median(&many),
            ratios: one.iter().zip(&many).map(|(a, b)| b / a).collect(),
        };
        eprintln!(
            "  {:<14} {:>7.3} → {:>7.3} M samples/s ({:.2}×)",
            r.scene,
            r.one / 1e6,
            r.many / 1e6,
            r.speedup()
        );
        out.push(r);
    }
    Ok(out)
}
