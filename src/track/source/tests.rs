use proptest::prelude::*;

use super::*;
use crate::track::psd::TrackQuality;

fn coach() -> AxleOffsets {
    AxleOffsets::from_params(&VehicleParams::default())
}

fn random_source(seed: u64) -> TrackSource {
    TrackSource::random(TrackSpectrum::ore_b176(TrackQuality::Low), seed, &coach()).unwrap()
}

#[test]
fn offsets_follow_the_spec_and_the_carbody_geometry() {
    let d = coach().offsets_m();
    let expected = [10.78, 8.22, -8.22, -10.78];
    for j in 0..4 {
        assert!((d[j] - expected[j]).abs() < 1e-12, "{d:?}");
    }
    // Second route: axle positions from the carbody's front end, which moves ahead:
    // d_j = L_c / 2 - x_j.
    let p = VehicleParams::default();
    let x = p.axle_positions_m();
    for j in 0..4 {
        assert!((d[j] - (0.5 * p.carbody_length_m - x[j])).abs() < 1e-9);
    }
    assert!((coach().spread_m() - 21.56).abs() < 1e-12);
    assert!(AxleOffsets::new([1.0, 2.0, 0.0, -1.0]).is_err());
}

#[test]
fn kinds_have_fmu_names() {
    for k in TrackSourceKind::ALL {
        assert_eq!(k.name().parse::<TrackSourceKind>().unwrap(), k);
    }
    assert_eq!(
        "Random".parse::<TrackSourceKind>().unwrap(),
        TrackSourceKind::Random
    );
    assert!("rail".parse::<TrackSourceKind>().is_err());
}

