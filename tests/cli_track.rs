//! `railride track`: the CSV of a random rail as the coach meets it, checked against the
//! library's rail (`RandomTrack`) and for its errors.

use railride::VehicleParams;
use railride::track::random::DEFAULT_SPACING_M;
use railride::track::{AxleOffsets, RandomTrack, TrackQuality, TrackSpectrum};
use std::process::Command;

fn railride() -> Command {
    Command::new(env!("CARGO_BIN_EXE_railride"))
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("railride-cli-track-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn track_csv_is_the_random_rail_under_the_leading_axle() {
    let dir = scratch("leading");
    let out = dir.join("rail.csv");
    let status = railride()
        .args([
            "track",
            "--speed-kmh",
            "180",
            "--duration",
            "2",
            "--step",
            "0.01",
        ])
        .args(["--track", "high", "--seed", "9", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    assert!(String::from_utf8_lossy(&status.stdout).contains("wrote 201 samples"));
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,distance_m,eta_m"));
    let d1 = AxleOffsets::from_params(&VehicleParams::default()).offsets_m()[0];
    let mut rail = RandomTrack::new(
        TrackSpectrum::ore_b176(TrackQuality::High),
        9,
        DEFAULT_SPACING_M,
    )
    .unwrap();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 201);
    for (k, r) in rows.iter().enumerate() {
        let s = 50.0 * (k as f64 * 0.01) + d1;
        assert!((r[1] - s).abs() < 1e-9, "distance {} vs {s}", r[1]);
        assert_eq!(r[2], rail.height_at(r[1]).unwrap());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_track_arguments_are_usage_errors_and_write_nothing() {
    let dir = scratch("bad");
    let out = dir.join("rail.csv");
    for args in [
        ["--speed-kmh", "200", "--duration", "1", "--step", "2"],
        ["--speed-kmh", "200", "--duration", "-1", "--step", "0.1"],
        ["--speed-kmh", "0", "--duration", "1", "--step", "0.1"],
    ] {
        let o = railride()
            .arg("track")
            .args(args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("is not allowed"), "{args:?}: {err}");
        assert!(!out.exists());
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "no temporaries left"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
