//! Which instruction set the step kernel runs on, chosen once per process at run time.
//!
//! The kernel ([`Discrete::step`] and [`Discrete::outputs`], and the continuous-time
//! derivatives of Model Exchange, [`Continuous::derivatives`]) is one generic body in
//! `discrete.rs` (`continuous.rs`), marked `#[inline(always)]` and compiled here once
//! per path: plainly (the target's baseline: SSE2 on x86-64, NEON on aarch64) and, on
//! x86-64, inside `#[target_feature(enable = "avx2")]` and
//! `#[target_feature(enable = "avx512f")]` functions, so that the FMU built for plain x86-64 runs on any x86-64 CPU and uses
//! the wider registers where the CPU has them.
//!
//! Every path gives the same bits: the body adds the products of each row in the same
//! order (it vectorises across rows, never across the summed columns), and Rust never
//! contracts `a * b + c` into a fused multiply-add, so enabling AVX2 or AVX-512 only
//! widens the registers (`tests/kernel_paths.rs` compares the paths bit for bit, and
//! the target features enabled here do not include "fma"; LLVM's "avx512f" implies it,
//! but without contraction no `vfmadd` is emitted).
//!
//! This is the only module with `unsafe` outside the C ABI: calling a
//! `#[target_feature]` function from code compiled without the feature is unsafe, and
//! each such call below is sound because a [`Kernel`] holding that path is only made
//! after `is_x86_feature_detected!` said yes.

use std::sync::OnceLock;

use crate::sim::continuous::{Continuous, Lane, Quad, STATE_BLOCKS};
use crate::sim::discrete::{Discrete, OutputRows, PaddedState};
use crate::sim::system::{NU, NX};

/// An instruction-set path of the kernel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Path {
    /// The target's baseline (SSE2 on x86-64, NEON on aarch64): runs everywhere.
    Baseline,
    /// x86-64 with AVX2: 256-bit registers.
    Avx2,
    /// x86-64 with AVX-512F: 512-bit registers, one row block per register.
    Avx512,
}

impl Path {
    /// Every path, narrowest first.
    pub const ALL: [Path; 3] = [Path::Baseline, Path::Avx2, Path::Avx512];

    /// A short name for reports ("sse2" for the x86-64 baseline).
    pub fn name(self) -> &'static str {
        match self {
            Path::Baseline if cfg!(target_arch = "x86_64") => "sse2",
            Path::Baseline => "baseline",
            Path::Avx2 => "avx2",
            Path::Avx512 => "avx512f",
        }
    }

    /// Whether this CPU can run the path (detected on every call; [`Kernel::best`]
    /// caches its answer).
    pub fn is_supported(self) -> bool {
        match self {
            Path::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Path::Avx512 => std::arch::is_x86_feature_detected!("avx512f"),
            #[cfg(not(target_arch = "x86_64"))]
            Path::Avx2 | Path::Avx512 => false,
        }
    }
}

/// A kernel path that this CPU supports: the only way to run a wider path, so holding
/// one is the proof that its instructions are available.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Kernel(Path);

impl Kernel {
    /// The kernel for `path`, `None` when the CPU does not support it.
    pub fn new(path: Path) -> Option<Kernel> {
        path.is_supported().then_some(Kernel(path))
    }

    /// The path [`Discrete::step`] runs on: the widest this CPU supports, detected once
    /// per process. The environment variable `RAILRIDE_KERNEL` (`sse2` or `baseline`,
    /// `avx2`, `avx512f`) asks for a narrower one, to compare the paths through the FMU;
    /// a path the CPU lacks, or any other value, is ignored (the results are the same
    /// bits on every path, only the speed differs).
    pub fn best() -> Kernel {
        static BEST: OnceLock<Kernel> = OnceLock::new();
        *BEST.get_or_init(|| {
            let requested = std::env::var("RAILRIDE_KERNEL").ok().and_then(|name| {
                Path::ALL
                    .into_iter()
                    .find(|p| p.name() == name || (name == "baseline" && *p == Path::Baseline))
                    .and_then(Kernel::new)
            });
            requested.unwrap_or_else(|| {
                Path::ALL
                    .into_iter()
                    .rev()
                    .find_map(Kernel::new)
                    .unwrap_or(Kernel(Path::Baseline))
            })
        })
    }

