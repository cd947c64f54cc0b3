//! `fmi2DeSerializeFMUstate` with damaged data: every truncation, extensions, every single
//! bit flipped, and well-formed records (checksum recomputed here) with a wrong magic,
//! version, state, flag, count, non-finite value or invalid parameter. Each is refused
//! with a log line naming the problem; a NULL slot stays NULL, an existing state keeps
//! its bytes, and the instance is unchanged: after `fmi2SetFMUstate` with a state saved
//! before, it runs bit for bit like an instance that never saw the damaged data.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::fmi::variables::table;
use railride::fmi2::machine::State;
use std::ffi::c_char;

fn all_vrs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.var_type == railride::fmi::variables::VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// Every variable after each of `n` steps from step `k0` with a harmonic track.
fn run(i: &Instance, k0: usize, n: usize) -> Vec<u64> {
    let vrs = all_vrs();
    let eta: Vec<u32> = table()
        .iter()
        .filter(|v| v.causality == railride::fmi::variables::Causality::Input)
        .map(|v| v.vr)
        .take(4)
        .collect();
    let mut y = vec![0.0; vrs.len()];
    let mut all = Vec::new();
    // SAFETY: valid pointers and lengths.
    unsafe {
        for k in k0..k0 + n {
            let t = k as f64 * 1e-3;
            let e: Vec<f64> = (0..4).map(|j| 2e-3 * (11.0 * t + j as f64).cos()).collect();
            assert_eq!((i.api.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), 0);
            assert_eq!((i.api.do_step)(i.c, t, 1e-3, 1), 0);
            assert_eq!(
                (i.api.get_real)(i.c, vrs.as_ptr(), vrs.len(), y.as_mut_ptr()),
                0
            );
            all.extend(y.iter().map(|v| v.to_bits()));
        }
    }
    all
}

