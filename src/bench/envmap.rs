//! The environment map's cost: a fresh child process (this executable, with
//! `SNELL_BENCH_PROBE=env:FILE`) loads an equirectangular EXR (8192 × 4096 in a full run) and
//! builds its sampling tables, and reports its resident set before, at the peak of, and after
//! each step, with the time each took. The parent writes the map first (a sky with a small
//! hot spot, ZIP-compressed as Blender writes EXRs), outside the measurement.

use std::path::Path;
use std::time::Instant;

use super::memory::rss_hwm;
use crate::light::EnvSampler;
use crate::scene::{EnvMap, Environment};
use crate::{Error, Result};

/// What one probe measured (bytes unless stated).
#[derive(Clone, Copy, Debug, Default)]
pub struct EnvProbe {
    pub width: u32,
    pub height: u32,
    pub file_bytes: u64,
    /// Resident set before the map exists.
    pub rss_base: u64,
    /// Peak resident set while loading, and the resident set after.
    pub hwm_load: u64,
    pub rss_loaded: u64,
    /// Peak resident set while building the tables, and the resident set after.
    pub hwm_tables: u64,
    pub rss_steady: u64,
    /// Bytes of the texels (float32 RGB) and of the tables.
    pub texel_bytes: u64,
    pub table_bytes: u64,
    pub load_seconds: f64,
    pub table_seconds: f64,
}

impl EnvProbe {
    /// The texels' and the tables' bytes: what the map may cost.
    pub fn allowed(&self) -> u64 {
        self.texel_bytes + self.table_bytes
    }
    /// The highest resident set above the baseline, over load and table build.
    pub fn peak(&self) -> u64 {
        self.hwm_load
            .max(self.hwm_tables)
            .saturating_sub(self.rss_base)
    }
    /// Resident set above the baseline once both are done.
    pub fn steady(&self) -> u64 {
        self.rss_steady.saturating_sub(self.rss_base)
    }
}

/// Writes the probe's map: `w` × `w/2`, a vertical gradient with a small hot spot.
pub fn write_map(path: &Path, w: usize) -> Result<()> {
    let h = w / 2;
    exr::prelude::write_rgb_file(path, w, h, |x, y| {
        let v = 0.2 + y as f32 / h as f32;
        let hot = (x * 7 / w == 3 && y * 9 / h == 2) as u8 as f32 * 500.0;
        (v + hot, v + hot, 0.8 * v + hot)
    })
    .map_err(|e| Error::Other(format!("writing {}: {e}", path.display())))
}

/// Resets the peak (`VmHWM`) to the current resident set (Linux `clear_refs` value 5).
fn reset_hwm() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// The child side: loads `file`, builds its tables, prints one line `env k=v ...`.
pub fn probe_main(file: &str) -> Result<()> {
    let path = Path::new(file);
    let file_bytes = std::fs::metadata(path)
        .map_err(|e| Error::io(path, e))?
        .len();
    // Let rayon's pool exist before the baseline: the EXR decoder uses it.
    rayon::broadcast(|_| ());
    let (rss_base, _) = rss_hwm();
    reset_hwm();
    let t = Instant::now();
    let map = EnvMap::load(path, 1.0, 0.0)?;
    let load_seconds = t.elapsed().as_secs_f64();
    let (rss_loaded, hwm_load) = rss_hwm();
    let (width, height) = (map.width, map.height);
    let texel_bytes = (map.texels.len() * std::mem::size_of_val(&map.texels[0])) as u64;
    let env = Environment::Map(std::sync::Arc::new(map));
    reset_hwm();
    let t = Instant::now();
    let sampler = EnvSampler::new(&env);
    let table_seconds = t.elapsed().as_secs_f64();
    let (rss_steady, hwm_tables) = rss_hwm();
    println!(
        "env width={width} height={height} file_bytes={file_bytes} rss_base={rss_base} \
         hwm_load={hwm_load} rss_loaded={rss_loaded} hwm_tables={hwm_tables} \
         rss_steady={rss_steady} texel_bytes={texel_bytes} table_bytes={} \
         load_seconds={load_seconds} table_seconds={table_seconds}",
        sampler.memory_bytes()
    );
    Ok(())
}

/// The parent side: runs `exe args…` on `file` with the probe variable set and parses its line.
pub fn measure(exe: &Path, args: &[String], file: &Path) -> Result<EnvProbe> {
    let spec = format!("env:{}", file.display());
    let mut p = EnvProbe::default();
    for (k, v) in super::probe::run_child(exe, args, &spec, None, None, "env")? {
        let u = || v.parse::<u64>().unwrap_or(0);
        let f = || v.parse::<f64>().unwrap_or(f64::NAN);
        match k.as_str() {
            "width" => p.width = u() as u32,
            "height" => p.height = u() as u32,
            "file_bytes" => p.file_bytes = u(),
            "rss_base" => p.rss_base = u(),
            "hwm_load" => p.hwm_load = u(),
            "rss_loaded" => p.rss_loaded = u(),
            "hwm_tables" => p.hwm_tables = u(),
            "rss_steady" => p.rss_steady = u(),
            "texel_bytes" => p.texel_bytes = u(),
            "table_bytes" => p.table_bytes = u(),
            "load_seconds" => p.load_seconds = f(),
            "table_seconds" => p.table_seconds = f(),
            _ => {}
        }
    }
    Ok(p)
}
