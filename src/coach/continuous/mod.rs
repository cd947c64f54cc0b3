//! The coach in continuous time: its state as a vector that a host's own solver
//! integrates (an FMI Model Exchange host, or any ODE integrator), with the exact
//! derivatives, time events and Jacobians. No FMI in it; the FMI layers translate onto
//! this API.
//!
//! # The state vector ([`N_STATES`] values, [`ContinuousState`])
//!
//! | slots | what | derivative |
//! |---|---|---|
//! | 0..14 | the vehicle: p = [z_c, th_c, T_c, z_b1, th_b1, z_b2, th_b2] and the momenta M p' - P eta | A x + B u |
//! | 14..38 | the W_ab filters of C, B1, B2, eight states each | A x + B u |
//! | 38 | s, the distance travelled by the carbody centre \[m\] | V |
//! | 39..42 | q_k = int a_w,k^2 dt over the current 5 s block at C, B1, B2 [m^2/s^3] | a_w,k^2 |
//!
//! A, B, C, D are the [`crate::sim::CoachSystem`] the exact discrete steps use, at the
//! current damping ratio and damping factors. The inputs u = [eta_1..4, f_1, f_2]:
//! the forces and damping factors as set; the axle heights by the track source:
//!
//! - `axles`: the four inputs as set (the host's values, so what happens between its
//!   evaluations is the host's interpolation);
//! - `profile`: the leading axle gets the input `track.eta` as set; it is recorded
//!   against the leading axle's distance at every completed integrator step and event,
//!   and the trailing axles interpolate that record linearly in distance, beyond the
//!   newest record towards the current leading value. The rail they see is therefore the
//!   piecewise-linear interpolant of the leading input at the host's accepted points:
//!   exact for a piecewise-linear profile sampled at them, otherwise as good as the
//!   host's sampling;
//! - `harmonic` and `random`: functions of the distance state, eta_j = eta(s + d_j),
//!   exact at every evaluation (the random rail is linear between its 25 mm grid
//!   points, generated forward on demand from the seeded generator, and a query far
//!   ahead keeps a copy so that the host can come back, see [`crate::track::rewind`]).
//!
//! # Events
//!
//! The 5 s block ends t0 + 5 k are time events ([`Coach::next_time_event`]). At an
//! event ([`Coach::event_update`]) the block's rms sqrt(q_k / 5 s) joins the completed
//! blocks (rms5, N_MV) and q is reset to zero (the host must read the states again);
//! N_gauss uses the integral over all time ([`crate::ride::integrals`]). At every
//! completed integrator step and event the coach commits: the profile records its
//! leading input and the random rail may forget what lies behind the rear axle.
//!
//! # Time
//!
//! The host sets the time ([`Coach::set_time`]) forwards from the last completed step or
//! event; within a step it may go back and forth (a solver's trial points and rejected
//! steps), never behind that commit.

mod heights;
mod jacobian;
mod nominal;
mod saved;
#[cfg(test)]
mod tests;

pub use jacobian::{ContinuousDependencies, Known, Unknown};
pub use saved::ContinuousSaved;

use super::Coach;
use crate::error::Error;
use crate::model::matrices::dof;
use crate::model::params::VehicleParams;
use crate::model::points::Point;
use crate::ride::integrals::IntegralComfort;
use crate::sim::system::{N_FILTER, N_VEHICLE, NX, NY};
use crate::track::{Rewind, TrackSource};
use heights::AxlePartials;

/// Number of continuous states: the simulator's 38, the distance, three block
/// integrals.
pub const N_STATES: usize = NX + 1 + 3;

/// Index of the distance in the state vector.
const DISTANCE: usize = NX;
/// Index of the first block integral.
const INTEGRALS: usize = NX + 1;

/// One slot of the continuous state vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ContinuousState {
    /// State `i` of the simulator (vehicle 0..14, then the filters of C, B1, B2).
    System(usize),
    /// Distance travelled by the carbody centre \[m\].
    Distance,
    /// int a_w^2 dt over the current 5 s block at a point [m^2/s^3].
    BlockIntegral(Point),
}

impl ContinuousState {
    /// Position in the state vector.
    pub fn index(self) -> usize {
        match self {
            ContinuousState::System(i) => i,
            ContinuousState::Distance => DISTANCE,
            ContinuousState::BlockIntegral(p) => INTEGRALS + p.index(),
        }
    }

