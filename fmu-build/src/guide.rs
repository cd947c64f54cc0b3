//! The part of documentation/index.html that is for someone who has only the .fmu: what
//! it is, a quick start for fmpy and for C/C++, and how the comfort index is computed
//! (the README says the same for the repository).

/// HTML sections inserted before the variable table.
pub fn quick_start_html() -> String {
    r#"<h2>Quick start</h2>
<p>With <a href="https://github.com/CATIA-Systems/FMPy">fmpy</a>
(<code>pip install fmpy</code>): 60 s at 250 km/h on the FMU's own random
low-quality track, then the weighted accelerations and the comfort indices.</p>
<pre>from fmpy import simulate_fmu
result = simulate_fmu("railride.fmu", stop_time=60, step_size=1e-3, output_interval=1e-3,
    start_values={"track.source": 4,          # 1 axles, 2 profile, 3 harmonic, 4 random
                  "track.A": 1.080e-6,        # ORE B176 low quality [rad m]; high 4.032e-7
                  "track.seed": 1,
                  "vehicle.speed": 250 / 3.6, # m/s (display unit km/h)
                  "suspension.zeta_c": 0.15},
    output=["comfort.aw_C", "comfort.aw_B1", "comfort.aw_B2",
            "comfort.N_MV_C", "comfort.N_MV_B1", "comfort.N_MV_B2"])
print(result["comfort.N_MV_C"][-1])</pre>
<p>The same in Model Exchange, with fmpy's CVode integrating the coach (the FMU gives
exact derivatives; its 5 s comfort blocks are time events):</p>
<pre>result = simulate_fmu("railride.fmu", fmi_type="ModelExchange", solver="CVode",
    relative_tolerance=1e-8, stop_time=60, output_interval=1e-3, record_events=False,
    start_values={"track.source": 4, "vehicle.speed": 250 / 3.6},
    output=["comfort.aw_C", "comfort.N_MV_C"])</pre>
<p>Your own track: <code>track.source</code> = 1 (axles) and the four heights
<code>track.eta_1..4</code> as inputs (axle 1 leads; axle j is d<sub>j</sub> ahead of
the carbody centre, so it meets the rail d<sub>j</sub>/V earlier), or
<code>track.source</code> = 2 (profile) and only <code>track.eta</code>, the height under
the leading axle, which the FMU delays to the others along the distance it integrates from
<code>vehicle.speed</code>. The internal sources ramp the trailing axles over each step
between their heights at its two ends; give <code>track.eta</code> its derivative
(<code>fmi2SetRealInputDerivatives</code>) to ramp the leading axle too, otherwise it is
held over the step. A controller sets <code>suspension.damping_factor_1/2</code>
(1 = passive) or the actuator forces <code>suspension.force_1/2</code> between steps, from
<code>carbody.vel_B1/_B2</code> and <code>suspension.stroke_rate_1/2</code>.</p>
<p>From C or C++: unzip the FMU, <code>dlopen</code>
<code>binaries/linux64/railride.so</code> and call the standard FMI 2.0 functions (all 44
are exported; a co-simulation master needs these)
(<code>fmi2Instantiate</code> with the GUID of <code>modelDescription.xml</code>,
<code>fmi2SetupExperiment</code>, <code>fmi2EnterInitializationMode</code>, set parameters
and inputs, <code>fmi2ExitInitializationMode</code>, then <code>fmi2SetReal</code>,
<code>fmi2DoStep</code>, <code>fmi2GetReal</code> each step). The value references are in
the table below and in <code>modelDescription.xml</code>.</p>
<h2>The comfort index</h2>
<p>The vertical carbody accelerations at C, B1 and B2 are weighted with the EN 12299
filter W<sub>ab</sub> (band limiting W<sub>a</sub> times the vertical weighting
W<sub>b</sub>): <code>comfort.aw_*</code>. From them the FMU keeps the rms of each
completed 5 s block (<code>comfort.rms5_*</code>) and the standard's
N<sub>MV</sub> = 6 a<sub>95</sub>, a<sub>95</sub> the 95th percentile of the block values
so far (<code>comfort.N_MV_*</code>; EN 12299 evaluates 60 blocks, 5 minutes), and the
Gaussian estimate N = 6 &Phi;<sup>-1</sup>(0.95) &sigma;<sub>w</sub> with &sigma;<sub>w</sub>
the running rms (<code>comfort.N_gauss_*</code>). The frequency-domain study of the
railride library computes &sigma;<sub>w</sub><sup>2</sup> = (1/&pi;)
&int; G(&omega;) |H<sub>acc</sub>(&omega;)|<sup>2</sup> |W<sub>ab</sub>(i&omega;)|<sup>2</sup>
d&omega; from the ORE B176 track density G; a time-domain ride of T seconds scatters around
it by roughly 1/&radic;(T B), B the response's effective bandwidth.</p>
"#
    .to_string()
}
