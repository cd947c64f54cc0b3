//! A second, independent FMI 2.0 and FMI 3.0 host: the `fmi` crate (0.8) imports the
//! packaged FMUs (the FMI 3.0 one and the FMI 2.0 Model Exchange host at the end of this
//! file),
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
/// interface; a ride gives the library simulator's results and the variable
/// dependencies are the model description's.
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
    // Model Exchange is offered too (the fmi crate parses the <ModelExchange> element)
    assert!(import.instantiate_me("me", false, true).is_ok());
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
    // the one ModelStructure of both interfaces: the eight inputs and track.eta, and
    // (Model Exchange) the continuous states the acceleration depends on
    let fmi3_table = railride::fmi::variables::table_with_time();
    let expected = railride::fmi::structure::continuous_dependencies(&fmi3_table)
        .into_iter()
        .find(|(vr, _)| *vr == acc_c)
        .unwrap()
        .1;
    assert_eq!(n, expected.len());
    let inputs = expected
        .iter()
        .filter(|vr| {
            fmi3_table[**vr as usize].causality == railride::fmi::variables::Causality::Input
        })
        .count();
    assert_eq!(inputs, 9, "the eight inputs and track.eta");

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

/// The `fmi` crate as an FMI 3.0 Model Exchange host on railride-fmi3.fmu: its own
/// bindings instantiate Model Exchange, run the event iteration and the same RK4 loop as
/// the FMI 2.0 test above (axle inputs of two frequencies, 1 ms steps, 4 s), and must
/// give the library's continuous `Coach` driven by that loop bit for bit. The nominals
/// it reads from fmi3GetNominalsOfContinuousStates are the ones its own parser found in
/// the description's declared Float64Types.
#[test]
fn fmi_crate_as_an_fmi3_model_exchange_host_matches_the_library_coach() {
    use fmi::EventFlags;
    use fmi::fmi3::import::Fmi3Import;
    use fmi::fmi3::{Common as Common3, Fmi3Model, GetSet, ModelExchange as Me3};
    use railride::coach::{Coach, N_CONTINUOUS_STATES as NX};

    let dir = scratch("fmi-crate-3-me");
    let fmu = without_float_units(&fmu3_path(), &dir);
    let import: Fmi3Import =
        fmi::import::from_path(&fmu).expect("the fmi crate imports railride-fmi3.fmu");
    let md = import.model_description();
    assert!(md.model_exchange.is_some());
    let type_nominals: Vec<f64> = md
        .type_definitions
        .iter()
        .flat_map(|t| &t.type_definitions)
        .filter_map(|t| match t {
            fmi::schema::fmi3::TypeDefinition::Float64(f) => f.nominal,
            _ => None,
        })
        .collect();
    let table = railride::fmi::variables::table_with_time();
    let vr_of = |name: &str| table.iter().find(|v| v.name == name).unwrap().vr;
    let eta: Vec<u32> = (1..=4).map(|j| vr_of(&format!("track.eta_{j}"))).collect();
    let leads = axle_leads_s(&vehicle(), SPEED_M_PER_S);
    let (h, n) = (1e-3, 4000);

    let mut inst = import
        .instantiate_me("fmi-crate-3-me", false, true)
        .unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = EventFlags {
        discrete_states_need_update: true,
        ..EventFlags::default()
    };
    while flags.discrete_states_need_update {
        inst.update_discrete_states(&mut flags).unwrap();
    }
    assert!(!flags.terminate_simulation);
    assert_eq!(flags.next_event_time, Some(5.0));
    inst.enter_continuous_time_mode().unwrap();
    let mut nominals = vec![0.0; NX];
    inst.get_nominals_of_continuous_states(&mut nominals)
        .unwrap();
    for v in &nominals {
        assert!(*v > 0.0 && v.is_finite());
        assert!(type_nominals.contains(v), "nominal {v} in no Float64Type");
    }
    for v in &type_nominals {
        assert!(nominals.contains(v), "type nominal {v} of no state");
    }
    let mut x_fmu = vec![0.0; NX];
    inst.get_continuous_states(&mut x_fmu).unwrap();

    let mut coach = Coach::new_continuous();
    coach.start().unwrap();
    coach.event_update().unwrap();
    let mut x_lib = vec![0.0; NX];
    coach.continuous_states(&mut x_lib).unwrap();
    assert_eq!(x_fmu, x_lib, "the same static equilibrium");

    {
        let inst = std::cell::RefCell::new(&mut inst);
        let mut rhs = |t: f64, e: &[f64; 4], x: &[f64], dx: &mut [f64]| {
            let mut i = inst.borrow_mut();
            i.set_time(t).unwrap();
            i.set_float64(&eta, e).unwrap();
            i.set_continuous_states(x).unwrap();
            i.get_continuous_state_derivatives(dx).unwrap();
        };
        let mut commit = |t: f64, x: &[f64]| {
            let mut i = inst.borrow_mut();
            i.set_time(t).unwrap();
            i.set_float64(&eta, &axle_heights(t, &leads)).unwrap();
            i.set_continuous_states(x).unwrap();
            let (mut enter, mut terminate) = (false, false);
            i.completed_integrator_step(true, &mut enter, &mut terminate)
                .unwrap();
            assert!(!enter && !terminate, "no event before 5 s");
        };
        rk4(&mut x_fmu, h, n, &leads, &mut rhs, &mut commit);
    }
    library_rk4(&mut coach, &mut x_lib, h, n, &leads);
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&x_fmu),
        bits(&x_lib),
        "fmi crate FMI 3.0 host vs library coach"
    );
    let mut aw = [0.0];
    inst.get_float64(&[vr_of("comfort.aw_C")], &mut aw).unwrap();
    assert!(aw[0].abs() > 1e-4, "the inputs move the coach: {}", aw[0]);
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

