//! Render-farm parts: tiles and sample batches rendered separately, merged with `snell merge`,
//! against the single-process render.

use std::path::PathBuf;
use std::process::Command;

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/farm.rs"]
mod farm;
use farm::{render_split_and_merge, snell};

fn dir(name: &str) -> PathBuf {
    scratch::fresh(&format!("snell-farm-{name}"))
}

fn bits(path: &std::path::Path) -> Vec<u32> {
    let (film, _) = snell::output::exr::read_film(path).unwrap();
    let mut v: Vec<u32> = film.beauty.iter().flatten().map(|x| x.to_bits()).collect();
    v.extend(film.albedo.iter().flatten().map(|x| x.to_bits()));
    v.extend(film.normal.iter().flatten().map(|x| x.to_bits()));
    v.extend(film.depth.iter().map(|x| x.to_bits()));
    v
}

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");

#[test]
fn four_tiles_merge_bit_identically() {
    let d = dir("tiles");
    let full = d.join("full.exr");
    let base = ["render", SCENE, "--width", "48", "--spp", "8", "--quiet"];
    snell(&[&base[..], &["-o", full.to_str().unwrap()]].concat());
    let mut parts = vec![];
    for i in 0..4 {
        let p = d.join(format!("tile{i}.exr"));
        let tile = format!("{i}/4");
        snell(&[&base[..], &["--tile", &tile, "-o", p.to_str().unwrap()]].concat());
        parts.push(p.to_str().unwrap().to_string());
    }
    let merged = d.join("merged.exr");
    let mut args = vec!["merge".to_string()];
    args.extend(parts);
    args.extend(["-o".into(), merged.to_str().unwrap().into()]);
    snell(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(bits(&merged), bits(&full));
}

#[test]
fn four_tiles_by_two_sample_batches_merge_to_the_single_render() {
    let d = dir("batches");
    let full = d.join("full.exr");
    let base = ["render", SCENE, "--width", "48", "--spp", "8", "--quiet"];
    snell(&[&base[..], &["-o", full.to_str().unwrap()]].concat());
    let (merged, _) = render_split_and_merge(&base, &d, 4, &["0..4", "4..8"]);
    let (a, _) = snell::output::exr::read_film(&merged).unwrap();
    assert_eq!(a.spp, 8);
    assert!(
        a.sums.is_empty(),
        "the final merge carries no sums without --keep-sums"
    );
    // Exact fixed-point sums: every layer of every pixel, bit for bit.
    assert_eq!(bits(&merged), bits(&full));
}

#[test]
fn sample_batches_merge_hierarchically_with_keep_sums() {
    let d = dir("hier");
    let full = d.join("full.exr");
    let base = ["render", SCENE, "--width", "24", "--spp", "6", "--quiet"];
    snell(&[&base[..], &["-o", full.to_str().unwrap()]].concat());
    let part = |r: &str| {
        let p = d.join(format!("s{}.exr", r.replace("..", "_")));
        snell(&[&base[..], &["--sample-range", r, "-o", p.to_str().unwrap()]].concat());
        p.to_str().unwrap().to_string()
    };
    let (p0, p1, p2) = (part("0..1"), part("1..4"), part("4..6"));
    let m01 = d.join("m01.exr");
    let m01s = m01.to_str().unwrap();
    snell(&["merge", &p0, &p1, "--keep-sums", "-o", m01s]);
    let merged = d.join("merged.exr");
    snell(&["merge", m01s, &p2, "-o", merged.to_str().unwrap()]);
    assert_eq!(bits(&merged), bits(&full));
}

#[test]
fn batches_without_sums_merge_close_with_a_warning() {
    let d = dir("nosums");
    let full = d.join("full.exr");
    let base = ["render", SCENE, "--width", "24", "--quiet"];
    snell(&[&base[..], &["--spp", "4", "-o", full.to_str().unwrap()]].concat());
    let a = d.join("a.exr");
    let b = d.join("b.exr");
    // samples 0..2 as a plain render: no sums
    snell(&[&base[..], &["--spp", "2", "-o", a.to_str().unwrap()]].concat());
    snell(
        &[
            &base[..],
            &[
                "--spp",
                "4",
                "--sample-range",
                "2..4",
                "-o",
                b.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    let merged = d.join("m.exr");
    let out = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args(["merge", a.to_str().unwrap(), b.to_str().unwrap(), "-o"])
        .arg(&merged)
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("warning:") && err.contains("a.exr"), "{err}");
    let (m, _) = snell::output::exr::read_film(&merged).unwrap();
    let (f, _) = snell::output::exr::read_film(&full).unwrap();
    for (x, y) in m.beauty.iter().flatten().zip(f.beauty.iter().flatten()) {
        assert!((x - y).abs() <= 2e-6 * y.abs().max(1e-3), "{x} vs {y}");
    }
}

#[test]
fn mismatched_parts_are_refused() {
    let d = dir("mismatch");
    let a = d.join("a.exr");
    let b = d.join("b.exr");
    snell(&[
        "render",
        SCENE,
        "--width",
        "32",
        "--spp",
        "2",
        "--tile",
        "0/2",
        "--quiet",
        "-o",
        a.to_str().unwrap(),
    ]);
    snell(&[
        "render",
        SCENE,
        "--width",
        "40",
        "--spp",
        "2",
        "--tile",
        "1/2",
        "--quiet",
        "-o",
        b.to_str().unwrap(),
    ]);
    let out = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args([
            "merge",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "-o",
            d.join("m.exr").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not fit"));
    assert!(!d.join("m.exr").exists());
}

/// Tile `tile` of 2 of a small render with `extra` flags, written to `out`.
fn half(out: &std::path::Path, tile: &str, extra: &[&str]) {
    let base = ["render", SCENE, "--width", "32", "--spp", "2", "--quiet"];
    snell(
        &[
            &base[..],
            &["--tile", tile, "-o", out.to_str().unwrap()],
            extra,
        ]
        .concat(),
    );
}

fn merge(parts: &[&std::path::Path], out: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("merge")
        .args(parts)
        .arg("-o")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn renders_record_seed_sampler_integrator_depth_camera_and_scene() {
    let d = dir("provenance");
    let a = d.join("a.exr");
    half(&a, "0/2", &["--seed", "12345678901"]);
    let (f, _) = snell::output::exr::read_film(&a).unwrap();
    let p = &f.provenance;
    assert_eq!(p.seed, Some(12345678901));
    assert_eq!(p.sampler.as_deref(), Some("sobol"));
    assert_eq!(p.integrator.as_deref(), Some("path"));
    assert_eq!(p.max_depth, Some(16));
    assert!(p.camera.is_some() && p.scene.is_some(), "{p:?}");
    // The same scene loaded from another path is the same scene.
    let copy = d.join("copy");
    std::fs::create_dir_all(&copy).unwrap();
    for f in ["room.gltf", "room.bin"] {
        std::fs::copy(
            concat!(env!("CARGO_MANIFEST_DIR"), "/models/").to_string() + f,
            copy.join(f),
        )
        .unwrap();
    }
    let b = d.join("b.exr");
    snell(&[
        "render",
        copy.join("room.gltf").to_str().unwrap(),
        "--width",
        "32",
        "--spp",
        "2",
        "--quiet",
        "--tile",
        "1/2",
        "--seed",
        "12345678901",
        "-o",
        b.to_str().unwrap(),
    ]);
    let m = d.join("m.exr");
    let out = merge(&[&a, &b], &m);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (f, _) = snell::output::exr::read_film(&m).unwrap();
    assert_eq!(&f.provenance, p, "the merge keeps what its parts agree on");
    // The snell before `--sampler` recorded the seed but not the sampler, and always sampled
    // independently: its files read as such.
    let (mut g, aovs) = snell::output::exr::read_film(&a).unwrap();
    g.provenance.sampler = None;
    let old = d.join("old.exr");
    snell::output::exr::write_exr(&old, &g, aovs, false).unwrap();
    let (g, _) = snell::output::exr::read_film(&old).unwrap();
    assert_eq!(g.provenance.sampler.as_deref(), Some("independent"));
}

/// Parts of different renders are refused with exit code 2, naming both files and the header
/// attribute that differs, and nothing is written.
#[test]
fn parts_of_different_renders_are_refused() {
    let d = dir("different");
    let a = d.join("a.exr");
    half(&a, "0/2", &[]);
    for (flags, attribute) in [
        (&["--seed", "7"][..], "snell.seed 7 vs 0"),
        (
            &["--sampler", "independent"],
            "snell.sampler independent vs sobol",
        ),
        (
            &["--integrator", "whitted"],
            "snell.integrator whitted vs path",
        ),
        (&["--max-depth", "3"], "snell.maxDepth 3 vs 16"),
        (&["--fov", "50"], "snell.camera"),
        (&["--background", "0.1,0.1,0.1"], "snell.scene"),
    ] {
        let b = d.join("b.exr");
        half(&b, "1/2", flags);
        let m = d.join("m.exr");
        let out = merge(&[&a, &b], &m);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {err}");
        assert!(err.contains(attribute), "{flags:?}: {err}");
        assert!(
            err.contains(&format!("{} does not fit {}", b.display(), a.display())),
            "{flags:?}: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(!m.exists());
    }
}

/// A part written before snell recorded seed, integrator, depth, camera and scene merges, with
/// a warning naming it.
#[test]
fn parts_without_the_render_attributes_merge_with_a_warning() {
    let d = dir("older");
    let (a, b, full) = (d.join("a.exr"), d.join("b.exr"), d.join("full.exr"));
    half(&a, "0/2", &[]);
    half(&b, "1/2", &[]);
    snell(&[
        "render",
        SCENE,
        "--width",
        "32",
        "--spp",
        "2",
        "--quiet",
        "-o",
        full.to_str().unwrap(),
    ]);
    let (mut f, aovs) = snell::output::exr::read_film(&b).unwrap();
    f.provenance = Default::default();
    snell::output::exr::write_exr(&b, &f, aovs, false).unwrap();
    let m = d.join("m.exr");
    let out = merge(&[&a, &b], &m);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("warning:")
            && err.contains(&b.display().to_string())
            && err.contains("older snell"),
        "{err}"
    );
    assert!(!err.contains(&a.display().to_string()), "{err}");
    assert_eq!(bits(&m), bits(&full));
    let (f, _) = snell::output::exr::read_film(&m).unwrap();
    assert_eq!(
        f.provenance,
        Default::default(),
        "the merge claims nothing it did not check"
    );
}

/// The documented local recipe (docs/farm.md): GNU parallel runs 3 tiles × 2 batches, then the
/// script merges. Fails, rather than skips, without GNU parallel (scripts/test.sh installs it).
#[test]
fn gnu_parallel_recipe_merges_to_the_single_render() {
    let version = Command::new("parallel").arg("--version").output();
    assert!(
        version.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("GNU parallel")),
        "GNU parallel is required (Debian: apt-get install parallel; scripts/test.sh installs it)"
    );
    let d = dir("parallel");
    let full = d.join("full.exr");
    snell(&[
        "render",
        SCENE,
        "--width",
        "40",
        "--spp",
        "6",
        "--quiet",
        "-o",
        full.to_str().unwrap(),
    ]);
    let farm = d.join("farm.exr");
    let parts = d.join("parts");
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/farm-parallel.sh");
    let out = Command::new("bash")
        .arg(script)
        .args(["-n", "3", "-m", "2", "-s", "6", "-j", "2", "-b"])
        .arg(env!("CARGO_BIN_EXE_snell"))
        .arg("-w")
        .arg(&parts)
        .arg(SCENE)
        .arg(&farm)
        .args(["--", "--width", "40"])
        .output()
        .expect("run bash");
    assert!(
        out.status.success(),
        "farm-parallel.sh: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read_dir(&parts).unwrap().count(), 6);
    assert_eq!(bits(&farm), bits(&full));
}

fn send(child: &std::process::Child, signal: &str) {
    let st = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(st.success());
}

/// The first `signal` stops at the next sample pass and writes a valid EXR of what was rendered
/// (with the samples taken in the header); a second one exits at once and writes nothing.
fn interrupt_writes_the_samples_taken_and_twice_exits_at_once(signal: &str) {
    use std::time::{Duration, Instant};
    let d = dir(&format!("sig{signal}"));
    let out = d.join("int.exr");
    let spawn = |out: &std::path::Path, spp: &str| {
        Command::new(env!("CARGO_BIN_EXE_snell"))
            .args([
                "render", SCENE, "--width", "160", "--spp", spp, "--quiet", "-o",
            ])
            .arg(out)
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let child = spawn(&out, "1600");
    std::thread::sleep(Duration::from_millis(1500));
    send(&child, signal);
    let t = Instant::now();
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "SIG{signal}: {:?} {err}", o.status);
    assert!(t.elapsed() < Duration::from_secs(60));
    let (film, _) = snell::output::exr::read_film(&out).unwrap();
    assert!(film.spp > 0 && film.spp < 1600, "spp {}", film.spp);
    assert!(err.contains(&format!("{} of 1600", film.spp)), "{err}");
    assert_eq!(film.nonfinite_count(), 0);

    // Twice: exit 130 at once, the earlier file untouched, no temporary left. Sample passes
    // of 10000 samples (seconds even on a fast machine), so that the pass running at the
    // first signal cannot end before the second arrives, however late a loaded machine
    // schedules it.
    let before = std::fs::read(&out).unwrap();
    let child = spawn(&out, "160000");
    std::thread::sleep(Duration::from_millis(1500));
    send(&child, signal);
    std::thread::sleep(Duration::from_millis(50));
    send(&child, signal);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "SIG{signal}: {:?}", o.status);
    assert_eq!(std::fs::read(&out).unwrap(), before);
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
}

/// Ctrl-C.
#[test]
fn ctrl_c_writes_the_samples_taken_and_twice_exits_at_once() {
    interrupt_writes_the_samples_taken_and_twice_exits_at_once("INT");
}

/// SIGTERM, what Slurm and Kubernetes send to a pre-empted job before SIGKILL, behaves as Ctrl-C.
#[test]
fn sigterm_writes_the_samples_taken_and_twice_exits_at_once() {
    interrupt_writes_the_samples_taken_and_twice_exits_at_once("TERM");
}
