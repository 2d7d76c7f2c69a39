//! Thread scaling: every render-ladder scene at one spp on one worker thread and on all of
//! them (or `--threads`), the two alternating, at least [`MIN_RUNS`] times, as samples per
//! second of the render alone (load and BVH build excluded: they are timed elsewhere). The
//! speed-up is the median of the ratios of each pair of neighbouring runs, which share the
//! host's state: this machine's speed drifts by more than the gap to a perfect speed-up
//! (`docs/design/thread-scaling.md`). A loop that touches only registers runs beside them, paired
//! the same way: what the host gives that many threads of pure arithmetic in the same minutes.

use super::ladder::{integrator_name, BenchScene};
use super::stats::median;
use super::{BenchOptions, Config};
use crate::render::{self, RenderOptions};
use crate::Result;

/// Pairs of runs at the least, whatever `--runs` says.
pub const MIN_RUNS: u32 = 5;

/// The name of the register-only loop's row.
pub const CEILING: &str = "register-only loop";

/// Iterations of the register-only loop per thread: 0.57 s on the bench host (348 M per s), as
/// long as the scenes' renders (`docs/design/thread-scaling.md`).
const CEILING_ITERATIONS: u64 = 200_000_000;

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
    let mut out = vec![ceiling(threads, cfg.runs.max(MIN_RUNS))];
    report(&out[0]);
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
        report(&r);
        out.push(r);
    }
    Ok(out)
}

fn report(r: &ThreadsResult) {
    eprintln!(
        "  {:<18} {:>7.3} → {:>7.3} M per s ({:.2}×)",
        r.scene,
        r.one / 1e6,
        r.many / 1e6,
        r.speedup()
    );
}

/// The register-only loop on 1 and on `threads` threads, alternating `pairs` times: each thread
/// runs [`CEILING_ITERATIONS`] of a xorshift and two dependent multiply–adds, so nothing but
/// the cores' own speed (their clocks, and what else the host runs on them) sets the ratio.
/// Counted in iterations per second; written by hand, as the C loop of the design note.
fn ceiling(threads: usize, pairs: u32) -> ThreadsResult {
    let run = |n: usize| {
        let t = std::time::Instant::now();
        std::thread::scope(|s| {
            for k in 0..n {
                s.spawn(move || spin(k as u64 + 1, CEILING_ITERATIONS));
            }
        });
        (n as u64 * CEILING_ITERATIONS) as f64 / t.elapsed().as_secs_f64().max(1e-12)
    };
    let (mut one, mut many) = (Vec::new(), Vec::new());
    for _ in 0..pairs {
        one.push(run(1));
        many.push(run(threads));
    }
    ThreadsResult {
        scene: CEILING,
        integrator: "host",
        size: 0,
        spp: 0,
        threads,
        one: median(&one),
        many: median(&many),
        ratios: one.iter().zip(&many).map(|(a, b)| b / a).collect(),
    }
}

/// `iterations` steps of arithmetic on registers alone (each depends on the one before, so
/// the compiler can neither vectorise nor drop it).
fn spin(seed: u64, iterations: u64) -> f64 {
    let (mut x, mut a, mut d, mut b) = (seed | 1, 1.0f64, 1.0f64, 1.000_000_1f64);
    for _ in 0..iterations {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        a = a * b + 1e-9;
        d = d * 0.999_999_9 + 1e-9;
        b += (x & 1) as f64 * 1e-12;
    }
    std::hint::black_box(a + d + x as f64)
}
