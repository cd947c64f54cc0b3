//! The pseudo-random generator behind the random track: xoshiro256** seeded through
//! SplitMix64 (Blackman and Vigna's recommendation), with Box-Muller normals.
//!
//! Written out here rather than taken from a crate because the rail must be the same
//! bit for bit for a seed forever: the generator's state is four plain `u64` that the
//! FMU snapshot stores, and no upstream change of a sampling algorithm can move it.
//! The logarithm and sine/cosine of Box-Muller come from the `libm` crate (a port of
//! musl's libm) instead of `std`, whose results come from the platform's C library and
//! may differ in the last bit between Linux, macOS and Windows; `sqrt` is exact IEEE.

/// SplitMix64, used only to expand a `u64` seed into a xoshiro state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator whose first output mixes `seed + golden gamma`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// xoshiro256**: 256 bits of state, period 2^256 - 1, passes BigCrush.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Xoshiro256StarStar {
    state: [u64; 4],
}

impl Xoshiro256StarStar {
    /// Seeds the four words from SplitMix64, which never yields the all-zero state
    /// that xoshiro must avoid (SplitMix64 is a bijection of a counter, so four
    /// consecutive outputs cannot all be zero).
    pub fn seed_from_u64(seed: u64) -> Self {
        let mut sm = SplitMix64::new(seed);
        Self {
            state: [sm.next_u64(), sm.next_u64(), sm.next_u64(), sm.next_u64()],
        }
    }

    /// Restores a saved state; `None` for the all-zero state, which is not reachable.
    pub fn from_state(state: [u64; 4]) -> Option<Self> {
        (state != [0; 4]).then_some(Self { state })
    }

    /// The raw state, for snapshots.
    pub fn state(&self) -> [u64; 4] {
        self.state
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.state;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Two independent standard normal numbers (Box-Muller). Each call consumes exactly
    /// two outputs, so the generator position is a plain count with no cached spare.
    pub fn normal_pair(&mut self) -> (f64, f64) {
        const TWO_POW_MINUS_53: f64 = 1.0 / (1u64 << 53) as f64;
        // u1 in (0, 1] so that ln(u1) is finite; u2 in [0, 1).
        let u1 = ((self.next_u64() >> 11) + 1) as f64 * TWO_POW_MINUS_53;
        let u2 = (self.next_u64() >> 11) as f64 * TWO_POW_MINUS_53;
        let radius = (-2.0 * libm::log(u1)).sqrt();
        let (sin, cos) = libm::sincos(std::f64::consts::TAU * u2);
        (radius * cos, radius * sin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference outputs of Vigna's C implementations (splitmix64.c, xoshiro256starstar.c),
    // as published with the rand_xoshiro crate's tests.
    #[test]
    fn splitmix64_matches_reference_implementation() {
        let mut sm = SplitMix64::new(1_477_776_061_723_855_037);
        let expected: [u64; 5] = [
            1_985_237_415_132_408_290,
            2_979_275_885_539_914_483,
            13_511_426_838_097_143_398,
            8_488_337_342_461_049_707,
            15_141_737_807_933_549_159,
        ];
        for e in expected {
            assert_eq!(sm.next_u64(), e);
        }
    }

    #[test]
    fn xoshiro256starstar_matches_reference_implementation() {
        let mut x = Xoshiro256StarStar::from_state([1, 2, 3, 4]).unwrap();
        let expected: [u64; 10] = [
            11520,
            0,
            1_509_978_240,
            1_215_971_899_390_074_240,
            1_216_172_134_540_287_360,
            607_988_272_756_665_600,
            16_172_922_978_634_559_625,
            8_476_171_486_693_032_832,
            10_595_114_339_597_558_777,
            2_904_607_092_377_533_576,
        ];
        for e in expected {
            assert_eq!(x.next_u64(), e);
        }
    }

    #[test]
    fn zero_state_is_refused() {
        assert!(Xoshiro256StarStar::from_state([0; 4]).is_none());
    }

    /// Moments and the one-sigma probability of 2 x 10^6 normals. Standard errors:
    /// mean 1/sqrt(n) = 7e-4, variance sqrt(2/n) = 1e-3, P(|z|<1) sqrt(p(1-p)/n) = 3.3e-4,
    /// pair correlation 7e-4; the bounds are about 5 standard errors.
    #[test]
    fn box_muller_gives_standard_normals() {
        let mut x = Xoshiro256StarStar::seed_from_u64(2024);
        let pairs = 1_000_000;
        let (mut sum, mut sum2, mut sum4, mut inside, mut cross) = (0.0, 0.0, 0.0, 0usize, 0.0);
        for _ in 0..pairs {
            let (a, b) = x.normal_pair();
            for z in [a, b] {
                sum += z;
                sum2 += z * z;
                sum4 += z * z * z * z;
                inside += usize::from(z.abs() < 1.0);
            }
            cross += a * b;
        }
        let n = (2 * pairs) as f64;
        assert!((sum / n).abs() < 3.5e-3);
        assert!((sum2 / n - 1.0).abs() < 5e-3);
        // Kurtosis 3, standard error sqrt(96/n) = 7e-3.
        assert!((sum4 / n - 3.0).abs() < 0.035);
        assert!((inside as f64 / n - 0.682_689_49).abs() < 1.7e-3);
        assert!((cross / pairs as f64).abs() < 5e-3);
    }
}
