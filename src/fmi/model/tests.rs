use super::*;
use crate::coach::IntegerParameter;
use crate::fmi::variables::table_with_time;
use crate::model::points::Point;
use crate::sim::Output;

fn vr_of(model: &Model, binding: Binding) -> u32 {
    model
        .table()
        .iter()
        .find(|v| v.binding == binding)
        .unwrap_or_else(|| panic!("{binding:?} is in the table"))
        .vr
}

/// A model of `table` (FMI 3.0's, with `time`) on the random rail at 200 km/h, run.
fn riding(continuous: bool) -> Model {
    let mut model = if continuous {
        Model::continuous_with_table(table_with_time())
    } else {
        Model::with_table(table_with_time())
    };
    let names = crate::fmi3::model::NAMES;
    let source = vr_of(&model, Binding::Integer(IntegerParameter::TrackSource));
    model
        .set_integers(&names, &[VarType::Enumeration], true, &[source], &[4])
        .unwrap();
    let speed = vr_of(&model, Binding::Parameter(Parameter::Speed));
    model
        .set_reals(&names, true, &[speed], &[200.0 / 3.6])
        .unwrap();
    model.enter_initialization();
    model.exit_initialization().unwrap();
    model
}

/// The comfort outputs (a_w and the three statistics at every point) in a mixed order
/// with repeats: a list the plan reads in place from a stepping coach.
fn comfort_list(model: &Model) -> Vec<u32> {
    let mut list = Vec::new();
    for what in [
        ComfortOutput::NGauss,
        ComfortOutput::Rms5,
        ComfortOutput::NMv,
    ] {
        for p in [Point::B2, Point::C, Point::B1] {
            list.push(vr_of(model, Binding::Output(Observable::Comfort(what, p))));
        }
    }
    for p in Point::ALL {
        let aw = Observable::Sim(Output::WeightedAcceleration(p));
        list.insert(2 * p.index() + 1, vr_of(model, Binding::Output(aw)));
    }
    list.push(list[0]);
    list.push(list[3]);
    list
}

/// Reading only comfort outputs and simulator outputs (the plan's view, read in place
/// from a stepping coach, with the weighted accelerations alone when no other output is
/// read, else with all outputs) gives the same bits as the general path (the same list with a
/// parameter, `time`, an input, the distance, a state and a derivative after it) and as
/// Coach::observe, before the first step (no statistics yet) and over 11 s (two blocks
/// completed, so N_MV's percentile is taken), for a stepping coach and for one in
/// continuous time (whose view read falls back to the general path).
#[test]
fn the_view_read_gives_the_general_path_bits() {
    let names = crate::fmi3::model::NAMES;
    for continuous in [false, true] {
        let mut model = riding(continuous);
        let list = comfort_list(&model);
        let extra = [
            Binding::Parameter(Parameter::ZetaC),
            Binding::Time,
            Binding::Input(Input::DampingFactor(crate::model::parts::Bogie::B2)),
            Binding::Output(Observable::Distance),
            Binding::State(ContinuousState::Distance),
            Binding::Derivative(ContinuousState::System(3)),
        ]
        .map(|b| vr_of(&model, b));
        let mut mixed = list.clone();
        mixed.extend(extra);
        mixed.push(list[1]);
        // a view that also reads another simulator output takes all outputs
        let mut with_outputs = list.clone();
        let acceleration = Observable::Sim(Output::CarbodyAcceleration(Point::B1));
        with_outputs.push(vr_of(&model, Binding::Output(acceleration)));
        let mut x = [0.0; N_CONTINUOUS_STATES];
        for step in 0..1100 {
            if step % 100 == 0 || step == 1099 {
                let mut fast = vec![f64::NAN; list.len()];
                model.get_reals(&names, &list, &mut fast).unwrap();
                assert_eq!(model.read_plan.view.len(), list.len());
                let mut general = vec![f64::NAN; mixed.len()];
                model.get_reals(&names, &mixed, &mut general).unwrap();
                assert!(model.read_plan.view.is_empty());
                for (k, vr) in list.iter().enumerate() {
                    let Binding::Output(q) = model.table()[*vr as usize].binding else {
                        unreachable!("outputs only")
                    };
                    let observed = model.coach.observe(q).unwrap();
                    assert_eq!(fast[k].to_bits(), general[k].to_bits(), "{q:?} {step}");
                    assert_eq!(fast[k].to_bits(), observed.to_bits(), "{q:?} {step}");
                }
                assert_eq!(general[mixed.len() - 1].to_bits(), fast[1].to_bits());
                let mut both = vec![f64::NAN; with_outputs.len()];
                model.get_reals(&names, &with_outputs, &mut both).unwrap();
                assert_eq!(model.read_plan.view.len(), with_outputs.len());
                let observed = model.coach.observe(acceleration).unwrap();
                assert_eq!(both[list.len()].to_bits(), observed.to_bits(), "{step}");
                for (k, v) in fast.iter().enumerate() {
                    assert_eq!(v.to_bits(), both[k].to_bits(), "{step}");
                }
            }
            if continuous {
                // an explicit Euler walk of the continuous coach, committed as a step
                let t = model.time_s();
                model.continuous_states(&mut x).unwrap();
                let mut dx = [0.0; N_CONTINUOUS_STATES];
                model.derivatives(&mut dx).unwrap();
                for (xi, di) in x.iter_mut().zip(dx) {
                    *xi += 1e-3 * di;
                }
                model.set_time(t + 1e-3).unwrap();
                model.set_continuous_states(&x).unwrap();
                model.completed_integrator_step().unwrap();
            } else {
                let t = model.time_s();
                model.do_step(t, 1e-2).unwrap();
            }
        }
        if !continuous {
            let blocks = model.coach.drive().comfort().unwrap()[1].completed_blocks();
            assert_eq!(blocks, 2, "N_MV is a percentile of two blocks");
        }
    }
}
