//! The model's variable table: the single source of truth for value references, names,
//! units, causality, start values and descriptions. The FMU's get/set dispatch, the
//! generated modelDescription.xml and the documentation page all read this table.
//!
//! Value references are the positions in [`table`], unique over all types. Most
//! variables are Reals; `track.source` is an Enumeration and `track.seed` an Integer
//! (both set and read with fmi2SetInteger / fmi2GetInteger).

use crate::coach::{ContinuousState, Input, IntegerParameter, Observable, Parameter};
use crate::error::Range;
use crate::model::params::VehicleParam;
use crate::model::parts::{Axle, Bogie};
use crate::sim::Output;
use crate::snapshot::Fnv1a;

use super::names::describe_output;
pub use super::names::{FMI3_WORDING, LOG_CATEGORIES, UNITS, UnitDef, fmi3_wording};

/// The GUID checked by `fmi2Instantiate`; derived from the table so that any change of
/// the interface changes it (see [`guid`]).
pub fn guid() -> String {
    token("railride")
}

/// The instantiation token checked by `fmi3InstantiateCoSimulation`: the same hash of
/// the table as [`guid`], salted with the FMI version, so that the two FMUs' tokens
/// differ and each changes with the interface.
pub fn instantiation_token() -> String {
    token("railride-fmi3")
}

fn token(salt: &str) -> String {
    // FNV-1a over everything a host relies on: order, names, causality, units, starts.
    let mut h = Fnv1a::default();
    let feed = |h: &mut Fnv1a, s: &str| {
        h.write(s.as_bytes()).write(&[0]);
    };
    for v in table() {
        feed(&mut h, &v.name);
        feed(&mut h, v.causality.as_str());
        feed(&mut h, v.variability.as_str());
        feed(&mut h, v.unit);
        feed(&mut h, &format!("{:?}", v.start));
        feed(&mut h, &format!("{:?}", v.var_type));
    }
    let a = h.finish();
    feed(&mut h, salt);
    let b = h.finish();
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before or (if tunable) during the run.
    Parameter,
    /// Set by the master every step.
    Input,
    /// Computed by the FMU.
    Output,
    /// The independent variable, time (declared by the FMI 3.0 FMU only).
    Independent,
    /// Internal: the continuous states and their derivatives.
    Local,
}

impl Causality {
    /// The modelDescription spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
            Causality::Local => "local",
        }
    }
}

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// An enumeration (an fmi2Integer) of the named type in [`TRACK_SOURCE_TYPE`].
    Enumeration,
}

/// The enumeration type of `track.source`: its name and (value, item, description).
pub const TRACK_SOURCE_TYPE: (&str, [(i32, &str, &str); 4]) = (
    "TrackSource",
    [
        (1, "axles", "four inputs track.eta_1..4, one per axle"),
        (
            2,
            "profile",
            "one input track.eta at the leading axle, delayed to the others by distance",
        ),
        (3, "harmonic", "internal rail eta_0 cos(2 pi s / Lambda)"),
        (
            4,
            "random",
            "internal random ORE B176 rail (track.A, track.seed)",
        ),
    ],
);

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points.
    Tunable,
    /// Changes only at communication points and events (the comfort block statistics).
    Discrete,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The modelDescription spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// What a variable is bound to in the coach.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// A real-valued parameter.
    Parameter(Parameter),
    /// `track.source` (an Enumeration) or `track.seed` (an Integer).
    Integer(IntegerParameter),
    /// An input.
    Input(Input),
    /// Something the coach computes.
    Output(Observable),
    /// The coach's time (the FMI 3.0 FMU's independent variable).
    Time,
    /// A continuous state.
    State(ContinuousState),
    /// The time derivative of a continuous state.
    Derivative(ContinuousState),
}

