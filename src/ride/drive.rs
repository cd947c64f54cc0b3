//! The track and comfort side of a time-domain ride: the stepping code that the FMU and
//! `railride ride` share. It owns the track source, the distance travelled and the
//! EN 12299 statistics of the three weighted accelerations, and drives a
//! [`Simulator`] step by step.
//!
//! One step of h at speed V (held over the step, so the speed may change between
//! steps) moves the carbody centre from x0 to x1 = x0 + V h. Each axle's input over the
//! step is the first-order hold between its heights at the two ends (x0 + d_j and
//! x1 + d_j), which the simulator's ramp stepping integrates exactly:
//!
//! - `harmonic`, `random`: both heights come from the rail, which is a function of the
//!   distance only, so the rail is the same for every step size and speed history. The
//!   vehicle sees its chord over each step; that smooths the rail by
//!   sinc^2(Omega V h / 2) in amplitude (0.3 % of the PSD at 20 Hz, 300 km/h, 1 ms).
//! - `profile`: the leading axle gets the master's `track.eta` (held, or ramped when
//!   the master gives its derivative), and that piece is recorded against the leading
//!   axle's distance; the trailing axles take the chord of the recorded profile, so
//!   they roll over what the leading axle rolled over, interpolated in distance.
//! - `axles`: the simulator's own inputs, as the master set them.
//!
//! After the step the weighted accelerations at t + h are pushed into the statistics
//! (each sample counts for its step's duration, see [`ComfortStatistics::push_for`]);
//! the statistics' sample time is the first step's size.

use crate::error::{Error, Range};
use crate::model::points::Point;
use crate::ride::en12299::ComfortStatistics;
use crate::sim::Simulator;
use crate::snapshot::{ByteReader, ByteWriter};
use crate::track::{AxleOffsets, TrackSource, TrackSourceKind};

const SNAPSHOT_TAG: &[u8; 4] = b"RDR1";

/// Track source, distance and comfort statistics of a ride.
#[derive(Debug, Clone, PartialEq)]
pub struct RideDrive {
    axles: AxleOffsets,
    source: TrackSource,
    /// Distance of the carbody centre along the track [m].
    distance_m: f64,
    /// Statistics of comfort.aw at C, B1, B2; created at the first step.
    comfort: Option<[ComfortStatistics; 3]>,
}

impl RideDrive {
    /// A ride on `source` with the centre at distance 0.
    pub fn new(axles: AxleOffsets, source: TrackSource) -> Self {
        Self {
            axles,
            source,
            distance_m: 0.0,
            comfort: None,
        }
    }

    /// The axle geometry.
    pub fn axles(&self) -> &AxleOffsets {
        &self.axles
    }

    /// The track source and its state.
    pub fn source(&self) -> &TrackSource {
        &self.source
    }

    /// Which source feeds the axles.
    pub fn kind(&self) -> TrackSourceKind {
        self.source.kind()
    }

    /// Distance of the carbody centre along the track \[m\].
    pub fn distance_m(&self) -> f64 {
        self.distance_m
    }

    /// Sets the distance of the carbody centre \[m\]: a host that integrates it as a
    /// continuous state (the coach in continuous time).
    pub(crate) fn set_distance_m(&mut self, distance_m: f64) {
        self.distance_m = distance_m;
    }

    /// The track source, to query and record (the coach in continuous time).
    pub(crate) fn source_mut(&mut self) -> &mut TrackSource {
        &mut self.source
    }

    /// The statistics at C, B1, B2 (`None` before the first step).
    pub fn comfort(&self) -> Option<&[ComfortStatistics; 3]> {
        self.comfort.as_ref()
    }

    /// The statistics at one point (`None` before the first step).
    pub fn comfort_at(&self, point: Point) -> Option<&ComfortStatistics> {
        self.comfort.as_ref().map(|c| &c[point.index()])
    }

    /// Forgets the statistics (the next step starts them again), e.g. after a settling
    /// run whose start-up transient should not count.
    pub fn reset_comfort(&mut self) {
        self.comfort = None;
    }

    /// Puts the rail heights at the current distance on the simulator's axle inputs
    /// (rates zero), so that [`Simulator::settle`] starts the vehicle at rest on the
    /// rail. `leading_m` is the profile source's `track.eta`; `axles` leaves the
    /// simulator's inputs alone.
    pub fn place(&mut self, sim: &mut Simulator, leading_m: f64) -> Result<(), Error> {
        let heights = match &mut self.source {
            TrackSource::Axles => return Ok(()),
            // until the trailing axles reach measured rail they hold its first value
            TrackSource::Profile(_) => [leading_m; 4],
            source => {
                source
                    .axle_inputs(&self.axles, self.distance_m, 0.0, [0.0; 4])?
                    .heights_m
            }
        };
        for (j, h) in heights.iter().enumerate() {
            sim.set_linear_input(j, *h);
            sim.set_linear_rate(j, 0.0);
        }
        Ok(())
    }

