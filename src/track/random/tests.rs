// Matrix entries are compared by (row, column) index, which reads clearer than iterators.
#![allow(clippy::needless_range_loop)]

use super::*;
use crate::track::psd::TrackQuality;

fn low() -> TrackSpectrum {
    TrackSpectrum::ore_b176(TrackQuality::Low)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Phi and Q against the closed-form integrals of e^{F s} G (a route that shares
/// nothing with the matrix exponential), and P against the discrete Lyapunov identity.
#[test]
fn discretisation_matches_closed_form() {
    let s = low();
    let (r, c) = (s.omega_r_rad_per_m, s.omega_c_rad_per_m);
    let g2 = s.roughness_rad_m * c * c;
    for ds in [1e-3, 0.025, 0.1, 1.0] {
        let d = Discretisation::new(&s, ds);
        let (er, ec) = ((-r * ds).exp(), (-c * ds).exp());
        let phi = [[er, 0.0], [(er - ec) / (c - r), ec]];
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (d.transition[i][j] - phi[i][j]).abs() < 1e-14,
                    "{ds} {i}{j}"
                );
            }
        }
        let a = -(-2.0 * r * ds).exp_m1() / (2.0 * r);
        let b = -(-(r + c) * ds).exp_m1() / (r + c);
        let cc = -(-2.0 * c * ds).exp_m1() / (2.0 * c);
        let q = [
            [g2 * a, g2 / (c - r) * (a - b)],
            [
                g2 / (c - r) * (a - b),
                g2 / (c - r).powi(2) * (a - 2.0 * b + cc),
            ],
        ];
        // The closed form is itself inexact where it cancels: a, b and cc each carry up
        // to 2 ulps (exp_m1 within 1 ulp, which differs between C libraries, and the
        // division), and a - 2b + cc loses (a + 2b + cc) / |a - 2b + cc| of that, 1.9e7
        // at ds = 1e-3 (mingw's exp_m1 gives 1.2e-9 there, glibc's less). The
        // tolerance is 1e-9 plus that rounding bound of the reference.
        let cancellation = [
            [1.0, (a + b) / (a - b).abs()],
            [
                (a + b) / (a - b).abs(),
                (a + 2.0 * b + cc) / (a - 2.0 * b + cc).abs(),
            ],
        ];
        for i in 0..2 {
            for j in 0..2 {
                let tolerance = 1e-9 + 2.0 * f64::EPSILON * cancellation[i][j];
                assert!(
                    rel(d.noise_covariance[i][j], q[i][j]) < tolerance,
                    "ds {ds} Q{i}{j}: {} vs {} (tolerance {tolerance:e})",
                    d.noise_covariance[i][j],
                    q[i][j]
                );
            }
        }
        // Stationarity: P = Phi P Phi^T + Q.
        let p = d.stationary_covariance;
        for i in 0..2 {
            for j in 0..2 {
                let mut v = d.noise_covariance[i][j];
                for k in 0..2 {
                    for l in 0..2 {
                        v += phi[i][k] * p[k][l] * phi[j][l];
                    }
                }
                assert!(rel(v, p[i][j]) < 1e-9, "ds {ds} P{i}{j}");
            }
        }
        assert!(rel(p[1][1], s.variance_m2()) < 1e-14);
    }
}

#[test]
fn same_seed_is_bit_identical_and_seeds_differ() {
    let mut a = RandomTrack::new(low(), 7, DEFAULT_SPACING_M).unwrap();
    let mut b = RandomTrack::new(low(), 7, DEFAULT_SPACING_M).unwrap();
    let mut c = RandomTrack::new(low(), 8, DEFAULT_SPACING_M).unwrap();
    let mut differ = 0;
    for i in 0..20_000 {
        let s = i as f64 * 0.37;
        let (ha, hb, hc) = (
            a.height_at(s).unwrap(),
            b.height_at(s).unwrap(),
            c.height_at(s).unwrap(),
        );
        assert_eq!(ha.to_bits(), hb.to_bits());
        differ += usize::from(ha != hc);
    }
    assert_eq!(differ, 20_000);
}

/// Querying every 1 mm or every 1 m gives the same heights at the metre marks, and the
/// same as jumping straight there: the rail does not depend on the query pattern.
#[test]
fn heights_do_not_depend_on_query_pattern() {
    let mut fine = RandomTrack::new(low(), 11, DEFAULT_SPACING_M).unwrap();
    let mut coarse = RandomTrack::new(low(), 11, DEFAULT_SPACING_M).unwrap();
    let mut jump = RandomTrack::new(low(), 11, DEFAULT_SPACING_M).unwrap();
    let mut fine_at_metres = Vec::new();
    for mm in 0..=300_000u64 {
        let h = fine.height_at(mm as f64 * 1e-3).unwrap();
        if mm % 1000 == 0 {
            fine_at_metres.push(h);
        }
    }
    for (m, h) in fine_at_metres.iter().enumerate() {
        assert_eq!(coarse.height_at(m as f64).unwrap().to_bits(), h.to_bits());
    }
    assert_eq!(
        jump.height_at(300.0).unwrap().to_bits(),
        fine_at_metres[300].to_bits()
    );
}

