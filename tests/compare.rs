//! `snell::compare`: the metrics on images with known answers, EXR reading, the heat map.

use std::path::PathBuf;

use snell::compare::{compare, compare_files, read_rgb_exr, write_heatmap};

#[path = "support/scratch.rs"]
mod scratch;

fn tmp_dir(name: &str) -> PathBuf {
    scratch::fresh(&format!("snell-compare-{name}"))
}

/// A smooth, non-constant test image.
fn gradient(w: u32, h: u32) -> Vec<[f32; 3]> {
    (0..w * h)
        .map(|i| {
            let (x, y) = ((i % w) as f32, (i / w) as f32);
            [0.1 + x / w as f32, 0.2 + y / h as f32, 0.5]
        })
        .collect()
}

#[test]
fn identical_images_have_zero_error() {
    let img = gradient(37, 21);
    let m = compare(&img, &img, 37, 21);
    assert_eq!(m.rmse, 0.0);
    assert_eq!(m.rel_mse, 0.0);
    assert_eq!(m.mae, 0.0);
    assert_eq!(m.block_rel_error, 0.0);
    assert_eq!(m.brightness_ratio, 1.0);
    assert_eq!((m.nonfinite_test, m.nonfinite_ref), (0, 0));
    assert_eq!((m.width, m.height), (37, 21));
}

#[test]
fn constant_offset_gives_the_expected_numbers() {
    let (w, h) = (16u32, 16u32);
    let reference = vec![[1.0f32, 1.0, 1.0]; (w * h) as usize];
    let test = vec![[1.1f32, 1.1, 1.1]; (w * h) as usize];
    let m = compare(&test, &reference, w, h);
    let d = 1.1f32 as f64 - 1.0;
    assert!((m.rmse - d).abs() < 1e-12);
    assert!((m.mae - d).abs() < 1e-12);
    assert!((m.rel_mse - d * d / 1.01).abs() < 1e-12);
    assert!((m.brightness_ratio - 1.1f32 as f64).abs() < 1e-9);
    // Every block: |1.1 − 1| / (1 + 0.01·1).
    assert!((m.block_rel_error - d / 1.01).abs() < 1e-9, "{m:?}");
}

#[test]
fn errors_confined_to_one_block() {
    // A 16×16 image has four 8×8 blocks; double one block of a constant 0.5 image.
    let (w, h) = (16u32, 16u32);
    let reference = vec![[0.5f32; 3]; 256];
    let mut test = reference.clone();
    for y in 0..8 {
        for x in 0..8 {
            test[y * 16 + x] = [1.0; 3];
        }
    }
    let m = compare(&test, &reference, w, h);
    // Block error: one block of 4 is off by 0.5 / (0.5 + 0.005).
    assert!(
        (m.block_rel_error - 0.25 * 0.5 / 0.505).abs() < 1e-9,
        "{m:?}"
    );
    // A quarter of the pixels differ by 0.5.
    assert!((m.rmse - (0.25f64 * 0.25).sqrt()).abs() < 1e-9);
    assert!((m.mae - 0.125).abs() < 1e-9);
    assert!((m.brightness_ratio - 1.25).abs() < 1e-9);
}

#[test]
fn nonfinite_pixels_are_counted_and_excluded() {
    let reference = vec![[1.0f32; 3]; 64];
    let mut test = reference.clone();
    test[3] = [f32::NAN, 1.0, 1.0];
    test[5] = [1.0, f32::INFINITY, 1.0];
    let mut reference2 = reference.clone();
    reference2[7] = [f32::NEG_INFINITY, 0.0, 0.0];
    let m = compare(&test, &reference2, 8, 8);
    assert_eq!((m.nonfinite_test, m.nonfinite_ref), (2, 1));
    assert_eq!(m.rmse, 0.0);
    assert_eq!(m.block_rel_error, 0.0);
    assert!(m.to_json().contains("\"nonfinite_test\":2"));
}

#[test]
fn json_and_display_name_every_metric() {
    let a = gradient(8, 8);
    let b: Vec<[f32; 3]> = a.iter().map(|p| p.map(|c| c * 0.9)).collect();
    let m = compare(&a, &b, 8, 8);
    let json: serde_json::Value = serde_json::from_str(&m.to_json()).unwrap();
    for key in [
        "rmse",
        "rel_mse",
        "mae",
        "brightness_ratio",
        "block_rel_error",
        "nonfinite_test",
        "nonfinite_ref",
        "width",
        "height",
    ] {
        assert!(json.get(key).is_some(), "{key} missing in {json}");
    }
    assert!((json["brightness_ratio"].as_f64().unwrap() - m.brightness_ratio).abs() < 1e-12);
    let text = m.to_string();
    assert!(text.contains("RMSE") && text.contains("block"), "{text}");
}

