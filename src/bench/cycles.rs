//! Running Cycles for the bench: finding a Python that imports `bpy` (Blender 5 as a module),
//! turning a bench scene into a `.blend` (snell's glTF export, `crate::export::gltf`, imported
//! by Blender's stock importer with the reference settings of `docs/blender.md`) and timed
//! renders of it through `scripts/cycles_render.py` (embedded with `models/blender_common.py`
//! and written next to the exports, so the bench runs from any directory).

use std::path::{Path, PathBuf};
use std::process::Command;

use super::mitsuba::{timed_script, MiRun};
use crate::render::Setup;
use crate::{Error, Result};

const RENDER_SCRIPT: &str = include_str!("../../scripts/cycles_render.py");
const COMMON_SCRIPT: &str = include_str!("../../models/blender_common.py");
const INTERIOR_SCRIPT: &str = include_str!("../../scripts/interior_scene.py");

/// A usable Blender.
#[derive(Clone, Debug)]
pub struct Cycles {
    pub python: PathBuf,
    pub version: String,
    pub script: PathBuf,
    /// `scripts/interior_scene.py`, the interior's generator.
    pub interior_script: PathBuf,
}

/// Finds `bpy` (explicit interpreter first, then `SNELL_BPY_PYTHON`, the repository's
/// `.venv-bpy`, `python3`) and writes the scripts into `dir`. `Ok(Err(why))` when there is none.
pub fn detect(explicit: Option<&Path>, dir: &Path) -> Result<std::result::Result<Cycles, String>> {
    let mut candidates = Vec::new();
    if let Some(p) = explicit {
        candidates.push(p.to_path_buf());
    } else {
        if let Some(p) = std::env::var_os("SNELL_BPY_PYTHON").filter(|p| !p.is_empty()) {
            candidates.push(PathBuf::from(p));
        }
        candidates.push(Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv-bpy/bin/python"));
        candidates.push(PathBuf::from(".venv-bpy/bin/python"));
        candidates.push(PathBuf::from("python3"));
    }
    let mut tried = Vec::new();
    for py in candidates {
        let out = Command::new(&py)
            .args(["-c", "import bpy; print(bpy.app.version_string)"])
            .output();
        match out {
            Ok(o) if o.status.success() => {
                std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
                let script = dir.join("cycles_render.py");
                std::fs::write(&script, RENDER_SCRIPT).map_err(|e| Error::io(&script, e))?;
                let common = dir.join("blender_common.py");
                std::fs::write(&common, COMMON_SCRIPT).map_err(|e| Error::io(&common, e))?;
                let interior_script = dir.join("interior_scene.py");
                std::fs::write(&interior_script, INTERIOR_SCRIPT)
                    .map_err(|e| Error::io(&interior_script, e))?;
                let version = String::from_utf8_lossy(&o.stdout);
                return Ok(Ok(Cycles {
                    python: py,
                    version: version.lines().last().unwrap_or("").trim().to_string(),
                    script,
                    interior_script,
                }));
            }
            _ => tried.push(py.display().to_string()),
        }
    }
    Ok(Err(format!(
        "no Python that imports bpy (tried {}); pass --bpy-python or set SNELL_BPY_PYTHON \
         (`bash scripts/test.sh` installs it into .venv-bpy)",
        tried.join(", ")
    )))
}

impl Cycles {
    /// Writes `setup` as glTF into `dir` and makes `dir/scene.blend` of it: a square image of
    /// `setup.width` pixels, `max_depth` bounces. Returns the `.blend`.
    pub fn prepare(&self, setup: &Setup, max_depth: u32, dir: &Path) -> Result<PathBuf> {
        let gltf = crate::export::gltf::export(setup, dir)?;
        let blend = dir.join("scene.blend");
        let mut cmd = Command::new(&self.python);
        cmd.arg(&self.script)
            .arg("prepare")
            .arg(&gltf)
            .arg(&blend)
            .args(["--size", &setup.width.to_string()])
            .args(["--depth", &max_depth.to_string()]);
        timed_script(cmd, &format!("cycles_render.py prepare {}", gltf.display()))?;
        Ok(blend)
    }

    /// Makes the bench's interior in `dir` (`scripts/interior_scene.py`: `scene.blend`,
    /// `scene.gltf`, `world.json`): lit by `sky`, a square image of `size` pixels, `max_depth`
    /// bounces.
    pub fn make_interior(&self, dir: &Path, sky: &Path, size: u32, max_depth: u32) -> Result<()> {
        let mut cmd = Command::new(&self.python);
        cmd.arg(&self.interior_script)
            .arg(dir)
            .arg("--sky")
            .arg(sky)
            .args(["--size", &size.to_string()])
            .args(["--depth", &max_depth.to_string()]);
        timed_script(cmd, "interior_scene.py")?;
        Ok(())
    }

    /// Renders `blend` at `spp` into `out` on `threads` (all when `None`).
    pub fn render(
        &self,
        blend: &Path,
        out: &Path,
        spp: u32,
        threads: Option<usize>,
    ) -> Result<MiRun> {
        let mut cmd = Command::new(&self.python);
        cmd.arg(&self.script)
            .arg("render")
            .arg(blend)
            .arg(out)
            .args(["--spp", &spp.to_string()]);
        if let Some(t) = threads {
            cmd.args(["--threads", &t.to_string()]);
        }
        timed_script(cmd, "cycles_render.py render")
    }
}
