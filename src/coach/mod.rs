//! One simulated coach, with no FMI in it: the single owner of everything an FMU
//! instance or a `railride ride` needs (vehicle parameters, the [`Simulator`], the
//! [`RideDrive`] with its track source and statistics, speed, track parameters, the
//! inputs as they were set, the experiment's time line and the lifecycle). Every FMI
//! layer is a thin translation onto it.
//!
//! Inputs are typed ([`Input`]), and [`Input::linear_column`] is the one place that
//! decides which input feeds which axle under which track source. Every setter checks
//! all values of a call before it stores any, so a refused call changes nothing.
//!
//! A coach either steps itself ([`Coach::new`], [`Coach::step`]: exact discrete steps)
//! or is integrated by a host in continuous time ([`Coach::new_continuous`]: continuous
//! states, derivatives, time events, exact Jacobians; see [`continuous`]). Both share
//! everything else: parameters, inputs, track sources, lifecycle, saved states.
//!
//! ```
//! use railride::coach::{Coach, Input, IntegerParameter, Observable, Parameter};
//! use railride::model::parts::Bogie;
//! use railride::sim::Output;
//! use railride::Point;
//!
//! let mut coach = Coach::new();
//! coach.set_integers([(IntegerParameter::TrackSource, 4)])?; // the random rail
//! coach.set_reals([(Parameter::Speed.into(), 250.0 / 3.6)])?;
//! coach.enter_initialization();
//! coach.start()?;
//! for _ in 0..1000 {
//!     coach.set_reals([(Input::DampingFactor(Bogie::B1).into(), 1.2)])?;
//!     coach.step(coach.time_s(), 1e-3)?;
//! }
//! let aw = coach.observe(Observable::Sim(Output::WeightedAcceleration(Point::C)))?;
//! assert!(aw.abs() > 0.0 && aw.abs() < 1.0);
//! # Ok::<(), railride::Error>(())
//! ```

pub mod continuous;
mod partials;
pub mod quantities;
pub mod state;
mod track;

pub use continuous::{
    ContinuousDependencies, ContinuousState, EventUpdate, Known, N_STATES as N_CONTINUOUS_STATES,
    Unknown,
};
pub use partials::Dependencies;
pub use quantities::{ComfortOutput, Input, IntegerParameter, Observable, Parameter};
pub use state::{CoachState, Frame};
pub use track::TrackParams;

use crate::error::{Error, Range};
use crate::model::matrices::{N_AXLES, Vehicle};
use crate::model::params::{PARAMETERS, VehicleParams};
use crate::model::parts::Axle;
use crate::model::points::Point;
use crate::ride::RideDrive;
use crate::ride::en12299::ComfortStatistics;
use crate::sim::Simulator;
use crate::sim::system::{NY, Output};
use crate::track::TrackSourceKind;

/// Step size a new coach's outputs are computed for before its first step \[s\].
pub const DEFAULT_STEP_S: f64 = 1e-3;

/// Where a coach is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lifecycle {
    /// Every parameter and input may change; nothing is derived from them yet.
    Configuring,
    /// Still configurable, and the outputs are those of the static equilibrium under the
    /// current parameters and inputs (computed when first needed; `at_rest` says it is).
    Initializing {
        /// The state is the equilibrium of the current parameters and inputs.
        at_rest: bool,
    },
    /// The run has started from that equilibrium: fixed parameters are frozen.
    Running,
}

/// What [`Coach::set_reals`] sets: a real-valued parameter or an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Setting {
    /// A parameter.
    Parameter(Parameter),
    /// An input.
    Input(Input),
}

impl From<Parameter> for Setting {
    fn from(p: Parameter) -> Self {
        Setting::Parameter(p)
    }
}

impl From<Input> for Setting {
    fn from(i: Input) -> Self {
        Setting::Input(i)
    }
}

impl Setting {
    fn name(self) -> &'static str {
        match self {
            Setting::Parameter(p) => p.name(),
            Setting::Input(i) => i.name(),
        }
    }
}

/// What [`Coach::stepping_outputs`] lends: the simulator outputs (when asked for), the
/// weighted accelerations at C, B1, B2 and the comfort statistics there (`None`
/// before the first step).
pub type SteppingOutputs<'a> = (
    Option<&'a [f64; NY]>,
    [f64; 3],
    Option<&'a [ComfortStatistics; 3]>,
);

