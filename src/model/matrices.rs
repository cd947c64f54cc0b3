//! Assembly of M, C, K, P, R from the spec's table of spring-damper deflections.
//!
//! Each element is one row of the table: a coefficient pair and a deflection that is
//! linear in the coordinates p (and, for the primary springs, in one axle's input).
//! K = sum k g g^T and C = sum c g g^T, so both are symmetric by construction and the
//! reaction on *both* connected bodies is never forgotten.

use nalgebra::{SMatrix, SVector};

use crate::error::Error;
use crate::model::bending::BendingMode;
use crate::model::params::VehicleParams;

/// Number of generalised coordinates.
pub const N_DOF: usize = 7;
/// Number of track inputs (one per axle).
pub const N_AXLES: usize = 4;

/// Vector over the coordinates p = [z_c, th_c, T_c, z_b1, th_b1, z_b2, th_b2].
pub type DofVector = SVector<f64, N_DOF>;
/// 7 x 7 real matrix.
pub type DofMatrix = SMatrix<f64, N_DOF, N_DOF>;
/// 7 x 4 input matrix (columns: axles 1..4).
pub type InputMatrix = SMatrix<f64, N_DOF, N_AXLES>;

/// Index of each coordinate in p.
pub mod dof {
    /// Carbody bounce \[m\].
    pub const Z_C: usize = 0;
    /// Carbody pitch, nose up \[rad\].
    pub const TH_C: usize = 1;
    /// Bending modal coordinate \[m\].
    pub const T_C: usize = 2;
    /// Bounce of bogie i (0: front, 1: rear) \[m\].
    pub const fn z_b(bogie: usize) -> usize {
        3 + 2 * bogie
    }
    /// Pitch of bogie i (0: front, 1: rear) \[rad\].
    pub const fn th_b(bogie: usize) -> usize {
        4 + 2 * bogie
    }
    /// Display names, in the order of p.
    pub const NAMES: [&str; 7] = ["z_c", "th_c", "T_c", "z_b1", "th_b1", "z_b2", "th_b2"];
}

/// What an element is; the study and the FMU pick elements by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// Vertical secondary spring-damper pair of a bogie (0: front, 1: rear).
    SecondaryVertical(usize),
    /// Longitudinal secondary link (acts on pitch through its heights).
    SecondaryLongitudinal(usize),
    /// Rotational secondary element between carbody section and bogie.
    SecondaryRotational(usize),
    /// Vertical primary suspension at an axle (0..4, 0 leading).
    Primary(usize),
    /// The carbody's own bending stiffness and damping.
    CarbodyBending,
}

/// One spring-damper pair: deflection d = g . p - (eta_axle if primary).
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Which row of the table this is.
    pub kind: ElementKind,
    /// Spring coefficient (both sides of the vehicle together).
    pub stiffness: f64,
    /// Damper coefficient (both sides together).
    pub damping: f64,
    /// Deflection per unit coordinate.
    pub deflection: DofVector,
}

impl Element {
    /// The axle whose irregularity enters this element's deflection, if any.
    pub fn axle(&self) -> Option<usize> {
        match self.kind {
            ElementKind::Primary(j) => Some(j),
            _ => None,
        }
    }
}

/// The structural matrices of M p'' + C p' + K p = P eta' + R eta.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Mass matrix (diagonal).
    pub mass: DofMatrix,
    /// Damping matrix.
    pub damping: DofMatrix,
    /// Stiffness matrix.
    pub stiffness: DofMatrix,
    /// Track input through the primary dampers (multiplies eta').
    pub input_damping: InputMatrix,
    /// Track input through the primary springs (multiplies eta).
    pub input_stiffness: InputMatrix,
}

/// The assembled model of one coach, independent of the secondary vertical damping,
/// which is supplied per bogie when the matrices are built.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// The (validated) parameters.
    pub params: VehicleParams,
    /// The carbody bending mode.
    pub mode: BendingMode,
    /// The spring-damper table; the secondary vertical dampers have `damping = 0` here.
    pub elements: Vec<Element>,
}

fn unit(i: usize) -> DofVector {
    let mut v = DofVector::zeros();
    v[i] = 1.0;
    v
}

