//! The time stepper: owns the state, borrows nothing, and advances by exact steps.
//!
//! Inputs are values at the start of a step plus optional rates over it (first-order
//! hold). A track source (profile with a delay line, harmonic, random generator) plugs in
//! through [`AxleSource`], which gives the four axle irregularities and their slopes for
//! each step; an FMU master gives the same through `fmi2SetReal` and
//! `fmi2SetRealInputDerivatives`.

use crate::error::{Error, Range};
use crate::model::matrices::{N_AXLES, Vehicle};
use crate::model::points::Point;
use crate::sim::continuous::{Continuous, ContinuousCache, OperatingKey};
use crate::sim::discrete::{Cache, Discrete, Key, PaddedState};
use crate::sim::system::{CoachSystem, FORCE, NU, NX, NY, Operating, Output};

/// The irregularity under the four axles at the start of a step and its rate over it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxleRamp {
    /// eta_1..eta_4 at the start of the step \[m\].
    pub eta_m: [f64; N_AXLES],
    /// d eta / dt over the step [m/s]; zero for a held input.
    pub rate_m_per_s: [f64; N_AXLES],
}

/// Anything that produces the axle inputs step by step.
pub trait AxleSource {
    /// The inputs over the step [time_s, time_s + step_s].
    fn axle_inputs(&mut self, time_s: f64, step_s: f64) -> AxleRamp;
}

/// The inputs of the simulation, held or ramped over a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Linear inputs u = [eta_1..eta_4 (m), f_1, f_2 (N)].
    pub linear: [f64; NU],
    /// Factors on the secondary vertical damping of bogie 1 and 2.
    pub damping_factor: [f64; 2],
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            linear: [0.0; NU],
            damping_factor: [1.0, 1.0],
        }
    }
}

/// Allowed damping factors: a damper can be switched off but not made to push.
pub fn damping_factor_range() -> Range {
    Range::closed(0.0, 100.0)
}

/// Allowed step sizes \[s\].
pub fn step_range() -> Range {
    Range::open(0.0, 10.0).describe("positive and at most 10 s")
}

/// The running simulation: vehicle, operating point, state, inputs and caches.
#[derive(Debug, Clone)]
pub struct Simulator {
    vehicle: Vehicle,
    zeta_c: f64,
    /// State x = [p; M p' - P eta; filter states of C, B1, B2], in the kernel's padded
    /// layout (each step writes it whole, aligned row block by row block).
    state: PaddedState,
    inputs: Inputs,
    /// Rates of the linear inputs over the next step (first-order hold).
    rates: [f64; NU],
    /// Rates of the damping factors; applied at the end of a step (held within it).
    factor_rates: [f64; 2],
    time_s: f64,
    /// Step size of the last step, which selects the output matrices before the next.
    last_step_s: f64,
    cache: Cache,
    /// Layouts for continuous-time evaluation (derivatives at a point).
    continuous: ContinuousCache,
    outputs: [f64; NY],
    outputs_valid: bool,
    /// The weighted accelerations computed alone ([`Self::weighted_accelerations`]),
    /// current while `weighted_valid`.
    weighted: [f64; 3],
    weighted_valid: bool,
    /// Whether [`Self::outputs`] was called since the last step.
    outputs_read: bool,
    /// Whether it was called between the two steps before: then
    /// [`Self::weighted_accelerations`] computes all outputs at once (a master that
    /// reads them after every step), else only the three weighted accelerations.
    outputs_read_last_step: bool,
}

/// The plain-data part of a simulator that an FMU state saves and restores.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snapshot {
    /// zeta_c.
    pub zeta_c: f64,
    /// State vector.
    pub state: [f64; NX],
    /// Inputs.
    pub inputs: Inputs,
    /// Linear input rates.
    pub rates: [f64; NU],
    /// Damping factor rates.
    pub factor_rates: [f64; 2],
    /// Time \[s\].
    pub time_s: f64,
    /// Last step size \[s\].
    pub last_step_s: f64,
}

