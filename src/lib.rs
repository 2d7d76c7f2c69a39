//! snell: a CPU raytracer for glTF and OBJ scenes that writes linear HDR EXR.
//!
//! Data flows one way: [`scene`] loaders → the plain-data scene IR → [`accel`] (one obvhs BVH
//! over triangles and spheres) → [`integrator`] (Whitted, path) → [`film`] → [`output`].

pub mod accel;
pub mod compare;
pub mod error;
pub mod export;
pub mod film;
pub mod integrator;
pub mod merge;
pub mod output;
pub mod render;
pub mod sampling;
pub mod scene;

pub use error::{Error, Result};
