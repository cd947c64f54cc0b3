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

Both routes give the FMU ramps (first-order hold): fmpy passes the slope of its input
table with each value (`set_input_derivatives=True`), the FMU ramps the trailing axles
between the delayed heights at the two ends of each step. At a constant speed and with
the CSV sampled on the communication grid they are then the same piecewise-linear rail,
and the outputs agree to about 1e-8 of their rms (hosts/tests/examples.rs asserts 1e-7). What
is left is arithmetic, not physics: the master delays in time, t - (d_1 - d_j) / V, the
FMU in the distance it accumulates step by step, and the table is shifted by 1e-6 of a
step (below).

Two fmpy 0.3.32 details are worked around here:
- at a communication point that coincides with a table time, fmpy takes the slope of the
  segment *before* it (numpy `searchsorted`, side left), a ramp one step late; the table
  times are shifted 1e-6 of a step earlier so that it takes the segment ahead (the values
  move by slope x 1e-9 s, about 1e-8 relative);
- `set_input_derivatives` allocates slopes for exactly 9 inputs, so all nine continuous
  inputs of the FMU are in the table (the ignored ones at their start values).

Without input derivatives (held inputs) the two routes differ by about half a step: the
master's held axle inputs are staircases while the FMU still ramps the trailing axles of
the profile; that is 0.3 % in the rms and a few % in the peaks at 1 ms.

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


# Every continuous input of the FMU at its start value (see the fmpy note above).
IDLE_INPUTS = {"track.eta_1": 0.0, "track.eta_2": 0.0, "track.eta_3": 0.0, "track.eta_4": 0.0,
               "track.eta": 0.0, "suspension.damping_factor_1": 1.0, "suspension.damping_factor_2": 1.0,
               "suspension.force_1": 0.0, "suspension.force_2": 0.0}


def signals(time, columns, step):
    """fmpy's input format: a structured array, `time` first, every input present; the
    times shifted 1e-6 of a step earlier so that fmpy's slope is the one ahead."""
    names = ["time"] + list(IDLE_INPUTS)
    table = np.zeros(len(time), dtype=[(n, np.float64) for n in names])
    table["time"] = time - 1e-6 * step
    for n, idle in IDLE_INPUTS.items():
        table[n] = columns.get(n, idle)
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
        set_input_derivatives=True,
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
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args()
    speed = args.speed_kmh / 3.6

    csv = args.csv
    if csv is None:
        csv = os.path.join(tempfile.mkdtemp(prefix="railride-track-"), "track.csv")
        subprocess.run(
            [args.railride, "track", "--speed-kmh", repr(args.speed_kmh), "--duration", repr(args.duration),
             "--step", repr(args.step), "--track", "low", "--seed", str(args.seed),
             "--out", csv],
            check=True, stdout=subprocess.DEVNULL,
        )
    record = np.genfromtxt(csv, delimiter=",", names=True)
    t_rec, eta = record["time_s"], record["eta_m"]

    md = read_model_description(args.fmu)
    d = axle_offsets(md)
    grid = np.arange(int(round(args.duration / args.step)) + 1) * args.step  # communication points
    axles = {f"track.eta_{j + 1}": np.interp(grid - (d[0] - d[j]) / speed, t_rec, eta) for j in range(4)}
    profile = {"track.eta": np.interp(grid, t_rec, eta)}
    by_axles = ride(args.fmu, 1, speed, signals(grid, axles, args.step), args.duration, args.step)
    by_profile = ride(args.fmu, 2, speed, signals(grid, profile, args.step), args.duration, args.step)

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
