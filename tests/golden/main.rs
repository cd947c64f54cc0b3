//! Golden traces: the FMU's behaviour, recorded bit for bit, that every later build must
//! reproduce (issue 9, section 4). Recorded from main at commit 01d8e0d, before the
//! instance logic moved into an FMI-free core; it also guards rewrites of the stepping
//! kernel.
//!
//! Five 20 s rides of 1 ms fmi2DoStep steps (`scenarios.rs`): held axle inputs with
//! switching damping factors, forces and tunable changes; axle inputs as exact ramps
//! with fmi2SetRealInputDerivatives and damping-factor ramps; the `profile` source with
//! `track.eta` and its derivative; the internal harmonic rail; the internal random
//! ORE B176 rail. Each records every output variable (causality="output") right after
//! fmi2ExitInitializationMode (the static equilibrium) and after every step. At 10 s
//! the state is saved (fmi2GetFMUstate) and serialized; the run goes on to 20 s; then
//!
//! - the saved state is restored into the same instance, and the serialized bytes are
//!   deserialized into a fresh instance: both must continue exactly as the first run did
//!   (`restored_state_continues_bit_for_bit`, a property of the build under test);
//! - the golden state bytes (recorded today) deserialized into a fresh instance must
//!   continue exactly as the golden trace (`golden_state_bytes_restore_and_continue`);
//! - the build's own state bytes must equal the golden ones (`state_bytes_are_unchanged`):
//!   the byte format is meant to stay, and a change there is reported on its own.
//!
//! The comparison is exact, not a tolerance: each output's trace is hashed with FNV-1a
//! 64 over the little-endian bit patterns of its f64 values, so equal traces give equal
//! hashes and any differing bit (a sign of zero, a NaN payload, one ulp) changes the hash
//! except with probability 2^-64. The diagnostic samples (every 500th row, exact
//! decimal) are compared exactly as well and name the first differing sample, variable
//! and both values. `recording_is_nontrivial` makes sure a broken recorder cannot pass by
//! recording zeros or constants.
//!
//! Blessing: `RAILRIDE_BLESS_GOLDEN=1 cargo test --release --test golden` rewrites
//! tests/golden/data/ from the build under test (after checking that the recording is
//! non-trivial and restores bit for bit). Bless only for an intentional change of
//! behaviour, and justify it in the commit message: what changed, why, and how the new
//! numbers were checked. A change of the state byte format also needs a new format
//! version in the state encoder and a note of it in that commit message. A refactor or a
//! faster kernel must pass without blessing.
//!
//! The test knows nothing of railride's Rust modules, which the refactor moves: value
//! references, names, causalities and the GUID come from the checked-in
//! modelDescription/modelDescription.xml (`description.rs`), and the FMU is called
//! through its C functions with the FMI 2.0 signatures (`fmu.rs`), from the cdylib that
//! `cargo test` builds (see `fmu::library_path`). Floating point is deterministic across
//! optimisation levels here (no FMA contraction, the same libm), so debug and release
//! builds must both reproduce traces recorded from a release build.

// x86_64-linux only, the platform the tests run on (binaries/linux64), as the other ABI
// tests: the test's logger relies on the x86-64 System V calling convention (fmu.rs).
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod description;
mod fmu;
mod record;
mod scenarios;
mod store;

use record::{
    Host, blessing, continue_from_bytes, first_difference, nontrivial, recording, restore_problems,
};
use scenarios::{ALL, SAVE_AT, Scenario};
use store::{Golden, at_row, fnv1a, show, trace_hashes};

/// ", the sample at row ... agrees", naming the sample before row `k` (when after `from`).
fn agrees_before(k: usize, from: usize) -> String {
    match k.checked_sub(store::SAMPLE_EVERY) {
        Some(before) if before > from => format!(", the sample at {} agrees", at_row(before)),
        _ => String::new(),
    }
}

fn golden(s: &Scenario) -> Golden {
    store::read(s.name).unwrap_or_else(|e| panic!("`{}`: {e}", s.name))
}

