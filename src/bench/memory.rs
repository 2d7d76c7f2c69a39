//! Resident memory, measured: a fresh child process (this executable, with
//! `SNELL_BENCH_PROBE` set) builds the displaced-sphere scene and its BVH and reports its
//! resident set from `/proc/self/status` before, at the peak of, and after each phase.

use std::path::Path;
use std::time::Instant;

use crate::accel::Accel;
use crate::{Error, Result};

/// The environment variable that turns a `run` into a memory probe.
pub const PROBE_ENV: &str = "SNELL_BENCH_PROBE";

/// What one probe measured (bytes unless stated).
#[derive(Clone, Copy, Debug, Default)]
pub struct MemoryProbe {
    pub triangles: usize,
    /// Resident set before the scene exists.
    pub rss_base: u64,
    /// Peak resident set while making the scene (SceneBuilder, as loaders use it).
    pub hwm_load: u64,
    /// Resident set with the scene alone.
    pub rss_scene: u64,
    /// Peak resident set while building the BVH (the peak of the whole probe).
    pub hwm_build: u64,
    /// Resident set holding scene + BVH, after the build's temporaries are gone.
    pub rss_steady: u64,
    /// Resident set after `malloc_trim(0)` (glibc): what is left once the allocator returns
    /// freed pages; the gap to `rss_steady` is memory freed but kept by the allocator.
    pub rss_trimmed: u64,
    /// Bytes the scene's arrays and the Accel account for.
    pub accounted_scene: u64,
    pub accounted_accel: u64,
    pub build_seconds: f64,
}

impl MemoryProbe {
    /// Steady resident bytes per triangle for scene + BVH.
    pub fn steady_per_tri(&self) -> f64 {
        self.rss_steady.saturating_sub(self.rss_base) as f64 / self.triangles.max(1) as f64
    }
    /// Resident bytes per triangle after `malloc_trim`.
    pub fn trimmed_per_tri(&self) -> f64 {
        self.rss_trimmed.saturating_sub(self.rss_base) as f64 / self.triangles.max(1) as f64
    }
    /// Bytes per triangle of the scene's arrays and the Accel.
    pub fn accounted_per_tri(&self) -> f64 {
        (self.accounted_scene + self.accounted_accel) as f64 / self.triangles.max(1) as f64
    }
    /// Peak resident bytes per triangle over load and build.
    pub fn peak_per_tri(&self) -> f64 {
        self.hwm_load
            .max(self.hwm_build)
            .saturating_sub(self.rss_base) as f64
            / self.triangles.max(1) as f64
    }
}

/// `VmRSS` and `VmHWM` of this process in bytes (`/proc/self/status`). Not `getrusage`: it has
/// no current resident set, and Linux starts a child's `ru_maxrss` at its parent's peak, which
/// the `clear_refs` reset cannot lower (a 1000-triangle probe under a 600 MB parent: 643 MB).
pub fn rss_hwm() -> (u64, u64) {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        s.lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<u64>().ok())
            .map(|kb| kb * 1024)
            .unwrap_or(0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// Asks glibc to return freed heap pages to the system (no-op elsewhere).
fn trim() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: glibc's malloc_trim only releases free memory; it takes no pointers.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// Resets the peak (`VmHWM`) to the current resident set (Linux `clear_refs` value 5).
fn reset_hwm() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

fn scene_bytes(s: &crate::scene::Scene) -> u64 {
    s.meshes
        .iter()
        .map(|m| {
            (m.positions.len() * 12 + m.normals.len() * 12 + m.uvs.len() * 8 + m.indices.len() * 12)
                as u64
        })
        .sum()
}

/// The child side: measures the mesh scene of about `n` triangles and prints one line
/// `probe k=v ...` on stdout.
pub fn probe_main(spec: &str) -> Result<()> {
    let n: usize = spec
        .trim()
        .parse()
        .map_err(|_| Error::Usage(format!("{PROBE_ENV}={spec}: expected a triangle count")))?;
    // Let rayon's pool exist before the baseline, as it does in a render.
    rayon::broadcast(|_| ());
    let (rss_base, _) = rss_hwm();
    reset_hwm();
    let scene = super::scenes::mesh_scene(n)?;
    let (rss_scene, hwm_load) = rss_hwm();
    reset_hwm();
    let t = Instant::now();
    let accel = Accel::build(&scene);
    let build_seconds = t.elapsed().as_secs_f64();
    let (rss_steady, hwm_build) = rss_hwm();
    trim();
    let (rss_trimmed, _) = rss_hwm();
    let p = MemoryProbe {
        triangles: scene.triangle_count(),
        rss_base,
        hwm_load,
        rss_scene,
        hwm_build,
        rss_steady,
        rss_trimmed,
        accounted_scene: scene_bytes(&scene),
        accounted_accel: accel.memory_bytes() as u64,
        build_seconds,
    };
    println!(
        "probe triangles={} rss_base={} hwm_load={} rss_scene={} hwm_build={} rss_steady={} \
         rss_trimmed={} accounted_scene={} accounted_accel={} build_seconds={}",
        p.triangles,
        p.rss_base,
        p.hwm_load,
        p.rss_scene,
        p.hwm_build,
        p.rss_steady,
        p.rss_trimmed,
        p.accounted_scene,
        p.accounted_accel,
        p.build_seconds
    );
    drop(accel);
    Ok(())
}

/// The parent side: runs `exe args…` with the probe variable set and parses its line.
pub fn measure(
    exe: &Path,
    args: &[String],
    n: usize,
    threads: Option<usize>,
) -> Result<MemoryProbe> {
    let mut p = MemoryProbe::default();
    for (k, v) in super::probe::run_child(exe, args, &n.to_string(), threads, None, "probe")? {
        let u = || v.parse::<u64>().unwrap_or(0);
        match k.as_str() {
            "triangles" => p.triangles = u() as usize,
            "rss_base" => p.rss_base = u(),
            "hwm_load" => p.hwm_load = u(),
            "rss_scene" => p.rss_scene = u(),
            "hwm_build" => p.hwm_build = u(),
            "rss_steady" => p.rss_steady = u(),
            "rss_trimmed" => p.rss_trimmed = u(),
            "accounted_scene" => p.accounted_scene = u(),
            "accounted_accel" => p.accounted_accel = u(),
            "build_seconds" => p.build_seconds = v.parse().unwrap_or(f64::NAN),
            _ => {}
        }
    }
    Ok(p)
}
