//! A second, independent FMI 2.0 and FMI 3.0 host: the `fmi` crate (0.8) imports the
//! packaged FMUs (the FMI 3.0 one at the end of this file),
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

/// The `fmi` crate's FMI 3.0 importer on railride-fmi3.fmu: its own schema code parses
/// the FMI 3.0 model description, its own bindings instantiate the Co-Simulation
/// interface; a ride gives the library simulator's results, the variable dependencies
/// are the model description's, and Model Exchange is refused.
#[test]
fn fmi_crate_runs_the_fmi3_fmu_like_the_library() {
    use fmi::fmi3::import::Fmi3Import;
    use fmi::fmi3::{CoSimulation as Cs3, Common as Common3, Fmi3Model, GetSet};
    let dir = scratch("fmi-crate-3");
    let fmu = without_float_units(&fmu3_path(), &dir);
    let import: Fmi3Import =
        fmi::import::from_path(&fmu).expect("the fmi crate imports railride-fmi3.fmu");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(
        md.instantiation_token,
        railride::fmi::variables::instantiation_token()
    );
    assert!(import.instantiate_me("me", false, true).is_err());
    let table = railride::fmi::variables::table();
    let vr_of = |name: &str| table.iter().find(|v| v.name == name).unwrap().vr;
    let eta: Vec<u32> = (1..=4).map(|j| vr_of(&format!("track.eta_{j}"))).collect();
    let force = vr_of("suspension.force_1");
    let outputs: Vec<u32> = table
        .iter()
        .filter(|v| {
            matches!(
                v.binding,
                railride::fmi::variables::Binding::Output(railride::coach::Observable::Sim(_))
            )
        })
        .map(|v| v.vr)
        .collect();

    let mut inst = import
        .instantiate_cs("fmi-crate-3", false, true, false, false, &[])
        .unwrap();
    inst.enter_initialization_mode(None, 0.0, Some(3.0))
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let acc_c = vr_of("carbody.acc_C");
    let deps = inst.get_variable_dependencies(acc_c).unwrap();
    let n = inst.get_number_of_variable_dependencies(acc_c).unwrap();
    assert_eq!(deps.len(), n);
    assert_eq!(n, 9, "the eight inputs and track.eta");

    let h = 1e-3;
    let mut sim = Simulator::new(vehicle(), ZETA, h).unwrap();
    sim.settle();
    let leads = axle_leads_s(&vehicle(), SPEED_M_PER_S);
    let mut y = vec![0.0; outputs.len()];
    let mut worst = 0.0f64;
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..3000 {
        let t = k as f64 * h;
        let e: Vec<f64> = (0..4)
            .map(|j| 2e-3 * (9.0 * (t + leads[j])).sin())
            .collect();
        let f = if k > 1500 { 5e3 } else { 0.0 };
        inst.set_float64(&eta, &e).unwrap();
        inst.set_float64(&[force], &[f]).unwrap();
        inst.do_step(
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .unwrap();
        assert!(!event && !terminate && !early && last == t + h);
        inst.get_float64(&outputs, &mut y).unwrap();
        for (j, ej) in e.iter().enumerate() {
            sim.set_linear_input(j, *ej);
        }
        sim.set_linear_input(4, f);
        sim.step(h).unwrap();
        for (a, b) in y.iter().zip(sim.outputs().iter()) {
            worst = worst.max((a - b).abs() / b.abs().max(1e-12));
        }
    }
    assert!(worst < 1e-12, "fmi crate (FMI 3.0) vs library: {worst}");
    assert!(y[Output::CarbodyAcceleration(railride::Point::C).index()].abs() > 1e-4);
    inst.terminate().unwrap();
    drop(inst);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A copy of the FMI 3.0 FMU in `dir` whose model description has no `unit` and
/// `displayUnit` attributes on its Float64 variables. fmi-schema 0.8 (the `fmi` crate's
/// parser) rejects them as unknown attributes of `<Float64>`, though the FMI 3.0 schema
/// declares both (fmpy validates the unaltered file against it); everything else of the
/// FMU is untouched.
fn without_float_units(fmu: &std::path::Path, dir: &std::path::Path) -> std::path::PathBuf {
    use std::io::{Read, Write};
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let copy = dir.join("railride-fmi3.fmu");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&copy).unwrap());
    for k in 0..zip.len() {
        let mut entry = zip.by_index(k).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            let stripped: String = text
                .lines()
                .map(|l| {
                    if !l.trim_start().starts_with("<Float64 ") {
                        return format!("{l}\n");
                    }
                    let mut l = l.to_string();
                    for attr in [" unit=\"", " displayUnit=\""] {
                        if let Some(a) = l.find(attr) {
                            let end = a + attr.len() + l[a + attr.len()..].find('"').unwrap() + 1;
                            l.replace_range(a..end, "");
                        }
                    }
                    format!("{l}\n")
                })
                .collect();
            assert!(
                !stripped
                    .lines()
                    .any(|l| l.trim_start().starts_with("<Float64 ") && l.contains(" unit="))
            );
            bytes = stripped.into_bytes();
        }
        out.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        out.write_all(&bytes).unwrap();
    }
    out.finish().unwrap();
    copy
}
