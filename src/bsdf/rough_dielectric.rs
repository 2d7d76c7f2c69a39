//! Placeholder until the rough dielectric lands (the interface the dispatch calls).
use glam::{Vec2, Vec3};

use super::microfacet::Ggx;
use super::BsdfSample;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughDielectric {
    pub eta: f32,
    pub tint: Vec3,
    pub ggx: Ggx,
}

impl RoughDielectric {
    pub fn eval(&self, _wo: Vec3, _wi: Vec3) -> (Vec3, f32) {
        (Vec3::ZERO, 0.0)
    }
    pub fn sample(&self, _wo: Vec3, _u1: f32, _u: Vec2) -> Option<BsdfSample> {
        None
    }
}
