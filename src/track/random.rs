//! A random ORE B176 rail generated along the track distance s.
//!
//! The spectrum S(Omega) = A Omega_c^2 / ((Omega^2 + Omega_c^2)(Omega^2 + Omega_r^2)) is
//! |H(i Omega)|^2 of the shaping filter H(p) = sqrt(A) Omega_c / ((p + Omega_r)(p + Omega_c))
//! driven by unit white noise in space. In the spec's convention
//! sigma^2 = (1/pi) int_0^inf S dOmega = (1/2pi) int_-inf^inf S dOmega, which is exactly the
//! variance of a filter output for unit-intensity white noise, so no factor 2 or pi
//! enters: the stationary variance equals [`TrackSpectrum::variance_m2`].
//!
//! State x = [x1, x2]: x1' = -Omega_r x1 + sqrt(A) Omega_c w, x2' = x1 - Omega_c x2, and the
//! rail height is eta = x2 (d/ds is the derivative in distance). The filter is
//! discretised exactly on a grid of spacing ds: x_{k+1} = Phi x_k + w_k with
//! Phi = e^{F ds} and w_k ~ N(0, Q), Q = int_0^ds e^{F s} G G^T e^{F^T s} ds (Van Loan's
//! matrix exponential), sampled through the Cholesky factor of Q. The first state is
//! drawn from the stationary covariance, so the rail is stationary from its first metre.
//! The grid values are therefore samples of the continuous process with the exact
//! joint distribution, for any ds.
//!
//! Between grid points the rail is interpolated linearly. That multiplies the spectrum
//! by sinc^4(Omega ds / 2) (sinc x = sin x / x) and adds images S(2 pi m / ds +- Omega).
//! With the default ds = 0.025 m the loss is 0.38 % of the PSD (0.19 % of the amplitude)
//! at Omega = 6.03 rad/m, which is 80 Hz at 300 km/h, and 0.59 % at 100 Hz; the first
//! image comes from Omega near 245 rad/m where S is 4e-7 of its value at 6 rad/m. The
//! comfort band is thus unaffected up to 300 km/h. A finer grid costs only time
//! (one 2x2 update and two normals per grid point).
//!
//! The rail is a pure function of (spectrum, seed, spacing, distance): heights are
//! generated lazily forward in grid order, whatever the query pattern, and a ring
//! buffer keeps the last `history_m` metres so that trailing axles can look back.

use nalgebra::Matrix4;

use super::psd::TrackSpectrum;
use super::rng::Xoshiro256StarStar;
use crate::error::{Error, Range};
use crate::snapshot::{ByteReader, ByteWriter};

/// Distance \[m\] of the first grid point. The rail begins 100 m behind the origin so that
/// every axle of a vehicle up to 200 m long is on the rail while its centre is at a
/// distance >= 0; the grid does not depend on the vehicle, so one seed is one rail.
pub const RAIL_START_M: f64 = -100.0;
/// Default grid spacing \[m\]; see the module documentation for why.
pub const DEFAULT_SPACING_M: f64 = 0.025;
/// Default length of rail \[m\] kept behind the furthest point generated: the coach's
/// axles span 21.56 m and its body 26 m, so 64 m leaves room for long steps.
pub const DEFAULT_HISTORY_M: f64 = 64.0;

const SNAPSHOT_TAG: &[u8; 4] = b"RRT1";

/// Exact discretisation of the shaping filter on one grid spacing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretisation {
    /// Phi = e^{F ds}, row-major.
    pub transition: [[f64; 2]; 2],
    /// Q, the covariance of the state increment noise, row-major [m^2 scale].
    pub noise_covariance: [[f64; 2]; 2],
    /// P, the stationary covariance of the state (P\[1\]\[1\] is the rail variance [m^2]).
    pub stationary_covariance: [[f64; 2]; 2],
}

