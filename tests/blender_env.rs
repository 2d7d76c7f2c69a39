//! The environment light against Blender Cycles: the scenes of `models/blender-env/` (made by
//! its `make_scene.py` with Blender 5 and exported with the stock glTF exporter) rendered by
//! snell with `--env`, `--env-strength` and `--env-rotate` set to what the Blender world holds.
//!
//! Orientation: a mirror sphere under a map that is black but for one small blob, turned by a
//! Z rotation on Blender's Mapping node; the blob's reflection must land on the pixel where
//! Cycles puts it, and the opposite turn must not. Agreement: diffuse and rough-metal spheres
//! on a diffuse ground under a high-contrast sky at strength 1.5 and a 60° turn, within the
//! issue's thresholds (mean brightness within 2 %, mean 8×8-block relative error below 2 %)
//! at 256 spp.

use std::path::{Path, PathBuf};
use std::process::Command;

use snell::compare::{compare_files, read_rgb_exr};

#[path = "support/metrics.rs"]
mod metrics;
#[path = "support/scratch.rs"]
mod scratch;

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/blender-env")
}

/// Renders `scene` at 320 × 240 under `map` as the Blender world has it, to `out`.
fn render(scene: &str, map: &str, strength: f32, rotate_deg: f32, spp: u32, out: &Path) {
    let o = Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("render")
        .arg(models().join(scene))
        .arg("-o")
        .arg(out)
        .arg("--env")
        .arg(models().join(map))
        .arg(format!("--env-strength={strength}"))
        // `=`: a negative angle would otherwise read as a flag.
        .arg(format!("--env-rotate={rotate_deg}"))
        .args([
            "--width", "320", "--height", "240", "--aov", "none", "--quiet",
        ])
        .arg(format!("--spp={spp}"))
        .output()
        .expect("run snell");
    assert!(
        o.status.success(),
        "snell render {scene}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The reflected blob: its luminance-weighted centroid over the pixels brighter than 5 % of
/// the brightest (x right, y down, pixel centres at i + ½), and the summed luminance there.
#[derive(Debug)]
struct Highlight {
    x: f64,
    y: f64,
    sum: f64,
}

fn highlight(path: &Path) -> Highlight {
    let (w, _, px) = read_rgb_exr(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let lum: Vec<f64> = px
        .iter()
        .map(|p| p.iter().map(|&c| c as f64).sum::<f64>() / 3.0)
        .collect();
    let (peak_i, peak) = lum
        .iter()
        .copied()
        .enumerate()
        .fold((0, f64::MIN), |a, (i, l)| if l > a.1 { (i, l) } else { a });
    assert!(peak > 1.0, "{}: no highlight (peak {peak})", path.display());
    let (px0, py0) = ((peak_i % w as usize) as f64, (peak_i / w as usize) as f64);
    let (mut sx, mut sy, mut sum) = (0.0, 0.0, 0.0);
    for (i, &l) in lum.iter().enumerate() {
        if l > 0.05 * peak {
            let (x, y) = ((i % w as usize) as f64, (i / w as usize) as f64);
            // One blob, a few pixels across: anything bright elsewhere is a broken render.
            assert!(
                (x - px0).abs() <= 6.0 && (y - py0).abs() <= 6.0,
                "{}: bright pixel ({x}, {y}) far from the peak ({px0}, {py0})",
                path.display()
            );
            sx += l * (x + 0.5);
            sy += l * (y + 0.5);
            sum += l;
        }
    }
    Highlight {
        x: sx / sum,
        y: sy / sum,
        sum,
    }
}

/// (scene, Mapping node Z rotation in degrees) of every Cycles orientation reference
/// `cycles_<scene>_r<deg>.exr`; the two scenes differ in the camera only.
const ORIENT_CASES: &[(&str, f32)] = &[
    ("orient_a", 0.0),
    ("orient_a", 40.0),
    ("orient_a", 135.0),
    ("orient_b", -90.0),
];

#[test]
fn one_hot_map_lands_where_cycles_puts_it_for_every_turn() {
    let dir = scratch::fresh("blender-env-orient");
    let mut failures = Vec::new();
    for &(scene, deg) in ORIENT_CASES {
        let reference = highlight(&models().join(format!("cycles_{scene}_r{deg}.exr")));
        let out = dir.join(format!("{scene}_r{deg}.exr"));
        render(&format!("{scene}.gltf"), "onehot.exr", 1.0, deg, 64, &out);
        let h = highlight(&out);
        let miss = (h.x - reference.x).hypot(h.y - reference.y);
        let ratio = h.sum / reference.sum;
        eprintln!(
            "{scene} turned {deg}°: snell ({:.2}, {:.2}), Cycles ({:.2}, {:.2}): {miss:.3} px apart; \
             highlight sum {ratio:.4} of Cycles'",
            h.x, h.y, reference.x, reference.y
        );
        if miss > 1.0 {
            failures.push(format!(
                "{scene} {deg}°: {miss:.2} px from Cycles' highlight"
            ));
        }
        // A perfect white mirror reflects the blob unchanged: its light must be all there.
        if (ratio - 1.0).abs() > 0.03 {
            failures.push(format!(
                "{scene} {deg}°: highlight sum {ratio:.4} of Cycles'"
            ));
        }
        // The opposite turn must land elsewhere, or the sign would be untested.
        if deg != 0.0 {
            let out = dir.join(format!("{scene}_r{deg}_opposite.exr"));
            render(&format!("{scene}.gltf"), "onehot.exr", 1.0, -deg, 64, &out);
            let o = highlight(&out);
            let off = (o.x - reference.x).hypot(o.y - reference.y);
            eprintln!("{scene} turned {}° instead: {off:.1} px from Cycles'", -deg);
            if off < 10.0 {
                failures.push(format!(
                    "{scene} {deg}°: the opposite turn lands only {off:.1} px away"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn sky_lit_spheres_match_cycles() {
    let out = scratch::fresh("blender-env-agree").join("agree.exr");
    render("agree.gltf", "sky.exr", 1.5, 60.0, 256, &out);
    let m = compare_files(&out, models().join("cycles_agree.exr")).unwrap();
    eprintln!(
        "agree at 256 spp vs Cycles: brightness ratio {:.4}, block error {:.4}, relMSE {:.3e}",
        m.brightness_ratio, m.block_rel_error, m.rel_mse
    );
    // The thresholds: mean brightness within 2 %, 8×8-block error below 2 %.
    metrics::assert_within("agree", &m, 0.02, 0.02);
}
