//! `snell merge`: assembles the parts of a frame rendered on several machines — tiles
//! (`--crop`/`--tile`) and sample batches (`--sample-range`) — into one image.
//!
//! Tiles are copied, so a tiled render merges to the single-machine image bit for bit.
//! Sample batches of the same window carry their exact fixed-point sums (`render
//! --sample-range` writes them): the merge adds those and divides once, exactly as the
//! single-process render does, so batches merge bit for bit too. Batches without sums (a plain
//! `--spp N` render used as samples 0..N) are averaged weighted by their sample counts (the
//! `snell.spp` header attribute) in f64 instead, which agrees to about 1e-7, with a warning.
//!
//! Cryptomatte tables are copied from tiles and, over sample batches, merged by coverage
//! weighted by each batch's sample count ([`crate::cryptomatte`]).
//!
//! Parts must also come from the same render: the seed, integrator, max depth, camera and
//! scene recorded in their headers ([`Provenance`]) must agree.

use std::path::{Path, PathBuf};

use crate::cryptomatte::{IdCounts, Matte};
use crate::film::{resolve_passes, Film, PassSums, Provenance};
use crate::output::exr::{
    read_film, Aovs, ATTR_CAMERA, ATTR_INTEGRATOR, ATTR_MAX_DEPTH, ATTR_SAMPLER, ATTR_SCENE,
    ATTR_SEED,
};
use crate::{Error, Result};

/// A merged frame.
#[derive(Clone, Debug)]
pub struct Merged {
    /// The frame; its `sums` are filled when every part had them.
    pub film: Film,
    /// The layers every part has.
    pub aovs: Aovs,
    /// Recoverable oddities (batches merged inexactly).
    pub warnings: Vec<String>,
}

