//! The FMI 2.0 framing of saved FMU states: the coach's byte format
//! ([`crate::coach::state`]) with this layer's magic, and the state machine's state in
//! its state byte, which also says where the coach was in its life. Whether a state is
//! a Model Exchange or a Co-Simulation one is the coach's to say (a coach in continuous
//! time saves its continuous part); the state byte must be a state of that interface.

use crate::coach::{CoachState, Lifecycle};
use crate::fmi::FmiError;
use crate::fmi2::machine::{Interface, State};

/// Magic bytes at the start of every saved FMI 2.0 state.
pub const STATE_MAGIC: [u8; 8] = *b"RRFMU2ST";

/// Where a coach is in its life when the FMI 2.0 state machine is in `state`.
pub(crate) fn lifecycle_of(state: State) -> Lifecycle {
    match state {
        State::Instantiated => Lifecycle::Configuring,
        State::InitializationMode => Lifecycle::Initializing { at_rest: false },
        _ => Lifecycle::Running,
    }
}

/// Checks a serialized FMI 2.0 state: the coach's part and the state machine's byte (a
/// state can be saved in every state of its interface but Error, Fatal and
/// StepInProgress). Returns the interface it was saved by.
pub fn decode_state(bytes: &[u8]) -> Result<(CoachState, State, Interface), FmiError> {
    let (coach, byte) = CoachState::decode(bytes, &STATE_MAGIC)?;
    let interface = Interface::of_saved(&coach);
    let machine = State::from_u8(byte)
        .filter(|s| State::of(interface).contains(s))
        .filter(|s| !matches!(s, State::Error | State::Fatal | State::StepInProgress))
        .ok_or_else(|| {
            FmiError(format!(
                "serialized FMU state rejected: state byte {byte} is not a savable \
                 {interface:?} state"
            ))
        })?;
    Ok((coach, machine, interface))
}

pub(crate) use crate::fmi::same_interface;
