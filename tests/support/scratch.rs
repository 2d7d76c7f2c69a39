//! Scratch directories for the integration tests, under cargo's `CARGO_TARGET_TMPDIR`
//! (`target/tmp`): test runs leave nothing in the system's temporary directory, and each test
//! reuses its own directory from run to run. Included with `#[path]` by the tests that write
//! files.

#![allow(dead_code)]

use std::path::PathBuf;

/// `target/tmp/<name>`, emptied and created: a file that an earlier run left cannot stand in
/// for one the test should write.
pub fn fresh(name: &str) -> PathBuf {
    let d = shared_path(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("create {}: {e}", d.display()));
    d
}

/// `target/tmp/<name>`, created but not emptied: for a directory that tests running at the
/// same time write into (each its own files).
pub fn shared(name: &str) -> PathBuf {
    let d = shared_path(name);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("create {}: {e}", d.display()));
    d
}

fn shared_path(name: &str) -> PathBuf {
    std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name)
}
