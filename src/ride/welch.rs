//! Welch power spectral density estimate (Hann window, 50 % overlap), streaming.
//!
//! Used to check the generated rail against its spectrum and to plot the PSD of a
//! simulated acceleration against the frequency-domain study. The density follows the
//! spec's convention, sigma^2 = (1/pi) int_0^inf S dOmega with Omega in rad per unit of
//! the sample spacing (rad/m for a rail sampled in metres, rad/s for a signal sampled in
//! seconds), so it is directly comparable with `TrackSpectrum::spatial`/`temporal`.
//! Per bin, S(Omega_k) = spacing |X_k|^2 / sum w_n^2 averaged over segments, with
//! X_k the DFT of the windowed segment (no mean removal: the signals here are zero-mean
//! and their lowest bins matter).
//!
//! Statistics: one bin of one segment is a chi-square with 2 degrees of freedom, so its
//! relative standard deviation is 1; averaging K segments with 50 % Hann overlap gives
//! a relative variance (1 + 2 rho^2) / K with rho = 1/6 (the window's half-overlap
//! correlation), and adjacent bins of a Hann periodogram are correlated with
//! coefficient 4/9 (second neighbours 1/36), which [`band_relative_std`] accounts for.

use nalgebra::Complex;

use crate::error::{Error, Range};

type C64 = Complex<f64>;

/// In-place iterative radix-2 FFT (forward, e^{-i 2 pi k n / N}); `data.len()` must be a
/// power of two.
pub fn fft_in_place(data: &mut [C64]) {
    let n = data.len();
    assert!(n.is_power_of_two(), "FFT length {n} is not a power of two");
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = if bits == 0 {
            0
        } else {
            i.reverse_bits() >> (usize::BITS - bits)
        };
        if j > i {
            data.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let step = -std::f64::consts::TAU / len as f64;
        let half = len / 2;
        let twiddles: Vec<C64> = (0..half)
            .map(|k| C64::from_polar(1.0, step * k as f64))
            .collect();
        for start in (0..n).step_by(len) {
            for k in 0..half {
                let a = data[start + k];
                let b = data[start + k + half] * twiddles[k];
                data[start + k] = a + b;
                data[start + k + half] = a - b;
            }
        }
        len *= 2;
    }
}

/// A Welch estimate: bins Omega_k = 2 pi k / (N spacing), k = 0 ..= N/2.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Angular frequency of each bin [rad per unit of the spacing].
    pub frequency: Vec<f64>,
    /// Density in the spec's (1/pi) convention [signal^2 / (rad per unit)].
    pub density: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
    /// Bin width [rad per unit].
    pub bin_width: f64,
}

/// Streaming Welch accumulator: push samples one by one (no need to hold a long record).
#[derive(Debug, Clone)]
pub struct Welch {
    spacing: f64,
    window: Vec<f64>,
    window_power: f64,
    pending: Vec<f64>,
    sum: Vec<f64>,
    segments: usize,
    scratch: Vec<C64>,
}

impl Welch {
    /// Segments of `segment_len` samples (a power of two, at least 8) spaced `spacing`.
    pub fn new(spacing: f64, segment_len: usize) -> Result<Self, Error> {
        Error::check("Welch sample spacing", spacing, Range::positive())?;
        if !(segment_len.is_power_of_two() && segment_len >= 8) {
            return Err(Error::parameter(
                "Welch segment length [samples]",
                segment_len as f64,
                Range::closed(8.0, f64::INFINITY).describe("a power of two, at least 8"),
            ));
        }
        // Periodic Hann window, the form whose DFT has the three taps 1/2, -1/4, -1/4
        // the bin-correlation figures above are derived from.
        let window: Vec<f64> = (0..segment_len)
            .map(|n| {
                let x = std::f64::consts::TAU * n as f64 / segment_len as f64;
                0.5 * (1.0 - x.cos())
            })
            .collect();
        let window_power = window.iter().map(|w| w * w).sum();
        Ok(Self {
            spacing,
            window,
            window_power,
            pending: Vec::with_capacity(segment_len),
            sum: vec![0.0; segment_len / 2 + 1],
            segments: 0,
            scratch: vec![C64::new(0.0, 0.0); segment_len],
        })
    }

    /// Adds one sample; a segment is transformed each time `segment_len / 2` new
    /// samples complete it.
    pub fn push(&mut self, sample: f64) {
        self.pending.push(sample);
        let n = self.window.len();
        if self.pending.len() == n {
            for ((z, &x), &w) in self.scratch.iter_mut().zip(&self.pending).zip(&self.window) {
                *z = C64::new(x * w, 0.0);
            }
            fft_in_place(&mut self.scratch);
            for (s, z) in self.sum.iter_mut().zip(&self.scratch) {
                *s += z.norm_sqr();
            }
            self.segments += 1;
            self.pending.drain(..n / 2);
        }
    }

    /// Adds many samples.
    pub fn extend(&mut self, samples: &[f64]) {
        for &x in samples {
            self.push(x);
        }
    }

