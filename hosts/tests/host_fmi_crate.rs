//! A second, independent FMI 2.0 host: the `fmi` crate (0.8) imports the packaged FMU,
//! parses its model description with its own schema code, instantiates it through its
//! own bindings (bindgen on the official headers) and runs a co-simulation loop. The
//! results must equal the library simulator's, and the exact directional derivatives
//! must equal finite differences of the outputs (the outputs are linear in eta and the
//! forces and affine in the damping factors, so differences are exact up to rounding).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use railride::sim::{Output, Simulator};

fn import() -> Fmi2Import {
    fmi::import::from_path(fmu_path()).expect("the fmi crate imports railride.fmu")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("{name} is declared"))
        .value_reference
}

#[test]
fn fmi_crate_runs_the_fmu_like_the_library() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.guid, railride::fmi::variables::guid());
    assert_eq!(md.num_variables(), railride::fmi::variables::table().len());
    let eta: Vec<u32> = (1..=4)
        .map(|j| vr(&import, &format!("track.eta_{j}")))
        .collect();
    let force = vr(&import, "suspension.force_1");
    let outputs: Vec<u32> = railride::fmi::variables::table()
        .iter()
        .filter(|v| {
            matches!(
                v.binding,
                railride::fmi::variables::Binding::Output(railride::coach::Observable::Sim(_))
            )
        })
        .map(|v| v.vr)
        .collect();

    let mut inst = import.instantiate_cs("fmi-crate", false, true).unwrap();
    inst.setup_experiment(None, 0.0, Some(3.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();

    let h = 1e-3;
    let mut sim = Simulator::new(vehicle(), ZETA, h).unwrap();
    sim.settle();
    let leads = axle_leads_s(&vehicle(), SPEED_M_PER_S);
    let mut y = vec![0.0; outputs.len()];
    let mut worst = 0.0f64;
    for k in 0..3000 {
        let t = k as f64 * h;
        let e: Vec<f64> = (0..4)
            .map(|j| 2e-3 * (9.0 * (t + leads[j])).sin())
            .collect();
        let f = if k > 1500 { 5e3 } else { 0.0 };
        inst.set_real(&eta, &e).unwrap();
        inst.set_real(&[force], &[f]).unwrap();
        inst.do_step(t, h, true).unwrap();
        inst.get_real(&outputs, &mut y).unwrap();
        for (j, ej) in e.iter().enumerate() {
            sim.set_linear_input(j, *ej);
        }
        sim.set_linear_input(4, f);
        sim.step(h).unwrap();
        for (a, b) in y.iter().zip(sim.outputs().iter()) {
            worst = worst.max((a - b).abs() / b.abs().max(1e-12));
        }
    }
    assert!(worst < 1e-12, "fmi crate vs library: {worst}");
    assert!(y[Output::CarbodyAcceleration(railride::Point::C).index()].abs() > 1e-4);
    // a step past the declared stop time is refused
    assert!(inst.do_step(3.0, 0.5, true).is_err());
}

#[test]
fn fmi_crate_directional_derivatives_equal_finite_differences() {
    let import = import();
    let names = [
        "track.eta_1",
        "track.eta_4",
        "suspension.force_2",
        "suspension.damping_factor_1",
        "suspension.damping_factor_2",
    ];
    let knowns: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
    let unknowns: Vec<u32> = [
        "carbody.acc_C",
        "carbody.acc_B1",
        "rates.z_b1",
        "suspension.stroke_rate_2",
        "comfort.aw_B2",
    ]
    .iter()
    .map(|n| vr(&import, n))
    .collect();
    let mut inst = import.instantiate_cs("dd", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // move away from rest so that the damping factors matter
    for k in 0..200 {
        let t = k as f64 * 1e-3;
        inst.set_real(&knowns[..2], &[3e-3 * (20.0 * t).sin(), -1e-3])
            .unwrap();
        inst.do_step(t, 1e-3, true).unwrap();
    }
    let mut base = vec![0.0; unknowns.len()];
    inst.get_real(&unknowns, &mut base).unwrap();
    let mut start = vec![0.0; knowns.len()];
    inst.get_real(&knowns, &mut start).unwrap();
    for (i, known) in knowns.iter().enumerate() {
        let delta = if names[i].contains("damping") {
            0.5
        } else if names[i].contains("force") {
            1e3
        } else {
            1e-3
        };
        // fmi 0.8 asserts as many knowns as unknowns: one unknown per call
        let mut dd = vec![0.0; unknowns.len()];
        for (u, d) in unknowns.iter().zip(dd.iter_mut()) {
            let mut one = [0.0];
            inst.get_directional_derivative(&[*u], &[*known], &[1.0], &mut one)
                .unwrap();
            *d = one[0];
        }
        inst.set_real(&[*known], &[start[i] + delta]).unwrap();
        let mut moved = vec![0.0; unknowns.len()];
        inst.get_real(&unknowns, &mut moved).unwrap();
        inst.set_real(&[*known], &[start[i]]).unwrap();
        for (u, ((m, b), d)) in moved.iter().zip(&base).zip(&dd).enumerate() {
            let fd = (m - b) / delta;
            let scale = fd.abs().max(d.abs()).max(1e-12);
            assert!(
                (fd - d).abs() / scale < 1e-7,
                "d output {u} / d {}: directional {d}, difference {fd}",
                names[i]
            );
        }
    }
}
