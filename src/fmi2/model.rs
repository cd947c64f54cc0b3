//! The model side of an FMU instance: variables by value reference, parameters,
//! initialization, stepping, derivatives and saved states. Safe Rust; the C ABI in
//! [`crate::fmi2::abi`] checks pointers and the state machine and then calls this.
//!
//! Every setter checks all values of a call before it stores any, so a rejected call
//! leaves the instance as it was.

use crate::error::Error;
use crate::fmi2::FmiError;
use crate::fmi2::machine::State;
use crate::fmi2::snapshot::Saved;
use crate::fmi2::variables::{
    Binding, Causality, DEFAULT_SPEED_M_PER_S, DEFAULT_ZETA_C, VarType, Variability, Variable,
    table,
};
use crate::model::matrices::Vehicle;
use crate::model::params::VehicleParams;
use crate::ride::RideDrive;
use crate::sim::system::NY;
use crate::sim::{Output, Simulator};
use crate::track::TrackSourceKind;

mod derivatives;
mod track;
pub use track::TrackParams;

/// Default communication step \[s\] (the DefaultExperiment's).
pub const DEFAULT_STEP_S: f64 = 1e-3;

/// One instance's model data.
#[derive(Debug, Clone)]
pub struct Model {
    table: Vec<Variable>,
    /// Position in the output vector of each value reference (`NOT_OUTPUT` otherwise),
    /// so that reading outputs is an index, not a search.
    output_slot: Vec<u8>,
    params: VehicleParams,
    speed_m_per_s: f64,
    sim: Simulator,
    /// Parameters changed since the simulator's vehicle was built.
    vehicle_stale: bool,
    /// The state is the equilibrium of the current inputs (before initialization ends).
    settled: bool,
    /// fmi2ExitInitializationMode has succeeded (the run has started).
    initialized: bool,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    /// The track source's parameters.
    track: TrackParams,
    /// `track.eta` and its rate [m, m/s] (profile source).
    leading: (f64, f64),
    /// `track.eta_1..4` as the master set them (the simulator's inputs only with the
    /// `axles` source).
    external_eta: [f64; 4],
    /// Track source, distance and comfort statistics.
    drive: RideDrive,
    /// Track parameters or the vehicle changed since `drive` was built.
    drive_stale: bool,
}

impl Default for Model {
    fn default() -> Self {
        Self::new()
    }
}

fn check_finite(name: &str, v: f64) -> Result<(), FmiError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FmiError(format!(
            "{name} = {v} is not allowed: it must be finite"
        )))
    }
}

const NOT_OUTPUT: u8 = u8::MAX;

impl Model {
    /// The model with every variable at its start value.
    pub fn new() -> Self {
        let params = VehicleParams::default();
        let vehicle = Vehicle::new(&params).expect("the default vehicle is valid");
        let table = table();
        let output_slot = table
            .iter()
            .map(|v| match v.binding {
                Binding::Output(o) => o.index() as u8,
                _ => NOT_OUTPUT,
            })
            .collect();
        let track = TrackParams::default();
        let drive = track
            .drive(&params)
            .expect("the default track parameters are valid");
        Self {
            output_slot,
            table,
            track,
            leading: (0.0, 0.0),
            external_eta: [0.0; 4],
            drive,
            drive_stale: false,
            params,
            speed_m_per_s: DEFAULT_SPEED_M_PER_S,
            sim: Simulator::new(vehicle, DEFAULT_ZETA_C, DEFAULT_STEP_S)
                .expect("defaults are valid"),
            vehicle_stale: false,
            settled: false,
            initialized: false,
            start_time_s: 0.0,
            stop_time_s: None,
        }
    }

    fn variable(&self, vr: u32) -> Result<&Variable, FmiError> {
        self.table.get(vr as usize).ok_or_else(|| {
            FmiError(format!(
                "unknown value reference {vr}: this FMU has Real variables 0..{}",
                self.table.len() - 1
            ))
        })
    }

    fn no_duplicates(vrs: &[u32]) -> Result<(), FmiError> {
        for (i, vr) in vrs.iter().enumerate() {
            if vrs[..i].contains(vr) {
                return Err(FmiError(format!(
                    "value reference {vr} appears twice in one call"
                )));
            }
        }
        Ok(())
    }

