//! The input layout shared by the fuzz targets and the regression test
//! (`tests/fuzz_regressions.rs` includes this file).

/// Separates the main file from the bytes its external references resolve to.
pub const MARKER: &[u8] = b"\0SNELL-FUZZ-RESOURCE\0";

/// `(main file, resource)`: split at the first [`MARKER`]; no marker, no resource.
pub fn split(data: &[u8]) -> (&[u8], &[u8]) {
    match data.windows(MARKER.len()).position(|w| w == MARKER) {
        Some(i) => (&data[..i], &data[i + MARKER.len()..]),
        None => (data, &[]),
    }
}
