use super::*;
use crate::track::rng::Xoshiro256StarStar;

/// Axle offsets of the default coach \[m\], leading first.
const D: [f64; 4] = [10.78, 8.22, -8.22, -10.78];

/// Independent linear interpolation in a table (x increasing), holding the ends.
fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if x <= xs[0] {
        return ys[0];
    }
    for i in 1..xs.len() {
        if x <= xs[i] {
            let f = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
            return ys[i - 1] + f * (ys[i] - ys[i - 1]);
        }
    }
    ys[xs.len() - 1]
}

/// Random step sizes in [0.2, 1.8] ms ... scaled by `scale`.
fn random_steps(seed: u64, n: usize, scale: f64) -> Vec<f64> {
    let mut rng = Xoshiro256StarStar::seed_from_u64(seed);
    (0..n)
        .map(|_| scale * (0.2 + 1.6 * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64))
        .collect()
}

/// Constant speed, random steps: axle j sees the leading signal delayed by exactly
/// (d_1 - d_j) / V, for a signal that is linear between its samples (the interpolant
/// in time of the recorded values, computed independently).
#[test]
fn constant_speed_delays_by_spacing_over_speed() {
    let v = 41.7;
    let mut delay = ProfileDelay::new(40.0).unwrap();
    let mut rng = Xoshiro256StarStar::seed_from_u64(3);
    let (mut times, mut values) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    for h in random_steps(1, 4000, 1e-3) {
        let eta = 1e-3 * rng.normal_pair().0;
        times.push(t);
        values.push(eta);
        let centre = v * t;
        delay.record(centre + D[0], eta).unwrap();
        for (j, d) in D.iter().enumerate().skip(1) {
            let got = delay.height_at(centre + d).unwrap();
            let expected = interp(&times, &values, t - (D[0] - d) / v);
            // Rounding of distances ~1e-14 m times slopes ~0.1 m/m: 1e-15 m.
            assert!(
                (got - expected).abs() < 1e-13,
                "t {t} axle {j}: {got} vs {expected}"
            );
        }
        t += h;
    }
}

/// Accelerating vehicle: the trailing axles roll over the piecewise-linear rail through
/// the recorded (distance, eta) points, and that rail is within the interpolation error
/// bound of the true profile g(s) = a sin(k s).
#[test]
fn varying_speed_replays_the_same_rail() {
    let (a, k) = (2e-3, 0.9);
    let g = |s: f64| a * (k * s).sin();
    let distance = |t: f64| 5.0 * t + 4.0 * t * t; // 5 m/s, accelerating at 8 m/s^2
    let mut delay = ProfileDelay::new(40.0).unwrap();
    let (mut ss, mut gs) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    for h in random_steps(2, 3000, 2e-3) {
        let lead = distance(t) + D[0];
        ss.push(lead);
        gs.push(g(lead));
        delay.record(lead, g(lead)).unwrap();
        let spacing = ss.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        for d in &D[1..] {
            let s = distance(t) + d;
            let got = delay.height_at(s).unwrap();
            assert!((got - interp(&ss, &gs, s)).abs() < 1e-15);
            if s >= ss[0] {
                // |g - linear interpolant| <= h^2 / 8 max|g''|.
                assert!((got - g(s)).abs() <= spacing * spacing / 8.0 * a * k * k + 1e-15);
            }
        }
        t += h;
    }
}

/// Recording every 4 ms or every 1 ms a signal that is linear between the 4 ms points
/// gives the trailing axles the same heights at the common instants.
#[test]
fn step_size_does_not_matter() {
    let v = 69.4;
    let mut rng = Xoshiro256StarStar::seed_from_u64(8);
    let knots: Vec<f64> = (0..2001).map(|_| rng.normal_pair().0).collect();
    let signal = |i4: usize, sub: usize| {
        let f = sub as f64 / 4.0;
        knots[i4] + f * (knots[(i4 + 1).min(2000)] - knots[i4])
    };
    let (mut coarse, mut fine) = (
        ProfileDelay::new(30.0).unwrap(),
        ProfileDelay::new(30.0).unwrap(),
    );
    for i4 in 0..2000 {
        for sub in 0..4 {
            let t = (4 * i4 + sub) as f64 * 1e-3;
            fine.record(v * t + D[0], signal(i4, sub)).unwrap();
        }
        let t = (4 * i4) as f64 * 1e-3;
        coarse.record(v * t + D[0], signal(i4, 0)).unwrap();
        for d in &D[1..] {
            let (a, b) = (
                coarse.height_at(v * t + d).unwrap(),
                fine.height_at(v * t + d).unwrap(),
            );
            // Knot distances v t carry rounding ~1e-13 m, times slopes up to ~10 m/m.
            assert!((a - b).abs() < 1e-10, "{a} {b}");
        }
    }
}

#[test]
fn edge_cases_are_defined() {
    let mut d = ProfileDelay::new(5.0).unwrap();
    assert_eq!(d.height_and_slope_at(3.0).unwrap(), (0.0, 0.0));
    d.record(10.0, 0.5).unwrap();
    assert_eq!(d.height_at(-100.0).unwrap(), 0.5); // held before the first point
    d.record(12.0, 1.5).unwrap();
    assert_eq!(d.height_and_slope_at(11.0).unwrap(), (1.0, 0.5));
    assert_eq!(d.height_and_slope_at(13.0).unwrap(), (1.5, 0.0)); // held beyond
    d.record(12.0, 2.5).unwrap(); // at rest: replaced
    assert_eq!((d.len(), d.height_at(12.0).unwrap()), (2, 2.5));
    assert!(d.record(11.9, 0.0).is_err()); // reversing
    assert!(d.record(13.0, f64::NAN).is_err());
    d.record(20.0, 0.0).unwrap();
    // Kept: the point at 12 m (before the mark 15 m) and the newest.
    assert_eq!(d.len(), 2);
    assert!(d.height_at(12.5).is_ok());
    let msg = d.height_at(11.0).unwrap_err().to_string();
    assert!(msg.contains("profile query distance"), "{msg}");
    assert!(ProfileDelay::new(0.0).is_err());
}

#[test]
fn snapshot_restores_bit_for_bit() {
    let mut d = ProfileDelay::new(25.0).unwrap();
    let mut rng = Xoshiro256StarStar::seed_from_u64(4);
    for i in 0..5000 {
        d.record(i as f64 * 0.0833, rng.normal_pair().0).unwrap();
    }
    let saved = d.to_bytes();
    let mut r = ProfileDelay::from_bytes(&saved).unwrap();
    assert_eq!(r, d);
    for i in 5000..6000 {
        let (s, e) = (i as f64 * 0.0833, rng.normal_pair().0);
        d.record(s, e).unwrap();
        r.record(s, e).unwrap();
        assert_eq!(
            d.height_at(s - 21.56).unwrap().to_bits(),
            r.height_at(s - 21.56).unwrap().to_bits()
        );
    }
    assert!(ProfileDelay::from_bytes(&saved[..saved.len() - 8]).is_err());
}
