"""The FMI cross-check of railride's layout with fmpy (hosts/tests/host_cross_check.rs).

usage: cross_check.py VENDOR_DIR

VENDOR_DIR holds `fmus/2.0/<cs|me>/<platform>/<tool>/<version>/<model>/` as fmu-build
writes it. For every linux64 folder (the platform this machine runs), fmpy simulates the
FMU over `<model>_in.csv` with the experiment of `<model>_ref.opt` (output at every
`OutputIntervalLength`, or at every `StepSize` where the options have no such line) and
writes the result folder
`results/2.0/<cs|me>/linux64/FMPy/<fmpy version>/<tool>/<version>/<model>/` with
`<model>_out.csv`, `passed` and `ReadMe.txt`, as a cross-check importer does. Then fmpy's
validator of vendor repositories (fmpy.cross_check.validate_vendor_repo) checks every FMU
folder (modelDescription, options, CSV files, sizes) and every result against its
reference.

- cs: fmpy.simulate_fmu as a Co-Simulation master, the inputs held over each
  communication step.
- me: fmpy.simulate_fmu as a Model Exchange master with CVode at the options' RelTol, the
  inputs interpolated linearly between the rows of the input file, as the cross-check
  rules ask of continuous signals, at every time CVode evaluates the derivatives. fmpy
  0.3.32 does not do the last part by itself: with no event indicators it sets the
  inputs only at the output times, so CVode integrates inputs that jump there (and fails
  its error test at RelTol 1e-8). The FMU instance given to simulate_fmu therefore sets
  fmpy's own interpolated inputs (fmpy.simulation.Input) in fmi2SetTime, which CVode's
  right-hand side calls before every evaluation.

fmpy's own `python -m fmpy.cross_check --simulate` cannot be used: in 0.3.32 it calls
validate_result without its t_start and t_stop arguments, so every result "fails", and it
samples at the FMU's default step instead of the options' StepSize.

Prints, per simulated folder, `compared <cs|me> <folder> <worst difference relative to
the reference's peak>`; per me folder also `tighter me <folder> <RelTol> <worst>` (the
same run at a hundredth of the options' RelTol) and `held me <folder> <worst>` (the
me result against the cs folder's reference, whose inputs are held). Then the
validator's summary; the exit code is the number of problems.
"""
import os
import shutil
import sys

import numpy as np
import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from fmpy.simulation import Input
from fmpy.util import read_csv, read_ref_opt_file
from fmpy.cross_check.validate_vendor_repo import validate_repo


# fmpy loads the FMI functions of a class whose name starts with "FMU2"
class FMU2InterpolatedInputs(FMU2Model):
    """A Model Exchange instance that sets the inputs of `signals`, linearly interpolated
    by fmpy's Input, at every fmi2SetTime: CVode's right-hand side sets the time before it
    sets the states and gets the derivatives."""

    def __init__(self, model_description, signals, **kwargs):
        super().__init__(**kwargs)
        self.signals_ = signals
        self.model_description_ = model_description
        self.input_ = None

    def instantiate(self, *args, **kwargs):
        super().instantiate(*args, **kwargs)
        self.input_ = Input(self, self.model_description_, self.signals_)

    def setTime(self, time):
        status = super().setTime(time)
        self.input_.apply(time, discrete=False)
        return status


def output_interval(opt):
    return opt.get("OutputIntervalLength", opt["StepSize"])


def simulate_cs(fmu, opt, inputs, names):
    return fmpy.simulate_fmu(
        fmu,
        validate=False,
        fmi_type="CoSimulation",
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=output_interval(opt),
        relative_tolerance=opt["RelTol"],
        input=inputs,
        output=names,
    )


def simulate_me(fmu, opt, inputs, names, relative_tolerance):
    model_description = read_model_description(fmu)
    unzipdir = extract(fmu)
    try:
        instance = FMU2InterpolatedInputs(
            model_description,
            inputs,
            guid=model_description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.modelExchange.modelIdentifier,
        )
        instance.instantiate()
        result = fmpy.simulate_fmu(
            unzipdir,
            validate=False,
            fmi_type="ModelExchange",
            model_description=model_description,
            fmu_instance=instance,
            solver="CVode",
            start_time=opt["StartTime"],
            stop_time=opt["StopTime"],
            output_interval=output_interval(opt),
            relative_tolerance=relative_tolerance,
            input=inputs,
            output=names,
        )
        instance.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return result


def worst(result, reference):
    """The largest difference over every output of `reference`, relative to its peak."""
    assert len(result) == len(reference), (len(result), len(reference))
    assert np.array_equal(result["time"], reference[reference.dtype.names[0]])
    w = 0.0
    for name in reference.dtype.names[1:]:
        scale = max(np.max(np.abs(reference[name])), 1e-300)
        w = max(w, float(np.max(np.abs(result[name] - reference[name]))) / scale)
    return w


def simulate(model_dir, fmi_type, tool, version, model, vendor):
    opt = read_ref_opt_file(os.path.join(model_dir, model + "_ref.opt"))
    in_csv = os.path.join(model_dir, model + "_in.csv")
    inputs = read_csv(in_csv) if os.path.isfile(in_csv) else None
    reference = read_csv(os.path.join(model_dir, model + "_ref.csv"))
    names = reference.dtype.names[1:]
    fmu = os.path.join(model_dir, model + ".fmu")
    if fmi_type == "cs":
        result = simulate_cs(fmu, opt, inputs, names)
        how = "co-simulation, inputs held over each step, output interval = StepSize"
    else:
        result = simulate_me(fmu, opt, inputs, names, opt["RelTol"])
        how = ("model exchange, CVode at RelTol %g, inputs interpolated linearly between the "
               "rows and set at every fmi2SetTime, output interval = OutputIntervalLength"
               % opt["RelTol"])
    out_dir = os.path.join(vendor, "results", "2.0", fmi_type, "linux64", "FMPy",
                           fmpy.__version__, tool, version, model)
    os.makedirs(out_dir, exist_ok=True)
    header = ",".join(result.dtype.names)
    np.savetxt(os.path.join(out_dir, model + "_out.csv"), result, delimiter=",",
               header=header, comments="", fmt="%.17g")
    with open(os.path.join(out_dir, "passed"), "w"):
        pass
    with open(os.path.join(out_dir, "ReadMe.txt"), "w") as f:
        f.write("Simulated with FMPy %s (fmpy.simulate_fmu, %s) by railride's "
                "hosts/tests/python/cross_check.py.\n" % (fmpy.__version__, how))
    print("compared %s %s %.3e" % (fmi_type, model_dir, worst(result, reference)))
    if fmi_type == "me":
        # the solver's error shrinks with its tolerance towards the exact solution
        tighter_tol = opt["RelTol"] / 100
        tighter = simulate_me(fmu, opt, inputs, names, tighter_tol)
        print("tighter me %s %g %.3e" % (model_dir, tighter_tol, worst(tighter, reference)))
        # and the solution with held inputs is another one
        held_dir = model_dir.replace(os.path.join("2.0", "me"), os.path.join("2.0", "cs"))
        held = read_csv(os.path.join(held_dir, model + "_ref.csv"))
        print("held me %s %.3e" % (model_dir, worst(result, held)))


def main():
    vendor = os.path.abspath(sys.argv[1])
    fmus = os.path.join(vendor, "fmus")
    for root, dirs, files in sorted(os.walk(fmus)):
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
