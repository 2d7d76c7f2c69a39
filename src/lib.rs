//! snell: a CPU raytracer for glTF and OBJ scenes that writes linear HDR EXR.
//!
//! Data flows one way: [`scene`] loaders → the plain-data scene IR → [`accel`] (one obvhs BVH
//! over triangles and spheres) → [`integrator`] (Whitted, path; sampling the [`bsdf`]s and
//! the [`light`]s) → [`film`] → [`output`]. [`cryptomatte`] holds the ID mattes' ids and ranks,
//! filled by the render loop and written by the output.

// `!(x > 0.0)` is deliberate throughout: it is also true for NaN, which must be rejected too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod accel;
pub mod bench;
pub mod bsdf;
pub mod compare;
pub mod cryptomatte;
pub mod error;
pub mod export;
pub mod film;
pub mod fingerprint;
pub mod integrator;
pub mod light;
pub mod memory;
pub mod merge;
pub mod output;
pub mod plot;
pub mod render;
pub mod sampling;
pub mod scene;
pub mod simd;

pub use error::{Error, Result};
