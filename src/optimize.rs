//! Brent's method for a one-dimensional minimum on a bracket.

/// Minimum of `f` on [lo, hi] to an absolute tolerance `tol` in x, by Brent's method
/// (golden-section steps with parabolic interpolation). Returns (x_min, f(x_min)).
/// `f` should be unimodal on the interval; the result is then within `tol` of the
/// minimiser, or at an end of the interval if the minimum lies on it.
pub fn brent_minimize(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> (f64, f64) {
    let (f_lo, f_hi) = (f(lo), f(hi));
    brent_minimize_with_ends(f, (lo, f_lo), (hi, f_hi), tol)
}

/// [`brent_minimize`] when f is already known at the ends of the interval (as on a
/// sampled grid), saving two evaluations.
pub fn brent_minimize_with_ends(
    f: impl Fn(f64) -> f64,
    (lo, f_lo): (f64, f64),
    (hi, f_hi): (f64, f64),
    tol: f64,
) -> (f64, f64) {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 - sqrt 5) / 2
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let mut x = a + GOLDEN * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        let tol1 = 1e-12 * x.abs() + tol / 3.0;
        let tol2 = 2.0 * tol1;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // parabola through (v, fv), (w, fw), (x, fx)
            let r = (x - w) * (fx - fv);
            let q0 = (x - v) * (fx - fw);
            let mut p = (x - v) * q0 - (x - w) * r;
            let mut q = 2.0 * (q0 - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if x < m { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    // The interior search cannot return an end point; compare with the ends.
    let ((a0, fa0), (b0, fb0)) = if lo <= hi {
        ((lo, f_lo), (hi, f_hi))
    } else {
        ((hi, f_hi), (lo, f_lo))
    };
    if fa0 < fx && fa0 <= fb0 {
        (a0, fa0)
    } else if fb0 < fx {
        (b0, fb0)
    } else {
        (x, fx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_interior_minimum_of_a_smooth_function() {
        // minimum of (x - 0.1234)^2 + 0.3 (x - 0.1234)^4 + 1 at 0.1234
        let (x, fx) = brent_minimize(
            |x| (x - 0.1234).powi(2) + 0.3 * (x - 0.1234).powi(4) + 1.0,
            0.0,
            1.0,
            1e-6,
        );
        assert!((x - 0.1234).abs() < 1e-6, "{x}");
        assert!((fx - 1.0).abs() < 1e-11);
    }

    #[test]
    fn finds_minimum_of_a_kinked_function_and_bounds() {
        let (x, _) = brent_minimize(|x: f64| (x - 0.7).abs(), 0.0, 1.0, 1e-6);
        assert!((x - 0.7).abs() < 1e-5, "{x}");
        let (x, _) = brent_minimize(|x: f64| x, 0.2, 0.9, 1e-6);
        assert_eq!(x, 0.2);
        let (x, _) = brent_minimize(|x: f64| -x, 0.2, 0.9, 1e-6);
        assert_eq!(x, 0.9);
    }

    #[test]
    fn counts_few_evaluations_on_a_parabola() {
        let calls = std::cell::Cell::new(0);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            (x - 0.3).powi(2)
        };
        let (x, _) = brent_minimize(f, 0.25, 0.35, 1e-4);
        assert!((x - 0.3).abs() < 1e-4);
        assert!(calls.get() < 15, "{} evaluations", calls.get());
    }
}
