//! `railride ride`, run as a user runs it: what it prints and writes is checked against
//! the library's ride engine and frequency-domain model run here, never against earlier
//! output of the command.

use std::fs;
use std::path::PathBuf;
use std::process::{Command, Output};

use railride::comfort::ComfortModel;
use railride::report::StagedOutput;
use railride::report::ride::{FrequencyDomain, RIDE_FILES, write_ride};
use railride::ride::{RideConfig, run_ride};
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Point, Vehicle, VehicleParams};

fn railride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railride"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).expect("utf-8")
}

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railride-ride-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// Printed with 6 decimals: equal to half a unit in the last place.
fn assert_printed(printed: &str, exact: f64) {
    let v: f64 = printed.parse().expect("a number");
    assert!(
        (v - exact).abs() <= 0.5e-6 + 1e-12,
        "printed {v}, library {exact}"
    );
}

#[test]
fn ride_prints_the_library_statistics_and_writes_its_time_history() {
    let dir = scratch("ok");
    let out = dir.join("out");
    let o = railride(&[
        "ride",
        "--speed-kmh",
        "160",
        "--zeta",
        "0.2",
        "--track",
        "high",
        "--duration",
        "30",
        "--seed",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let params = VehicleParams::default();
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::High);
    let mut config = RideConfig::new(160.0 / 3.6, 0.2, spectrum, 5);
    config.duration_s = 30.0;
    let ride = run_ride(&params, &config).unwrap();
    let freq =
        ComfortModel::standard(&Vehicle::new(&params).unwrap()).n_mv(160.0 / 3.6, 0.2, &spectrum);
    let stdout = text(&o.stdout);
    let rows: Vec<Vec<&str>> = stdout
        .lines()
        .skip_while(|l| !l.starts_with("point"))
        .skip(1)
        .take(3)
        .map(|l| l.split_whitespace().collect())
        .collect();
    for (i, p) in Point::ALL.iter().enumerate() {
        assert_eq!(rows[i][0], p.name());
        assert_printed(rows[i][1], ride.comfort[i].n_mv());
        assert_printed(rows[i][2], ride.comfort[i].n_gauss());
        assert_printed(rows[i][3], freq[i]);
    }
    assert!(stdout.contains("wrote 3 files"), "{stdout}");

    // ride.csv: every 10 ms, the library's samples bit for bit (shortest round-trip
    // formatting)
    let csv = fs::read_to_string(out.join("ride.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        railride::report::ride::RIDE_CSV_HEADER
    );
    let body: Vec<&str> = lines.collect();
    assert_eq!(body.len(), 3000);
    assert_eq!(ride.history.len(), 3000);
    for k in [0, 1234, 2999] {
        let v: Vec<f64> = body[k].split(',').map(|x| x.parse().unwrap()).collect();
        let s = &ride.history[k];
        let expected: Vec<f64> = [s.time_s, s.distance_m]
            .into_iter()
            .chain(s.heights_m)
            .chain(s.acc_m_per_s2)
            .chain(s.aw_m_per_s2)
            .collect();
        assert_eq!(v, expected, "row {k}");
    }
    for svg in ["aw_vs_time.svg", "aw_psd.svg"] {
        let t = fs::read_to_string(out.join(svg)).unwrap();
        assert!(
            t.starts_with("<svg") && t.trim_end().ends_with("</svg>"),
            "{svg}"
        );
        assert!(t.contains("a_w"), "{svg}");
    }
    let names: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names.len(), 3, "{names:?}");
    fs::remove_dir_all(&dir).unwrap();
}

fn assert_fails(tag: &str, args: &[&str], code: i32, needle: &str) {
    let dir = scratch(tag);
    let out = dir.join("out");
    let mut args: Vec<&str> = args.to_vec();
    let out_arg = out.to_str().unwrap().to_string();
    if !args.contains(&"--out") {
        args.extend(["--out", out_arg.as_str()]);
    }
    let o = railride(&args);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: stderr should name `{needle}`: {err}"
    );
    assert_eq!(text(&o.stdout), "", "nothing on stdout for {args:?}");
    if out.exists() {
        assert_eq!(
            fs::read_dir(&out).unwrap().count(),
            0,
            "{args:?} wrote files"
        );
    }
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_ride_arguments_are_named_and_write_nothing() {
    let base = ["ride", "--speed-kmh", "200", "--zeta", "0.15"];
    fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
        base.iter().chain(extra).copied().collect()
    }
    assert_fails("step", &with(&base, &["--step", "0"]), 2, "time step");
    assert_fails(
        "dur",
        &with(&base, &["--duration", "2"]),
        2,
        "ride duration",
    );
    assert_fails(
        "nan",
        &with(&base, &["--duration", "nan"]),
        2,
        "ride duration",
    );
    assert_fails("track", &with(&base, &["--track", "-1"]), 2, "roughness");
    assert_fails(
        "fast",
        &["ride", "--speed-kmh", "600", "--zeta", "0.15"],
        2,
        "speed",
    );
    assert_fails(
        "zeta",
        &["ride", "--speed-kmh", "200", "--zeta", "-0.1"],
        2,
        "zeta_c",
    );
    // an output path that is a file: exit 1 naming it
    let dir = scratch("file");
    let file = dir.join("plain-file");
    fs::write(&file, "x").unwrap();
    let o = railride(&with(
        &base,
        &["--duration", "5", "--out", file.to_str().unwrap()],
    ));
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("plain-file"),
        "{}",
        text(&o.stderr)
    );
    // a directory where a figure should go: nothing else appears
    let out = dir.join("out");
    fs::create_dir_all(out.join("aw_psd.svg")).unwrap();
    let o = railride(&with(
        &base,
        &["--duration", "5", "--out", out.to_str().unwrap()],
    ));
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("aw_psd.svg"),
        "{}",
        text(&o.stderr)
    );
    let left: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(left, ["aw_psd.svg"]);
    fs::remove_dir_all(&dir).unwrap();
}

