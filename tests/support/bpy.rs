//! The Python with Blender 5 as a module that the Blender tests run, named by
//! `SNELL_BPY_PYTHON` (`scripts/test.sh` sets it to `.venv-bpy/bin/python`). Included with
//! `#[path]`.

use std::path::PathBuf;

/// The interpreter; fails the test, never skips it, when `SNELL_BPY_PYTHON` is not set.
pub fn python() -> PathBuf {
    match std::env::var_os("SNELL_BPY_PYTHON") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => panic!(
            "SNELL_BPY_PYTHON is not set: it must name a Python with Blender 5 as a module, \
             numpy and OpenEXR (pip install bpy==5.0.1 numpy OpenEXR), e.g. \
             SNELL_BPY_PYTHON=$PWD/.venv-bpy/bin/python"
        ),
    }
}
