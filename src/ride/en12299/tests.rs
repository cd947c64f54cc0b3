use super::*;
use crate::track::rng::Xoshiro256StarStar;

/// Independent type-7 percentile: sorts its own copy.
fn percentile_by_sort(values: &[f64], p: f64) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * p;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    v[lo] + (h - lo as f64) * (v[hi] - v[lo])
}

#[test]
fn sine_block_rms_is_amplitude_over_root_two() {
    let (amp, f_hz, h) = (0.37, 1.3, 1e-3);
    let mut s = ComfortStatistics::new(h).unwrap();
    assert!(s.blocks_are_whole_samples());
    // Blocks: 2 Hz gives 10 whole periods per block, so the discrete mean of sin^2 is
    // exactly 1/2. Running rms: 1.3 Hz, whose 5 s blocks are not whole periods, over
    // 3000 s = 3900 whole periods.
    for i in 0..60_000 {
        let t = i as f64 * h;
        s.push(amp * (std::f64::consts::TAU * 2.0 * t).sin())
            .unwrap();
    }
    let expected = amp / 2f64.sqrt();
    assert_eq!(s.completed_blocks(), 12);
    for &b in s.block_rms_sorted() {
        assert!((b / expected - 1.0).abs() < 1e-12, "{b}");
    }
    assert!((s.rms5() / expected - 1.0).abs() < 1e-12);
    assert!((s.n_mv() / (6.0 * expected) - 1.0).abs() < 1e-12);
    assert!((s.n_gauss() / (6.0 * 1.644_853_6 * expected) - 1.0).abs() < 1e-7);

    let mut g = ComfortStatistics::new(h).unwrap();
    let n = 3_000_000;
    for i in 0..n {
        g.push(amp * (std::f64::consts::TAU * f_hz * i as f64 * h).sin())
            .unwrap();
    }
    assert!((g.running_rms() / expected - 1.0).abs() < 1e-9);
}

#[test]
fn percentile_of_known_block_values() {
    // A signal constant over each block: block b has rms |c_b| exactly.
    let mut rng = Xoshiro256StarStar::seed_from_u64(5);
    let levels: Vec<f64> = (0..73).map(|_| rng.normal_pair().0.abs() + 0.01).collect();
    let h = 0.01;
    let mut s = ComfortStatistics::new(h).unwrap();
    for (b, &c) in levels.iter().enumerate() {
        for i in 0..500 {
            let sign = if (b + i) % 2 == 0 { 1.0 } else { -1.0 };
            s.push(sign * c).unwrap();
        }
        assert!((s.rms5() / c - 1.0).abs() < 1e-14);
        let seen = &levels[..=b];
        // Block rms of a constant is sqrt(500 c^2 / 500): equal to c up to rounding.
        let p95 = percentile_by_sort(seen, 0.95);
        assert!((s.a95() / p95 - 1.0).abs() < 1e-14);
        assert!((s.n_mv() / (6.0 * p95) - 1.0).abs() < 1e-14);
    }
    // Hand value: for 1, 2, ..., 60 the position is 0.95 * 59 = 56.05, so 57.05.
    let ramp: Vec<f64> = (1..=60).map(f64::from).collect();
    assert!((percentile_sorted(&ramp, 0.95) - 57.05).abs() < 1e-12);
    assert_eq!(percentile_sorted(&[], 0.95), 0.0);
    assert_eq!(percentile_sorted(&[2.5], 0.95), 2.5);
}

#[test]
fn running_rms_matches_batch() {
    let mut rng = Xoshiro256StarStar::seed_from_u64(9);
    let x: Vec<f64> = (0..123_457).map(|_| 0.2 * rng.normal_pair().0).collect();
    let mut s = ComfortStatistics::new(2e-3).unwrap();
    for &v in &x {
        s.push(v).unwrap();
    }
    let batch = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    assert!((s.running_rms() / batch - 1.0).abs() < 1e-12);
    assert_eq!(s.completed_blocks(), 123_457 * 2 / 5000);
}

/// A step that does not divide 5 s: block mean squares against an independent
/// time-domain integral of the zero-order-hold signal over [5b, 5b + 5).
#[test]
fn straddling_samples_are_split_by_time() {
    let h = 0.003;
    let mut rng = Xoshiro256StarStar::seed_from_u64(21);
    let x: Vec<f64> = (0..40_000).map(|_| rng.normal_pair().0).collect();
    let mut s = ComfortStatistics::new(h).unwrap();
    assert!(!s.blocks_are_whole_samples());
    for &v in &x {
        s.push(v).unwrap();
    }
    let blocks = (x.len() as f64 * h / 5.0).floor() as usize;
    assert_eq!(s.completed_blocks(), blocks);
    let mut expected = Vec::new();
    for b in 0..blocks {
        let (b0, b1) = (5.0 * b as f64, 5.0 * (b + 1) as f64);
        let mut integral = 0.0;
        for (i, &v) in x.iter().enumerate() {
            let (t0, t1) = (i as f64 * h, (i + 1) as f64 * h);
            let overlap = t1.min(b1) - t0.max(b0);
            if overlap > 0.0 {
                integral += v * v * overlap;
            }
        }
        expected.push((integral / 5.0).sqrt());
    }
    let mut sorted = expected.clone();
    sorted.sort_by(f64::total_cmp);
    for (a, e) in s.block_rms_sorted().iter().zip(&sorted) {
        assert!((a / e - 1.0).abs() < 1e-9, "{a} vs {e}");
    }
    assert!((s.rms5() / expected[blocks - 1] - 1.0).abs() < 1e-9);
}

