//! What to render (resolved camera, size, sampling) and the parallel pixel loop that renders it.

use glam::Vec3;

use crate::scene::{Camera, Scene};

/// Which light-transport algorithm to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum IntegratorKind {
    /// Direct light at diffuse hits, delta BSDFs followed recursively (no indirect diffuse).
    Whitted,
    /// Unbiased path tracing with next-event estimation and MIS.
    #[default]
    Path,
}

/// A scene with everything needed to render it, resolved from files and flags.
#[derive(Clone, Debug)]
pub struct Setup {
    pub scene: Scene,
    pub camera: Camera,
    pub width: u32,
    pub height: u32,
    pub spp: u32,
    pub integrator: IntegratorKind,
    pub max_depth: u32,
    pub seed: u64,
}

/// Convenience for tests and tools: a point light in W/sr.
pub fn point_light(position: Vec3, intensity: Vec3) -> crate::scene::Light {
    crate::scene::Light::Point {
        position,
        intensity,
    }
}
