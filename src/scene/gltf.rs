//! glTF 2.0 loader (TODO).
use super::{LoadOptions, Scene};
/// Loads a `.gltf` or `.glb` file.
pub fn load(path: &std::path::Path, _opts: &LoadOptions) -> crate::Result<Scene> {
    Err(crate::Error::bad(
        path,
        "file",
        "glTF loader not written yet",
    ))
}
