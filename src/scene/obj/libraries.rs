//! The material libraries (`mtllib`) `tobj` asks for while it parses: read through the
//! caller's reader, checked by the MTL pass, and their textures decoded once.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use super::lossy_text;
use super::parse::{scan_mtl, MtlTexture};
use crate::scene::texture::{load_or_check, ImageCheck};
use crate::scene::Texture;
use crate::{Error, Result};

/// State of the `mtllib` loads tobj asks for while it parses.
pub(super) struct MtlLibs<'r> {
    /// Reads a library file (the file system, or memory for the fuzzer).
    pub(super) read: &'r dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    pub(super) warnings: Vec<String>,
    /// The first fatal problem; tobj is told the load failed and the error is returned after.
    pub(super) error: Option<Error>,
    /// The images materials sample (`map_Kd`, `map_Pr`, `map_Bump`…: `parse::is_sampled`),
    /// decoded while checking (`None`: a format snell does not read), by path, for
    /// `textures::Images` to take.
    pub(super) textures: HashMap<PathBuf, Option<Texture>>,
    /// Every texture statement of the libraries read, with the library's path: where each
    /// material's maps were written, for messages.
    pub(super) statements: Vec<(PathBuf, MtlTexture)>,
}

impl MtlLibs<'_> {
    pub(super) fn load(
        &mut self,
        dir: &Path,
        name: &Path,
        lines: &[(String, usize)],
    ) -> tobj::MTLLoadResult {
        let fail = Err(tobj::LoadError::OpenFileFailed);
        if self.error.is_some() {
            return fail;
        }
        let line = lines
            .iter()
            .find(|(n, _)| Path::new(n) == name)
            .map(|(_, l)| *l)
            .unwrap_or(0);
        let mut path: PathBuf = dir.join(name);
        let mut read = (self.read)(&path);
        // Files written on Windows may separate directories with backslashes.
        if read
            .as_ref()
            .is_err_and(|e| e.kind() == std::io::ErrorKind::NotFound)
        {
            let alt = dir.join(name.to_string_lossy().replace('\\', "/"));
            if alt != path {
                if let Ok(b) = (self.read)(&alt) {
                    path = alt;
                    read = Ok(b);
                }
            }
        }
        let bytes = match read {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                self.warnings.push(format!(
                    "material library '{}' (mtllib at line {line}) not found: its materials \
                     are replaced by a grey diffuse default",
                    path.display()
                ));
                return fail;
            }
            Err(e) => {
                self.error = Some(Error::io(&path, e));
                return fail;
            }
        };
        let text = lossy_text(bytes);
        let scan = match scan_mtl(&path, &text) {
            Ok(s) => s,
            Err(e) => {
                self.error = Some(e);
                return fail;
            }
        };
        self.warnings.extend(scan.warnings);
        if let Err(e) = self.check_textures(&path, &scan.textures) {
            self.error = Some(e);
            return fail;
        }
        self.statements
            .extend(scan.textures.into_iter().map(|t| (path.clone(), t)));
        let mut reader = scan.text.as_bytes();
        let result = tobj::load_mtl_buf(&mut reader);
        if let Err(e) = &result {
            self.error = Some(Error::bad(&path, "file", format!("MTL parser: {e}")));
        }
        result
    }
}

impl MtlLibs<'_> {
    /// Reads and decodes each texture a library names (once per file), so that a missing or
    /// corrupt one is reported with its line and material now. The images a material samples
    /// are kept in [`MtlLibs::textures`]; the others (`map_Ks`, `disp`, …) are only checked.
    fn check_textures(&mut self, mtl: &Path, textures: &[MtlTexture]) -> Result<()> {
        let dir = mtl.parent().unwrap_or(Path::new(""));
        let sampled: HashSet<&str> = textures
            .iter()
            .filter(|t| t.sampled)
            .map(|t| t.file.as_str())
            .collect();
        let mut seen = HashSet::new();
        for MtlTexture {
            file: name,
            line,
            material,
            key,
            ..
        } in textures
        {
            if !seen.insert(name.as_str()) {
                continue;
            }
            let at = format!("line {line}");
            let of = format!("(material '{material}' {key})");
            let path = dir.join(name.replace('\\', "/"));
            if self.textures.contains_key(&path) {
                // Decoded for another library that names it too.
                continue;
            }
            let bytes = match (self.read)(&path) {
                Ok(b) => b,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}' not found {of}", path.display()),
                    ))
                }
                Err(e) => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}': {e} {of}", path.display()),
                    ))
                }
            };
            let checked = load_or_check(name, name, None, &bytes, sampled.contains(name.as_str()));
            match checked {
                Ok(ImageCheck::Readable(Some(t))) => {
                    self.textures.insert(path, Some(t));
                }
                Ok(ImageCheck::Readable(None)) => {}
                Ok(ImageCheck::Unsupported(f)) => {
                    self.warnings.push(format!(
                        "{}: line {line}: texture '{name}': {f} images are not supported: ignored",
                        mtl.display()
                    ));
                    self.textures.insert(path, None);
                }
                Err(e) => {
                    return Err(Error::bad(
                        mtl,
                        at,
                        format!("texture file '{}': {e} {of}", path.display()),
                    ))
                }
            }
        }
        Ok(())
    }
}
