//! Punctual lights (point, spot, directional): sampled deterministically, one direction each.

use glam::Vec3;

use super::sample::LightSample;
use crate::scene::Light;

/// Samples a punctual light from `p`: the sample and the distance to the light.
/// `weight` is the irradiance at normal incidence (I/d² for point and spot, E for directional).
/// Always inlined: it runs at every shading point of a scene with punctual lights, and as a
/// call it made the render loop spill its vector registers.
#[inline(always)]
pub fn sample_punctual(light: &Light, p: Vec3, _scene_radius: f32) -> Option<(LightSample, f32)> {
    match *light {
        Light::Point {
            position,
            intensity,
        } => towards(position, p, |_, dist2| Some(intensity / dist2)),
        Light::Spot(s) => towards(s.position, p, |wi, dist2| {
            let f = spot_falloff(-wi.dot(s.direction), s.inner, s.outer);
            if f <= 0.0 {
                return None;
            }
            Some(s.intensity * (f / dist2))
        }),
        Light::Directional {
            direction,
            irradiance,
        } => Some((
            LightSample {
                wi: -direction,
                target: None,
                weight: irradiance,
                pdf: 0.0,
            },
            f32::INFINITY,
        )),
    }
}

/// The sample of a light at `position` seen from `p`, with `weight(wi, dist²)` the irradiance
/// at normal incidence it sends along the unit direction `wi` (`None`: none). `None` too when
/// `p` is at the light.
#[inline(always)]
fn towards(
    position: Vec3,
    p: Vec3,
    weight: impl FnOnce(Vec3, f32) -> Option<Vec3>,
) -> Option<(LightSample, f32)> {
    let d = position - p;
    let dist2 = d.length_squared();
    if !(dist2 > 0.0) {
        return None;
    }
    let dist = dist2.sqrt();
    let wi = d / dist;
    Some((
        LightSample {
            wi,
            target: Some(position),
            weight: weight(wi, dist2)?,
            pdf: 0.0,
        },
        dist,
    ))
}

/// Cycles' spot profile (`spot_light_attenuation` in its kernel/light/spot.h): a smoothstep
/// in the cosine, from 0 at `outer` to 1 at cos(outer) + (1 − cos(outer))·blend, where
/// blend = 1 − inner/outer is Blender's Spot Blend as its glTF importer reads the cone (the
/// exporter writes inner = outer·(1 − blend)). Full inside `inner` (1 − cos is convex), so it
/// also honours the glTF cones of other tools; `inner == outer` is a hard edge.
#[inline]
pub fn spot_falloff(cos_theta: f32, inner: f32, outer: f32) -> f32 {
    let cos_outer = outer.cos();
    if cos_theta <= cos_outer {
        return 0.0;
    }
    let blend = 1.0 - inner / outer;
    if !(blend > 0.0) {
        return 1.0;
    }
    // 1 − cos(outer) as 2 sin²(outer/2): no cancellation for narrow cones.
    let s = (0.5 * outer).sin();
    let x = ((cos_theta - cos_outer) / (2.0 * s * s * blend)).min(1.0);
    x * x * (3.0 - 2.0 * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_profile_is_cycles_smoothstep_in_the_cosine() {
        let inner = 10f32.to_radians();
        let outer = 30f32.to_radians();
        let blend = 1.0 - inner / outer;
        let (co, top) = (outer.cos(), outer.cos() + (1.0 - outer.cos()) * blend);
        assert_eq!(spot_falloff(1.0, inner, outer), 1.0);
        assert_eq!(spot_falloff(inner.cos(), inner, outer), 1.0);
        assert_eq!(spot_falloff(top + 1e-6, inner, outer), 1.0);
        assert_eq!(spot_falloff(40f32.to_radians().cos(), inner, outer), 0.0);
        assert_eq!(spot_falloff(co, inner, outer), 0.0);
        // Halfway through the band in the cosine: smoothstep(½) = ½; a quarter: 5/32.
        let at = |t: f32| spot_falloff(co + t * (top - co), inner, outer);
        assert!((at(0.5) - 0.5).abs() < 1e-3, "{}", at(0.5));
        assert!((at(0.25) - 5.0 / 32.0).abs() < 1e-3, "{}", at(0.25));
        // Equal cones: a hard edge.
        assert_eq!(spot_falloff((outer - 1e-3).cos(), outer, outer), 1.0);
        assert_eq!(spot_falloff((outer + 1e-3).cos(), outer, outer), 0.0);
    }
}
