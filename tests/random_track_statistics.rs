//! Long-run statistics of the random ORE B176 rail against its spectrum: the variance
//! against the closed form `TrackSpectrum::variance_m2`, and a Welch PSD against
//! `TrackSpectrum::spatial`, each with a tolerance derived from the sample size.
//!
//! Run with `--nocapture` to see the measured errors next to their tolerances.

use railride::ride::welch::{Welch, band_relative_std};
use railride::track::random::{DEFAULT_SPACING_M, RandomTrack};
use railride::track::{TrackQuality, TrackSpectrum};

/// Relative standard deviation of the mean square of a zero-mean Gaussian process
/// over a length L: Var(sigma_hat^2) / sigma^4 = (2 / L) int_-inf^inf rho(tau)^2 dtau.
/// The rail's correlation is rho(tau) = (c e^{-r|tau|} - r e^{-c|tau|}) / (c - r)
/// (from the state covariance e^{F tau} P), so
/// int rho^2 = 2 (alpha^2 / 2r + 2 alpha beta / (r + c) + beta^2 / 2c) with
/// alpha = c / (c - r), beta = -r / (c - r): about 51 m, i.e. dominated by the long
/// correlation length 1 / Omega_r = 48.5 m.
fn variance_relative_std(spectrum: &TrackSpectrum, length_m: f64) -> f64 {
    let (r, c) = (spectrum.omega_r_rad_per_m, spectrum.omega_c_rad_per_m);
    let (alpha, beta) = (c / (c - r), -r / (c - r));
    let rho2 =
        2.0 * (alpha * alpha / (2.0 * r) + 2.0 * alpha * beta / (r + c) + beta * beta / (2.0 * c));
    (2.0 * rho2 / length_m).sqrt()
}

fn mean_square(track: &mut RandomTrack, spacing_m: f64, length_m: f64) -> f64 {
    let n = (length_m / spacing_m) as u64;
    let mut sum = 0.0;
    for k in 0..n {
        let h = track.height_at(k as f64 * spacing_m).unwrap();
        sum += h * h;
    }
    sum / n as f64
}

/// 4200 km: relative std of the variance sqrt(2 * 51 m / 4.2e6 m) = 0.49 %, so the
/// issue's 2 % is 4 standard deviations. The grid is 0.2 m: the discretisation is exact,
/// so the grid values have the stationary distribution for any spacing.
///
/// The same run checks the autocovariance at lags of 1, 10 and 50 m against the closed
/// form R(tau) = sigma^2 rho(tau). By Cauchy-Schwarz the variance of a sample
/// autocovariance is at most that of the sample variance, (2 / L) int R^2, so its
/// relative std is at most the variance's divided by rho(tau) (0.49 % / 0.36 at 50 m).
#[test]
fn variance_within_two_percent_over_4200_km() {
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let length_m = 4.2e6;
    let spacing_m = 0.2;
    let lags = [5usize, 50, 250]; // grid steps: 1, 10, 50 m
    let mut track = RandomTrack::new(spectrum, 20_261_213, spacing_m).unwrap();
    let n = (length_m / spacing_m) as usize;
    let mut history = vec![0.0; 256];
    let (mut sum2, mut lagged) = (0.0, [0.0; 3]);
    for k in 0..n {
        let h = track.height_at(k as f64 * spacing_m).unwrap();
        sum2 += h * h;
        for (acc, &lag) in lagged.iter_mut().zip(&lags) {
            if k >= lag {
                *acc += h * history[(k - lag) % 256];
            }
        }
        history[k % 256] = h;
    }
    let ms = sum2 / n as f64;
    let error = ms / spectrum.variance_m2() - 1.0;
    let std = variance_relative_std(&spectrum, length_m);
    let (r, c) = (spectrum.omega_r_rad_per_m, spectrum.omega_c_rad_per_m);
    for (acc, &lag) in lagged.iter().zip(&lags) {
        let tau = lag as f64 * spacing_m;
        let rho = (c * (-r * tau).exp() - r * (-c * tau).exp()) / (c - r);
        let estimate = acc / (n - lag) as f64;
        let lag_error = estimate / (rho * spectrum.variance_m2()) - 1.0;
        println!(
            "autocovariance at {tau} m: rho {rho:.4}, error {:+.3} % (tolerance {:.2} %)",
            100.0 * lag_error,
            400.0 * std / rho
        );
        assert!(lag_error.abs() < 4.0 * std / rho);
    }
    println!(
        "variance over 4200 km: {ms:.6e} m^2 vs {:.6e}: error {:+.3} % (std {:.3} %)",
        spectrum.variance_m2(),
        100.0 * error,
        100.0 * std
    );
    assert!(4.0 * std <= 0.02);
    assert!(error.abs() < 0.02);
}