    /// Every state, in state-vector order.
    pub fn all() -> [ContinuousState; N_STATES] {
        std::array::from_fn(|i| match i {
            i if i < NX => ContinuousState::System(i),
            DISTANCE => ContinuousState::Distance,
            i => ContinuousState::BlockIntegral(Point::ALL[i - INTEGRALS]),
        })
    }

    /// The structured name of the state (its derivative is `der(<name>)`).
    pub fn name(self) -> String {
        match self {
            ContinuousState::System(i) if i < dof::NAMES.len() => {
                format!("states.{}", dof::NAMES[i])
            }
            ContinuousState::System(i) if i < N_VEHICLE => {
                format!("states.momentum_{}", dof::NAMES[i - dof::NAMES.len()])
            }
            ContinuousState::System(i) => {
                let (f, k) = ((i - N_VEHICLE) / N_FILTER, (i - N_VEHICLE) % N_FILTER);
                format!("states.filter_{}_{}", Point::ALL[f].name(), k + 1)
            }
            ContinuousState::Distance => "states.distance".into(),
            ContinuousState::BlockIntegral(p) => format!("states.aw2_integral_{}", p.name()),
        }
    }
}

/// What [`Coach::event_update`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventUpdate {
    /// The continuous states changed (a block closed and its integrals restarted at
    /// zero): the host must read them again.
    pub states_changed: bool,
    /// The next time event \[s\] (the end of the current block).
    pub next_time_event_s: f64,
}

/// The part of a coach that only continuous time needs; its first three fields are
/// saved with the coach's state, the rest is recomputed.
#[derive(Debug, Clone)]
pub(crate) struct ContinuousPart {
    stats: IntegralComfort,
    rewind: Rewind,
    /// Time of the last completed integrator step or event \[s\].
    committed_s: f64,
    /// Heights on the simulator's axle inputs are those at the distance with these
    /// bits (None: recompute), with their partial derivatives.
    heights_for: Option<u64>,
    partials: AxlePartials,
    /// Outputs at the current point, when computed.
    outputs: Option<[f64; NY]>,
    /// The nominals and the vehicle they were computed for.
    nominals: Option<Box<(VehicleParams, [f64; N_STATES])>>,
}

impl ContinuousPart {
    /// A fresh part for a run starting at `start_s` with the rear axle at `rear_m`.
    pub(crate) fn new(start_s: f64, rear_m: f64) -> Self {
        Self {
            stats: IntegralComfort::new(start_s),
            rewind: Rewind::new(rear_m),
            committed_s: start_s,
            heights_for: None,
            partials: AxlePartials::default(),
            outputs: None,
            nominals: None,
        }
    }

    /// Forgets what was computed at the current point (an input, a state or the track
    /// record changed).
    pub(crate) fn invalidate(&mut self) {
        self.heights_for = None;
        self.outputs = None;
    }
}

fn not_continuous() -> Error {
    Error::Argument(
        "this coach steps in discrete time: create it with Coach::new_continuous to \
         integrate its states"
            .into(),
    )
}

impl Coach {
    /// A coach whose states a host integrates in continuous time (every parameter and
    /// input at its default, configuring).
    pub fn new_continuous() -> Self {
        let mut coach = Self::new();
        let rear = coach.drive.axles().offsets_m()[3];
        coach.continuous = Some(Box::new(ContinuousPart::new(0.0, rear)));
        coach
    }

    /// Whether a host integrates this coach's states ([`Self::new_continuous`]).
    pub fn is_continuous(&self) -> bool {
        self.continuous.is_some()
    }

    fn part(&self) -> Result<&ContinuousPart, Error> {
        self.continuous.as_deref().ok_or_else(not_continuous)
    }

    /// Starts the continuous part afresh at the experiment's start time, with the drive
    /// as it is (distance 0, placed on the track).
    pub(super) fn reset_continuous(&mut self) {
        let start = self.experiment.start_s;
        let rear = self.drive.distance_m() + self.drive.axles().offsets_m()[3];
        if let Some(part) = &mut self.continuous {
            **part = ContinuousPart::new(start, rear);
        }
    }

    fn check_len(what: &str, n: usize) -> Result<(), Error> {
        if n == N_STATES {
            Ok(())
        } else {
            Err(Error::Argument(format!(
                "{what} has {n} values: this coach has {N_STATES} continuous states"
            )))
        }
    }