impl Simulator {
    /// A simulator at rest at t = 0 with zero inputs, for a validated vehicle.
    pub fn new(vehicle: Vehicle, zeta_c: f64, default_step_s: f64) -> Result<Self, Error> {
        Error::check("suspension.zeta_c", zeta_c, zeta_range())?;
        Error::check("step size", default_step_s, step_range())?;
        Ok(Self {
            vehicle,
            zeta_c,
            state: PaddedState::default(),
            inputs: Inputs::default(),
            rates: [0.0; NU],
            factor_rates: [0.0; 2],
            time_s: 0.0,
            last_step_s: default_step_s,
            cache: Cache::default(),
            continuous: ContinuousCache::default(),
            outputs: [0.0; NY],
            outputs_valid: false,
            weighted: [0.0; 3],
            weighted_valid: false,
            outputs_read: false,
            outputs_read_last_step: true,
        })
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Sets the time (start of the experiment).
    pub fn set_time_s(&mut self, t: f64) {
        self.time_s = t;
    }

    /// The inputs.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The state vector.
    pub fn state(&self) -> [f64; NX] {
        self.state.to_state()
    }

    /// State `i` of the state vector.
    pub fn state_at(&self, i: usize) -> f64 {
        self.state.at(i)
    }

    /// The secondary damping ratio.
    pub fn zeta_c(&self) -> f64 {
        self.zeta_c
    }

    /// How many discretisations were computed so far.
    pub fn discretisations_computed(&self) -> u64 {
        self.cache.computed
    }

    /// Sets linear input `j` of u (0..4: eta \[m\], 4..6: force \[N\]); must be finite.
    pub fn set_linear_input(&mut self, j: usize, value: f64) {
        self.inputs.linear[j] = value;
        self.invalidate_outputs();
    }

    /// Sets the rate of linear input `j` over the following steps.
    pub fn set_linear_rate(&mut self, j: usize, rate: f64) {
        self.rates[j] = rate;
    }

    /// The rates of the linear inputs.
    pub fn linear_rates(&self) -> &[f64; NU] {
        &self.rates
    }

    /// Sets the damping factor of `bogie` after checking its range.
    pub fn set_damping_factor(&mut self, bogie: usize, value: f64) -> Result<(), Error> {
        let name = ["suspension.damping_factor_1", "suspension.damping_factor_2"][bogie];
        Error::check(name, value, damping_factor_range())?;
        self.inputs.damping_factor[bogie] = value;
        self.invalidate_outputs();
        Ok(())
    }

    /// Sets the rate of a damping factor [1/s]; the factor is held within a step and
    /// moved by rate * h at its end.
    pub fn set_damping_factor_rate(&mut self, bogie: usize, rate: f64) {
        self.factor_rates[bogie] = rate;
    }

    /// Sets zeta_c after checking its range.
    pub fn set_zeta_c(&mut self, zeta_c: f64) -> Result<(), Error> {
        self.zeta_c = Error::check("suspension.zeta_c", zeta_c, zeta_range())?;
        self.invalidate_outputs();
        Ok(())
    }

    /// Replaces the vehicle (parameters changed before initialisation).
    pub fn set_vehicle(&mut self, vehicle: Vehicle) {
        self.vehicle = vehicle;
        self.cache.clear();
        self.continuous.clear();
        self.invalidate_outputs();
    }

    fn operating(&self) -> Operating {
        Operating {
            zeta_c: self.zeta_c,
            damping_factor: self.inputs.damping_factor,
        }
    }

    /// The continuous system at the current operating point.
    pub fn system(&self) -> CoachSystem {
        CoachSystem::new(&self.vehicle, self.operating())
    }

    /// Sets the state vector (a host that integrates it in continuous time).
    pub fn set_state(&mut self, state: &[f64; NX]) {
        self.state = PaddedState::from_state(state);
        self.invalidate_outputs();
    }

    /// The continuous-time layout of A, B, C, D at the current operating point, for
    /// derivatives and outputs at any state and inputs (assembled once per point).
    pub fn layout(&mut self) -> &Continuous {
        let factors = self.inputs.damping_factor;
        self.layout_with_factors(factors)
    }

    /// As [`Self::layout`] with other damping factors (for the exact partial
    /// derivatives with respect to them).
    pub fn layout_with_factors(&mut self, damping_factor: [f64; 2]) -> &Continuous {
        let key = OperatingKey::new(self.zeta_c, damping_factor);
        let (vehicle, zeta_c) = (&self.vehicle, self.zeta_c);
        self.continuous.get(key, || {
            CoachSystem::new(
                vehicle,
                Operating {
                    zeta_c,
                    damping_factor,
                },
            )
        })
    }

    /// How many continuous-time layouts were assembled so far.
    pub fn layouts_computed(&self) -> u64 {
        self.continuous.computed
    }

    /// Puts the vehicle at rest under the current inputs (static deflection of the
    /// springs, zero rates, filters at rest), so that a run starting on a non-zero
    /// irregularity or force does not begin with a jump.
    pub fn settle(&mut self) {
        self.state = PaddedState::from_state(&self.system().equilibrium(&self.inputs.linear));
        self.invalidate_outputs();
    }

    /// Advances by `step_s` seconds with the held inputs and their rates.
    pub fn step(&mut self, step_s: f64) -> Result<(), Error> {
        Error::check("communication step size", step_s, step_range())?;
        let operating = self.operating();
        let disc = discretisation(&mut self.cache, &self.vehicle, operating, step_s);
        let ramp = self.rates.iter().any(|r| *r != 0.0);
        disc.step(
            &mut self.state,
            &self.inputs.linear,
            ramp.then_some(&self.rates),
        );
        if ramp {
            for (u, r) in self.inputs.linear.iter_mut().zip(self.rates.iter()) {
                *u += r * step_s;
            }
        }
        for (f, r) in self
            .inputs
            .damping_factor
            .iter_mut()
            .zip(self.factor_rates.iter())
        {
            if *r != 0.0 {
                *f = (*f + r * step_s).clamp(0.0, damping_factor_range().max);
            }
        }
        self.time_s += step_s;
        self.last_step_s = step_s;
        self.invalidate_outputs();
        self.outputs_read_last_step = self.outputs_read;
        self.outputs_read = false;
        Ok(())
    }

    /// One step with the axle inputs of `source` (forces and damping as set).
    pub fn step_with(&mut self, source: &mut dyn AxleSource, step_s: f64) -> Result<(), Error> {
        let ramp = source.axle_inputs(self.time_s, step_s);
        for j in 0..N_AXLES {
            self.inputs.linear[j] = ramp.eta_m[j];
            self.rates[j] = ramp.rate_m_per_s[j];
        }
        self.step(step_s)
    }

    /// All outputs at the current time (see [`crate::sim::Output`]).
    pub fn outputs(&mut self) -> &[f64; NY] {
        self.outputs_read = true;
        self.current_outputs()
    }

    /// The outputs, computed if they are not current.
    fn current_outputs(&mut self) -> &[f64; NY] {
        if !self.outputs_valid {
            let (operating, step_s) = (self.operating(), self.last_step_s);
            let disc = discretisation(&mut self.cache, &self.vehicle, operating, step_s);
            disc.outputs(&self.state, &self.inputs.linear, &mut self.outputs);
            self.outputs_valid = true;
        }
        &self.outputs
    }

    /// The weighted accelerations at C, B1 and B2 now, the bits of [`Self::outputs`]:
    /// what the comfort statistics need after every step. When the outputs were not
    /// read after the step before, they are computed alone
    /// ([`crate::sim::discrete::Discrete::weighted_accelerations`]), and the other
    /// outputs only if they are read; else all outputs are computed now, as a master
    /// that reads them after every step will need them.
    pub fn weighted_accelerations(&mut self) -> [f64; 3] {
        if self.outputs_valid || self.outputs_read_last_step {
            let y = self.current_outputs();
            return Point::ALL.map(|p| y[Output::WeightedAcceleration(p).index()]);
        }
        if !self.weighted_valid {
            let (operating, step_s) = (self.operating(), self.last_step_s);
            let disc = discretisation(&mut self.cache, &self.vehicle, operating, step_s);
            self.weighted = disc.weighted_accelerations(&self.state, &self.inputs.linear);
            self.weighted_valid = true;
        }
        self.weighted
    }

    /// The outputs (and the weighted accelerations computed alone) are no longer
    /// current: the state, the inputs or the operating point changed.
    fn invalidate_outputs(&mut self) {
        self.outputs_valid = false;
        self.weighted_valid = false;
    }

    /// The plain data to save.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            zeta_c: self.zeta_c,
            state: self.state.to_state(),
            inputs: self.inputs,
            rates: self.rates,
            factor_rates: self.factor_rates,
            time_s: self.time_s,
            last_step_s: self.last_step_s,
        }
    }

    /// Restores saved data (the vehicle is restored by the caller).
    pub fn restore(&mut self, s: &Snapshot) {
        self.zeta_c = s.zeta_c;
        self.state = PaddedState::from_state(&s.state);
        self.inputs = s.inputs;
        self.rates = s.rates;
        self.factor_rates = s.factor_rates;
        self.time_s = s.time_s;
        self.last_step_s = s.last_step_s;
        self.invalidate_outputs();
    }

    /// Index of active force `bogie` in u.
    pub fn force_index(bogie: usize) -> usize {
        FORCE + bogie
    }
}

/// The cached discretisation of `vehicle` at `operating` over a step of `step_s` (the
/// one used last in every step but the first after a change).
#[inline]
fn discretisation<'c>(
    cache: &'c mut Cache,
    vehicle: &Vehicle,
    operating: Operating,
    step_s: f64,
) -> &'c Discrete {
    let key = Key::new(step_s, operating.zeta_c, operating.damping_factor);
    cache.get(key, || CoachSystem::new(vehicle, operating))
}

/// Allowed secondary damping ratios.
pub fn zeta_range() -> Range {
    Range::closed(0.0, 10.0)
}