/// Merges the part files into one film, or says which part does not fit.
pub fn merge(parts: &[PathBuf]) -> Result<Merged> {
    if parts.is_empty() {
        return Err(Error::Usage("merge needs at least one part".into()));
    }
    let mut films = Vec::new();
    for p in parts {
        films.push((p.clone(), read_film(p)?));
    }
    let mut warnings = Vec::new();
    let all_sums = films.iter().all(|(_, (f, _))| !f.sums.is_empty());
    let (first_path, (first, aovs)) = &films[0];
    let (fw, fh) = (first.full_width, first.full_height);
    for (p, (f, a)) in &films {
        if (f.full_width, f.full_height) != (fw, fh) {
            return Err(mismatch(
                p,
                first_path,
                format!("image size {}×{} vs {fw}×{fh}", f.full_width, f.full_height),
            ));
        }
        if a != aovs {
            return Err(mismatch(p, first_path, "different layers".into()));
        }
    }
    let provenance = check_provenance(&films, &mut warnings)?;

    // ---- group sample batches by window; check that their sample ranges tile 0..n ----
    let mut windows: Vec<([u32; 4], Vec<&Film>)> = Vec::new();
    let mut names: Vec<([u32; 4], Vec<&Path>)> = Vec::new();
    for (p, (f, _)) in &films {
        match windows
            .iter_mut()
            .zip(&mut names)
            .find(|((w, _), _)| *w == f.window)
        {
            Some(((_, v), (_, n))) => {
                v.push(f);
                n.push(p);
            }
            None => {
                windows.push((f.window, vec![f]));
                names.push((f.window, vec![p]));
            }
        }
    }
    let mut spp_total: Option<((u32, u32), &Path)> = None;
    for ((w, batch), (_, paths)) in windows.iter_mut().zip(&mut names) {
        let mut order: Vec<usize> = (0..batch.len()).collect();
        order.sort_by_key(|&i| batch[i].first_sample);
        *batch = order.iter().map(|&i| batch[i]).collect();
        *paths = order.iter().map(|&i| paths[i]).collect();
        let mut next = batch[0].first_sample;
        for (i, f) in batch.iter().enumerate() {
            if f.first_sample != next {
                let prev = paths[i - 1];
                return Err(partial(prev, batch[i - 1]).unwrap_or_else(|| {
                    Error::Usage(format!(
                        "window {w:?}: samples {next}..{} are in no part: {} ends at {next}, {} starts at {}",
                        f.first_sample,
                        prev.display(),
                        paths[i].display(),
                        f.first_sample
                    ))
                }));
            }
            next = f.first_sample + f.spp;
        }
        // A partial part is refused unless other parts hold the samples it lacks (rendered
        // as one more batch, docs/farm.md).
        for (f, p) in batch.iter().zip(paths.iter()) {
            if f.requested_spp.is_some_and(|r| f.first_sample + r > next) {
                if let Some(e) = partial(p, f) {
                    return Err(e);
                }
            }
        }
        let range = (batch[0].first_sample, next);
        match spp_total {
            None => spp_total = Some((range, paths[0])),
            Some((r, _)) if r == range => {}
            Some((r, other)) => {
                return Err(mismatch(
                    paths[0],
                    other,
                    format!(
                        "its window {w:?} has samples {}..{} in all, the other's {}..{} \
                         (a sample batch is missing)",
                        range.0, range.1, r.0, r.1
                    ),
                ))
            }
        }
    }
    let spp_total = spp_total.map(|(r, _)| r);
    let (s0, s1) = spp_total.unwrap_or((0, 1));

    // ---- the union of the windows must be a rectangle covered exactly once ----
    let x0 = windows.iter().map(|(w, _)| w[0]).min().unwrap_or(0);
    let y0 = windows.iter().map(|(w, _)| w[1]).min().unwrap_or(0);
    let x1 = windows.iter().map(|(w, _)| w[2]).max().unwrap_or(0);
    let y1 = windows.iter().map(|(w, _)| w[3]).max().unwrap_or(0);
    let area: u64 = windows
        .iter()
        .map(|(w, _)| (w[2] - w[0]) as u64 * (w[3] - w[1]) as u64)
        .sum();
    if area != (x1 - x0) as u64 * (y1 - y0) as u64 {
        return Err(hole_or_overlap(&windows, &names, [x0, y0, x1, y1]));
    }
    if [x0, y0, x1, y1] != [0, 0, fw, fh] {
        // A crop is a legitimate result (`--crop`), but so is a farm whose edge tiles are
        // missing from the list: say which it is.
        warnings.push(format!(
            "the parts cover pixels {x0}..{x1} × {y0}..{y1} of the {fw}×{fh} image: the result \
             is that crop (if the whole frame was meant, the parts at its edges are missing)"
        ));
    }
    let mut out = Film::new(fw, fh, [x0, y0, x1, y1]);
    out.spp = s1 - s0;
    out.first_sample = s0;
    out.provenance = provenance;
    if all_sums {
        out.sums = vec![Default::default(); out.beauty.len()];
    }
    let passes = aovs.light_passes != 0;
    let pass_sums = passes && films.iter().all(|(_, (f, _))| !f.pass_sums.is_empty());
    if passes {
        out.passes = vec![[[0.0; 3]; 11]; out.beauty.len()];
        if pass_sums {
            out.pass_sums = vec![Default::default(); out.beauty.len()];
        }
    }
    out.mattes = first
        .mattes
        .iter()
        .map(|m| Matte {
            kind: m.kind,
            manifest: m.manifest.clone(),
            pixels: vec![IdCounts::default(); out.beauty.len()],
        })
        .collect();
    let mut ranks_full = false;
    let ow = out.width();
    for ((w, batch), (_, paths)) in windows.iter().zip(&names) {
        let n: f64 = batch.iter().map(|f| f.spp as f64).sum();
        let bw = w[2] - w[0];
        let exact = batch.iter().all(|f| !f.sums.is_empty());
        if batch.len() > 1 && !exact {
            let without: Vec<String> = batch
                .iter()
                .zip(paths)
                .filter(|(f, _)| f.sums.is_empty())
                .map(|(_, p)| p.display().to_string())
                .collect();
            warnings.push(format!(
                "window {w:?}: {} carry no exact sums (not rendered with --sample-range): \
                 their batches are averaged in floating point, close to but not bit-identical \
                 with a single render",
                without.join(", ")
            ));
        }
        for y in w[1]..w[3] {
            for x in w[0]..w[2] {
                let src = ((y - w[1]) * bw + (x - w[0])) as usize;
                let dst = ((y - y0) * ow + (x - x0)) as usize;
                // Cryptomatte: the batches' sample counts per id add up (their coverages
                // weighted by their sample counts, as the specification merges ranks).
                for (k, m) in out.mattes.iter_mut().enumerate() {
                    let px = &mut m.pixels[dst];
                    for f in batch.iter() {
                        let part = &f.mattes[k].pixels[src];
                        ranks_full |=
                            batch.len() > 1 && part.entries().len() >= aovs.crypto_ranks as usize;
                        px.merge(part);
                    }
                }
                if exact {
                    let mut sum = batch[0].sums[src];
                    for f in &batch[1..] {
                        sum = sum.checked_add(&f.sums[src]).ok_or_else(|| {
                            Error::Usage(format!(
                                "window {w:?}: the sample sums overflow (too many samples)"
                            ))
                        })?;
                    }
                    if all_sums {
                        out.sums[dst] = sum;
                    }
                    let exact_passes = passes && batch.iter().all(|f| !f.pass_sums.is_empty());
                    if exact_passes {
                        let mut p = batch[0].pass_sums[src];
                        for f in &batch[1..] {
                            p = p.checked_add(&f.pass_sums[src]).ok_or_else(|| {
                                Error::Usage(format!(
                                    "window {w:?}: the pass sums overflow (too many samples)"
                                ))
                            })?;
                        }
                        if pass_sums {
                            out.pass_sums[dst] = p;
                        }
                        if batch.len() > 1 {
                            let (light, color) = p.to_f64();
                            out.passes[dst] = resolve_passes(light, color, out.spp as f64);
                        }
                    }
                    if batch.len() > 1 && (exact_passes || !passes) {
                        out.resolve_pixel(dst, &sum, out.spp);
                        continue;
                    }
                }
                if batch.len() == 1 {
                    let f = batch[0];
                    out.beauty[dst] = f.beauty[src];
                    if aovs.albedo {
                        out.albedo[dst] = f.albedo[src];
                    }
                    if aovs.normal {
                        out.normal[dst] = f.normal[src];
                    }
                    if aovs.depth {
                        out.depth[dst] = f.depth[src];
                    }
                    if passes {
                        out.passes[dst] = f.passes[src];
                    }
                    continue;
                }
                if passes {
                    out.passes[dst] = average_passes(batch, src);
                }
                let avg = |get: &dyn Fn(&Film) -> f32| -> f32 {
                    (batch
                        .iter()
                        .map(|f| get(f) as f64 * f.spp as f64)
                        .sum::<f64>()
                        / n) as f32
                };
                for c in 0..4 {
                    out.beauty[dst][c] = avg(&|f| f.beauty[src][c]);
                }
                if aovs.albedo {
                    for c in 0..3 {
                        out.albedo[dst][c] = avg(&|f| f.albedo[src][c]);
                    }
                }
                if aovs.normal {
                    let mut v = [0.0f32; 3];
                    for (c, vc) in v.iter_mut().enumerate() {
                        *vc = avg(&|f| f.normal[src][c]);
                    }
                    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    out.normal[dst] = if len > 0.0 {
                        v.map(|c| c / len)
                    } else {
                        [0.0; 3]
                    };
                }
                if aovs.depth {
                    let hit: Vec<&&Film> =
                        batch.iter().filter(|f| f.depth[src].is_finite()).collect();
                    let nh: f64 = hit.iter().map(|f| f.spp as f64).sum();
                    out.depth[dst] = if hit.is_empty() {
                        f32::INFINITY
                    } else {
                        (hit.iter()
                            .map(|f| f.depth[src] as f64 * f.spp as f64)
                            .sum::<f64>()
                            / nh) as f32
                    };
                }
            }
        }
    }
    if ranks_full {
        warnings.push(format!(
            "Cryptomatte: some pixels of a sample batch fill all {} ranks, so ids beyond them \
             were not recorded (the specification's limit): their mattes may differ slightly \
             from a single render's (render with a larger --cryptomatte-ranks to avoid it)",
            aovs.crypto_ranks
        ));
    }
    Ok(Merged {
        film: out,
        aovs: *aovs,
        warnings,
    })
}

