//! The environment-map part of the summary: load time and resident memory of a large map,
//! and its target (no more than its float32 RGB texels plus its sampling tables, loaded in a
//! few seconds).

use std::fmt::Write as _;

use super::Summary;
use crate::bench::Results;

/// Loading in "a few seconds": the bound the target holds the load and the tables to.
const LOAD_SECONDS: f64 = 5.0;

pub(super) fn section(s: &mut Summary, res: &Results) {
    let Some(p) = res.env else {
        return;
    };
    let mb = |b: u64| b as f64 / 1e6;
    let texels = p.width as f64 * p.height as f64;
    let _ = writeln!(
        s.md,
        "\n## Environment map\n\n\
         A {}×{} EXR ({:.0} MB on disk, ZIP), loaded by `EnvMap::load` and given its sampling \
         tables (`light::EnvSampler`) in a fresh child process; resident memory from \
         `/proc/self/status` above the process's baseline.\n\n\
         | load | tables | peak | steady | texels (float32 RGB) | tables |\n|---:|---:|---:|---:|---:|---:|\n\
         | {:.2} s | {:.2} s | {:.0} MB ({:.1} B/texel) | {:.0} MB ({:.1} B/texel) | {:.0} MB | {:.0} MB |",
        p.width,
        p.height,
        mb(p.file_bytes),
        p.load_seconds,
        p.table_seconds,
        mb(p.peak()),
        p.peak() as f64 / texels,
        mb(p.steady()),
        p.steady() as f64 / texels,
        mb(p.texel_bytes),
        mb(p.table_bytes),
    );
    // Pages are counted in 4 KiB units and the allocator keeps a little: 1 % slack.
    let fits = p.peak() as f64 <= 1.01 * p.allowed() as f64;
    let fast = p.load_seconds + p.table_seconds <= LOAD_SECONDS;
    s.target(
        format!(
            "{}×{} environment map: peak memory ≤ texels + tables, ready in ≤ {LOAD_SECONDS} s",
            p.width, p.height
        ),
        Some(fits && fast),
        format!(
            "peak {:.0} MB vs {:.0} MB of texels + tables (with 1 % for page rounding: {:.0} MB); {:.2} s",
            mb(p.peak()),
            mb(p.allowed()),
            mb(p.allowed()) * 1.01,
            p.load_seconds + p.table_seconds
        ),
    );
}
