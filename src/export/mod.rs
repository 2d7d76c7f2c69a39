//! Scene export to other renderers.
pub mod gltf;
mod images;
pub mod mitsuba;
