//! The human-readable summary `snell info` prints.

use std::fmt::Write;

use super::{Alpha, Bsdf, Light, Metal, RoughGlass, Scene};

/// Describes counts, bounds, cameras, lights, materials (with how they were mapped) and
/// which meshes became analytic spheres.
pub fn describe(s: &Scene) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "scene: {}", s.source);
    let _ = writeln!(
        o,
        "geometry: {} meshes, {} triangles, {} analytic spheres",
        s.meshes.len(),
        s.triangle_count(),
        s.spheres.len()
    );
    if !s.instances.is_empty() {
        let _ = writeln!(
            o,
            "instances: {} of {} shared meshes (counted in the triangles once each), {} triangles \
             as the camera sees them",
            s.instances.len(),
            s.prototypes.len(),
            s.seen_triangle_count()
        );
    }
    if let Some((lo, hi)) = s.bounds() {
        let off = s.world_offset;
        let _ = writeln!(
            o,
            "bounds: ({:.4}, {:.4}, {:.4}) .. ({:.4}, {:.4}, {:.4})",
            lo.x as f64 + off.x,
            lo.y as f64 + off.y,
            lo.z as f64 + off.z,
            hi.x as f64 + off.x,
            hi.y as f64 + off.y,
            hi.z as f64 + off.z
        );
    }
    let w = |v: glam::Vec3| {
        let p = v.as_dvec3() + s.world_offset;
        format!("({:.4}, {:.4}, {:.4})", p.x, p.y, p.z)
    };
    let _ = writeln!(o, "cameras: {}", s.cameras.len());
    for (i, c) in s.cameras.iter().enumerate() {
        let _ = writeln!(
            o,
            "  [{i}] '{}' at {} looking ({:.3}, {:.3}, {:.3}), yfov {:.2}°{}",
            c.name,
            w(c.position),
            c.forward.x,
            c.forward.y,
            c.forward.z,
            c.yfov.to_degrees(),
            c.aspect
                .map(|a| format!(", aspect {a:.4}"))
                .unwrap_or_default()
        );
    }
    let _ = writeln!(o, "lights: {}", s.lights.len());
    for (i, l) in s.lights.iter().enumerate() {
        let line = match *l {
            Light::Point {
                position,
                intensity,
            } => format!(
                "point at {} intensity {:?} W/sr",
                w(position),
                intensity.to_array()
            ),
            Light::Spot(s) => format!(
                "spot at {} towards ({:.3}, {:.3}, {:.3}) intensity {:?} W/sr, cone {:.1}°..{:.1}°",
                w(s.position),
                s.direction.x,
                s.direction.y,
                s.direction.z,
                s.intensity.to_array(),
                s.inner.to_degrees(),
                s.outer.to_degrees()
            ),
            Light::Directional {
                direction,
                irradiance,
            } => format!(
                "directional towards ({:.3}, {:.3}, {:.3}) irradiance {:?} W/m²",
                direction.x,
                direction.y,
                direction.z,
                irradiance.to_array()
            ),
        };
        let _ = writeln!(o, "  [{i}] {line}");
    }
    if s.environment.is_black() {
        let _ = writeln!(
            o,
            "environment: none (glTF and OBJ carry none: --env FILE.exr|.hdr or --background R,G,B)"
        );
    } else {
        let _ = writeln!(o, "environment: {}", s.environment.describe());
    }
    let _ = writeln!(o, "materials: {}", s.materials.len());
    for (i, m) in s.materials.iter().enumerate() {
        let kind = match m.bsdf {
            Bsdf::Diffuse { albedo } => format!("diffuse albedo {:?}", albedo.to_array()),
            Bsdf::Mirror { color } => format!("mirror colour {:?}", color.to_array()),
            Bsdf::Dielectric { ior, tint } => {
                format!("dielectric ior {ior} tint {:?}", tint.to_array())
            }
            Bsdf::Conductor(Metal {
                f0,
                roughness,
                ggx,
                coat,
            }) => format!(
                "rough conductor (GGX, {}) F0 {:?} roughness {roughness} (α {:.4}){}",
                ggx.name(),
                f0.to_array(),
                roughness * roughness,
                coat_text(coat)
            ),
            Bsdf::Layered(p) => format!(
                "dielectric GGX layer ({}, ior {}, specular {} × {:?}, roughness {}) over \
                 diffuse base {:?}, layered as Cycles' Principled{}",
                p.ggx.name(),
                p.ior,
                p.specular,
                p.specular_color.to_array(),
                p.roughness,
                p.base.to_array(),
                coat_text(p.coat)
            ),
            Bsdf::RoughDielectric(RoughGlass {
                ior,
                tint,
                roughness,
                ggx,
            }) => format!(
                "rough dielectric (GGX, {}) ior {ior} tint {:?} roughness {roughness} (α {:.4})",
                ggx.name(),
                tint.to_array(),
                roughness * roughness
            ),
        };
        let emit = if m.is_emissive() {
            let faces = if m.two_sided_emission {
                "both faces"
            } else {
                "the front face"
            };
            format!(", emits {:?} W/(m²·sr) from {faces}", m.emission.to_array())
        } else {
            String::new()
        };
        let sides = if m.double_sided {
            "two-sided"
        } else {
            "one-sided"
        };
        let cover = match m.alpha {
            Alpha::Opaque => String::new(),
            Alpha::Mask { factor, cutoff } => {
                format!(", alpha MASK (factor {factor}, cut-off {cutoff})")
            }
            Alpha::Blend { factor } => format!(", alpha BLEND (factor {factor})"),
            Alpha::Light => ", a light's surface (only its emission is there: rays pass it)".into(),
        };
        let _ = writeln!(o, "  [{i}] '{}': {kind}{emit}, {sides}{cover}", m.name);
        for (slot, r, channel) in m.textures.slots() {
            let Some(t) = s.textures.get(r.texture as usize) else {
                continue;
            };
            let transform = if r.transform == crate::scene::TextureRef::IDENTITY {
                String::new()
            } else {
                format!(", uv transform {:?}", r.transform.map(|v| v.to_array()))
            };
            let channel = channel.map_or(String::new(), |c| format!(" {c:?}"));
            let _ = writeln!(
                o,
                "       {slot} × texture '{}'{channel} ({}×{}, wrap {:?}/{:?}, {:?}{transform})",
                t.name, t.width, t.height, r.wrap[0], r.wrap[1], r.filter
            );
        }
        for n in &m.notes {
            let _ = writeln!(o, "       note: {n}");
        }
    }
    if !s.spheres.is_empty() {
        let _ = writeln!(o, "analytic spheres:");
        for sp in &s.spheres {
            let _ = writeln!(
                o,
                "  '{}' centre {} radius {:.6} material {}",
                sp.name,
                w(sp.center),
                sp.radius,
                sp.material
            );
        }
    }
    for m in &s.meshes {
        let _ = writeln!(
            o,
            "mesh '{}': {} triangles, material {}",
            m.name,
            m.indices.len(),
            m.material
        );
    }
    if !s.warnings.is_empty() {
        let _ = writeln!(o, "warnings:");
        for wn in &s.warnings {
            let _ = writeln!(o, "  {wn}");
        }
    }
    o
}

/// A clear coat, for a material's line.
fn coat_text(c: super::Coat) -> String {
    if c.is_some() {
        format!(
            ", under a clear coat (weight {}, roughness {}, ior 1.5)",
            c.weight, c.roughness
        )
    } else {
        String::new()
    }
}
