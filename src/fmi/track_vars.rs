//! The variables of the track sources and the comfort statistics, appended to the
//! table after the simulator's outputs (so the value references of the earlier
//! variables did not move when they were added).

use super::variables::{Binding, Entry};
use crate::coach::{ComfortOutput, Input, IntegerParameter, Observable, Parameter};
use crate::model::parts::Axle;
use crate::model::points::Point;
use crate::track::psd::{A_HIGH_QUALITY, A_LOW_QUALITY};

/// Appends the track and comfort variables.
pub(super) fn push_track_and_comfort(entries: &mut Vec<Entry>) {
    let mut push = |binding, unit, display, description: String| {
        entries.push(Entry::new(binding, unit, display, description));
    };
    push(
        Binding::Integer(IntegerParameter::TrackSource),
        "",
        None,
        "Which source feeds the axles: axles = the four inputs track.eta_1..4; profile = \
         the input track.eta at the leading axle, delayed to axles 2-4 by distance; \
         harmonic = internal rail track.harmonic.amplitude cos(2 pi s / \
         track.harmonic.wavelength); random = internal ORE B176 rail of roughness track.A \
         and seed track.seed"
            .into(),
    );
    push(
        Binding::Input(Input::LeadingHeight),
        "m",
        Some("mm"),
        "Vertical irregularity under the leading axle (profile source; ignored by the \
         others), up positive; recorded against distance and replayed to axles 2-4, held \
         over a step or ramped with its derivative (fmi2SetRealInputDerivatives)"
            .into(),
    );
    push(
        Binding::Parameter(Parameter::HarmonicAmplitude),
        "m",
        Some("mm"),
        "Amplitude eta_0 of the harmonic rail eta(s) = eta_0 cos(2 pi s / Lambda), s the \
         distance of the rail point (harmonic source)"
            .into(),
    );
    push(
        Binding::Parameter(Parameter::HarmonicWavelength),
        "m",
        None,
        "Wavelength Lambda of the harmonic rail (harmonic source)".into(),
    );
    push(
        Binding::Parameter(Parameter::Roughness),
        "rad.m",
        None,
        format!(
            "Roughness A of the ORE B176 spectrum of the random rail: low-quality track \
             {A_LOW_QUALITY:e} (default), high-quality track {A_HIGH_QUALITY:e} rad m"
        ),
    );
    push(
        Binding::Integer(IntegerParameter::Seed),
        "",
        None,
        "Seed of the random rail: the same seed gives the same rail, bit for bit, on \
         every run, for every step size and across FMU states"
            .into(),
    );
    push(
        Binding::Output(Observable::Distance),
        "m",
        None,
        "Distance travelled by the carbody centre since the start (integral of \
         vehicle.speed)"
            .into(),
    );
    for a in Axle::ALL {
        push(
            Binding::Output(Observable::AppliedHeight(a)),
            "m",
            Some("mm"),
            format!(
                "Irregularity applied under axle {} at the current time, from whichever \
                 source feeds the axles",
                a.number()
            ),
        );
    }
    for p in Point::ALL {
        let name = p.name();
        let at = p.location();
        push(
            Binding::Output(Observable::Comfort(ComfortOutput::Rms5, p)),
            "m/s2",
            None,
            format!(
                "rms of comfort.aw_{name} ({at}) over the last completed 5 s block \
                 (blocks [5k, 5k + 5) s from the first step); 0 until the first block \
                 completes"
            ),
        );
        push(
            Binding::Output(Observable::Comfort(ComfortOutput::NMv, p)),
            "1",
            None,
            format!(
                "EN 12299 standard method, vertical part, {at}: 6 times the 95th \
                 percentile (linear interpolation, type 7) of all completed 5 s block rms \
                 values of comfort.aw_{name} so far (the standard takes 60 blocks, 5 min); \
                 0 until the first block completes"
            ),
        );
        push(
            Binding::Output(Observable::Comfort(ComfortOutput::NGauss, p)),
            "1",
            None,
            format!(
                "Gaussian estimate of N_MV {at}, as in the frequency-domain study: \
                 6 * 1.6449 * rms of comfort.aw_{name} over the run so far (over every \
                 step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 \
                 before the first step"
            ),
        );
    }
}