/// The default 0.025 m grid, 400 km (16 M grid points), high-quality track: tolerance
/// 4 standard deviations = 4 sqrt(2 * 51 / 4e5) = 6.4 %.
#[test]
fn variance_on_default_grid() {
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::High);
    let length_m = 4.0e5;
    let mut track = RandomTrack::new(spectrum, 4, DEFAULT_SPACING_M).unwrap();
    let ms = mean_square(&mut track, 1.0, length_m);
    let error = ms / spectrum.variance_m2() - 1.0;
    let tol = 4.0 * variance_relative_std(&spectrum, length_m);
    println!(
        "default grid, 400 km: error {:+.3} % (tolerance {:.2} %)",
        100.0 * error,
        100.0 * tol
    );
    assert!(error.abs() < tol);
}

/// Welch PSD of 2000 km of rail sampled every 0.2 m, segments of 8192 samples
/// (1638.4 m, bin width 3.8e-3 rad/m, 2440 segments), averaged in bands of ratio 1.25
/// from 0.05 to 3 rad/m. Per band the tolerance is
/// - statistical: 4 x `band_relative_std(K, M)` for K segments and M bins in the band
///   (6 % at the lowest band with 3 bins, under 1 % above 1 rad/m);
/// - plus the window's smoothing bias, |S''| dOmega^2 / (6 S) (second moment of the
///   Hann spectral window is dOmega^2 / 3), at most 0.4 % at 0.05 rad/m;
/// - plus aliasing, sum over m != 0 of S(Omega + 2 pi m / ds) / S(Omega), < 2e-4.
#[test]
fn welch_psd_matches_spectrum() {
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let spacing_m = 0.2;
    let segment = 8192;
    let mut track = RandomTrack::new(spectrum, 77, spacing_m).unwrap();
    let mut welch = Welch::new(spacing_m, segment).unwrap();
    let n = (2.0e6 / spacing_m) as u64;
    for k in 0..n {
        welch.push(track.height_at(k as f64 * spacing_m).unwrap());
    }
    let psd = welch.estimate().unwrap();
    let d = psd.bin_width;
    let s = |w: f64| spectrum.spatial(w);
    let aliased = |w: f64| {
        let period = std::f64::consts::TAU / spacing_m;
        (1..=20)
            .map(|m| s(w + m as f64 * period) + s(m as f64 * period - w))
            .sum::<f64>()
            / s(w)
    };
    let mut lo = 0.05;
    let mut worst: f64 = 0.0;
    while lo < 3.0 {
        let hi = (lo * 1.25f64).min(3.0);
        let bins: Vec<usize> = (0..psd.frequency.len())
            .filter(|&k| psd.frequency[k] >= lo && psd.frequency[k] < hi)
            .collect();
        let estimate: f64 = bins.iter().map(|&k| psd.density[k]).sum();
        let exact: f64 = bins.iter().map(|&k| s(psd.frequency[k])).sum();
        let bias = bins
            .iter()
            .map(|&k| {
                let w = psd.frequency[k];
                let h = 1e-3 * w;
                let second = (s(w + h) - 2.0 * s(w) + s(w - h)) / (h * h);
                (second * d * d / 6.0 / s(w)).abs() + aliased(w)
            })
            .fold(0.0, f64::max);
        let stat = 4.0 * band_relative_std(psd.segments, bins.len());
        let tol = stat + bias;
        let error = estimate / exact - 1.0;
        println!(
            "band {lo:.3}-{hi:.3} rad/m, {:3} bins: error {:+.2} %, tolerance {:.2} % (bias {:.3} %)",
            bins.len(),
            100.0 * error,
            100.0 * tol,
            100.0 * bias
        );
        assert!(error.abs() < tol, "band {lo}-{hi}: {error} vs {tol}");
        worst = worst.max(error.abs() / (tol / 4.0));
        lo = hi;
    }
    println!(
        "{} segments; worst band error {worst:.2} standard deviations",
        psd.segments
    );
}

