"""The FMI cross-check of railride's layout with fmpy (hosts/tests/host_cross_check.rs).

usage: cross_check.py VENDOR_DIR

VENDOR_DIR holds `fmus/2.0/<cs|me>/<platform>/<tool>/<version>/<model>/` as fmu-build
writes it. For every linux64 folder (the platform this machine runs), fmpy simulates the
FMU over `<model>_in.csv` with the experiment of `<model>_ref.opt` (inputs held over each
communication step, output at every step) and writes the result folder
`results/2.0/<cs|me>/linux64/FMPy/<fmpy version>/<tool>/<version>/<model>/` with
`<model>_out.csv`, `passed` and `ReadMe.txt`, as a cross-check importer does. Then fmpy's
validator of vendor repositories (fmpy.cross_check.validate_vendor_repo) checks every FMU
folder (modelDescription, options, CSV files, sizes) and every result against its
reference.

fmpy's own `python -m fmpy.cross_check --simulate` cannot be used: in 0.3.32 it calls
validate_result without its t_start and t_stop arguments, so every result "fails", and it
samples at the FMU's default step instead of the options' StepSize.

Prints one line per simulated folder, `compared <folder> <worst difference relative to
the reference's range>`, then the validator's summary; the exit code is the number of
problems.
"""
import os
import sys

import numpy as np
import fmpy
from fmpy.util import read_csv, read_ref_opt_file
from fmpy.cross_check.validate_vendor_repo import validate_repo


def simulate(model_dir, fmi_type, tool, version, model, vendor):
    opt = read_ref_opt_file(os.path.join(model_dir, model + "_ref.opt"))
    in_csv = os.path.join(model_dir, model + "_in.csv")
    inputs = read_csv(in_csv) if os.path.isfile(in_csv) else None
    reference = read_csv(os.path.join(model_dir, model + "_ref.csv"))
    names = reference.dtype.names[1:]
    result = fmpy.simulate_fmu(
        os.path.join(model_dir, model + ".fmu"),
        validate=False,
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=opt["StepSize"],
        relative_tolerance=opt["RelTol"],
        input=inputs,
        output=names,
    )
    out_dir = os.path.join(vendor, "results", "2.0", fmi_type, "linux64", "FMPy",
                           fmpy.__version__, tool, version, model)
    os.makedirs(out_dir, exist_ok=True)
    header = ",".join(result.dtype.names)
    np.savetxt(os.path.join(out_dir, model + "_out.csv"), result, delimiter=",",
               header=header, comments="", fmt="%.17g")
    with open(os.path.join(out_dir, "passed"), "w"):
        pass
    with open(os.path.join(out_dir, "ReadMe.txt"), "w") as f:
        f.write("Simulated with FMPy %s (fmpy.simulate_fmu, inputs held over each step, "
                "output interval = StepSize) by railride's hosts/tests/python/cross_check.py.\n"
                % fmpy.__version__)
    # the worst difference over every output, relative to the reference's range
    worst = 0.0
    assert len(result) == len(reference), (len(result), len(reference))
    for name in names:
        scale = max(np.max(np.abs(reference[name])), 1e-300)
        worst = max(worst, float(np.max(np.abs(result[name] - reference[name]))) / scale)
    print("compared %s %.3e" % (model_dir, worst))


def main():
    vendor = os.path.abspath(sys.argv[1])
    fmus = os.path.join(vendor, "fmus")
    for root, dirs, files in os.walk(fmus):
        parts = os.path.relpath(root, fmus).split(os.sep)
        if len(parts) != 6:
            continue
        fmi_version, fmi_type, platform, tool, version, model = parts
        if fmi_version == "2.0" and platform == "linux64" and model + ".fmu" in files:
            simulate(root, fmi_type, tool, version, model, vendor)
    fmu_count, result_count, problems = validate_repo(vendor)
    print("%d problems found in %s" % (len(problems), vendor))
    print("Validated %d FMUs and %d results" % (fmu_count, result_count))
    for problem in problems:
        print(problem)
    sys.exit(len(problems))


if __name__ == "__main__":
    main()
