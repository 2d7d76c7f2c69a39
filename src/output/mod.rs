//! Writing results: the multi-layer EXR and the sRGB PNG preview, both atomically.

pub mod exr;
pub mod png;

use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// Writes a file by letting `write` fill a temporary file beside `path`, then renaming it over
/// `path`: a failed or interrupted write never leaves a truncated file or destroys an old one.
pub fn atomic_write(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| Error::Usage(format!("{}: not a file name", path.display())))?;
    let tmp: PathBuf = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result =
        write(&tmp).and_then(|_| std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e)));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
