//! The instancing series: the forest's tree (`scenes::forest_scene`) placed 1 … 100 000 times
//! (10 000 with `--quick`): load and BVH build time, render time and the bytes the scene and
//! the acceleration structure hold, against the instance count.

use std::path::Path;
use std::time::Instant;

use super::scaling::timed_renders;
use super::{scenes, BenchOptions, Config};
use crate::accel::Accel;
use crate::Result;

/// One count of the series (medians over `runs`).
#[derive(Clone, Debug)]
pub struct InstancingResult {
    /// Trees: each is two instances, its crown and its trunk.
    pub trees: usize,
    /// Triangles as the camera sees them.
    pub seen_triangles: usize,
    /// Triangles stored (each shared mesh once, plus the ground).
    pub stored_triangles: usize,
    /// Making the scene: generation and the builder's placement.
    pub load_seconds: f64,
    pub build_seconds: f64,
    pub render_seconds: f64,
    /// `Accel::memory_bytes`: both levels of the BVH and their slot data.
    pub accel_bytes: usize,
}

/// Renders the forest at every count of `cfg.instances` with trees of `cfg.instance_tris`.
pub fn bench_instancing(
    cfg: &Config,
    opts: &BenchOptions,
    dir: &Path,
) -> Result<Vec<InstancingResult>> {
    eprintln!(
        "instancing: trees of {} triangles, {}×{} path depth 8, {} spp",
        cfg.instance_tris, cfg.scaling_size, cfg.scaling_size, cfg.scaling_spp
    );
    let mut out = Vec::new();
    for &trees in &cfg.instances {
        let t = Instant::now();
        let scene = scenes::forest_scene(cfg.instance_tris, trees, dir)?;
        let load_seconds = t.elapsed().as_secs_f64();
        let accel_bytes = Accel::build(&scene).memory_bytes();
        let (seen_triangles, stored_triangles) =
            (scene.seen_triangle_count(), scene.triangle_count());
        let (build_seconds, render_seconds) = timed_renders(scene, cfg, opts)?;
        let r = InstancingResult {
            trees,
            seen_triangles,
            stored_triangles,
            load_seconds,
            build_seconds,
            render_seconds,
            accel_bytes,
        };
        eprintln!(
            "  {:>6} trees ({:>13} triangles seen, {} stored): load {:.3} s, build {:.3} s, \
             render {:.3} s, BVH {:.1} MiB",
            r.trees,
            r.seen_triangles,
            r.stored_triangles,
            r.load_seconds,
            r.build_seconds,
            r.render_seconds,
            r.accel_bytes as f64 / (1024.0 * 1024.0)
        );
        out.push(r);
    }
    Ok(out)
}
