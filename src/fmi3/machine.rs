//! The FMI 3.0 state machines of Co-Simulation (FMI 3.0, section 4.2) and Model
//! Exchange (section 3.2), as data.
//!
//! [`LEGAL`] is the one table of which function may be called in which state, with a
//! column for each interface: the two share the states Instantiated,
//! InitializationMode, Terminated, Error and Fatal, where the same function may be legal
//! for one and not the other. The C ABI checks every call against it, and tests walk all
//! of it. [`UNSUPPORTED`] lists what railride offers in neither interface, each with the
//! reason the refusal names: those functions are legal in no state.
//!
//! Only the states a railride instance can be in are here: it has no structural
//! parameters (no Configuration or Reconfiguration Mode) and no clocks; a Co-Simulation
//! instance has no Event Mode (`hasEventMode = false`) and no intermediate update
//! (`providesIntermediateUpdate = false`), so fmi3ExitInitializationMode leads straight
//! to Step Mode; a Model Exchange instance goes from there to Event Mode.

pub use crate::fmi::Interface;

/// States of an instance (Co-Simulation and Model Exchange; the bytes of saved states).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    /// After fmi3InstantiateCoSimulation or fmi3Reset.
    Instantiated = 1,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi3DoStep.
    StepMode = 3,
    /// After fmi3Terminate.
    Terminated = 4,
    /// A call returned fmi3Error: only reading (for debugging), restoring a saved
    /// state, fmi3Reset and freeing are possible.
    Error = 5,
    /// A call returned fmi3Fatal (an internal failure; only freeing is allowed).
    Fatal = 6,
    /// Model Exchange: after fmi3ExitInitializationMode or fmi3EnterEventMode.
    EventMode = 7,
    /// Model Exchange: after fmi3EnterContinuousTimeMode, while the host integrates.
    ContinuousTimeMode = 8,
}

impl State {
    /// Every state, in table column order.
    pub const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// The states an instance of `interface` can be in.
    pub fn of(interface: Interface) -> &'static [State] {
        match interface {
            Interface::CoSimulation => &State::ALL[..6],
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

/// Every FMI 3.0 function an instance can be called with (the four that take no
/// instance, fmi3GetVersion and the three fmi3Instantiate functions, are not here).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat32,
    GetFloat64,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetInt32,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBoolean,
    GetString,
    GetBinary,
    GetClock,
    SetFloat32,
    SetFloat64,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetInt32,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBoolean,
    SetString,
    SetBinary,
    SetClock,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    ActivateModelPartition,
}

use Function as F;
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

/// Number of functions in [`LEGAL`].
pub const N_FUNCTIONS: usize = 71;

const NONE: &[State] = &[];
/// Every Co-Simulation state but Fatal.
const NOT_FATAL: &[State] = &[
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Error,
];
/// Where values can be read (in Error for debugging only).
const READABLE: &[State] = &[InitializationMode, StepMode, Terminated, Error];
/// Where values can be set.
const SETTABLE: &[State] = &[Instantiated, InitializationMode, StepMode];
/// Where the instance is sound and alive.
const LIVE: &[State] = &[Instantiated, InitializationMode, StepMode, Terminated];
/// Where partial derivatives exist.
const DERIVATIVES: &[State] = &[InitializationMode, StepMode, Terminated];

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
/// Model Exchange: where discrete variables (the parameters) can be set.
const ME_SETTABLE: &[State] = &[Instantiated, InitializationMode, EventMode];
/// Model Exchange: where the instance is sound and alive.
const ME_LIVE: &[State] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
];
/// Model Exchange: where partial derivatives exist.
const ME_DERIVATIVES: &[State] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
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

const fn both(co_simulation: &[State], model_exchange: &[State]) -> Legal {
    Legal {
        co_simulation: set(co_simulation),
        model_exchange: set(model_exchange),
    }
}

const fn cs(states: &[State]) -> Legal {
    both(states, NONE)
}

const fn me(states: &[State]) -> Legal {
    both(NONE, states)
}

const NOWHERE: Legal = both(NONE, NONE);

