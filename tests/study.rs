//! The damping study: optimum and compromise checked against direct evaluations of the
//! comfort index around the values it reports.
// Index loops mirror the formulas (sums over axles j and points p) in these tests.
#![allow(clippy::needless_range_loop)]

use railride::comfort::ComfortModel;
use railride::study::{self, Criterion, Grid, StudyConfig};
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Point, Vehicle, VehicleParams};

fn small_config() -> StudyConfig {
    StudyConfig {
        speeds_kmh: Grid::new(50.0, 300.0, 25.0).unwrap(),
        zetas: Grid::new(0.05, 0.40, 0.01).unwrap(),
        track: TrackQuality::Low,
        compromise_range_kmh: (150.0, 300.0),
        weights: [2.0, 1.0, 1.0],
    }
}

#[test]
fn optimum_is_a_minimum_to_within_1e_3() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let cm = ComfortModel::standard(&v);
    let cfg = small_config();
    let r = study::run(&cm, &cfg, &|_, _| {}).unwrap();
    let spec = TrackSpectrum::ore_b176(cfg.track);
    let (zmin, zmax) = (0.05, 0.40);
    let mut interior = 0;
    for (i, &kmh) in r.speeds_kmh.iter().enumerate() {
        for point in Point::ALL {
            let p = point as usize;
            let o = r.optimum[i][p];
            let n = |z: f64| cm.n_mv(kmh / 3.6, z, &spec)[p];
            assert!((n(o.zeta_opt) - o.n_mv_min).abs() < 1e-12 * o.n_mv_min);
            // no grid value is lower than the reported minimum
            for row in &r.n_mv[i] {
                assert!(row[p] >= o.n_mv_min * (1.0 - 1e-12), "{kmh} {point}");
            }
            // the true minimiser lies within 1e-3: N_MV rises 1e-3 away on both sides
            if o.zeta_opt - 1e-3 > zmin && o.zeta_opt + 1e-3 < zmax {
                interior += 1;
                assert!(!o.at_bound);
                assert!(
                    n(o.zeta_opt - 1e-3) > o.n_mv_min && n(o.zeta_opt + 1e-3) > o.n_mv_min,
                    "{kmh} {point} {o:?}"
                );
            } else {
                assert!(o.at_bound, "{kmh} {point} {o:?}");
            }
        }
    }
    assert!(interior > 20, "most optima are interior");
    // the study's finding: the centre wants less damping than the bogie ends on average
    let mean =
        |p: usize| r.optimum.iter().map(|o| o[p].zeta_opt).sum::<f64>() / r.optimum.len() as f64;
    assert!(mean(0) < mean(1) && mean(0) < mean(2));
}

#[test]
fn compromises_minimise_their_criteria() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let cm = ComfortModel::standard(&v);
    let cfg = small_config();
    let r = study::run(&cm, &cfg, &|_, _| {}).unwrap();
    let spec = TrackSpectrum::ore_b176(cfg.track);
    let in_range: Vec<f64> = r
        .speeds_kmh
        .iter()
        .copied()
        .filter(|v| (150.0..=300.0).contains(v))
        .collect();
    let table = |z: f64| -> Vec<[f64; 3]> {
        in_range
            .iter()
            .map(|v| cm.n_mv(v / 3.6, z, &spec))
            .collect()
    };
    let worst = |z: f64| table(z).iter().flatten().copied().fold(0.0, f64::max);
    let weighted = |z: f64| {
        let t = table(z);
        let w = [2.0, 1.0, 1.0];
        (0..3)
            .map(|p| w[p] * t.iter().map(|r| r[p]).sum::<f64>() / t.len() as f64)
            .sum::<f64>()
            / 4.0
    };
    assert_eq!(r.compromises.len(), 2);
    for c in &r.compromises {
        let f: &dyn Fn(f64) -> f64 = match c.criterion {
            Criterion::Minimax => &worst,
            Criterion::WeightedSum(_) => &weighted,
        };
        assert!((f(c.zeta) - c.value).abs() < 1e-9 * c.value);
        for k in 0..=350 {
            let z = 0.05 + 0.001 * k as f64;
            assert!(
                f(z) >= c.value - 1e-6 * c.value,
                "{:?}: f({z}) = {} < {}",
                c.criterion,
                f(z),
                c.value
            );
        }
        assert_eq!(c.speed_indices.len(), in_range.len());
        // what each point loses against its own optimum is never negative
        for k in 0..c.speed_indices.len() {
            for point in Point::ALL {
                assert!(r.loss_percent(c, k, point) > -1e-6);
            }
        }
    }
}

#[test]
fn configuration_errors_name_the_problem() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let cm = ComfortModel::standard(&v);
    let mut cfg = small_config();
    cfg.compromise_range_kmh = (400.0, 500.0);
    let msg = study::run(&cm, &cfg, &|_, _| {}).unwrap_err().to_string();
    assert!(msg.contains("compromise"), "{msg}");
    assert!(
        "300:50:1"
            .parse::<Grid>()
            .unwrap_err()
            .to_string()
            .contains("grid end")
    );
    assert!(
        "0.05:0.4:0.03"
            .parse::<Grid>()
            .unwrap_err()
            .to_string()
            .contains("divides")
    );
    assert!("a:b:c".parse::<Grid>().is_err());
    assert_eq!("0.05:0.40:0.01".parse::<Grid>().unwrap().values().len(), 36);
    assert_eq!("50:300:1".parse::<Grid>().unwrap().values()[250], 300.0);
    assert_eq!("0.05:0.40:0.01".parse::<Grid>().unwrap().values()[3], 0.08);
}