/// A value and its rate over the following steps (a first-order hold).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ramp {
    /// The value now.
    pub value: f64,
    /// Its time derivative, held until set again.
    pub rate: f64,
}

/// The experiment's time line \[s\].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Experiment {
    start_s: f64,
    stop_s: Option<f64>,
}

/// One simulated coach (see the module documentation).
#[derive(Debug, Clone)]
pub struct Coach {
    /// As set; checked as a whole when the run is prepared.
    params: VehicleParams,
    speed_m_per_s: f64,
    track: TrackParams,
    /// `track.eta_1..4` as set (the simulator's inputs only under the `axles` source).
    axle_heights_m: [f64; N_AXLES],
    /// `track.eta` and its rate (fed to the leading axle under the `profile` source).
    leading: Ramp,
    /// Zeta, the forces, the damping factors and the applied heights, with their rates.
    sim: Simulator,
    /// Track source, distance and statistics. Before the run it is rebuilt from the
    /// parameters whenever the coach is put at rest, so it always matches them.
    drive: RideDrive,
    experiment: Experiment,
    lifecycle: Lifecycle,
    /// The part that only a coach in continuous time has (its host integrates the
    /// states): `None` for a stepping coach.
    continuous: Option<Box<continuous::ContinuousPart>>,
}

impl Default for Coach {
    fn default() -> Self {
        Self::new()
    }
}

fn check_finite(name: &str, v: f64) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::Argument(format!(
            "{name} = {v} is not allowed: it must be finite"
        )))
    }
}

impl Coach {
    /// A coach with every parameter and input at its default, configuring.
    pub fn new() -> Self {
        let params = VehicleParams::default();
        let vehicle = Vehicle::new(&params).expect("the default vehicle is valid");
        let track = TrackParams::default();
        let drive = track
            .drive(&params)
            .expect("the default track parameters are valid");
        Self {
            sim: Simulator::new(vehicle, Parameter::ZetaC.default_value(), DEFAULT_STEP_S)
                .expect("defaults are valid"),
            params,
            speed_m_per_s: Parameter::Speed.default_value(),
            track,
            axle_heights_m: [0.0; N_AXLES],
            leading: Ramp::default(),
            drive,
            experiment: Experiment::default(),
            lifecycle: Lifecycle::Configuring,
            continuous: None,
        }
    }

    /// A coach of `params` (checked as a whole), everything else at its default.
    pub fn with_vehicle(params: &VehicleParams) -> Result<Self, Error> {
        let mut coach = Self::new();
        coach.sim.set_vehicle(Vehicle::new(params)?);
        coach.params = params.clone();
        coach.drive = coach.track.drive(params)?;
        Ok(coach)
    }

    /// Where the coach is in its life.
    pub fn lifecycle(&self) -> Lifecycle {
        self.lifecycle
    }

    fn configurable(&self) -> bool {
        self.lifecycle != Lifecycle::Running
    }

    /// Forgets the equilibrium (a parameter or an input changed before the run).
    fn unsettle(&mut self) {
        if let Lifecycle::Initializing { at_rest } = &mut self.lifecycle {
            *at_rest = false;
        }
    }

    /// Checks one value of a [`Self::set_reals`] call without storing it. Inlined into
    /// the loop over the values (a master sets inputs every step); the messages are
    /// built out of line, only when a value is refused.
    #[inline]
    fn check_real(&self, what: Setting, v: f64) -> Result<(), Error> {
        let range = match what {
            Setting::Parameter(p) => {
                if !p.tunable() && !self.configurable() {
                    return Err(Self::fixed_after_start(p));
                }
                p.range()
            }
            Setting::Input(i) => i.range(),
        };
        // the range check also refuses NaN and infinities, and names the range
        if range.contains(v) {
            Ok(())
        } else {
            Err(Self::out_of_range(what, v, range))
        }
    }

    #[cold]
    fn fixed_after_start(p: Parameter) -> Error {
        Error::Argument(format!(
            "{} is a fixed parameter: it can only be set before the run starts",
            p.name()
        ))
    }

    #[cold]
    fn out_of_range(what: Setting, v: f64, range: Range) -> Error {
        Error::parameter(what.name(), v, range)
    }

