//! The model's variable table: the single source of truth for value references, names,
//! units, causality, start values and descriptions. The FMU's get/set dispatch, the
//! generated modelDescription.xml and the documentation page all read this table.
//!
//! Value references are the positions in [`table`]. All variables are Reals.

use crate::error::Range;
use crate::model::matrices::dof;
use crate::model::params::VehicleParams;
use crate::model::points::Point;
use crate::sim::Output;
use crate::sim::stepper::{damping_factor_range, zeta_range};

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

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points.
    Tunable,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The modelDescription spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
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
}

/// Default running speed [m/s] (200 km/h).
pub const DEFAULT_SPEED_M_PER_S: f64 = 200.0 / 3.6;
/// Default secondary damping ratio.
pub const DEFAULT_ZETA_C: f64 = 0.15;

/// Allowed running speeds [m/s].
pub fn speed_range() -> Range {
    Range::open(0.0, 150.0).describe("positive and below 150 m/s (540 km/h)")
}

/// Name, unit and description of each vehicle parameter, in `named_values()` order.
const VEHICLE: [(&str, &str, &str, &str); 22] = [
    ("carbody_mass_kg", "carbody.mass", "kg", "m_c, carbody mass"),
    (
        "carbody_pitch_inertia_kg_m2",
        "carbody.pitch_inertia",
        "kg.m2",
        "J_c, carbody pitch inertia about its centre",
    ),
    (
        "carbody_length_m",
        "carbody.length",
        "m",
        "L_c, carbody length",
    ),
    (
        "carbody_bending_stiffness_n_m2",
        "carbody.bending_stiffness",
        "N.m2",
        "EI, vertical bending stiffness of the carbody beam",
    ),
    (
        "bending_modal_mass_kg",
        "carbody.bending.modal_mass",
        "kg",
        "m_mc, modal mass of the first vertical bending mode",
    ),
    (
        "bending_modal_stiffness_n_per_m",
        "carbody.bending.modal_stiffness",
        "N/m",
        "k_mc, modal stiffness of the first vertical bending mode",
    ),
    (
        "bending_modal_damping_n_s_per_m",
        "carbody.bending.modal_damping",
        "N.s/m",
        "c_mc, modal damping of the first vertical bending mode",
    ),
    (
        "bogie_mass_kg",
        "bogie.mass",
        "kg",
        "m_b, suspended mass of one bogie",
    ),
    (
        "bogie_pitch_inertia_kg_m2",
        "bogie.pitch_inertia",
        "kg.m2",
        "J_b, pitch inertia of one bogie",
    ),
    (
        "bogie_pivot_spacing_m",
        "geometry.pivot_spacing",
        "m",
        "2 a_c, distance between the bogie pivots (= rear_support - front_support)",
    ),
    (
        "bogie_wheelbase_m",
        "geometry.wheelbase",
        "m",
        "2 a_b, bogie wheelbase (shorter than the pivot spacing)",
    ),
    (
        "front_support_m",
        "geometry.front_support",
        "m",
        "l1, front support point from the carbody's front end",
    ),
    (
        "rear_support_m",
        "geometry.rear_support",
        "m",
        "l2, rear support point from the carbody's front end (= length - front_support)",
    ),
    (
        "carbody_axis_height_m",
        "geometry.carbody_axis_height",
        "m",
        "h_c, carbody neutral axis above the longitudinal link",
    ),
    (
        "link_height_m",
        "geometry.link_height",
        "m",
        "h_b, longitudinal link above the bogie centre",
    ),
    (
        "secondary_vertical_stiffness_n_per_m",
        "suspension.secondary.vertical_stiffness",
        "N/m",
        "k_zc, vertical secondary stiffness per side",
    ),
    (
        "secondary_longitudinal_stiffness_n_per_m",
        "suspension.secondary.longitudinal_stiffness",
        "N/m",
        "k_xc, longitudinal secondary stiffness per side",
    ),
    (
        "secondary_longitudinal_damping_n_s_per_m",
        "suspension.secondary.longitudinal_damping",
        "N.s/m",
        "c_xc, longitudinal secondary damping per side",
    ),
    (
        "secondary_rotational_stiffness_n_m_per_rad",
        "suspension.secondary.rotational_stiffness",
        "N.m/rad",
        "k_thc, rotational secondary stiffness per side",
    ),
    (
        "secondary_rotational_damping_n_m_s_per_rad",
        "suspension.secondary.rotational_damping",
        "N.m.s/rad",
        "c_thc, rotational secondary damping per side",
    ),
    (
        "primary_vertical_stiffness_n_per_m",
        "suspension.primary.vertical_stiffness",
        "N/m",
        "k_zb, vertical primary stiffness per side",
    ),
    (
        "primary_vertical_damping_n_s_per_m",
        "suspension.primary.vertical_damping",
        "N.s/m",
        "c_zb, vertical primary damping per side",
    ),
];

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
        "Running speed V; the axle inputs are given by the master, so V is information \
         for track sources that delay one profile to the four axles"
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
    t
}

