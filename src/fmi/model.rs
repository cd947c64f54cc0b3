//! The model side of an FMI instance, shared by every FMI layer, in the manner of a
//! Reference FMU's `model.c`: value references resolved through the variable table and
//! dispatched onto the [`Coach`], which owns everything else (parameters, inputs, track,
//! statistics, lifecycle, derivatives, saved states). What is checked here is only what
//! belongs to FMI: unknown references, causality, base types, fixed parameters after
//! initialization, duplicates in one call and derivative orders. Values and ranges are
//! the coach's to check. How a message names functions and types is the layer's
//! ([`Names`]): FMI 2.0 says `fmi2SetInteger`, FMI 3.0 `fmi3SetInt32`.

use crate::coach::{
    Coach, CoachState, ComfortOutput, ContinuousState, EventUpdate, Frame, Input, Known, Lifecycle,
    N_CONTINUOUS_STATES, Observable, Parameter, Setting, Unknown,
};
use crate::error::Error;
use crate::fmi::FmiError;
use crate::fmi::continuous::{known_of, unknown_of};
use crate::fmi::variables::{Binding, Causality, VarType, Variability, Variable, table};
use crate::model::points::Point;
use crate::sim::system::{NY, Output};

/// How one FMI base type is called and accessed in a layer.
#[derive(Debug, Clone, Copy)]
pub struct TypeNames {
    /// The type's name in messages ("Real", "Float64").
    pub name: &'static str,
    /// Its setter ("fmi2SetReal").
    pub set: &'static str,
    /// Its getter ("fmi2GetReal").
    pub get: &'static str,
}

/// The names an FMI layer's messages use.
#[derive(Debug, Clone, Copy)]
pub struct Names {
    /// The function after which fixed parameters are frozen.
    pub exit_initialization: &'static str,
    /// The function that sets the continuous states (Model Exchange).
    pub set_states: &'static str,
    /// What the variables are called in the message of an unknown value reference
    /// ("Real variables").
    pub variables: &'static str,
    /// Real, Integer, Enumeration, in [`VarType`] order.
    pub types: [TypeNames; 3],
}

impl Names {
    fn of(&self, t: VarType) -> &TypeNames {
        &self.types[match t {
            VarType::Real => 0,
            VarType::Integer => 1,
            VarType::Enumeration => 2,
        }]
    }

    /// "a Real", "an Int32".
    fn article(&self, t: VarType) -> String {
        let name = self.of(t).name;
        let an = name.starts_with(['A', 'E', 'I', 'O']);
        format!("{} {name}", if an { "an" } else { "a" })
    }
}

/// One instance's model data: the coach and the variable table it is addressed by.
///
/// The table is the instance's own (not a process-wide static): a static allocated by a
/// library that a host unloads with dlclose would be memory nobody can free.
#[derive(Debug, Clone)]
pub struct Model {
    coach: Coach,
    table: Vec<Variable>,
    /// What the Real getters and setters need of each variable, by value reference: a
    /// table entry is about 150 bytes (names, description, unit), so a call that looked
    /// at 26 of them read several fields of 26 entries; these are small entries side by
    /// side.
    access: Vec<Access>,
    /// The last list of value references read as Reals, checked, and what it needs.
    read_plan: ReadPlan,
    /// The last list of value references set as Reals, checked, with what each sets.
    write_plan: WritePlan,
}