    /// Sets parameters and inputs; all values are checked before any is stored. A new
    /// input value starts a new piece of that input: it is held until a rate is set
    /// for it ([`Self::set_rates`]).
    pub fn set_reals<I>(&mut self, values: I) -> Result<(), Error>
    where
        I: IntoIterator<Item = (Setting, f64)>,
        I::IntoIter: Clone,
    {
        let values = values.into_iter();
        for (what, v) in values.clone() {
            self.check_real(what, v)?;
        }
        for (what, v) in values {
            match what {
                Setting::Parameter(Parameter::Vehicle(p)) => {
                    *p.spec().value_mut(&mut self.params) = v
                }
                Setting::Parameter(Parameter::ZetaC) => self.sim.set_zeta_c(v)?,
                Setting::Parameter(Parameter::Speed) => self.speed_m_per_s = v,
                Setting::Parameter(p) => {
                    *self
                        .track
                        .real_mut(p)
                        .expect("the remaining parameters are the track's") = v
                }
                Setting::Input(input) => {
                    match input {
                        Input::AxleHeight(a) => self.axle_heights_m[a.index()] = v,
                        Input::LeadingHeight => {
                            self.leading = Ramp {
                                value: v,
                                rate: 0.0,
                            }
                        }
                        Input::DampingFactor(b) => {
                            self.sim.set_damping_factor(b.index(), v)?;
                            self.sim.set_damping_factor_rate(b.index(), 0.0);
                        }
                        Input::Force(_) => {}
                    }
                    if let Some(column) = input.linear_column(self.track.source) {
                        self.sim.set_linear_input(column, v);
                        self.sim.set_linear_rate(column, 0.0);
                    }
                }
            }
            self.unsettle();
        }
        if let Some(part) = &mut self.continuous {
            part.invalidate();
        }
        Ok(())
    }

    /// Sets `track.source` (1-based) and `track.seed`; all values are checked before any
    /// is stored.
    pub fn set_integers<I>(&mut self, values: I) -> Result<(), Error>
    where
        I: IntoIterator<Item = (IntegerParameter, i32)>,
        I::IntoIter: Clone,
    {
        let values = values.into_iter();
        for (p, v) in values.clone() {
            if !self.configurable() {
                return Err(Error::Argument(format!(
                    "{} is a fixed parameter: it can only be set before the run starts",
                    p.name()
                )));
            }
            Error::check(p.name(), f64::from(v), p.range())?;
        }
        for (p, v) in values {
            match p {
                IntegerParameter::Seed => self.track.seed = v,
                IntegerParameter::TrackSource => {
                    self.track.source = TrackSourceKind::ALL[(v - 1) as usize];
                }
            }
            self.unsettle();
        }
        Ok(())
    }

    /// Sets the rates of inputs over the following steps (first-order hold; the values
    /// move by rate x step at the end of each step). A source that ignores an input
    /// ignores its rate too.
    pub fn set_rates<I>(&mut self, rates: I) -> Result<(), Error>
    where
        I: IntoIterator<Item = (Input, f64)>,
        I::IntoIter: Clone,
    {
        let rates = rates.into_iter();
        for (input, r) in rates.clone() {
            check_finite(&format!("derivative of {}", input.name()), r)?;
        }
        for (input, r) in rates {
            match input {
                Input::DampingFactor(b) => self.sim.set_damping_factor_rate(b.index(), r),
                // the drive ramps the leading axle from `leading` at every step
                Input::LeadingHeight => self.leading.rate = r,
                _ => {
                    if let Some(column) = input.linear_column(self.track.source) {
                        self.sim.set_linear_rate(column, r);
                    }
                }
            }
        }
        Ok(())
    }

    /// A parameter's value (as set, also before the run checks it).
    pub fn parameter(&self, p: Parameter) -> f64 {
        match p {
            Parameter::Vehicle(v) => v.spec().value(&self.params),
            Parameter::ZetaC => self.sim.zeta_c(),
            Parameter::Speed => self.speed_m_per_s,
            p => self
                .track
                .real(p)
                .expect("the remaining parameters are the track's"),
        }
    }

    /// An integer parameter's value.
    pub fn integer(&self, p: IntegerParameter) -> i32 {
        match p {
            IntegerParameter::TrackSource => self.track.source_value(),
            IntegerParameter::Seed => self.track.seed,
        }
    }

