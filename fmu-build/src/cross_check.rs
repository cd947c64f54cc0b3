//! The FMI cross-check layout for the FMI 2.0 FMU, one folder per platform and
//! interface: `fmus/2.0/<cs|me>/<linux64|win64>/railride/<version>/railride/` with
//! `railride.fmu`, `railride_in.csv`, `railride_ref.csv`, `railride_ref.opt` and
//! `ReadMe.txt` (the rules of the FMI cross-check repository; fmpy's
//! `fmpy.cross_check.validate_vendor_repo` checks them). The one FMU carries both
//! interfaces, so both folders of a platform hold the same `railride.fmu` and
//! `railride_in.csv`; they differ in what a master does with the inputs between the rows,
//! and so in the reference and the options.
//!
//! The experiment: the FMU with its start values (track source `axles`, 200 km/h,
//! zeta_c = 0.15) over a single cosine dip of the rail, given to the four axle inputs with
//! their time delays. The reference comes from the library's [`Simulator`] driven directly
//! (no FMI, no value references), with the inputs between the rows as each interface's
//! master has them:
//!
//! - Co-Simulation: held over each communication step, as a master does without input
//!   derivatives. The step is exact for held inputs, so a master reproduces the reference
//!   to rounding.
//! - Model Exchange: interpolated linearly between the rows, as the cross-check rules ask
//!   of continuous inputs ("linear interpolation is to be applied"). The simulator's step
//!   is exact for a ramp too (first-order hold, [`Simulator::set_linear_rate`]), so the
//!   reference is the exact solution of the ODE that a master integrates, and a
//!   variable-step solver meets it to its own tolerance, not to the bit. The held-input
//!   solution of Co-Simulation is not it: the bogies' pitch rates, driven by the rate at
//!   which the rail height changes under the two axles of a bogie, differ by a quarter of
//!   their peak between the two.

use std::path::{Path, PathBuf};

use railride::coach::{Input, Observable, Parameter};
use railride::fmi::variables::{Binding, Causality, table};
use railride::model::matrices::N_AXLES;
use railride::sim::Simulator;
use railride::{Vehicle, VehicleParams};

type Result<T> = std::result::Result<T, String>;

/// The model's folder and file name.
pub const MODEL: &str = "railride";
/// Communication step \[s\]: a power of two, so every time of the grid is exact in binary
/// and a master's times agree with the input file's to the bit.
pub const STEP_S: f64 = 1.0 / 128.0;
/// End of the experiment \[s\]: the dip passes in 0.9 s, the carbody settles after.
pub const STOP_S: f64 = 4.0;
/// Depth of the dip \[m\].
pub const DIP_DEPTH_M: f64 = 2e-3;
/// Length of the dip along the rail \[m\].
pub const DIP_LENGTH_M: f64 = 10.0;
/// Where the dip starts, ahead of the carbody centre at t = 0 \[m\]: every axle is still
/// on level rail at the start, so the run starts at rest.
pub const DIP_START_M: f64 = 20.0;

/// Relative tolerance of the Model Exchange experiment, for a master's variable-step
/// solver (`RelTol` of the `me` options); the Co-Simulation options carry it too, though
/// the FMU's steps are exact and do not use it.
pub const REL_TOL: f64 = 1e-6;

/// What a Model Exchange master's solver at [`REL_TOL`] is expected to meet: the largest
/// difference from the `me` reference over every output, relative to the output's peak.
/// A tolerance bounds the local error of a step, not the global error of a run: CVode
/// (fmpy's) at 1e-6 ends 7e-5 of the peak away (in the carbody's bending rate
/// `rates.T_c`), so 1e-3 leaves a solver with a looser error control a factor of ten, and is
/// still 200 times below the 0.24 by which the held-input solution misses (stated in the
/// ReadMe; hosts/tests/host_cross_check.rs checks fmpy's CVode against it).
pub const ME_TOLERANCE: f64 = 1e-3;

/// The FMI interfaces of a cross-check folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// `cs`: the master holds the inputs over each communication step.
    CoSimulation,
    /// `me`: the master interpolates the inputs linearly between the rows.
    ModelExchange,
}

impl Interface {
    /// Both interfaces of the FMI 2.0 FMU, in the order of their folders.
    pub const ALL: [Interface; 2] = [Interface::CoSimulation, Interface::ModelExchange];

