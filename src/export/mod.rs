//! Scene export to other renderers.
mod images;
pub mod mitsuba;