impl Vehicle {
    /// Validates the parameters and builds the element table.
    pub fn new(params: &VehicleParams) -> Result<Self, Error> {
        params.validate()?;
        let p = params;
        let mode = BendingMode::new(p);
        let (ac, ab) = (p.half_pivot_spacing_m(), p.half_wheelbase_m());
        let (eps, lambda) = (mode.eps, mode.lambda_per_m);
        let (hc, hb) = (p.carbody_axis_height_m, p.link_height_m);
        let mut elements = Vec::with_capacity(11);
        for bogie in 0..2 {
            // s1 = +1 for the front bogie, s2 = -1 for the rear one
            let s = if bogie == 0 { 1.0 } else { -1.0 };
            let (zb, thb) = (unit(dof::z_b(bogie)), unit(dof::th_b(bogie)));
            // w(l_i) - z_bi
            let vertical = unit(dof::Z_C) + s * ac * unit(dof::TH_C) + eps * unit(dof::T_C) - zb;
            // phi(l_i) = th_c - s_i lambda T_c, the nose-up rotation of the section
            let section_rotation = unit(dof::TH_C) - s * lambda * unit(dof::T_C);
            elements.push(Element {
                kind: ElementKind::SecondaryVertical(bogie),
                stiffness: 2.0 * p.secondary_vertical_stiffness_n_per_m,
                damping: 0.0,
                deflection: vertical,
            });
            elements.push(Element {
                kind: ElementKind::SecondaryLongitudinal(bogie),
                stiffness: 2.0 * p.secondary_longitudinal_stiffness_n_per_m,
                damping: 2.0 * p.secondary_longitudinal_damping_n_s_per_m,
                deflection: hc * section_rotation + hb * thb,
            });
            elements.push(Element {
                kind: ElementKind::SecondaryRotational(bogie),
                stiffness: 2.0 * p.secondary_rotational_stiffness_n_m_per_rad,
                damping: 2.0 * p.secondary_rotational_damping_n_m_s_per_rad,
                deflection: section_rotation - thb,
            });
            for (axle_in_bogie, sign) in [(0, 1.0), (1, -1.0)] {
                elements.push(Element {
                    kind: ElementKind::Primary(2 * bogie + axle_in_bogie),
                    stiffness: 2.0 * p.primary_vertical_stiffness_n_per_m,
                    damping: 2.0 * p.primary_vertical_damping_n_s_per_m,
                    deflection: zb + sign * ab * thb,
                });
            }
        }
        elements.push(Element {
            kind: ElementKind::CarbodyBending,
            stiffness: p.bending_modal_stiffness_n_per_m,
            damping: p.bending_modal_damping_n_s_per_m,
            deflection: unit(dof::T_C),
        });
        Ok(Self {
            params: p.clone(),
            mode,
            elements,
        })
    }

    /// Deflection vector of the vertical secondary suspension of `bogie`:
    /// stroke = g . p (positive when the carbody rises relative to the bogie). It is also
    /// the generalised-force direction of an active force lifting the carbody there.
    pub fn secondary_stroke(&self, bogie: usize) -> DofVector {
        self.elements
            .iter()
            .find(|e| e.kind == ElementKind::SecondaryVertical(bogie))
            .expect("every vehicle has both secondary vertical elements")
            .deflection
    }

    /// M = diag(m_c, J_c, m_mc, m_b, J_b, m_b, J_b).
    pub fn mass_matrix(&self) -> DofMatrix {
        let p = &self.params;
        DofMatrix::from_diagonal(&DofVector::from([
            p.carbody_mass_kg,
            p.carbody_pitch_inertia_kg_m2,
            p.bending_modal_mass_kg,
            p.bogie_mass_kg,
            p.bogie_pitch_inertia_kg_m2,
            p.bogie_mass_kg,
            p.bogie_pitch_inertia_kg_m2,
        ]))
    }

    /// All matrices with secondary vertical damping `c_zc` per side on each bogie
    /// ([front, rear], N s/m): the study uses equal values, a semi-active controller
    /// scales them separately.
    pub fn matrices(&self, secondary_damping_n_s_per_m: [f64; 2]) -> Matrices {
        let mut stiffness = DofMatrix::zeros();
        let mut damping = DofMatrix::zeros();
        let mut input_damping = InputMatrix::zeros();
        let mut input_stiffness = InputMatrix::zeros();
        for e in &self.elements {
            let c = match e.kind {
                ElementKind::SecondaryVertical(bogie) => 2.0 * secondary_damping_n_s_per_m[bogie],
                _ => e.damping,
            };
            let g = &e.deflection;
            stiffness += e.stiffness * g * g.transpose();
            damping += c * g * g.transpose();
            if let Some(j) = e.axle() {
                // d_j = g . p - eta_j: the spring pushes the body with k (eta_j - g . p)
                input_stiffness.set_column(j, &(e.stiffness * g));
                input_damping.set_column(j, &(c * g));
            }
        }
        Matrices {
            mass: self.mass_matrix(),
            damping,
            stiffness,
            input_damping,
            input_stiffness,
        }
    }

    /// Matrices for a secondary damping ratio zeta_c applied to both bogies.
    pub fn matrices_for_zeta(&self, zeta_c: f64) -> Matrices {
        let c = self.params.secondary_damping_from_zeta(zeta_c);
        self.matrices([c, c])
    }
}
