"""Quick start: ride the railride FMU over a random track with fmpy and plot the comfort.

The coach runs at 250 km/h over the FMU's own random ORE B176 rail of low quality
(`track.source` = random, `track.A` = 1.080e-6 rad m) for 60 s. The script plots the
EN 12299 W_ab-weighted vertical accelerations at the carbody centre C and above the
bogies B1, B2, and prints their rms (after the first seconds, while the suspension
leaves its static start) and the FMU's comfort indices as JSON.

    python examples/python/quickstart.py [--fmi 3] [--fmu FMU] [--out quickstart.png]

It runs with either FMU: `--fmi 2` (default) takes target/fmu/railride.fmu, `--fmi 3`
target/fmu/railride-fmi3.fmu, and `--fmu` any railride FMU (fmpy reads its FMI version
from the model description; the report says which it was). Both give the same numbers,
bit for bit: they are one library.

The rms of a stationary ride approaches the frequency-domain sigma_w of
`railride comfort --speed-kmh 250 --zeta 0.15`, within the statistical scatter of a
finite record (hosts/tests/examples.rs checks it against the library's `rms_relative_std`).
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINTS = ["C", "B1", "B2"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmi", choices=["2", "3"], default="2", help="which FMU of target/fmu")
    parser.add_argument("--fmu", help="an FMU file (overrides --fmi)")
    parser.add_argument("--speed-kmh", type=float, default=250.0)
    parser.add_argument("--zeta", type=float, default=0.15, help="secondary damping ratio zeta_c")
    parser.add_argument("--duration", type=float, default=60.0, help="ride length [s]")
    parser.add_argument("--settle", type=float, default=5.0, help="start-up left out of the rms [s]")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random rail")
    parser.add_argument("--out", default="quickstart.png", help="figure (.png, .svg, .pdf)")
    args = parser.parse_args()
    if args.fmu is None:
        name = "railride.fmu" if args.fmi == "2" else "railride-fmi3.fmu"
        args.fmu = os.path.join(ROOT, "target", "fmu", name)

    md = read_model_description(args.fmu)
    names = {v.name for v in md.modelVariables}
    aw = [f"comfort.aw_{p}" for p in POINTS]
    # The FMU's own EN 12299 statistics, where this version of the FMU has them.
    indices = [n for p in POINTS for n in (f"comfort.N_MV_{p}", f"comfort.N_gauss_{p}") if n in names]
    result = simulate_fmu(
        args.fmu,
        stop_time=args.duration,
        step_size=args.step,
        output_interval=args.step,
        start_values={
            "track.source": 4,  # random (1 axles, 2 profile, 3 harmonic)
            "track.A": 1.080e-6,  # rad m, ORE B176 low quality
            "track.seed": args.seed,
            "vehicle.speed": args.speed_kmh / 3.6,  # m/s (the display unit is km/h)
            "suspension.zeta_c": args.zeta,
        },
        output=aw + indices,
    )
    t = result["time"]
    steady = t > args.settle
    rms = {p: float(np.sqrt(np.mean(result[n][steady] ** 2))) for p, n in zip(POINTS, aw)}

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
    for ax, p, n in zip(axes, POINTS, aw):
        ax.plot(t, result[n], lw=0.4)
        ax.axvspan(0, args.settle, color="0.9")
        ax.set_ylabel(f"a_w at {p} [m/s²]")
        ax.set_title(f"{p}: rms {rms[p]:.4f} m/s² (t > {args.settle:g} s)", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(
        f"railride: W_ab-weighted vertical acceleration, {args.speed_kmh:g} km/h, "
        f"low-quality track, zeta_c = {args.zeta:g}"
    )
    fig.tight_layout()
    fig.savefig(args.out)

    report = {
        "fmi_version": md.fmiVersion,
        "speed_kmh": args.speed_kmh,
        "zeta_c": args.zeta,
        "seed": args.seed,
        "record_s": args.duration - args.settle,
        "rms_aw": rms,
        "fmu_at_end": {n: float(result[n][-1]) for n in indices},
        "plot": os.path.abspath(args.out),
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
