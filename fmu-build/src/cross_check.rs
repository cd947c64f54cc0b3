//! The FMI cross-check layout for the FMI 2.0 FMU, one folder per platform and
//! interface: `fmus/2.0/cs/<linux64|win64>/railride/<version>/railride/` with
//! `railride.fmu`, `railride_in.csv`, `railride_ref.csv`, `railride_ref.opt` and
//! `ReadMe.txt` (the rules of the FMI cross-check repository; fmpy's
//! `fmpy.cross_check.validate_vendor_repo` checks them). The `me` folders of the FMU's
//! Model Exchange interface are not written yet: [`write()`](fn@write) takes the
//! interfaces to lay out.
//!
//! The experiment: the FMU with its start values (track source `axles`, 200 km/h,
//! zeta_c = 0.15) over a single cosine dip of the rail, given to the four axle inputs with
//! their time delays, held over each communication step as a master does without input
//! derivatives. The reference comes from the library's [`Simulator`] driven directly (no
//! FMI, no value references): the FMU, run by any master, must reproduce it.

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

/// The FMI interfaces of a cross-check folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
}

impl Interface {
    fn folder(self) -> &'static str {
        match self {
            Interface::CoSimulation => "cs",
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

/// (output names, rows of time and outputs): the library's simulator with the inputs
/// held over each step; the outputs at t are read after the step that ends at t.
pub fn reference() -> Result<(Vec<String>, Vec<Vec<f64>>)> {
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
        let y = *sim.outputs();
        let mut row = vec![*t];
        row.extend(outputs.iter().map(|(_, i)| y[*i]));
        rows.push(row);
        if k + 1 == inputs.len() {
            break;
        }
        for (j, e) in eta.iter().enumerate() {
            sim.set_linear_input(j, *e);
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

fn options() -> String {
    format!("StartTime,0.0\nStopTime,{STOP_S:?}\nStepSize,{STEP_S:?}\nRelTol,1e-6\n")
}

fn readme(platform: &str, interface: Interface) -> String {
    let speed = start_of(Binding::Parameter(Parameter::Speed));
    format!(
        "railride {version}: vertical ride comfort of a railway passenger coach (flexible \
carbody on two bogies, 7 degrees of freedom, EN 12299 W_ab-weighted carbody accelerations).
FMI 2.0 {kind} FMU, platform {platform}, exported by railride's fmu-build.

Experiment (railride_ref.opt): 0 to {STOP_S} s, communication step {STEP_S} s (1/128 s),
every parameter at its start value: track.source = axles (the master gives the four axle
heights), vehicle.speed = {speed} m/s (200 km/h), suspension.zeta_c = 0.15.

Inputs (railride_in.csv): every input; track.eta_1..4 [m] are the heights under the four
axles while the coach runs at 200 km/h over one cosine dip of the rail, {depth} mm deep and {DIP_LENGTH_M} m
long, starting {DIP_START_M} m ahead of the carbody centre at t = 0 (each axle reaches it
after its own delay; every input is 0 at t = 0, so the run starts at rest); the damping
factors (1), active forces (0) and the profile input track.eta (0, unused by the axles
source) stay at their start values. Inputs are held over each communication step (no
input derivatives).

Reference (railride_ref.csv): every output of the vehicle model (carbody accelerations,
weighted accelerations comfort.aw_*, coordinates, rates, strokes), computed by the
railride library's own time-domain simulator (railride::sim::Simulator) driven directly
with the same held inputs, without the FMI layer. The step is exact for held inputs
(matrix exponential of the linear system), so a master that holds the inputs reproduces
the reference to rounding.

Regenerate: cargo run --release -p fmu-build (writes target/fmu/cross-check/).
",
        version = env!("CARGO_PKG_VERSION"),
        kind = match interface {
            Interface::CoSimulation => "co-simulation",
        },
        depth = DIP_DEPTH_M * 1e3,
    )
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes `<root>/fmus/2.0/<cs>/<platform>/railride/<version>/railride/` for each FMI 2.0
/// platform folder and interface, with a copy of `fmu`. Returns the folders written.
pub fn write(
    root: &Path,
    fmu: &Path,
    platforms: &[&str],
    interfaces: &[Interface],
) -> Result<Vec<PathBuf>> {
    let (names, rows) = reference()?;
    let (reference, input) = (csv(&names, &rows), input_csv()?);
    let fmu_bytes = std::fs::read(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let _ = std::fs::remove_dir_all(root.join("fmus"));
    let mut dirs = Vec::new();
    for interface in interfaces {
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
            write_file(&dir.join(format!("{MODEL}_ref.opt")), options().as_bytes())?;
            write_file(
                &dir.join("ReadMe.txt"),
                readme(platform, *interface).as_bytes(),
            )?;
            dirs.push(dir);
        }
    }
    Ok(dirs)
}
