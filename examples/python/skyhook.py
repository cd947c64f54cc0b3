"""A semi-active skyhook controller in the master loop (fmpy's FMU2Slave).

Each communication step the controller reads the carbody's vertical velocity above each
bogie (`carbody.vel_B1/_B2`) and the secondary stroke rates (`suspension.stroke_rate_1/2`,
carbody minus bogie) and sets the damping factors `suspension.damping_factor_1/2`, which
scale the secondary vertical dampers (1 = the passive c at `suspension.zeta_c`).

Skyhook wants a force -c_sky v on the carbody, as if a damper tied it to the sky. A real
damper gives -f c (stroke rate) and can only dissipate, so the command is

    f = gain * v / stroke_rate   if v * stroke_rate > 0  (the damper can push the right way)
    f = f_min                    otherwise               (it would have to push energy in)

with gain = c_sky / c, clipped to [f_min, f_max] (default 0.2-3, a realistic
semi-active damper) and quantised to a few levels (each new factor costs the FMU a
discretisation, about 0.2 ms; it caches the last eight).

The same rail (same seed), speed and zeta_c ride once with the passive suspension
(f = 1) and once with the controller; the script prints the FMU's EN 12299 N_MV at
C, B1 and B2 for both as JSON.

What it shows (120 s, seed 5, defaults): it helps above the bogies at every speed
(B1/B2 -19 to -25 % at 120-300 km/h except B2 at 120 km/h, -6 %), where the law acts;
at the centre it is mixed (-13 % at 120, +11 % at 200, -24 % at 300 km/h): the carbody's
first bending mode (8 Hz) dominates C at some speeds and the law does not see it.

    python examples/python/skyhook.py [--fmu ...] [--speed-kmh 200] [--duration 120] [--gain 2]
"""
import argparse
import json
import os

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINTS = ["C", "B1", "B2"]


def levels(f_min, f_max, n):
    """n damping factors spaced evenly in log between f_min and f_max, and 1 (passive)."""
    return np.unique(np.append(np.geomspace(f_min, f_max, n), 1.0))


def skyhook(v, rate, gain, allowed):
    """Damping factors for carbody velocities v and stroke rates (both per bogie)."""
    f = np.full(2, allowed[0])
    push = v * rate > 0
    f[push] = gain * v[push] / rate[push]
    f = np.clip(f, allowed[0], allowed[-1])
    # nearest allowed level in log
    return allowed[np.abs(np.log(f)[:, None] - np.log(allowed)[None, :]).argmin(axis=1)]


def ride(unzipdir, md, args, controller):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="skyhook")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setInteger([vr["track.source"], vr["track.seed"]], [4, args.seed])  # random rail
    slave.setReal([vr["vehicle.speed"], vr["suspension.zeta_c"], vr["track.A"]],
                  [args.speed_kmh / 3.6, args.zeta, 1.080e-6])
    slave.exitInitializationMode()
    sensors = [vr[n] for n in ("carbody.vel_B1", "carbody.vel_B2",
                               "suspension.stroke_rate_1", "suspension.stroke_rate_2")]
    factors = [vr["suspension.damping_factor_1"], vr["suspension.damping_factor_2"]]
    n_steps = int(round(args.duration / args.step))
    used = np.zeros(2)
    for k in range(n_steps):
        if controller is not None:
            y = np.array(slave.getReal(sensors))
            f = controller(y[:2], y[2:])
            slave.setReal(factors, list(f))
            used += f
        slave.doStep(currentCommunicationPoint=k * args.step, communicationStepSize=args.step)
    n_mv = slave.getReal([vr[f"comfort.N_MV_{p}"] for p in POINTS])
    slave.terminate()
    slave.freeInstance()
    return dict(zip(POINTS, n_mv)), (used / n_steps if controller is not None else np.ones(2))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "railride.fmu"))
    parser.add_argument("--speed-kmh", type=float, default=200.0)
    parser.add_argument("--zeta", type=float, default=0.15, help="passive zeta_c (f = 1)")
    parser.add_argument("--duration", type=float, default=120.0, help="[s], whole 5 s blocks")
    parser.add_argument("--step", type=float, default=1e-3, help="communication and control step [s]")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--gain", type=float, default=2.0, help="c_sky / c")
    parser.add_argument("--f-min", type=float, default=0.2)
    parser.add_argument("--f-max", type=float, default=3.0)
    parser.add_argument("--levels", type=int, default=7)
    args = parser.parse_args()

    md = read_model_description(args.fmu)
    unzipdir = extract(args.fmu)
    allowed = levels(args.f_min, args.f_max, args.levels)
    passive, _ = ride(unzipdir, md, args, None)
    controlled, mean_factor = ride(unzipdir, md, args, lambda v, r: skyhook(v, r, args.gain, allowed))
    change = {p: 100.0 * (controlled[p] / passive[p] - 1.0) for p in POINTS}
    print(json.dumps({
        "speed_kmh": args.speed_kmh, "zeta_c": args.zeta, "seed": args.seed, "duration_s": args.duration,
        "gain": args.gain, "levels": list(allowed), "mean_damping_factor": list(mean_factor),
        "n_mv_passive": passive, "n_mv_skyhook": controlled, "change_percent": change,
    }, indent=2))


if __name__ == "__main__":
    main()