    /// The `FMI_Type` folder of the cross-check rules.
    pub fn folder(self) -> &'static str {
        match self {
            Interface::CoSimulation => "cs",
            Interface::ModelExchange => "me",
        }
    }

    fn kind(self) -> &'static str {
        match self {
            Interface::CoSimulation => "co-simulation",
            Interface::ModelExchange => "model exchange",
        }
    }
}

/// The rail height of the dip at rail distance `s_m` \[m\] (negative: a dip).
pub fn dip_m(s_m: f64) -> f64 {
    let x = (s_m - DIP_START_M) / DIP_LENGTH_M;
    if (0.0..=1.0).contains(&x) {
        -0.5 * DIP_DEPTH_M * (1.0 - (2.0 * std::f64::consts::PI * x).cos())
    } else {
        0.0
    }
}

fn start_of(binding: Binding) -> f64 {
    table()
        .iter()
        .find(|v| v.binding == binding)
        .and_then(|v| v.start)
        .expect("the variable has a start value")
}

/// The times and the four axle inputs `track.eta_1..4` at each communication point.
pub fn inputs() -> Vec<(f64, [f64; N_AXLES])> {
    let params = VehicleParams::default();
    let (ac, ab) = (params.half_pivot_spacing_m(), params.half_wheelbase_m());
    let ahead_m = [ac + ab, ac - ab, -(ac - ab), -(ac + ab)];
    let speed = start_of(Binding::Parameter(Parameter::Speed));
    let n = (STOP_S / STEP_S).round() as usize;
    (0..=n)
        .map(|k| {
            let t = k as f64 * STEP_S;
            (t, ahead_m.map(|d| dip_m(speed * t + d)))
        })
        .collect()
}

/// (output names, rows of time and outputs): the library's simulator with the inputs of
/// `interface`'s master between the rows. Co-Simulation: held over each step, and the
/// outputs at t are read after the step that ends at t, before the master sets the
/// inputs of t (so with the held ones). Model Exchange: a ramp from each row to the next,
/// and the outputs at t are read with the inputs of the row at t, as a master that sets
/// the interpolated inputs at every time it evaluates the model has them.
pub fn reference(interface: Interface) -> Result<(Vec<String>, Vec<Vec<f64>>)> {
    let outputs: Vec<(String, usize)> = table()
        .iter()
        .filter_map(|v| match v.binding {
            Binding::Output(Observable::Sim(o)) => Some((v.name.clone(), o.index())),
            _ => None,
        })
        .collect();
    let vehicle = Vehicle::new(&VehicleParams::default()).map_err(|e| e.to_string())?;
    let mut sim = Simulator::new(
        vehicle,
        start_of(Binding::Parameter(Parameter::ZetaC)),
        STEP_S,
    )
    .map_err(|e| e.to_string())?;
    let inputs = inputs();
    for (j, eta) in inputs[0].1.iter().enumerate() {
        sim.set_linear_input(j, *eta);
    }
    sim.settle();
    let mut rows = Vec::with_capacity(inputs.len());
    for (k, (t, eta)) in inputs.iter().enumerate() {
        if interface == Interface::ModelExchange {
            // the row's own values, not the end of the last ramp (the same up to rounding)
            for (j, e) in eta.iter().enumerate() {
                sim.set_linear_input(j, *e);
            }
        }
        let y = *sim.outputs();
        let mut row = vec![*t];
        row.extend(outputs.iter().map(|(_, i)| y[*i]));
        rows.push(row);
        let Some((_, next)) = inputs.get(k + 1) else {
            break;
        };
        for (j, e) in eta.iter().enumerate() {
            sim.set_linear_input(j, *e);
            if interface == Interface::ModelExchange {
                // the slope of a master's linear interpolation, (v1 - v0) / (t1 - t0)
                sim.set_linear_rate(j, (next[j] - e) / STEP_S);
            }
        }
        sim.step(STEP_S).map_err(|e| e.to_string())?;
    }
    Ok((outputs.into_iter().map(|(n, _)| n).collect(), rows))
}