impl Discretisation {
    /// Phi and Q by Van Loan's method: exp([[-F, G G^T], [0, F^T]] ds) = [[., E12], [0, E22]],
    /// Phi = E22^T, Q = Phi E12. P in closed form from the Lyapunov equation
    /// F P + P F^T + G G^T = 0.
    pub fn new(spectrum: &TrackSpectrum, spacing_m: f64) -> Self {
        let (r, c) = (spectrum.omega_r_rad_per_m, spectrum.omega_c_rad_per_m);
        let g2 = spectrum.roughness_rad_m * c * c;
        let f = [[-r, 0.0], [1.0, -c]];
        let mut m = Matrix4::zeros();
        for i in 0..2 {
            for j in 0..2 {
                m[(i, j)] = -f[i][j] * spacing_m;
                m[(i + 2, j + 2)] = f[j][i] * spacing_m;
            }
        }
        m[(0, 2)] = g2 * spacing_m;
        let e = m.exp();
        let phi = [[e[(2, 2)], e[(3, 2)]], [e[(2, 3)], e[(3, 3)]]];
        let mut q = [[0.0; 2]; 2];
        for (i, row) in q.iter_mut().enumerate() {
            for (j, q_ij) in row.iter_mut().enumerate() {
                *q_ij = phi[i][0] * e[(0, j + 2)] + phi[i][1] * e[(1, j + 2)];
            }
        }
        // Q is symmetric in exact arithmetic; symmetrise the rounding.
        let q01 = 0.5 * (q[0][1] + q[1][0]);
        q[0][1] = q01;
        q[1][0] = q01;
        let p11 = g2 / (2.0 * r);
        let p12 = p11 / (r + c);
        let p22 = p12 / c;
        Self {
            transition: phi,
            noise_covariance: q,
            stationary_covariance: [[p11, p12], [p12, p22]],
        }
    }
}

/// Lower Cholesky factor [l00, l10, l11] of a 2x2 symmetric positive definite matrix.
fn cholesky2(a: [[f64; 2]; 2], what: &str) -> Result<[f64; 3], Error> {
    let l00 = a[0][0].sqrt();
    let l10 = a[1][0] / l00;
    let d = a[1][1] - l10 * l10;
    if !(a[0][0] > 0.0 && d > 0.0 && d.is_finite()) {
        return Err(Error::Numerical(format!(
            "{what} is not positive definite: {a:?}"
        )));
    }
    Ok([l00, l10, d.sqrt()])
}

/// A stationary random rail with the ORE B176 spectrum, generated along the distance.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomTrack {
    spectrum: TrackSpectrum,
    seed: u64,
    spacing_m: f64,
    history_m: f64,
    transition: [[f64; 2]; 2],
    noise_factor: [f64; 3],
    rng: Xoshiro256StarStar,
    /// Filter state at grid point `newest_index`.
    state: [f64; 2],
    newest_index: u64,
    /// Where grid point `newest_index` is in `ring` (its index modulo the length), kept
    /// up to date so that a lookup needs no integer division.
    newest_slot: usize,
    /// Heights \[m\] of grid point k at `ring[k % ring.len()]`.
    ring: Vec<f64>,
}

impl RandomTrack {
    /// A rail for `spectrum` and `seed` on a grid of `spacing_m` (1 mm to 1 m), keeping
    /// [`DEFAULT_HISTORY_M`] of history.
    pub fn new(spectrum: TrackSpectrum, seed: u64, spacing_m: f64) -> Result<Self, Error> {
        Self::with_history(spectrum, seed, spacing_m, DEFAULT_HISTORY_M)
    }

    /// As [`Self::new`], keeping `history_m` (1 m to 10 km) of rail behind the furthest
    /// point generated.
    pub fn with_history(
        spectrum: TrackSpectrum,
        seed: u64,
        spacing_m: f64,
        history_m: f64,
    ) -> Result<Self, Error> {
        Error::check(
            "random track grid spacing [m]",
            spacing_m,
            Range::closed(1e-3, 1.0),
        )?;
        Error::check(
            "random track history [m]",
            history_m,
            Range::closed(1.0, 1e4),
        )?;
        Self::check_spectrum(&spectrum)?;
        let d = Discretisation::new(&spectrum, spacing_m);
        let noise_factor = cholesky2(d.noise_covariance, "track noise covariance Q")?;
        let p = cholesky2(d.stationary_covariance, "track stationary covariance P")?;
        let mut rng = Xoshiro256StarStar::seed_from_u64(seed);
        let (z0, z1) = rng.normal_pair();
        let state = [p[0] * z0, p[1] * z0 + p[2] * z1];
        // +2: the two grid points that bracket the oldest distance still served.
        let capacity = (history_m / spacing_m).ceil() as usize + 2;
        let mut ring = vec![0.0; capacity];
        ring[0] = state[1];
        Ok(Self {
            spectrum,
            seed,
            spacing_m,
            history_m,
            transition: d.transition,
            noise_factor,
            rng,
            state,
            newest_index: 0,
            newest_slot: 0,
            ring,
        })
    }

