//! OBJ + MTL loader (TODO).
use super::{LoadOptions, Scene};
/// Loads an `.obj` file with its `.mtl`.
pub fn load(path: &std::path::Path, _opts: &LoadOptions) -> crate::Result<Scene> {
    Err(crate::Error::bad(
        path,
        "file",
        "OBJ loader not written yet",
    ))
}