fn csv(names: &[String], rows: &[Vec<f64>]) -> String {
    let mut text = std::iter::once("time".to_string())
        .chain(names.iter().cloned())
        .collect::<Vec<_>>()
        .join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|x| format!("{x:e}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    text
}

/// Every input of the FMU: the four axle heights of the dip, the others (damping
/// factors, forces, the profile input) at their start values, so that the file gives
/// the whole input of the experiment.
fn input_csv() -> Result<String> {
    let vars: Vec<_> = table()
        .into_iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let mut rows = Vec::new();
    for (t, eta) in inputs() {
        let mut row = vec![t];
        for v in &vars {
            row.push(match v.binding {
                Binding::Input(Input::AxleHeight(axle)) => eta[axle.index()],
                _ => v
                    .start
                    .ok_or_else(|| format!("input {} has no start value", v.name))?,
            });
        }
        rows.push(row);
    }
    let names: Vec<String> = vars.into_iter().map(|v| v.name).collect();
    Ok(csv(&names, &rows))
}

/// The `_ref.opt` of `interface`. Co-Simulation: the communication step as `StepSize`.
/// Model Exchange: `StepSize` 0 (the rules' "variable step solver"), and the rows'
/// spacing as the optional `OutputIntervalLength`, where a master samples its result.
fn options(interface: Interface) -> String {
    let common = format!("StartTime,0.0\nStopTime,{STOP_S:?}\n");
    match interface {
        Interface::CoSimulation => format!("{common}StepSize,{STEP_S:?}\nRelTol,{REL_TOL:e}\n"),
        Interface::ModelExchange => {
            format!("{common}StepSize,0.0\nRelTol,{REL_TOL:e}\nOutputIntervalLength,{STEP_S:?}\n")
        }
    }
}

fn readme(platform: &str, interface: Interface) -> String {
    let speed = start_of(Binding::Parameter(Parameter::Speed));
    let (experiment, between_rows, reference) = match interface {
        Interface::CoSimulation => (
            format!("communication step {STEP_S} s (1/128 s)"),
            "Inputs are held over each communication step (no
input derivatives)."
                .to_string(),
            "with the same held inputs, without the FMI layer. The step is exact for held inputs
(matrix exponential of the linear system), so a master that holds the inputs reproduces
the reference to rounding."
                .to_string(),
        ),
        Interface::ModelExchange => (
            format!(
                "variable-step solver (StepSize 0) at RelTol {REL_TOL:e},
output every {STEP_S} s (1/128 s, OutputIntervalLength)"
            ),
            "Between the rows the inputs are
interpolated linearly, as the cross-check rules ask of continuous signals: a master sets
the interpolated inputs at every time at which it evaluates the derivatives."
                .to_string(),
            format!(
                "with the same linearly interpolated inputs, without the FMI layer. Each step of the
simulator is exact for inputs that are a ramp over it (matrix exponential of the linear
system augmented with the inputs and their slopes, a first-order hold), so the reference
is the exact solution at the output times to rounding; the outputs at a time use the
inputs of its row. A solver meets it to its own tolerance: at RelTol {REL_TOL:e} it is
expected to reproduce every output to within {ME_TOLERANCE:e} of the output's peak.
CVode (BDF, in fmpy) ends 7e-5 of the peak away at RelTol 1e-6 and 2e-6 at 1e-8, when the
master sets the interpolated inputs at every evaluation of the derivatives (fmpy
0.3.32's simulate_fmu sets them only at the output times, and so misses by more than the
peak). The co-simulation reference (inputs held) is not this solution: its bogie pitch
rates differ from it by about a quarter of their peak."
            ),
        ),
    };
    format!(
        "railride {version}: vertical ride comfort of a railway passenger coach (flexible \
carbody on two bogies, 7 degrees of freedom, EN 12299 W_ab-weighted carbody accelerations).
FMI 2.0 {kind} FMU, platform {platform}, exported by railride's fmu-build.

Experiment (railride_ref.opt): 0 to {STOP_S} s, {experiment},
every parameter at its start value: track.source = axles (the master gives the four axle
heights), vehicle.speed = {speed} m/s (200 km/h), suspension.zeta_c = 0.15.

Inputs (railride_in.csv): every input; track.eta_1..4 [m] are the heights under the four
axles while the coach runs at 200 km/h over one cosine dip of the rail, {depth} mm deep and {DIP_LENGTH_M} m
long, starting {DIP_START_M} m ahead of the carbody centre at t = 0 (each axle reaches it
after its own delay; every input is 0 at t = 0, so the run starts at rest); the damping
factors (1), active forces (0) and the profile input track.eta (0, unused by the axles
source) stay at their start values. {between_rows}

Reference (railride_ref.csv): every output of the vehicle model (carbody accelerations,
weighted accelerations comfort.aw_*, coordinates, rates, strokes), computed by the
railride library's own time-domain simulator (railride::sim::Simulator) driven directly
{reference}

Regenerate: cargo run --release -p fmu-build (writes target/fmu/cross-check/).
",
        version = env!("CARGO_PKG_VERSION"),
        kind = interface.kind(),
        depth = DIP_DEPTH_M * 1e3,
    )
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes `<root>/fmus/2.0/<cs|me>/<platform>/railride/<version>/railride/` for each FMI
/// 2.0 platform folder and interface, with a copy of `fmu`. Returns the folders written.
pub fn write(
    root: &Path,
    fmu: &Path,
    platforms: &[&str],
    interfaces: &[Interface],
) -> Result<Vec<PathBuf>> {
    let input = input_csv()?;
    let fmu_bytes = std::fs::read(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let _ = std::fs::remove_dir_all(root.join("fmus"));
    let mut dirs = Vec::new();
    for interface in interfaces {
        let (names, rows) = reference(*interface)?;
        let reference = csv(&names, &rows);
        for platform in platforms {
            let dir = root
                .join("fmus/2.0")
                .join(interface.folder())
                .join(platform)
                .join(MODEL)
                .join(env!("CARGO_PKG_VERSION"))
                .join(MODEL);
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            write_file(&dir.join(format!("{MODEL}.fmu")), &fmu_bytes)?;
            write_file(&dir.join(format!("{MODEL}_in.csv")), input.as_bytes())?;
            write_file(&dir.join(format!("{MODEL}_ref.csv")), reference.as_bytes())?;
            write_file(
                &dir.join(format!("{MODEL}_ref.opt")),
                options(*interface).as_bytes(),
            )?;
            write_file(
                &dir.join("ReadMe.txt"),
                readme(platform, *interface).as_bytes(),
            )?;
            dirs.push(dir);
        }
    }
    Ok(dirs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest difference over the outputs, relative to each output's peak in `b`.
    fn worst(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
        (1..b[0].len())
            .map(|c| {
                let peak = b.iter().map(|r| r[c].abs()).fold(1e-300, f64::max);
                let diff = a.iter().zip(b).map(|(x, y)| (x[c] - y[c]).abs());
                diff.fold(0.0, f64::max) / peak
            })
            .fold(0.0, f64::max)
    }

    /// The me reference by a second route: no input rates at all, but steps 64 times
    /// shorter with the interpolated inputs held at each one's midpoint (second order in
    /// the step), so that only the held-input step is shared with the reference. It
    /// measured 1.4e-5 of the peak with 32 substeps and 3.5e-6 with 64 (a quarter, as
    /// second order has it), while the held inputs of the cs reference miss by 0.22.
    #[test]
    fn me_reference_is_the_limit_of_fine_held_steps_of_the_interpolated_inputs() {
        const SUBSTEPS: usize = 64;
        let (_, me) = reference(Interface::ModelExchange).unwrap();
        let (_, cs) = reference(Interface::CoSimulation).unwrap();
        let outputs: Vec<usize> = table()
            .iter()
            .filter_map(|v| match v.binding {
                Binding::Output(Observable::Sim(o)) => Some(o.index()),
                _ => None,
            })
            .collect();
        let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
        let zeta_c = start_of(Binding::Parameter(Parameter::ZetaC));
        let mut sim = Simulator::new(vehicle, zeta_c, STEP_S).unwrap();
        let fine_s = STEP_S / SUBSTEPS as f64;
        let inputs = inputs();
        let mut rows = Vec::new();
        for (k, (t, eta)) in inputs.iter().enumerate() {
            for (j, e) in eta.iter().enumerate() {
                sim.set_linear_input(j, *e);
            }
            let y = *sim.outputs();
            rows.push(
                std::iter::once(*t)
                    .chain(outputs.iter().map(|i| y[*i]))
                    .collect(),
            );
            let Some((_, next)) = inputs.get(k + 1) else {
                break;
            };
            for i in 0..SUBSTEPS {
                let w = (i as f64 + 0.5) / SUBSTEPS as f64;
                for j in 0..N_AXLES {
                    sim.set_linear_input(j, (1.0 - w) * eta[j] + w * next[j]);
                }
                sim.step(fine_s).unwrap();
            }
        }
        let (fine, held) = (worst(&rows, &me), worst(&cs, &me));
        assert!(
            fine < 1e-5,
            "fine held steps against the me reference: {fine:e}"
        );
        assert!(
            held > 0.1,
            "the cs reference against the me reference: {held:e}"
        );
    }
}