/// The build's traces against the golden hashes and samples.
fn check_traces(s: &'static Scenario) {
    let r = recording(s);
    if blessing() {
        return;
    }
    let g = golden(s);
    let outputs = &Host::get().outputs;
    let mut problems = Vec::new();
    for h in &g.hashes {
        if !outputs.iter().any(|v| v.name == h.name) {
            problems.push(format!(
                "golden output `{}` is not in modelDescription.xml",
                h.name
            ));
        }
    }
    // (row of the first differing sample, message) per differing output
    let mut diverged: Vec<(usize, String)> = Vec::new();
    for ((j, v), (to_save, whole)) in outputs.iter().enumerate().zip(trace_hashes(&r.rows)) {
        let Some(h) = g.hashes.iter().find(|h| h.name == v.name) else {
            problems.push(format!("output `{}` has no golden trace", v.name));
            continue;
        };
        if h.vr != v.vr {
            problems.push(format!(
                "`{}` has value reference {}, golden {}",
                v.name, v.vr, h.vr
            ));
        }
        let sample = g.first_differing_sample(&v.name, 0, |k| r.rows[k][j]);
        if (h.to_save, h.whole) == (to_save, whole) && sample.is_none() {
            continue;
        }
        diverged.push(match sample {
            Some((k, golden, now)) => (
                k,
                format!(
                    "`{}`: first differing sample {}{}: golden {}, now {}",
                    v.name,
                    at_row(k),
                    agrees_before(k, 0),
                    show(golden),
                    show(now)
                ),
            ),
            None => {
                let (hash, when) = if h.to_save != to_save {
                    ("to 10 s", "before")
                } else {
                    ("of the whole trace", "after")
                };
                (
                    usize::MAX,
                    format!(
                        "`{}`: every sample agrees but the hash {hash} differs, so the trace \
                         diverges between samples {when} 10 s",
                        v.name
                    ),
                )
            }
        });
    }
    diverged.sort_by_key(|(k, _)| *k);
    if let Some((_, first)) = diverged.first() {
        problems.push(format!(
            "{} of {} outputs differ from the golden traces; the earliest: {first}",
            diverged.len(),
            outputs.len()
        ));
        problems.extend(diverged.iter().skip(1).map(|(_, m)| m.clone()));
    }
    assert!(
        problems.is_empty(),
        "scenario `{}`: the build does not reproduce the golden traces \
         (tests/golden/data/{}.*):\n{}",
        s.name,
        s.name,
        problems.join("\n")
    );
}

