//! Gauss-Legendre rules, used for the beam integrals and the comfort integrals.

/// Nodes and weights of the 8-point Gauss-Legendre rule on [-1, 1].
pub fn gauss_legendre_8() -> ([f64; 8], [f64; 8]) {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let nodes = [-X[3], -X[2], -X[1], -X[0], X[0], X[1], X[2], X[3]];
    let weights = [W[3], W[2], W[1], W[0], W[0], W[1], W[2], W[3]];
    (nodes, weights)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 8-point rule integrates x^k exactly for k <= 15 (2n - 1).
    #[test]
    fn exact_for_polynomials_up_to_degree_15() {
        let (x, w) = gauss_legendre_8();
        for k in 0..=15 {
            let q: f64 = x.iter().zip(w.iter()).map(|(x, w)| w * x.powi(k)).sum();
            let exact = if k % 2 == 1 {
                0.0
            } else {
                2.0 / (k as f64 + 1.0)
            };
            assert!((q - exact).abs() < 1e-14, "degree {k}: {q} vs {exact}");
        }
        // and not for degree 16: the rule is what it claims, not better by accident
        let q: f64 = x.iter().zip(w.iter()).map(|(x, w)| w * x.powi(16)).sum();
        assert!((q - 2.0 / 17.0).abs() > 1e-8);
    }
}
