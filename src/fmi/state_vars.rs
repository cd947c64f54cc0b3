//! The continuous states and their derivatives as variables (causality local), appended
//! to the table after the track and comfort variables so that no earlier value
//! reference moved. A Model Exchange host reads and sets them as vectors
//! (fmi2GetContinuousStates, fmi2GetDerivatives); the variables give each slot a name,
//! a unit and the `derivative` link of the model description. In Co-Simulation they can
//! be read too (the stepping coach has the same states, see
//! [`crate::coach::Coach::continuous_state`]).

use super::variables::{Binding, Entry};
use crate::coach::ContinuousState;
use crate::model::matrices::dof;
use crate::sim::system::{N_FILTER, N_VEHICLE};

/// Unit, display unit and description of a continuous state, and the unit of its
/// derivative.
fn describe(slot: ContinuousState) -> (&'static str, Option<&'static str>, String, &'static str) {
    let rotation = |k: usize| matches!(k, dof::TH_C) || k == dof::th_b(0) || k == dof::th_b(1);
    let coordinate = [
        "carbody bounce",
        "carbody pitch",
        "carbody first bending modal coordinate",
        "front bogie bounce",
        "front bogie pitch",
        "rear bogie bounce",
        "rear bogie pitch",
    ];
    match slot {
        ContinuousState::System(k) if k < dof::NAMES.len() => {
            let (unit, display, rate) = if rotation(k) {
                ("rad", Some("deg"), "rad/s")
            } else {
                ("m", Some("mm"), "m/s")
            };
            let text = format!(
                "Continuous state: {} (equals coordinates.{})",
                coordinate[k],
                dof::NAMES[k]
            );
            (unit, display, text, rate)
        }
        ContinuousState::System(i) if i < N_VEHICLE => {
            let k = i - dof::NAMES.len();
            let (unit, rate) = if rotation(k) {
                ("N.m.s", "N.m")
            } else {
                ("N.s", "N")
            };
            let text = format!(
                "Continuous state: generalised momentum of the {}, (M p' - P eta)_{}: \
                 mass times rate minus the primary dampers' share of the track input",
                coordinate[k],
                dof::NAMES[k]
            );
            (unit, None, text, rate)
        }
        ContinuousState::System(i) => {
            let (f, k) = ((i - N_VEHICLE) / N_FILTER, (i - N_VEHICLE) % N_FILTER);
            let point = crate::Point::ALL[f].name();
            let text = format!(
                "Continuous state {} of the EN 12299 W_ab filter of comfort.aw_{point} \
                 (two states per second-order section, z1 = w x and z2 = x' of its \
                 controllable form)",
                k + 1
            );
            ("m/s", None, text, "m/s2")
        }
        ContinuousState::Distance => (
            "m",
            None,
            "Continuous state: distance travelled by the carbody centre, d/dt = \
             vehicle.speed (equals track.distance); the internal rails are functions of it"
                .into(),
            "m/s",
        ),
        ContinuousState::BlockIntegral(p) => (
            "m2/s3",
            None,
            format!(
                "Continuous state: integral of comfort.aw_{0}^2 over the current 5 s block, \
                 d/dt = comfort.aw_{0}^2; reset to 0 at each block end (a time event), \
                 where comfort.rms5_{0} = sqrt(integral / 5 s)",
                p.name()
            ),
            "m2/s4",
        ),
    }
}

/// Appends the continuous states, then their derivatives.
pub(super) fn push_states_and_derivatives(entries: &mut Vec<Entry>) {
    for slot in ContinuousState::all() {
        let (unit, display, description, _) = describe(slot);
        entries.push(Entry::new(Binding::State(slot), unit, display, description));
    }
    for slot in ContinuousState::all() {
        let (_, _, _, rate) = describe(slot);
        entries.push(Entry::new(
            Binding::Derivative(slot),
            rate,
            None,
            format!("Time derivative of {} (Model Exchange)", slot.name()),
        ));
    }
}