/// The legality table: function, then the states in which it may be called in
/// Co-Simulation (FMI 3.0 section 4.2) and in Model Exchange (section 3.2). Deviation
/// from the standard, the same for both: fmi3FreeInstance is also accepted in Fatal, so
/// that a host can always release the memory.
pub const LEGAL: [(Function, Legal); N_FUNCTIONS] = [
    (F::SetDebugLogging, both(NOT_FATAL, ME_NOT_FATAL)),
    (
        F::FreeInstance,
        both(
            &[
                Instantiated,
                InitializationMode,
                StepMode,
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
        F::EnterInitializationMode,
        both(&[Instantiated], &[Instantiated]),
    ),
    (
        F::ExitInitializationMode,
        both(&[InitializationMode], &[InitializationMode]),
    ),
    (F::EnterEventMode, me(ME_RUNNING)),
    (F::Terminate, both(&[StepMode], ME_RUNNING)),
    (F::Reset, both(NOT_FATAL, ME_NOT_FATAL)),
    (F::GetFloat32, both(READABLE, ME_READABLE)),
    (F::GetFloat64, both(READABLE, ME_READABLE)),
    (F::GetInt8, both(READABLE, ME_READABLE)),
    (F::GetUInt8, both(READABLE, ME_READABLE)),
    (F::GetInt16, both(READABLE, ME_READABLE)),
    (F::GetUInt16, both(READABLE, ME_READABLE)),
    (F::GetInt32, both(READABLE, ME_READABLE)),
    (F::GetUInt32, both(READABLE, ME_READABLE)),
    (F::GetInt64, both(READABLE, ME_READABLE)),
    (F::GetUInt64, both(READABLE, ME_READABLE)),
    (F::GetBoolean, both(READABLE, ME_READABLE)),
    (F::GetString, both(READABLE, ME_READABLE)),
    (F::GetBinary, both(READABLE, ME_READABLE)),
    (F::GetClock, NOWHERE),
    (F::SetFloat32, both(SETTABLE, ME_SETTABLE)),
    // Model Exchange: in ContinuousTimeMode only continuous inputs (the model checks
    // which variables may be set in which state)
    (
        F::SetFloat64,
        both(
            SETTABLE,
            &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ],
        ),
    ),
    (F::SetInt8, both(SETTABLE, ME_SETTABLE)),
    (F::SetUInt8, both(SETTABLE, ME_SETTABLE)),
    (F::SetInt16, both(SETTABLE, ME_SETTABLE)),
    (F::SetUInt16, both(SETTABLE, ME_SETTABLE)),
    (F::SetInt32, both(SETTABLE, ME_SETTABLE)),
    (F::SetUInt32, both(SETTABLE, ME_SETTABLE)),
    (F::SetInt64, both(SETTABLE, ME_SETTABLE)),
    (F::SetUInt64, both(SETTABLE, ME_SETTABLE)),
    (F::SetBoolean, both(SETTABLE, ME_SETTABLE)),
    (F::SetString, both(SETTABLE, ME_SETTABLE)),
    (F::SetBinary, both(SETTABLE, ME_SETTABLE)),
    (F::SetClock, NOWHERE),
    (F::GetNumberOfVariableDependencies, both(LIVE, ME_LIVE)),
    (F::GetVariableDependencies, both(LIVE, ME_LIVE)),
    (F::GetFMUState, both(LIVE, ME_LIVE)),
    (F::SetFMUState, both(NOT_FATAL, ME_NOT_FATAL)),
    (F::FreeFMUState, both(NOT_FATAL, ME_NOT_FATAL)),
    (F::SerializedFMUStateSize, both(NOT_FATAL, ME_NOT_FATAL)),
    (F::SerializeFMUState, both(NOT_FATAL, ME_NOT_FATAL)),
    (F::DeserializeFMUState, both(NOT_FATAL, ME_NOT_FATAL)),
    (
        F::GetDirectionalDerivative,
        both(DERIVATIVES, ME_DERIVATIVES),
    ),
    (F::GetAdjointDerivative, both(DERIVATIVES, ME_DERIVATIVES)),
    (F::EnterConfigurationMode, NOWHERE),
    (F::ExitConfigurationMode, NOWHERE),
    (F::GetIntervalDecimal, NOWHERE),
    (F::GetIntervalFraction, NOWHERE),
    (F::GetShiftDecimal, NOWHERE),
    (F::GetShiftFraction, NOWHERE),
    (F::SetIntervalDecimal, NOWHERE),
    (F::SetIntervalFraction, NOWHERE),
    (F::SetShiftDecimal, NOWHERE),
    (F::SetShiftFraction, NOWHERE),
    (F::EvaluateDiscreteStates, NOWHERE),
    (F::UpdateDiscreteStates, me(&[EventMode])),
    (F::EnterContinuousTimeMode, me(&[EventMode])),
    (F::CompletedIntegratorStep, me(&[ContinuousTimeMode])),
    (F::SetTime, me(ME_RUNNING)),
    (F::SetContinuousStates, me(&[ContinuousTimeMode])),
    // as FMI 2.0's fmi2GetDerivatives: not in InitializationMode (the inputs and
    // parameters set there are not yet consistent)
    (
        F::GetContinuousStateDerivatives,
        me(&[EventMode, ContinuousTimeMode, Terminated, Error]),
    ),
    (F::GetEventIndicators, me(ME_READABLE)),
    (F::GetContinuousStates, me(ME_READABLE)),
    // as FMI 2.0's: before InitializationMode (for the solver's set-up) and after it,
    // not during it (where the vehicle parameters they depend on may change)
    (
        F::GetNominalsOfContinuousStates,
        me(&[
            Instantiated,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ]),
    ),
    // the sizes are constants: from instantiation on
    (F::GetNumberOfEventIndicators, me(ME_NOT_FATAL)),
    (F::GetNumberOfContinuousStates, me(ME_NOT_FATAL)),
    (F::EnterStepMode, NOWHERE),
    (F::GetOutputDerivatives, cs(&[StepMode, Terminated, Error])),
    (F::DoStep, cs(&[StepMode])),
    (F::ActivateModelPartition, NOWHERE),
];

const NO_CLOCKS: &str = "railride has no clocks";
const NO_CONFIGURATION: &str =
    "railride has no structural parameters, so there is no Configuration Mode";

/// What railride offers in neither interface, with the reason a refusal names (legal in
/// no state).
pub const UNSUPPORTED: [(Function, &str); 15] = [
    (F::GetClock, NO_CLOCKS),
    (F::SetClock, NO_CLOCKS),
    (F::EnterConfigurationMode, NO_CONFIGURATION),
    (F::ExitConfigurationMode, NO_CONFIGURATION),
    (F::GetIntervalDecimal, NO_CLOCKS),
    (F::GetIntervalFraction, NO_CLOCKS),
    (F::GetShiftDecimal, NO_CLOCKS),
    (F::GetShiftFraction, NO_CLOCKS),
    (F::SetIntervalDecimal, NO_CLOCKS),
    (F::SetIntervalFraction, NO_CLOCKS),
    (F::SetShiftDecimal, NO_CLOCKS),
    (F::SetShiftFraction, NO_CLOCKS),
    (
        F::EvaluateDiscreteStates,
        "railride has no clocks, so no discrete states to evaluate outside Event Mode",
    ),
    (
        F::EnterStepMode,
        "railride's Co-Simulation has no Event Mode (hasEventMode = false): \
         fmi3ExitInitializationMode enters Step Mode",
    ),
    (
        F::ActivateModelPartition,
        "railride offers no Scheduled Execution (fmi3InstantiateScheduledExecution returns NULL)",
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

    /// The functions FMI 3.0 gives Co-Simulation for its optional Event Mode.
    fn is_event_mode_function(self) -> bool {
        matches!(self, F::EnterEventMode | F::UpdateDiscreteStates)
    }

    /// Why railride does not offer the function, if it offers it in neither interface.
    pub fn unsupported(self) -> Option<&'static str> {
        UNSUPPORTED
            .iter()
            .find(|(f, _)| *f == self)
            .map(|(_, why)| *why)
    }

    /// Why an instance of `interface` in `state` refuses the function, if it does.
    pub fn refusal(self, interface: Interface, state: State) -> Option<String> {
        if self.allowed_in(interface, state) {
            return None;
        }
        let name = self.c_name();
        Some(if let Some(why) = self.unsupported() {
            format!("{name}: {why}")
        } else if interface == Interface::CoSimulation && self.is_event_mode_function() {
            // FMI 3.0 offers these to Co-Simulation too, in Event Mode, which railride's
            // Co-Simulation does not have
            format!(
                "{name} needs Event Mode: this Co-Simulation FMU has none (hasEventMode = \
                 false; inputs are exact over each step without events)"
            )
        } else if !self.belongs_to(interface) {
            let other = match interface {
                Interface::CoSimulation => Interface::ModelExchange,
                Interface::ModelExchange => Interface::CoSimulation,
            };
            format!("{name} is a {other:?} function: this is a {interface:?} instance")
        } else {
            format!("{name} is not allowed in state {state:?}")
        })
    }

    /// The C name.
    pub fn c_name(self) -> String {
        format!("fmi3{self:?}")
    }

    /// Every function, in table order.
    pub fn all() -> [Function; N_FUNCTIONS] {
        LEGAL.map(|(f, _)| f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CS: Interface = Interface::CoSimulation;
    const ME: Interface = Interface::ModelExchange;

    #[test]
    fn every_function_is_in_the_table_once() {
        let all = Function::all();
        for (i, f) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(f));
            assert_eq!(*f as usize, i, "LEGAL follows the declaration order");
        }
        assert!(Function::DoStep.allowed_in(CS, StepMode));
        assert!(!Function::DoStep.allowed_in(CS, InitializationMode));
        assert!(!Function::DoStep.allowed_in(ME, EventMode));
        assert!(Function::FreeInstance.allowed_in(CS, Fatal));
        assert!(Function::FreeInstance.allowed_in(ME, Fatal));
        assert!(!Function::GetFloat64.allowed_in(CS, Fatal));
        assert!(Function::SetContinuousStates.allowed_in(ME, ContinuousTimeMode));
        assert!(!Function::SetContinuousStates.allowed_in(ME, EventMode));
        assert_eq!(State::from_u8(3), Some(StepMode));
        assert_eq!(State::from_u8(8), Some(ContinuousTimeMode));
        assert_eq!(State::from_u8(0), None);
    }

    #[test]
    fn exactly_the_unsupported_functions_are_legal_nowhere() {
        for (f, _) in LEGAL {
            let nowhere = !f.belongs_to(CS) && !f.belongs_to(ME);
            assert_eq!(nowhere, f.unsupported().is_some(), "{f:?}");
        }
    }

    #[test]
    fn each_interface_stays_within_its_own_states() {
        for f in Function::all() {
            for interface in [CS, ME] {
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
        let why = Function::DoStep.refusal(ME, EventMode).unwrap();
        assert!(why.contains("CoSimulation function"), "{why}");
        let why = Function::GetClock.refusal(ME, EventMode).unwrap();
        assert!(why.contains("no clocks"), "{why}");
    }

    /// fmi3EnterEventMode and fmi3UpdateDiscreteStates are Co-Simulation functions too
    /// in FMI 3.0 (with Event Mode): a Co-Simulation instance says it has no Event Mode,
    /// not that they belong to Model Exchange; a Model Exchange-only function still
    /// names its interface.
    #[test]
    fn co_simulation_refuses_event_mode_by_naming_it() {
        for f in [Function::EnterEventMode, Function::UpdateDiscreteStates] {
            for s in State::of(CS) {
                let why = f.refusal(CS, *s).unwrap();
                assert!(why.contains("needs Event Mode"), "{f:?} {s:?}: {why}");
                assert!(!why.contains("ModelExchange function"), "{why}");
            }
            assert!(f.allowed_in(ME, EventMode), "{f:?}");
        }
        let why = Function::GetContinuousStateDerivatives
            .refusal(CS, State::StepMode)
            .unwrap();
        assert!(why.contains("is a ModelExchange function"), "{why}");
    }
}
