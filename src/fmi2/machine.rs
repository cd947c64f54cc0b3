//! The FMI 2.0 co-simulation state machine (FMI 2.0.4, section 4.2.4), as data.
//!
//! [`LEGAL`] is the one table of which function may be called in which state; the C ABI
//! checks every call against it, and tests can walk all of it.

/// States of a co-simulation slave.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi2DoStep.
    StepComplete = 3,
    /// An asynchronous step is running (never entered: steps are synchronous).
    StepInProgress = 4,
    /// fmi2DoStep returned fmi2Discard (never entered: steps always succeed).
    StepFailed = 5,
    /// A step was cancelled (never entered).
    StepCanceled = 6,
    /// After fmi2Terminate.
    Terminated = 7,
    /// A call returned fmi2Error.
    Error = 8,
    /// A call returned fmi2Fatal (an internal failure; only freeing is allowed).
    Fatal = 9,
}

impl State {
    /// Every state, in table column order.
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// From the byte of a serialized state.
    pub fn from_u8(b: u8) -> Option<State> {
        State::ALL.into_iter().find(|s| *s as u8 == b)
    }

    fn bit(self) -> u16 {
        1 << (self as u8)
    }
}

/// Every FMI 2.0 function an instance can be called with (the three that take no
/// instance, fmi2GetTypesPlatform, fmi2GetVersion and fmi2Instantiate, are not here).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use State::*;

const fn set(states: &[State]) -> u16 {
    let mut bits = 0;
    let mut i = 0;
    while i < states.len() {
        bits |= 1 << (states[i] as u8);
        i += 1;
    }
    bits
}

/// Every state but Fatal.
const NOT_FATAL: &[State] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// Where values can be read (in Error for debugging only).
const READABLE: &[State] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// Where a saved state can be restored, freed or (de)serialized.
const STATE_OBJECT: &[State] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// Where the status functions answer.
const STATUS: &[State] = &[
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
];

/// The legality table: function, then the states in which it may be called.
/// Deviation from the standard's table: fmi2FreeInstance is also accepted in Fatal, so
/// that a host can always release the memory.
pub const LEGAL: [(Function, u16); 31] = [
    (Function::SetDebugLogging, set(NOT_FATAL)),
    (
        Function::FreeInstance,
        set(&[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]),
    ),
    (Function::SetupExperiment, set(&[Instantiated])),
    (Function::EnterInitializationMode, set(&[Instantiated])),
    (Function::ExitInitializationMode, set(&[InitializationMode])),
    (
        Function::Terminate,
        set(&[StepComplete, StepFailed, StepCanceled]),
    ),
    (Function::Reset, set(STATE_OBJECT)),
    (Function::GetReal, set(READABLE)),
    (Function::GetInteger, set(READABLE)),
    (Function::GetBoolean, set(READABLE)),
    (Function::GetString, set(READABLE)),
    (
        Function::SetReal,
        set(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::SetInteger,
        set(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::SetBoolean,
        set(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::SetString,
        set(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::GetFMUstate,
        set(&[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
        ]),
    ),
    (Function::SetFMUstate, set(STATE_OBJECT)),
    (Function::FreeFMUstate, set(STATE_OBJECT)),
    (Function::SerializedFMUstateSize, set(STATE_OBJECT)),
    (Function::SerializeFMUstate, set(STATE_OBJECT)),
    (Function::DeSerializeFMUstate, set(STATE_OBJECT)),
    (
        Function::GetDirectionalDerivative,
        set(&[
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
        ]),
    ),
    (
        Function::SetRealInputDerivatives,
        set(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Function::GetRealOutputDerivatives,
        set(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Function::DoStep, set(&[StepComplete])),
    (Function::CancelStep, set(&[StepInProgress])),
    (Function::GetStatus, set(STATUS)),
    (Function::GetRealStatus, set(STATUS)),
    (Function::GetIntegerStatus, set(STATUS)),
    (Function::GetBooleanStatus, set(STATUS)),
    (Function::GetStringStatus, set(STATUS)),
];

impl Function {
    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        // LEGAL lists the functions in declaration order (checked by a test)
        let (f, bits) = LEGAL[self as usize];
        debug_assert_eq!(f, self);
        bits & state.bit() != 0
    }

    /// The C name.
    pub fn c_name(self) -> String {
        format!("fmi2{self:?}")
    }

    /// Every function, in table order.
    pub fn all() -> [Function; 31] {
        LEGAL.map(|(f, _)| f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_is_in_the_table_once() {
        let all = Function::all();
        for (i, f) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(f));
            assert_eq!(*f as usize, i, "LEGAL follows the declaration order");
        }
        assert!(Function::DoStep.allowed_in(StepComplete));
        assert!(!Function::DoStep.allowed_in(InitializationMode));
        assert!(Function::FreeInstance.allowed_in(Fatal));
        assert!(!Function::GetReal.allowed_in(Fatal));
        assert_eq!(State::from_u8(3), Some(StepComplete));
        assert_eq!(State::from_u8(0), None);
    }
}