impl Binding {
    /// The FMI base type.
    pub fn var_type(self) -> VarType {
        match self {
            Binding::Integer(IntegerParameter::TrackSource) => VarType::Enumeration,
            Binding::Integer(IntegerParameter::Seed) => VarType::Integer,
            _ => VarType::Real,
        }
    }

    fn causality(self) -> Causality {
        match self {
            Binding::Parameter(_) | Binding::Integer(_) => Causality::Parameter,
            Binding::Input(_) => Causality::Input,
            Binding::Output(_) => Causality::Output,
            Binding::Time => Causality::Independent,
            Binding::State(_) | Binding::Derivative(_) => Causality::Local,
        }
    }

    fn variability(self) -> Variability {
        match self {
            Binding::Parameter(p) if p.tunable() => Variability::Tunable,
            Binding::Parameter(_) | Binding::Integer(_) => Variability::Fixed,
            Binding::Output(q) if q.discrete() => Variability::Discrete,
            Binding::Input(_)
            | Binding::Output(_)
            | Binding::Time
            | Binding::State(_)
            | Binding::Derivative(_) => Variability::Continuous,
        }
    }

    fn name(self) -> String {
        match self {
            Binding::Parameter(p) => p.name().into(),
            Binding::Integer(p) => p.name().into(),
            Binding::Input(i) => i.name().into(),
            Binding::Output(q) => q.name(),
            Binding::Time => "time".into(),
            Binding::State(s) => s.name(),
            Binding::Derivative(s) => format!("der({})", s.name()),
        }
    }

    fn start(self) -> Option<f64> {
        match self {
            Binding::Parameter(p) => Some(p.default_value()),
            Binding::Integer(p) => Some(f64::from(p.default_value())),
            Binding::Input(i) => Some(i.start_value()),
            Binding::Output(_) | Binding::Time | Binding::State(_) | Binding::Derivative(_) => None,
        }
    }

    fn range(self) -> Option<Range> {
        match self {
            Binding::Parameter(p) => Some(p.range()),
            Binding::Integer(p) => Some(p.range()),
            Binding::Input(i) => Some(i.range()),
            Binding::Output(_) | Binding::Time | Binding::State(_) | Binding::Derivative(_) => None,
        }
    }
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Value reference (its position in the table).
    pub vr: u32,
    /// Structured name.
    pub name: String,
    /// Description (also the documentation text).
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// SI unit, as declared in UnitDefinitions.
    pub unit: &'static str,
    /// Preferred display unit, if any.
    pub display_unit: Option<&'static str>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    /// Allowed values (parameters and inputs).
    pub range: Option<Range>,
    /// What the variable is bound to.
    pub binding: Binding,
    /// The FMI base type.
    pub var_type: VarType,
}

/// What a table entry adds to its binding: how it is documented.
pub(super) struct Entry {
    pub(super) binding: Binding,
    pub(super) description: String,
    pub(super) unit: &'static str,
    pub(super) display_unit: Option<&'static str>,
}

impl Entry {
    pub(super) fn new(
        binding: Binding,
        unit: &'static str,
        display_unit: Option<&'static str>,
        description: impl Into<String>,
    ) -> Self {
        Self {
            binding,
            description: description.into(),
            unit,
            display_unit,
        }
    }
}

/// Every variable, value reference = position. Names, causality, variability, start
/// values and ranges come from the binding (the coach's quantities); the table adds the
/// value reference, the unit and the description. The continuous states and their
/// derivatives come last (FMI 2.0 Model Exchange), so no earlier value reference moved.
pub fn table() -> Vec<Variable> {
    let mut entries = base_entries();
    super::state_vars::push_states_and_derivatives(&mut entries);
    variables(entries)
}

