//! Vehicle parameters: the spec's defaults, JSON round trip and validation.
//!
//! Every field is SI and carries its unit in its name, so a JSON parameter file reads
//! without a manual. Suspension values are *per side* as in the spec (a bogie has two
//! secondary springs, an axle two primary springs).

use serde::{Deserialize, Serialize};

use crate::error::{Error, Range};

/// Physical parameters of the coach (spec section 3).
///
/// The secondary vertical damping is not a field: the study sets it from the damping
/// ratio `zeta_c` (see [`VehicleParams::secondary_damping_from_zeta`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleParams {
    /// m_c, carbody mass.
    pub carbody_mass_kg: f64,
    /// J_c, carbody pitch inertia about its centre.
    pub carbody_pitch_inertia_kg_m2: f64,
    /// L_c, carbody length.
    pub carbody_length_m: f64,
    /// EI, vertical bending stiffness of the carbody beam.
    pub carbody_bending_stiffness_n_m2: f64,
    /// m_mc, modal mass of the first vertical bending mode.
    pub bending_modal_mass_kg: f64,
    /// k_mc, modal stiffness of the first vertical bending mode.
    pub bending_modal_stiffness_n_per_m: f64,
    /// c_mc, modal damping of the first vertical bending mode.
    pub bending_modal_damping_n_s_per_m: f64,
    /// m_b, suspended mass of one bogie.
    pub bogie_mass_kg: f64,
    /// J_b, pitch inertia of one bogie.
    pub bogie_pitch_inertia_kg_m2: f64,
    /// 2 a_c, distance between the two bogie pivots.
    pub bogie_pivot_spacing_m: f64,
    /// 2 a_b, bogie wheelbase.
    pub bogie_wheelbase_m: f64,
    /// l1, front support point measured from the carbody's front end.
    pub front_support_m: f64,
    /// l2, rear support point measured from the carbody's front end.
    pub rear_support_m: f64,
    /// h_c, carbody neutral axis above the longitudinal link.
    pub carbody_axis_height_m: f64,
    /// h_b, longitudinal link above the bogie centre.
    pub link_height_m: f64,
    /// k_zc, vertical secondary stiffness per side.
    pub secondary_vertical_stiffness_n_per_m: f64,
    /// k_xc, longitudinal secondary stiffness per side.
    pub secondary_longitudinal_stiffness_n_per_m: f64,
    /// c_xc, longitudinal secondary damping per side.
    pub secondary_longitudinal_damping_n_s_per_m: f64,
    /// k_thc, rotational secondary stiffness per side.
    pub secondary_rotational_stiffness_n_m_per_rad: f64,
    /// c_thc, rotational secondary damping per side.
    pub secondary_rotational_damping_n_m_s_per_rad: f64,
    /// k_zb, vertical primary stiffness per side.
    pub primary_vertical_stiffness_n_per_m: f64,
    /// c_zb, vertical primary damping per side.
    pub primary_vertical_damping_n_s_per_m: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            carbody_mass_kg: 34.0e3,
            carbody_pitch_inertia_kg_m2: 1.96e6,
            carbody_length_m: 26.0,
            carbody_bending_stiffness_n_m2: 3.02e9,
            bending_modal_mass_kg: 35.2e3,
            bending_modal_stiffness_n_per_m: 89.0e6,
            bending_modal_damping_n_s_per_m: 53.1e3,
            bogie_mass_kg: 3.20e3,
            bogie_pitch_inertia_kg_m2: 2.05e3,
            bogie_pivot_spacing_m: 19.0,
            bogie_wheelbase_m: 2.56,
            front_support_m: 3.5,
            rear_support_m: 22.5,
            carbody_axis_height_m: 1.30,
            link_height_m: 0.20,
            secondary_vertical_stiffness_n_per_m: 0.60e6,
            secondary_longitudinal_stiffness_n_per_m: 2.00e6,
            secondary_longitudinal_damping_n_s_per_m: 25.0e3,
            secondary_rotational_stiffness_n_m_per_rad: 128.0e3,
            secondary_rotational_damping_n_m_s_per_rad: 1.0e3,
            primary_vertical_stiffness_n_per_m: 1.10e6,
            primary_vertical_damping_n_s_per_m: 13.05e3,
        }
    }
}

/// Relative tolerance for the geometric consistency checks (support points against
/// length and pivot spacing): parameter files are typed by hand with a few digits.
const GEOMETRY_TOLERANCE: f64 = 1e-9;

impl VehicleParams {
    /// a_c, half the bogie pivot spacing.
    pub fn half_pivot_spacing_m(&self) -> f64 {
        0.5 * self.bogie_pivot_spacing_m
    }

    /// a_b, half the bogie wheelbase.
    pub fn half_wheelbase_m(&self) -> f64 {
        0.5 * self.bogie_wheelbase_m
    }