    /// The continuous state vector now (after [`Self::refresh`]: before the run, the
    /// static equilibrium).
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), Error> {
        Self::check_len("the state vector", out.len())?;
        self.part()?;
        self.refresh()?;
        for (slot, o) in ContinuousState::all().iter().zip(out.iter_mut()) {
            *o = self.continuous_state(*slot);
        }
        Ok(())
    }

    /// One continuous state now. A stepping coach has them too: its simulator state,
    /// its distance and the integral of a_w^2 over the current block from its samples.
    pub fn continuous_state(&self, slot: ContinuousState) -> f64 {
        match slot {
            ContinuousState::System(i) => self.sim.state_at(i),
            ContinuousState::Distance => self.drive.distance_m(),
            ContinuousState::BlockIntegral(p) => match &self.continuous {
                Some(part) => part.stats.integrals()[p.index()],
                None => self.drive.comfort_at(p).map_or(0.0, |s| s.block_integral()),
            },
        }
    }

    /// Sets the continuous state vector (every value finite, checked before any is
    /// stored).
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error> {
        Self::check_len("the state vector", x.len())?;
        self.part()?;
        // every state checked without a branch (a solver calls this for every
        // evaluation); the one to name is looked for only when one is not finite
        if !x.iter().fold(true, |ok, v| ok & v.is_finite()) {
            let i = x.iter().position(|v| !v.is_finite()).unwrap_or_default();
            return Err(Error::Argument(format!(
                "{} = {} is not allowed: a continuous state must be finite",
                ContinuousState::all()[i].name(),
                x[i]
            )));
        }
        let system: &[f64; NX] = x[..NX].try_into().expect("NX states");
        self.sim.set_state(system);
        self.drive.set_distance_m(x[DISTANCE]);
        let part = self.continuous.as_mut().expect("checked above");
        part.stats
            .set_integrals(x[INTEGRALS..].try_into().expect("three integrals"));
        part.outputs = None;
        Ok(())
    }

    /// Sets the time \[s\]: finite, and not before the last completed integrator step or
    /// event.
    pub fn set_time(&mut self, t_s: f64) -> Result<(), Error> {
        super::check_finite("time", t_s)?;
        let committed = self.part()?.committed_s;
        if t_s < committed && (committed - t_s) > 1e-12 * committed.abs().max(1.0) {
            return Err(Error::Argument(format!(
                "time = {t_s} s is not allowed: it is before the last completed integrator \
                 step or event at {committed} s"
            )));
        }
        self.sim.set_time_s(t_s);
        if let Some(part) = &mut self.continuous {
            part.outputs = None;
        }
        Ok(())
    }

    /// The derivatives of the continuous states at the current time, states and inputs.
    pub fn derivatives(&mut self, out: &mut [f64]) -> Result<(), Error> {
        Self::check_len("the derivative vector", out.len())?;
        self.part()?;
        self.refresh()?;
        self.continuous_heights()?;
        self.write_derivatives(out);
        Ok(())
    }

    /// The derivatives of every continuous state now, of a stepping coach too (A x + B u
    /// at its current state and inputs, in one pass as for a continuous coach).
    pub fn state_derivatives(&mut self, out: &mut [f64]) -> Result<(), Error> {
        if self.continuous.is_some() {
            return self.derivatives(out);
        }
        Self::check_len("the derivative vector", out.len())?;
        self.refresh()?;
        self.write_derivatives(out);
        Ok(())
    }

    /// A x + B u at the simulator's state and inputs, the speed and a_w^2 at C, B1, B2
    /// into `out` (of the checked length), in one pass of the layout.
    fn write_derivatives(&mut self, out: &mut [f64]) {
        let speed = self.speed_m_per_s;
        let (x, u) = (self.sim.state(), self.sim.inputs().linear);
        let layout = self.sim.layout();
        let dx: &mut [f64; NX] = (&mut out[..NX]).try_into().expect("NX derivatives");
        let aw = layout.derivatives_and_weighted(&x, &u, dx);
        out[DISTANCE] = speed;
        for (o, a) in out[INTEGRALS..].iter_mut().zip(aw) {
            *o = a * a;
        }
    }

    /// The next time event \[s\]: the end of the current 5 s block.
    pub fn next_time_event(&self) -> Result<f64, Error> {
        Ok(self.part()?.stats.next_block_end_s())
    }

    /// Handles an event at the current time (after the run has started): commits the
    /// current point (see [`Self::completed_integrator_step`]) and closes the block
    /// when it ends now.
    pub fn event_update(&mut self) -> Result<EventUpdate, Error> {
        self.part()?;
        self.require_running()?;
        self.commit()?;
        let t = self.sim.time_s();
        let part = self.continuous.as_mut().expect("checked above");
        let states_changed = part.stats.close_due(t);
        part.outputs = None;
        Ok(EventUpdate {
            states_changed,
            next_time_event_s: part.stats.next_block_end_s(),
        })
    }

    /// The host accepted a step at the current time and states: the profile records
    /// its leading input there, the random rail may forget what lies behind the rear
    /// axle. Returns whether an event is needed now (the host went past a block end
    /// without stopping there).
    pub fn completed_integrator_step(&mut self) -> Result<bool, Error> {
        self.part()?;
        self.require_running()?;
        self.commit()?;
        let t = self.sim.time_s();
        Ok(self.part()?.stats.overdue(t))
    }

    fn require_running(&self) -> Result<(), Error> {
        if self.lifecycle == super::Lifecycle::Running {
            Ok(())
        } else {
            Err(Error::Argument(
                "the run has not started: events and integrator steps come after it starts".into(),
            ))
        }
    }

    /// The current time and distance become the point the host cannot go behind.
    fn commit(&mut self) -> Result<(), Error> {
        let s = self.drive.distance_m();
        let offsets = self.drive.axles().offsets_m();
        let axles = *self.drive.axles();
        let leading = self.leading.value;
        let t = self.sim.time_s();
        let part = self.continuous.as_mut().expect("a continuous coach");
        match self.drive.source_mut() {
            source @ TrackSource::Profile(_) => source.record_leading(&axles, s, leading)?,
            TrackSource::Random(track) => part.rewind.commit(track, s + offsets[3])?,
            TrackSource::Axles | TrackSource::Harmonic(_) => {}
        }
        part.committed_s = t;
        part.invalidate();
        Ok(())
    }

    /// The simulator's outputs now, in continuous time.
    pub(super) fn continuous_outputs(&mut self) -> Result<&[f64; NY], Error> {
        self.continuous_heights()?;
        let part = self.continuous.as_deref().expect("a continuous coach");
        if part.outputs.is_none() {
            let (x, u) = (self.sim.state(), self.sim.inputs().linear);
            let mut y = [0.0; NY];
            self.sim.layout().outputs(&x, &u, &mut y);
            self.continuous.as_mut().expect("checked").outputs = Some(y);
        }
        Ok(self
            .continuous
            .as_ref()
            .and_then(|p| p.outputs.as_ref())
            .expect("computed above"))
    }

    /// A comfort statistic in continuous time (point index, what).
    pub(super) fn continuous_comfort(&self, what: super::ComfortOutput, k: usize) -> f64 {
        let part = self.continuous.as_deref().expect("a continuous coach");
        let t = self.sim.time_s();
        match what {
            super::ComfortOutput::Rms5 => part.stats.rms5(k),
            super::ComfortOutput::NMv => part.stats.n_mv(k),
            super::ComfortOutput::NGauss => part.stats.n_gauss(k, t),
        }
    }

    /// The nominal values of the continuous states: their rms in a reference ride (the
    /// vehicle as set, zeta_c 0.15, on the low-quality ORE B176 rail at 200 km/h,
    /// computed in the frequency domain from the same A, B), rounded to a power of ten,
    /// so that a relative tolerance means the same for every state; the distance's is
    /// 1 m, a block integral's 5 s times the rms of a_w squared. They depend on the
    /// vehicle parameters only.
    pub fn nominals(&mut self, out: &mut [f64]) -> Result<(), Error> {
        Self::check_len("the nominal vector", out.len())?;
        self.refresh()?;
        let vehicle = self.sim.vehicle();
        let cached = self
            .continuous
            .as_ref()
            .and_then(|p| p.nominals.as_ref())
            .filter(|n| n.0 == vehicle.params);
        let values = match cached {
            Some(n) => n.1,
            None => {
                let values = nominal::nominals(vehicle);
                if let Some(part) = &mut self.continuous {
                    part.nominals = Some(Box::new((self.sim.vehicle().params.clone(), values)));
                }
                values
            }
        };
        out.copy_from_slice(&values);
        Ok(())
    }

    /// The completed 5 s blocks in continuous time.
    pub fn completed_blocks(&self) -> Result<usize, Error> {
        Ok(self.part()?.stats.completed_blocks())
    }
}