/// The light-path passes of pixel `src` of sample batches that carry no exact sums: the sums
/// each batch's passes were divided from, recovered in f64 (direct and indirect light times
/// their colour, everything times the sample count), added and divided again.
fn average_passes(batch: &[&Film], src: usize) -> [[f32; 3]; 11] {
    let mut light = [[0.0f64; 3]; 8];
    let mut color = [[0.0f64; 3]; 3];
    for f in batch {
        let (p, n) = (&f.passes[src], f.spp as f64);
        for (k, &i) in PassSums::LIGHT.iter().enumerate() {
            for c in 0..3 {
                // Direct and indirect (k < 6) were divided by their lobe's colour.
                let scale = if k < 6 {
                    p[PassSums::COLOR[k / 2]][c] as f64
                } else {
                    1.0
                };
                light[k][c] += p[i][c] as f64 * scale * n;
            }
        }
        for (k, &i) in PassSums::COLOR.iter().enumerate() {
            for c in 0..3 {
                color[k][c] += p[i][c] as f64 * n;
            }
        }
    }
    let n: f64 = batch.iter().map(|f| f.spp as f64).sum();
    resolve_passes(light, color, n)
}

/// A [`Provenance`] field: its header attribute, what makes it differ, its value as text.
type Field = (
    &'static str,
    &'static str,
    fn(&Provenance) -> Option<String>,
);