/// A checked list of value references for the Real getter: a master reads the same list
/// at every step, and a list equal to the last one (the table never changes) needs
/// neither its checks nor its lookups again.
#[derive(Debug, Clone, Default)]
struct ReadPlan {
    /// The list as the host passed it (empty: no plan).
    vrs: Vec<u32>,
    /// What each reads.
    access: Vec<Access>,
    /// The positions in the output vector of the leading simulator outputs: all of
    /// them when `sim_slots.len() == vrs.len()`, the usual read.
    sim_slots: Vec<u8>,
    /// The first of `sim_slots` when they are consecutive (outputs read in the order of
    /// the output vector, as a master connecting all of them does): one copy.
    sim_run_from: Option<usize>,
    /// The reads of a list of only simulator outputs and comfort statistics (the
    /// comfort outputs a master fetches at every step), resolved to what each reads in
    /// the stepping coach's outputs and statistics; empty for any other list.
    view: Vec<ViewRead>,
    /// Whether `view` reads a simulator output other than the weighted accelerations.
    view_needs_outputs: bool,
    any_output: bool,
    any_state: bool,
    any_derivative: bool,
}

/// One value of a read plan's `view`, for [`Coach::stepping_outputs`].
#[derive(Debug, Clone, Copy, PartialEq)]
enum ViewRead {
    /// A simulator output: its position in the output vector.
    Sim(u8),
    /// A weighted acceleration, at the point of that index (it needs no other output).
    Weighted(u8),
    /// A comfort statistic at the point of that index.
    Comfort(ComfortOutput, u8),
}

/// A checked list of value references for the Real setter (see [`ReadPlan`]), valid
/// before or after initialization as `before_init` says.
#[derive(Debug, Clone, Default)]
struct WritePlan {
    vrs: Vec<u32>,
    before_init: bool,
    settings: Vec<Setting>,
}

/// How a variable is read and set through the Real functions, derived once from its
/// table entry.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Access {
    /// A simulator output: its position in the coach's output vector.
    SimOutput(u8),
    /// Another Real output (distance, applied heights, comfort statistics).
    Output(Observable),
    /// A Real parameter; `fixed` when it can only be set before initialization ends.
    Parameter { parameter: Parameter, fixed: bool },
    /// A Real input.
    Input(Input),
    /// The independent variable (FMI 3.0's `time`).
    Time,
    /// A continuous state (read here, set through the state-vector functions).
    State(ContinuousState),
    /// The time derivative of a continuous state (read only).
    Derivative(ContinuousState),
    /// An Integer or Enumeration variable.
    Integer,
}

impl Access {
    fn of(var: &Variable) -> Self {
        match var.binding {
            Binding::Output(Observable::Sim(o)) => Access::SimOutput(o.index() as u8),
            Binding::Output(q) => Access::Output(q),
            Binding::Parameter(parameter) => Access::Parameter {
                parameter,
                fixed: var.variability == Variability::Fixed,
            },
            Binding::Input(i) => Access::Input(i),
            Binding::Time => Access::Time,
            Binding::State(s) => Access::State(s),
            Binding::Derivative(s) => Access::Derivative(s),
            Binding::Integer(_) => Access::Integer,
        }
    }
}

impl Default for Model {
    fn default() -> Self {
        Self::with_table(table())
    }
}

impl Model {
    /// The model addressed by `table` (FMI 3.0's adds `time`).
    pub fn with_table(table: Vec<Variable>) -> Self {
        Self::with_coach(table, Coach::new())
    }

    /// The model of a coach whose host integrates it (Model Exchange), addressed by
    /// `table`.
    pub fn continuous_with_table(table: Vec<Variable>) -> Self {
        Self::with_coach(table, Coach::new_continuous())
    }

    fn with_coach(table: Vec<Variable>, coach: Coach) -> Self {
        let access: Vec<Access> = table.iter().map(Access::of).collect();
        Self {
            coach,
            table,
            access,
            read_plan: ReadPlan::default(),
            write_plan: WritePlan::default(),
        }
    }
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

fn check_orders(orders: &[i32]) -> Result<(), FmiError> {
    match orders.iter().find(|o| **o != 1) {
        Some(o) => Err(FmiError(format!(
            "derivative order {o} is not available: only order 1 (ramps) is"
        ))),
        None => Ok(()),
    }
}

impl Model {
    /// The coach.
    pub fn coach(&self) -> &Coach {
        &self.coach
    }