/// `railride ride` streams ride.csv and gathers the figure's points as it runs; what it
/// writes is byte for byte what the library writes from a ride kept in memory (45 s: 4,500
/// samples, so the a_w figure draws bins of 3 samples).
#[test]
fn streamed_ride_files_equal_the_in_memory_ones() {
    let dir = scratch("stream");
    let (streamed, kept) = (dir.join("streamed"), dir.join("kept"));
    let o = railride(&[
        "ride",
        "--speed-kmh",
        "250",
        "--zeta",
        "0.12",
        "--duration",
        "45",
        "--seed",
        "3",
        "--out",
        streamed.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let params = VehicleParams::default();
    let mut config = RideConfig::new(
        250.0 / 3.6,
        0.12,
        TrackSpectrum::ore_b176(TrackQuality::Low),
        3,
    );
    config.duration_s = 45.0;
    let result = run_ride(&params, &config).unwrap();
    assert_eq!(result.history.len(), 4500);
    let model = ComfortModel::standard(&Vehicle::new(&params).unwrap());
    let freq = FrequencyDomain::of(&model, &config, &result);
    write_ride(&result, &freq, StagedOutput::new(&kept).unwrap()).unwrap();
    for name in RIDE_FILES {
        let (a, b) = (
            fs::read(streamed.join(name)).unwrap(),
            fs::read(kept.join(name)).unwrap(),
        );
        assert!(a == b, "{name} differs");
    }
    fs::remove_dir_all(&dir).unwrap();
}

/// The largest resident set of `railride ride` for `duration` seconds at 300 km/h [kB],
/// from the child's VmHWM (its high-water mark), read every millisecond while it runs.
#[cfg(target_os = "linux")]
fn ride_peak_rss_kb(tag: &str, duration: &str) -> u64 {
    let dir = scratch(tag);
    let mut child = Command::new(env!("CARGO_BIN_EXE_railride"))
        .args([
            "ride",
            "--speed-kmh",
            "300",
            "--zeta",
            "0.15",
            "--duration",
            duration,
            "--out",
            dir.join("out").to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    let status = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        // a zombie's status has no VmHWM: only readings of the live process count
        if let Some(kb) = fs::read_to_string(&status).ok().and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        }) {
            peak = peak.max(kb);
        }
        if let Some(exit) = child.try_wait().unwrap() {
            assert!(exit.success(), "ride of {duration} s failed");
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    fs::remove_dir_all(&dir).unwrap();
    peak
}

/// Memory does not grow with the ride's length: a long ride peaks within 1.2 x of a 10 s
/// ride. The long ride lasts `RAILRIDE_RIDE_RSS_LONG_S` seconds: 600 unless set (60,000
/// rows of ride.csv, about a second in plain `cargo test`); scripts/test.sh asks for an
/// hour. Keeping the time history, as the command did before it streamed, a 10 minute
/// ride peaked at 26 MB and an hour at 132 MB, against 6.5 MB for 10 s.
#[cfg(target_os = "linux")]
#[test]
fn ride_memory_does_not_grow_with_its_length() {
    let long_s = std::env::var("RAILRIDE_RIDE_RSS_LONG_S").unwrap_or_else(|_| "600".into());
    let short = ride_peak_rss_kb("rss-short", "10");
    let long = ride_peak_rss_kb("rss-long", &long_s);
    assert!(short > 1000, "a plausible reading: {short} kB");
    assert!(
        long as f64 <= 1.2 * short as f64,
        "{long_s} s: {long} kB, 10 s: {short} kB"
    );
}