fn check_restore(s: &'static Scenario) {
    let problems = restore_problems(s, recording(s));
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Today's state bytes, deserialized by the build under test, continue like the golden
/// trace (checked by continuing each golden hash from 10 s).
fn check_golden_state(s: &'static Scenario) {
    let r = recording(s);
    let g = golden(s);
    // bytes equal to this build's own were already restored into a fresh instance and
    // run (`Recording::fresh`): the same call sequence on the same bytes
    let rerun;
    let rows: &[Vec<f64>] = if g.state == r.state {
        &r.fresh
    } else {
        rerun = continue_from_bytes(s, &g.state, "golden-state").unwrap_or_else(|e| {
            panic!(
                "scenario `{}`: this build refuses the golden state bytes \
                 (tests/golden/data/{}.state, {}): {e}",
                s.name,
                s.name,
                format_of(&g.state)
            )
        });
        &rerun
    };
    let outputs = &Host::get().outputs;
    let mut problems = Vec::new();
    for (j, v) in outputs.iter().enumerate() {
        let Some(h) = g.hashes.iter().find(|h| h.name == v.name) else {
            problems.push(format!("output `{}` has no golden trace", v.name));
            continue;
        };
        let whole = fnv1a(h.to_save, rows.iter().map(|row| row[j]));
        let sample = g.first_differing_sample(&v.name, SAVE_AT + 1, |k| rows[k - SAVE_AT - 1][j]);
        if whole == h.whole && sample.is_none() {
            continue;
        }
        problems.push(match sample {
            Some((k, golden, now)) => format!(
                "`{}`: first differing sample {}{}: golden {}, now {}",
                v.name,
                at_row(k),
                agrees_before(k, SAVE_AT),
                show(golden),
                show(now)
            ),
            None => format!(
                "`{}`: every sample after 10 s agrees but the hash differs (between samples)",
                v.name
            ),
        });
    }
    if !problems.is_empty() {
        let own = if g.state == r.state {
            "the golden bytes equal this build's, so this is also the build's own \
             continuation from them"
                .to_string()
        } else {
            match first_difference(&r.rows, rows) {
                None => "it equals this build's continuation from its own bytes".to_string(),
                Some(d) => format!("it also differs from this build's own continuation, {d}"),
            }
        };
        panic!(
            "scenario `{}`: the golden state bytes (tests/golden/data/{}.state), restored by \
             this build into a fresh instance, do not continue like the golden trace ({own}):\n{}",
            s.name,
            s.name,
            problems.join("\n")
        );
    }
}

/// Format and version fields of a state record (magic, then a little-endian u16), for
/// messages only.
fn format_of(bytes: &[u8]) -> String {
    match (bytes.get(..8), bytes.get(8..10)) {
        (Some(magic), Some(v)) => format!(
            "magic {:?}, version {}",
            String::from_utf8_lossy(magic),
            u16::from_le_bytes([v[0], v[1]])
        ),
        _ => "too short for a header".into(),
    }
}

fn check_state_bytes(s: &'static Scenario) {
    let r = recording(s);
    if blessing() {
        return;
    }
    let g = golden(s);
    let changed = |what: String| -> String {
        format!(
            "scenario `{}`: the FMU state byte format changed (tests/golden/data/{}.state): \
             {what}.\nThe format is meant to stay. If the change is intended, give the format a \
             new version in the state encoder, re-bless with RAILRIDE_BLESS_GOLDEN=1 and note \
             the format version in the commit message.",
            s.name, s.name
        )
    };
    if r.state != g.state {
        let at = r.state.iter().zip(&g.state).position(|(a, b)| a != b);
        panic!(
            "{}",
            changed(format!(
                "the state this build serializes at 10 s is not byte-identical to the golden \
                 one: {} bytes ({}) against {} golden ({}), {}",
                r.state.len(),
                format_of(&r.state),
                g.state.len(),
                format_of(&g.state),
                match at {
                    Some(i) => format!(
                        "first difference at byte {i}: golden {:#04x}, now {:#04x}",
                        g.state[i], r.state[i]
                    ),
                    None => "one is a prefix of the other".into(),
                }
            ))
        );
    }
    // the golden state restored and saved again by this build gives the same bytes
    let mut i = Host::get().instance(&format!("golden-{}-resave", s.name));
    let st = i
        .deserialize(&g.state)
        .unwrap_or_else(|e| panic!("{}", changed(format!("the golden state is refused: {e}"))));
    i.set_state(&st);
    i.free_state(st);
    let again = i.get_state();
    let resaved = i.serialize(&again);
    i.free_state(again);
    assert!(
        resaved == g.state,
        "{}",
        changed(format!(
            "the golden state, restored and saved again by this build, gives other bytes \
             ({} bytes, {})",
            resaved.len(),
            format_of(&resaved)
        ))
    );
}

fn check_nontrivial(s: &'static Scenario) {
    let problems = nontrivial(s, recording(s));
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

macro_rules! golden_tests {
    ($($module:ident => $scenario:path),* $(,)?) => {$(
        mod $module {
            #[test]
            fn traces_match_golden() {
                super::check_traces(&$scenario)
            }
            #[test]
            fn restored_state_continues_bit_for_bit() {
                super::check_restore(&$scenario)
            }
            #[test]
            fn golden_state_bytes_restore_and_continue() {
                super::check_golden_state(&$scenario)
            }
            #[test]
            fn state_bytes_are_unchanged() {
                super::check_state_bytes(&$scenario)
            }
            #[test]
            fn recording_is_nontrivial() {
                super::check_nontrivial(&$scenario)
            }
        }
    )*};
}

golden_tests! {
    axles => crate::scenarios::AXLES,
    axle_ramps => crate::scenarios::AXLE_RAMPS,
    profile => crate::scenarios::PROFILE,
    harmonic => crate::scenarios::HARMONIC,
    random => crate::scenarios::RANDOM,
}

#[test]
fn the_data_directory_holds_the_files_of_every_scenario_and_nothing_else() {
    if blessing() {
        return; // being written
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/data");
    let mut found: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut expected: Vec<String> = ALL
        .iter()
        .flat_map(|s| ["hashes", "samples", "state"].map(|ext| format!("{}.{ext}", s.name)))
        .collect();
    expected.sort();
    assert_eq!(found, expected);
}
