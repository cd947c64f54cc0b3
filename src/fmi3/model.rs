//! The model side of an FMI 3.0 instance: the shared dispatch of value references onto
//! the coach (`crate::fmi::model::Model`, the same as FMI 2.0's) with FMI 3.0's names
//! in its messages, its base types (Float64 for the Reals, Int32 for `track.seed`,
//! Int64 for the Enumeration `track.source`, as FMI 3.0 accesses enumerations), the
//! independent variable `time` (after the others: value references are the FMI 2.0
//! FMU's), the variable dependencies of its ModelStructure and its framing of saved states
//! (`fmi3/frame.rs`). A Model Exchange model is the same dispatch on a coach in
//! continuous time, as FMI 2.0 Model Exchange's: states, derivatives, time events.

use std::sync::OnceLock;

use crate::coach::{Coach, EventUpdate, Frame};
use crate::fmi::FmiError;
use crate::fmi::model::{Model as Shared, Names, TypeNames};
use crate::fmi::structure::continuous_dependencies;
use crate::fmi::variables::{VarType, table_with_time};
use crate::fmi3::frame::{STATE_MAGIC, decode_state, lifecycle_of, same_interface};
use crate::fmi3::machine::{Interface, State};

/// How FMI 3.0 messages name functions and types.
pub const NAMES: Names = Names {
    exit_initialization: "fmi3ExitInitializationMode",
    set_states: "fmi3SetContinuousStates",
    variables: "variables",
    types: [
        TypeNames {
            name: "Float64",
            set: "fmi3SetFloat64",
            get: "fmi3GetFloat64",
        },
        TypeNames {
            name: "Int32",
            set: "fmi3SetInt32",
            get: "fmi3GetInt32",
        },
        TypeNames {
            name: "Enumeration",
            set: "fmi3SetInt64",
            get: "fmi3GetInt64",
        },
    ],
};

/// One FMI 3.0 instance's model data.
#[derive(Debug, Clone)]
pub struct Model {
    shared: Shared,
    /// The outputs' and state derivatives' dependencies, as the model description lists
    /// them (built when first asked for).
    dependencies: OnceLock<Vec<(u32, Vec<u32>)>>,
}

impl Default for Model {
    fn default() -> Self {
        Self {
            shared: Shared::with_table(table_with_time()),
            dependencies: OnceLock::new(),
        }
    }
}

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
            Interface::ModelExchange => Self {
                shared: Shared::continuous_with_table(table_with_time()),
                dependencies: OnceLock::new(),
            },
        }
    }

    /// The interface this model serves.
    pub fn interface(&self) -> Interface {
        if self.shared.is_continuous() {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        }
    }

    /// The coach.
    pub fn coach(&self) -> &Coach {
        self.shared.coach()
    }

    /// fmi3SetFloat64 in `state`: every value is checked before any is stored; in
    /// continuous-time mode only inputs.
    pub fn set_float64(
        &mut self,
        state: State,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        if state == State::ContinuousTimeMode {
            self.shared.check_only_inputs(&NAMES, vrs)?;
        }
        self.shared
            .set_reals(&NAMES, before_init(state), vrs, values)
    }

    /// fmi3GetFloat64; outputs come from the coach brought up to date.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        self.shared.get_reals(&NAMES, vrs, out)
    }

    /// fmi3SetInt32 (`track.seed`) or fmi3SetInt64 (`track.source`), as `kind` says.
    pub fn set_integers<T: Copy + Into<i64>>(
        &mut self,
        kind: VarType,
        state: State,
        vrs: &[u32],
        values: &[T],
    ) -> Result<(), FmiError> {
        self.shared
            .set_integers(&NAMES, &[kind], before_init(state), vrs, values)
    }

    /// fmi3GetInt32 (`track.seed`) or fmi3GetInt64 (`track.source`), as `kind` says.
    pub fn get_integers<T: From<i32>>(
        &self,
        kind: VarType,
        vrs: &[u32],
        out: &mut [T],
    ) -> Result<(), FmiError> {
        self.shared.get_integers(&NAMES, &[kind], vrs, out)
    }

    /// fmi3EnterInitializationMode: the experiment's times; the outputs are now those of
    /// the static equilibrium.
    pub fn enter_initialization(
        &mut self,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<(), FmiError> {
        self.shared.setup_experiment(start_s, stop_s)?;
        self.shared.enter_initialization();
        Ok(())
    }

    /// fmi3ExitInitializationMode: checks the parameters as a whole and starts at rest.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.shared.exit_initialization()
    }

    /// fmi3DoStep.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        self.shared.do_step(t_s, h_s)
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.shared.time_s()
    }

    /// fmi3GetOutputDerivatives (first order).
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.shared.output_derivatives(&NAMES, vrs, orders, out)
    }

    /// fmi3GetDirectionalDerivative: exact partial derivatives of outputs with respect
    /// to inputs, times the seed.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.shared
            .directional_derivative(&NAMES, unknowns, knowns, seeds, out)
    }

    /// fmi3GetAdjointDerivative: the seed times the exact partial derivatives.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        self.shared
            .adjoint_derivative(&NAMES, unknowns, knowns, seeds, out)
    }

    /// The knowns (inputs and continuous states) output or state derivative `vr`
    /// depends on directly (its `<Output>` or `<ContinuousStateDerivative>` in the model
    /// description, which serves both interfaces); only these have dependencies to
    /// report.
    pub fn dependencies(&self, vr: u32) -> Result<&[u32], FmiError> {
        let all = self
            .dependencies
            .get_or_init(|| continuous_dependencies(self.shared.table()));
        match all.iter().find(|(o, _)| *o == vr) {
            Some((_, d)) => Ok(d.as_slice()),
            None => {
                let var = self.shared.variable(&NAMES, vr)?;
                Err(FmiError(format!(
                    "{} (value reference {vr}) is neither an output nor a state derivative",
                    var.name
                )))
            }
        }
    }

    /// The bytes of a saved state in `machine`.
    pub fn save(&self, machine: State) -> Vec<u8> {
        self.shared.save(Frame {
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
        self.shared.restore(&saved, lifecycle_of(machine));
        Ok(machine)
    }

    /// fmi3GetContinuousStates.
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.shared.continuous_states(out)
    }

    /// fmi3SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        self.shared.set_continuous_states(x)
    }

    /// fmi3GetContinuousStateDerivatives.
    pub fn derivatives(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.shared.derivatives(out)
    }

    /// fmi3GetNominalsOfContinuousStates.
    pub fn nominals(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        self.shared.nominals(out)
    }

    /// fmi3SetTime.
    pub fn set_time(&mut self, t_s: f64) -> Result<(), FmiError> {
        self.shared.set_time(t_s)
    }

    /// fmi3UpdateDiscreteStates.
    pub fn event_update(&mut self) -> Result<EventUpdate, FmiError> {
        self.shared.event_update()
    }

    /// fmi3CompletedIntegratorStep: whether an event is needed now.
    pub fn completed_integrator_step(&mut self) -> Result<bool, FmiError> {
        self.shared.completed_integrator_step()
    }
}