/// Steps that divide 5 s give the same blocks for a signal that is constant over each
/// coarse step.
#[test]
fn dividing_steps_agree() {
    let levels = [0.3, -1.2, 0.7, 2.0, -0.1, 0.9, 1.1, -0.4];
    let (mut coarse, mut fine) = (
        ComfortStatistics::new(0.05).unwrap(),
        ComfortStatistics::new(0.01).unwrap(),
    );
    for i in 0..2000 {
        let v = levels[i % levels.len()];
        coarse.push(v).unwrap();
        for _ in 0..5 {
            fine.push(v).unwrap();
        }
    }
    assert_eq!(coarse.completed_blocks(), 20);
    assert_eq!(fine.completed_blocks(), 20);
    for (a, b) in coarse
        .block_rms_sorted()
        .iter()
        .zip(fine.block_rms_sorted())
    {
        assert!((a / b - 1.0).abs() < 1e-13);
    }
    assert!((coarse.n_gauss() / fine.n_gauss() - 1.0).abs() < 1e-13);
}

#[test]
fn defined_before_first_block_and_validation() {
    let mut s = ComfortStatistics::new(1e-3).unwrap();
    assert_eq!((s.rms5(), s.n_mv(), s.n_gauss()), (0.0, 0.0, 0.0));
    s.push(1.0).unwrap();
    assert_eq!((s.rms5(), s.n_mv(), s.completed_blocks()), (0.0, 0.0, 0));
    assert!(s.n_gauss() > 0.0);
    assert!(s.push(f64::NAN).is_err());
    assert!(ComfortStatistics::new(0.0).is_err());
    assert!(ComfortStatistics::new(5.1).is_err());
    let mut one = ComfortStatistics::new(5.0).unwrap();
    one.push(2.0).unwrap();
    assert_eq!((one.completed_blocks(), one.rms5()), (1, 2.0));
}

#[test]
fn snapshot_restores_bit_for_bit() {
    let mut rng = Xoshiro256StarStar::seed_from_u64(77);
    for h in [1e-3, 0.003] {
        let mut s = ComfortStatistics::new(h).unwrap();
        for _ in 0..17_000 {
            s.push(rng.normal_pair().0).unwrap();
        }
        let saved = s.to_bytes();
        let mut r = ComfortStatistics::from_bytes(&saved).unwrap();
        assert_eq!(r, s);
        for _ in 0..30_000 {
            let v = rng.normal_pair().0;
            s.push(v).unwrap();
            r.push(v).unwrap();
        }
        assert_eq!(r, s);
        assert_eq!(r.n_mv().to_bits(), s.n_mv().to_bits());
        assert!(ComfortStatistics::from_bytes(&saved[1..]).is_err());
    }
}

#[test]
fn a_longer_step_counts_as_its_duration() {
    // a_w held over 2h in one push equals two pushes of h (blocks and running rms)
    let h = 1e-3;
    let mut rng = Xoshiro256StarStar::seed_from_u64(17);
    let values: Vec<f64> = (0..9000).map(|_| rng.normal_pair().0).collect();
    let mut single = ComfortStatistics::new(h).unwrap();
    let mut mixed = ComfortStatistics::new(h).unwrap();
    for (i, &a) in values.iter().enumerate() {
        single.push(a).unwrap();
        single.push(a).unwrap();
        if i % 3 == 0 {
            mixed.push_for(a, 2.0 * h).unwrap();
        } else {
            mixed.push_for(a, h).unwrap();
            mixed.push_for(a, h).unwrap();
        }
    }
    assert_eq!(single.completed_blocks(), 3);
    assert_eq!(mixed.completed_blocks(), 3);
    for (a, b) in single
        .block_rms_sorted()
        .iter()
        .zip(mixed.block_rms_sorted())
    {
        assert!((a / b - 1.0).abs() < 1e-12, "{a} {b}");
    }
    assert!((single.running_rms() / mixed.running_rms() - 1.0).abs() < 1e-12);
    assert!(mixed.push_for(1.0, 0.0).is_err());
    // a restored copy continues identically
    let mut copy = ComfortStatistics::from_bytes(&mixed.to_bytes()).unwrap();
    copy.push_for(0.5, 3.0 * h).unwrap();
    mixed.push_for(0.5, 3.0 * h).unwrap();
    assert_eq!(copy, mixed);
}
