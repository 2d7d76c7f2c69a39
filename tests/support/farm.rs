//! What the farm tests share: running the snell binary, and one render split into tiles ×
//! sample batches that `snell merge` puts back together. Included with `#[path]`.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs the snell binary with `args`, failing the test with its stderr unless it succeeds;
/// returns what it printed (stdout, then stderr).
pub fn snell(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args(args)
        .output()
        .expect("run snell");
    assert!(
        out.status.success(),
        "snell {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr)
}

/// Renders the command line `base` (`render SCENE …`, without `-o`) as `tiles` tiles × the
/// sample ranges `ranges` into `dir` and merges them into `dir/merged.exr`; returns that path
/// and what `snell merge` printed.
pub fn render_split_and_merge(
    base: &[&str],
    dir: &Path,
    tiles: u32,
    ranges: &[&str],
) -> (PathBuf, String) {
    let mut args = vec!["merge".to_string()];
    for i in 0..tiles {
        for r in ranges {
            let p = dir.join(format!("tile{i}-{}.exr", r.replace("..", "_")));
            let tile = format!("{i}/{tiles}");
            let part = [
                "--tile",
                &tile,
                "--sample-range",
                r,
                "-o",
                p.to_str().unwrap(),
            ];
            snell(&[base, &part[..]].concat());
            args.push(p.to_str().unwrap().into());
        }
    }
    let merged = dir.join("merged.exr");
    args.extend(["-o".into(), merged.to_str().unwrap().into()]);
    let log = snell(&args.iter().map(String::as_str).collect::<Vec<_>>());
    (merged, log)
}
