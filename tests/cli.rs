//! The `railride` command, run as a user runs it. Every number is checked against the
//! library computed here, never against earlier output of the command.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use railride::comfort::ComfortModel;
use railride::model::modes::modes;
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Point, Vehicle, VehicleParams};

fn railride(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railride"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("utf-8 stdout")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("utf-8 stderr")
}

/// A fresh, empty directory per test (tests run in parallel).
fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railride-cli-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn library_n_mv(
    params: &VehicleParams,
    speed_kmh: f64,
    zeta: f64,
    track: TrackQuality,
) -> [f64; 3] {
    let vehicle = Vehicle::new(params).unwrap();
    ComfortModel::standard(&vehicle).n_mv(speed_kmh / 3.6, zeta, &TrackSpectrum::ore_b176(track))
}

/// The `C x`, `B1 x`, `B2 x` lines, checked for exactly that shape.
fn parse_comfort_lines(text: &str) -> [f64; 3] {
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "exactly three lines: {text:?}");
    std::array::from_fn(|p| {
        let (name, value) = lines[p].split_once(' ').expect("`point value`");
        assert_eq!(name, Point::ALL[p].name());
        value.parse().expect("a number")
    })
}

/// Printed with 6 decimals: equal to half a unit in the last place.
fn assert_printed(printed: f64, exact: f64) {
    assert!(
        (printed - exact).abs() <= 0.5e-6 + 1e-12,
        "printed {printed}, library {exact}"
    );
}

