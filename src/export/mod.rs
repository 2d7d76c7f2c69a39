//! Scene export to other renderers.
pub mod mitsuba;
