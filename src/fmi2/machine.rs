//! The FMI 2.0 state machines of Co-Simulation (FMI 2.0.4, section 4.2.4) and Model
//! Exchange (section 3.2.3), as data.
//!
//! [`LEGAL`] is the one table of which function may be called in which state, with a
//! column for each interface: the two share the states Instantiated,
//! InitializationMode, Terminated, Error and Fatal, where the same function may be legal
//! for one and not the other (fmi2GetContinuousStates in InitializationMode, fmi2DoStep
//! nowhere in Model Exchange). The C ABI checks every call against it, and tests can
//! walk all of it.

pub use crate::fmi::Interface;

/// States of an instance (Co-Simulation and Model Exchange).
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
    /// Model Exchange: after fmi2ExitInitializationMode or fmi2EnterEventMode.
    EventMode = 10,
    /// Model Exchange: after fmi2EnterContinuousTimeMode, while the host integrates.
    ContinuousTimeMode = 11,
}

impl State {
    /// Every state, in table column order.
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// The states an instance of `interface` can be in.
    pub fn of(interface: Interface) -> &'static [State] {
        match interface {
            Interface::CoSimulation => &State::ALL[..9],
            Interface::ModelExchange => &[
                State::Instantiated,
                State::InitializationMode,
                State::EventMode,
                State::ContinuousTimeMode,
                State::Terminated,
                State::Error,
                State::Fatal,
            ],
        }
    }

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
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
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

/// Every Co-Simulation state but Fatal.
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
/// Where Co-Simulation sets variables.
const CS_SETTABLE: &[State] = &[Instantiated, InitializationMode, StepComplete];

/// Model Exchange: every state but Fatal.
const ME_NOT_FATAL: &[State] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
/// Model Exchange: where values, states and derivatives can be read.
const ME_READABLE: &[State] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
/// Model Exchange: where the integrator's modes are (events and continuous time).
const ME_RUNNING: &[State] = &[EventMode, ContinuousTimeMode];

/// The states in which a function may be called, for each interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Legal {
    /// Co-Simulation states (a bit per [`State`]).
    pub co_simulation: u16,
    /// Model Exchange states.
    pub model_exchange: u16,
}

const fn cs(states: &[State]) -> Legal {
    Legal {
        co_simulation: set(states),
        model_exchange: 0,
    }
}

const fn me(states: &[State]) -> Legal {
    Legal {
        co_simulation: 0,
        model_exchange: set(states),
    }
}

const fn both(co_simulation: &[State], model_exchange: &[State]) -> Legal {
    Legal {
        co_simulation: set(co_simulation),
        model_exchange: set(model_exchange),
    }
}

/// The legality table: function, then the states in which it may be called in
/// Co-Simulation (FMI 2.0.4 section 4.2.4) and in Model Exchange (section 3.2.3).
/// Deviations from the standard's tables, the same for both: fmi2FreeInstance is also
/// accepted in Fatal, so that a host can always release the memory; fmi2GetFMUstate is
/// refused in Error (a state saved there could not be restored to anything useful).
pub const LEGAL: [(Function, Legal); 41] = [
    (Function::SetDebugLogging, both(NOT_FATAL, ME_NOT_FATAL)),
    (
        Function::FreeInstance,
        both(
            &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                StepCanceled,
                Terminated,
                Error,
                Fatal,
            ],
            &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
                Fatal,
            ],
        ),
    ),
    (
        Function::SetupExperiment,
        both(&[Instantiated], &[Instantiated]),
    ),
    (
        Function::EnterInitializationMode,
        both(&[Instantiated], &[Instantiated]),
    ),
    (
        Function::ExitInitializationMode,
        both(&[InitializationMode], &[InitializationMode]),
    ),
    (
        Function::Terminate,
        both(&[StepComplete, StepFailed, StepCanceled], ME_RUNNING),
    ),
    (Function::Reset, both(STATE_OBJECT, ME_NOT_FATAL)),
    (Function::GetReal, both(READABLE, ME_READABLE)),
    (Function::GetInteger, both(READABLE, ME_READABLE)),
    (Function::GetBoolean, both(READABLE, ME_READABLE)),
    (Function::GetString, both(READABLE, ME_READABLE)),
    // Model Exchange: in ContinuousTimeMode only continuous inputs (the model checks
    // which variables may be set in which state)
    (
        Function::SetReal,
        both(
            CS_SETTABLE,
            &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ],
        ),
    ),
    (
        Function::SetInteger,
        both(CS_SETTABLE, &[Instantiated, InitializationMode, EventMode]),
    ),
    (
        Function::SetBoolean,
        both(CS_SETTABLE, &[Instantiated, InitializationMode, EventMode]),
    ),
    (
        Function::SetString,
        both(CS_SETTABLE, &[Instantiated, InitializationMode, EventMode]),
    ),
    (
        Function::GetFMUstate,
        both(
            &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                StepCanceled,
                Terminated,
            ],
            &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
        ),
    ),
    (Function::SetFMUstate, both(STATE_OBJECT, ME_NOT_FATAL)),
    (Function::FreeFMUstate, both(STATE_OBJECT, ME_NOT_FATAL)),
    (
        Function::SerializedFMUstateSize,
        both(STATE_OBJECT, ME_NOT_FATAL),
    ),
    (
        Function::SerializeFMUstate,
        both(STATE_OBJECT, ME_NOT_FATAL),
    ),
    (
        Function::DeSerializeFMUstate,
        both(STATE_OBJECT, ME_NOT_FATAL),
    ),
    (
        Function::GetDirectionalDerivative,
        both(
            &[
                InitializationMode,
                StepComplete,
                StepFailed,
                StepCanceled,
                Terminated,
            ],
            &[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ],
        ),
    ),
    (Function::SetRealInputDerivatives, cs(CS_SETTABLE)),
    (
        Function::GetRealOutputDerivatives,
        cs(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Function::DoStep, cs(&[StepComplete])),
    (Function::CancelStep, cs(&[StepInProgress])),
    (Function::GetStatus, cs(STATUS)),
    (Function::GetRealStatus, cs(STATUS)),
    (Function::GetIntegerStatus, cs(STATUS)),
    (Function::GetBooleanStatus, cs(STATUS)),
    (Function::GetStringStatus, cs(STATUS)),
    (Function::EnterEventMode, me(ME_RUNNING)),
    (Function::NewDiscreteStates, me(&[EventMode])),
    (Function::EnterContinuousTimeMode, me(&[EventMode])),
    (Function::CompletedIntegratorStep, me(&[ContinuousTimeMode])),
    (Function::SetTime, me(ME_RUNNING)),
    (Function::SetContinuousStates, me(&[ContinuousTimeMode])),
    (Function::GetEventIndicators, me(ME_READABLE)),
    (Function::GetContinuousStates, me(ME_READABLE)),
    // as the standard's table: not in InitializationMode (the inputs and parameters set
    // there are not yet consistent)
    (
        Function::GetDerivatives,
        me(&[EventMode, ContinuousTimeMode, Terminated, Error]),
    ),
    // as the standard's table: before InitializationMode (for the solver's set-up) and
    // after it, not during it (where the vehicle parameters they depend on may change)
    (
        Function::GetNominalsOfContinuousStates,
        me(&[
            Instantiated,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ]),
    ),
];

