//! The FMI 3.0 Co-Simulation state machine (FMI 3.0, section 4.2), as data.
//!
//! [`LEGAL`] is the one table of which function may be called in which state; the C ABI
//! checks every call against it, and tests walk all of it. [`UNSUPPORTED`] lists what
//! railride does not offer, each with the reason the refusal names: those functions are
//! legal in no state.
//!
//! Only the states a railride instance can be in are here: it has no structural
//! parameters (no Configuration or Reconfiguration Mode), no Event Mode
//! (`hasEventMode = false`) and no intermediate update (`providesIntermediateUpdate =
//! false`), so fmi3ExitInitializationMode leads straight to Step Mode.

/// States of a Co-Simulation instance.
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
}

impl State {
    /// Every state, in table column order.
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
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

const NONE: u16 = 0;
/// Every state but Fatal.
const NOT_FATAL: u16 = set(&[
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Error,
]);
/// Where values can be read (in Error for debugging only).
const READABLE: u16 = set(&[InitializationMode, StepMode, Terminated, Error]);
/// Where values can be set.
const SETTABLE: u16 = set(&[Instantiated, InitializationMode, StepMode]);
/// Where the instance is sound and alive.
const LIVE: u16 = set(&[Instantiated, InitializationMode, StepMode, Terminated]);
/// Where partial derivatives exist.
const DERIVATIVES: u16 = set(&[InitializationMode, StepMode, Terminated]);

/// The legality table: function, then the states in which it may be called.
/// Deviation from the standard: fmi3FreeInstance is also accepted in Fatal, so that a
/// host can always release the memory.
pub const LEGAL: [(Function, u16); N_FUNCTIONS] = [
    (F::SetDebugLogging, NOT_FATAL),
    (F::FreeInstance, set(&State::ALL)),
    (F::EnterInitializationMode, set(&[Instantiated])),
    (F::ExitInitializationMode, set(&[InitializationMode])),
    (F::EnterEventMode, NONE),
    (F::Terminate, set(&[StepMode])),
    (F::Reset, NOT_FATAL),
    (F::GetFloat32, READABLE),
    (F::GetFloat64, READABLE),
    (F::GetInt8, READABLE),
    (F::GetUInt8, READABLE),
    (F::GetInt16, READABLE),
    (F::GetUInt16, READABLE),
    (F::GetInt32, READABLE),
    (F::GetUInt32, READABLE),
    (F::GetInt64, READABLE),
    (F::GetUInt64, READABLE),
    (F::GetBoolean, READABLE),
    (F::GetString, READABLE),
    (F::GetBinary, READABLE),
    (F::GetClock, NONE),
    (F::SetFloat32, SETTABLE),
    (F::SetFloat64, SETTABLE),
    (F::SetInt8, SETTABLE),
    (F::SetUInt8, SETTABLE),
    (F::SetInt16, SETTABLE),
    (F::SetUInt16, SETTABLE),
    (F::SetInt32, SETTABLE),
    (F::SetUInt32, SETTABLE),
    (F::SetInt64, SETTABLE),
    (F::SetUInt64, SETTABLE),
    (F::SetBoolean, SETTABLE),
    (F::SetString, SETTABLE),
    (F::SetBinary, SETTABLE),
    (F::SetClock, NONE),
    (F::GetNumberOfVariableDependencies, LIVE),
    (F::GetVariableDependencies, LIVE),
    (F::GetFMUState, LIVE),
    (F::SetFMUState, NOT_FATAL),
    (F::FreeFMUState, NOT_FATAL),
    (F::SerializedFMUStateSize, NOT_FATAL),
    (F::SerializeFMUState, NOT_FATAL),
    (F::DeserializeFMUState, NOT_FATAL),
    (F::GetDirectionalDerivative, DERIVATIVES),
    (F::GetAdjointDerivative, DERIVATIVES),
    (F::EnterConfigurationMode, NONE),
    (F::ExitConfigurationMode, NONE),
    (F::GetIntervalDecimal, NONE),
    (F::GetIntervalFraction, NONE),
    (F::GetShiftDecimal, NONE),
    (F::GetShiftFraction, NONE),
    (F::SetIntervalDecimal, NONE),
    (F::SetIntervalFraction, NONE),
    (F::SetShiftDecimal, NONE),
    (F::SetShiftFraction, NONE),
    (F::EvaluateDiscreteStates, NONE),
    (F::UpdateDiscreteStates, NONE),
    (F::EnterContinuousTimeMode, NONE),
    (F::CompletedIntegratorStep, NONE),
    (F::SetTime, NONE),
    (F::SetContinuousStates, NONE),
    (F::GetContinuousStateDerivatives, NONE),
    (F::GetEventIndicators, NONE),
    (F::GetContinuousStates, NONE),
    (F::GetNominalsOfContinuousStates, NONE),
    (F::GetNumberOfEventIndicators, NONE),
    (F::GetNumberOfContinuousStates, NONE),
    (F::EnterStepMode, NONE),
    (F::GetOutputDerivatives, set(&[StepMode, Terminated, Error])),
    (F::DoStep, set(&[StepMode])),
    (F::ActivateModelPartition, NONE),
];

const NO_CLOCKS: &str = "railride has no clocks";
const NO_EVENT_MODE: &str = "railride has no Event Mode (hasEventMode = false): fmi3ExitInitializationMode enters Step Mode";
const NO_CONFIGURATION: &str =
    "railride has no structural parameters, so there is no Configuration Mode";
const NO_MODEL_EXCHANGE: &str = "this is a Model Exchange function: railride-fmi3.fmu offers \
                                 Co-Simulation only (fmi3InstantiateModelExchange returns NULL)";

/// What railride does not offer, with the reason a refusal names (legal in no state).
pub const UNSUPPORTED: [(Function, &str); 27] = [
    (F::EnterEventMode, NO_EVENT_MODE),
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
    (F::EvaluateDiscreteStates, NO_EVENT_MODE),
    (F::UpdateDiscreteStates, NO_EVENT_MODE),
    (F::EnterContinuousTimeMode, NO_MODEL_EXCHANGE),
    (F::CompletedIntegratorStep, NO_MODEL_EXCHANGE),
    (F::SetTime, NO_MODEL_EXCHANGE),
    (F::SetContinuousStates, NO_MODEL_EXCHANGE),
    (F::GetContinuousStateDerivatives, NO_MODEL_EXCHANGE),
    (F::GetEventIndicators, NO_MODEL_EXCHANGE),
    (F::GetContinuousStates, NO_MODEL_EXCHANGE),
    (F::GetNominalsOfContinuousStates, NO_MODEL_EXCHANGE),
    (F::GetNumberOfEventIndicators, NO_MODEL_EXCHANGE),
    (F::GetNumberOfContinuousStates, NO_MODEL_EXCHANGE),
    (F::EnterStepMode, NO_EVENT_MODE),
    (
        F::ActivateModelPartition,
        "railride offers no Scheduled Execution (fmi3InstantiateScheduledExecution returns NULL)",
    ),
];

impl Function {
    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        // LEGAL lists the functions in declaration order (checked by a test)
        let (f, bits) = LEGAL[self as usize];
        debug_assert_eq!(f, self);
        bits & state.bit() != 0
    }

    /// Why railride does not offer the function, if it does not.
    pub fn unsupported(self) -> Option<&'static str> {
        UNSUPPORTED
            .iter()
            .find(|(f, _)| *f == self)
            .map(|(_, why)| *why)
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

    #[test]
    fn every_function_is_in_the_table_once() {
        let all = Function::all();
        for (i, f) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(f));
            assert_eq!(*f as usize, i, "LEGAL follows the declaration order");
        }
        assert!(Function::DoStep.allowed_in(StepMode));
        assert!(!Function::DoStep.allowed_in(InitializationMode));
        assert!(Function::FreeInstance.allowed_in(Fatal));
        assert!(!Function::GetFloat64.allowed_in(Fatal));
        assert_eq!(State::from_u8(3), Some(StepMode));
        assert_eq!(State::from_u8(0), None);
    }

    #[test]
    fn exactly_the_unsupported_functions_are_legal_nowhere() {
        for (f, bits) in LEGAL {
            assert_eq!(bits == NONE, f.unsupported().is_some(), "{f:?}");
        }
    }
}