/// The format's checksum (FNV-1a 64 of everything before it), written out independently.
fn reseal(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in &bytes[..n] {
        h = (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
    }
    bytes[n..].copy_from_slice(&h.to_le_bytes());
}

fn as_c(b: &[u8]) -> Vec<c_char> {
    b.iter().map(|x| *x as c_char).collect()
}

#[test]
fn damaged_serialized_states_are_refused_and_change_nothing() {
    let api = library();
    let reference = {
        let i = Instance::in_state(&api, State::StepComplete);
        run(&i, 0, 300)
    };
    let i = Instance::in_state(&api, State::StepComplete);
    let first = run(&i, 0, 100);
    let vrs = all_vrs();
    let read = |i: &Instance| {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: valid pointers and lengths.
        assert_eq!(
            unsafe { (api.get_real)(i.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            0
        );
        v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    let mut saved: C = std::ptr::null_mut();
    let mut size = 0;
    let mut good: Vec<u8>;
    // SAFETY: valid pointers and lengths.
    unsafe {
        assert_eq!((api.get_state)(i.c, &mut saved), 0);
        assert_eq!((api.state_size)(i.c, saved, &mut size), 0);
        let mut buf = vec![0 as c_char; size];
        assert_eq!((api.serialize)(i.c, saved, buf.as_mut_ptr(), size), 0);
        good = buf.iter().map(|b| *b as u8).collect();
    }
    let before = read(&i);
    // a second, existing state: a refused deserialization into it keeps its bytes
    let mut other: C = std::ptr::null_mut();
    // SAFETY: valid pointers.
    unsafe { assert_eq!((api.get_state)(i.c, &mut other), 0) };
    let bytes_of = |s: C| {
        let mut b = vec![0 as c_char; size];
        // SAFETY: a live state and `size` bytes.
        assert_eq!(unsafe { (api.serialize)(i.c, s, b.as_mut_ptr(), size) }, 0);
        b
    };
    let other_bytes = bytes_of(other);

    let mut damaged: Vec<(String, Vec<u8>, &str)> = Vec::new();
    for len in 0..size {
        let why = if len < 24 {
            "shorter than the header"
        } else {
            " bytes"
        };
        damaged.push((format!("truncated to {len}"), good[..len].to_vec(), why));
    }
    for extra in 1..=64 {
        let mut b = good.clone();
        b.extend((0..extra).map(|k| k as u8));
        damaged.push((format!("extended by {extra}"), b, " bytes"));
    }
    for bit in 0..size * 8 {
        let mut b = good.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        damaged.push((
            format!("bit {bit} flipped"),
            b,
            "serialized FMU state rejected",
        ));
    }
    let sealed = |what: &str, edit: &dyn Fn(&mut Vec<u8>), why: &'static str| {
        let mut b = good.clone();
        edit(&mut b);
        reseal(&mut b);
        (what.to_string(), b, why)
    };
    let version = u16::from_le_bytes([good[8], good[9]]);
    let value_at = |k: usize| 16 + 8 * k;
    let mut crafted = vec![
        sealed(
            "wrong magic",
            &|b| b[..8].copy_from_slice(b"RRFMU1ST"),
            "does not start with",
        ),
        sealed("zero magic", &|b| b[..8].fill(0), "does not start with"),
        sealed(
            "next version",
            &|b| b[8..10].copy_from_slice(&(version + 1).to_le_bytes()),
            "format version",
        ),
        sealed("version 0", &|b| b[8..10].fill(0), "format version 0"),
        sealed(
            "version 0xffff",
            &|b| b[8..10].fill(0xff),
            "format version 65535",
        ),
        sealed("unknown flags", &|b| b[11] = 0x80, "unknown flags"),
        sealed(
            "one value more",
            &|b| b[12] = b[12].wrapping_add(1),
            "values, version",
        ),
        sealed(
            "negative first parameter",
            &|b| {
                let at = value_at(0);
                b[at..at + 8].copy_from_slice(&(-1.0f64).to_le_bytes())
            },
            "is not allowed",
        ),
    ];
    // Model Exchange's event and continuous-time modes (10, 11) are no Co-Simulation states
    for s in [0u8, 4, 8, 9, 10, 11, 12, 255] {
        crafted.push(sealed(
            &format!("state byte {s}"),
            &move |b: &mut Vec<u8>| b[10] = s,
            "is not a savable CoSimulation state",
        ));
    }
    crafted.push(sealed(
        "continuous-time flag without its block",
        &|b| b[11] |= 2,
        "and a continuous-time block",
    ));
    // the number of f64 values, from the header (a format may have more after them)
    let n_values = u32::from_le_bytes(good[12..16].try_into().unwrap()) as usize;
    for k in 0..n_values {
        for (name, x) in [("NaN", f64::NAN), ("inf", f64::INFINITY)] {
            crafted.push(sealed(
                &format!("value {k} {name}"),
                &move |b: &mut Vec<u8>| {
                    let at = value_at(k);
                    b[at..at + 8].copy_from_slice(&x.to_le_bytes())
                },
                "is not finite",
            ));
        }
    }
    damaged.extend(crafted);
    let mut refused = 0;
    for (what, bytes, why) in &damaged {
        let data = as_c(bytes);
        for into_existing in [false, true] {
            let mut slot: C = if into_existing {
                other
            } else {
                std::ptr::null_mut()
            };
            let from = i.log.lock().unwrap().len();
            // SAFETY: `data.len()` readable bytes; the slot NULL or a live state.
            let st = unsafe { (api.deserialize)(i.c, data.as_ptr(), data.len(), &mut slot) };
            assert_eq!(st, ERROR, "{what} was accepted");
            let log = i.log.lock().unwrap()[from..].to_vec();
            assert!(
                log.len() == 1 && log[0].1 == "logStatusError" && log[0].2.contains(why),
                "{what}: expected `{why}`, got {log:?}"
            );
            if into_existing {
                assert_eq!(slot, other, "{what}: the slot changed");
            } else {
                assert!(slot.is_null(), "{what}: a state was created");
            }
            refused += 1;
        }
    }
    assert_eq!(
        bytes_of(other),
        other_bytes,
        "a refused deserialization changed a state"
    );
    assert_eq!(
        read(&i),
        before,
        "a refused deserialization changed the instance"
    );
    // the good bytes are still accepted, and restoring continues the untouched run
    // SAFETY: valid pointers.
    unsafe {
        let data = as_c(&good);
        let mut copy: C = std::ptr::null_mut();
        assert_eq!((api.deserialize)(i.c, data.as_ptr(), size, &mut copy), 0);
        assert_eq!((api.set_state)(i.c, copy), 0);
        assert_eq!((api.free_state)(i.c, &mut copy), 0);
        assert_eq!((api.free_state)(i.c, &mut other), 0);
    }
    let second = run(&i, 100, 200);
    assert_eq!(
        [first, second].concat(),
        reference,
        "differs from the untouched run"
    );
    good.clear();
    // SAFETY: a live state, freed once.
    assert_eq!(unsafe { (api.free_state)(i.c, &mut saved) }, 0);
    println!(
        "corrupt states: {} damaged records ({} deserializations) refused, instance unchanged",
        damaged.len(),
        refused
    );
    common::figures::check_readme("damaged serialized states refused", damaged.len() as u64);
    drop(i);
}

/// Well-formed records (checksum recomputed) with values no fmi2SetReal or
/// fmi2SetupExperiment could have made: refused when deserialized. The offsets are found
/// by searching for distinctive values, not taken from the format.
#[test]
fn sealed_states_with_impossible_values_are_refused() {
    let api = library();
    let i = Instance::new(&api);
    let eta = table()
        .iter()
        .find(|v| {
            v.binding
                == railride::fmi::variables::Binding::Input(railride::coach::Input::AxleHeight(
                    railride::model::parts::Axle::A1,
                ))
        })
        .unwrap()
        .vr;
    let (start, stop, marker) = (0.25, 7.77, 1.234_567_89e-4);
    let mut good = Vec::new();
    // SAFETY: valid pointers and lengths.
    unsafe {
        assert_eq!((api.setup_experiment)(i.c, 0, 0.0, start, 1, stop), 0);
        assert_eq!((api.enter)(i.c), 0);
        assert_eq!((api.set_real)(i.c, &eta, 1, &marker), 0);
        assert_eq!((api.exit)(i.c), 0);
        let mut s: C = std::ptr::null_mut();
        let mut size = 0;
        assert_eq!((api.get_state)(i.c, &mut s), 0);
        assert_eq!((api.state_size)(i.c, s, &mut size), 0);
        let mut b = vec![0 as c_char; size];
        assert_eq!((api.serialize)(i.c, s, b.as_mut_ptr(), size), 0);
        assert_eq!((api.free_state)(i.c, &mut s), 0);
        good.extend(b.iter().map(|x| *x as u8));
    }
    // every place the value is kept (an input may be kept twice)
    let find = |x: f64| {
        let pattern = x.to_le_bytes();
        let at: Vec<usize> = (0..good.len() - 8)
            .filter(|k| good[*k..k + 8] == pattern)
            .collect();
        assert!(!at.is_empty(), "{x} is not in the state");
        at
    };
    let rows = [
        (find(marker), 5.0f64, "track.eta_1 = 5 is not allowed"),
        (find(marker), -1.0, "track.eta_1 = -1 is not allowed"),
        (
            find(stop),
            0.1,
            "stop time 0.1 s is before the start time 0.25 s",
        ),
    ];
    for (at, x, why) in rows {
        let mut b = good.clone();
        for k in at {
            b[k..k + 8].copy_from_slice(&x.to_le_bytes());
        }
        reseal(&mut b);
        let data = as_c(&b);
        let mut slot: C = std::ptr::null_mut();
        let from = i.log.lock().unwrap().len();
        // SAFETY: `data.len()` readable bytes and a NULL slot.
        let st = unsafe { (api.deserialize)(i.c, data.as_ptr(), data.len(), &mut slot) };
        assert_eq!(st, ERROR, "{why}: accepted");
        assert!(slot.is_null());
        let log = i.log.lock().unwrap()[from..].to_vec();
        assert!(log.len() == 1 && log[0].2.contains(why), "{why}: {log:?}");
    }
    // the untouched bytes are accepted
    let data = as_c(&good);
    let mut slot: C = std::ptr::null_mut();
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            (api.deserialize)(i.c, data.as_ptr(), data.len(), &mut slot),
            0
        );
        assert_eq!((api.free_state)(i.c, &mut slot), 0);
    }
    drop(i);
}

/// A Model Exchange state (in continuous-time mode, after integrator steps on the random
/// rail, with a block closed): every truncation and bit flip refused, and resealed
/// records with a Co-Simulation state byte, without the continuous-time flag or with a
/// damaged continuous-time block; the instance unchanged and still integrating.
#[test]
fn damaged_model_exchange_states_are_refused() {
    let api = library();
    let i = Instance::in_state_of(
        &api,
        railride::fmi2::machine::Interface::ModelExchange,
        State::ContinuousTimeMode,
    );
    let vrs = all_vrs();
    let (mut x, mut dx) = ([0.0; NX], [0.0; NX]);
    // SAFETY: valid pointers and lengths throughout.
    let (good, saved) = unsafe {
        for k in 0..200 {
            assert_eq!((api.get_continuous_states)(i.c, x.as_mut_ptr(), NX), 0);
            assert_eq!((api.get_derivatives)(i.c, dx.as_mut_ptr(), NX), 0);
            for (x, d) in x.iter_mut().zip(dx) {
                *x += 1e-3 * d;
            }
            assert_eq!((api.set_time)(i.c, (k + 1) as f64 * 1e-3), 0);
            assert_eq!((api.set_continuous_states)(i.c, x.as_ptr(), NX), 0);
            let (mut e, mut t) = (0, 0);
            assert_eq!((api.completed_integrator_step)(i.c, 1, &mut e, &mut t), 0);
        }
        let mut saved: C = std::ptr::null_mut();
        let mut size = 0;
        assert_eq!((api.get_state)(i.c, &mut saved), 0);
        assert_eq!((api.state_size)(i.c, saved, &mut size), 0);
        let mut buf = vec![0 as c_char; size];
        assert_eq!((api.serialize)(i.c, saved, buf.as_mut_ptr(), size), 0);
        (buf.iter().map(|b| *b as u8).collect::<Vec<u8>>(), saved)
    };
    assert_eq!(
        good[11] & 2,
        2,
        "a Model Exchange state has the continuous-time block"
    );
    let read = || {
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: valid pointers and lengths.
        assert_eq!(
            unsafe { (api.get_real)(i.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            0
        );
        v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    let before = read();
    let mut damaged: Vec<(String, Vec<u8>, &str)> = Vec::new();
    for len in 0..good.len() {
        damaged.push((
            format!("truncated to {len}"),
            good[..len].to_vec(),
            "rejected",
        ));
    }
    for bit in 0..good.len() * 8 {
        let mut b = good.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        damaged.push((format!("bit {bit} flipped"), b, "rejected"));
    }
    let sealed = |what: &str, edit: &dyn Fn(&mut Vec<u8>), why: &'static str| {
        let mut b = good.clone();
        edit(&mut b);
        reseal(&mut b);
        (what.to_string(), b, why)
    };
    // the continuous-time block: after the drive block, whose length follows the values
    let n_values = u32::from_le_bytes(good[12..16].try_into().unwrap()) as usize;
    let drive_len_at = 16 + 8 * n_values;
    let drive_len = u32::from_le_bytes(good[drive_len_at..drive_len_at + 4].try_into().unwrap());
    let block = drive_len_at + 4 + drive_len as usize + 4;
    assert_eq!(&good[block..block + 4], b"RCT1");
    damaged.extend([
        sealed(
            "Co-Simulation state byte",
            &|b| b[10] = 3,
            "is not a savable ModelExchange state",
        ),
        sealed("flag cleared", &|b| b[11] &= !2, " bytes"),
        sealed("block tag", &|b| b[block] = b'X', "continuous-time part"),
        sealed(
            "committed time NaN",
            &|b| b[block + 4..block + 12].copy_from_slice(&f64::NAN.to_le_bytes()),
            "last completed step time",
        ),
    ]);
    for (what, bytes, why) in &damaged {
        let data = as_c(bytes);
        let mut slot: C = std::ptr::null_mut();
        let from = i.log.lock().unwrap().len();
        // SAFETY: `data.len()` readable bytes and a NULL slot.
        let st = unsafe { (api.deserialize)(i.c, data.as_ptr(), data.len(), &mut slot) };
        assert_eq!(st, ERROR, "{what} was accepted");
        assert!(slot.is_null(), "{what}: a state was created");
        let log = i.log.lock().unwrap()[from..].to_vec();
        assert!(
            log.len() == 1 && log[0].2.contains(why),
            "{what}: expected `{why}`, got {log:?}"
        );
    }
    // SAFETY: a live state; then the instance integrates on.
    unsafe {
        assert_eq!((api.set_state)(i.c, saved), 0);
        assert_eq!(read(), before);
        assert_eq!((api.get_derivatives)(i.c, dx.as_mut_ptr(), NX), 0);
        let mut saved = saved;
        assert_eq!((api.free_state)(i.c, &mut saved), 0);
    }
    println!("Model Exchange: {} damaged states refused", damaged.len());
    common::figures::check_readme(
        "damaged Model Exchange states refused",
        damaged.len() as u64,
    );
    drop(i);
}
