//! The track and comfort side of [`Model`]: the track parameters, the Integer
//! variables, the track and comfort outputs and their derivatives.

use super::{Model, State};
use crate::error::Error;
use crate::fmi2::FmiError;
use crate::fmi2::track_vars::{
    DEFAULT_AMPLITUDE_M, DEFAULT_SEED, DEFAULT_WAVELENGTH_M, seed_range, source_range,
};
use crate::fmi2::variables::{Binding, Causality, ComfortOutput, VarType, Variability};
use crate::model::params::VehicleParams;
use crate::ride::RideDrive;
use crate::track::psd::{A_LOW_QUALITY, OMEGA_C_RAD_PER_M, OMEGA_R_RAD_PER_M};
use crate::track::{AxleOffsets, TrackSource, TrackSourceKind, TrackSpectrum};

/// The parameters of the track source (plain data, saved with the FMU state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParams {
    /// Which source feeds the axles.
    pub source: TrackSourceKind,
    /// Harmonic amplitude \[m\].
    pub amplitude_m: f64,
    /// Harmonic wavelength \[m\].
    pub wavelength_m: f64,
    /// Roughness A of the random rail [rad m].
    pub roughness_rad_m: f64,
    /// Seed of the random rail.
    pub seed: i32,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            source: TrackSourceKind::Axles,
            amplitude_m: DEFAULT_AMPLITUDE_M,
            wavelength_m: DEFAULT_WAVELENGTH_M,
            roughness_rad_m: A_LOW_QUALITY,
            seed: DEFAULT_SEED,
        }
    }
}

impl TrackParams {
    /// A fresh drive (distance 0, no statistics) for the coach of `params`.
    pub fn drive(&self, params: &VehicleParams) -> Result<RideDrive, Error> {
        let axles = AxleOffsets::from_params(params);
        let source = match self.source {
            TrackSourceKind::Axles => TrackSource::Axles,
            TrackSourceKind::Profile => TrackSource::profile(&axles),
            TrackSourceKind::Harmonic => {
                TrackSource::harmonic(self.amplitude_m, self.wavelength_m)?
            }
            TrackSourceKind::Random => TrackSource::random(
                TrackSpectrum {
                    roughness_rad_m: self.roughness_rad_m,
                    omega_c_rad_per_m: OMEGA_C_RAD_PER_M,
                    omega_r_rad_per_m: OMEGA_R_RAD_PER_M,
                },
                self.seed as u64,
                &axles,
            )?,
        };
        Ok(RideDrive::new(axles, source))
    }

    /// The enumeration value of `track.source` (1-based).
    pub fn source_value(&self) -> i32 {
        TrackSourceKind::ALL
            .iter()
            .position(|k| *k == self.source)
            .expect("listed") as i32
            + 1
    }
}

impl Model {
    /// Stores a track parameter or `track.eta` (already checked).
    pub(super) fn set_track_real(&mut self, binding: Binding, v: f64) {
        match binding {
            Binding::TrackEta => {
                self.leading = (v, 0.0);
                if self.track.source == TrackSourceKind::Profile {
                    self.sim.set_linear_input(0, v);
                    self.sim.set_linear_rate(0, 0.0);
                }
                return;
            }
            Binding::HarmonicAmplitude => self.track.amplitude_m = v,
            Binding::HarmonicWavelength => self.track.wavelength_m = v,
            Binding::Roughness => self.track.roughness_rad_m = v,
            other => unreachable!("not a Real track variable: {other:?}"),
        }
        self.drive_stale = true;
    }

    /// The value of a track parameter, `track.eta` or a track or comfort output.
    pub(super) fn track_real(&self, binding: Binding) -> Result<f64, FmiError> {
        Ok(match binding {
            Binding::TrackEta => self.leading.0,
            Binding::HarmonicAmplitude => self.track.amplitude_m,
            Binding::HarmonicWavelength => self.track.wavelength_m,
            Binding::Roughness => self.track.roughness_rad_m,
            Binding::Distance => self.drive.distance_m(),
            Binding::AppliedHeight(j) => self.sim.inputs().linear[j],
            Binding::Comfort(what, point) => match self.drive.comfort_at(point) {
                None => 0.0,
                Some(s) => match what {
                    ComfortOutput::Rms5 => s.rms5(),
                    ComfortOutput::NMv => s.n_mv(),
                    ComfortOutput::NGauss => s.n_gauss(),
                },
            },
            other => unreachable!("not a Real track variable: {other:?}"),
        })
    }