#[test]
fn black_reference_gives_a_finite_json() {
    let black = vec![[0.0f32; 3]; 4];
    let grey = vec![[0.5f32; 3]; 4];
    let m = compare(&grey, &black, 2, 2);
    assert!(m.brightness_ratio.is_infinite());
    assert!(m.block_rel_error.is_finite());
    let json: serde_json::Value = serde_json::from_str(&m.to_json()).unwrap();
    assert!(json["brightness_ratio"].is_null());
    assert_eq!(compare(&black, &black, 2, 2).brightness_ratio, 1.0);
}

fn write_rgb(path: &std::path::Path, w: usize, h: usize, img: &[[f32; 3]]) {
    exr::prelude::write_rgb_file(path, w, h, |x, y| {
        let p = img[y * w + x];
        (p[0], p[1], p[2])
    })
    .unwrap();
}

#[test]
fn exr_round_trip() {
    let dir = tmp_dir("roundtrip");
    let img = gradient(13, 7);
    let path = dir.join("a.exr");
    write_rgb(&path, 13, 7, &img);
    let (w, h, back) = read_rgb_exr(&path).unwrap();
    assert_eq!((w, h), (13, 7));
    assert_eq!(back, img);
    let m = compare_files(&path, &path).unwrap();
    assert_eq!(m.rmse, 0.0);
}

#[test]
fn exr_with_layers_and_f16_reads_the_beauty() {
    use exr::prelude::*;
    let dir = tmp_dir("layers");
    let (w, h) = (4usize, 3usize);
    let flat = |f: &dyn Fn(usize) -> f32| FlatSamples::F32((0..w * h).map(f).collect());
    let half = |f: &dyn Fn(usize) -> f32| {
        FlatSamples::F16((0..w * h).map(|i| f16::from_f32(f(i))).collect())
    };
    // Channels in an order other than RGB, an extra layer first in the list, f16 beauty.
    let channels = AnyChannels::sort(SmallVec::from_vec(vec![
        AnyChannel::new("albedo.R", flat(&|_| 9.0)),
        AnyChannel::new("B", half(&|i| i as f32 * 0.25)),
        AnyChannel::new("A", flat(&|_| 1.0)),
        AnyChannel::new("G", half(&|_| 0.5)),
        AnyChannel::new("R", half(&|_| 2.0)),
    ]));
    let image = Image::from_channels((w, h), channels);
    let path = dir.join("layers.exr");
    image.write().to_file(&path).unwrap();
    let (rw, rh, px) = read_rgb_exr(&path).unwrap();
    assert_eq!((rw, rh), (4, 3));
    for (i, p) in px.iter().enumerate() {
        assert_eq!(*p, [2.0, 0.5, i as f32 * 0.25]);
    }
}

#[test]
fn exr_without_rgb_is_a_clear_error() {
    use exr::prelude::*;
    let dir = tmp_dir("norgb");
    let channels = AnyChannels::sort(SmallVec::from_vec(vec![AnyChannel::new(
        "Y",
        FlatSamples::F32(vec![1.0; 4]),
    )]));
    let path = dir.join("y.exr");
    Image::from_channels((2, 2), channels)
        .write()
        .to_file(&path)
        .unwrap();
    let err = read_rgb_exr(&path).unwrap_err().to_string();
    assert!(err.contains("y.exr") && err.contains("R, G and B"), "{err}");
    let err = read_rgb_exr(dir.join("missing.exr"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("missing.exr"), "{err}");
}

#[test]
fn size_mismatch_names_both_sizes() {
    let dir = tmp_dir("size");
    let (a, b) = (dir.join("a.exr"), dir.join("b.exr"));
    write_rgb(&a, 8, 4, &gradient(8, 4));
    write_rgb(&b, 4, 8, &gradient(4, 8));
    let err = compare_files(&a, &b).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("8×4") && msg.contains("4×8") && msg.contains("b.exr"),
        "{msg}"
    );
    assert!(err.is_bad_input());
}

#[test]
fn heatmap_is_a_png_with_a_legend() {
    let dir = tmp_dir("heat");
    let (w, h) = (32u32, 16u32);
    let reference = gradient(w, h);
    let mut test = reference.clone();
    test[5] = [f32::NAN; 3];
    test[40] = [5.0; 3];
    let out = dir.join("heat.png");
    std::fs::write(&out, b"old").unwrap();
    write_heatmap(&test, &reference, w, h, &out).unwrap();
    let img = image::open(&out).unwrap().to_rgb8();
    // The canvas is at least 200 wide (room for the labels) and taller than the image.
    assert_eq!(img.width(), 200);
    assert!(img.height() > h + 20);
    assert_eq!(img.get_pixel(5, 0).0, [255, 0, 255]);
    assert_eq!(img.get_pixel(8, 1).0, [253, 231, 37]);
    // Zero error is the dark end of the ramp.
    assert_eq!(img.get_pixel(0, 0).0, [68, 1, 84]);
    // No temporary files left behind.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());

    let err = write_heatmap(&test[..10], &reference, w, h, &out).unwrap_err();
    assert!(err.to_string().contains("pixels"));
}
