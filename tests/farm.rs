//! Render-farm parts: tiles and sample batches rendered separately, merged with `snell merge`,
//! against the single-process render.

use std::path::PathBuf;
use std::process::Command;

fn snell(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_snell"))
        .args(args)
        .output()
        .expect("run snell");
    assert!(
        out.status.success(),
        "snell {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("snell-farm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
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
    let mut args = vec!["merge".to_string()];
    for i in 0..4 {
        for r in ["0..4", "4..8"] {
            let p = d.join(format!("tile{i}-{}.exr", r.replace("..", "_")));
            let tile = format!("{i}/4");
            snell(
                &[
                    &base[..],
                    &[
                        "--tile",
                        &tile,
                        "--sample-range",
                        r,
                        "-o",
                        p.to_str().unwrap(),
                    ],
                ]
                .concat(),
            );
            args.push(p.to_str().unwrap().into());
        }
    }
    let merged = d.join("merged.exr");
    args.extend(["-o".into(), merged.to_str().unwrap().into()]);
    snell(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let (a, _) = snell::output::exr::read_film(&merged).unwrap();
    let (b, _) = snell::output::exr::read_film(&full).unwrap();
    assert_eq!(a.spp, 8);
    // Averaging two f32 means differs from the single sum only by rounding.
    for (x, y) in a.beauty.iter().flatten().zip(b.beauty.iter().flatten()) {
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