    fn check_spectrum(s: &TrackSpectrum) -> Result<(), Error> {
        Error::check(
            "track roughness A [rad m]",
            s.roughness_rad_m,
            Range::positive(),
        )?;
        Error::check(
            "track corner wavenumber Omega_r [rad/m]",
            s.omega_r_rad_per_m,
            Range::positive(),
        )?;
        Error::check(
            "track corner wavenumber Omega_c [rad/m]",
            s.omega_c_rad_per_m,
            Range::open(s.omega_r_rad_per_m, f64::INFINITY)
                .describe("greater than Omega_r and finite"),
        )?;
        Ok(())
    }

    /// The spectrum the rail is drawn from.
    pub fn spectrum(&self) -> &TrackSpectrum {
        &self.spectrum
    }

    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Grid spacing \[m\].
    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// Distance \[m\] of grid point `index`.
    pub fn grid_distance_m(&self, index: u64) -> f64 {
        RAIL_START_M + index as f64 * self.spacing_m
    }

    /// The smallest distance \[m\] that can still be queried: the rail start, or the
    /// history behind the furthest grid point generated so far.
    pub fn oldest_distance_m(&self) -> f64 {
        let cap = self.ring.len() as u64;
        let oldest = (self.newest_index + 1).saturating_sub(cap);
        self.grid_distance_m(oldest)
    }

    /// The grid cell index of `distance_m` (clamped at the rail start).
    fn cell_of(&self, distance_m: f64) -> u64 {
        ((distance_m - RAIL_START_M) / self.spacing_m)
            .max(0.0)
            .floor() as u64
    }

    /// Whether `distance_m` can be queried now (also after generating forward to it):
    /// on the rail and not behind the kept history.
    pub fn serves(&self, distance_m: f64) -> bool {
        let u = (distance_m - RAIL_START_M) / self.spacing_m;
        (0.0..1e15).contains(&u) && u.floor() as u64 + self.ring.len() as u64 > self.newest_index
    }

    /// Whether a query at `distance_m` would generate so far ahead that `keep_m` could
    /// no longer be queried (the ring would drop its grid cell).
    pub fn would_forget(&self, distance_m: f64, keep_m: f64) -> bool {
        let newest = self.newest_index.max(self.cell_of(distance_m) + 1);
        self.cell_of(keep_m) + self.ring.len() as u64 <= newest
    }

    fn advance(&mut self) {
        let (z0, z1) = self.rng.normal_pair();
        let [l00, l10, l11] = self.noise_factor;
        let p = &self.transition;
        let x = self.state;
        self.state = [
            p[0][0] * x[0] + p[0][1] * x[1] + l00 * z0,
            p[1][0] * x[0] + p[1][1] * x[1] + l10 * z0 + l11 * z1,
        ];
        self.newest_index += 1;
        self.newest_slot = if self.newest_slot + 1 == self.ring.len() {
            0
        } else {
            self.newest_slot + 1
        };
        self.ring[self.newest_slot] = self.state[1];
    }

    /// The grid cell holding `distance_m` and the position in it, generating forward
    /// as needed. Inlined into the height queries, which the stepping makes for four
    /// axles at every step: a call per axle returning a `Result` through memory cost
    /// more than the lookup itself. The errors are built out of line.
    #[inline(always)]
    fn locate(&mut self, distance_m: f64) -> Result<(u64, f64), Error> {
        let u = (distance_m - RAIL_START_M) / self.spacing_m;
        if !(0.0..1e15).contains(&u) {
            return Err(self.off_rail(distance_m));
        }
        // 0 <= u < 1e15 (checked above), so the truncation is the floor (without a
        // libm call) and k < 2^53: k as f64 is exact. Through i64 rather than u64: x86-64
        // has no unsigned conversions before AVX-512, and i64 -> f64 is one instruction
        // where u64 -> f64 takes six (f64 -> i64 also a few fewer than f64 -> u64).
        let k = u as i64;
        let frac = u - k as f64;
        let k = k as u64;
        while self.newest_index < k + 1 {
            self.advance();
        }
        if k + self.ring.len() as u64 <= self.newest_index {
            return Err(self.forgotten(distance_m));
        }
        Ok((k, frac))
    }

    /// The error of a distance before the rail start or past its grid.
    #[cold]
    #[inline(never)]
    fn off_rail(&self, distance_m: f64) -> Error {
        Error::parameter(
            "random track distance [m]",
            distance_m,
            Range::closed(RAIL_START_M, RAIL_START_M + 1e15 * self.spacing_m),
        )
    }

    /// The error of a distance behind the kept history.
    #[cold]
    #[inline(never)]
    fn forgotten(&self, distance_m: f64) -> Error {
        Error::parameter(
            "random track distance [m]",
            distance_m,
            Range::closed(self.oldest_distance_m(), f64::INFINITY)
                .describe("no further back than the kept history"),
        )
    }