impl Function {
    /// Whether the function may be called in `state` by an instance of `interface`.
    pub fn allowed_in(self, interface: Interface, state: State) -> bool {
        // LEGAL lists the functions in declaration order (checked by a test)
        let (f, legal) = LEGAL[self as usize];
        debug_assert_eq!(f, self);
        let bits = match interface {
            Interface::CoSimulation => legal.co_simulation,
            Interface::ModelExchange => legal.model_exchange,
        };
        bits & state.bit() != 0
    }

    /// Whether the function belongs to `interface` at all (is legal in some state).
    pub fn belongs_to(self, interface: Interface) -> bool {
        State::ALL.iter().any(|s| self.allowed_in(interface, *s))
    }

    /// The C name.
    pub fn c_name(self) -> String {
        format!("fmi2{self:?}")
    }

    /// Every function, in table order.
    pub fn all() -> [Function; 41] {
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
        let (cs, me) = (Interface::CoSimulation, Interface::ModelExchange);
        assert!(Function::DoStep.allowed_in(cs, StepComplete));
        assert!(!Function::DoStep.allowed_in(cs, InitializationMode));
        assert!(Function::FreeInstance.allowed_in(cs, Fatal));
        assert!(Function::FreeInstance.allowed_in(me, Fatal));
        assert!(!Function::GetReal.allowed_in(cs, Fatal));
        assert_eq!(State::from_u8(3), Some(StepComplete));
        assert_eq!(State::from_u8(11), Some(ContinuousTimeMode));
        assert_eq!(State::from_u8(0), None);
        // the shared states answer per interface
        assert!(Function::GetContinuousStates.allowed_in(me, InitializationMode));
        assert!(!Function::GetDerivatives.allowed_in(me, InitializationMode));
        assert!(!Function::GetContinuousStates.allowed_in(cs, InitializationMode));
        assert!(Function::SetRealInputDerivatives.allowed_in(cs, Instantiated));
        assert!(!Function::SetRealInputDerivatives.allowed_in(me, Instantiated));
        assert!(!Function::DoStep.belongs_to(me) && !Function::SetTime.belongs_to(cs));
        // each interface stays within its own states
        for (f, _) in LEGAL {
            for interface in [cs, me] {
                for s in State::ALL {
                    if f.allowed_in(interface, s) {
                        assert!(
                            State::of(interface).contains(&s),
                            "{f:?} {interface:?} {s:?}"
                        );
                    }
                }
            }
        }
        assert_eq!(
            Function::all().iter().filter(|f| f.belongs_to(cs)).count(),
            31
        );
        assert_eq!(
            Function::all().iter().filter(|f| f.belongs_to(me)).count(),
            32
        );
    }
}
