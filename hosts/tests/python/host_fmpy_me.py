"""Runs railride.fmu or railride-fmi3.fmu through Model Exchange in fmpy (CVode) for
tests/host_fmpy_me.rs.

usage: host_fmpy_me.py MODE FMU OUTPUT_CSV STOP_TIME [ARGS...]

MODE "harmonic SPEED WAVELENGTH": simulate_fmu(fmi_type="ModelExchange"), CVode with
relative tolerance 1e-8, track.source = harmonic, vehicle.speed = SPEED [m/s],
track.harmonic.wavelength = WAVELENGTH [m]; every output every 1 ms.
MODE "axles INPUT_CSV": the same with track.source = axles and the four axle heights from
INPUT_CSV (columns time,track.eta_1..4) as fmpy inputs.
MODE "random SPEED SEED TYPE": track.source = random at SPEED [m/s] with track.seed =
SEED, TYPE "ModelExchange" (CVode, 1e-8) or "CoSimulation" (1 ms steps); every output
every 1 ms.

The result (time and every output) goes to OUTPUT_CSV; the wall time of simulate_fmu
[s] is printed on stdout as `wall_s <seconds>`.
"""
import sys
import time

import numpy as np
from fmpy import read_model_description, simulate_fmu


def main():
    mode, fmu, output_csv, stop_time = sys.argv[1:5]
    args = sys.argv[5:]
    stop = float(stop_time)
    md = read_model_description(fmu, validate=True)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    options = dict(stop_time=stop, output_interval=1e-3, output=outputs, record_events=False,
                   validate=True)
    cvode = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8)
    if mode == "harmonic":
        speed, wavelength = map(float, args)
        options.update(cvode)
        options["start_values"] = {"track.source": 3, "vehicle.speed": speed,
                                   "track.harmonic.wavelength": wavelength}
    elif mode == "axles":
        (input_csv,) = args
        with open(input_csv) as f:
            names = f.readline().strip().split(",")
        data = np.loadtxt(input_csv, delimiter=",", skiprows=1, ndmin=2)
        signals = np.zeros(data.shape[0], dtype=[(n, np.float64) for n in names])
        for i, n in enumerate(names):
            signals[n] = data[:, i]
        options.update(cvode)
        options["input"] = signals
    elif mode == "random":
        speed, seed, fmi_type = args
        if fmi_type == "ModelExchange":
            options.update(cvode)
        else:
            options.update(fmi_type="CoSimulation", step_size=1e-3)
        options["start_values"] = {"track.source": 4, "vehicle.speed": float(speed),
                                   "track.seed": int(seed)}
    else:
        raise SystemExit(f"unknown mode {mode}")
    started = time.perf_counter()
    result = simulate_fmu(fmu, **options)
    wall = time.perf_counter() - started
    columns = ["time"] + outputs
    table = np.column_stack([result[c] for c in columns])
    np.savetxt(output_csv, table, delimiter=",", header=",".join(columns), comments="",
               fmt="%.17g")
    print(f"wall_s {wall}")


if __name__ == "__main__":
    main()