    /// The average over the segments completed so far (an error before the first).
    pub fn estimate(&self) -> Result<Psd, Error> {
        if self.segments == 0 {
            return Err(Error::parameter(
                "Welch samples pushed",
                self.pending.len() as f64,
                Range::closed(self.window.len() as f64, f64::INFINITY)
                    .describe("at least one segment"),
            ));
        }
        let n = self.window.len();
        let bin_width = std::f64::consts::TAU / (n as f64 * self.spacing);
        let scale = self.spacing / (self.window_power * self.segments as f64);
        Ok(Psd {
            frequency: (0..=n / 2).map(|k| k as f64 * bin_width).collect(),
            density: self.sum.iter().map(|s| s * scale).collect(),
            segments: self.segments,
            bin_width,
        })
    }
}

/// Welch estimate of a whole record.
pub fn welch_psd(samples: &[f64], spacing: f64, segment_len: usize) -> Result<Psd, Error> {
    let mut w = Welch::new(spacing, segment_len)?;
    w.extend(samples);
    w.estimate()
}

/// Relative standard deviation of the mean of `bins` adjacent interior bins of a Welch
/// estimate over `segments` Hann segments with 50 % overlap, for a spectrum that is
/// smooth over the band (Gaussian signal, many segments):
/// sqrt((1 + 2/36) / K * (1 + 2 (4/9)(M-1)/M + 2 (1/36)(M-2)/M) / M).
pub fn band_relative_std(segments: usize, bins: usize) -> f64 {
    let k = segments as f64;
    let m = bins as f64;
    let overlap = 1.0 + 2.0 / 36.0;
    let mut adjacent = 1.0;
    if bins > 1 {
        adjacent += 2.0 * (4.0 / 9.0) * (m - 1.0) / m;
    }
    if bins > 2 {
        adjacent += 2.0 * (1.0 / 36.0) * (m - 2.0) / m;
    }
    (overlap * adjacent / (k * m)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::rng::Xoshiro256StarStar;

    #[test]
    fn fft_matches_direct_dft() {
        let n = 64;
        let x: Vec<C64> = (0..n)
            .map(|i| C64::new((i as f64 * 0.7).sin() + 0.1 * i as f64, (i as f64).cos()))
            .collect();
        let mut y = x.clone();
        fft_in_place(&mut y);
        for (k, yk) in y.iter().enumerate() {
            let direct: C64 = x
                .iter()
                .enumerate()
                .map(|(j, xj)| {
                    xj * C64::from_polar(1.0, -std::f64::consts::TAU * (k * j) as f64 / n as f64)
                })
                .sum();
            assert!((yk - direct).norm() < 1e-12, "bin {k}");
        }
    }

    /// White noise of variance v at spacing d has S = v d in the (1/pi) convention
    /// ((1/pi) * v d * pi/d = v). Averaging the 511 interior bins of 975 segments:
    /// relative std from `band_relative_std` 0.20 % (adjacent-bin correlation nearly
    /// doubles the variance of the bin mean); bound 4 standard deviations.
    #[test]
    fn white_noise_level_and_normalisation() {
        let mut rng = Xoshiro256StarStar::seed_from_u64(1);
        let (variance, spacing) = (4.0, 0.01);
        let samples: Vec<f64> = (0..250_000)
            .flat_map(|_| {
                let (a, b) = rng.normal_pair();
                [2.0 * a, 2.0 * b]
            })
            .collect();
        let psd = welch_psd(&samples, spacing, 1024).unwrap();
        let interior = &psd.density[1..512];
        let mean = interior.iter().sum::<f64>() / interior.len() as f64;
        let tol = 4.0 * band_relative_std(psd.segments, interior.len());
        assert!(tol < 9e-3, "{tol}");
        assert!((mean / (variance * spacing) - 1.0).abs() < tol, "{mean}");
        // One bin's scatter: relative std ~ sqrt(1.056 / K).
        let rel: Vec<f64> = interior.iter().map(|s| s / mean - 1.0).collect();
        let std = (rel.iter().map(|r| r * r).sum::<f64>() / rel.len() as f64).sqrt();
        let expected = band_relative_std(psd.segments, 1);
        assert!((std / expected - 1.0).abs() < 0.15, "{std} vs {expected}");
    }

    #[test]
    fn sine_power_lands_in_its_bin() {
        // A bin-centred sine of amplitude a carries a^2/2: the density summed over the
        // bins times the bin width / pi recovers it.
        let (a, spacing, n) = (3.0, 0.1, 256usize);
        let omega = 2.0 * std::f64::consts::TAU / (n as f64 * spacing) * 8.0;
        let x: Vec<f64> = (0..n * 16)
            .map(|i| a * (omega * i as f64 * spacing).cos())
            .collect();
        let psd = welch_psd(&x, spacing, n).unwrap();
        let power: f64 = psd.density.iter().sum::<f64>() * psd.bin_width / std::f64::consts::PI;
        assert!((power / (a * a / 2.0) - 1.0).abs() < 1e-9, "{power}");
    }

    #[test]
    fn rejects_bad_segment_lengths() {
        assert!(Welch::new(1.0, 100).is_err());
        assert!(Welch::new(1.0, 4).is_err());
        assert!(Welch::new(0.0, 64).is_err());
        assert!(Welch::new(1.0, 64).unwrap().estimate().is_err());
    }
}
