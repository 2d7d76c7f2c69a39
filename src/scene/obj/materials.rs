//! MTL materials onto snell's [`Material`] (the mapping is described on [`map_material`]).

use glam::Vec3;

use super::textures::{Request, Slot};
use crate::scene::{Alpha, Bsdf, Coat, Material, MaterialTextures, Pbr, SMOOTH_ROUGHNESS};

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

/// A statement tobj keeps in `unknown_param` (`map_Pr`, `norm`…), its keyword matched without
/// regard to case.
fn unknown<'m>(m: &'m tobj::Material, key: &str) -> Option<&'m String> {
    m.unknown_param
        .iter()
        .find(|(k, _)| k.eq_ignore_ascii_case(key))
        .map(|(_, v)| v)
}

/// Blender's default Coat Roughness, which its importer keeps when `Pcr` is absent.
const COAT_ROUGHNESS: f32 = 0.03;

/// Maps one MTL material onto snell's model, and lists the map statements to bind
/// (`textures`), each multiplying its factor here.
///
/// - Blender's PBR extension (`Pr`, `Pm`, `map_Pr` or `map_Pm` present: Blender writes `Pr`,
///   or `map_Pr` when an image gives the roughness, for every material) decides when present:
///   `Pm` ≥ 0.5 → a metal of colour Kd and roughness `Pr` (the mirror when smooth); else a
///   non-zero `Tf` → glass of index Ni and roughness `Pr`, tinted by Kd (Blender's base
///   colour, which also tints Cycles' transmission); else the dielectric layer of level `Ks`
///   over Kd. `map_Pr` and `map_Pm` (data) make the model vary per hit ([`Material::pbr`]):
///   roughness `Pr` × `map_Pr`, metalness `Pm` × `map_Pm`, a factor being 1 when absent.
///   Blender's importer lets a map replace the number, and its exporter writes one or the
///   other, never both, so its files read the same either way; the MTL spec multiplies, which
///   is what a file with both says.
/// - `Pc` is a clear coat of weight `Pc` / 4 and roughness `Pcr`: Blender's exporter writes
///   4 × Coat Weight (Principled v1's clearcoat scale) and its importer divides by 4.
///   `Ps` (sheen) and `aniso` (anisotropy) are not rendered: a note and a warning.
/// - Classic MTL: `illum` 3 or 5 → Mirror(Ks); 4, 6 or 7 → Dielectric(Ni) tinted by `Tf`
///   (white without); anything else → Diffuse(Kd), with `Ks`/`Ns` a glossy layer.
/// - `d` (else 1 − `Tr`) is coverage, times `map_d`; glass ignores both.
/// - `norm`, else `map_Bump`/`bump` (Blender writes its Normal Map node's image so, strength
///   `-bm`, and reads it back as one), is a tangent-space normal map.
/// - Emission is `Ke`; without a non-zero `Ke`, an ambient `Ka` above 1 is read as emission
///   (some classic scenes mark lights that way), with a warning.
///
/// What the mapping loses goes into [`Material::notes`]; warnings go to `warnings` (a classic
/// material that looks like glass but has no transmission, a black mirror, Ka read as light,
/// what is not rendered).
pub(super) fn map_material(
    m: &tobj::Material,
    warnings: &mut Vec<String>,
) -> (Material, Vec<Request>) {
    let name = m.name.clone();
    let mut notes = Vec::new();
    let mut requests = Vec::new();
    let mut request = |slot, key, spec: &String| {
        requests.push(Request {
            slot,
            key,
            spec: spec.clone(),
        })
    };
    let pr = param1(m, "Pr");
    let pm = param1(m, "Pm");
    let map_pr = unknown(m, "map_Pr");
    let map_pm = unknown(m, "map_Pm");
    let pbr_ext = pr.is_some() || pm.is_some() || map_pr.is_some() || map_pm.is_some();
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
    if let Some(spec) = &m.diffuse_texture {
        request(Slot::BaseColor, "map_Kd", spec);
    }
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

    let mut pbr = None;
    let bsdf = if pbr_ext {
        let pm_f = pm.unwrap_or(if map_pm.is_some() { 1.0 } else { 0.0 });
        let pr_f = pr.unwrap_or(if map_pr.is_some() { 1.0 } else { 0.0 });
        for (key, v, map) in [("Pr", pr, map_pr), ("Pm", pm, map_pm)] {
            if let (Some(v), Some(_)) = (v, map) {
                if v != 1.0 {
                    notes.push(format!(
                        "{key} {v} × map_{key} (Blender's importer would use the map alone)"
                    ));
                }
            }
        }
        let transmits = tf.is_some_and(|t| t.max_element() > 0.0);
        // Per hit, transmission decides before metalness (`Pbr::model`): with a metalness
        // map, Tf makes the whole material glass.
        let glass = transmits && (pm_f < 0.5 || map_pm.is_some());
        let smooth_note = |notes: &mut Vec<String>| {
            if map_pr.is_none() && pr_f > 0.0 && pr_f < SMOOTH_ROUGHNESS {
                notes.push(format!("Pr {pr_f} rendered smooth"));
            }
        };
        // Blender writes Principled's Specular IOR Level as Ks (0.5: F0 from Ni unchanged,
        // 0: none): the dielectric layer over the Kd base, as for glTF.
        let level = ks.max_element().clamp(0.0, 1.0);
        let n = m.optical_density.filter(|n| *n > 0.0).unwrap_or(1.5);
        let mut p = Pbr {
            base: kd,
            metallic: pm_f,
            roughness: pr_f,
            ior: n,
            transmission: 0.0,
            specular: 2.0 * level,
            specular_color: Vec3::ONE,
            coat: Coat::NONE,
            ggx: Default::default(),
        };
        let b = if glass {
            let t = tf.unwrap_or(Vec3::ONE);
            if t.min_element() < 1.0 {
                notes.push(format!(
                    "Tf {}: partial transmission rendered as full glass",
                    fmt3(t)
                ));
            }
            if map_pm.is_some() {
                notes.push("map_Pm ignored: Tf makes it glass".into());
            } else if pm_f > 0.0 {
                notes.push(format!("Pm {pm_f} ignored: glass"));
            }
            smooth_note(&mut notes);
            p.ior = ior(&mut notes, warnings);
            p.transmission = 1.0;
            Bsdf::glass(p.ior, kd, pr_f)
        } else if pm_f >= 0.5 {
            if map_pm.is_none() && pm_f < 1.0 {
                notes.push(format!("Pm {pm_f} rendered as a full metal"));
            }
            if transmits {
                notes.push(format!("Tf ignored: Pm {pm_f} makes it a metal"));
            }
            smooth_note(&mut notes);
            Bsdf::metal(kd, pr_f)
        } else {
            if pm_f > 0.0 {
                notes.push(format!("Pm {pm_f} below 0.5 rendered as non-metal"));
            }
            Bsdf::non_metal(kd, n, 2.0 * level, Vec3::ONE, pr_f)
        };
        if let Some(spec) = map_pr {
            request(Slot::Roughness, "map_Pr", spec);
        }
        if let Some(spec) = map_pm.filter(|_| !glass) {
            request(Slot::Metallic, "map_Pm", spec);
        }
        pbr = Some(p);
        b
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

    // Pcr without Pc is Blender's default coat roughness on an uncoated material.
    let mut coat = match param1(m, "Pc").filter(|v| *v > 0.0) {
        None => Coat::NONE,
        Some(pc) => {
            let pcr = param1(m, "Pcr");
            let roughness = pcr.unwrap_or(COAT_ROUGHNESS).clamp(0.0, 1.0);
            let weight = (pc / 4.0).min(1.0);
            notes.push(format!(
                "Pc {pc}: clear coat of weight {weight} (Pc / 4, as Blender's OBJ importer \
                 reads it) and roughness {roughness}{}",
                if pcr.is_none() {
                    " (no Pcr: Blender's default)"
                } else {
                    ""
                }
            ));
            if pc > 4.0 {
                notes.push(format!("Pc {pc} above 4: coat weight 1"));
            }
            Coat { weight, roughness }
        }
    };
    if coat.is_some() && bsdf.transmits() {
        notes.push("Pc ignored: glass keeps no clear coat".into());
        coat = Coat::NONE;
    }
    let bsdf = bsdf.with_coat(coat);
    if let Some(p) = &mut pbr {
        p.coat = coat;
    }
    let not_rendered = |notes: &mut Vec<String>, warnings: &mut Vec<String>, t: String| {
        warnings.push(format!("material '{name}': {t}"));
        notes.push(t);
    };
    if let Some(v) = param1(m, "Ps").filter(|v| *v > 0.0) {
        not_rendered(&mut notes, warnings, format!("Ps {v} (sheen) not rendered"));
    }
    if let Some(v) = param1(m, "aniso").filter(|v| *v > 0.0) {
        let rotation = param1(m, "anisor")
            .map(|r| format!(", rotation anisor {r}"))
            .unwrap_or_default();
        not_rendered(
            &mut notes,
            warnings,
            format!("aniso {v} (anisotropy{rotation}) not rendered: the roughness is isotropic"),
        );
    }

    let is_glass = bsdf.transmits();
    // `d` is coverage (Blender's importer reads it as Principled alpha, `map_d` as the image's
    // alpha); glass transmits by its own model.
    let alpha = if (dissolve < 1.0 || m.dissolve_texture.is_some()) && !is_glass {
        Alpha::Blend {
            factor: dissolve.clamp(0.0, 1.0),
        }
    } else {
        Alpha::Opaque
    };
    if let Some(spec) = &m.dissolve_texture {
        if is_glass {
            notes.push("map_d ignored: glass transmits by its own model".into());
        } else {
            if dissolve < 1.0 {
                notes.push(format!(
                    "d {dissolve} × map_d (Blender's importer would use the map alone)"
                ));
            }
            request(Slot::Alpha, "map_d", spec);
        }
    }
    if !pbr_ext && !is_glass {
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

    // `norm` is the PBR extension's normal map; a `bump` beside it is then the classic height
    // map. Alone, `map_Bump`/`bump` is read as Blender reads it: a normal map.
    match (unknown(m, "norm"), &m.normal_texture) {
        (Some(spec), bump) => {
            request(Slot::Normal, "norm", spec);
            if let Some(b) = bump {
                not_rendered(
                    &mut notes,
                    warnings,
                    format!(
                        "bump '{b}' not rendered: norm gives the normal map (a bump map beside \
                         it is a height map)"
                    ),
                );
            }
        }
        (None, Some(spec)) => request(Slot::Normal, "map_Bump", spec),
        (None, None) => {}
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

    let mut ignored: Vec<String> = [
        ("map_Ka", &m.ambient_texture),
        ("map_Ks", &m.specular_texture),
        ("map_Ns", &m.shininess_texture),
    ]
    .iter()
    .filter_map(|(k, t)| t.as_ref().map(|t| format!("{k} '{t}'")))
    .collect();
    let mut extra: Vec<_> = m
        .unknown_param
        .iter()
        .filter(|(k, _)| {
            let k = k.to_ascii_lowercase();
            (k.starts_with("map_") && k != "map_pr" && k != "map_pm")
                || matches!(k.as_str(), "disp" | "decal" | "refl")
        })
        .map(|(k, v)| format!("{k} '{v}'"))
        .collect();
    extra.sort();
    ignored.extend(extra);
    if !ignored.is_empty() {
        let list = ignored.join(", ");
        not_rendered(
            &mut notes,
            warnings,
            format!("textures not rendered: {list}"),
        );
    }

    (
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
            // Kept only if a data map makes the model vary (the loader decides).
            pbr,
        },
        requests,
    )
}
