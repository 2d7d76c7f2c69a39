//! MTL materials onto snell's [`Material`] (the mapping is described on [`map_material`]).

use glam::Vec3;

use crate::scene::{Alpha, Bsdf, Material, MaterialTextures, SMOOTH_ROUGHNESS};

fn v3(c: [f32; 3]) -> Vec3 {
    Vec3::from_array(c)
}

/// A number or colour that tobj leaves in `unknown_param` (already checked by [`scan_mtl`]).
fn param(m: &tobj::Material, key: &str) -> Option<Vec<f32>> {
    let v = m.unknown_param.get(key)?;
    v.split_whitespace().map(|t| t.parse().ok()).collect()
}

fn param1(m: &tobj::Material, key: &str) -> Option<f32> {
    param(m, key).and_then(|v| v.first().copied())
}

fn param3(m: &tobj::Material, key: &str) -> Option<Vec3> {
    match param(m, key)?.as_slice() {
        [r, g, b] => Some(Vec3::new(*r, *g, *b)),
        [x] => Some(Vec3::splat(*x)),
        _ => None,
    }
}

/// A colour for display: one number when grey.
fn fmt3(c: Vec3) -> String {
    if c.x == c.y && c.y == c.z {
        format!("{}", c.x)
    } else {
        format!("{} {} {}", c.x, c.y, c.z)
    }
}

/// Clamps a reflectance to [0, 1], noting it when that changes it.
fn unit_colour(c: Vec3, key: &str, notes: &mut Vec<String>) -> Vec3 {
    let k = c.clamp(Vec3::ZERO, Vec3::ONE);
    if k != c {
        notes.push(format!("{key} {} clamped to [0, 1]", fmt3(c)));
    }
    k
}