#[test]
fn external_axles_pass_through() {
    let mut s = TrackSource::Axles;
    let inputs = s
        .axle_inputs(&coach(), 5.0, 30.0, [1.0, 2.0, 3.0, 4.0])
        .unwrap();
    assert_eq!(inputs.heights_m, [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(inputs.rates_m_per_s, None);
    s.record_leading(&coach(), 5.0, 9.0).unwrap(); // ignored
}

/// At constant speed the harmonic source gives eta_0 cos(omega (t + tau_j)) with
/// omega = 2 pi V / Lambda (spec section 6), and rates equal to its time derivative.
#[test]
fn harmonic_axles_are_phase_shifted_cosines() {
    let axles = coach();
    let (amp, lambda, v) = (1e-3, 17.0, 55.0);
    let mut s = TrackSource::harmonic(amp, lambda).unwrap();
    let omega = std::f64::consts::TAU * v / lambda;
    let tau = axles.time_shifts_s(v);
    for i in 0..200 {
        let t = i as f64 * 0.0137;
        let inputs = s.axle_inputs(&axles, v * t, v, [0.0; 4]).unwrap();
        let rates = inputs.rates_m_per_s.unwrap();
        for j in 0..4 {
            let phase = omega * (t + tau[j]);
            assert!((inputs.heights_m[j] - amp * phase.cos()).abs() < 1e-14);
            assert!((rates[j] + amp * omega * phase.sin()).abs() < 1e-12);
        }
    }
}

/// The random source: every axle stands on the same rail, so the rear axle repeats the
/// leading axle's history (d_1 - d_4) / V later.
#[test]
fn random_axles_see_the_same_rail_delayed() {
    let axles = coach();
    let h = 1e-3;
    let mut s = random_source(42);
    // A speed (21.56 m/s) at which the spread is a whole number of steps.
    let delay_steps = 1000;
    let v = axles.spread_m() / (delay_steps as f64 * h);
    let mut leading = Vec::new();
    for i in 0..5000 {
        let x = i as f64 * h * v;
        let inputs = s.axle_inputs(&axles, x, v, [0.0; 4]).unwrap();
        leading.push(inputs.heights_m[0]);
        if i >= delay_steps {
            let earlier = leading[i - delay_steps];
            assert!(
                (inputs.heights_m[3] - earlier).abs() < 1e-12 * 1e-2,
                "{} vs {earlier}",
                inputs.heights_m[3]
            );
        }
    }
    // The rates are V times the slope of the rail.
    let mut rail = RandomTrack::with_history(
        TrackSpectrum::ore_b176(TrackQuality::Low),
        42,
        DEFAULT_SPACING_M,
        axles.spread_m() + STEP_MARGIN_M,
    )
    .unwrap();
    let x = 4999.0 * h * v;
    let inputs = s.axle_inputs(&axles, x, v, [0.0; 4]).unwrap();
    for j in 0..4 {
        let (eta, slope) = rail.height_and_slope_at(x + axles.offsets_m()[j]).unwrap();
        assert_eq!(inputs.heights_m[j], eta);
        assert_eq!(inputs.rates_m_per_s.unwrap()[j], slope * v);
    }
}

#[test]
fn profile_source_records_the_leading_axle() {
    let axles = coach();
    let mut s = TrackSource::profile(&axles);
    let v = 20.0;
    for i in 0..3000 {
        let x = i as f64 * 0.01 * v;
        let eta = (0.05 * (x + axles.offsets_m()[0])).sin();
        s.record_leading(&axles, x, eta).unwrap();
        let inputs = s.axle_inputs(&axles, x, v, [9.0; 4]).unwrap();
        assert_eq!(inputs.heights_m[0], eta);
        assert_eq!(inputs.rates_m_per_s, None);
        let rear = x + axles.offsets_m()[3];
        if rear >= axles.offsets_m()[0] {
            // Linear interpolation of a sine sampled every 0.2 m: error <= 0.2^2/8 * 0.05^2.
            assert!((inputs.heights_m[3] - (0.05 * rear).sin()).abs() < 1.3e-5);
        } else {
            assert_eq!(inputs.heights_m[3], (0.05 * axles.offsets_m()[0]).sin());
        }
    }
}

#[test]
fn snapshots_restore_every_kind() {
    let axles = coach();
    let mut profile = TrackSource::profile(&axles);
    profile.record_leading(&axles, 0.0, 0.1).unwrap();
    profile.record_leading(&axles, 1.0, 0.2).unwrap();
    let mut random = random_source(3);
    random.axle_inputs(&axles, 100.0, 1.0, [0.0; 4]).unwrap();
    for source in [
        TrackSource::Axles,
        profile,
        TrackSource::harmonic(2e-3, 25.0).unwrap(),
        random,
    ] {
        let mut a = source.clone();
        let mut b = TrackSource::from_bytes(&source.to_bytes()).unwrap();
        assert_eq!(a, b);
        for i in 0..100 {
            let x = 100.0 + i as f64 * 0.7;
            let (ia, ib) = (
                a.axle_inputs(&axles, x, 7.0, [0.5; 4]).unwrap(),
                b.axle_inputs(&axles, x, 7.0, [0.5; 4]).unwrap(),
            );
            assert_eq!(ia, ib);
        }
    }
    assert!(TrackSource::from_bytes(b"RTS1").is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// Any pattern of forward steps (any step sizes, any speed history) gives the axles
    /// the same heights as a fresh source asked once at the final distance.
    #[test]
    fn random_rail_independent_of_step_pattern(
        steps in proptest::collection::vec(0.0f64..3.0, 1..200),
        seed in 0u64..1000,
    ) {
        let axles = coach();
        let mut stepped = random_source(seed);
        let mut x = 0.0;
        for dx in &steps {
            x += dx;
            stepped.axle_inputs(&axles, x, 10.0, [0.0; 4]).unwrap();
        }
        let a = stepped.axle_inputs(&axles, x, 10.0, [0.0; 4]).unwrap();
        let b = random_source(seed).axle_inputs(&axles, x, 10.0, [0.0; 4]).unwrap();
        prop_assert_eq!(a, b);
    }
}
