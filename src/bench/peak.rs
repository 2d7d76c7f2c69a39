//! Whole-process peak resident memory of one render of a ladder scene, measured in a fresh
//! child (`SNELL_BENCH_PROBE=peak:…`) as Mitsuba's script measures its own: making or loading
//! the scene, building the BVH, rendering at the ladder's first rung, all in one process whose
//! `VmHWM` is then read. A child, because the bench process holds the other scenes, references
//! and images.

use std::path::Path;

use super::ladder::{integrator_name, BenchScene};
use super::memory::rss_hwm;
use super::probe::run_child;
use super::scenes;
use crate::render::{self, IntegratorKind, RenderOptions};
use crate::sampling::Pattern;
use crate::{Error, Result};

/// Child side: `SCENE:SIZE:SPP:DEPTH:INTEGRATOR:TRIANGLES:DIR` (the product shot writes its
/// files into `DIR`, the interior is read from it); prints `peak bytes=…`.
pub fn probe_main(spec: &str) -> Result<()> {
    let bad = || {
        Error::Usage(format!(
            "peak probe {spec}: expected SCENE:SIZE:SPP:DEPTH:INTEGRATOR:TRIANGLES:DIR"
        ))
    };
    let mut it = spec.splitn(7, ':');
    let mut field = || it.next().ok_or_else(bad);
    let name = field()?;
    let mut num = || field()?.parse::<u32>().map_err(|_| bad());
    let (size, spp, depth) = (num()?, num()?, num()?);
    let integrator = match field()? {
        "whitted" => IntegratorKind::Whitted,
        "path" => IntegratorKind::Path,
        _ => return Err(bad()),
    };
    let tris = field()?.parse::<usize>().map_err(|_| bad())?;
    let dir = Path::new(field()?);
    let scene = scenes::by_name(name, tris, dir)?;
    let setup = scenes::square_setup(
        scene,
        (size, spp),
        (integrator, depth),
        0,
        Pattern::default(),
    )?;
    render::render(
        &setup,
        &RenderOptions {
            beauty_only: true,
            ..Default::default()
        },
    )?;
    println!("peak bytes={}", rss_hwm().1);
    Ok(())
}

/// Parent side: the peak of a child rendering `bs` at `spp` (`tris` triangles for the
/// generated meshes, files under `dir`).
pub fn measure(
    exe: &Path,
    args: &[String],
    bs: &BenchScene,
    (spp, tris): (u32, usize),
    dir: &Path,
    threads: Option<usize>,
) -> Result<f64> {
    let spec = format!(
        "peak:{}:{}:{spp}:{}:{}:{tris}:{}",
        bs.name,
        bs.size,
        bs.max_depth,
        integrator_name(bs.integrator),
        dir.display()
    );
    let kv = run_child(exe, args, &spec, threads, None, "peak")?;
    kv.iter()
        .find(|(k, _)| k == "bytes")
        .and_then(|(_, v)| v.parse::<f64>().ok())
        .ok_or_else(|| Error::Other(format!("peak probe {spec}: no bytes=")))
}
