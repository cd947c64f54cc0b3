"""A speed x damping sweep of time-domain rides through the FMU on a Dask cluster.

Every grid point is one task: a ride of --duration seconds over the FMU's random
low-quality rail (the same seed everywhere, so the points differ only in speed and
damping). The FMU travels to the workers as bytes (scattered once to each), and each
task unpacks it in its own worker process (once per process and FMU) and loads it
there: nothing is shared between processes but the bytes.

    python examples/python/sweep_dask.py                        # a LocalCluster on this machine
    python examples/python/sweep_dask.py --scheduler tcp://host:8786   # any running cluster
    python examples/python/sweep_dask.py --serial               # the same rides in this process

Output: JSON with, per grid point, the rms of the W_ab-weighted accelerations at C, B1,
B2 after --settle seconds and the FMU's EN 12299 N_MV at the end of the ride.
"""
import argparse
import hashlib
import json
import os
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINTS = ["C", "B1", "B2"]


def unpacked(fmu_bytes):
    """The FMU unpacked once per machine and content, in the temporary directory."""
    import zipfile

    digest = hashlib.sha256(fmu_bytes).hexdigest()[:16]
    target = os.path.join(tempfile.gettempdir(), f"railride-fmu-{digest}")
    if not os.path.isfile(os.path.join(target, "modelDescription.xml")):
        staging = tempfile.mkdtemp(prefix=f"railride-fmu-{digest}-")
        path = os.path.join(staging, "railride.fmu")
        with open(path, "wb") as f:
            f.write(fmu_bytes)
        with zipfile.ZipFile(path) as z:
            z.extractall(os.path.join(staging, "fmu"))
        try:
            os.rename(os.path.join(staging, "fmu"), target)  # atomic: a racing worker may win
        except OSError:
            pass
    return target


def ride(fmu_bytes, speed_kmh, zeta, duration, settle, step, seed):
    """One time-domain ride; runs in a worker process (or here with --serial)."""
    from fmpy import simulate_fmu

    outputs = [f"comfort.aw_{p}" for p in POINTS] + [f"comfort.N_MV_{p}" for p in POINTS]
    result = simulate_fmu(
        unpacked(fmu_bytes),
        stop_time=duration,
        step_size=step,
        output_interval=step,
        start_values={"track.source": 4, "track.A": 1.080e-6, "track.seed": seed,
                      "vehicle.speed": speed_kmh / 3.6, "suspension.zeta_c": zeta},
        output=outputs,
    )
    steady = result["time"] > settle
    return {
        "speed_kmh": speed_kmh,
        "zeta_c": zeta,
        "pid": os.getpid(),
        "rms_aw": {p: float(np.sqrt(np.mean(result[f"comfort.aw_{p}"][steady] ** 2))) for p in POINTS},
        "n_mv": {p: float(result[f"comfort.N_MV_{p}"][-1]) for p in POINTS},
    }


def floats(text):
    return [float(x) for x in text.split(",")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "railride.fmu"))
    parser.add_argument("--speeds", type=floats, default=[100.0, 200.0, 300.0], help="km/h, comma separated")
    parser.add_argument("--zetas", type=floats, default=[0.1, 0.2, 0.3], help="zeta_c, comma separated")
    parser.add_argument("--duration", type=float, default=120.0, help="ride length [s]")
    parser.add_argument("--settle", type=float, default=5.0, help="start-up left out of the rms [s]")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--seed", type=int, default=1)
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--serial", action="store_true", help="no Dask: ride one after another here")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    args = parser.parse_args()

    with open(args.fmu, "rb") as f:
        fmu_bytes = f.read()
    grid = [(v, z) for v in args.speeds for z in args.zetas]
    common = (args.duration, args.settle, args.step, args.seed)
    if args.serial:
        rows = [ride(fmu_bytes, v, z, *common) for v, z in grid]
        where = "serial"
    else:
        from dask.distributed import Client, LocalCluster

        cluster = None
        if args.scheduler:
            client = Client(args.scheduler)
        else:
            # Processes, one thread each: every ride loads the FMU in its own process.
            cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            shared = client.scatter(fmu_bytes, broadcast=True)
            futures = [client.submit(ride, shared, v, z, *common, pure=False) for v, z in grid]
            rows = client.gather(futures)
            where = client.scheduler.address
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    print(json.dumps({"where": where, "client_pid": os.getpid(), "duration_s": args.duration, "settle_s": args.settle,
                      "seed": args.seed, "rides": rows}, indent=2))


if __name__ == "__main__":
    main()
