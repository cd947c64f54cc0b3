//! The model side of an FMI 2.0 instance: the shared dispatch of value references onto
//! the coach (`crate::fmi::model::Model`) with FMI 2.0's names in its messages, its
//! state machine's notion of "before initialization" and its framing of saved states
//! (`fmi2/frame.rs`). Real variables are fmi2Real; `track.source` (an
//! Enumeration) and `track.seed` are both fmi2Integer.

use crate::coach::{Coach, EventUpdate, Frame};
use crate::fmi::FmiError;
use crate::fmi::model::{Model as Shared, Names, TypeNames};
use crate::fmi::variables::{VarType, table};
use crate::fmi2::frame::{STATE_MAGIC, decode_state, lifecycle_of, same_interface};
use crate::fmi2::machine::{Interface, State};

/// How FMI 2.0 messages name functions and types.
pub(crate) const NAMES: Names = Names {
    exit_initialization: "fmi2ExitInitializationMode",
    set_states: "fmi2SetContinuousStates",
    variables: "Real variables",
    types: [
        TypeNames {
            name: "Real",
            set: "fmi2SetReal",
            get: "fmi2GetReal",
        },
        TypeNames {
            name: "Integer",
            set: "fmi2SetInteger",
            get: "fmi2GetInteger",
        },
        TypeNames {
            name: "Enumeration",
            set: "fmi2SetInteger",
            get: "fmi2GetInteger",
        },
    ],
};

/// Both integer-valued types are fmi2Integer.
const INTEGERS: [VarType; 2] = [VarType::Integer, VarType::Enumeration];

/// One FMI 2.0 instance's model data.
#[derive(Debug, Clone, Default)]
pub struct Model(Shared);

fn before_init(state: State) -> bool {
    matches!(state, State::Instantiated | State::InitializationMode)
}

impl Model {
    /// The model with every variable at its start value (Co-Simulation).
    pub fn new() -> Self {
        Self::default()
    }

    /// The model of an instance of `interface`, every variable at its start value.
    pub fn of(interface: Interface) -> Self {
        match interface {
            Interface::CoSimulation => Self::new(),
            Interface::ModelExchange => Self(Shared::continuous_with_table(table())),
        }
    }

    /// The interface this model serves.
    pub fn interface(&self) -> Interface {
        if self.0.is_continuous() {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        }
    }

    /// The coach.
    pub fn coach(&self) -> &Coach {
        self.0.coach()
    }

    /// fmi2SetReal in `state`: every value is checked before any is stored; in
    /// continuous-time mode only inputs.
    pub fn set_real(&mut self, state: State, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        if state == State::ContinuousTimeMode {
            self.0.check_only_inputs(&NAMES, vrs)?;
        }
        self.0.set_reals(&NAMES, before_init(state), vrs, values)
    }

    /// fmi2GetReal; outputs come from the coach brought up to date.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        self.0.get_reals(&NAMES, vrs, out)
    }

    /// fmi2SetInteger: `track.source` and `track.seed`, fixed parameters; every value is
    /// checked before any is stored.
    pub fn set_integer(
        &mut self,
        state: State,
        vrs: &[u32],
        values: &[i32],
    ) -> Result<(), FmiError> {
        self.0
            .set_integers(&NAMES, &INTEGERS, before_init(state), vrs, values)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.0.get_integers(&NAMES, &INTEGERS, vrs, out)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), FmiError> {
        self.0.setup_experiment(start_s, stop_s)
    }

    /// fmi2EnterInitializationMode: the outputs are now those of the static equilibrium.
    pub fn enter_initialization(&mut self) {
        self.0.enter_initialization();
    }

    /// fmi2ExitInitializationMode: checks the parameters as a whole and starts at rest.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.0.exit_initialization()
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        self.0.do_step(t_s, h_s)
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.0.time_s()
    }

    /// fmi2SetRealInputDerivatives (first order: the inputs are ramps over the next steps).
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        self.0.set_input_derivatives(&NAMES, vrs, orders, values)
    }

    /// fmi2GetRealOutputDerivatives (first order).
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.0.output_derivatives(&NAMES, vrs, orders, out)
    }

    /// fmi2GetDirectionalDerivative: exact partial derivatives of outputs with respect
    /// to inputs (the only pairs FMI 2.0 co-simulation defines); in Model Exchange also
    /// of the state derivatives, and with respect to the continuous states.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.0
            .directional_derivative(&NAMES, unknowns, knowns, seeds, out)
    }

    /// The bytes of a saved state in `machine`.
    pub fn save(&self, machine: State) -> Vec<u8> {
        self.0.save(Frame {
            magic: STATE_MAGIC,
            state: machine as u8,
        })
    }

    /// Restores checked bytes (from [`Self::save`], possibly of another instance);
    /// returns the state machine's state they were saved in. Nothing changes when they
    /// are refused.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<State, FmiError> {
        let (saved, machine, interface) = decode_state(bytes)?;
        same_interface(interface, self.interface())?;
        self.0.restore(&saved, lifecycle_of(machine));
        Ok(machine)
    }

    /// fmi2GetContinuousStates.
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.0.continuous_states(out)
    }

    /// fmi2SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        self.0.set_continuous_states(x)
    }

    /// fmi2GetDerivatives.
    pub fn derivatives(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.0.derivatives(out)
    }

    /// fmi2GetNominalsOfContinuousStates.
    pub fn nominals(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.0.nominals(out)
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t_s: f64) -> Result<(), FmiError> {
        self.0.set_time(t_s)
    }

    /// fmi2NewDiscreteStates.
    pub fn event_update(&mut self) -> Result<EventUpdate, FmiError> {
        self.0.event_update()
    }

    /// fmi2CompletedIntegratorStep: whether an event is needed now.
    pub fn completed_integrator_step(&mut self) -> Result<bool, FmiError> {
        self.0.completed_integrator_step()
    }
}
