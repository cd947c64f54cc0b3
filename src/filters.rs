//! EN 12299 frequency weightings for vertical acceleration (spec section 7):
//! W_a (band limiting 0.4-100 Hz), W_b (vertical), W_ab = W_a W_b.
//!
//! Each filter is kept as a cascade of second-order sections, both for evaluation on the
//! imaginary axis (study) and for the state-space realisation (FMU): multiplying out
//! the polynomials would put coefficients from 1 to 1e15 side by side.

use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::PI;

/// Complex number used throughout the frequency-domain code.
pub type C64 = Complex<f64>;

/// n(s) / d(s) with n(s) = n0 + n1 s + n2 s^2 and monic d(s) = d0 + d1 s + s^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Numerator coefficients, ascending powers.
    pub num: [f64; 3],
    /// d0 and d1 of the monic quadratic denominator.
    pub den: [f64; 2],
}

impl Section {
    fn eval(&self, s: C64) -> C64 {
        let n = self.num[0] + s * (self.num[1] + s * self.num[2]);
        let d = self.den[0] + s * (self.den[1] + s);
        n / d
    }
}

/// A gain times a cascade of second-order sections.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// Constant factor.
    pub gain: f64,
    /// Sections in cascade order.
    pub sections: Vec<Section>,
}

/// A continuous linear system x' = A x + B u, y = C x + D u with one input and output.
#[derive(Debug, Clone, PartialEq)]
pub struct Lti {
    /// State matrix.
    pub a: DMatrix<f64>,
    /// Input column.
    pub b: DVector<f64>,
    /// Output row.
    pub c: DVector<f64>,
    /// Feedthrough.
    pub d: f64,
}

impl Lti {
    /// Number of states.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// C (sI - A)^-1 B + D, evaluated by a complex linear solve (a route independent of
    /// the factored transfer function, used to check the realisation).
    pub fn eval(&self, s: C64) -> C64 {
        let n = self.order();
        let m = DMatrix::<C64>::from_fn(n, n, |i, j| {
            let diag = if i == j { s } else { C64::new(0.0, 0.0) };
            diag - C64::new(self.a[(i, j)], 0.0)
        });
        let rhs = DVector::<C64>::from_fn(n, |i, _| C64::new(self.b[i], 0.0));
        let x = m.lu().solve(&rhs).expect("s is not a pole");
        let y: C64 = (0..n).map(|i| x[i] * self.c[i]).sum();
        y + self.d
    }

    /// Series connection: `self` first, then `next`.
    pub fn then(&self, next: &Lti) -> Lti {
        let (n1, n2) = (self.order(), next.order());
        let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
        a.view_mut((0, 0), (n1, n1)).copy_from(&self.a);
        a.view_mut((n1, n1), (n2, n2)).copy_from(&next.a);
        a.view_mut((n1, 0), (n2, n1))
            .copy_from(&(&next.b * self.c.transpose()));
        let mut b = DVector::zeros(n1 + n2);
        b.rows_mut(0, n1).copy_from(&self.b);
        b.rows_mut(n1, n2).copy_from(&(&next.b * self.d));
        let mut c = DVector::zeros(n1 + n2);
        c.rows_mut(0, n1).copy_from(&(&self.c * next.d));
        c.rows_mut(n1, n2).copy_from(&next.c);
        Lti {
            a,
            b,
            c,
            d: self.d * next.d,
        }
    }
}

impl TransferFunction {
    /// H(s).
    pub fn eval(&self, s: C64) -> C64 {
        self.sections
            .iter()
            .fold(C64::new(self.gain, 0.0), |acc, sec| acc * sec.eval(s))
    }

    /// |H(i omega)|^2, the power weighting at circular frequency omega [rad/s].
    pub fn gain_squared(&self, omega_rad_per_s: f64) -> f64 {
        self.eval(C64::new(0.0, omega_rad_per_s)).norm_sqr()
    }

    /// Product of two transfer functions (cascade).
    pub fn then(&self, next: &TransferFunction) -> TransferFunction {
        let mut sections = self.sections.clone();
        sections.extend_from_slice(&next.sections);
        TransferFunction {
            gain: self.gain * next.gain,
            sections,
        }
    }

