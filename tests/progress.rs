//! `snell render --progress json`: the machine-readable progress that programs running snell
//! (the Blender add-on) read from stderr, one JSON object per line.

use std::process::Command;

#[path = "support/scratch.rs"]
mod scratch;

const ROOM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");

/// Runs a tiny render of the room with `extra` flags; returns stderr's JSON objects and its
/// other lines.
fn render(name: &str, extra: &[&str]) -> (Vec<serde_json::Value>, Vec<String>, std::path::PathBuf) {
    let dir = scratch::fresh(&format!("snell-progress-{name}"));
    let out = dir.join("room.exr");
    let o = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args([
            "render", ROOM, "--width", "32", "--height", "24", "--spp", "8", "-o",
        ])
        .arg(&out)
        .args(extra)
        .output()
        .expect("run snell");
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "snell failed: {stderr}");
    let (mut json, mut other) = (Vec::new(), Vec::new());
    for line in stderr.lines().filter(|l| !l.trim().is_empty()) {
        match serde_json::from_str::<serde_json::Value>(line) {
            Ok(v) if v.is_object() => json.push(v),
            _ => other.push(line.to_string()),
        }
    }
    (json, other, out)
}

#[test]
fn json_progress_counts_up_to_the_total_then_says_done() {
    let (json, _, out) = render("json", &["--progress", "json"]);
    assert!(
        json.len() >= 2,
        "expected progress and done lines, got {json:?}"
    );
    let (last, progress) = json.split_last().unwrap();
    let total = progress[0]["total"].as_u64().unwrap();
    assert_eq!(total, 32 * 24 * 8, "total counts pixel samples");
    let mut prev = 0;
    for p in progress {
        assert_eq!(p["event"], "progress", "{p}");
        let d = p["done"].as_u64().unwrap();
        assert!(d >= prev && d <= total, "done runs up to total: {p}");
        assert_eq!(p["total"].as_u64(), Some(total));
        assert_eq!(p["spp"].as_u64(), Some(8));
        prev = d;
    }
    assert_eq!(prev, total, "the last progress line is the whole render");
    assert_eq!(progress.last().unwrap()["spp_done"].as_u64(), Some(8));
    assert_eq!(last["event"], "done", "{last}");
    assert_eq!(last["interrupted"], false);
    assert_eq!(last["spp_done"].as_u64(), Some(8));
    assert_eq!(
        (last["width"].as_u64(), last["height"].as_u64()),
        (Some(32), Some(24))
    );
    assert_eq!(
        last["output"].as_str().map(std::path::PathBuf::from),
        Some(out.clone())
    );
    assert!(out.is_file(), "the EXR exists when done is printed");
}

#[test]
fn json_progress_prints_with_quiet_and_the_bar_default_prints_none() {
    let (json, other, _) = render("quiet", &["--progress", "json", "--quiet"]);
    assert_eq!(json.last().map(|v| v["event"].clone()), Some("done".into()));
    assert!(other.is_empty(), "--quiet: no summary line: {other:?}");
    let (json, other, _) = render("bar", &[]);
    assert!(json.is_empty(), "no JSON by default: {json:?}");
    // Not a terminal: the bar hides itself and the summary line remains.
    assert_eq!(other.len(), 1, "{other:?}");
}