const FIELDS: [Field; 6] = [
    (ATTR_SEED, "--seed", |p| p.seed.map(|v| v.to_string())),
    (ATTR_SAMPLER, "--sampler", |p| p.sampler.clone()),
    (ATTR_INTEGRATOR, "--integrator", |p| p.integrator.clone()),
    (ATTR_MAX_DEPTH, "--max-depth", |p| {
        p.max_depth.map(|v| v.to_string())
    }),
    (
        ATTR_CAMERA,
        "camera (--camera, --look-from, --look-at, --up, --fov)",
        |p| p.camera.map(|v| format!("{v:016x}")),
    ),
    (
        ATTR_SCENE,
        "scene (the scene file or what it loads, --scene, --point-light, --background, \
         --env, --film-transparent, --light-units, --no-auto-spheres)",
        |p| p.scene.map(|v| format!("{v:016x}")),
    ),
];

/// Refuses a part whose seed, sampler, integrator, max depth, camera or scene differs from
/// another part's, naming both files and the attribute. Parts from an older snell, which did
/// not record these, are let through with a warning. Returns what the merged file can claim: the
/// fields every part records (they are then equal).
fn check_provenance(
    films: &[(PathBuf, (Film, Aovs))],
    warnings: &mut Vec<String>,
) -> Result<Provenance> {
    for (name, cause, get) in FIELDS {
        let mut reference: Option<(&Path, String)> = None;
        for (p, (f, _)) in films {
            let Some(v) = get(&f.provenance) else {
                continue;
            };
            match &reference {
                None => reference = Some((p, v)),
                Some((rp, rv)) if *rv != v => {
                    return Err(mismatch(
                        p,
                        rp,
                        format!("{name} {v} vs {rv}: rendered with a different {cause}"),
                    ))
                }
                Some(_) => {}
            }
        }
    }
    let unrecorded: Vec<String> = films
        .iter()
        .filter(|(_, (f, _))| {
            FIELDS
                .iter()
                .any(|(_, _, get)| get(&f.provenance).is_none())
        })
        .map(|(p, _)| p.display().to_string())
        .collect();
    if !unrecorded.is_empty() {
        warnings.push(format!(
            "{} do not record the seed, sampler, integrator, max depth, camera and scene (written by an \
             older snell): merged without checking that every part was rendered with the same",
            unrecorded.join(", ")
        ));
    }
    let (_, (first, _)) = &films[0];
    let mut common = first.provenance.clone();
    for (_, (f, _)) in &films[1..] {
        let p = &f.provenance;
        if p.seed.is_none() {
            common.seed = None;
        }
        if p.sampler.is_none() {
            common.sampler = None;
        }
        if p.integrator.is_none() {
            common.integrator = None;
        }
        if p.max_depth.is_none() {
            common.max_depth = None;
        }
        if p.camera.is_none() {
            common.camera = None;
        }
        if p.scene.is_none() {
            common.scene = None;
        }
    }
    Ok(common)
}