/// Maps one MTL material onto snell's model.
///
/// - Blender's PBR extension (`Pr` or `Pm` present) decides when present: `Pm` ≥ 0.5 →
///   a metal of colour Kd and roughness `Pr` (the mirror when smooth); else a non-zero `Tf` →
///   glass of index Ni and roughness `Pr`, tinted by Kd (Blender's base colour, which also
///   tints Cycles' transmission); else Diffuse(Kd).
/// - Classic MTL: `illum` 3 or 5 → Mirror(Ks); 4, 6 or 7 → Dielectric(Ni) tinted by `Tf`
///   (white without); anything else → Diffuse(Kd).
/// - Emission is `Ke`; without a non-zero `Ke`, an ambient `Ka` above 1 is read as emission
///   (some classic scenes mark lights that way), with a warning.
///
/// What the mapping loses goes into [`Material::notes`]; warnings go to `warnings` (a classic
/// material that looks like glass but has no transmission, a black mirror, Ka read as light).
pub(super) fn map_material(m: &tobj::Material, warnings: &mut Vec<String>) -> Material {
    let name = m.name.clone();
    let mut notes = Vec::new();
    let pr = param1(m, "Pr");
    let pm = param1(m, "Pm");
    let pbr = pr.is_some() || pm.is_some();
    let tf = param3(m, "Tf");
    let ks_raw = m.specular.map(v3);
    let ks = ks_raw.unwrap_or(Vec3::ZERO);
    let kd = match m.diffuse.map(v3) {
        Some(c) => unit_colour(c, "Kd", &mut notes),
        // Blender writes map_Kd without Kd when a texture alone gives the colour.
        None if m.diffuse_texture.is_some() => Vec3::ONE,
        None => {
            notes.push("no Kd: albedo 0.8".into());
            Vec3::splat(0.8)
        }
    };
    let dissolve = m
        .dissolve
        .or_else(|| param1(m, "Tr").map(|tr| 1.0 - tr))
        .unwrap_or(1.0);
    let ior = |notes: &mut Vec<String>, warnings: &mut Vec<String>| match m.optical_density {
        Some(n) if n > 0.0 => n,
        Some(n) => {
            warnings.push(format!(
                "material '{name}': Ni {n} is not a positive index of refraction: 1.5 used"
            ));
            1.5
        }
        None => {
            notes.push("no Ni: ior 1.5".into());
            1.5
        }
    };

    let bsdf = if pbr {
        let pm = pm.unwrap_or(0.0);
        let pr = pr.unwrap_or(0.0);
        let transmits = tf.is_some_and(|t| t.max_element() > 0.0);
        let smooth_note = |notes: &mut Vec<String>| {
            if pr > 0.0 && pr < SMOOTH_ROUGHNESS {
                notes.push(format!("Pr {pr} rendered smooth"));
            }
        };
        if pm >= 0.5 {
            if pm < 1.0 {
                notes.push(format!("Pm {pm} rendered as a full metal"));
            }
            smooth_note(&mut notes);
            Bsdf::metal(kd, pr)
        } else if transmits {
            let t = tf.unwrap_or(Vec3::ONE);
            if t.min_element() < 1.0 {
                notes.push(format!(
                    "Tf {}: partial transmission rendered as full glass",
                    fmt3(t)
                ));
            }
            if pm > 0.0 {
                notes.push(format!("Pm {pm} ignored: glass"));
            }
            smooth_note(&mut notes);
            Bsdf::glass(ior(&mut notes, warnings), kd, pr)
        } else {
            if pm > 0.0 {
                notes.push(format!("Pm {pm} below 0.5 rendered as non-metal"));
            }
            // Blender writes Principled's Specular IOR Level as Ks (0.5: F0 from Ni unchanged,
            // 0: none): the dielectric layer over the Kd base, as for glTF.
            let level = ks.max_element().clamp(0.0, 1.0);
            let n = m.optical_density.filter(|n| *n > 0.0).unwrap_or(1.5);
            Bsdf::non_metal(kd, n, 2.0 * level, Vec3::ONE, pr)
        }
    } else {
        let illum = m.illumination_model.unwrap_or(2);
        match illum {
            3 | 5 => {
                if ks_raw.is_none() || ks.max_element() <= 0.0 {
                    warnings.push(format!(
                        "material '{name}': illum {illum} (mirror) with a black Ks reflects nothing"
                    ));
                }
                if kd.max_element() > 0.0 {
                    notes.push(format!("Kd {} dropped: mirror (illum {illum})", fmt3(kd)));
                }
                if illum == 5 {
                    notes.push("illum 5 Fresnel reflection rendered as constant Ks".into());
                }
                Bsdf::Mirror {
                    color: unit_colour(ks, "Ks", &mut notes),
                }
            }
            4 | 6 | 7 => {
                if kd.max_element() > 0.0 || ks.max_element() > 0.0 {
                    notes.push(format!(
                        "Kd {} / Ks {} ignored: smooth glass, reflection by Fresnel (illum {illum})",
                        fmt3(kd),
                        fmt3(ks)
                    ));
                }
                Bsdf::Dielectric {
                    ior: ior(&mut notes, warnings),
                    tint: unit_colour(tf.unwrap_or(Vec3::ONE), "Tf", &mut notes),
                }
            }
            _ => {
                if illum > 2 {
                    notes.push(format!("illum {illum} not modelled: diffuse"));
                }
                if illum == 2 && ks.max_element() > 0.0 {
                    // As Blender's OBJ importer reads it: Specular IOR Level = mean Ks,
                    // roughness = 1 − √(Ns / 1000).
                    let level = ((ks.x + ks.y + ks.z) / 3.0).clamp(0.0, 1.0);
                    let ns = m.shininess.unwrap_or(0.0).clamp(0.0, 1000.0);
                    let roughness = 1.0 - (ns / 1000.0).sqrt();
                    notes.push(format!(
                        "Ks {} Ns {ns}: a dielectric layer of level {level:.2} and roughness \
                         {roughness:.2} over Kd (Blender's OBJ import)",
                        fmt3(ks)
                    ));
                    let n = m.optical_density.filter(|n| *n > 1.0).unwrap_or(1.5);
                    Bsdf::non_metal(kd, n, 2.0 * level, Vec3::ONE, roughness)
                } else {
                    Bsdf::Diffuse { albedo: kd }
                }
            }
        }
    };

    let is_glass = bsdf.transmits();
    // `d` is coverage (Blender's importer reads it as Principled alpha); glass transmits by
    // its own model.
    let alpha = if dissolve < 1.0 && !is_glass {
        Alpha::Blend {
            factor: dissolve.clamp(0.0, 1.0),
        }
    } else {
        Alpha::Opaque
    };
    if !pbr && !is_glass {
        let named = name.to_ascii_lowercase().contains("glass");
        if named || dissolve < 1.0 {
            let why = if named {
                "its name".to_string()
            } else {
                format!("d {dissolve}")
            };
            warnings.push(format!(
                "material '{name}' looks like glass ({why}) but has no transmission \
                 (illum 4, 6 or 7): rendered opaque. Blender's classic MTL export drops \
                 transmission; export with PBR extensions to keep it"
            ));
        }
    }

    let emission = match m.emissive.map(v3) {
        Some(e) if e.max_element() > 0.0 => e.max(Vec3::ZERO),
        _ => match m.ambient.map(v3) {
            Some(a) if a.max_element() > 1.0 => {
                warnings.push(format!(
                    "material '{name}': Ka {} above 1 with no Ke: interpreted as emission",
                    fmt3(a)
                ));
                a.max(Vec3::ZERO)
            }
            _ => Vec3::ZERO,
        },
    };

    let mut textures: Vec<String> = [
        ("map_Ka", &m.ambient_texture),
        ("map_Ks", &m.specular_texture),
        ("bump", &m.normal_texture),
        ("map_Ns", &m.shininess_texture),
        ("map_d", &m.dissolve_texture),
    ]
    .iter()
    .filter_map(|(k, t)| t.as_ref().map(|t| format!("{k} '{t}'")))
    .collect();
    let mut extra: Vec<_> = m
        .unknown_param
        .iter()
        .filter(|(k, _)| k.starts_with("map_") || matches!(k.as_str(), "disp" | "decal" | "refl"))
        .map(|(k, v)| format!("{k} '{v}'"))
        .collect();
    extra.sort();
    textures.extend(extra);
    if !textures.is_empty() {
        let list = textures.join(", ");
        notes.push(format!("only map_Kd is rendered; ignored: {list}"));
        warnings.push(format!(
            "material '{name}': only map_Kd is rendered; ignored: {list}"
        ));
    }
    for (key, what) in [
        ("Ps", "sheen"),
        ("Pc", "clearcoat"),
        ("aniso", "anisotropy"),
    ] {
        if let Some(v) = param1(m, key).filter(|v| *v > 0.0) {
            notes.push(format!("{key} {v} ({what}) not modelled"));
        }
    }

    Material {
        name,
        bsdf,
        emission,
        double_sided: true,
        // The loader sets it from `LoadOptions::two_sided_emitters`.
        two_sided_emission: false,
        absorption: Vec3::ZERO,
        alpha,
        notes,
        textures: MaterialTextures::default(),
        pbr: None,
    }
}