    /// fmi2SetReal in `state`.
    pub fn set_real(&mut self, state: State, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        Self::no_duplicates(vrs)?;
        let before_init = matches!(state, State::Instantiated | State::InitializationMode);
        for (vr, v) in vrs.iter().zip(values) {
            let var = self.variable(*vr)?;
            let name = &var.name;
            match var.causality {
                Causality::Output => {
                    return Err(FmiError(format!(
                        "{name} (value reference {vr}) is an output and cannot be set"
                    )));
                }
                Causality::Parameter if var.variability == Variability::Fixed && !before_init => {
                    return Err(FmiError(format!(
                        "{name} (value reference {vr}) is a fixed parameter: it can only be set \
                         before fmi2ExitInitializationMode"
                    )));
                }
                _ => {}
            }
            if var.var_type != VarType::Real {
                return Err(FmiError(format!(
                    "{name} (value reference {vr}) is an {:?} variable: set it with \
                     fmi2SetInteger",
                    var.var_type
                )));
            }
            // the range check also refuses NaN and infinities, and names the range
            match &var.range {
                Some(range) => {
                    Error::check(name, *v, range.clone())?;
                }
                None => check_finite(name, *v)?,
            }
        }
        for (vr, v) in vrs.iter().zip(values) {
            match self.table[*vr as usize].binding {
                Binding::Vehicle(field) => {
                    *self
                        .params
                        .value_mut(field)
                        .expect("table names are fields") = *v;
                    self.vehicle_stale = true;
                }
                Binding::Zeta => self.sim.set_zeta_c(*v)?,
                Binding::Speed => self.speed_m_per_s = *v,
                // a new value starts a new piece of the input: held until a derivative
                // is set for it (masters set the value first, then the derivative)
                Binding::Linear(j) if j < 4 => {
                    self.external_eta[j] = *v;
                    if self.track.source == TrackSourceKind::Axles {
                        self.sim.set_linear_input(j, *v);
                        self.sim.set_linear_rate(j, 0.0);
                    }
                }
                Binding::Linear(j) => {
                    self.sim.set_linear_input(j, *v);
                    self.sim.set_linear_rate(j, 0.0);
                }
                Binding::DampingFactor(i) => {
                    self.sim.set_damping_factor(i, *v)?;
                    self.sim.set_damping_factor_rate(i, 0.0);
                }
                other => self.set_track_real(other, *v),
            }
            self.settled = false;
        }
        Ok(())
    }

    /// The model's error with the parameter named as the FMU variable (the checks of the
    /// parameters as a whole use the parameter-file keys).
    fn named(&self, e: Error) -> FmiError {
        if let Error::OutOfRange {
            name,
            value,
            allowed,
        } = &e
            && let Some(var) = self
                .table
                .iter()
                .find(|v| matches!(v.binding, Binding::Vehicle(f) if f == name))
        {
            let renamed = Error::OutOfRange {
                name: format!("{} ({name})", var.name),
                value: *value,
                allowed: allowed.clone(),
            };
            return FmiError(renamed.to_string());
        }
        e.into()
    }

    /// Rebuilds the vehicle if parameters changed, and in initialization mode puts it at
    /// rest under the current inputs.
    fn ensure_current(&mut self, state: State) -> Result<(), FmiError> {
        if self.vehicle_stale {
            let vehicle = match Vehicle::new(&self.params) {
                Ok(v) => v,
                Err(e) => {
                    // a vehicle refused as a whole is not kept: back to the last valid one
                    let err = self.named(e);
                    self.params = self.sim.vehicle().params.clone();
                    self.vehicle_stale = false;
                    return Err(err);
                }
            };
            self.sim.set_vehicle(vehicle);
            self.vehicle_stale = false;
            self.settled = false;
            self.drive_stale = true;
        }
        // before the run starts the outputs are those of the equilibrium, also when read
        // in the Error state entered from initialization mode
        if !self.initialized && state != State::Instantiated && !self.settled {
            self.place_on_track()?;
            self.sim.settle();
            self.settled = true;
        }
        Ok(())
    }