/// Names what is wrong with windows that do not tile `bounds` exactly: two parts that overlap,
/// or the first pixel no part covers (a missing part).
fn hole_or_overlap(
    windows: &[([u32; 4], Vec<&Film>)],
    names: &[([u32; 4], Vec<&Path>)],
    bounds: [u32; 4],
) -> Error {
    for (i, (a, _)) in windows.iter().enumerate() {
        for (j, (b, _)) in windows.iter().enumerate().skip(i + 1) {
            if a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3] {
                return mismatch(
                    names[j].1[0],
                    names[i].1[0],
                    format!("its window {b:?} overlaps the other's {a:?}"),
                );
            }
        }
    }
    let [x0, y0, x1, y1] = bounds;
    for y in y0..y1 {
        let mut spans: Vec<(u32, u32)> = windows
            .iter()
            .filter(|(w, _)| w[1] <= y && y < w[3])
            .map(|(w, _)| (w[0], w[2]))
            .collect();
        spans.sort_unstable();
        let mut x = x0;
        for (a, b) in spans {
            if a > x {
                break;
            }
            x = x.max(b);
        }
        if x < x1 {
            return Error::Usage(format!(
                "pixel ({x}, {y}) is in no part's window (the parts span {x0},{y0},{x1},{y1}): \
                 a part is missing"
            ));
        }
    }
    Error::Usage(format!(
        "the parts' windows overlap or leave holes in {x0},{y0},{x1},{y1}"
    ))
}

/// The error for a part interrupted before it took all its samples, or `None` if it is whole.
fn partial(p: &Path, f: &Film) -> Option<Error> {
    let want = f.requested_spp.filter(|&r| r > f.spp)?;
    let (a, n) = (f.first_sample, f.spp);
    Some(Error::Usage(format!(
        "{} is a partial part: samples {a}..{} of the {a}..{} it was to render (interrupted, \
         e.g. a pre-empted job); render it again, or samples {}..{} as one more batch",
        p.display(),
        a + n,
        a + want,
        a + n,
        a + want
    )))
}