#[test]
fn comfort_prints_three_lines_equal_to_the_library() {
    for (track_arg, track) in [
        ("low", TrackQuality::Low),
        ("high", TrackQuality::High),
        ("2e-6", TrackQuality::Custom(2e-6)),
    ] {
        let o = railride(&[
            "comfort",
            "--speed-kmh",
            "160",
            "--zeta",
            "0.2",
            "--track",
            track_arg,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let printed = parse_comfort_lines(&stdout(&o));
        let exact = library_n_mv(&VehicleParams::default(), 160.0, 0.2, track);
        for p in 0..3 {
            assert_printed(printed[p], exact[p]);
        }
    }
}

#[test]
fn comfort_json_parses_and_holds_full_precision() {
    let o = railride(&["comfort", "--speed-kmh", "250", "--zeta", "0.12", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    let exact = library_n_mv(&VehicleParams::default(), 250.0, 0.12, TrackQuality::Low);
    for point in Point::ALL {
        let got = v["n_mv"][point.name()].as_f64().expect("a number");
        assert!((got - exact[point as usize]).abs() <= 1e-12 * exact[point as usize]);
    }
    assert_eq!(v["speed_kmh"].as_f64(), Some(250.0));
    assert_eq!(v["zeta_c"].as_f64(), Some(0.12));
}

#[test]
fn modes_lists_the_seven_modes_of_the_library() {
    let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
    let exact = modes(&vehicle, &vehicle.matrices_for_zeta(0.15));
    assert_eq!(exact.len(), 7);

    let o = railride(&["modes"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 7, "{text}");
    for (row, mode) in rows.iter().zip(&exact) {
        let cols: Vec<&str> = row.split_whitespace().collect();
        let f: f64 = cols[1].parse().unwrap();
        let zeta: f64 = cols[2].parse().unwrap();
        assert!((f - mode.frequency_hz).abs() <= 0.5e-4 + 1e-12);
        assert!((zeta - mode.damping_ratio).abs() <= 0.5e-4 + 1e-12);
        assert!(row.ends_with(&mode.motion.to_string()), "{row}");
    }

    let o = railride(&["modes", "--zeta", "0.3", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let listed = v["modes"].as_array().unwrap();
    assert_eq!(listed.len(), 7);
    let exact = modes(&vehicle, &vehicle.matrices_for_zeta(0.3));
    for (m, e) in listed.iter().zip(&exact) {
        // serde_json parses floats to within an ulp or so.
        let f = m["frequency_hz"].as_f64().unwrap();
        assert!((f - e.frequency_hz).abs() <= 1e-14 * e.frequency_hz);
        assert_eq!(m["motion"].as_str(), Some(e.motion.to_string().as_str()));
    }
}

fn read_csv(path: &Path, header: &str) -> Vec<Vec<String>> {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(header), "header of {}", path.display());
    lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

fn num(s: &str) -> f64 {
    s.parse()
        .unwrap_or_else(|_| panic!("`{s}` is not a number"))
}

fn assert_no_temporaries(dir: &Path) {
    for entry in fs::read_dir(dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        assert!(!name.ends_with(".tmp"), "temporary left behind: {name}");
    }
}

const SVG_FILES: [&str; 4] = [
    "n_mv_vs_speed.svg",
    "optimal_zeta.svg",
    "minimum_n_mv.svg",
    "compromise.svg",
];

#[test]
fn study_writes_consistent_files() {
    let dir = scratch("study");
    let out = dir.join("results");
    let out_arg = out.to_str().unwrap();
    let o = railride(&[
        "study",
        "--speeds",
        "100:200:50",
        "--zetas",
        "0.1:0.3:0.1",
        "--out",
        out_arg,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Piped stderr: no progress bar, and nothing else to say on success.
    assert_eq!(stderr(&o), "");
    let summary = stdout(&o);
    assert!(
        summary.contains("minimax") && summary.contains("weighted_sum"),
        "{summary}"
    );
    assert!(
        summary.contains("max") && summary.contains("mean"),
        "{summary}"
    );

    let speeds = [100.0, 150.0, 200.0];
    let zetas = [0.1, 0.2, 0.3];
    let params = VehicleParams::default();

    let comfort = read_csv(&out.join("comfort.csv"), "speed_kmh,zeta,point,n_mv");
    assert_eq!(comfort.len(), 3 * 3 * 3);
    let mut grid = std::collections::HashMap::new();
    for row in &comfort {
        let (v, z, n) = (num(&row[0]), num(&row[1]), num(&row[3]));
        assert!(speeds.contains(&v) && zetas.contains(&z), "{row:?}");
        let point: Point = row[2].parse().unwrap();
        grid.insert((row[0].clone(), row[1].clone(), point), n);
    }
    assert_eq!(grid.len(), 27, "every speed x zeta x point once");
    let exact = library_n_mv(&params, 150.0, 0.2, TrackQuality::Low);
    for point in Point::ALL {
        assert_printed(
            grid[&("150".into(), "0.2".into(), point)],
            exact[point as usize],
        );
    }
    // The comfort command agrees with the study's row.
    let o = railride(&["comfort", "--speed-kmh", "150", "--zeta", "0.2"]);
    let single = parse_comfort_lines(&stdout(&o));
    for point in Point::ALL {
        assert_eq!(
            single[point as usize],
            grid[&("150".into(), "0.2".into(), point)]
        );
    }

    let optimum = read_csv(
        &out.join("optimum.csv"),
        "speed_kmh,point,zeta_opt,n_mv_min",
    );
    assert_eq!(optimum.len(), 3 * 3);
    let mut minima = std::collections::HashMap::new();
    for row in &optimum {
        let point: Point = row[1].parse().unwrap();
        let (z, n) = (num(&row[2]), num(&row[3]));
        assert!((0.1 - 1e-9..=0.3 + 1e-9).contains(&z), "{row:?}");
        for zeta in ["0.1", "0.2", "0.3"] {
            assert!(
                n <= grid[&(row[0].clone(), zeta.into(), point)] + 1e-6,
                "{row:?}"
            );
        }
        // The minimum is N_MV at the optimum, as the library computes it.
        let at_opt = library_n_mv(&params, num(&row[0]), z, TrackQuality::Low)[point as usize];
        assert!((n - at_opt).abs() <= 2e-6, "{row:?}: library {at_opt}");
        minima.insert((row[0].clone(), point), n);
    }

    let compromise = read_csv(
        &out.join("compromise.csv"),
        "criterion,zeta_c,speed_kmh,point,n_mv,n_mv_min,loss_percent",
    );
    assert_eq!(compromise.len(), 2 * 3 * 3);
    for row in &compromise {
        assert!(row[0] == "minimax" || row[0] == "weighted_sum", "{row:?}");
        let (zeta_c, n, n_min, loss) = (num(&row[1]), num(&row[4]), num(&row[5]), num(&row[6]));
        let point: Point = row[3].parse().unwrap();
        assert_eq!(n_min, minima[&(row[2].clone(), point)]);
        let exact = library_n_mv(&params, num(&row[2]), zeta_c, TrackQuality::Low)[point as usize];
        assert!((n - exact).abs() <= 1e-5, "{row:?}: library {exact}");
        assert!(n >= n_min - 1e-6 && loss >= -1e-3, "{row:?}");
        assert!((loss - 100.0 * (n / n_min - 1.0)).abs() <= 1e-3, "{row:?}");
    }

    for name in SVG_FILES {
        let svg = fs::read_to_string(out.join(name)).unwrap();
        assert!(svg.trim_start().starts_with("<svg"), "{name}");
        assert!(svg.trim_end().ends_with("</svg>"), "{name}");
        assert!(
            svg.contains("<polyline") || svg.contains("<path"),
            "{name} has curves"
        );
    }
    assert_no_temporaries(&out);
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn parameter_file_changes_the_vehicle() {
    let dir = scratch("params");
    let file = dir.join("heavy.json");
    fs::write(&file, r#"{ "carbody_mass_kg": 40000 }"#).unwrap();
    let o = railride(&[
        "comfort",
        "--speed-kmh",
        "200",
        "--zeta",
        "0.15",
        "--params",
        file.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let params = VehicleParams {
        carbody_mass_kg: 40000.0,
        ..VehicleParams::default()
    };
    let exact = library_n_mv(&params, 200.0, 0.15, TrackQuality::Low);
    let default = library_n_mv(&VehicleParams::default(), 200.0, 0.15, TrackQuality::Low);
    assert!((exact[0] - default[0]).abs() > 1e-3, "the file must matter");
    for (printed, exact) in parse_comfort_lines(&stdout(&o)).iter().zip(exact) {
        assert_printed(*printed, exact);
    }
    // `params` writes a file that reads back to the same vehicle.
    let o = railride(&["params", "--params", file.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(VehicleParams::from_json(&stdout(&o)).unwrap(), params);
    fs::remove_dir_all(&dir).unwrap();
}

/// Runs a failing command whose output would go to a fresh `out` directory and checks the
/// exit status, that stderr names the problem, and that no file was written.
fn assert_fails(tag: &str, args: &[&str], code: i32, needle: &str) {
    let dir = scratch(tag);
    let out = dir.join("out");
    let out_arg = out.to_str().unwrap().to_string();
    // A study writes into `out`, on a small grid unless the test gives its own.
    let mut args: Vec<&str> = args.to_vec();
    if args[0] == "study" {
        for (flag, value) in [
            ("--out", out_arg.as_str()),
            ("--speeds", "100:120:10"),
            ("--zetas", "0.1:0.2:0.1"),
        ] {
            if !args.contains(&flag) {
                args.extend([flag, value]);
            }
        }
    }
    let o = railride(&args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: stderr should name `{needle}`: {err}"
    );
    assert!(err.starts_with("error: "), "{err}");
    assert_eq!(stdout(&o), "", "nothing on stdout for {args:?}");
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
fn bad_grids_are_rejected_before_any_output() {
    assert_fails(
        "speeds-order",
        &["study", "--speeds", "300:50:1"],
        2,
        "grid end = 50",
    );
    assert_fails(
        "zetas-nan",
        &["study", "--zetas", "a:b:c"],
        2,
        "`a` is not a number",
    );
    assert_fails(
        "zetas-neg",
        &["study", "--zetas", "-0.1:0.3:0.1"],
        2,
        "zeta_c = -0.1",
    );
    assert_fails("speed-zero", &["study", "--speeds", "0:100:10"], 2, "speed");
    assert_fails(
        "step",
        &["study", "--speeds", "50:100:7"],
        2,
        "grid step = 7",
    );
    assert_fails(
        "range",
        &["study", "--compromise-range", "400:500"],
        2,
        "compromise speed range",
    );
    assert_fails(
        "weights",
        &["study", "--weights", "1,1"],
        2,
        "three weights",
    );
    assert_fails(
        "weights-neg",
        &["study", "--weights", "1,-1,1"],
        2,
        "weight B1 = -1",
    );
}

#[test]
fn bad_values_are_named() {
    assert_fails(
        "zeta",
        &["comfort", "--speed-kmh", "100", "--zeta", "-1"],
        2,
        "zeta_c = -1 is not allowed",
    );
    assert_fails(
        "speed",
        &["comfort", "--speed-kmh", "-5", "--zeta", "0.1"],
        2,
        "speed [km/h] = -5",
    );
    assert_fails("missing", &["comfort", "--zeta", "0.1"], 2, "--speed-kmh");
    assert_fails(
        "track",
        &[
            "comfort",
            "--speed-kmh",
            "100",
            "--zeta",
            "0.1",
            "--track",
            "medium",
        ],
        2,
        "medium",
    );
    assert_fails("track-study", &["study", "--track", "bumpy"], 2, "bumpy");
    assert_fails(
        "track-neg",
        &[
            "comfort",
            "--speed-kmh",
            "100",
            "--zeta",
            "0.1",
            "--track",
            "-1e-6",
        ],
        2,
        "roughness",
    );
    assert_fails("modes-zeta", &["modes", "--zeta", "nan"], 2, "zeta_c");
}

#[test]
fn bad_parameter_files_are_named() {
    let dir = scratch("bad-params");
    let negative = dir.join("negative.json");
    fs::write(&negative, r#"{ "carbody_mass_kg": -1 }"#).unwrap();
    let unknown = dir.join("unknown.json");
    fs::write(&unknown, r#"{ "carbody_mas_kg": 30000 }"#).unwrap();
    let broken = dir.join("broken.json");
    fs::write(&broken, "{ carbody_mass_kg: ").unwrap();
    let missing = dir.join("missing.json");
    for command in ["study", "comfort", "modes"] {
        let base: Vec<&str> = match command {
            "comfort" => vec!["comfort", "--speed-kmh", "100", "--zeta", "0.1"],
            c => vec![c],
        };
        for (tag, file, needle) in [
            ("negative", &negative, "carbody_mass_kg = -1"),
            ("unknown", &unknown, "carbody_mas_kg"),
            ("broken", &broken, "broken.json"),
            ("missing", &missing, "missing.json"),
        ] {
            let mut args = base.clone();
            args.extend(["--params", file.to_str().unwrap()]);
            assert_fails(&format!("{command}-{tag}"), &args, 1, needle);
        }
    }
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_failed_write_leaves_no_output_and_no_temporaries() {
    let dir = scratch("blocked");
    let out = dir.join("out");
    // A directory where the last figure should go: the study computes, then cannot
    // replace it, and must not leave the CSV files looking like a finished run.
    fs::create_dir_all(out.join("compromise.svg")).unwrap();
    let o = railride(&[
        "study",
        "--speeds",
        "100:120:10",
        "--zetas",
        "0.1:0.2:0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("compromise.svg"), "{}", stderr(&o));
    let left: Vec<String> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(left, vec!["compromise.svg".to_string()]);

    // An output path that is a file.
    let file = dir.join("plain-file");
    fs::write(&file, "x").unwrap();
    let o = railride(&[
        "study",
        "--speeds",
        "100",
        "--zetas",
        "0.1",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("plain-file"), "{}", stderr(&o));
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_single_point_study_still_plots() {
    let dir = scratch("single");
    let out = dir.join("out");
    let o = railride(&[
        "study",
        "--speeds",
        "120",
        "--zetas",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        read_csv(&out.join("comfort.csv"), "speed_kmh,zeta,point,n_mv").len(),
        3
    );
    for name in SVG_FILES {
        assert!(
            fs::read_to_string(out.join(name))
                .unwrap()
                .trim_end()
                .ends_with("</svg>")
        );
    }
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_default_study_runs_the_library_default_grid() {
    let dir = scratch("default");
    let out = dir.join("results");
    let o = railride(&["study", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let config = railride::study::StudyConfig::default();
    let (speeds, zetas) = (config.speeds_kmh.values(), config.zetas.values());
    let comfort = read_csv(&out.join("comfort.csv"), "speed_kmh,zeta,point,n_mv");
    assert_eq!(comfort.len(), speeds.len() * zetas.len() * 3);
    assert_eq!(num(&comfort[0][0]), speeds[0]);
    assert_eq!(num(&comfort[0][1]), zetas[0]);
    let last = comfort.last().unwrap();
    assert_eq!(num(&last[0]), speeds[speeds.len() - 1]);
    assert_eq!(num(&last[1]), zetas[zetas.len() - 1]);
    // Every grid zeta prints as written: 0.08, not 0.08000000000000002.
    assert!(
        comfort.iter().all(|r| r[1].len() <= 4),
        "zeta columns as given by the grid"
    );
    let (lo, hi) = config.compromise_range_kmh;
    let in_range = speeds.iter().filter(|&&v| v >= lo && v <= hi).count();
    let compromise = read_csv(
        &out.join("compromise.csv"),
        "criterion,zeta_c,speed_kmh,point,n_mv,n_mv_min,loss_percent",
    );
    assert_eq!(compromise.len(), 2 * in_range * 3);
    assert_no_temporaries(&out);
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_optimum_on_the_grid_bound_is_noted() {
    // At C and 200 km/h N_MV rises over 0.30..0.40 (checked with the library), so the
    // minimiser is stopped by the lower end of this grid.
    let params = VehicleParams::default();
    let at = |z| library_n_mv(&params, 200.0, z, TrackQuality::Low)[Point::C as usize];
    assert!(at(0.30) < at(0.35) && at(0.35) < at(0.40));
    let dir = scratch("bound");
    let out = dir.join("out");
    let o = railride(&[
        "study",
        "--speeds",
        "200",
        "--zetas",
        "0.3:0.4:0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains(
            "note: at C the optimum lies on the lower end of the damping grid (zeta = 0.3)"
        ),
        "{text}"
    );
    let optimum = read_csv(
        &out.join("optimum.csv"),
        "speed_kmh,point,zeta_opt,n_mv_min",
    );
    assert!((num(&optimum[0][2]) - 0.3).abs() < 1e-3, "{:?}", optimum[0]);
    fs::remove_dir_all(&dir).unwrap();
}
