"""Runs railride.fmu in fmpy for the Rust host test (hosts/tests/host_fmpy.rs).

usage: host_fmpy.py FMU INPUT_CSV OUTPUT_CSV STOP_TIME STEP_SIZE MODE

MODE "simulate": fmpy.simulate_fmu, inputs held over each step (fmpy 0.3.32's
set_input_derivatives assumes 9 continuous inputs, so it cannot be used here).
MODE "random:SEED:SPEED": fmpy.simulate_fmu with track.source = random (set through
fmi2SetInteger as an enumeration start value), track.seed = SEED, vehicle.speed = SPEED
[m/s], and no inputs (INPUT_CSV is ignored).
MODE "ramps": fmpy's FMU2Slave driven step by step with fmi2SetRealInputDerivatives set
to the slope of the input table over the coming step (linear interpolation).

INPUT_CSV has a header line `time,track.eta_1,...` and one row per sample. The result,
every output at every communication point, goes to OUTPUT_CSV with a header line.
"""
import sys

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave


def ramps(fmu, md, names, data, outputs, step):
    """A co-simulation loop with first-order hold inputs."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inputs = [vr[n] for n in names[1:]]
    out_vrs = [vr[n] for n in outputs]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ramps")
    slave.instantiate()
    slave.setupExperiment(startTime=data[0, 0])
    slave.enterInitializationMode()
    slave.setReal(inputs, list(data[0, 1:]))
    slave.exitInitializationMode()
    rows = [[data[0, 0]] + slave.getReal(out_vrs)]
    for k in range(data.shape[0] - 1):
        slave.setReal(inputs, list(data[k, 1:]))
        slope = (data[k + 1, 1:] - data[k, 1:]) / (data[k + 1, 0] - data[k, 0])
        slave.setRealInputDerivatives(inputs, [1] * len(inputs), list(slope))
        slave.doStep(currentCommunicationPoint=data[k, 0], communicationStepSize=data[k + 1, 0] - data[k, 0])
        rows.append([data[k + 1, 0]] + slave.getReal(out_vrs))
    slave.terminate()
    slave.freeInstance()
    return np.array(rows)


def main():
    fmu, input_csv, output_csv, stop_time, step, mode = sys.argv[1:]
    md = read_model_description(fmu, validate=True)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    with open(input_csv) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(input_csv, delimiter=",", skiprows=1, ndmin=2)
    signals = np.zeros(data.shape[0], dtype=[(n, np.float64) for n in names])
    for i, n in enumerate(names):
        signals[n] = data[:, i]
    columns = ["time"] + outputs
    if mode.startswith("random:"):
        _, seed, speed = mode.split(":")
        result = simulate_fmu(
            fmu,
            stop_time=float(stop_time),
            output_interval=float(step),
            start_values={"track.source": 4, "track.seed": int(seed), "vehicle.speed": float(speed)},
            output=outputs,
            validate=True,
        )
        table = np.column_stack([result[c] for c in columns])
        np.savetxt(output_csv, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")
        return
    if mode == "ramps":
        table = ramps(fmu, md, names, data, outputs, float(step))
        np.savetxt(output_csv, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")
        return
    result = simulate_fmu(
        fmu,
        stop_time=float(stop_time),
        output_interval=float(step),
        input=signals,
        output=outputs,
        set_input_derivatives=False,
        validate=True,
    )
    table = np.column_stack([result[c] for c in columns])
    np.savetxt(output_csv, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")


if __name__ == "__main__":
    main()
