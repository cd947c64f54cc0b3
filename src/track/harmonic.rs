//! A harmonic rail eta(s) = eta_0 cos(2 pi s / Lambda) (spec section 6).
//!
//! Expressed in distance, so that at constant speed V axle j at distance x + d_j sees
//! eta_0 cos(omega (t + tau_j)) with omega = 2 pi V / Lambda and tau_j = d_j / V: the
//! spec's phasing, the one the frequency responses of the library use.

use crate::error::{Error, Range};

/// A single-wavelength rail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicTrack {
    amplitude_m: f64,
    wavelength_m: f64,
}

impl HarmonicTrack {
    /// Amplitude eta_0 \[m\] (any finite value; negative flips the phase) and wavelength
    /// Lambda \[m\] (positive).
    pub fn new(amplitude_m: f64, wavelength_m: f64) -> Result<Self, Error> {
        Error::check(
            "harmonic track amplitude [m]",
            amplitude_m,
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        Error::check(
            "harmonic track wavelength [m]",
            wavelength_m,
            Range::positive(),
        )?;
        Ok(Self {
            amplitude_m,
            wavelength_m,
        })
    }

    /// eta_0 \[m\].
    pub fn amplitude_m(&self) -> f64 {
        self.amplitude_m
    }

    /// Lambda \[m\].
    pub fn wavelength_m(&self) -> f64 {
        self.wavelength_m
    }

    /// 2 pi / Lambda [rad/m].
    pub fn wavenumber_rad_per_m(&self) -> f64 {
        std::f64::consts::TAU / self.wavelength_m
    }

    /// omega = 2 pi V / Lambda [rad/s], the excitation frequency at speed V.
    pub fn angular_frequency_rad_per_s(&self, speed_m_per_s: f64) -> f64 {
        self.wavenumber_rad_per_m() * speed_m_per_s
    }

    /// The phase 2 pi s / Lambda, reduced to [0, 2 pi) through the exact remainder
    /// s mod Lambda so that it stays accurate after thousands of kilometres.
    fn phase(&self, distance_m: f64) -> f64 {
        std::f64::consts::TAU * distance_m.rem_euclid(self.wavelength_m) / self.wavelength_m
    }

    /// eta(s) \[m\].
    pub fn height_at(&self, distance_m: f64) -> f64 {
        self.amplitude_m * libm::cos(self.phase(distance_m))
    }

    /// d eta / ds \[m/m\].
    pub fn slope_at(&self, distance_m: f64) -> f64 {
        -self.amplitude_m * self.wavenumber_rad_per_m() * libm::sin(self.phase(distance_m))
    }
    /// (eta(s) \[m\], d eta / ds \[m/m\]) with one phase and one `sincos`: the same bits
    /// as [`Self::height_at`] and [`Self::slope_at`] for half the work (Model Exchange
    /// asks for both under every axle at every evaluation).
    pub fn height_and_slope_at(&self, distance_m: f64) -> (f64, f64) {
        let (sin, cos) = libm::sincos(self.phase(distance_m));
        (
            self.amplitude_m * cos,
            -self.amplitude_m * self.wavenumber_rad_per_m() * sin,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn height_and_slope_together_are_the_same_bits_as_apart() {
        let rail = HarmonicTrack::new(2e-3, 23.7).unwrap();
        // every phase round the circle several times, then far down the line
        let near = (0..20_000).map(|k| -50.0 + 0.00937 * k as f64);
        let far = (0..2_000).map(|k| 1.7f64.powf(k as f64 / 80.0) * 1e3);
        for s in near.chain(far) {
            let (h, slope) = rail.height_and_slope_at(s);
            assert_eq!(h.to_bits(), rail.height_at(s).to_bits(), "height at {s} m");
            assert_eq!(
                slope.to_bits(),
                rail.slope_at(s).to_bits(),
                "slope at {s} m"
            );
        }
    }

    #[test]
    fn height_and_slope_follow_the_cosine() {
        let h = HarmonicTrack::new(2e-3, 12.0).unwrap();
        for &s in &[-30.0, 0.0, 3.0, 6.0, 1e6 + 1.5] {
            let expected = 2e-3 * (std::f64::consts::TAU * s / 12.0).cos();
            assert!((h.height_at(s) - expected).abs() < 1e-13, "{s}");
            let ds = 1e-4;
            let fd = (h.height_at(s + ds) - h.height_at(s - ds)) / (2.0 * ds);
            assert!((h.slope_at(s) - fd).abs() < 1e-9 * h.wavenumber_rad_per_m());
        }
        assert_eq!(h.height_at(0.0), 2e-3);
        assert!(
            (h.angular_frequency_rad_per_s(50.0) - std::f64::consts::TAU * 50.0 / 12.0).abs()
                < 1e-12
        );
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(HarmonicTrack::new(1e-3, 0.0).is_err());
        assert!(HarmonicTrack::new(f64::NAN, 1.0).is_err());
        assert!(HarmonicTrack::new(-1e-3, 1.0).is_ok());
    }
}