    /// One step of `step_s` at `speed_m_per_s` (>= 0). `leading` is the profile
    /// source's (`track.eta` \[m\], its rate [m/s]); other sources ignore it. With the
    /// harmonic and random sources the simulator's axle inputs must be the rail under
    /// the axles ([`Self::place`] before the first step; every step leaves them so).
    pub fn step(
        &mut self,
        sim: &mut Simulator,
        speed_m_per_s: f64,
        leading: (f64, f64),
        step_s: f64,
    ) -> Result<(), Error> {
        Error::check(
            "vehicle.speed [m/s]",
            speed_m_per_s,
            crate::track::SPEED_OR_REST_RANGE_M_PER_S,
        )?;
        Error::check(
            "communication step size",
            step_s,
            crate::sim::stepper::step_range(),
        )?;
        let x0 = self.distance_m;
        let x1 = x0 + speed_m_per_s * step_s;
        let d = self.axles.offsets_m();
        match &mut self.source {
            TrackSource::Axles => {}
            TrackSource::Profile(_) => {
                let (eta, rate) = leading;
                self.source.record_leading(&self.axles, x0, eta)?;
                if rate != 0.0 && x1 > x0 {
                    self.source
                        .record_leading(&self.axles, x1, eta + rate * step_s)?;
                }
                let TrackSource::Profile(delay) = &self.source else {
                    unreachable!("matched above")
                };
                sim.set_linear_input(0, eta);
                sim.set_linear_rate(0, rate);
                for (j, dj) in d.iter().enumerate().skip(1) {
                    let h0 = delay.height_at(x0 + dj)?;
                    let h1 = delay.height_at(x1 + dj)?;
                    sim.set_linear_input(j, h0);
                    sim.set_linear_rate(j, (h1 - h0) / step_s);
                }
            }
            source => {
                // the heights at x0 are the simulator's inputs: `place` put them there
                // and every step lands on the rail at its end
                let u = sim.inputs().linear;
                let h0 = [u[0], u[1], u[2], u[3]];
                let h1 = source
                    .rail_heights_m(&self.axles, x1)?
                    .expect("an internal rail");
                for j in 0..4 {
                    sim.set_linear_rate(j, (h1[j] - h0[j]) / step_s);
                }
                sim.step(step_s)?;
                // land exactly on the rail (u + r h may differ from h1 in the last bit)
                for (j, h) in h1.iter().enumerate() {
                    sim.set_linear_input(j, *h);
                }
                return self.finish_step(sim, x1, step_s);
            }
        }
        sim.step(step_s)?;
        self.finish_step(sim, x1, step_s)
    }

    fn finish_step(&mut self, sim: &mut Simulator, x1: f64, step_s: f64) -> Result<(), Error> {
        self.distance_m = x1;
        if self.comfort.is_none() {
            let s = ComfortStatistics::new(step_s.min(crate::ride::en12299::BLOCK_DURATION_S))?;
            self.comfort = Some([s.clone(), s.clone(), s]);
        }
        let aw = sim.weighted_accelerations();
        let stats = self.comfort.as_mut().expect("created above");
        for (s, a) in stats.iter_mut().zip(aw) {
            s.push_for(a, step_s)?;
        }
        Ok(())
    }

    /// Bit-exact snapshot of the source, the distance and the statistics.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64s(&self.axles.offsets_m())
            .bytes(&self.source.to_bytes())
            .f64(self.distance_m);
        match &self.comfort {
            None => {
                w.u64(0);
            }
            Some(stats) => {
                w.u64(1);
                for s in stats {
                    w.bytes(&s.to_bytes());
                }
            }
        }
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "ride drive")?;
        let offsets: [f64; 4] = r
            .f64s(Range::exactly(4.0))?
            .try_into()
            .expect("four offsets");
        let axles = AxleOffsets::new(offsets)?;
        let source = TrackSource::from_bytes(r.bytes()?)?;
        let distance_m = r.f64_in(
            "distance",
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let comfort = match r.u64()? {
            0 => None,
            1 => Some([
                ComfortStatistics::from_bytes(r.bytes()?)?,
                ComfortStatistics::from_bytes(r.bytes()?)?,
                ComfortStatistics::from_bytes(r.bytes()?)?,
            ]),
            other => {
                return Err(Error::parameter(
                    "saved ride drive state: statistics present",
                    other as f64,
                    Range::closed(0.0, 1.0),
                ));
            }
        };
        r.finish()?;
        Ok(Self {
            axles,
            source,
            distance_m,
            comfort,
        })
    }
}