/// The documented effect of linear interpolation between grid points: the rail sampled
/// between the grid points has the spectrum sinc^4(Omega ds / 2) sum_m S(Omega + 2 pi m / ds).
/// A deliberately coarse 0.5 m grid makes it large (0.68 at 3 rad/m, 0.50 at 4 rad/m);
/// the rail is sampled every 0.05 m (ten points per cell) over 400 km, segments of 8192
/// (409.6 m, 1951 segments). Tolerance per band as in `welch_psd_matches_spectrum`.
#[test]
fn interpolated_rail_has_the_sinc4_spectrum() {
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let (grid_m, sample_m, segment) = (0.5, 0.05, 8192);
    let mut track = RandomTrack::new(spectrum, 5, grid_m).unwrap();
    let mut welch = Welch::new(sample_m, segment).unwrap();
    let n = (4.0e5 / sample_m) as u64;
    for k in 0..n {
        welch.push(track.height_at(k as f64 * sample_m).unwrap());
    }
    let psd = welch.estimate().unwrap();
    let s = |w: f64| spectrum.spatial(w);
    let period = std::f64::consts::TAU / grid_m;
    let interpolated = |w: f64| {
        let x = 0.5 * w * grid_m;
        let sinc = x.sin() / x;
        let images: f64 = (1..=50)
            .map(|m| s(w + m as f64 * period) + s(m as f64 * period - w))
            .sum();
        sinc.powi(4) * (s(w) + images)
    };
    let mut lo = 0.5;
    while lo < 5.0 {
        let hi = (lo * 1.25f64).min(5.0);
        let bins: Vec<usize> = (0..psd.frequency.len())
            .filter(|&k| psd.frequency[k] >= lo && psd.frequency[k] < hi)
            .collect();
        let estimate: f64 = bins.iter().map(|&k| psd.density[k]).sum();
        let expected: f64 = bins.iter().map(|&k| interpolated(psd.frequency[k])).sum();
        let plain: f64 = bins.iter().map(|&k| s(psd.frequency[k])).sum();
        let d = psd.bin_width;
        let bias = bins
            .iter()
            .map(|&k| {
                let w = psd.frequency[k];
                let h = 1e-3 * w;
                let f = interpolated;
                ((f(w + h) - 2.0 * f(w) + f(w - h)) / (h * h) * d * d / 6.0 / f(w)).abs()
            })
            .fold(0.0, f64::max);
        let tol = 4.0 * band_relative_std(psd.segments, bins.len()) + bias;
        let error = estimate / expected - 1.0;
        println!(
            "grid 0.5 m, band {lo:.2}-{hi:.2} rad/m: vs sinc^4 model {:+.2} % (tol {:.2} %), vs S {:+.1} %",
            100.0 * error,
            100.0 * tol,
            100.0 * (estimate / plain - 1.0)
        );
        assert!(error.abs() < tol, "band {lo}-{hi}: {error} vs {tol}");
        if lo > 2.0 {
            // The test can tell: above 2 rad/m the plain S is off by far more.
            assert!((estimate / plain - 1.0).abs() > 5.0 * tol);
        }
        lo = hi;
    }
}
