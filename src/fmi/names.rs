//! The descriptive data of the variable table: units and descriptions of the
//! simulator's outputs, the unit definitions and the log categories (names, defaults
//! and ranges come from [`crate::coach::quantities`] and the vehicle parameters'
//! descriptions from [`crate::model::params::PARAMETERS`]).
//! [`super::variables::table`] puts them together.

use crate::model::points::Point;
use crate::sim::Output;

/// Unit, display unit and description of an output.
pub(super) fn describe_output(o: Output) -> (&'static str, Option<&'static str>, String) {
    let point_text = Point::location;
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
            "m/s2",
            None,
            format!("Vertical carbody acceleration {}", point_text(p)),
        ),
        Output::WeightedAcceleration(p) => (
            "m/s2",
            None,
            format!(
                "EN 12299 W_ab-weighted vertical acceleration {} (its rms over 5 s blocks gives N_MV)",
                point_text(p)
            ),
        ),
        Output::Coordinate(k) => (
            coord_text[k].1,
            coord_text[k].2,
            format!("{} (from static equilibrium)", coord_text[k].0),
        ),
        Output::Rate(k) => (
            if coord_text[k].1 == "rad" {
                "rad/s"
            } else {
                "m/s"
            },
            None,
            format!("Rate of the {}", coord_text[k].0),
        ),
        Output::Stroke(i) => (
            "m",
            Some("mm"),
            format!(
                "Vertical secondary suspension stroke of bogie {}: carbody above the pivot minus bogie, extension positive",
                i + 1
            ),
        ),
        Output::StrokeRate(i) => (
            "m/s",
            None,
            format!(
                "Rate of suspension.stroke_{} (what a damper of bogie {} sees)",
                i + 1,
                i + 1
            ),
        ),
        Output::CarbodyVelocity(i) => (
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
pub const UNITS: [UnitDef; 20] = [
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
    UnitDef {
        name: "rad.m",
        exponents: [0, 1, 0, 1],
        display: &[],
    },
    UnitDef {
        name: "N.s",
        exponents: [1, 1, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m.s",
        exponents: [1, 2, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m",
        exponents: [1, 2, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "m2/s3",
        exponents: [0, 2, -3, 0],
        display: &[],
    },
    UnitDef {
        name: "m2/s4",
        exponents: [0, 2, -4, 0],
        display: &[],
    },
];

/// Logging categories declared in the model description, with descriptions. The status
/// of a log line says what the host must do about it: fmi2Error for a refused call,
/// fmi2OK for everything that needs no action (calls, notes).
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logStatusError",
        "Rejected calls and values, with the reason (on unless switched off)",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logCalls",
        "Every FMI function call, for debugging a master",
    ),
    (
        "logInfo",
        "Notes that need no action, logged with status fmi2OK (for example that the \
         tolerance of fmi2SetupExperiment is not used: every step is exact)",
    ),
];

/// The position of the log category `name` in [`LOG_CATEGORIES`], or the error that
/// lists the declared ones.
pub fn category_index(name: &str) -> Result<usize, crate::fmi::FmiError> {
    LOG_CATEGORIES
        .iter()
        .position(|(n, _)| *n == name)
        .ok_or_else(|| {
            crate::fmi::FmiError(format!(
                "unknown log category `{name}`: this FMU declares {}",
                LOG_CATEGORIES.map(|(n, _)| n).join(", ")
            ))
        })
}

/// How the FMI 3.0 model description words what the shared descriptions say in FMI 2.0
/// terms (the FMI 2.0 model description keeps its words): each pair is (FMI 2.0 text,
/// FMI 3.0 text). FMI 3.0 has no input derivatives for Co-Simulation, so a ramped input
/// becomes a held one.
pub const FMI3_WORDING: [(&str, &str); 3] = [
    (
        "held over a step or ramped with its derivative (fmi2SetRealInputDerivatives)",
        "held over each communication step",
    ),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2OK", "fmi3OK"),
];

/// `text` in FMI 3.0 terms ([`FMI3_WORDING`]).
pub fn fmi3_wording(text: &str) -> String {
    FMI3_WORDING
        .iter()
        .fold(text.to_string(), |t, (from, to)| t.replace(from, to))
}