    /// d/dt of a track or comfort output: the distance moves at the speed, the applied
    /// heights at the rates of the current ramp; the comfort statistics are discrete
    /// (they change only at communication points), so 0.
    pub(super) fn track_output_derivative(&self, binding: Binding) -> f64 {
        match binding {
            Binding::Distance => self.speed_m_per_s,
            Binding::AppliedHeight(j) => self.sim.linear_rates()[j],
            _ => 0.0,
        }
    }

    /// d unknown / d known for a track or comfort output: only the applied heights
    /// follow an input directly (eta_j with `axles`, track.eta at axle 1 with
    /// `profile`).
    pub(super) fn track_partial(unknown: Binding, known: Binding, source: TrackSourceKind) -> f64 {
        match (unknown, known, source) {
            (Binding::AppliedHeight(j), Binding::Linear(k), TrackSourceKind::Axles) if j == k => {
                1.0
            }
            (Binding::AppliedHeight(0), Binding::TrackEta, TrackSourceKind::Profile) => 1.0,
            _ => 0.0,
        }
    }

    /// Rebuilds the drive if its parameters changed and puts the axle inputs of the
    /// current source on the simulator (initialization mode, before settling).
    pub(super) fn place_on_track(&mut self) -> Result<(), FmiError> {
        if self.drive_stale {
            self.drive = self.track.drive(&self.params)?;
            self.drive_stale = false;
        }
        match self.track.source {
            TrackSourceKind::Axles => {
                for (j, v) in self.external_eta.iter().enumerate() {
                    self.sim.set_linear_input(j, *v);
                }
            }
            _ => {
                for j in 0..4 {
                    self.sim.set_linear_rate(j, 0.0);
                }
                self.drive.place(&mut self.sim, self.leading.0)?;
            }
        }
        Ok(())
    }

    /// fmi2SetInteger: `track.source` (1..4) and `track.seed`; fixed parameters, so only
    /// before fmi2ExitInitializationMode. All values are checked before any is stored.
    pub fn set_integer(
        &mut self,
        state: State,
        vrs: &[u32],
        values: &[i32],
    ) -> Result<(), FmiError> {
        Self::no_duplicates(vrs)?;
        let before_init = matches!(state, State::Instantiated | State::InitializationMode);
        for (vr, v) in vrs.iter().zip(values) {
            let var = self.variable(*vr)?;
            let name = &var.name;
            if var.var_type == VarType::Real {
                return Err(FmiError(format!(
                    "{name} (value reference {vr}) is a Real variable: set it with fmi2SetReal"
                )));
            }
            if var.variability == Variability::Fixed && !before_init {
                return Err(FmiError(format!(
                    "{name} (value reference {vr}) is a fixed parameter: it can only be set \
                     before fmi2ExitInitializationMode"
                )));
            }
            let range = if var.binding == Binding::Seed {
                seed_range()
            } else {
                source_range()
            };
            Error::check(name, f64::from(*v), range)?;
        }
        for (vr, v) in vrs.iter().zip(values) {
            match self.table[*vr as usize].binding {
                Binding::Seed => self.track.seed = *v,
                Binding::TrackSource => {
                    self.track.source = TrackSourceKind::ALL[(*v - 1) as usize];
                }
                other => unreachable!("not an Integer variable: {other:?}"),
            }
            self.drive_stale = true;
            self.settled = false;
        }
        Ok(())
    }

    /// fmi2GetInteger.
    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let var = self.variable(*vr)?;
            *o = match var.binding {
                Binding::Seed => self.track.seed,
                Binding::TrackSource => self.track.source_value(),
                _ => {
                    return Err(FmiError(format!(
                        "{} (value reference {vr}) is a Real variable: read it with fmi2GetReal",
                        var.name
                    )));
                }
            };
        }
        debug_assert!(
            self.table
                .iter()
                .all(|v| v.causality != Causality::Output || v.var_type == VarType::Real)
        );
        Ok(())
    }
}