    /// c_zc per side for a secondary damping ratio:
    /// zeta_c = 4 c_zc / (2 sqrt(4 k_zc m_c))  =>  c_zc = zeta_c sqrt(k_zc m_c).
    pub fn secondary_damping_from_zeta(&self, zeta_c: f64) -> f64 {
        zeta_c * (self.secondary_vertical_stiffness_n_per_m * self.carbody_mass_kg).sqrt()
    }

    /// Inverse of [`Self::secondary_damping_from_zeta`].
    pub fn zeta_from_secondary_damping(&self, damping_n_s_per_m: f64) -> f64 {
        damping_n_s_per_m
            / (self.secondary_vertical_stiffness_n_per_m * self.carbody_mass_kg).sqrt()
    }

    /// Longitudinal positions of the four axles from the carbody's front end,
    /// axle 1 leading.
    pub fn axle_positions_m(&self) -> [f64; 4] {
        let ab = self.half_wheelbase_m();
        [
            self.front_support_m - ab,
            self.front_support_m + ab,
            self.rear_support_m - ab,
            self.rear_support_m + ab,
        ]
    }

    /// Every named parameter with its value, in declaration order: validation and
    /// the FMU variable table walk this one list.
    pub fn named_values(&self) -> [(&'static str, f64); 22] {
        [
            ("carbody_mass_kg", self.carbody_mass_kg),
            (
                "carbody_pitch_inertia_kg_m2",
                self.carbody_pitch_inertia_kg_m2,
            ),
            ("carbody_length_m", self.carbody_length_m),
            (
                "carbody_bending_stiffness_n_m2",
                self.carbody_bending_stiffness_n_m2,
            ),
            ("bending_modal_mass_kg", self.bending_modal_mass_kg),
            (
                "bending_modal_stiffness_n_per_m",
                self.bending_modal_stiffness_n_per_m,
            ),
            (
                "bending_modal_damping_n_s_per_m",
                self.bending_modal_damping_n_s_per_m,
            ),
            ("bogie_mass_kg", self.bogie_mass_kg),
            ("bogie_pitch_inertia_kg_m2", self.bogie_pitch_inertia_kg_m2),
            ("bogie_pivot_spacing_m", self.bogie_pivot_spacing_m),
            ("bogie_wheelbase_m", self.bogie_wheelbase_m),
            ("front_support_m", self.front_support_m),
            ("rear_support_m", self.rear_support_m),
            ("carbody_axis_height_m", self.carbody_axis_height_m),
            ("link_height_m", self.link_height_m),
            (
                "secondary_vertical_stiffness_n_per_m",
                self.secondary_vertical_stiffness_n_per_m,
            ),
            (
                "secondary_longitudinal_stiffness_n_per_m",
                self.secondary_longitudinal_stiffness_n_per_m,
            ),
            (
                "secondary_longitudinal_damping_n_s_per_m",
                self.secondary_longitudinal_damping_n_s_per_m,
            ),
            (
                "secondary_rotational_stiffness_n_m_per_rad",
                self.secondary_rotational_stiffness_n_m_per_rad,
            ),
            (
                "secondary_rotational_damping_n_m_s_per_rad",
                self.secondary_rotational_damping_n_m_s_per_rad,
            ),
            (
                "primary_vertical_stiffness_n_per_m",
                self.primary_vertical_stiffness_n_per_m,
            ),
            (
                "primary_vertical_damping_n_s_per_m",
                self.primary_vertical_damping_n_s_per_m,
            ),
        ]
    }

    /// Mutable access by name, for the FMU's parameter setters.
    pub fn value_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "carbody_mass_kg" => &mut self.carbody_mass_kg,
            "carbody_pitch_inertia_kg_m2" => &mut self.carbody_pitch_inertia_kg_m2,
            "carbody_length_m" => &mut self.carbody_length_m,
            "carbody_bending_stiffness_n_m2" => &mut self.carbody_bending_stiffness_n_m2,
            "bending_modal_mass_kg" => &mut self.bending_modal_mass_kg,
            "bending_modal_stiffness_n_per_m" => &mut self.bending_modal_stiffness_n_per_m,
            "bending_modal_damping_n_s_per_m" => &mut self.bending_modal_damping_n_s_per_m,
            "bogie_mass_kg" => &mut self.bogie_mass_kg,
            "bogie_pitch_inertia_kg_m2" => &mut self.bogie_pitch_inertia_kg_m2,
            "bogie_pivot_spacing_m" => &mut self.bogie_pivot_spacing_m,
            "bogie_wheelbase_m" => &mut self.bogie_wheelbase_m,
            "front_support_m" => &mut self.front_support_m,
            "rear_support_m" => &mut self.rear_support_m,
            "carbody_axis_height_m" => &mut self.carbody_axis_height_m,
            "link_height_m" => &mut self.link_height_m,
            "secondary_vertical_stiffness_n_per_m" => {
                &mut self.secondary_vertical_stiffness_n_per_m
            }
            "secondary_longitudinal_stiffness_n_per_m" => {
                &mut self.secondary_longitudinal_stiffness_n_per_m
            }
            "secondary_longitudinal_damping_n_s_per_m" => {
                &mut self.secondary_longitudinal_damping_n_s_per_m
            }
            "secondary_rotational_stiffness_n_m_per_rad" => {
                &mut self.secondary_rotational_stiffness_n_m_per_rad
            }
            "secondary_rotational_damping_n_m_s_per_rad" => {
                &mut self.secondary_rotational_damping_n_m_s_per_rad
            }
            "primary_vertical_stiffness_n_per_m" => &mut self.primary_vertical_stiffness_n_per_m,
            "primary_vertical_damping_n_s_per_m" => &mut self.primary_vertical_damping_n_s_per_m,
            _ => return None,
        })
    }

    /// The range a single parameter must lie in, whatever the others are.
    pub fn allowed_range(name: &str) -> Range {
        let damping = name.contains("damping");
        let height = name.ends_with("height_m");
        if damping || height {
            Range::non_negative()
        } else {
            Range::positive()
        }
    }

    /// Checks every parameter on its own, then the geometry as a whole. The first
    /// problem found is returned, naming the parameter, its value and what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, value) in self.named_values() {
            let range = Self::allowed_range(name);
            if !range.contains(value) {
                return Err(Error::parameter(name, value, range));
            }
        }
        let length = self.carbody_length_m;
        for (name, value) in [
            ("front_support_m", self.front_support_m),
            ("rear_support_m", self.rear_support_m),
        ] {
            let range =
                Range::open(0.0, length).describe("inside the carbody (0, carbody_length_m)");
            if !range.contains(value) {
                return Err(Error::parameter(name, value, range));
            }
        }
        let tol = GEOMETRY_TOLERANCE * length;
        let mirrored_rear = length - self.front_support_m;
        if (self.rear_support_m - mirrored_rear).abs() > tol {
            return Err(Error::parameter(
                "rear_support_m",
                self.rear_support_m,
                Range::exactly(mirrored_rear).describe(
                    "symmetric about the carbody middle: carbody_length_m - front_support_m",
                ),
            ));
        }
        let spacing = self.rear_support_m - self.front_support_m;
        if (self.bogie_pivot_spacing_m - spacing).abs() > tol {
            return Err(Error::parameter(
                "bogie_pivot_spacing_m",
                self.bogie_pivot_spacing_m,
                Range::exactly(spacing).describe("equal to rear_support_m - front_support_m"),
            ));
        }
        // Axles must not overlap the other bogie: the wheelbase has to be shorter than
        // the pivot spacing, or the "front" bogie's trailing axle would pass the rear one.
        let wheelbase = Range::open(0.0, self.bogie_pivot_spacing_m)
            .describe("positive and shorter than bogie_pivot_spacing_m");
        if !wheelbase.contains(self.bogie_wheelbase_m) {
            return Err(Error::parameter(
                "bogie_wheelbase_m",
                self.bogie_wheelbase_m,
                wheelbase,
            ));
        }
        Ok(())
    }

    /// Reads and validates a JSON parameter file. Missing fields take the defaults, so a
    /// file may hold only what differs from the reference coach; unknown fields are an
    /// error (a typo must not silently fall back to a default).
    ///
    /// ```
    /// use railride::VehicleParams;
    ///
    /// let heavier = VehicleParams::from_json(r#"{"carbody_mass_kg": 38000}"#)?;
    /// assert_eq!(heavier.carbody_mass_kg, 38000.0);
    /// assert_eq!(heavier.bogie_wheelbase_m, VehicleParams::default().bogie_wheelbase_m);
    ///
    /// let typo = VehicleParams::from_json(r#"{"carbody_mas_kg": 38000}"#).unwrap_err();
    /// assert!(typo.to_string().contains("carbody_mas_kg"), "{typo}");
    /// # Ok::<(), railride::Error>(())
    /// ```
    pub fn from_json(text: &str) -> Result<Self, Error> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| Error::ParameterFile(e.to_string()))?;
        let mut merged = serde_json::to_value(Self::default()).expect("defaults serialise");
        match (value, &mut merged) {
            (serde_json::Value::Object(given), serde_json::Value::Object(base)) => {
                for (key, v) in given {
                    if !base.contains_key(&key) {
                        return Err(Error::ParameterFile(format!("unknown parameter `{key}`")));
                    }
                    base.insert(key, v);
                }
            }
            _ => {
                return Err(Error::ParameterFile(
                    "expected a JSON object of parameter names and values".into(),
                ));
            }
        }
        let params: Self =
            serde_json::from_value(merged).map_err(|e| Error::ParameterFile(e.to_string()))?;
        params.validate()?;
        Ok(params)
    }

    /// Pretty JSON with every parameter, suitable for editing and reloading.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain f64 fields serialise")
    }
}