/// The lookup as first written, one distance at a time: a saturating u64 floor and the
/// grid point read as `ring[k % len]`, the ring's invariant. `None` where it refuses.
fn reference_height(t: &mut RandomTrack, distance_m: f64) -> Option<f64> {
    let u = (distance_m - RAIL_START_M) / t.spacing_m;
    if !(0.0..1e15).contains(&u) {
        return None;
    }
    let k = u as u64;
    let frac = u - k as f64;
    while t.newest_index < k + 1 {
        t.advance();
    }
    let len = t.ring.len() as u64;
    if k + len <= t.newest_index {
        return None;
    }
    let (a, b) = (t.ring[(k % len) as usize], t.ring[((k + 1) % len) as usize]);
    Some(a + frac * (b - a))
}

/// The four-axle query of the stepping (lookups inlined, the grid slots counted from the
/// newest) against the reference lookup: the same bits over a ride whose short history
/// wraps the ring thousands of times, with uneven steps and a jump, and the same refusal
/// (and rail generated up to it) for an axle behind the history or before the rail.
#[test]
fn heights_at_matches_the_reference_lookup() {
    let offsets = [9.78, 7.28, -7.28, -9.78];
    let mut fast = RandomTrack::with_history(low(), 21, DEFAULT_SPACING_M, 25.0).unwrap();
    let mut reference = fast.clone();
    let mut x = -80.0;
    for i in 0..20_000 {
        x += [0.0555, 0.013, 0.0833, 0.025][i % 4] + if i == 7000 { 400.0 } else { 0.0 };
        let at = offsets.map(|d| x + d);
        let heights = fast.heights_at(at).unwrap();
        for (h, d) in heights.iter().zip(at) {
            assert_eq!(
                h.to_bits(),
                reference_height(&mut reference, d).unwrap().to_bits()
            );
        }
        assert_eq!(fast, reference);
        let [h] = fast.heights_at([at[2]]).unwrap();
        assert_eq!(h.to_bits(), fast.height_at(at[2]).unwrap().to_bits());
    }
    for bad in [x - 30.0, RAIL_START_M - 1.0, f64::NAN] {
        let mut fast = fast.clone();
        let mut reference = fast.clone();
        let at = [x + 60.0, x, bad, x - 1.0];
        assert!(fast.heights_at(at).is_err());
        assert!(reference_height(&mut reference, at[0]).is_some());
        assert!(reference_height(&mut reference, at[2]).is_none());
        assert_eq!(fast, reference);
    }
}

#[test]
fn interpolation_is_linear_between_grid_points() {
    let mut t = RandomTrack::new(low(), 3, 0.1).unwrap();
    let k = 1234u64;
    let (s0, s1) = (t.grid_distance_m(k), t.grid_distance_m(k + 1));
    let (h0, h1) = (t.height_at(s0).unwrap(), t.height_at(s1).unwrap());
    let (h, slope) = t.height_and_slope_at(s0 + 0.25 * (s1 - s0)).unwrap();
    assert!((h - (0.75 * h0 + 0.25 * h1)).abs() < 1e-15);
    assert!(rel(slope, (h1 - h0) / 0.1) < 1e-12);
}

#[test]
fn history_limits_look_back_and_is_reported() {
    let mut t = RandomTrack::with_history(low(), 5, 0.05, 30.0).unwrap();
    t.height_at(1000.0).unwrap();
    assert!(t.height_at(1000.0 - 29.9).is_ok());
    let err = t.height_at(1000.0 - 31.0).unwrap_err().to_string();
    assert!(err.contains("random track distance"), "{err}");
    assert!(t.height_at(RAIL_START_M - 1.0).is_err());
    assert!(t.height_at(f64::NAN).is_err());
    assert!(RandomTrack::new(low(), 1, 0.0).is_err());
    assert!(RandomTrack::new(low(), 1, 2.0).is_err());
}

#[test]
fn snapshot_restores_bit_for_bit() {
    let mut t = RandomTrack::new(low(), 99, DEFAULT_SPACING_M).unwrap();
    for i in 0..5000 {
        t.height_at(i as f64 * 0.083).unwrap();
    }
    let saved = t.to_bytes();
    let mut restored = RandomTrack::from_bytes(&saved).unwrap();
    assert_eq!(restored, t);
    for i in 5000..20_000 {
        let s = i as f64 * 0.083;
        let back = s - 20.0;
        assert_eq!(
            t.height_at(back).unwrap().to_bits(),
            restored.height_at(back).unwrap().to_bits()
        );
        assert_eq!(
            t.height_at(s).unwrap().to_bits(),
            restored.height_at(s).unwrap().to_bits()
        );
    }
    assert!(RandomTrack::from_bytes(&saved[..saved.len() - 1]).is_err());
}

/// The first grid point is drawn from the stationary distribution: over many seeds the
/// variance of the first height is the rail variance (n = 4000 seeds, standard error of
/// a variance sqrt(2/n) = 2.2 %, bound 4 standard errors).
#[test]
fn first_height_is_stationary() {
    let s = low();
    let n = 4000;
    let mut sum2 = 0.0;
    for seed in 0..n {
        let mut t = RandomTrack::new(s, seed, 0.5).unwrap();
        let h = t.height_at(RAIL_START_M).unwrap();
        sum2 += h * h;
    }
    assert!(rel(sum2 / n as f64, s.variance_m2()) < 0.09);
}