    /// The variable table the instance is addressed by.
    pub fn table(&self) -> &[Variable] {
        &self.table
    }

    /// The variable of `vr`, or the error that names the known range.
    pub fn variable(&self, names: &Names, vr: u32) -> Result<&Variable, FmiError> {
        self.table.get(vr as usize).ok_or_else(|| {
            FmiError(format!(
                "unknown value reference {vr}: this FMU has {} 0..{}",
                names.variables,
                self.table.len() - 1
            ))
        })
    }

    /// A variable that may be set: not an output, not a continuous state or derivative,
    /// not a fixed parameter after initialization (`before_init` says whether
    /// initialization is still to end).
    fn settable(&self, names: &Names, vr: u32, before_init: bool) -> Result<&Variable, FmiError> {
        let var = self.variable(names, vr)?;
        let name = &var.name;
        if var.causality == Causality::Output {
            return Err(FmiError(format!(
                "{name} (value reference {vr}) is an output and cannot be set"
            )));
        }
        match var.binding {
            Binding::State(_) => {
                return Err(FmiError(format!(
                    "{name} (value reference {vr}) is a continuous state: set it with {}",
                    names.set_states
                )));
            }
            Binding::Derivative(_) => {
                return Err(FmiError(format!(
                    "{name} (value reference {vr}) is a state derivative and cannot be set"
                )));
            }
            _ => {}
        }
        if var.causality == Causality::Independent {
            return Err(FmiError(format!(
                "{name} (value reference {vr}) is the independent variable and cannot be set"
            )));
        }
        if var.variability == Variability::Fixed && !before_init {
            return Err(FmiError(format!(
                "{name} (value reference {vr}) is a fixed parameter: it can only be set before \
                 {}",
                names.exit_initialization
            )));
        }
        Ok(var)
    }

    /// The error of a variable of another base type than the function's.
    fn wrong_type(names: &Names, var: &Variable, setting: bool) -> FmiError {
        let t = names.of(var.var_type);
        let (verb, function) = if setting {
            ("set", t.set)
        } else {
            ("read", t.get)
        };
        FmiError(format!(
            "{} (value reference {}) is {} variable: {verb} it with {function}",
            var.name,
            var.vr,
            names.article(var.var_type)
        ))
    }

    /// The input of `vr`.
    pub fn input_of(&self, names: &Names, vr: u32) -> Result<Input, FmiError> {
        let var = self.variable(names, vr)?;
        match var.binding {
            Binding::Input(i) => Ok(i),
            _ => Err(FmiError(format!(
                "{} (value reference {vr}) is not an input",
                var.name
            ))),
        }
    }

    /// The output of `vr`.
    pub fn output_of(&self, names: &Names, vr: u32) -> Result<Observable, FmiError> {
        let var = self.variable(names, vr)?;
        match var.binding {
            Binding::Output(q) => Ok(q),
            _ => Err(FmiError(format!(
                "{} (value reference {vr}) is not an output",
                var.name
            ))),
        }
    }

    /// Model Exchange's continuous-time mode: only inputs may be set (tunable parameters
    /// change at events, where the host expects discontinuities).
    pub fn check_only_inputs(&self, names: &Names, vrs: &[u32]) -> Result<(), FmiError> {
        for vr in vrs {
            let var = self.variable(names, *vr)?;
            if var.causality == Causality::Parameter {
                return Err(FmiError(format!(
                    "{} (value reference {vr}) is a parameter: in continuous-time mode only \
                     inputs can be set (tunable parameters in event mode)",
                    var.name
                )));
            }
        }
        Ok(())
    }

    /// Sets Real parameters and inputs: every value is checked before any is stored.
    pub fn set_reals(
        &mut self,
        names: &Names,
        before_init: bool,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        let plan = &self.write_plan;
        if vrs.is_empty() || plan.vrs != vrs || plan.before_init != before_init {
            self.plan_write(names, before_init, vrs)?;
        }
        let settings = self
            .write_plan
            .settings
            .iter()
            .copied()
            .zip(values.iter().copied());
        Ok(self.coach.set_reals(settings)?)
    }