fn mismatch(p: &Path, first: &Path, what: String) -> Error {
    Error::Usage(format!(
        "{} does not fit {}: {what}",
        p.display(),
        first.display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::exr::write_exr;

    /// A complete part of a 4×4 image: `window`, samples `first..first + spp`, with sums.
    fn part(dir: &Path, name: &str, window: [u32; 4], first: u32, spp: u32) -> (PathBuf, Film) {
        let mut f = Film::new(4, 4, window);
        f.first_sample = first;
        f.spp = spp;
        f.sums = vec![Default::default(); f.beauty.len()];
        (dir.join(name), f)
    }

    fn write(parts: &[(PathBuf, Film)]) -> Vec<PathBuf> {
        for (p, f) in parts {
            write_exr(p, f, Aovs::default(), false).unwrap();
        }
        parts.iter().map(|(p, _)| p.clone()).collect()
    }

    fn refused(parts: &[(PathBuf, Film)]) -> String {
        match merge(&write(parts)) {
            Err(e @ Error::Usage(_)) => e.to_string(),
            other => panic!("expected a refusal, got {:?}", other.map(|m| m.film.window)),
        }
    }

    #[test]
    fn a_partial_or_missing_part_is_refused_by_name() {
        let dir = std::env::temp_dir().join(format!("snell-merge-partial-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (top, bottom) = ([0, 0, 4, 2], [0, 2, 4, 4]);
        let whole = || {
            vec![
                part(&dir, "t0.exr", top, 0, 4),
                part(&dir, "t1.exr", top, 4, 4),
                part(&dir, "b0.exr", bottom, 0, 4),
                part(&dir, "b1.exr", bottom, 4, 4),
            ]
        };
        assert!(merge(&write(&whole())).is_ok());

        // Batch 4..8 of the bottom tile stopped after 2 samples: named as partial, whether it
        // is the last batch of its window or followed by a gap.
        let mut parts = whole();
        parts[3].1.spp = 2;
        parts[3].1.requested_spp = Some(4);
        let err = refused(&parts);
        let name = dir.join("b1.exr").display().to_string();
        assert!(
            err.contains(&format!(
                "{name} is a partial part: samples 4..6 of the 4..8"
            )),
            "{err}"
        );
        let mut parts = whole();
        parts[2].1.spp = 1;
        parts[2].1.requested_spp = Some(4);
        let err = refused(&parts);
        assert!(
            err.contains("b0.exr is a partial part: samples 0..1"),
            "{err}"
        );
        // ... and is accepted with the samples it lacks as one more batch.
        let mut parts = whole();
        parts[3].1.spp = 2;
        parts[3].1.requested_spp = Some(4);
        parts.push(part(&dir, "b1b.exr", bottom, 6, 2));
        assert_eq!(merge(&write(&parts)).unwrap().film.spp, 8);

        // A missing batch, and a missing tile between two others, name a part or the pixel.
        let mut parts = whole();
        parts.remove(3);
        let err = refused(&parts);
        assert!(
            err.contains("b0.exr does not fit") && err.contains("a sample batch is missing"),
            "{err}"
        );
        // A set without its last tile merges as a crop, with a warning that says so.
        let mut parts = whole();
        parts.truncate(2);
        let m = merge(&write(&parts)).unwrap();
        assert_eq!(m.film.window, top);
        assert!(
            m.warnings
                .iter()
                .any(|w| w.contains("pixels 0..4 × 0..2 of the 4×4 image")),
            "{:?}",
            m.warnings
        );
        let full = merge(&write(&whole())).unwrap();
        assert!(
            !full.warnings.iter().any(|w| w.contains("cover pixels")),
            "{:?}",
            full.warnings
        );
        let parts = vec![
            part(&dir, "r0.exr", [0, 0, 4, 1], 0, 4),
            part(&dir, "r2.exr", [0, 2, 4, 4], 0, 4),
        ];
        let err = refused(&parts);
        assert!(err.contains("pixel (0, 1) is in no part's window"), "{err}");
        let parts = vec![
            part(&dir, "o0.exr", [0, 0, 4, 3], 0, 4),
            part(&dir, "o1.exr", [0, 2, 4, 4], 0, 4),
        ];
        let err = refused(&parts);
        assert!(
            err.contains("o1.exr does not fit") && err.contains("overlaps"),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