fn describe_output(o: Output) -> (String, &'static str, Option<&'static str>, String) {
    let point_text = |p: Point| match p {
        Point::C => "at the carbody centre C",
        Point::B1 => "above the front bogie pivot B1",
        Point::B2 => "above the rear bogie pivot B2",
    };
    let coord_text = [
        ("carbody bounce", "m", Some("mm")),
        ("carbody pitch, nose up", "rad", Some("deg")),
        ("carbody first bending modal coordinate", "m", Some("mm")),
        ("front bogie bounce", "m", Some("mm")),
        ("front bogie pitch", "rad", Some("deg")),
        ("rear bogie bounce", "m", Some("mm")),
        ("rear bogie pitch", "rad", Some("deg")),
    ];
    match o {
        Output::CarbodyAcceleration(p) => (
            format!("carbody.acc_{}", p.name()),
            "m/s2",
            None,
            format!("Vertical carbody acceleration {}", point_text(p)),
        ),
        Output::WeightedAcceleration(p) => (
            format!("comfort.aw_{}", p.name()),
            "m/s2",
            None,
            format!(
                "EN 12299 W_ab-weighted vertical acceleration {} (its rms over 5 s blocks gives N_MV)",
                point_text(p)
            ),
        ),
        Output::Coordinate(k) => (
            format!("coordinates.{}", dof::NAMES[k]),
            coord_text[k].1,
            coord_text[k].2,
            format!("{} (from static equilibrium)", coord_text[k].0),
        ),
        Output::Rate(k) => (
            format!("rates.{}", dof::NAMES[k]),
            if coord_text[k].1 == "rad" {
                "rad/s"
            } else {
                "m/s"
            },
            None,
            format!("Rate of the {}", coord_text[k].0),
        ),
        Output::Stroke(i) => (
            format!("suspension.stroke_{}", i + 1),
            "m",
            Some("mm"),
            format!(
                "Vertical secondary suspension stroke of bogie {}: carbody above the pivot minus bogie, extension positive",
                i + 1
            ),
        ),
        Output::StrokeRate(i) => (
            format!("suspension.stroke_rate_{}", i + 1),
            "m/s",
            None,
            format!(
                "Rate of suspension.stroke_{} (what a damper of bogie {} sees)",
                i + 1,
                i + 1
            ),
        ),
        Output::CarbodyVelocity(i) => (
            format!("carbody.vel_B{}", i + 1),
            "m/s",
            None,
            format!(
                "Vertical carbody velocity above bogie pivot B{} (skyhook control)",
                i + 1
            ),
        ),
    }
}

/// A unit of the table: name, SI base-unit exponents (kg, m, s, rad) and display units
/// (name, factor) with display = factor * value.
pub struct UnitDef {
    /// Unit name as used by variables.
    pub name: &'static str,
    /// Exponents of kg, m, s, rad.
    pub exponents: [i32; 4],
    /// Display units.
    pub display: &'static [(&'static str, f64)],
}

/// Every unit the table uses.
pub const UNITS: [UnitDef; 14] = [
    UnitDef {
        name: "1",
        exponents: [0, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m",
        exponents: [0, 1, 0, 0],
        display: &[("mm", 1000.0)],
    },
    UnitDef {
        name: "m/s",
        exponents: [0, 1, -1, 0],
        display: &[("km/h", 3.6)],
    },
    UnitDef {
        name: "m/s2",
        exponents: [0, 1, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "rad",
        exponents: [0, 0, 0, 1],
        display: &[("deg", 57.295_779_513_082_32)],
    },
    UnitDef {
        name: "rad/s",
        exponents: [0, 0, -1, 1],
        display: &[],
    },
    UnitDef {
        name: "kg",
        exponents: [1, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        exponents: [1, 2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "N",
        exponents: [1, 1, -2, 0],
        display: &[("kN", 1e-3)],
    },
    UnitDef {
        name: "N/m",
        exponents: [1, 0, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "N.s/m",
        exponents: [1, 0, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m/rad",
        exponents: [1, 2, -2, -1],
        display: &[],
    },
    UnitDef {
        name: "N.m.s/rad",
        exponents: [1, 2, -1, -1],
        display: &[],
    },
    UnitDef {
        name: "N.m2",
        exponents: [1, 3, -2, 0],
        display: &[],
    },
];

/// Logging categories declared in the model description, with descriptions.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Rejected calls and values, with the reason (on unless switched off)",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logCalls",
        "Every FMI function call, for debugging a master",
    ),
];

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
        for v in &t {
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
