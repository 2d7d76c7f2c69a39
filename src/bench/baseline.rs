//! `snell bench --baseline EXE`: another snell executable (typically the previous release) on
//! the render ladder, in the same run as this one, so that "is it faster?" is answered at equal
//! error on the same machine load.
//!
//! For each scene the baseline gets a directory `OUT/baseline/SCENE/` whose `refs/` links this
//! run's reference under the name its bench looks for, so it reuses it instead of rendering its
//! own. Each run is one `EXE bench --only render --scenes SCENE --ladder SPP --runs 1
//! --no-mitsuba --out DIR` (same size, spp, depth, integrator, seed, sampler and threads);
//! the row of its `bench.csv` gives its render seconds, and its image is measured here against
//! the same reference as this snell's.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::ladder::{integrator_name, BenchScene};
use super::memory::PROBE_ENV;
use super::{mkdir, BenchOptions};
use crate::{Error, Result};

/// The baseline executable and where its runs go.
pub struct Baseline {
    pub exe: PathBuf,
    dir: PathBuf,
}

/// The baseline's directory for one scene.
pub struct SceneBaseline<'a> {
    base: &'a Baseline,
    dir: PathBuf,
    /// The renderer name of its rows: `snell-baseline INTEGRATOR`.
    pub renderer: String,
}

/// What one baseline run reported.
pub struct BaselineRun {
    pub seconds: f64,
    pub cpu_seconds: f64,
    pub load_seconds: f64,
    pub rays_per_second: Option<f64>,
    /// The image it rendered.
    pub image: PathBuf,
}

impl Baseline {
    /// The baseline `exe` (it must exist), writing under `dir`.
    pub fn new(exe: &Path, dir: &Path) -> Result<Baseline> {
        let exe = std::fs::canonicalize(exe)
            .map_err(|e| Error::Usage(format!("--baseline {}: {e}", exe.display())))?;
        if !exe.is_file() {
            return Err(Error::Usage(format!(
                "--baseline {}: not an executable file",
                exe.display()
            )));
        }
        Ok(Baseline {
            exe,
            dir: dir.to_path_buf(),
        })
    }

    /// Prepares the baseline's directory for `bs`, with `reference` linked into its `refs/`.
    pub fn for_scene(&self, bs: &BenchScene, reference: &Path) -> Result<SceneBaseline<'_>> {
        let dir = self.dir.join(bs.name);
        let refs = dir.join("refs");
        mkdir(&refs)?;
        let link = refs.join(bs.reference_name());
        let target = std::fs::canonicalize(reference).map_err(|e| Error::io(reference, e))?;
        // A file left by an earlier run (possibly of another reference) goes first.
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&target, &link)
            .or_else(|_| std::fs::copy(&target, &link).map(|_| ()))
            .map_err(|e| Error::io(&link, e))?;
        Ok(SceneBaseline {
            base: self,
            dir,
            renderer: format!("snell-baseline {}", integrator_name(bs.integrator)),
        })
    }
}

impl SceneBaseline<'_> {
    /// One run of the baseline on `bs` at `spp`.
    pub fn render(&self, bs: &BenchScene, spp: u32, opts: &BenchOptions) -> Result<BaselineRun> {
        let integrator = integrator_name(bs.integrator);
        let csv = self.dir.join("bench.csv");
        let image = self
            .dir
            .join("images")
            .join(format!("{}-snell-{integrator}-{spp}spp.exr", bs.name));
        // Neither may be read stale if the child fails before writing them.
        let _ = std::fs::remove_file(&csv);
        let _ = std::fs::remove_file(&image);
        let mut cmd = Command::new(&self.base.exe);
        cmd.args(["bench", "--only", "render", "--no-mitsuba", "--runs", "1"])
            .args(["--scenes", bs.name])
            .args(["--ladder", &spp.to_string()])
            .args(["--ref-spp", &bs.ref_spp.to_string()])
            .args(["--sampler", opts.sampler.name()])
            .arg("--out")
            .arg(&self.dir)
            .env_remove(PROBE_ENV);
        if opts.quick {
            cmd.arg("--quick");
        }
        if let Some(t) = opts.threads {
            cmd.args(["--threads", &t.to_string()]);
        }
        let exe = self.base.exe.display();
        let o = cmd
            .output()
            .map_err(|e| Error::Other(format!("--baseline: cannot start {exe}: {e}")))?;
        if !o.status.success() {
            let err = String::from_utf8_lossy(&o.stderr);
            let last = err.lines().rev().find(|l| !l.trim().is_empty());
            return Err(Error::Other(format!(
                "--baseline {exe} on {} at {spp} spp failed ({}): {}",
                bs.name,
                o.status,
                last.unwrap_or("")
            )));
        }
        let text = std::fs::read_to_string(&csv).map_err(|e| Error::io(&csv, e))?;
        let row =
            csv_row(&text, bs.name, &format!("snell {integrator}"), spp).ok_or_else(|| {
                Error::Other(format!(
                    "{}: no row for snell {integrator} at {spp} spp",
                    csv.display()
                ))
            })?;
        let num = |k: &str| row.get(k).and_then(|v| v.parse::<f64>().ok());
        Ok(BaselineRun {
            seconds: num("seconds").unwrap_or(f64::NAN),
            cpu_seconds: num("cpu_seconds").unwrap_or(f64::NAN),
            load_seconds: num("load_seconds").unwrap_or(f64::NAN),
            rays_per_second: num("rays_per_s"),
            image,
        })
    }
}

/// The row of a `bench.csv` for `scene`, `renderer` and `spp`, as column name → value. By
/// column name, so that a baseline whose CSV has other or more columns still reads.
fn csv_row(
    text: &str,
    scene: &str,
    renderer: &str,
    spp: u32,
) -> Option<std::collections::HashMap<String, String>> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    lines
        .map(|l| {
            header
                .iter()
                .zip(l.split(','))
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect::<std::collections::HashMap<_, _>>()
        })
        .find(|r| {
            r.get("scene").is_some_and(|v| v == scene)
                && r.get("renderer").is_some_and(|v| v == renderer)
                && r.get("spp").is_some_and(|v| *v == spp.to_string())
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_row_by_column_name() {
        let csv = "scene,renderer,spp,seconds,rays_per_s\n\
                   room-path,snell path,4,1.5e-1,\n\
                   room-path,snell path,16,6.0e-1,2.0e6\n";
        let r = csv_row(csv, "room-path", "snell path", 16).expect("row");
        assert_eq!(r["seconds"], "6.0e-1");
        assert_eq!(r["rays_per_s"], "2.0e6");
        assert_eq!(
            csv_row(csv, "room-path", "snell path", 4).expect("row")["rays_per_s"],
            ""
        );
        assert!(csv_row(csv, "room-path", "snell whitted", 4).is_none());
    }
}
