//! First free-free vertical bending mode of the carbody beam (spec section 4).
//!
//! The root b L of cos(bL) cosh(bL) = 1 is solved, not typed in, so that a different
//! carbody length or stiffness gives a consistent mode.

use crate::error::Error;
use crate::model::params::VehicleParams;

/// Shape and modal properties of the first bending mode.
#[derive(Debug, Clone, PartialEq)]
pub struct BendingMode {
    /// Carbody length L_c.
    pub length_m: f64,
    /// Wavenumber b = (b L_c) / L_c.
    pub wavenumber_per_m: f64,
    /// Coefficient sigma of the shape: X = sin + sinh + sigma (cos + cosh).
    sigma: f64,
    /// eps = X(l1) = X(l2): modal displacement at the supports.
    pub eps: f64,
    /// lambda = X'(l1) = -X'(l2): modal slope at the front support [1/m].
    pub lambda_per_m: f64,
    /// X(L_c / 2): modal displacement at the carbody centre.
    pub centre: f64,
}

/// First non-zero root of cos(x) cosh(x) = 1 (about 4.7300).
///
/// Solved as cos(x) = 1/cosh(x) on [3 pi / 2, 2 pi], where the left side rises from 0 to
/// 1 and the right side falls, so the bracket holds exactly one root; bisection to the
/// last bit is cheap and cannot diverge.
pub fn free_free_root() -> f64 {
    let g = |x: f64| x.cos() - 1.0 / x.cosh();
    let (mut lo, mut hi) = (1.5 * std::f64::consts::PI, 2.0 * std::f64::consts::PI);
    while hi - lo > f64::EPSILON * hi {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

impl BendingMode {
    /// The mode of the carbody described by `params` (uses L_c, l1, l2).
    pub fn new(params: &VehicleParams) -> Self {
        let length = params.carbody_length_m;
        let bl = free_free_root();
        let b = bl / length;
        let sigma = -(bl.sin() - bl.sinh()) / (bl.cos() - bl.cosh());
        let mut mode = Self {
            length_m: length,
            wavenumber_per_m: b,
            sigma,
            eps: 0.0,
            lambda_per_m: 0.0,
            centre: 0.0,
        };
        mode.eps = mode.shape(params.front_support_m);
        mode.lambda_per_m = mode.slope(params.front_support_m);
        mode.centre = mode.shape(0.5 * length);
        mode
    }

    /// X(x), the mode shape.
    pub fn shape(&self, x_m: f64) -> f64 {
        let bx = self.wavenumber_per_m * x_m;
        bx.sin() + bx.sinh() + self.sigma * (bx.cos() + bx.cosh())
    }

    /// X'(x) [1/m].
    pub fn slope(&self, x_m: f64) -> f64 {
        let b = self.wavenumber_per_m;
        let bx = b * x_m;
        b * (bx.cos() + bx.cosh() + self.sigma * (bx.sinh() - bx.sin()))
    }

    /// X''(x) [1/m^2], the curvature that carries the bending strain energy.
    pub fn curvature(&self, x_m: f64) -> f64 {
        let b = self.wavenumber_per_m;
        let bx = b * x_m;
        b * b * (bx.sinh() - bx.sin() + self.sigma * (bx.cosh() - bx.cos()))
    }

    /// X'''(x) [1/m^3], proportional to the shear force (zero at free ends).
    pub fn third_derivative(&self, x_m: f64) -> f64 {
        let b = self.wavenumber_per_m;
        let bx = b * x_m;
        b.powi(3) * (bx.cosh() - bx.cos() + self.sigma * (bx.sinh() + bx.sin()))
    }

    /// int_0^L f(x) dx by composite Gauss-Legendre (64 panels of 8 points): the shape is
    /// entire, so this is exact to round-off.
    fn integrate(&self, f: impl Fn(f64) -> f64) -> f64 {
        let panels = 64;
        let h = self.length_m / panels as f64;
        let (nodes, weights) = crate::quadrature::gauss_legendre_8();
        (0..panels)
            .map(|p| {
                let mid = (p as f64 + 0.5) * h;
                nodes
                    .iter()
                    .zip(weights.iter())
                    .map(|(t, w)| w * f(mid + 0.5 * h * t))
                    .sum::<f64>()
                    * 0.5
                    * h
            })
            .sum()
    }

    /// m_mc = rho_c int X^2 dx, the modal mass implied by the shape.
    pub fn derived_modal_mass_kg(&self, params: &VehicleParams) -> f64 {
        let rho = params.carbody_mass_kg / params.carbody_length_m;
        rho * self.integrate(|x| self.shape(x).powi(2))
    }

    /// k_mc = EI int (X'')^2 dx, the modal stiffness implied by the shape.
    pub fn derived_modal_stiffness_n_per_m(&self, params: &VehicleParams) -> f64 {
        params.carbody_bending_stiffness_n_m2 * self.integrate(|x| self.curvature(x).powi(2))
    }

    /// Natural frequency of the free beam, sqrt(EI b^4 / rho_c) [rad/s].
    pub fn free_beam_frequency_rad_per_s(&self, params: &VehicleParams) -> f64 {
        let rho = params.carbody_mass_kg / params.carbody_length_m;
        (params.carbody_bending_stiffness_n_m2 * self.wavenumber_per_m.powi(4) / rho).sqrt()
    }
}

impl VehicleParams {
    /// A copy whose bending modal mass and stiffness are derived from EI, rho_c and the
    /// mode shape instead of taken from the table (the modal damping is kept: the beam's
    /// material damping mu I is not part of the parameter set).
    pub fn with_derived_bending_mode(&self) -> Result<Self, Error> {
        self.validate()?;
        let mode = BendingMode::new(self);
        let mut p = self.clone();
        p.bending_modal_mass_kg = mode.derived_modal_mass_kg(self);
        p.bending_modal_stiffness_n_per_m = mode.derived_modal_stiffness_n_per_m(self);
        Ok(p)
    }
}