/// One evaluation of the right-hand side through any host: time, inputs, states in,
/// derivatives out.
type Rhs<'a> = dyn FnMut(f64, &[f64; 4], &[f64], &mut [f64]) + 'a;

/// The axle heights of the Model Exchange runs at time `t` (two frequencies, phased by
/// the axle leads).
fn axle_heights(t: f64, leads: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|j| {
        2e-3 * (9.0 * (t + leads[j])).sin() + 5e-4 * (41.0 * (t + leads[j])).cos()
    })
}

/// The library's continuous `Coach` (started, after its first event) driven by [`rk4`]
/// from `x` with the axle heights of `leads`: the reference both fmi-crate Model
/// Exchange hosts must reproduce bit for bit.
fn library_rk4(
    coach: &mut railride::coach::Coach,
    x: &mut [f64],
    h: f64,
    n: usize,
    leads: &[f64; 4],
) {
    use railride::coach::{Coach, Input, Setting};
    use railride::model::parts::Axle;
    let coach = std::cell::RefCell::new(coach);
    let set = |c: &mut Coach, t: f64, e: &[f64; 4], x: &[f64]| {
        c.set_time(t).unwrap();
        c.set_reals(
            Axle::ALL
                .iter()
                .zip(e)
                .map(|(a, v)| (Setting::Input(Input::AxleHeight(*a)), *v)),
        )
        .unwrap();
        c.set_continuous_states(x).unwrap();
    };
    let mut rhs = |t: f64, e: &[f64; 4], x: &[f64], dx: &mut [f64]| {
        let mut c = coach.borrow_mut();
        set(&mut c, t, e, x);
        c.derivatives(dx).unwrap();
    };
    let mut commit = |t: f64, x: &[f64]| {
        let mut c = coach.borrow_mut();
        set(&mut c, t, &axle_heights(t, leads), x);
        assert!(!c.completed_integrator_step().unwrap());
    };
    rk4(x, h, n, leads, &mut rhs, &mut commit);
}

