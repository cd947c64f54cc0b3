//! `railride study` on its defaults measured as a process, as a user runs it: spawn the
//! binary N times, print the median, quartiles and best wall time, and the load average
//! before and after (the machine is shared; a median under load is an upper bound).
//!
//! ```sh
//! cargo bench --bench study_process                        # 21 runs of this build
//! cargo bench --bench study_process -- --runs 41 --also /tmp/railride-before
//! ```
//!
//! `--also BINARY` measures another build of `railride` in the same run, interleaved run
//! by run with this one, so that a before/after comparison sees the same load. Each run
//! writes into its own scratch directory (all 7 files: CSV, SVG, flushed and renamed, as
//! the command does); `railride --version` is timed as well, the floor of process start.
//!
//! On a shared machine the wall time is mostly the share of the cores the process gets;
//! the mean CPU time per run (user + system, from the children's times in
//! /proc/self/stat, Linux) depends much less on the load, and on two idle cores the wall
//! time lies between half of it and all of it.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// Wall time [s] of one run; its CPU time is added to `cpu_s` when it can be read.
fn run_once(binary: &Path, args: &[&str], cpu_s: &mut Option<f64>) -> f64 {
    let before = children_cpu_s();
    let t = Instant::now();
    let status = Command::new(binary)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .expect("the binary runs");
    let elapsed = t.elapsed().as_secs_f64();
    assert!(status.success(), "{} {args:?} failed", binary.display());
    if let (Some(total), Some(a), Some(b)) = (cpu_s.as_mut(), before, children_cpu_s()) {
        *total += b - a;
    }
    elapsed
}

/// CPU time [s] of all waited-for children so far (user + system), from /proc/self/stat
/// (in USER_HZ = 100 ticks per second); `None` off Linux.
fn children_cpu_s() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // fields after the command name, which is in parentheses and may contain spaces
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    // cutime and cstime are fields 16 and 17 of the line, 14 and 15 after the name
    let ticks: f64 = fields.get(13)?.parse::<f64>().ok()? + fields.get(14)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn report(name: &str, times: &mut [f64]) {
    times.sort_by(f64::total_cmp);
    let n = times.len();
    println!(
        "{name:<40} median {:>7.1} ms   quartiles {:>7.1} - {:>7.1} ms   best {:>7.1} ms   ({n} runs)",
        times[n / 2] * 1e3,
        times[n / 4] * 1e3,
        times[3 * n / 4] * 1e3,
        times[0] * 1e3,
    );
}

fn main() {
    let mut runs = 21;
    let mut binaries: Vec<(String, PathBuf)> = vec![(
        "railride study (this build)".into(),
        PathBuf::from(env!("CARGO_BIN_EXE_railride")),
    )];
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--runs" => runs = args.next().and_then(|v| v.parse().ok()).expect("--runs N"),
            "--also" => {
                let path = PathBuf::from(args.next().expect("--also BINARY"));
                binaries.push((format!("railride study ({})", path.display()), path));
            }
            _ => {} // cargo bench passes --bench
        }
    }
    let scratch = std::env::temp_dir().join(format!("railride-process-{}", std::process::id()));
    println!("load average before: {}", load_average());
    let mut study_times = vec![Vec::with_capacity(runs); binaries.len()];
    let mut start_times = vec![Vec::with_capacity(runs); binaries.len()];
    let mut study_cpu = vec![children_cpu_s().map(|_| 0.0); binaries.len()];
    for (b, (_, binary)) in binaries.iter().enumerate() {
        // warm-up: page cache, output directory
        let out = scratch.join(format!("b{b}"));
        let out = out.to_str().expect("utf-8 path");
        run_once(binary, &["study", "--out", out], &mut None);
    }
    for _ in 0..runs {
        for (b, (_, binary)) in binaries.iter().enumerate() {
            let out = scratch.join(format!("b{b}"));
            let out = out.to_str().expect("utf-8 path");
            study_times[b].push(run_once(
                binary,
                &["study", "--out", out],
                &mut study_cpu[b],
            ));
            start_times[b].push(run_once(binary, &["--version"], &mut None));
        }
    }
    for (b, (name, _)) in binaries.iter().enumerate() {
        report(name, &mut study_times[b]);
        if let Some(cpu) = study_cpu[b] {
            println!(
                "  CPU time (user + system), mean of the runs  {:>7.1} ms",
                1e3 * cpu / runs as f64
            );
        }
        report("  railride --version (process start)", &mut start_times[b]);
    }
    println!("load average after: {}", load_average());
    let _ = std::fs::remove_dir_all(&scratch);
}
