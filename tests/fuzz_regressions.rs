//! Inputs the fuzzers (fuzz/, docs/robustness.md) once crashed, hung or exhausted memory on,
//! kept as files in tests/fuzz_regressions/{gltf,obj}/: each must now load or fail with one
//! located line, within a time limit.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[path = "../fuzz/src/lib.rs"]
mod layout;

fn inputs(kind: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions")
        .join(kind);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.file_name().is_some_and(|n| n != ".gitkeep"))
        .collect();
    v.sort();
    v
}

fn check(path: &Path, result: snell::Result<snell::scene::Scene>, took: Duration, file: &str) {
    assert!(
        took < Duration::from_secs(10),
        "{}: took {took:?}",
        path.display()
    );
    if let Err(e) = result {
        let msg = e.to_string();
        assert!(
            !msg.contains('\n') && msg.starts_with(file),
            "{}: not one located line: {msg}",
            path.display()
        );
    }
}

#[test]
fn gltf_fuzz_regressions_load_or_fail_cleanly() {
    for p in inputs("gltf") {
        let data = std::fs::read(&p).unwrap();
        let (asset, resource) = layout::split(&data);
        let resources = |_: &str| Some(resource.to_vec());
        let t = Instant::now();
        let r = snell::scene::gltf::load_from_memory(
            "fuzz.gltf",
            asset,
            &resources,
            &snell::scene::LoadOptions::default(),
        );
        check(&p, r, t.elapsed(), "fuzz.gltf");
    }
}

#[test]
fn obj_fuzz_regressions_load_or_fail_cleanly() {
    for p in inputs("obj") {
        let data = std::fs::read(&p).unwrap();
        let (obj, mtl) = layout::split(&data);
        let read = |_: &Path| Ok(mtl.to_vec());
        let t = Instant::now();
        let r = snell::scene::obj::load_from_memory(
            Path::new("/nonexistent-fuzz-dir/fuzz.obj"),
            obj,
            &read,
            &snell::scene::LoadOptions::default(),
        );
        // Errors in the library name the .mtl instead of the .obj.
        check(&p, r, t.elapsed(), "/nonexistent-fuzz-dir/");
    }
}