    /// The heights of grid points `index` and `index + 1`, which must be in the kept
    /// history (as `locate` ensures): counted back from the newest slot, the second
    /// the slot after the first.
    #[inline(always)]
    fn grid_heights(&self, index: u64) -> (f64, f64) {
        let len = self.ring.len();
        let back = (self.newest_index - index) as usize;
        debug_assert!(back < len && back >= 1, "grid cell {index} is not kept");
        let slot = if back <= self.newest_slot {
            self.newest_slot - back
        } else {
            self.newest_slot + len - back
        };
        let next = if slot + 1 >= len { 0 } else { slot + 1 };
        (self.ring[slot], self.ring[next])
    }

    /// Rail height \[m\] at `distance_m`, linear between grid points.
    ///
    /// Errors for a distance before [`RAIL_START_M`] or older than the kept history
    /// ([`Self::oldest_distance_m`]); queries ahead of the generated rail extend it, at
    /// a cost proportional to the distance jumped (about 30 ns per grid point).
    pub fn height_at(&mut self, distance_m: f64) -> Result<f64, Error> {
        let [h] = self.heights_at([distance_m])?;
        Ok(h)
    }

    /// Rail heights \[m\] at several distances: [`Self::height_at`] of each in turn
    /// (the same bits, the same rail generated, the first error), in one call with the
    /// lookups inlined, for the four axles of a step.
    #[inline]
    pub fn heights_at<const N: usize>(&mut self, distances_m: [f64; N]) -> Result<[f64; N], Error> {
        let mut heights = [0.0; N];
        for (h, distance_m) in heights.iter_mut().zip(distances_m) {
            let (k, frac) = self.locate(distance_m)?;
            let (a, b) = self.grid_heights(k);
            *h = a + frac * (b - a);
        }
        Ok(heights)
    }

    /// Rail height \[m\] and slope d eta / ds \[m/m\] at `distance_m`. The slope is that of
    /// the grid cell containing the distance (cells are [s_k, s_k+1)), so a first-order
    /// hold in the FMU reproduces the interpolated rail within a cell.
    pub fn height_and_slope_at(&mut self, distance_m: f64) -> Result<(f64, f64), Error> {
        let (k, frac) = self.locate(distance_m)?;
        let (a, b) = self.grid_heights(k);
        Ok((a + frac * (b - a), (b - a) / self.spacing_m))
    }

    /// Bit-exact snapshot of the generator (parameters, PRNG, filter state, history).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.spectrum.roughness_rad_m)
            .f64(self.spectrum.omega_c_rad_per_m)
            .f64(self.spectrum.omega_r_rad_per_m)
            .u64(self.seed)
            .f64(self.spacing_m)
            .f64(self.history_m);
        for word in self.rng.state() {
            w.u64(word);
        }
        w.f64(self.state[0])
            .f64(self.state[1])
            .u64(self.newest_index)
            .f64s(&self.ring);
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`]; the discretisation is recomputed
    /// from the saved parameters by the same arithmetic, so it is bit-identical.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "random track")?;
        let spectrum = TrackSpectrum {
            roughness_rad_m: r.f64()?,
            omega_c_rad_per_m: r.f64()?,
            omega_r_rad_per_m: r.f64()?,
        };
        let seed = r.u64()?;
        let spacing_m = r.f64()?;
        let history_m = r.f64()?;
        let words = [r.u64()?, r.u64()?, r.u64()?, r.u64()?];
        let state = [r.f64()?, r.f64()?];
        let newest_index = r.u64()?;
        let ring = r.f64s(Range::closed(3.0, 1e7 + 2.0))?;
        r.finish()?;
        let mut track = Self::with_history(spectrum, seed, spacing_m, history_m)?;
        if track.ring.len() != ring.len() {
            return Err(Error::parameter(
                "saved random track state: history length",
                ring.len() as f64,
                Range::exactly(track.ring.len() as f64),
            ));
        }
        track.rng = Xoshiro256StarStar::from_state(words).ok_or_else(|| {
            Error::parameter(
                "saved random track state: generator state (all zero)",
                0.0,
                Range::positive(),
            )
        })?;
        if !(state.iter().chain(&ring).all(|v| v.is_finite()) && newest_index < 1 << 60) {
            return Err(Error::parameter(
                "saved random track state: finite heights and a valid grid index (1 = yes)",
                0.0,
                Range::exactly(1.0),
            ));
        }
        track.state = state;
        track.newest_index = newest_index;
        track.newest_slot = (newest_index % ring.len() as u64) as usize;
        track.ring = ring;
        Ok(track)
    }
}

#[cfg(test)]
mod tests;
