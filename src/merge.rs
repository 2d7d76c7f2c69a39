//! `snell merge`: assembles the parts of a frame rendered on several machines — tiles
//! (`--crop`/`--tile`) and sample batches (`--sample-range`) — into one image.
//!
//! Tiles are copied, so a tiled render merges to the single-machine image bit for bit.
//! Sample batches of the same window carry their exact fixed-point sums (`render
//! --sample-range` writes them): the merge adds those and divides once, exactly as the
//! single-process render does, so batches merge bit for bit too. Batches without sums (a plain
//! `--spp N` render used as samples 0..N) are averaged weighted by their sample counts (the
//! `snell.spp` header attribute) in f64 instead, which agrees to about 1e-7, with a warning.

use std::path::{Path, PathBuf};

use crate::film::Film;
use crate::output::exr::{read_film, Aovs};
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
    let mut spp_total = None;
    for (w, batch) in &mut windows {
        batch.sort_by_key(|f| f.first_sample);
        let mut next = batch[0].first_sample;
        for f in batch.iter() {
            if f.first_sample != next {
                return Err(Error::Usage(format!(
                    "window {w:?}: sample ranges do not join (a batch starts at sample {}, expected {next})",
                    f.first_sample
                )));
            }
            next = f.first_sample + f.spp;
        }
        let range = (batch[0].first_sample, next);
        match spp_total {
            None => spp_total = Some(range),
            Some(r) if r == range => {}
            Some(r) => {
                return Err(Error::Usage(format!(
                    "window {w:?} has samples {}..{} but another window has {}..{}",
                    range.0, range.1, r.0, r.1
                )))
            }
        }
    }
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
        return Err(Error::Usage(format!(
            "the parts' windows overlap or leave holes in {x0},{y0},{x1},{y1}"
        )));
    }
    let mut out = Film::new(fw, fh, [x0, y0, x1, y1]);
    out.spp = s1 - s0;
    out.first_sample = s0;
    if all_sums {
        out.sums = vec![Default::default(); out.beauty.len()];
    }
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
                    if batch.len() > 1 {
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
                    continue;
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
    Ok(Merged {
        film: out,
        aovs: *aovs,
        warnings,
    })
}

fn mismatch(p: &Path, first: &Path, what: String) -> Error {
    Error::Usage(format!(
        "{} does not fit {}: {what}",
        p.display(),
        first.display()
    ))
}