    /// Checks `vrs` for the Real setter and makes it the write plan (no plan when a
    /// check fails).
    fn plan_write(
        &mut self,
        names: &Names,
        before_init: bool,
        vrs: &[u32],
    ) -> Result<(), FmiError> {
        let plan = &mut self.write_plan;
        plan.vrs.clear();
        plan.settings.clear();
        no_duplicates(vrs)?;
        for vr in vrs {
            plan.settings.push(match self.access.get(*vr as usize) {
                Some(Access::Input(i)) => Setting::Input(*i),
                Some(Access::Parameter {
                    fixed: false,
                    parameter,
                }) => Setting::Parameter(*parameter),
                Some(Access::Parameter {
                    fixed: true,
                    parameter,
                }) if before_init => Setting::Parameter(*parameter),
                _ => {
                    plan.settings.clear();
                    return Err(self.unsettable_real(names, *vr, before_init));
                }
            });
        }
        plan.vrs.extend_from_slice(vrs);
        plan.before_init = before_init;
        Ok(())
    }

    /// Why `vr` cannot be set as a Real: the checks of the table in their order
    /// (unknown, an output, a state or derivative, the independent variable, a fixed
    /// parameter after initialization, another base type).
    #[cold]
    fn unsettable_real(&self, names: &Names, vr: u32, before_init: bool) -> FmiError {
        match self.settable(names, vr, before_init) {
            Err(e) => e,
            Ok(var) => Self::wrong_type(names, var, true),
        }
    }

    /// Reads Real variables; outputs come from the coach brought up to date.
    pub fn get_reals(
        &mut self,
        names: &Names,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        if vrs.is_empty() {
            return Ok(());
        }
        if self.read_plan.vrs != vrs {
            self.plan_read(names, vrs)?;
        }
        let plan = &self.read_plan;
        // the usual read (a master fetching the simulator outputs it connects): the
        // values straight from the coach's output vector
        if plan.sim_slots.len() == vrs.len() {
            let y = self.coach.outputs()?;
            match plan.sim_run_from {
                Some(first) => {
                    // consecutive slots of the output vector, so first + n <= NY
                    let n = plan.sim_slots.len().min(out.len());
                    out[..n].copy_from_slice(&y[first..first + n]);
                }
                None => {
                    for (k, o) in plan.sim_slots.iter().zip(out.iter_mut()) {
                        *o = y[*k as usize];
                    }
                }
            }
            return Ok(());
        }
        // only simulator outputs and comfort statistics (a master fetching the comfort
        // outputs): read in place from a stepping coach, as Coach::observed reads them
        if !plan.view.is_empty()
            && let Some((y, weighted, stats)) =
                self.coach.stepping_outputs(plan.view_needs_outputs)?
        {
            for (read, o) in plan.view.iter().zip(out.iter_mut()) {
                *o = match *read {
                    // `y` is there: the plan asked for the outputs (view_needs_outputs)
                    ViewRead::Sim(k) => y.map_or(f64::NAN, |y| y[k as usize]),
                    ViewRead::Weighted(k) => weighted[k as usize],
                    ViewRead::Comfort(what, k) => stats.map_or(0.0, |s| what.of(&s[k as usize])),
                };
            }
            return Ok(());
        }
        // the outputs bring the coach up to date (in initialization mode the static
        // equilibrium under the inputs set so far), which the states are read from too
        let y = if plan.any_output || plan.any_state {
            *self.coach.outputs()?
        } else {
            [0.0; NY]
        };
        let mut dx = [0.0; N_CONTINUOUS_STATES];
        if plan.any_derivative {
            self.coach.state_derivatives(&mut dx)?;
        }
        for (access, o) in plan.access.iter().zip(out.iter_mut()) {
            *o = match *access {
                Access::SimOutput(k) => y[k as usize],
                Access::Parameter { parameter, .. } => self.coach.parameter(parameter),
                Access::Input(i) => self.coach.input(i),
                Access::Output(q) => self.coach.observed(q),
                Access::Time => self.coach.time_s(),
                Access::State(s) => self.coach.continuous_state(s),
                Access::Derivative(s) => dx[s.index()],
                Access::Integer => unreachable!("checked by plan_read: a Real"),
            };
        }
        Ok(())
    }

