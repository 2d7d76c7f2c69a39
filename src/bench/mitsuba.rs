//! Running Mitsuba 3 for the bench: finding a Python that imports `mitsuba`, the variants that
//! work here, and timed renders of `snell export-mitsuba` output through
//! `scripts/mitsuba_render.py` (embedded in the binary and written next to the exports, so the
//! bench runs from any directory).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::{Error, Result};

const RENDER_SCRIPT: &str = include_str!("../../scripts/mitsuba_render.py");
const WHITTED_SCRIPT: &str = include_str!("../../scripts/snell_whitted.py");

/// Where Debian's `libllvm19` puts the library Dr.Jit's LLVM backend needs.
const LLVM_CANDIDATES: &[&str] = &[
    "/usr/lib/x86_64-linux-gnu/libLLVM-19.so",
    "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1",
    "/usr/lib/llvm-19/lib/libLLVM-19.so",
    "/usr/lib/llvm-19/lib/libLLVM.so.1",
];

/// A usable Mitsuba installation.
#[derive(Clone, Debug)]
pub struct Mitsuba {
    pub python: PathBuf,
    pub version: String,
    pub script: PathBuf,
    /// Variants that rendered a trial image, e.g. `scalar_rgb`, `llvm_ad_rgb`.
    pub variants: Vec<String>,
    /// `DRJIT_LIBLLVM_PATH` for the LLVM variants.
    pub libllvm: Option<PathBuf>,
    /// Why a variant is missing (for the summary).
    pub notes: Vec<String>,
}

/// What a bench script (Mitsuba's or Cycles') reported for one render.
#[derive(Clone, Copy, Debug)]
pub struct MiRun {
    pub load_seconds: f64,
    pub render_seconds: f64,
    /// CPU seconds of the render, all threads (`time.process_time()`).
    pub render_cpu_seconds: f64,
    /// Whole subprocess (Python start, imports, load, render, write).
    pub wall_seconds: f64,
    /// The subprocess's peak resident set (`VmHWM`), if the script could read it.
    pub peak_bytes: Option<f64>,
}

fn candidates(explicit: Option<&Path>) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Some(p) = explicit {
        v.push(p.to_path_buf());
        return v;
    }
    if let Some(p) = std::env::var_os("SNELL_MITSUBA_PYTHON").filter(|p| !p.is_empty()) {
        v.push(PathBuf::from(p));
    }
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    v.push(repo.join(".venv/bin/python"));
    v.push(PathBuf::from(".venv/bin/python"));
    v.push(PathBuf::from("python3"));
    v
}

/// Finds Mitsuba (explicit interpreter first, then `SNELL_MITSUBA_PYTHON`, the repository's
/// `.venv`, `python3`) and checks which variants render. Writes the scripts into `dir`.
/// `Ok(None)` with a reason when there is no Mitsuba.
pub fn detect(explicit: Option<&Path>, dir: &Path) -> Result<std::result::Result<Mitsuba, String>> {
    let mut tried = Vec::new();
    let mut found = None;
    for py in candidates(explicit) {
        let out = Command::new(&py)
            .args(["-c", "import mitsuba, numpy; print(mitsuba.__version__)"])
            .output();
        match out {
            Ok(o) if o.status.success() => {
                found = Some((py, String::from_utf8_lossy(&o.stdout).trim().to_string()));
                break;
            }
            _ => tried.push(py.display().to_string()),
        }
    }
    let Some((python, version)) = found else {
        return Ok(Err(format!(
            "no Python that imports mitsuba and numpy (tried {}); pass --mitsuba-python or set \
             SNELL_MITSUBA_PYTHON",
            tried.join(", ")
        )));
    };
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let script = dir.join("mitsuba_render.py");
    std::fs::write(&script, RENDER_SCRIPT).map_err(|e| Error::io(&script, e))?;
    let w = dir.join("snell_whitted.py");
    std::fs::write(&w, WHITTED_SCRIPT).map_err(|e| Error::io(&w, e))?;

    let libllvm = std::env::var_os("DRJIT_LIBLLVM_PATH")
        .map(PathBuf::from)
        .filter(|p| p.is_file())
        .or_else(|| {
            LLVM_CANDIDATES
                .iter()
                .map(PathBuf::from)
                .find(|p| p.is_file())
        });
    let mut m = Mitsuba {
        python,
        version,
        script,
        variants: Vec::new(),
        libllvm,
        notes: Vec::new(),
    };

    // A trial render of a tiny scene per variant.
    let trial = dir.join("trial.xml");
    std::fs::write(
        &trial,
        r#"<scene version="3.0.0"><integrator type="path"/>
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
<emitter type="constant"/><shape type="sphere"/></scene>"#,
    )
    .map_err(|e| Error::io(&trial, e))?;
    for v in ["scalar_rgb", "llvm_ad_rgb"] {
        if v.starts_with("llvm") && m.libllvm.is_none() {
            m.notes.push(format!(
                "{v}: skipped, no libLLVM-19.so found (Debian: apt-get install libllvm19, or set \
                 DRJIT_LIBLLVM_PATH)"
            ));
            continue;
        }
        match m.render(v, &trial, &dir.join(format!("trial-{v}.exr")), 1) {
            Ok(_) => m.variants.push(v.to_string()),
            Err(e) => m.notes.push(format!("{v}: unavailable: {e}")),
        }
    }
    Ok(Ok(m))
}

impl Mitsuba {
    /// Renders `scene` with `variant` at `spp` into `out` and returns the script's timings.
    pub fn render(&self, variant: &str, scene: &Path, out: &Path, spp: u32) -> Result<MiRun> {
        let mut cmd = Command::new(&self.python);
        cmd.arg(&self.script).arg(scene).arg(out).args([
            "--variant",
            variant,
            "--spp",
            &spp.to_string(),
        ]);
        if let Some(l) = &self.libllvm {
            cmd.env("DRJIT_LIBLLVM_PATH", l);
        }
        timed_script(cmd, &format!("mitsuba_render.py {variant}"))
    }
}

/// Runs a bench script (`cmd`, named `what` in errors) and reads the JSON timing line it
/// prints last: the fields of [`MiRun`], the whole subprocess's wall time measured here.
pub fn timed_script(mut cmd: Command, what: &str) -> Result<MiRun> {
    let t = Instant::now();
    let o = cmd
        .output()
        .map_err(|e| Error::Other(format!("{what}: cannot start: {e}")))?;
    let wall_seconds = t.elapsed().as_secs_f64();
    if !o.status.success() {
        let err = String::from_utf8_lossy(&o.stderr);
        let last = err
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("");
        return Err(Error::Other(format!(
            "{what} failed ({}): {last}",
            o.status
        )));
    }
    let stdout = String::from_utf8_lossy(&o.stdout);
    let line = stdout
        .lines()
        .rev()
        .find(|l| l.trim_start().starts_with('{'))
        .ok_or_else(|| Error::Other(format!("{what} printed no JSON timing line")))?;
    let j: serde_json::Value =
        serde_json::from_str(line).map_err(|e| Error::Other(format!("{what} timing line: {e}")))?;
    let num = |k: &str| j.get(k).and_then(|v| v.as_f64()).unwrap_or(f64::NAN);
    Ok(MiRun {
        load_seconds: num("load_seconds"),
        render_seconds: num("render_seconds"),
        render_cpu_seconds: num("render_cpu_seconds"),
        wall_seconds,
        peak_bytes: j.get("peak_rss_bytes").and_then(|v| v.as_f64()),
    })
}