/// The parameters, inputs, outputs, track and comfort variables: what every interface
/// has.
fn base_entries() -> Vec<Entry> {
    let mut entries: Vec<Entry> = Vec::with_capacity(180);
    for p in VehicleParam::all() {
        let spec = p.spec();
        entries.push(Entry::new(
            Binding::Parameter(Parameter::Vehicle(p)),
            spec.unit,
            None,
            format!("{} (parameter file key {})", spec.description, spec.key),
        ));
    }
    entries.push(Entry::new(
        Binding::Parameter(Parameter::ZetaC),
        "1",
        None,
        "Secondary vertical damping ratio zeta_c: c_zc = zeta_c sqrt(k_zc m_c) per side",
    ));
    entries.push(Entry::new(
        Binding::Parameter(Parameter::Speed),
        "m/s",
        Some("km/h"),
        "Running speed V: the carbody centre travels V h per communication step (held \
         over the step, may change between steps), which moves the internal track \
         sources (profile, harmonic, random) under the axles; not used by `axles`",
    ));
    for a in Axle::ALL {
        entries.push(Entry::new(
            Binding::Input(Input::AxleHeight(a)),
            "m",
            Some("mm"),
            format!(
                "Vertical track irregularity under axle {} ({}), up positive",
                a.number(),
                a.describe()
            ),
        ));
    }
    for b in Bogie::ALL {
        entries.push(Entry::new(
            Binding::Input(Input::DampingFactor(b)),
            "1",
            None,
            format!(
                "Factor on the vertical secondary damping of bogie {} (semi-active control); \
                 held over each communication step",
                b.number()
            ),
        ));
    }
    for b in Bogie::ALL {
        entries.push(Entry::new(
            Binding::Input(Input::Force(b)),
            "N",
            Some("kN"),
            format!(
                "Active force between bogie {} and the carbody at the secondary suspension; \
                 positive lifts the carbody",
                b.number()
            ),
        ));
    }
    for o in Output::all() {
        let (unit, display, description) = describe_output(o);
        entries.push(Entry::new(
            Binding::Output(Observable::Sim(o)),
            unit,
            display,
            description,
        ));
    }
    super::track_vars::push_track_and_comfort(&mut entries);
    entries
}

/// The variables every interface has, after the last of them the independent variable
/// `time` \[s\], which FMI 3.0 hosts expect declared (FMI 2.0 declares none), then the
/// continuous states and their derivatives (Model Exchange): the FMI 3.0 FMU's
/// variables. All but the states and derivatives have the value references of
/// [`table`]; those of the states and derivatives are one more than there (after
/// `time`, which the FMI 3.0 Co-Simulation FMU declared first).
pub fn table_with_time() -> Vec<Variable> {
    let mut entries = base_entries();
    // no unit: the FMI 2.0 model description, which shares UNITS, declares no seconds
    entries.push(Entry::new(
        Binding::Time,
        "",
        None,
        "Simulation time (the independent variable)",
    ));
    super::state_vars::push_states_and_derivatives(&mut entries);
    variables(entries)
}

fn variables(entries: Vec<Entry>) -> Vec<Variable> {
    entries
        .into_iter()
        .enumerate()
        .map(|(vr, e)| Variable {
            vr: vr as u32,
            name: e.binding.name(),
            description: e.description,
            causality: e.binding.causality(),
            variability: e.binding.variability(),
            unit: e.unit,
            display_unit: e.display_unit,
            start: e.binding.start(),
            range: e.binding.range(),
            binding: e.binding,
            var_type: e.binding.var_type(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_units_declared() {
        let t = table();
        let mut names: Vec<_> = t.iter().map(|v| v.name.clone()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), t.len());
        for v in t.iter().filter(|v| v.var_type == VarType::Real) {
            let unit = UNITS.iter().find(|u| u.name == v.unit).expect(v.unit);
            if let Some(d) = v.display_unit {
                assert!(unit.display.iter().any(|(n, _)| *n == d), "{}", v.name);
            }
            assert!(!v.description.is_empty());
            assert_eq!(
                v.start.is_some(),
                matches!(v.causality, Causality::Parameter | Causality::Input)
            );
        }
        assert!(guid().starts_with('{') && guid().len() == 38);
    }
}