    /// Balanced state-space realisation, two states per section. Each section
    /// (n0 + n1 s + n2 s^2) / (w^2 + d1 s + s^2) uses the states z1 = w x, z2 = x' of its
    /// controllable form, so that A = [[0, w], [-w, -d1]] has entries of the size of the
    /// section's frequency instead of its square.
    pub fn state_space(&self) -> Lti {
        let mut sys: Option<Lti> = None;
        for sec in &self.sections {
            let w = sec.den[0].sqrt();
            let (d0, d1) = (sec.den[0], sec.den[1]);
            let [n0, n1, n2] = sec.num;
            let part = Lti {
                a: DMatrix::from_row_slice(2, 2, &[0.0, w, -w, -d1]),
                b: DVector::from_vec(vec![0.0, 1.0]),
                c: DVector::from_vec(vec![(n0 - n2 * d0) / w, n1 - n2 * d1]),
                d: n2,
            };
            sys = Some(match sys {
                None => part,
                Some(prev) => prev.then(&part),
            });
        }
        let mut sys = sys.expect("a weighting filter has sections");
        sys.c *= self.gain;
        sys.d *= self.gain;
        sys
    }
}

/// The EN 12299 filter constants used here (spec section 7).
pub mod constants {
    /// W_a lower band limit \[Hz\].
    pub const F1_HZ: f64 = 0.4;
    /// W_a upper band limit \[Hz\].
    pub const F2_HZ: f64 = 100.0;
    /// W_a quality factor.
    pub const Q1: f64 = 0.71;
    /// W_b numerator first-order corner \[Hz\].
    pub const F3_HZ: f64 = 16.0;
    /// W_b denominator corner \[Hz\].
    pub const F4_HZ: f64 = 16.0;
    /// W_b quality factor of f4.
    pub const Q2: f64 = 0.63;
    /// W_b numerator second-order corner \[Hz\].
    pub const F5_HZ: f64 = 2.5;
    /// W_b numerator quality factor (missing in the source; 0.8).
    pub const Q3: f64 = 0.8;
    /// W_b denominator corner \[Hz\].
    pub const F6_HZ: f64 = 4.0;
    /// W_b quality factor of f6.
    pub const Q4: f64 = 0.8;
    /// W_b gain.
    pub const K: f64 = 0.4;
}

fn quadratic(f_hz: f64, q: f64) -> [f64; 2] {
    let w = 2.0 * PI * f_hz;
    [w * w, w / q]
}

/// W_a: s^2 (2 pi f2)^2 / ((s^2 + 2 pi f1/Q1 s + (2 pi f1)^2)(s^2 + 2 pi f2/Q1 s + (2 pi f2)^2)).
pub fn w_a() -> TransferFunction {
    use constants::*;
    let w2 = 2.0 * PI * F2_HZ;
    TransferFunction {
        gain: 1.0,
        sections: vec![
            Section {
                num: [0.0, 0.0, 1.0],
                den: quadratic(F1_HZ, Q1),
            },
            Section {
                num: [w2 * w2, 0.0, 0.0],
                den: quadratic(F2_HZ, Q1),
            },
        ],
    }
}

/// W_b: (s + 2 pi f3)(s^2 + 2 pi f5/Q3 s + (2 pi f5)^2) 2 pi K f4^2 f6^2
///      / ((s^2 + 2 pi f4/Q2 s + (2 pi f4)^2)(s^2 + 2 pi f6/Q4 s + (2 pi f6)^2) f3 f5^2).
pub fn w_b() -> TransferFunction {
    use constants::*;
    let w3 = 2.0 * PI * F3_HZ;
    let [n0, n1] = quadratic(F5_HZ, Q3);
    TransferFunction {
        gain: 2.0 * PI * K * F4_HZ * F4_HZ * F6_HZ * F6_HZ / (F3_HZ * F5_HZ * F5_HZ),
        sections: vec![
            Section {
                num: [n0, n1, 1.0],
                den: quadratic(F6_HZ, Q4),
            },
            Section {
                num: [w3, 1.0, 0.0],
                den: quadratic(F4_HZ, Q2),
            },
        ],
    }
}

/// W_ab = W_a W_b, the weighting of the vertical comfort index N_MV.
pub fn w_ab() -> TransferFunction {
    w_a().then(&w_b())
}
