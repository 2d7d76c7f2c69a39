//! The film: per-pixel averages of the camera samples, beauty plus the compositing layers.

/// A rendered image region with its layers, row-major, top row first.
#[derive(Clone, Debug)]
pub struct Film {
    /// Size of the full image this film is (a part of).
    pub full_width: u32,
    pub full_height: u32,
    /// The rendered region `[x0, y0, x1, y1)` in full-image pixels.
    pub window: [u32; 4],
    /// Samples per pixel actually taken.
    pub spp: u32,
    /// Index of the first sample of the stream this film holds (sample ranges for farms).
    pub first_sample: u32,
    /// Linear RGB + coverage alpha.
    pub beauty: Vec<[f32; 4]>,
    pub albedo: Vec<[f32; 3]>,
    /// World-space shading normal of the first hit (average over samples that hit).
    pub normal: Vec<[f32; 3]>,
    /// Camera distance of the first hit (average over samples that hit), ∞ where none hit.
    pub depth: Vec<f32>,
}

impl Film {
    /// An empty (black) film for the window.
    pub fn new(full_width: u32, full_height: u32, window: [u32; 4]) -> Self {
        let n = ((window[2] - window[0]) * (window[3] - window[1])) as usize;
        Film {
            full_width,
            full_height,
            window,
            spp: 0,
            first_sample: 0,
            beauty: vec![[0.0; 4]; n],
            albedo: vec![[0.0; 3]; n],
            normal: vec![[0.0; 3]; n],
            depth: vec![f32::INFINITY; n],
        }
    }

    /// Width of the window.
    pub fn width(&self) -> u32 {
        self.window[2] - self.window[0]
    }

    /// Height of the window.
    pub fn height(&self) -> u32 {
        self.window[3] - self.window[1]
    }

    /// Count of non-finite beauty values (a render must have none).
    pub fn nonfinite_count(&self) -> usize {
        self.beauty
            .iter()
            .flatten()
            .filter(|v| !v.is_finite())
            .count()
    }

    /// Mean of the beauty RGB over all pixels.
    pub fn mean_rgb(&self) -> [f64; 3] {
        let mut m = [0.0f64; 3];
        for p in &self.beauty {
            for c in 0..3 {
                m[c] += p[c] as f64;
            }
        }
        let n = self.beauty.len().max(1) as f64;
        m.map(|v| v / n)
    }
}
