//! The heights under the axles in continuous time, from the distance state and the
//! inputs, with their partial derivatives (for the exact Jacobians).

use super::super::Coach;
use crate::error::Error;
use crate::model::matrices::N_AXLES;
use crate::track::{ProfileDelay, TrackSource};

/// How the four axle heights change with the distance state and with the leading input.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct AxlePartials {
    /// d eta_j / d s (the rail's slope under each axle) \[m/m\].
    pub per_distance: [f64; N_AXLES],
    /// d eta_j / d `track.eta` (profile source only).
    pub per_leading: [f64; N_AXLES],
}

/// The profile source's heights: the leading axle the input as set, the trailing ones
/// the recorded profile at their distances `at`, and between the newest record and the
/// leading axle the line towards the current input.
fn profile_heights(
    delay: &ProfileDelay,
    at: &[f64; N_AXLES],
    leading_m: f64,
    heights: &mut [f64; N_AXLES],
    partials: &mut AxlePartials,
) -> Result<(), Error> {
    heights[0] = leading_m;
    partials.per_leading[0] = 1.0;
    for j in 1..N_AXLES {
        match delay.newest_point() {
            // nothing recorded yet: the trailing axles hold the leading value
            None => {
                heights[j] = leading_m;
                partials.per_leading[j] = 1.0;
            }
            Some((newest_m, newest_h)) if at[j] > newest_m => {
                // eta = h_n + (a / b) (eta_lead - h_n), a = x_j - s_n < b = x_1 - s_n
                let (a, b) = (at[j] - newest_m, at[0] - newest_m);
                let f = a / b;
                heights[j] = newest_h + f * (leading_m - newest_h);
                partials.per_leading[j] = f;
                partials.per_distance[j] = (leading_m - newest_h) * (b - a) / (b * b);
            }
            Some(_) => {
                let (h, slope) = delay.height_and_slope_at(at[j])?;
                heights[j] = h;
                partials.per_distance[j] = slope;
            }
        }
    }
    Ok(())
}

impl Coach {
    /// Puts the heights under the axles at the current distance on the simulator's
    /// inputs (rates zero), with their partials; computed once per distance and input.
    pub(super) fn continuous_heights(&mut self) -> Result<(), Error> {
        let s = self.drive.distance_m();
        let at = self.drive.axles().axle_distances_m(s);
        let part = self.continuous.as_mut().expect("a continuous coach");
        if part.heights_for == Some(s.to_bits()) {
            return Ok(());
        }
        let mut heights = self.axle_heights_m;
        let mut partials = AxlePartials::default();
        match self.drive.source_mut() {
            TrackSource::Axles => {}
            TrackSource::Profile(delay) => {
                profile_heights(delay, &at, self.leading.value, &mut heights, &mut partials)?
            }
            TrackSource::Harmonic(rail) => {
                for j in 0..N_AXLES {
                    (heights[j], partials.per_distance[j]) = rail.height_and_slope_at(at[j]);
                }
            }
            TrackSource::Random(rail) => {
                // the leading axle first: it is the furthest ahead
                for j in 0..N_AXLES {
                    (heights[j], partials.per_distance[j]) =
                        part.rewind.height_and_slope_at(rail, at[j])?;
                }
            }
        }
        for (j, h) in heights.iter().enumerate() {
            self.sim.set_linear_input(j, *h);
            self.sim.set_linear_rate(j, 0.0);
        }
        part.partials = partials;
        part.heights_for = Some(s.to_bits());
        part.outputs = None;
        Ok(())
    }

    /// The partials of the axle heights at the current point (after
    /// [`Self::continuous_heights`]).
    pub(super) fn axle_partials(&self) -> AxlePartials {
        self.continuous
            .as_ref()
            .map(|p| p.partials)
            .unwrap_or_default()
    }
}
