//! The model's variable table: the single source of truth for value references, names,
//! units, causality, start values and descriptions. The FMU's get/set dispatch, the
//! generated modelDescription.xml and the documentation page all read this table.
//!
//! Value references are the positions in [`table`], unique over all types. Most
//! variables are Reals; `track.source` is an Enumeration and `track.seed` an Integer
//! (both set and read with fmi2SetInteger / fmi2GetInteger).

use crate::error::Range;
use crate::model::params::VehicleParams;
use crate::sim::Output;
use crate::sim::stepper::{damping_factor_range, zeta_range};

pub use super::names::{LOG_CATEGORIES, UNITS, UnitDef};
use super::names::{VEHICLE, describe_output};

/// The GUID checked by `fmi2Instantiate`; derived from the table so that any change of
/// the interface changes it (see [`guid`]).
pub fn guid() -> String {
    // FNV-1a over everything a host relies on: order, names, causality, units, starts.
    fn feed(h: &mut u64, s: &str) {
        for b in s.bytes().chain(std::iter::once(0)) {
            *h ^= u64::from(b);
            *h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in table() {
        feed(&mut h, &v.name);
        feed(&mut h, v.causality.as_str());
        feed(&mut h, v.variability.as_str());
        feed(&mut h, v.unit);
        feed(&mut h, &format!("{:?}", v.start));
        feed(&mut h, &format!("{:?}", v.var_type));
    }
    let a = h;
    feed(&mut h, "railride");
    let b = h;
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
}

impl Causality {
    /// The modelDescription spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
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
    /// Changes only at communication points (the comfort statistics).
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

/// What a variable is bound to in the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Binding {
    /// A field of [`VehicleParams`], by its serde name.
    Vehicle(&'static str),
    /// Secondary damping ratio zeta_c.
    Zeta,
    /// Running speed [m/s].
    Speed,
    /// Linear input j of u: eta_1..4, then the forces.
    Linear(usize),
    /// Damping factor of bogie 0 or 1.
    DampingFactor(usize),
    /// An output of the simulator.
    Output(Output),
    /// `track.source`, the 1-based item of [`TRACK_SOURCE_TYPE`].
    TrackSource,
    /// `track.eta`, the profile source's input at the leading axle \[m\].
    TrackEta,
    /// Harmonic amplitude \[m\].
    HarmonicAmplitude,
    /// Harmonic wavelength \[m\].
    HarmonicWavelength,
    /// Roughness A of the random rail [rad m].
    Roughness,
    /// Seed of the random rail.
    Seed,
    /// Distance travelled by the carbody centre \[m\].
    Distance,
    /// Height applied under axle j \[m\].
    AppliedHeight(usize),
    /// A comfort statistic at a point.
    Comfort(ComfortOutput, crate::model::points::Point),
}

/// The EN 12299 statistics the FMU outputs per point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ComfortOutput {
    /// rms over the last completed 5 s block [m/s^2].
    Rms5,
    /// 6 a_95 of the completed block values.
    NMv,
    /// 6 Phi^-1(0.95) times the running rms.
    NGauss,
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

/// Default running speed [m/s] (200 km/h).
pub const DEFAULT_SPEED_M_PER_S: f64 = 200.0 / 3.6;
/// Default secondary damping ratio.
pub const DEFAULT_ZETA_C: f64 = 0.15;

/// Allowed running speeds [m/s].
pub fn speed_range() -> Range {
    Range::open(0.0, 150.0).describe("positive and below 150 m/s (540 km/h)")
}

/// Every variable, value reference = position.
pub fn table() -> Vec<Variable> {
    let mut t = Vec::with_capacity(64);
    let mut push = |name: String,
                    description: String,
                    causality: Causality,
                    variability: Variability,
                    unit: &'static str,
                    display_unit: Option<&'static str>,
                    start: Option<f64>,
                    range: Option<Range>,
                    binding: Binding| {
        let vr = t.len() as u32;
        t.push(Variable {
            vr,
            name,
            description,
            causality,
            variability,
            unit,
            display_unit,
            start,
            range,
            binding,
            var_type: VarType::Real,
        });
    };
    let defaults = VehicleParams::default();
    for ((field, value), (key, name, unit, desc)) in
        defaults.named_values().iter().zip(VEHICLE.iter())
    {
        assert_eq!(field, key, "VEHICLE follows named_values()");
        push(
            name.to_string(),
            format!("{desc} (parameter file key {field})"),
            Causality::Parameter,
            Variability::Fixed,
            unit,
            None,
            Some(*value),
            Some(VehicleParams::allowed_range(field)),
            Binding::Vehicle(field),
        );
    }
    use Causality::*;
    use Variability::*;
    push(
        "suspension.zeta_c".into(),
        "Secondary vertical damping ratio zeta_c: c_zc = zeta_c sqrt(k_zc m_c) per side".into(),
        Parameter,
        Tunable,
        "1",
        None,
        Some(DEFAULT_ZETA_C),
        Some(zeta_range()),
        Binding::Zeta,
    );
    push(
        "vehicle.speed".into(),
        "Running speed V: the carbody centre travels V h per communication step (held \
         over the step, may change between steps), which moves the internal track \
         sources (profile, harmonic, random) under the axles; not used by `axles`"
            .into(),
        Parameter,
        Tunable,
        "m/s",
        Some("km/h"),
        Some(DEFAULT_SPEED_M_PER_S),
        Some(speed_range()),
        Binding::Speed,
    );
    for j in 0..4 {
        push(
            format!("track.eta_{}", j + 1),
            format!(
                "Vertical track irregularity under axle {} ({}), up positive",
                j + 1,
                [
                    "leading axle of bogie 1",
                    "trailing axle of bogie 1",
                    "leading axle of bogie 2",
                    "trailing axle of bogie 2"
                ][j]
            ),
            Input,
            Continuous,
            "m",
            Some("mm"),
            Some(0.0),
            Some(Range::open(-1.0, 1.0).describe("finite and within +/- 1 m")),
            Binding::Linear(j),
        );
    }
    for i in 0..2 {
        push(
            format!("suspension.damping_factor_{}", i + 1),
            format!(
                "Factor on the vertical secondary damping of bogie {} (semi-active control); \
                 held over each communication step",
                i + 1
            ),
            Input,
            Continuous,
            "1",
            None,
            Some(1.0),
            Some(damping_factor_range()),
            Binding::DampingFactor(i),
        );
    }
    for i in 0..2 {
        push(
            format!("suspension.force_{}", i + 1),
            format!(
                "Active force between bogie {} and the carbody at the secondary suspension; \
                 positive lifts the carbody",
                i + 1
            ),
            Input,
            Continuous,
            "N",
            Some("kN"),
            Some(0.0),
            Some(Range::open(-1e7, 1e7).describe("finite and within +/- 1e7 N")),
            Binding::Linear(4 + i),
        );
    }
    for o in crate::sim::Output::all() {
        let (name, unit, display, desc) = describe_output(o);
        push(
            name,
            desc,
            Output,
            Continuous,
            unit,
            display,
            None,
            None,
            Binding::Output(o),
        );
    }
    super::track_vars::push_track_and_comfort(&mut push);
    set_types(&mut t);
    t
}

fn set_types(t: &mut [Variable]) {
    for v in t {
        v.var_type = match v.binding {
            Binding::TrackSource => VarType::Enumeration,
            Binding::Seed => VarType::Integer,
            _ => VarType::Real,
        };
    }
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
            assert_eq!(v.start.is_some(), v.causality != Causality::Output);
        }
        assert!(guid().starts_with('{') && guid().len() == 38);
    }
}