    /// Every path this CPU supports, narrowest first.
    pub fn supported() -> Vec<Kernel> {
        Path::ALL.into_iter().filter_map(Kernel::new).collect()
    }

    /// The path.
    pub fn path(self) -> Path {
        self.0
    }

    /// The next state on this path, written into `x` whole row block by row block.
    #[inline]
    pub(crate) fn step(
        self,
        d: &Discrete,
        x: &mut PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
    ) {
        match self.0 {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: a Kernel holds Path::Avx512 only if is_x86_feature_detected!("avx512f")
            // said yes (Kernel::new), and step_avx512 enables only avx512f.
            Path::Avx512 => unsafe { x86::step_avx512(d, x, u, du) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: a Kernel holds Path::Avx2 only if is_x86_feature_detected!("avx2")
            // said yes (Kernel::new), and step_avx2 enables only avx2.
            Path::Avx2 => unsafe { x86::step_avx2(d, x, u, du) },
            _ => x.0 = d.step_rows::<false>(x, u, du),
        }
    }

    /// The outputs on this path, in the padded row layout.
    #[inline]
    pub(crate) fn outputs(self, d: &Discrete, x: &PaddedState, u: &[f64; NU]) -> OutputRows {
        match self.0 {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `step`: avx512f was detected when this Kernel was made.
            Path::Avx512 => unsafe { x86::outputs_avx512(d, x, u) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `step`: avx2 was detected when this Kernel was made.
            Path::Avx2 => unsafe { x86::outputs_avx2(d, x, u) },
            _ => d.output_rows(x, u),
        }
    }

    /// The continuous-time derivative rows and the weighted accelerations on this path
    /// (Model Exchange, [`Continuous::derivatives_and_weighted_on`]).
    #[inline]
    pub(crate) fn continuous(
        self,
        c: &Continuous,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> ([Lane; STATE_BLOCKS], Quad) {
        match self.0 {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `step`: avx512f was detected when this Kernel was made.
            Path::Avx512 => unsafe { x86::continuous_avx512(c, x, u) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as in `step`: avx2 was detected when this Kernel was made.
            Path::Avx2 => unsafe { x86::continuous_avx2(c, x, u) },
            _ => c.derivative_rows(x, u),
        }
    }
}

/// The generic bodies compiled with the wider instruction sets. `step_rows::<true>`
/// accumulates all five row blocks of the state at once (10 ymm or 5 zmm of the 16 or
/// 32 registers), the baseline two at a time (8 of the 16 xmm registers).
#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::*;

    #[target_feature(enable = "avx2")]
    pub(super) fn step_avx2(
        d: &Discrete,
        x: &mut PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
    ) {
        x.0 = d.step_rows::<true>(x, u, du);
    }

    #[target_feature(enable = "avx512f")]
    pub(super) fn step_avx512(
        d: &Discrete,
        x: &mut PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
    ) {
        x.0 = d.step_rows::<true>(x, u, du);
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn outputs_avx2(d: &Discrete, x: &PaddedState, u: &[f64; NU]) -> OutputRows {
        d.output_rows(x, u)
    }

    #[target_feature(enable = "avx512f")]
    pub(super) fn outputs_avx512(d: &Discrete, x: &PaddedState, u: &[f64; NU]) -> OutputRows {
        d.output_rows(x, u)
    }

    #[target_feature(enable = "avx2")]
    pub(super) fn continuous_avx2(
        c: &Continuous,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> ([Lane; STATE_BLOCKS], Quad) {
        c.derivative_rows(x, u)
    }

    #[target_feature(enable = "avx512f")]
    pub(super) fn continuous_avx512(
        c: &Continuous,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> ([Lane; STATE_BLOCKS], Quad) {
        c.derivative_rows(x, u)
    }
}
