//! The Blender add-on (blender/snell_render) in Blender 5 as a Python module: runs
//! tests/blender_addon.py with the interpreter named by `SNELL_BPY_PYTHON` (one with `bpy`,
//! numpy and OpenEXR). Fails, never skips, when it is not set.

use std::process::Command;

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/bpy.rs"]
mod bpy;
use bpy::python;

const REPO: &str = env!("CARGO_MANIFEST_DIR");

/// Runs the headless script; `zip` installs the packaged extension instead of importing
/// blender/ from the source tree.
fn run(name: &str, zip: bool) {
    let py = python();
    let dir = scratch::fresh(&format!("snell-blender-addon-{name}"));
    let mut c = Command::new(&py);
    c.arg(format!("{REPO}/tests/blender_addon.py"))
        .arg(env!("CARGO_BIN_EXE_snell"))
        .arg(dir.join("work"))
        // Blender's user folder (preferences, installed extensions) inside the scratch
        // directory: the test never touches the user's own.
        .env("BLENDER_USER_RESOURCES", dir.join("blender-user"))
        .env_remove("SNELL_ADDON_KEEP");
    if zip {
        let z = dir.join("snell-blender.zip");
        let p = Command::new(&py)
            .arg(format!("{REPO}/scripts/package_blender.py"))
            .arg(&z)
            .output()
            .unwrap_or_else(|e| panic!("run {}: {e}", py.display()));
        assert!(
            p.status.success(),
            "package_blender.py failed: {}",
            String::from_utf8_lossy(&p.stderr)
        );
        c.arg("--zip").arg(&z);
    }
    let o = c
        .output()
        .unwrap_or_else(|e| panic!("run {}: {e}", py.display()));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let report: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("OK") || l.starts_with("FAIL") || l.starts_with("PASS"))
        .collect();
    assert!(
        o.status.success() && stdout.lines().any(|l| l == "PASS"),
        "tests/blender_addon.py failed ({}):\n{}\n--- stdout ---\n{stdout}\n--- stderr ---\n{}",
        o.status,
        report.join("\n"),
        String::from_utf8_lossy(&o.stderr)
    );
    eprintln!("{}", report.join("\n"));
}

/// Installed from the packaged zip as Install from Disk does: renders bit-identically to the
/// CLI on its own export, fills the passes, cancels to a partial image, reports a wrong or
/// too-old executable.
#[test]
fn the_packaged_extension_installs_and_renders_as_the_cli() {
    run("zip", true);
}

/// The same checks on the source folder (what a developer edits).
#[test]
fn the_source_add_on_renders_as_the_cli() {
    run("source", false);
}
