//! The frequency grid of the comfort integral: composite Gauss-Legendre panels sized to
//! the widths of the resonances and of the axle-spacing phase.

use crate::quadrature::gauss_legendre_8;

/// Composite 8-point Gauss-Legendre rule on [0, omega_max].
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyGrid {
    /// Panel boundaries [rad/s], increasing.
    pub breaks: Vec<f64>,
    /// Quadrature nodes [rad/s].
    pub nodes: Vec<f64>,
    /// Quadrature weights [rad/s].
    pub weights: Vec<f64>,
}

impl FrequencyGrid {
    /// Gauss-Legendre nodes on the panels between consecutive `breaks`.
    pub fn from_breaks(breaks: Vec<f64>) -> Self {
        let (x, w) = gauss_legendre_8();
        let mut nodes = Vec::with_capacity(8 * breaks.len());
        let mut weights = Vec::with_capacity(8 * breaks.len());
        for pair in breaks.windows(2) {
            let (mid, half) = (0.5 * (pair[0] + pair[1]), 0.5 * (pair[1] - pair[0]));
            for k in 0..8 {
                nodes.push(mid + half * x[k]);
                weights.push(half * w[k]);
            }
        }
        Self {
            breaks,
            nodes,
            weights,
        }
    }

    /// The grid used by the study: 8-point Gauss-Legendre panels of
    /// - 0.8 rad/s up to 20 rad/s, where the lightly damped carbody bounce and pitch
    ///   peaks sit (half-width zeta omega about 0.4 rad/s at zeta_c = 0.05);
    /// - 2.5 rad/s up to 100 rad/s: bending (8 Hz, 1.5 % damped), the bogie modes, and
    ///   the axle-spacing phase, whose period in omega is 2 pi V / (2 a_c + 2 a_b), about
    ///   4 rad/s at 50 km/h;
    /// - 16 rad/s up to 2 pi 100 Hz, where W_a cuts off and the integrand has fallen
    ///   by orders of magnitude.
    ///
    /// 720 nodes. On the study grid (50-300 km/h, zeta_c 0.05-0.40) sigma_w agrees with
    /// [`Self::refined`]`(4)` to about 1e-6 relative and with an upper limit of 300 Hz
    /// to about 1e-7 (both are tests).
    pub fn standard() -> Self {
        Self::with_panel_widths([0.8, 2.5, 16.0])
    }

    /// Panels of the given widths [rad/s] on [0, 20], [20, 100] and [100, 2 pi 100 Hz].
    pub fn with_panel_widths(widths_rad_per_s: [f64; 3]) -> Self {
        let mut breaks = Vec::new();
        let mut push_range = |from: f64, to: f64, step: f64| {
            let n = ((to - from) / step).round() as usize;
            for i in 0..n {
                breaks.push(from + (to - from) * i as f64 / n as f64);
            }
        };
        let f_max = 2.0 * std::f64::consts::PI * 100.0;
        push_range(0.0, 20.0, widths_rad_per_s[0]);
        push_range(20.0, 100.0, widths_rad_per_s[1]);
        push_range(100.0, f_max, widths_rad_per_s[2]);
        breaks.push(f_max);
        Self::from_breaks(breaks)
    }

    /// The same rule with every panel split into `factor` equal panels.
    pub fn refined(&self, factor: usize) -> Self {
        let mut breaks = Vec::with_capacity(self.breaks.len() * factor);
        for pair in self.breaks.windows(2) {
            for k in 0..factor {
                breaks.push(pair[0] + (pair[1] - pair[0]) * k as f64 / factor as f64);
            }
        }
        breaks.push(*self.breaks.last().expect("a grid has panels"));
        Self::from_breaks(breaks)
    }

    /// The same rule extended with panels of width `step` up to `omega_max`.
    pub fn extended(&self, omega_max: f64, step: f64) -> Self {
        let mut breaks = self.breaks.clone();
        let last = *breaks.last().expect("a grid has panels");
        let n = ((omega_max - last) / step).ceil().max(1.0) as usize;
        for k in 1..=n {
            breaks.push(last + (omega_max - last) * k as f64 / n as f64);
        }
        Self::from_breaks(breaks)
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True for a grid without nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}
