//! What sampling any emitter returns.

use glam::Vec3;

/// A light sample seen from a shading point.
#[derive(Clone, Copy, Debug)]
pub struct LightSample {
    /// Unit direction from the shading point towards the light.
    pub wi: Vec3,
    /// Point on the light (for a shadow ray), or `None` for a directional light.
    pub target: Option<Vec3>,
    /// Incident radiance (area lights) or irradiance-at-normal-incidence (punctual lights),
    /// already divided by the pdf (including the selection probability).
    pub weight: Vec3,
    /// Solid-angle pdf including selection; 0 for delta lights (no MIS).
    pub pdf: f32,
}
