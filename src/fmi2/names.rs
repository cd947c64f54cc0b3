//! The descriptive data of the variable table: structured names, units and
//! descriptions of the vehicle parameters and the outputs, the unit definitions and the
//! log categories. [`super::variables::table`] puts them together.

use crate::model::matrices::dof;
use crate::model::points::Point;
use crate::sim::Output;

/// Name, unit and description of each vehicle parameter, in `named_values()` order:
/// (parameter-file key, structured name, unit, description).
#[rustfmt::skip]
pub(super) const VEHICLE: [(&str, &str, &str, &str); 22] = [
    ("carbody_mass_kg", "carbody.mass", "kg", "m_c, carbody mass"),
    ("carbody_pitch_inertia_kg_m2", "carbody.pitch_inertia", "kg.m2", "J_c, carbody pitch inertia about its centre"),
    ("carbody_length_m", "carbody.length", "m", "L_c, carbody length"),
    ("carbody_bending_stiffness_n_m2", "carbody.bending_stiffness", "N.m2", "EI, vertical bending stiffness of the carbody beam"),
    ("bending_modal_mass_kg", "carbody.bending.modal_mass", "kg", "m_mc, modal mass of the first vertical bending mode"),
    ("bending_modal_stiffness_n_per_m", "carbody.bending.modal_stiffness", "N/m", "k_mc, modal stiffness of the first vertical bending mode"),
    ("bending_modal_damping_n_s_per_m", "carbody.bending.modal_damping", "N.s/m", "c_mc, modal damping of the first vertical bending mode"),
    ("bogie_mass_kg", "bogie.mass", "kg", "m_b, suspended mass of one bogie"),
    ("bogie_pitch_inertia_kg_m2", "bogie.pitch_inertia", "kg.m2", "J_b, pitch inertia of one bogie"),
    ("bogie_pivot_spacing_m", "geometry.pivot_spacing", "m", "2 a_c, distance between the bogie pivots (= rear_support - front_support)"),
    ("bogie_wheelbase_m", "geometry.wheelbase", "m", "2 a_b, bogie wheelbase (shorter than the pivot spacing)"),
    ("front_support_m", "geometry.front_support", "m", "l1, front support point from the carbody's front end"),
    ("rear_support_m", "geometry.rear_support", "m", "l2, rear support point from the carbody's front end (= length - front_support)"),
    ("carbody_axis_height_m", "geometry.carbody_axis_height", "m", "h_c, carbody neutral axis above the longitudinal link"),
    ("link_height_m", "geometry.link_height", "m", "h_b, longitudinal link above the bogie centre"),
    ("secondary_vertical_stiffness_n_per_m", "suspension.secondary.vertical_stiffness", "N/m", "k_zc, vertical secondary stiffness per side"),
    ("secondary_longitudinal_stiffness_n_per_m", "suspension.secondary.longitudinal_stiffness", "N/m", "k_xc, longitudinal secondary stiffness per side"),
    ("secondary_longitudinal_damping_n_s_per_m", "suspension.secondary.longitudinal_damping", "N.s/m", "c_xc, longitudinal secondary damping per side"),
    ("secondary_rotational_stiffness_n_m_per_rad", "suspension.secondary.rotational_stiffness", "N.m/rad", "k_thc, rotational secondary stiffness per side"),
    ("secondary_rotational_damping_n_m_s_per_rad", "suspension.secondary.rotational_damping", "N.m.s/rad", "c_thc, rotational secondary damping per side"),
    ("primary_vertical_stiffness_n_per_m", "suspension.primary.vertical_stiffness", "N/m", "k_zb, vertical primary stiffness per side"),
    ("primary_vertical_damping_n_s_per_m", "suspension.primary.vertical_damping", "N.s/m", "c_zb, vertical primary damping per side"),
];

/// Name, unit, display unit and description of an output.
pub(super) fn describe_output(o: Output) -> (String, &'static str, Option<&'static str>, String) {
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
pub const UNITS: [UnitDef; 15] = [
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