    /// Checks `vrs` for the Real getter and makes it the read plan (no plan when a check
    /// fails).
    fn plan_read(&mut self, names: &Names, vrs: &[u32]) -> Result<(), FmiError> {
        let plan = &mut self.read_plan;
        plan.vrs.clear();
        plan.access.clear();
        plan.view.clear();
        let (mut any_output, mut any_state, mut any_derivative) = (false, false, false);
        for vr in vrs {
            let access = match self.access.get(*vr as usize) {
                None | Some(Access::Integer) => {
                    plan.access.clear();
                    return Err(self.unreadable_real(names, *vr));
                }
                Some(a) => *a,
            };
            match access {
                Access::SimOutput(_) | Access::Output(_) => any_output = true,
                Access::Derivative(_) => any_derivative = true,
                Access::State(_) => any_state = true,
                _ => {}
            }
            plan.access.push(access);
        }
        plan.sim_slots.clear();
        plan.sim_slots
            .extend(plan.access.iter().map_while(|a| match a {
                Access::SimOutput(k) => Some(*k),
                _ => None,
            }));
        let consecutive = plan
            .sim_slots
            .windows(2)
            .all(|w| w[1] == w[0].wrapping_add(1));
        plan.sim_run_from =
            (consecutive && !plan.sim_slots.is_empty()).then(|| plan.sim_slots[0] as usize);
        let weighted_slot = |point: Point| Output::WeightedAcceleration(point).index() as u8;
        for access in &plan.access {
            plan.view.push(match *access {
                Access::SimOutput(k) => match Point::ALL.iter().find(|p| weighted_slot(**p) == k) {
                    Some(point) => ViewRead::Weighted(point.index() as u8),
                    None => ViewRead::Sim(k),
                },
                Access::Output(Observable::Comfort(what, point)) => {
                    ViewRead::Comfort(what, point.index() as u8)
                }
                _ => {
                    plan.view.clear();
                    break;
                }
            });
        }
        plan.view_needs_outputs = plan.view.iter().any(|r| matches!(r, ViewRead::Sim(_)));
        plan.any_output = any_output;
        plan.any_state = any_state;
        plan.any_derivative = any_derivative;
        plan.vrs.extend_from_slice(vrs);
        Ok(())
    }

    /// Why `vr` cannot be read as a Real: unknown, or another base type.
    #[cold]
    fn unreadable_real(&self, names: &Names, vr: u32) -> FmiError {
        match self.variable(names, vr) {
            Err(e) => e,
            Ok(var) => Self::wrong_type(names, var, false),
        }
    }

    /// Sets integer-valued parameters (`track.source`, `track.seed`) of the base types in
    /// `accepts`; every value is checked before any is stored.
    pub fn set_integers<T>(
        &mut self,
        names: &Names,
        accepts: &[VarType],
        before_init: bool,
        vrs: &[u32],
        values: &[T],
    ) -> Result<(), FmiError>
    where
        T: Copy + Into<i64>,
    {
        no_duplicates(vrs)?;
        for (vr, v) in vrs.iter().zip(values) {
            let var = self.variable(names, *vr)?;
            if !accepts.contains(&var.var_type) {
                return Err(Self::wrong_type(names, var, true));
            }
            let var = self.settable(names, *vr, before_init)?;
            let v: i64 = (*v).into();
            if i32::try_from(v).is_err() {
                let range = var.range.clone().expect("parameters have ranges");
                Error::check(&var.name, v as f64, range)?;
            }
        }
        let table = &self.table;
        let settings = vrs
            .iter()
            .zip(values)
            .map(|(vr, v)| match table[*vr as usize].binding {
                Binding::Integer(p) => (p, i32::try_from((*v).into()).expect("checked above")),
                other => unreachable!("not an Integer variable: {other:?}"),
            });
        Ok(self.coach.set_integers(settings)?)
    }