    /// An input's value: as set, moved along its ramp by the steps since, where the
    /// simulator carries it.
    pub fn input(&self, input: Input) -> f64 {
        match input.linear_column(self.track.source) {
            Some(column) if input != Input::LeadingHeight => self.sim.inputs().linear[column],
            _ => match input {
                Input::AxleHeight(a) => self.axle_heights_m[a.index()],
                Input::LeadingHeight => self.leading.value,
                Input::DampingFactor(b) => self.sim.inputs().damping_factor[b.index()],
                Input::Force(b) => self.sim.inputs().linear[crate::sim::system::FORCE + b.index()],
            },
        }
    }

    /// The track parameters.
    pub fn track(&self) -> &TrackParams {
        &self.track
    }

    /// The ride drive (track source, distance, statistics).
    pub fn drive(&self) -> &RideDrive {
        &self.drive
    }

    /// The simulator (state, inputs, vehicle).
    pub fn simulator(&self) -> &Simulator {
        &self.sim
    }

    /// The vehicle parameters as set.
    pub fn vehicle_params(&self) -> &VehicleParams {
        &self.params
    }

    /// The model's error with a vehicle parameter named as the FMU variable too (the
    /// checks of the parameters as a whole use the parameter-file keys).
    fn named(e: Error) -> Error {
        match e {
            Error::OutOfRange {
                name,
                value,
                allowed,
            } => match PARAMETERS.iter().find(|p| p.key == name) {
                Some(p) => Error::OutOfRange {
                    name: format!("{} ({name})", p.name),
                    value,
                    allowed,
                },
                None => Error::OutOfRange {
                    name,
                    value,
                    allowed,
                },
            },
            other => other,
        }
    }

    /// Brings the derived data up to date: rebuilds the vehicle when its parameters
    /// changed (a vehicle refused as a whole is not kept: the parameters go back to the
    /// last valid ones) and, while initializing, puts the coach at rest under the
    /// current parameters and inputs.
    pub fn refresh(&mut self) -> Result<(), Error> {
        // fixed parameters cannot change while the coach runs
        if self.configurable() && self.params != self.sim.vehicle().params {
            match Vehicle::new(&self.params) {
                Ok(vehicle) => {
                    self.sim.set_vehicle(vehicle);
                    self.unsettle();
                }
                Err(e) => {
                    self.params = self.sim.vehicle().params.clone();
                    return Err(Self::named(e));
                }
            }
        }
        if self.lifecycle == (Lifecycle::Initializing { at_rest: false }) {
            self.place_on_track()?;
            self.sim.settle();
            self.lifecycle = Lifecycle::Initializing { at_rest: true };
        }
        Ok(())
    }

    /// A fresh drive for the current parameters with the axle inputs of its source on
    /// the simulator, before settling.
    fn place_on_track(&mut self) -> Result<(), Error> {
        self.drive = self.track.drive(&self.params)?;
        self.reset_continuous();
        match self.track.source {
            TrackSourceKind::Axles => {
                for (j, v) in self.axle_heights_m.iter().enumerate() {
                    self.sim.set_linear_input(j, *v);
                }
            }
            _ => {
                for a in Axle::ALL {
                    self.sim.set_linear_rate(a.index(), 0.0);
                }
                self.drive.place(&mut self.sim, self.leading.value)?;
            }
        }
        Ok(())
    }

