<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="railride" instantiationToken="{fb8727f1-5271-69ab-aac2-269d420a19ab}" description="Vertical ride comfort of a railway coach: flexible carbody on two bogies (7 DOF) with EN 12299 W_ab-weighted accelerations at C, B1, B2" version="0.1.0" license="MIT OR Apache-2.0" generationTool="railride fmu-build" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="railride" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="railride" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="rad.m">
      <BaseUnit m="1" rad="1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
    </Unit>
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m.nominal_1e-2" unit="m" nominal="0.01"/>
    <Float64Type name="rad.nominal_1e-3" unit="rad" nominal="0.001"/>
    <Float64Type name="m.nominal_1e-4" unit="m" nominal="0.0001"/>
    <Float64Type name="N.s.nominal_1e3" unit="N.s" nominal="1000"/>
    <Float64Type name="N.m.s.nominal_1e4" unit="N.m.s" nominal="10000"/>
    <Float64Type name="N.s.nominal_1e2" unit="N.s" nominal="100"/>
    <Float64Type name="N.m.s.nominal_1e2" unit="N.m.s" nominal="100"/>
    <Float64Type name="m/s.nominal_1e-2" unit="m/s" nominal="0.01"/>
    <Float64Type name="m/s.nominal_1e-4" unit="m/s" nominal="0.0001"/>
    <Float64Type name="m/s.nominal_1e-5" unit="m/s" nominal="0.00001"/>
    <Float64Type name="m/s.nominal_1e-3" unit="m/s" nominal="0.001"/>
    <Float64Type name="m/s.nominal_1e-1" unit="m/s" nominal="0.1"/>
    <Float64Type name="m.nominal_1e0" unit="m" nominal="1"/>
    <Float64Type name="m2/s3.nominal_1e-1" unit="m2/s3" nominal="0.1"/>
    <EnumerationType name="TrackSource">
      <Item name="axles" value="1" description="four inputs track.eta_1..4, one per axle"/>
      <Item name="profile" value="2" description="one input track.eta at the leading axle, delayed to the others by distance"/>
      <Item name="harmonic" value="3" description="internal rail eta_0 cos(2 pi s / Lambda)"/>
      <Item name="random" value="4" description="internal random ORE B176 rail (track.A, track.seed)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Rejected calls and values, with the reason (on unless switched off)"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logCalls" description="Every FMI function call, for debugging a master"/>
    <Category name="logInfo" description="Notes that need no action, logged with status fmi3OK (for example that the tolerance of fmi3EnterInitializationMode is not used: every step is exact)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="carbody.mass" valueReference="0" description="m_c, carbody mass (parameter file key carbody_mass_kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="34000"/>
    <Float64 name="carbody.pitch_inertia" valueReference="1" description="J_c, carbody pitch inertia about its centre (parameter file key carbody_pitch_inertia_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1960000"/>
    <Float64 name="carbody.length" valueReference="2" description="L_c, carbody length (parameter file key carbody_length_m)" causality="parameter" variability="fixed" initial="exact" unit="m" start="26"/>
    <Float64 name="carbody.bending_stiffness" valueReference="3" description="EI, vertical bending stiffness of the carbody beam (parameter file key carbody_bending_stiffness_n_m2)" causality="parameter" variability="fixed" initial="exact" unit="N.m2" start="3020000000"/>
    <Float64 name="carbody.bending.modal_mass" valueReference="4" description="m_mc, modal mass of the first vertical bending mode (parameter file key bending_modal_mass_kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35200"/>
    <Float64 name="carbody.bending.modal_stiffness" valueReference="5" description="k_mc, modal stiffness of the first vertical bending mode (parameter file key bending_modal_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="89000000"/>
    <Float64 name="carbody.bending.modal_damping" valueReference="6" description="c_mc, modal damping of the first vertical bending mode (parameter file key bending_modal_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="53100"/>
    <Float64 name="bogie.mass" valueReference="7" description="m_b, suspended mass of one bogie (parameter file key bogie_mass_kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="3200"/>
    <Float64 name="bogie.pitch_inertia" valueReference="8" description="J_b, pitch inertia of one bogie (parameter file key bogie_pitch_inertia_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="2050"/>
    <Float64 name="geometry.pivot_spacing" valueReference="9" description="2 a_c, distance between the bogie pivots (= rear_support - front_support) (parameter file key bogie_pivot_spacing_m)" causality="parameter" variability="fixed" initial="exact" unit="m" start="19"/>
    <Float64 name="geometry.wheelbase" valueReference="10" description="2 a_b, bogie wheelbase (shorter than the pivot spacing) (parameter file key bogie_wheelbase_m)" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.56"/>
    <Float64 name="geometry.front_support" valueReference="11" description="l1, front support point from the carbody's front end (parameter file key front_support_m)" causality="parameter" variability="fixed" initial="exact" unit="m" start="3.5"/>
    <Float64 name="geometry.rear_support" valueReference="12" description="l2, rear support point from the carbody's front end (= length - front_support) (parameter file key rear_support_m)" causality="parameter" variability="fixed" initial="exact" unit="m" start="22.5"/>
    <Float64 name="geometry.carbody_axis_height" valueReference="13" description="h_c, carbody neutral axis above the longitudinal link (parameter file key carbody_axis_height_m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="1.3"/>
    <Float64 name="geometry.link_height" valueReference="14" description="h_b, longitudinal link above the bogie centre (parameter file key link_height_m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.2"/>
    <Float64 name="suspension.secondary.vertical_stiffness" valueReference="15" description="k_zc, vertical secondary stiffness per side (parameter file key secondary_vertical_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="600000"/>
    <Float64 name="suspension.secondary.longitudinal_stiffness" valueReference="16" description="k_xc, longitudinal secondary stiffness per side (parameter file key secondary_longitudinal_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2000000"/>
    <Float64 name="suspension.secondary.longitudinal_damping" valueReference="17" description="c_xc, longitudinal secondary damping per side (parameter file key secondary_longitudinal_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="25000"/>
    <Float64 name="suspension.secondary.rotational_stiffness" valueReference="18" description="k_thc, rotational secondary stiffness per side (parameter file key secondary_rotational_stiffness_n_m_per_rad)" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="128000"/>
    <Float64 name="suspension.secondary.rotational_damping" valueReference="19" description="c_thc, rotational secondary damping per side (parameter file key secondary_rotational_damping_n_m_s_per_rad)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" start="1000"/>
    <Float64 name="suspension.primary.vertical_stiffness" valueReference="20" description="k_zb, vertical primary stiffness per side (parameter file key primary_vertical_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="1100000"/>
    <Float64 name="suspension.primary.vertical_damping" valueReference="21" description="c_zb, vertical primary damping per side (parameter file key primary_vertical_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="13050"/>
    <Float64 name="suspension.zeta_c" valueReference="22" description="Secondary vertical damping ratio zeta_c: c_zc = zeta_c sqrt(k_zc m_c) per side" causality="parameter" variability="tunable" initial="exact" unit="1" min="0" max="10" start="0.15"/>
    <Float64 name="vehicle.speed" valueReference="23" description="Running speed V: the carbody centre travels V h per communication step (held over the step, may change between steps), which moves the internal track sources (profile, harmonic, random) under the axles; not used by `axles`" causality="parameter" variability="tunable" initial="exact" unit="m/s" displayUnit="km/h" start="55.55555555555556"/>
    <Float64 name="track.eta_1" valueReference="24" description="Vertical track irregularity under axle 1 (leading axle of bogie 1), up positive" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="track.eta_2" valueReference="25" description="Vertical track irregularity under axle 2 (trailing axle of bogie 1), up positive" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="track.eta_3" valueReference="26" description="Vertical track irregularity under axle 3 (leading axle of bogie 2), up positive" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="track.eta_4" valueReference="27" description="Vertical track irregularity under axle 4 (trailing axle of bogie 2), up positive" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="suspension.damping_factor_1" valueReference="28" description="Factor on the vertical secondary damping of bogie 1 (semi-active control); held over each communication step" causality="input" variability="continuous" unit="1" min="0" max="100" start="1"/>
    <Float64 name="suspension.damping_factor_2" valueReference="29" description="Factor on the vertical secondary damping of bogie 2 (semi-active control); held over each communication step" causality="input" variability="continuous" unit="1" min="0" max="100" start="1"/>
    <Float64 name="suspension.force_1" valueReference="30" description="Active force between bogie 1 and the carbody at the secondary suspension; positive lifts the carbody" causality="input" variability="continuous" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="suspension.force_2" valueReference="31" description="Active force between bogie 2 and the carbody at the secondary suspension; positive lifts the carbody" causality="input" variability="continuous" unit="N" displayUnit="kN" start="0"/>
    <Float64 name="carbody.acc_C" valueReference="32" description="Vertical carbody acceleration at the carbody centre C" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="carbody.acc_B1" valueReference="33" description="Vertical carbody acceleration above the front bogie pivot B1" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="carbody.acc_B2" valueReference="34" description="Vertical carbody acceleration above the rear bogie pivot B2" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="comfort.aw_C" valueReference="35" description="EN 12299 W_ab-weighted vertical acceleration at the carbody centre C (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="comfort.aw_B1" valueReference="36" description="EN 12299 W_ab-weighted vertical acceleration above the front bogie pivot B1 (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="comfort.aw_B2" valueReference="37" description="EN 12299 W_ab-weighted vertical acceleration above the rear bogie pivot B2 (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="coordinates.z_c" valueReference="38" description="carbody bounce (from static equilibrium)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="coordinates.th_c" valueReference="39" description="carbody pitch, nose up (from static equilibrium)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="coordinates.T_c" valueReference="40" description="carbody first bending modal coordinate (from static equilibrium)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="coordinates.z_b1" valueReference="41" description="front bogie bounce (from static equilibrium)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="coordinates.th_b1" valueReference="42" description="front bogie pitch (from static equilibrium)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="coordinates.z_b2" valueReference="43" description="rear bogie bounce (from static equilibrium)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="coordinates.th_b2" valueReference="44" description="rear bogie pitch (from static equilibrium)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="rates.z_c" valueReference="45" description="Rate of the carbody bounce" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="rates.th_c" valueReference="46" description="Rate of the carbody pitch, nose up" causality="output" variability="continuous" unit="rad/s"/>
    <Float64 name="rates.T_c" valueReference="47" description="Rate of the carbody first bending modal coordinate" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="rates.z_b1" valueReference="48" description="Rate of the front bogie bounce" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="rates.th_b1" valueReference="49" description="Rate of the front bogie pitch" causality="output" variability="continuous" unit="rad/s"/>
    <Float64 name="rates.z_b2" valueReference="50" description="Rate of the rear bogie bounce" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="rates.th_b2" valueReference="51" description="Rate of the rear bogie pitch" causality="output" variability="continuous" unit="rad/s"/>
    <Float64 name="suspension.stroke_1" valueReference="52" description="Vertical secondary suspension stroke of bogie 1: carbody above the pivot minus bogie, extension positive" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="suspension.stroke_2" valueReference="53" description="Vertical secondary suspension stroke of bogie 2: carbody above the pivot minus bogie, extension positive" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="suspension.stroke_rate_1" valueReference="54" description="Rate of suspension.stroke_1 (what a damper of bogie 1 sees)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="suspension.stroke_rate_2" valueReference="55" description="Rate of suspension.stroke_2 (what a damper of bogie 2 sees)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="carbody.vel_B1" valueReference="56" description="Vertical carbody velocity above bogie pivot B1 (skyhook control)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="carbody.vel_B2" valueReference="57" description="Vertical carbody velocity above bogie pivot B2 (skyhook control)" causality="output" variability="continuous" unit="m/s"/>
    <Enumeration name="track.source" valueReference="58" description="Which source feeds the axles: axles = the four inputs track.eta_1..4; profile = the input track.eta at the leading axle, delayed to axles 2-4 by distance; harmonic = internal rail track.harmonic.amplitude cos(2 pi s / track.harmonic.wavelength); random = internal ORE B176 rail of roughness track.A and seed track.seed" causality="parameter" variability="fixed" initial="exact" declaredType="TrackSource" start="1"/>
    <Float64 name="track.eta" valueReference="59" description="Vertical irregularity under the leading axle (profile source; ignored by the others), up positive; recorded against distance and replayed to axles 2-4, held over each communication step" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="track.harmonic.amplitude" valueReference="60" description="Amplitude eta_0 of the harmonic rail eta(s) = eta_0 cos(2 pi s / Lambda), s the distance of the rail point (harmonic source)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="1" start="0.001"/>
    <Float64 name="track.harmonic.wavelength" valueReference="61" description="Wavelength Lambda of the harmonic rail (harmonic source)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="10000" start="20"/>
    <Float64 name="track.A" valueReference="62" description="Roughness A of the ORE B176 spectrum of the random rail: low-quality track 1.08e-6 (default), high-quality track 4.032e-7 rad m" causality="parameter" variability="fixed" initial="exact" unit="rad.m" start="0.00000108"/>
    <Int32 name="track.seed" valueReference="63" description="Seed of the random rail: the same seed gives the same rail, bit for bit, on every run, for every step size and across FMU states" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
    <Float64 name="track.distance" valueReference="64" description="Distance travelled by the carbody centre since the start (integral of vehicle.speed)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="track.eta_applied_1" valueReference="65" description="Irregularity applied under axle 1 at the current time, from whichever source feeds the axles" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="track.eta_applied_2" valueReference="66" description="Irregularity applied under axle 2 at the current time, from whichever source feeds the axles" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="track.eta_applied_3" valueReference="67" description="Irregularity applied under axle 3 at the current time, from whichever source feeds the axles" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="track.eta_applied_4" valueReference="68" description="Irregularity applied under axle 4 at the current time, from whichever source feeds the axles" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="comfort.rms5_C" valueReference="69" description="rms of comfort.aw_C (at the carbody centre C) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete" unit="m/s2"/>
    <Float64 name="comfort.N_MV_C" valueReference="70" description="EN 12299 standard method, vertical part, at the carbody centre C: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_C so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete" unit="1"/>
    <Float64 name="comfort.N_gauss_C" valueReference="71" description="Gaussian estimate of N_MV at the carbody centre C, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_C over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous" unit="1"/>
    <Float64 name="comfort.rms5_B1" valueReference="72" description="rms of comfort.aw_B1 (above the front bogie pivot B1) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete" unit="m/s2"/>
    <Float64 name="comfort.N_MV_B1" valueReference="73" description="EN 12299 standard method, vertical part, above the front bogie pivot B1: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_B1 so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete" unit="1"/>
    <Float64 name="comfort.N_gauss_B1" valueReference="74" description="Gaussian estimate of N_MV above the front bogie pivot B1, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_B1 over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous" unit="1"/>
    <Float64 name="comfort.rms5_B2" valueReference="75" description="rms of comfort.aw_B2 (above the rear bogie pivot B2) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete" unit="m/s2"/>
    <Float64 name="comfort.N_MV_B2" valueReference="76" description="EN 12299 standard method, vertical part, above the rear bogie pivot B2: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_B2 so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete" unit="1"/>
    <Float64 name="comfort.N_gauss_B2" valueReference="77" description="Gaussian estimate of N_MV above the rear bogie pivot B2, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_B2 over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous" unit="1"/>
    <Float64 name="time" valueReference="78" description="Simulation time (the independent variable)" causality="independent" variability="continuous"/>
    <Float64 name="states.z_c" valueReference="79" description="Continuous state: carbody bounce (equals coordinates.z_c)" causality="local" variability="continuous" initial="calculated" declaredType="m.nominal_1e-2" unit="m" displayUnit="mm"/>
    <Float64 name="states.th_c" valueReference="80" description="Continuous state: carbody pitch (equals coordinates.th_c)" causality="local" variability="continuous" initial="calculated" declaredType="rad.nominal_1e-3" unit="rad" displayUnit="deg"/>
    <Float64 name="states.T_c" valueReference="81" description="Continuous state: carbody first bending modal coordinate (equals coordinates.T_c)" causality="local" variability="continuous" initial="calculated" declaredType="m.nominal_1e-4" unit="m" displayUnit="mm"/>
    <Float64 name="states.z_b1" valueReference="82" description="Continuous state: front bogie bounce (equals coordinates.z_b1)" causality="local" variability="continuous" initial="calculated" declaredType="m.nominal_1e-2" unit="m" displayUnit="mm"/>
    <Float64 name="states.th_b1" valueReference="83" description="Continuous state: front bogie pitch (equals coordinates.th_b1)" causality="local" variability="continuous" initial="calculated" declaredType="rad.nominal_1e-3" unit="rad" displayUnit="deg"/>
    <Float64 name="states.z_b2" valueReference="84" description="Continuous state: rear bogie bounce (equals coordinates.z_b2)" causality="local" variability="continuous" initial="calculated" declaredType="m.nominal_1e-2" unit="m" displayUnit="mm"/>
    <Float64 name="states.th_b2" valueReference="85" description="Continuous state: rear bogie pitch (equals coordinates.th_b2)" causality="local" variability="continuous" initial="calculated" declaredType="rad.nominal_1e-3" unit="rad" displayUnit="deg"/>
    <Float64 name="states.momentum_z_c" valueReference="86" description="Continuous state: generalised momentum of the carbody bounce, (M p' - P eta)_z_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.s.nominal_1e3" unit="N.s"/>
    <Float64 name="states.momentum_th_c" valueReference="87" description="Continuous state: generalised momentum of the carbody pitch, (M p' - P eta)_th_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.m.s.nominal_1e4" unit="N.m.s"/>
    <Float64 name="states.momentum_T_c" valueReference="88" description="Continuous state: generalised momentum of the carbody first bending modal coordinate, (M p' - P eta)_T_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.s.nominal_1e2" unit="N.s"/>
    <Float64 name="states.momentum_z_b1" valueReference="89" description="Continuous state: generalised momentum of the front bogie bounce, (M p' - P eta)_z_b1: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.s.nominal_1e2" unit="N.s"/>
    <Float64 name="states.momentum_th_b1" valueReference="90" description="Continuous state: generalised momentum of the front bogie pitch, (M p' - P eta)_th_b1: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.m.s.nominal_1e2" unit="N.m.s"/>
    <Float64 name="states.momentum_z_b2" valueReference="91" description="Continuous state: generalised momentum of the rear bogie bounce, (M p' - P eta)_z_b2: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.s.nominal_1e2" unit="N.s"/>
    <Float64 name="states.momentum_th_b2" valueReference="92" description="Continuous state: generalised momentum of the rear bogie pitch, (M p' - P eta)_th_b2: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated" declaredType="N.m.s.nominal_1e2" unit="N.m.s"/>
    <Float64 name="states.filter_C_1" valueReference="93" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_C_2" valueReference="94" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_C_3" valueReference="95" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-4" unit="m/s"/>
    <Float64 name="states.filter_C_4" valueReference="96" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-5" unit="m/s"/>
    <Float64 name="states.filter_C_5" valueReference="97" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_C_6" valueReference="98" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_C_7" valueReference="99" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_C_8" valueReference="100" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-4" unit="m/s"/>
    <Float64 name="states.filter_B1_1" valueReference="101" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B1_2" valueReference="102" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B1_3" valueReference="103" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_B1_4" valueReference="104" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-5" unit="m/s"/>
    <Float64 name="states.filter_B1_5" valueReference="105" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B1_6" valueReference="106" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B1_7" valueReference="107" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_B1_8" valueReference="108" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-4" unit="m/s"/>
    <Float64 name="states.filter_B2_1" valueReference="109" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B2_2" valueReference="110" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-1" unit="m/s"/>
    <Float64 name="states.filter_B2_3" valueReference="111" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_B2_4" valueReference="112" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-5" unit="m/s"/>
    <Float64 name="states.filter_B2_5" valueReference="113" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B2_6" valueReference="114" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-2" unit="m/s"/>
    <Float64 name="states.filter_B2_7" valueReference="115" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-3" unit="m/s"/>
    <Float64 name="states.filter_B2_8" valueReference="116" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated" declaredType="m/s.nominal_1e-4" unit="m/s"/>
    <Float64 name="states.distance" valueReference="117" description="Continuous state: distance travelled by the carbody centre, d/dt = vehicle.speed (equals track.distance); the internal rails are functions of it" causality="local" variability="continuous" initial="calculated" declaredType="m.nominal_1e0" unit="m"/>
    <Float64 name="states.aw2_integral_C" valueReference="118" description="Continuous state: integral of comfort.aw_C^2 over the current 5 s block, d/dt = comfort.aw_C^2; reset to 0 at each block end (a time event), where comfort.rms5_C = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3.nominal_1e-1" unit="m2/s3"/>
    <Float64 name="states.aw2_integral_B1" valueReference="119" description="Continuous state: integral of comfort.aw_B1^2 over the current 5 s block, d/dt = comfort.aw_B1^2; reset to 0 at each block end (a time event), where comfort.rms5_B1 = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3.nominal_1e-1" unit="m2/s3"/>
    <Float64 name="states.aw2_integral_B2" valueReference="120" description="Continuous state: integral of comfort.aw_B2^2 over the current 5 s block, d/dt = comfort.aw_B2^2; reset to 0 at each block end (a time event), where comfort.rms5_B2 = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3.nominal_1e-1" unit="m2/s3"/>
    <Float64 name="der(states.z_c)" valueReference="121" description="Time derivative of states.z_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="79"/>
    <Float64 name="der(states.th_c)" valueReference="122" description="Time derivative of states.th_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="80"/>
    <Float64 name="der(states.T_c)" valueReference="123" description="Time derivative of states.T_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="81"/>
    <Float64 name="der(states.z_b1)" valueReference="124" description="Time derivative of states.z_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="82"/>
    <Float64 name="der(states.th_b1)" valueReference="125" description="Time derivative of states.th_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="83"/>
    <Float64 name="der(states.z_b2)" valueReference="126" description="Time derivative of states.z_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="84"/>
    <Float64 name="der(states.th_b2)" valueReference="127" description="Time derivative of states.th_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="85"/>
    <Float64 name="der(states.momentum_z_c)" valueReference="128" description="Time derivative of states.momentum_z_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N" derivative="86"/>
    <Float64 name="der(states.momentum_th_c)" valueReference="129" description="Time derivative of states.momentum_th_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="87"/>
    <Float64 name="der(states.momentum_T_c)" valueReference="130" description="Time derivative of states.momentum_T_c (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N" derivative="88"/>
    <Float64 name="der(states.momentum_z_b1)" valueReference="131" description="Time derivative of states.momentum_z_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N" derivative="89"/>
    <Float64 name="der(states.momentum_th_b1)" valueReference="132" description="Time derivative of states.momentum_th_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="90"/>
    <Float64 name="der(states.momentum_z_b2)" valueReference="133" description="Time derivative of states.momentum_z_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N" derivative="91"/>
    <Float64 name="der(states.momentum_th_b2)" valueReference="134" description="Time derivative of states.momentum_th_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="92"/>
    <Float64 name="der(states.filter_C_1)" valueReference="135" description="Time derivative of states.filter_C_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="93"/>
    <Float64 name="der(states.filter_C_2)" valueReference="136" description="Time derivative of states.filter_C_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="94"/>
    <Float64 name="der(states.filter_C_3)" valueReference="137" description="Time derivative of states.filter_C_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="95"/>
    <Float64 name="der(states.filter_C_4)" valueReference="138" description="Time derivative of states.filter_C_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="96"/>
    <Float64 name="der(states.filter_C_5)" valueReference="139" description="Time derivative of states.filter_C_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="97"/>
    <Float64 name="der(states.filter_C_6)" valueReference="140" description="Time derivative of states.filter_C_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="98"/>
    <Float64 name="der(states.filter_C_7)" valueReference="141" description="Time derivative of states.filter_C_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="99"/>
    <Float64 name="der(states.filter_C_8)" valueReference="142" description="Time derivative of states.filter_C_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="100"/>
    <Float64 name="der(states.filter_B1_1)" valueReference="143" description="Time derivative of states.filter_B1_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="101"/>
    <Float64 name="der(states.filter_B1_2)" valueReference="144" description="Time derivative of states.filter_B1_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="102"/>
    <Float64 name="der(states.filter_B1_3)" valueReference="145" description="Time derivative of states.filter_B1_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="103"/>
    <Float64 name="der(states.filter_B1_4)" valueReference="146" description="Time derivative of states.filter_B1_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="104"/>
    <Float64 name="der(states.filter_B1_5)" valueReference="147" description="Time derivative of states.filter_B1_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="105"/>
    <Float64 name="der(states.filter_B1_6)" valueReference="148" description="Time derivative of states.filter_B1_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="106"/>
    <Float64 name="der(states.filter_B1_7)" valueReference="149" description="Time derivative of states.filter_B1_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="107"/>
    <Float64 name="der(states.filter_B1_8)" valueReference="150" description="Time derivative of states.filter_B1_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="108"/>
    <Float64 name="der(states.filter_B2_1)" valueReference="151" description="Time derivative of states.filter_B2_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="109"/>
    <Float64 name="der(states.filter_B2_2)" valueReference="152" description="Time derivative of states.filter_B2_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="110"/>
    <Float64 name="der(states.filter_B2_3)" valueReference="153" description="Time derivative of states.filter_B2_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="111"/>
    <Float64 name="der(states.filter_B2_4)" valueReference="154" description="Time derivative of states.filter_B2_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="112"/>
    <Float64 name="der(states.filter_B2_5)" valueReference="155" description="Time derivative of states.filter_B2_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="113"/>
    <Float64 name="der(states.filter_B2_6)" valueReference="156" description="Time derivative of states.filter_B2_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="114"/>
    <Float64 name="der(states.filter_B2_7)" valueReference="157" description="Time derivative of states.filter_B2_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="115"/>
    <Float64 name="der(states.filter_B2_8)" valueReference="158" description="Time derivative of states.filter_B2_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="116"/>
    <Float64 name="der(states.distance)" valueReference="159" description="Time derivative of states.distance (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="117"/>
    <Float64 name="der(states.aw2_integral_C)" valueReference="160" description="Time derivative of states.aw2_integral_C (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m2/s4" derivative="118"/>
    <Float64 name="der(states.aw2_integral_B1)" valueReference="161" description="Time derivative of states.aw2_integral_B1 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m2/s4" derivative="119"/>
    <Float64 name="der(states.aw2_integral_B2)" valueReference="162" description="Time derivative of states.aw2_integral_B2 (Model Exchange)" causality="local" variability="continuous" initial="calculated" unit="m2/s4" derivative="120"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
    <Output valueReference="33" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
    <Output valueReference="34" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
    <Output valueReference="35" dependencies="99 100"/>
    <Output valueReference="36" dependencies="107 108"/>
    <Output valueReference="37" dependencies="115 116"/>
    <Output valueReference="38" dependencies="79"/>
    <Output valueReference="39" dependencies="80"/>
    <Output valueReference="40" dependencies="81"/>
    <Output valueReference="41" dependencies="82"/>
    <Output valueReference="42" dependencies="83"/>
    <Output valueReference="43" dependencies="84"/>
    <Output valueReference="44" dependencies="85"/>
    <Output valueReference="45" dependencies="86"/>
    <Output valueReference="46" dependencies="87"/>
    <Output valueReference="47" dependencies="88"/>
    <Output valueReference="48" dependencies="24 25 59 89 117"/>
    <Output valueReference="49" dependencies="24 25 59 90 117"/>
    <Output valueReference="50" dependencies="26 27 91 117"/>
    <Output valueReference="51" dependencies="26 27 92 117"/>
    <Output valueReference="52" dependencies="79 80 81 82"/>
    <Output valueReference="53" dependencies="79 80 81 84"/>
    <Output valueReference="54" dependencies="24 25 59 86 87 88 89 117"/>
    <Output valueReference="55" dependencies="26 27 86 87 88 91 117"/>
    <Output valueReference="56" dependencies="86 87 88"/>
    <Output valueReference="57" dependencies="86 87 88"/>
    <Output valueReference="64" dependencies="117"/>
    <Output valueReference="65" dependencies="24 59 117"/>
    <Output valueReference="66" dependencies="25 117"/>
    <Output valueReference="67" dependencies="26 117"/>
    <Output valueReference="68" dependencies="27 117"/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies="118"/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies="119"/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies="120"/>
    <ContinuousStateDerivative valueReference="121" dependencies="86"/>
    <ContinuousStateDerivative valueReference="122" dependencies="87"/>
    <ContinuousStateDerivative valueReference="123" dependencies="88"/>
    <ContinuousStateDerivative valueReference="124" dependencies="24 25 59 89 117"/>
    <ContinuousStateDerivative valueReference="125" dependencies="24 25 59 90 117"/>
    <ContinuousStateDerivative valueReference="126" dependencies="26 27 59 91 117"/>
    <ContinuousStateDerivative valueReference="127" dependencies="26 27 59 92 117"/>
    <ContinuousStateDerivative valueReference="128" dependencies="24 25 26 27 28 29 30 31 59 79 81 82 84 86 87 88 89 91 117"/>
    <ContinuousStateDerivative valueReference="129" dependencies="24 25 26 27 28 29 30 31 59 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
    <ContinuousStateDerivative valueReference="130" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
    <ContinuousStateDerivative valueReference="131" dependencies="24 25 28 30 59 79 80 81 82 86 87 88 89 117"/>
    <ContinuousStateDerivative valueReference="132" dependencies="24 25 59 80 81 83 87 88 90 117"/>
    <ContinuousStateDerivative valueReference="133" dependencies="26 27 29 31 59 79 80 81 84 86 87 88 91 117"/>
    <ContinuousStateDerivative valueReference="134" dependencies="26 27 59 80 81 85 87 88 92 117"/>
    <ContinuousStateDerivative valueReference="135" dependencies="94"/>
    <ContinuousStateDerivative valueReference="136" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 117"/>
    <ContinuousStateDerivative valueReference="137" dependencies="96"/>
    <ContinuousStateDerivative valueReference="138" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 117"/>
    <ContinuousStateDerivative valueReference="139" dependencies="98"/>
    <ContinuousStateDerivative valueReference="140" dependencies="95 97 98"/>
    <ContinuousStateDerivative valueReference="141" dependencies="100"/>
    <ContinuousStateDerivative valueReference="142" dependencies="95 97 98 99 100"/>
    <ContinuousStateDerivative valueReference="143" dependencies="102"/>
    <ContinuousStateDerivative valueReference="144" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 101 102 117"/>
    <ContinuousStateDerivative valueReference="145" dependencies="104"/>
    <ContinuousStateDerivative valueReference="146" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 101 102 103 104 117"/>
    <ContinuousStateDerivative valueReference="147" dependencies="106"/>
    <ContinuousStateDerivative valueReference="148" dependencies="103 105 106"/>
    <ContinuousStateDerivative valueReference="149" dependencies="108"/>
    <ContinuousStateDerivative valueReference="150" dependencies="103 105 106 107 108"/>
    <ContinuousStateDerivative valueReference="151" dependencies="110"/>
    <ContinuousStateDerivative valueReference="152" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 109 110 117"/>
    <ContinuousStateDerivative valueReference="153" dependencies="112"/>
    <ContinuousStateDerivative valueReference="154" dependencies="24 25 26 27 28 29 30 31 59 79 80 81 82 83 84 85 86 87 88 89 90 91 92 109 110 111 112 117"/>
    <ContinuousStateDerivative valueReference="155" dependencies="114"/>
    <ContinuousStateDerivative valueReference="156" dependencies="111 113 114"/>
    <ContinuousStateDerivative valueReference="157" dependencies="116"/>
    <ContinuousStateDerivative valueReference="158" dependencies="111 113 114 115 116"/>
    <ContinuousStateDerivative valueReference="159" dependencies=""/>
    <ContinuousStateDerivative valueReference="160" dependencies="99 100"/>
    <ContinuousStateDerivative valueReference="161" dependencies="107 108"/>
    <ContinuousStateDerivative valueReference="162" dependencies="115 116"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
  </ModelStructure>
</fmiModelDescription>