    /// Reads the integer-valued parameters of the base types in `accepts`.
    pub fn get_integers<T>(
        &self,
        names: &Names,
        accepts: &[VarType],
        vrs: &[u32],
        out: &mut [T],
    ) -> Result<(), FmiError>
    where
        T: From<i32>,
    {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let var = self.variable(names, *vr)?;
            *o = match var.binding {
                Binding::Integer(p) if accepts.contains(&var.var_type) => {
                    self.coach.integer(p).into()
                }
                _ => return Err(Self::wrong_type(names, var, false)),
            };
        }
        Ok(())
    }

    /// Sets experiment start and stop time.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), FmiError> {
        Ok(self.coach.setup_experiment(start_s, stop_s)?)
    }

    /// Initialization begins: the outputs are now those of the static equilibrium.
    pub fn enter_initialization(&mut self) {
        self.coach.enter_initialization();
    }

    /// Initialization ends: checks the parameters as a whole and starts at rest.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        Ok(self.coach.start()?)
    }

    /// One exact step of `h_s` from `t_s`.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<(), FmiError> {
        Ok(self.coach.step(t_s, h_s)?)
    }

    /// Current time \[s\].
    pub fn time_s(&self) -> f64 {
        self.coach.time_s()
    }

    /// First derivatives of inputs (the inputs are ramps over the next steps).
    pub fn set_input_derivatives(
        &mut self,
        names: &Names,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        no_duplicates(vrs)?;
        check_orders(orders)?;
        let inputs: Vec<Input> = vrs
            .iter()
            .map(|vr| self.input_of(names, *vr))
            .collect::<Result<_, _>>()?;
        Ok(self
            .coach
            .set_rates(inputs.into_iter().zip(values.iter().copied()))?)
    }

    /// First time derivatives of outputs.
    pub fn output_derivatives(
        &mut self,
        names: &Names,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        check_orders(orders)?;
        let observables: Vec<Observable> = vrs
            .iter()
            .map(|vr| self.output_of(names, *vr))
            .collect::<Result<_, _>>()?;
        self.coach.output_derivatives(&observables, out);
        Ok(())
    }

    fn unknowns_and_knowns(
        &self,
        names: &Names,
        unknowns: &[u32],
        knowns: &[u32],
    ) -> Result<(Vec<Observable>, Vec<Input>), FmiError> {
        let unknowns = unknowns
            .iter()
            .map(|vr| self.output_of(names, *vr))
            .collect::<Result<_, _>>()?;
        let knowns = knowns
            .iter()
            .map(|vr| self.input_of(names, *vr))
            .collect::<Result<_, _>>()?;
        Ok((unknowns, knowns))
    }

    /// Exact partial derivatives of outputs with respect to inputs, times `seeds`
    /// (J v); for a coach in continuous time also of the state derivatives, and with
    /// respect to the continuous states (A, B, C, D).
    pub fn directional_derivative(
        &mut self,
        names: &Names,
        unknowns: &[u32],
        knowns: &[u32],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        if self.coach.is_continuous() {
            let unknowns: Vec<Unknown> = unknowns
                .iter()
                .map(|vr| unknown_of(self.variable(names, *vr)?))
                .collect::<Result<_, _>>()?;
            let knowns: Vec<Known> = knowns
                .iter()
                .map(|vr| known_of(self.variable(names, *vr)?))
                .collect::<Result<_, _>>()?;
            return Ok(self
                .coach
                .continuous_directional_derivative(&unknowns, &knowns, seeds, out)?);
        }
        let (unknowns, knowns) = self.unknowns_and_knowns(names, unknowns, knowns)?;
        Ok(self
            .coach
            .directional_derivative(&unknowns, &knowns, seeds, out)?)
    }

    /// Exact partial derivatives of outputs with respect to inputs, transposed, times
    /// `seeds` (v^T J); for a coach in continuous time also of the state derivatives and
    /// with respect to the continuous states, a column of J per known (each exact, from
    /// [`Self::directional_derivative`]).
    pub fn adjoint_derivative(
        &mut self,
        names: &Names,
        unknowns: &[u32],
        knowns: &[u32],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        if self.coach.is_continuous() {
            if seeds.len() != unknowns.len() || out.len() != knowns.len() {
                return Err(FmiError(format!(
                    "{} seeds and {} sensitivities given for {} unknowns and {} knowns",
                    seeds.len(),
                    out.len(),
                    unknowns.len(),
                    knowns.len()
                )));
            }
            // every unknown and known of its kind, then every seed finite, as the
            // directional derivative checks them (its own seed below is 1)
            for vr in unknowns {
                unknown_of(self.variable(names, *vr)?)?;
            }
            for vr in knowns {
                known_of(self.variable(names, *vr)?)?;
            }
            for (vr, v) in unknowns.iter().zip(seeds) {
                if !v.is_finite() {
                    return Err(FmiError(format!(
                        "seed of {} = {v} is not allowed: it must be finite",
                        self.variable(names, *vr)?.name
                    )));
                }
            }
            let mut column = vec![0.0; unknowns.len()];
            let mut sums = vec![0.0; knowns.len()];
            for (known, sum) in knowns.iter().zip(sums.iter_mut()) {
                self.directional_derivative(
                    names,
                    unknowns,
                    std::slice::from_ref(known),
                    &[1.0],
                    &mut column,
                )?;
                *sum = seeds.iter().zip(&column).map(|(v, j)| v * j).sum();
            }
            out.copy_from_slice(&sums);
            return Ok(());
        }
        let (unknowns, knowns) = self.unknowns_and_knowns(names, unknowns, knowns)?;
        Ok(self
            .coach
            .adjoint_derivative(&unknowns, &knowns, seeds, out)?)
    }

    /// The bytes of a saved state in `frame`.
    pub fn save(&self, frame: Frame) -> Vec<u8> {
        self.coach.save().encode(frame)
    }

    /// Restores a decoded state at the point of its life the layer's frame says.
    pub fn restore(&mut self, saved: &CoachState, lifecycle: Lifecycle) {
        self.coach.restore(saved, lifecycle);
    }

    /// Whether the host integrates this coach (Model Exchange).
    pub fn is_continuous(&self) -> bool {
        self.coach.is_continuous()
    }

    /// The continuous states.
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        Ok(self.coach.continuous_states(out)?)
    }

    /// Sets the continuous states.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        Ok(self.coach.set_continuous_states(x)?)
    }

    /// The derivatives of the continuous states.
    pub fn derivatives(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        Ok(self.coach.derivatives(out)?)
    }

    /// The nominals of the continuous states.
    pub fn nominals(&mut self, out: &mut [f64]) -> Result<(), FmiError> {
        Ok(self.coach.nominals(out)?)
    }

    /// Sets the time of a coach in continuous time.
    pub fn set_time(&mut self, t_s: f64) -> Result<(), FmiError> {
        Ok(self.coach.set_time(t_s)?)
    }

    /// Handles an event now (block ends, commits); what changed and the next time event.
    pub fn event_update(&mut self) -> Result<EventUpdate, FmiError> {
        Ok(self.coach.event_update()?)
    }

    /// The host completed an integrator step: commits; whether an event is needed now.
    pub fn completed_integrator_step(&mut self) -> Result<bool, FmiError> {
        Ok(self.coach.completed_integrator_step()?)
    }
}

#[cfg(test)]
mod tests;