    /// Sets the experiment's start time and an optional stop time that steps must not
    /// pass.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), Error> {
        check_finite("startTime", start_s)?;
        if let Some(stop) = stop_s {
            check_finite("stopTime", stop)?;
            if stop < start_s {
                return Err(Error::Argument(format!(
                    "stopTime = {stop} is not allowed: it must not be before startTime = {start_s}"
                )));
            }
        }
        self.experiment = Experiment { start_s, stop_s };
        self.sim.set_time_s(start_s);
        self.reset_continuous();
        Ok(())
    }

    /// From configuring to initializing: the outputs are now those of the equilibrium.
    pub fn enter_initialization(&mut self) {
        if self.lifecycle == Lifecycle::Configuring {
            self.lifecycle = Lifecycle::Initializing { at_rest: false };
        }
    }

    /// Checks the parameters as a whole and starts the run at rest at the start time.
    pub fn start(&mut self) -> Result<(), Error> {
        self.enter_initialization();
        self.refresh()?;
        self.sim.set_time_s(self.experiment.start_s);
        self.reset_continuous();
        self.lifecycle = Lifecycle::Running;
        Ok(())
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    /// One exact step of `step_s` from `from_s`, which must be the coach's time (to 1e-9
    /// relative); a step must not pass the stop time.
    pub fn step(&mut self, from_s: f64, step_s: f64) -> Result<(), Error> {
        if self.continuous.is_some() {
            return Err(Error::Argument(
                "this coach is in continuous time: its host integrates the states, it \
                 does not step"
                    .into(),
            ));
        }
        check_finite("currentCommunicationPoint", from_s)?;
        let now = self.sim.time_s();
        if (from_s - now).abs() > 1e-9 * now.abs().max(1.0) {
            return Err(Error::Argument(format!(
                "currentCommunicationPoint = {from_s} does not match the FMU's time {now}"
            )));
        }
        if let Some(stop) = self.experiment.stop_s
            && from_s + step_s > stop + 1e-9 * stop.abs().max(1.0)
        {
            return Err(Error::Argument(format!(
                "a step of {step_s} s from {from_s} s passes the stop time {stop} s"
            )));
        }
        let leading = (self.leading.value, self.leading.rate);
        self.drive
            .step(&mut self.sim, self.speed_m_per_s, leading, step_s)?;
        // the leading input is extrapolated with its rate, as the others are
        self.leading.value += self.leading.rate * step_s;
        self.sim.set_time_s(from_s + step_s);
        Ok(())
    }

    /// All simulator outputs now (see [`crate::sim::Output`]), after [`Self::refresh`].
    pub fn outputs(&mut self) -> Result<&[f64; NY], Error> {
        self.refresh()?;
        if self.continuous.is_some() {
            return self.continuous_outputs();
        }
        Ok(self.sim.outputs())
    }

    /// One computed quantity now, after [`Self::refresh`].
    pub fn observe(&mut self, q: Observable) -> Result<f64, Error> {
        if self.continuous.is_some() {
            self.outputs()?;
        } else {
            self.refresh()?;
        }
        Ok(self.observed(q))
    }

    /// One computed quantity from the current data (call [`Self::outputs`] first: in
    /// continuous time it computes the heights under the axles, which can fail).
    pub fn observed(&mut self, q: Observable) -> f64 {
        if self.continuous.is_some() {
            return match q {
                Observable::Sim(o) => self.continuous_outputs().map_or(f64::NAN, |y| y[o.index()]),
                Observable::Distance => self.drive.distance_m(),
                Observable::AppliedHeight(a) => self.sim.inputs().linear[a.index()],
                Observable::Comfort(what, point) => self.continuous_comfort(what, point.index()),
            };
        }
        match q {
            Observable::Sim(o) => self.sim.outputs()[o.index()],
            Observable::Distance => self.drive.distance_m(),
            Observable::AppliedHeight(a) => self.sim.inputs().linear[a.index()],
            Observable::Comfort(what, point) => self
                .drive
                .comfort_at(point)
                .map_or(0.0, |stats| what.of(stats)),
        }
    }

    /// A stepping coach's simulator outputs (with `all`; else only the weighted
    /// accelerations, which do not need the others: [`Simulator::weighted_accelerations`])
    /// and comfort statistics (`None` before the first step), brought up to date as
    /// [`Self::outputs`] does: what a master reading the comfort outputs at every step
    /// needs, borrowed together so that they are read in place, without copying the
    /// output vector or going through [`Self::observed`] for each value. `None` for a
    /// coach in continuous time, whose outputs and statistics are computed on demand
    /// (read them through those two).
    pub fn stepping_outputs(&mut self, all: bool) -> Result<Option<SteppingOutputs<'_>>, Error> {
        if self.continuous.is_some() {
            return Ok(None);
        }
        self.refresh()?;
        if !all {
            let weighted = self.sim.weighted_accelerations();
            return Ok(Some((None, weighted, self.drive.comfort())));
        }
        let y = self.sim.outputs();
        let weighted = Point::ALL.map(|p| y[Output::WeightedAcceleration(p).index()]);
        Ok(Some((Some(y), weighted, self.drive.comfort())))
    }

    /// Forgets the comfort statistics (the next step starts them again), e.g. after a
    /// settling run whose start-up transient should not count.
    pub fn restart_statistics(&mut self) {
        self.drive.reset_comfort();
    }
}