    /// fmi2GetReal in `state`.
    pub fn get_real(&mut self, state: State, vrs: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        let mut any_output = false;
        for vr in vrs {
            match self.output_slot.get(*vr as usize) {
                None => return Err(self.variable(*vr).expect_err("unknown")),
                Some(_) if self.table[*vr as usize].var_type != VarType::Real => {
                    return Err(FmiError(format!(
                        "{} (value reference {vr}) is an {:?} variable: read it with \
                         fmi2GetInteger",
                        self.table[*vr as usize].name, self.table[*vr as usize].var_type
                    )));
                }
                Some(slot) => {
                    any_output |= *slot != NOT_OUTPUT
                        || self.table[*vr as usize].causality == Causality::Output
                }
            }
        }
        let y = if any_output {
            self.ensure_current(state)?;
            *self.sim.outputs()
        } else {
            [0.0; NY]
        };
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let slot = self.output_slot[*vr as usize];
            *o = if slot != NOT_OUTPUT {
                y[slot as usize]
            } else {
                match self.table[*vr as usize].binding {
                    Binding::Vehicle(field) => *self.params.value_mut(field).expect("field"),
                    Binding::Zeta => self.sim.zeta_c(),
                    Binding::Speed => self.speed_m_per_s,
                    Binding::Linear(j) if j < 4 && self.track.source != TrackSourceKind::Axles => {
                        self.external_eta[j]
                    }
                    Binding::Linear(j) => self.sim.inputs().linear[j],
                    Binding::DampingFactor(i) => self.sim.inputs().damping_factor[i],
                    Binding::Output(_) => unreachable!("outputs have a slot"),
                    other => self.track_real(other)?,
                }
            };
        }
        Ok(())
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), FmiError> {
        check_finite("startTime", start_s)?;
        if let Some(stop) = stop_s {
            check_finite("stopTime", stop)?;
            if stop < start_s {
                return Err(FmiError(format!(
                    "stopTime = {stop} is not allowed: it must not be before startTime = {start_s}"
                )));
            }
        }
        self.start_time_s = start_s;
        self.stop_time_s = stop_s;
        self.sim.set_time_s(start_s);
        Ok(())
    }

    /// fmi2ExitInitializationMode: checks the parameters as a whole and starts at rest.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.ensure_current(State::InitializationMode)?;
        self.sim.set_time_s(self.start_time_s);
        self.initialized = true;
        Ok(())
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        check_finite("currentCommunicationPoint", t_s)?;
        let now = self.sim.time_s();
        if (t_s - now).abs() > 1e-9 * now.abs().max(1.0) {
            return Err(FmiError(format!(
                "currentCommunicationPoint = {t_s} does not match the FMU's time {now}"
            )));
        }
        if let Some(stop) = self.stop_time_s
            && t_s + h_s > stop + 1e-9 * stop.abs().max(1.0)
        {
            return Err(FmiError(format!(
                "a step of {h_s} s from {t_s} s passes the stop time {stop} s"
            )));
        }
        self.drive
            .step(&mut self.sim, self.speed_m_per_s, self.leading, h_s)?;
        // the leading input is extrapolated with its derivative, as the others are
        self.leading.0 += self.leading.1 * h_s;
        self.sim.set_time_s(t_s + h_s);
        Ok(())
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    fn input_binding(&self, vr: u32) -> Result<Binding, FmiError> {
        let var = self.variable(vr)?;
        if var.causality != Causality::Input {
            return Err(FmiError(format!(
                "{} (value reference {vr}) is not an input",
                var.name
            )));
        }
        Ok(var.binding)
    }

    /// The simulator output of `vr`, `None` for the track and comfort outputs.
    fn any_output_of(&self, vr: u32) -> Result<Option<Output>, FmiError> {
        let var = self.variable(vr)?;
        match var.binding {
            Binding::Output(o) => Ok(Some(o)),
            _ if var.causality == Causality::Output => Ok(None),
            _ => Err(FmiError(format!(
                "{} (value reference {vr}) is not an output",
                var.name
            ))),
        }
    }

    fn check_orders(orders: &[i32]) -> Result<(), FmiError> {
        match orders.iter().find(|o| **o != 1) {
            Some(o) => Err(FmiError(format!(
                "derivative order {o} is not available: only order 1 (ramps) is"
            ))),
            None => Ok(()),
        }
    }

    /// fmi2SetRealInputDerivatives (first order: the input is a ramp over the next steps).
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        Self::no_duplicates(vrs)?;
        Self::check_orders(orders)?;
        for (vr, v) in vrs.iter().zip(values) {
            self.input_binding(*vr)?;
            check_finite(
                &format!("derivative of {}", self.table[*vr as usize].name),
                *v,
            )?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            match self.table[*vr as usize].binding {
                Binding::Linear(j) if j < 4 && self.track.source != TrackSourceKind::Axles => {}
                Binding::Linear(j) => self.sim.set_linear_rate(j, *v),
                Binding::DampingFactor(i) => self.sim.set_damping_factor_rate(i, *v),
                Binding::TrackEta => self.leading.1 = *v,
                _ => unreachable!("inputs only"),
            }
        }
        Ok(())
    }

    /// The data of a saved state in `machine`.
    pub fn save(&self, machine: State) -> Saved {
        Saved {
            machine,
            params: self.params.clone(),
            speed_m_per_s: self.speed_m_per_s,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            sim: self.sim.snapshot(),
            track: self.track,
            leading: self.leading,
            external_eta: self.external_eta,
            // a track source changed before initialization has no drive yet: save the one
            // it will get, so that the state decodes (its drive must match track.source)
            drive: match self.drive_stale {
                true => self
                    .track
                    .drive(&self.params)
                    .unwrap_or_else(|_| self.drive.clone()),
                false => self.drive.clone(),
            },
        }
    }

    /// Restores checked data (from [`Saved::decode`]).
    pub fn restore(&mut self, saved: &Saved) {
        if saved.params != self.params || self.vehicle_stale {
            let vehicle = Vehicle::new(&saved.params).expect("decode validated the parameters");
            self.sim.set_vehicle(vehicle);
            self.params = saved.params.clone();
            self.vehicle_stale = false;
        }
        self.speed_m_per_s = saved.speed_m_per_s;
        self.start_time_s = saved.start_time_s;
        self.stop_time_s = saved.stop_time_s;
        self.sim.restore(&saved.sim);
        self.track = saved.track;
        self.leading = saved.leading;
        self.external_eta = saved.external_eta;
        self.drive = saved.drive.clone();
        self.drive_stale = false;
        // a state saved before the run started is settled again when read or at exit,
        // as the instance it came from would have been
        self.initialized = !matches!(
            saved.machine,
            State::Instantiated | State::InitializationMode
        );
        self.settled = self.initialized;
    }
}
