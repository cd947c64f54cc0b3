//! What a Model Exchange layer checks and resolves, whichever FMI version it speaks: the
//! lengths of the state and event-indicator vectors, and the value references of a
//! continuous-time directional derivative (knowns: inputs and states; unknowns: outputs
//! and state derivatives). Here rather than in `fmi2/` so that an FMI 3.0 Model Exchange
//! layer checks the same things with the same messages; the coach does the rest
//! ([`crate::coach::continuous`]).

use super::FmiError;
use super::variables::{Binding, Variable};
use crate::coach::{Known, N_CONTINUOUS_STATES, Unknown};

/// Number of event indicators: none, the FMU has only time events (the 5 s block ends),
/// which a host learns from the next event time and needs no root finding for.
pub(crate) const N_EVENT_INDICATORS: usize = 0;

/// The length of a state vector (`nx`, or `what`) the host passed: it must be the number
/// of continuous states, or the host and the FMU disagree about the model description.
pub(crate) fn check_nx(nx: usize, what: &str) -> Result<(), FmiError> {
    if nx == N_CONTINUOUS_STATES {
        Ok(())
    } else {
        Err(FmiError(format!(
            "{what} = {nx} is not allowed: this FMU has {N_CONTINUOUS_STATES} continuous \
             states (numberOfContinuousStates)"
        )))
    }
}

/// The length of the event-indicator vector the host passed (`ni`, or `what`): only 0.
pub(crate) fn check_ni(ni: usize, what: &str) -> Result<(), FmiError> {
    if ni == N_EVENT_INDICATORS {
        Ok(())
    } else {
        Err(FmiError(format!(
            "{what} = {ni} is not allowed: this FMU has {N_EVENT_INDICATORS} event \
             indicators (its events are time events)"
        )))
    }
}

/// An unknown of a continuous-time directional derivative: an output or a state
/// derivative.
pub(crate) fn unknown_of(var: &Variable) -> Result<Unknown, FmiError> {
    let vr = var.vr;
    match var.binding {
        Binding::Output(q) => Ok(Unknown::Output(q)),
        Binding::Derivative(s) => Ok(Unknown::Derivative(s)),
        _ => Err(FmiError(format!(
            "{} (value reference {vr}) is neither an output nor a state derivative",
            var.name
        ))),
    }
}

/// A known of a continuous-time directional derivative: an input or a continuous state.
pub(crate) fn known_of(var: &Variable) -> Result<Known, FmiError> {
    let vr = var.vr;
    match var.binding {
        Binding::Input(i) => Ok(Known::Input(i)),
        Binding::State(s) => Ok(Known::State(s)),
        _ => Err(FmiError(format!(
            "{} (value reference {vr}) is neither an input nor a continuous state",
            var.name
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::table;

    #[test]
    fn lengths_and_references_are_checked() {
        assert!(check_nx(N_CONTINUOUS_STATES, "nx").is_ok());
        let e = check_nx(N_CONTINUOUS_STATES + 1, "nx").unwrap_err();
        assert!(
            e.0.contains("nx = 43") && e.0.contains("42 continuous states"),
            "{e:?}"
        );
        assert!(check_ni(0, "ni").is_ok());
        let e = check_ni(1, "nEventIndicators").unwrap_err();
        assert!(
            e.0.starts_with("nEventIndicators = 1 is not allowed: this FMU has 0 event"),
            "{e:?}"
        );
        let t = table();
        let mut kinds = [0usize; 4];
        for v in &t {
            match v.binding {
                Binding::Input(_) | Binding::State(_) => {
                    assert!(known_of(v).is_ok() && unknown_of(v).is_err());
                    kinds[usize::from(matches!(v.binding, Binding::State(_)))] += 1;
                }
                Binding::Output(_) | Binding::Derivative(_) => {
                    assert!(unknown_of(v).is_ok() && known_of(v).is_err());
                    kinds[2 + usize::from(matches!(v.binding, Binding::Derivative(_)))] += 1;
                }
                _ => assert!(known_of(v).is_err() && unknown_of(v).is_err()),
            }
        }
        assert_eq!(kinds[1], N_CONTINUOUS_STATES);
        assert_eq!(kinds[3], N_CONTINUOUS_STATES);
    }
}
