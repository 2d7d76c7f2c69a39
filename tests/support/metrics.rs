//! Assertions on the `snell::compare::Metrics` of an image against another renderer's (Cycles
//! in `tests/blender*.rs`, Mitsuba in `tests/mitsuba*.rs` and `support/mitsuba.rs`): each
//! criterion once, the tolerance the caller's. Included with `#[path]`.

#![allow(dead_code)]

use snell::compare::Metrics;

/// No non-finite pixel in either image.
pub fn assert_finite(label: &str, m: &Metrics) {
    assert_eq!(
        (m.nonfinite_test, m.nonfinite_ref),
        (0, 0),
        "{label}: non-finite pixels"
    );
}

/// Mean brightness within `tol` of the reference's (as a ratio).
pub fn assert_brightness(label: &str, m: &Metrics, tol: f64) {
    assert!(
        (m.brightness_ratio - 1.0).abs() <= tol,
        "{label}: mean brightness ratio {:.4}, off by more than {:.1} %",
        m.brightness_ratio,
        tol * 100.0
    );
}

/// Mean 8×8-block relative error at most `tol`.
pub fn assert_block_error(label: &str, m: &Metrics, tol: f64) {
    assert!(
        m.block_rel_error <= tol,
        "{label}: 8×8-block relative error {:.4} > {tol} (the tests against Mitsuba keep a \
         heatmap.png beside the images)",
        m.block_rel_error
    );
}

/// All of the above: the criteria with its tolerances.
pub fn assert_within(label: &str, m: &Metrics, brightness_tol: f64, block_tol: f64) {
    assert_finite(label, m);
    assert_brightness(label, m, brightness_tol);
    assert_block_error(label, m, block_tol);
}
