"""An external track model: a measured-style irregularity from a CSV file, fed to the FMU.

The CSV holds the irregularity under the leading axle against time (as a track recording
car would give it): `time_s,distance_m,eta_m`. Without --csv the script writes one with the
library (`railride track`, a random ORE B176 rail). It then rides the FMU twice:

1. `track.source` = axles: the master applies the axle delays itself. Axle j stands
   d_j ahead of the carbody centre, so it meets the rail (d_1 - d_j) / V after the leading
   axle: eta_j(t) = eta(t - (d_1 - d_j) / V), linear between the samples, the first value
   before the record starts. The four signals go to `track.eta_1..4` through fmpy's
   `input=` (a structured array with a `time` column).
2. `track.source` = profile: only `track.eta` (the leading axle) is given; the FMU records
   it against the distance it integrates from `vehicle.speed` and replays it to the
   trailing axles, linear in distance between the recorded points.

At a constant speed both are the same piecewise-linear rail, so the results agree to
rounding when the CSV is sampled on the communication grid. They differ slightly in the
arithmetic: the master computes t - (d_1 - d_j) / V in time, the FMU s - (d_1 - d_j) in
a distance it accumulates step by step, and fmpy evaluates its input table by its own
interpolation at each communication point. With a CSV coarser than the step, fmpy
interpolates the leading input between samples and the FMU's delay line interpolates
between the steps, which are different knots: the difference is then of the order of
the rail's curvature times the sample spacing squared.

    python examples/python/external_track.py [--fmu ...] [--railride target/release/railride] [--csv FILE]
"""
import argparse
import json
import os
import subprocess
import tempfile

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINTS = ["C", "B1", "B2"]
OUTPUTS = [f"comfort.aw_{p}" for p in POINTS] + [f"carbody.acc_{p}" for p in POINTS]


def axle_offsets(md):
    """d_j [m], axle 1 first, from the FMU's geometry parameters."""
    start = {v.name: v.start for v in md.modelVariables}
    a_c = 0.5 * float(start["geometry.pivot_spacing"])
    a_b = 0.5 * float(start["geometry.wheelbase"])
    return np.array([a_c + a_b, a_c - a_b, -(a_c - a_b), -(a_c + a_b)])


def signals(columns):
    """fmpy's input format: a structured array, `time` first."""
    table = np.zeros(len(columns["time"]), dtype=[(n, np.float64) for n in columns])
    for n, values in columns.items():
        table[n] = values
    return table


def ride(fmu, source, speed, inputs, stop, step):
    return simulate_fmu(
        fmu,
        stop_time=stop,
        step_size=step,
        output_interval=step,
        start_values={"track.source": source, "vehicle.speed": speed},
        input=inputs,
        output=OUTPUTS,
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "railride.fmu"))
    parser.add_argument("--railride", default=os.path.join(ROOT, "target", "release", "railride"),
                        help="the railride command, to write the CSV")
    parser.add_argument("--csv", help="an existing time_s,distance_m,eta_m file")
    parser.add_argument("--speed-kmh", type=float, default=200.0)
    parser.add_argument("--duration", type=float, default=20.0, help="[s]")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--csv-step", type=float, help="sample spacing of the written CSV [s] (default: --step)")
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args()
    speed = args.speed_kmh / 3.6

    csv = args.csv
    if csv is None:
        csv = os.path.join(tempfile.mkdtemp(prefix="railride-track-"), "track.csv")
        subprocess.run(
            [args.railride, "track", "--speed-kmh", repr(args.speed_kmh), "--duration", repr(args.duration),
             "--step", repr(args.csv_step or args.step), "--track", "low", "--seed", str(args.seed),
             "--out", csv],
            check=True, stdout=subprocess.DEVNULL,
        )
    record = np.genfromtxt(csv, delimiter=",", names=True)
    t_rec, eta = record["time_s"], record["eta_m"]

    md = read_model_description(args.fmu)
    d = axle_offsets(md)
    grid = np.arange(int(round(args.duration / args.step)) + 1) * args.step
    axles = {"time": grid}
    for j in range(4):
        axles[f"track.eta_{j + 1}"] = np.interp(grid - (d[0] - d[j]) / speed, t_rec, eta)
    by_axles = ride(args.fmu, 1, speed, signals(axles), args.duration, args.step)
    by_profile = ride(args.fmu, 2, speed, signals({"time": t_rec, "track.eta": eta}), args.duration, args.step)

    report = {"csv": csv, "samples": len(t_rec), "speed_kmh": args.speed_kmh, "duration_s": args.duration}
    for name in OUTPUTS:
        a, b = by_axles[name], by_profile[name]
        rms = float(np.sqrt(np.mean(a ** 2)))
        report[name] = {
            "rms_axles": rms,
            "rms_profile": float(np.sqrt(np.mean(b ** 2))),
            "max_difference_over_rms": float(np.max(np.abs(a - b)) / rms),
        }
    report["max_difference_over_rms"] = max(report[n]["max_difference_over_rms"] for n in OUTPUTS)
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