/// Classical RK4 with step `h` for `n` steps from `x`, through `rhs`; `commit` after
/// each step (time, states).
fn rk4(
    x: &mut [f64],
    h: f64,
    n: usize,
    leads: &[f64; 4],
    rhs: &mut Rhs,
    commit: &mut dyn FnMut(f64, &[f64]),
) {
    let nx = x.len();
    let (mut k1, mut k2, mut k3, mut k4, mut y) = (
        vec![0.0; nx],
        vec![0.0; nx],
        vec![0.0; nx],
        vec![0.0; nx],
        vec![0.0; nx],
    );
    for k in 0..n {
        let t = k as f64 * h;
        rhs(t, &axle_heights(t, leads), x, &mut k1);
        for i in 0..nx {
            y[i] = x[i] + 0.5 * h * k1[i];
        }
        let mid = axle_heights(t + 0.5 * h, leads);
        rhs(t + 0.5 * h, &mid, &y, &mut k2);
        for i in 0..nx {
            y[i] = x[i] + 0.5 * h * k2[i];
        }
        rhs(t + 0.5 * h, &mid, &y, &mut k3);
        for i in 0..nx {
            y[i] = x[i] + h * k3[i];
        }
        rhs(t + h, &axle_heights(t + h, leads), &y, &mut k4);
        for i in 0..nx {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        commit(t + h, x);
    }
}

/// The `fmi` crate as a Model Exchange host: it instantiates the packaged FMU for Model
/// Exchange through its own bindings, runs the event iteration and an RK4 loop (axle
/// inputs of two frequencies, 1 ms steps, 4 s) and must give the library's continuous
/// `Coach` driven by the same loop bit for bit (the C ABI, the fmi crate's bindings and
/// its reading of the model description change nothing). The exact Jacobian products
/// of `fmi2GetDirectionalDerivative` with respect to states and inputs must equal
/// central differences of `fmi2GetDerivatives` (exact up to rounding: the derivatives
/// are linear in both, the comfort integrals' quadratic in the states).
#[test]
fn fmi_crate_as_a_model_exchange_host_matches_the_library_coach() {
    use fmi::EventFlags;
    use fmi::fmi2::instance::ModelExchange;
    use railride::coach::{Coach, N_CONTINUOUS_STATES as NX};

    let import = import();
    assert!(import.model_description().model_exchange.is_some());
    let eta: Vec<u32> = (1..=4)
        .map(|j| vr(&import, &format!("track.eta_{j}")))
        .collect();
    let leads = axle_leads_s(&vehicle(), SPEED_M_PER_S);
    let (h, n) = (1e-3, 4000);

    let mut inst = import.instantiate_me("fmi-crate-me", false, true).unwrap();
    inst.setup_experiment(Some(1e-6), 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = EventFlags::default();
    let event = |inst: &mut fmi::fmi2::instance::Instance<fmi::ME>, flags: &mut EventFlags| {
        flags.discrete_states_need_update = true;
        while flags.discrete_states_need_update {
            inst.new_discrete_states(flags).unwrap();
        }
        assert!(!flags.terminate_simulation);
    };
    event(&mut inst, &mut flags);
    assert_eq!(flags.next_event_time, Some(5.0));
    inst.enter_continuous_time_mode().unwrap();
    let mut nominals = vec![0.0; NX];
    inst.get_nominals_of_continuous_states(&mut nominals)
        .unwrap();
    assert!(nominals.iter().all(|v| *v > 0.0 && v.is_finite()));
    let mut x_fmu = vec![0.0; NX];
    inst.get_continuous_states(&mut x_fmu).unwrap();

    let mut coach = Coach::new_continuous();
    coach.start().unwrap();
    coach.event_update().unwrap();
    let mut x_lib = vec![0.0; NX];
    coach.continuous_states(&mut x_lib).unwrap();
    assert_eq!(x_fmu, x_lib, "the same static equilibrium");

    {
        let inst = std::cell::RefCell::new(&mut inst);
        let mut rhs = |t: f64, e: &[f64; 4], x: &[f64], dx: &mut [f64]| {
            let mut i = inst.borrow_mut();
            i.set_time(t).unwrap();
            i.set_real(&eta, e).unwrap();
            i.set_continuous_states(x).unwrap();
            i.get_derivatives(dx).unwrap();
        };
        let mut commit = |t: f64, x: &[f64]| {
            let mut i = inst.borrow_mut();
            i.set_time(t).unwrap();
            i.set_real(&eta, &axle_heights(t, &leads)).unwrap();
            i.set_continuous_states(x).unwrap();
            let (mut enter, mut terminate) = (false, false);
            i.completed_integrator_step(true, &mut enter, &mut terminate)
                .unwrap();
            assert!(!enter && !terminate, "no event before 5 s");
        };
        rk4(&mut x_fmu, h, n, &leads, &mut rhs, &mut commit);
    }
    library_rk4(&mut coach, &mut x_lib, h, n, &leads);
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&x_fmu),
        bits(&x_lib),
        "fmi crate host vs library coach"
    );
    let aw_c = vr(&import, "comfort.aw_C");
    let mut aw = [0.0];
    inst.get_real(&[aw_c], &mut aw).unwrap();
    assert!(aw[0].abs() > 1e-4, "the inputs move the coach: {}", aw[0]);

    // exact Jacobian products against central differences of the derivatives
    let states: Vec<u32> = ["states.z_c", "states.momentum_z_b1", "states.filter_B1_3"]
        .iter()
        .map(|n| vr(&import, n))
        .collect();
    let ders: Vec<u32> = [
        "der(states.momentum_z_c)",
        "der(states.filter_B1_1)",
        "der(states.aw2_integral_B1)",
    ]
    .iter()
    .map(|n| vr(&import, n))
    .collect();
    let index = |vr: u32| {
        railride::coach::ContinuousState::all()
            .iter()
            .position(|s| railride::fmi::variables::table()[vr as usize].name == s.name())
            .unwrap()
    };
    let mut worst = 0.0f64;
    for known in states.iter().chain(&eta) {
        let is_state = states.contains(known);
        let delta = if is_state {
            1e-4 * nominals[index(*known)]
        } else {
            1e-4
        };
        let mut probe = |d: f64, dx: &mut [f64]| {
            if is_state {
                let mut x = x_fmu.clone();
                x[index(*known)] += d;
                inst.set_continuous_states(&x).unwrap();
            } else {
                let mut e = [0.0];
                inst.get_real(&[*known], &mut e).unwrap();
                inst.set_real(&[*known], &[e[0] + d]).unwrap();
            }
            inst.get_derivatives(dx).unwrap();
            // back to the point
            if is_state {
                inst.set_continuous_states(&x_fmu).unwrap();
            } else {
                let mut e = [0.0];
                inst.get_real(&[*known], &mut e).unwrap();
                inst.set_real(&[*known], &[e[0] - d]).unwrap();
            }
        };
        let (mut up, mut down) = (vec![0.0; NX], vec![0.0; NX]);
        probe(delta, &mut up);
        probe(-delta, &mut down);
        for u in &ders {
            let mut exact = [0.0];
            inst.get_directional_derivative(&[*u], &[*known], &[1.0], &mut exact)
                .unwrap();
            let k = railride::fmi::variables::table()[*u as usize]
                .name
                .strip_prefix("der(")
                .and_then(|n| n.strip_suffix(')'))
                .map(|n| vr(&import, n))
                .map(index)
                .unwrap();
            let central = (up[k] - down[k]) / (2.0 * delta);
            let scale = exact[0].abs().max(central.abs()).max(1e-300);
            let error = (exact[0] - central).abs() / scale;
            if exact[0] != 0.0 || central != 0.0 {
                worst = worst.max(error);
                assert!(
                    error < 1e-6,
                    "d {} / d {}: exact {:e}, central difference {central:e}",
                    railride::fmi::variables::table()[*u as usize].name,
                    railride::fmi::variables::table()[*known as usize].name,
                    exact[0]
                );
            }
        }
    }
    println!(
        "fmi crate, Model Exchange: {n} RK4 steps bit for bit as the library coach; \
         Jacobian products within {worst:.1e} of central differences"
    );
    inst.enter_event_mode().unwrap();
    inst.terminate().unwrap();
}
