//! The command line as a user meets it: the default render, `compare` as a measurement, and
//! clear one-line errors that leave existing outputs alone.

use std::path::PathBuf;
use std::process::{Command, Output};

const ROOM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");

fn snell(args: &[&str], cwd: Option<&PathBuf>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_snell"));
    c.args(args);
    if let Some(d) = cwd {
        c.current_dir(d);
    }
    c.output().expect("run snell")
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("snell-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn json_field(json: &str, key: &str) -> f64 {
    let i = json
        .find(&format!("\"{key}\""))
        .unwrap_or_else(|| panic!("{key} in {json}"));
    let rest = &json[i + key.len() + 2..];
    let rest = rest.trim_start_matches([':', ' ']);
    let end = rest.find([',', '}']).unwrap();
    rest[..end].trim().parse().unwrap()
}

#[test]
fn no_arguments_renders_the_built_in_scene_into_the_current_directory() {
    let d = dir("default");
    let out = snell(&[], Some(&d));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("512×512") && stderr.contains("rays/s"),
        "summary line: {stderr}"
    );
    let (film, _) = snell::output::exr::read_film(&d.join("render.exr")).unwrap();
    assert_eq!((film.width(), film.height()), (512, 512));
    assert_eq!(film.nonfinite_count(), 0);
    assert!(film.mean_rgb()[0] > 0.01);
    assert!(image::open(d.join("render.png")).is_ok());
}

#[test]
fn compare_measures_zero_against_itself_and_the_noise_between_seeds() {
    let d = dir("compare");
    let a = d.join("a.exr");
    let b = d.join("b.exr");
    for (p, seed) in [(&a, "0"), (&b, "1")] {
        let o = snell(
            &[
                "render",
                ROOM,
                "--width",
                "64",
                "--spp",
                "16",
                "--seed",
                seed,
                "--quiet",
                "-o",
                p.to_str().unwrap(),
            ],
            None,
        );
        assert!(o.status.success());
    }
    let same = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            a.to_str().unwrap(),
            "--json",
        ],
        None,
    );
    assert!(same.status.success());
    let js = String::from_utf8_lossy(&same.stdout).to_string();
    assert_eq!(json_field(&js, "rmse"), 0.0);
    assert_eq!(json_field(&js, "block_rel_error"), 0.0);
    let noise = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--json",
            "--heatmap",
            d.join("h.png").to_str().unwrap(),
        ],
        None,
    );
    assert!(noise.status.success());
    let js = String::from_utf8_lossy(&noise.stdout).to_string();
    let block = json_field(&js, "block_rel_error");
    assert!(block > 0.0 && block < 0.1, "seed noise {block}");
    assert!((json_field(&js, "brightness_ratio") - 1.0).abs() < 0.02);
    assert!(d.join("h.png").exists());
    // --max-relmse turns the measurement into a verdict.
    let strict = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--max-relmse",
            "0",
        ],
        None,
    );
    assert_eq!(strict.status.code(), Some(3));
}

fn assert_one_line_error(o: &Output, code: i32, needle: &str) {
    assert_eq!(
        o.status.code(),
        Some(code),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("warning")).collect();
    assert_eq!(lines.len(), 1, "one line: {err}");
    assert!(
        lines[0].starts_with("error: ") && lines[0].contains(needle),
        "{err}"
    );
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_input_is_one_located_line_and_leaves_the_output_alone() {
    let d = dir("errors");
    let out = d.join("keep.exr");
    std::fs::write(&out, b"previous render").unwrap();
    let o = out.to_str().unwrap();
    let missing = d.join("missing.gltf");
    assert_one_line_error(
        &snell(&["render", missing.to_str().unwrap(), "-o", o], None),
        2,
        "missing.gltf",
    );
    let broken = d.join("broken.gltf");
    std::fs::write(&broken, b"{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [").unwrap();
    assert_one_line_error(
        &snell(&["render", broken.to_str().unwrap(), "-o", o], None),
        2,
        "broken.gltf",
    );
    let dark = d.join("dark.obj");
    std::fs::write(&dark, b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_one_line_error(
        &snell(&["render", dark.to_str().unwrap(), "-o", o], None),
        2,
        "--point-light",
    );
    assert_one_line_error(
        &snell(
            &[
                "render", ROOM, "--width", "100000", "--height", "100000", "-o", o,
            ],
            None,
        ),
        2,
        "GiB",
    );
    assert_one_line_error(
        &snell(&["render", ROOM, "--camera", "nope", "-o", o], None),
        2,
        "Camera",
    );
    assert_eq!(std::fs::read(&out).unwrap(), b"previous render");
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn width_alone_keeps_the_camera_aspect_and_crop_renders_a_window() {
    let d = dir("size");
    let p = d.join("w.exr");
    let o = snell(
        &[
            "render",
            ROOM,
            "--width",
            "40",
            "--spp",
            "1",
            "--crop",
            "8,4,24,20",
            "--quiet",
            "-o",
            p.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (film, _) = snell::output::exr::read_film(&p).unwrap();
    assert_eq!((film.full_width, film.full_height), (40, 40));
    assert_eq!(film.window, [8, 4, 24, 20]);
}
