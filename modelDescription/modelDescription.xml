<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="railride" guid="{fb8727f1-5271-69ab-522a-653196c4a56b}" description="Vertical ride comfort of a railway coach: flexible carbody on two bogies (7 DOF) with EN 12299 W_ab-weighted accelerations at C, B1, B2 (Model Exchange and Co-Simulation)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="railride fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="railride" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="railride" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <SimpleType name="TrackSource">
      <Enumeration>
        <Item name="axles" value="1" description="four inputs track.eta_1..4, one per axle"/>
        <Item name="profile" value="2" description="one input track.eta at the leading axle, delayed to the others by distance"/>
        <Item name="harmonic" value="3" description="internal rail eta_0 cos(2 pi s / Lambda)"/>
        <Item name="random" value="4" description="internal random ORE B176 rail (track.A, track.seed)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Rejected calls and values, with the reason (on unless switched off)"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logCalls" description="Every FMI function call, for debugging a master"/>
    <Category name="logInfo" description="Notes that need no action, logged with status fmi2OK (for example that the tolerance of fmi2SetupExperiment is not used: every step is exact)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="carbody.mass" valueReference="0" description="m_c, carbody mass (parameter file key carbody_mass_kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="34000"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.pitch_inertia" valueReference="1" description="J_c, carbody pitch inertia about its centre (parameter file key carbody_pitch_inertia_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1960000"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.length" valueReference="2" description="L_c, carbody length (parameter file key carbody_length_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="26"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.bending_stiffness" valueReference="3" description="EI, vertical bending stiffness of the carbody beam (parameter file key carbody_bending_stiffness_n_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="3020000000"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.bending.modal_mass" valueReference="4" description="m_mc, modal mass of the first vertical bending mode (parameter file key bending_modal_mass_kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35200"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.bending.modal_stiffness" valueReference="5" description="k_mc, modal stiffness of the first vertical bending mode (parameter file key bending_modal_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="89000000"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.bending.modal_damping" valueReference="6" description="c_mc, modal damping of the first vertical bending mode (parameter file key bending_modal_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="53100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.mass" valueReference="7" description="m_b, suspended mass of one bogie (parameter file key bogie_mass_kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3200"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.pitch_inertia" valueReference="8" description="J_b, pitch inertia of one bogie (parameter file key bogie_pitch_inertia_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2050"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.pivot_spacing" valueReference="9" description="2 a_c, distance between the bogie pivots (= rear_support - front_support) (parameter file key bogie_pivot_spacing_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="19"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.wheelbase" valueReference="10" description="2 a_b, bogie wheelbase (shorter than the pivot spacing) (parameter file key bogie_wheelbase_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.56"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.front_support" valueReference="11" description="l1, front support point from the carbody's front end (parameter file key front_support_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.rear_support" valueReference="12" description="l2, rear support point from the carbody's front end (= length - front_support) (parameter file key rear_support_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="22.5"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.carbody_axis_height" valueReference="13" description="h_c, carbody neutral axis above the longitudinal link (parameter file key carbody_axis_height_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.link_height" valueReference="14" description="h_b, longitudinal link above the bogie centre (parameter file key link_height_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.secondary.vertical_stiffness" valueReference="15" description="k_zc, vertical secondary stiffness per side (parameter file key secondary_vertical_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.secondary.longitudinal_stiffness" valueReference="16" description="k_xc, longitudinal secondary stiffness per side (parameter file key secondary_longitudinal_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.secondary.longitudinal_damping" valueReference="17" description="c_xc, longitudinal secondary damping per side (parameter file key secondary_longitudinal_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="25000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.secondary.rotational_stiffness" valueReference="18" description="k_thc, rotational secondary stiffness per side (parameter file key secondary_rotational_stiffness_n_m_per_rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="128000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.secondary.rotational_damping" valueReference="19" description="c_thc, rotational secondary damping per side (parameter file key secondary_rotational_damping_n_m_s_per_rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.primary.vertical_stiffness" valueReference="20" description="k_zb, vertical primary stiffness per side (parameter file key primary_vertical_stiffness_n_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.primary.vertical_damping" valueReference="21" description="c_zb, vertical primary damping per side (parameter file key primary_vertical_damping_n_s_per_m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="13050" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.zeta_c" valueReference="22" description="Secondary vertical damping ratio zeta_c: c_zc = zeta_c sqrt(k_zc m_c) per side" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.15" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="23" description="Running speed V: the carbody centre travels V h per communication step (held over the step, may change between steps), which moves the internal track sources (profile, harmonic, random) under the axles; not used by `axles`" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="55.55555555555556"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_1" valueReference="24" description="Vertical track irregularity under axle 1 (leading axle of bogie 1), up positive" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_2" valueReference="25" description="Vertical track irregularity under axle 2 (trailing axle of bogie 1), up positive" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_3" valueReference="26" description="Vertical track irregularity under axle 3 (leading axle of bogie 2), up positive" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_4" valueReference="27" description="Vertical track irregularity under axle 4 (trailing axle of bogie 2), up positive" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damping_factor_1" valueReference="28" description="Factor on the vertical secondary damping of bogie 1 (semi-active control); held over each communication step" causality="input" variability="continuous">
      <Real unit="1" start="1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damping_factor_2" valueReference="29" description="Factor on the vertical secondary damping of bogie 2 (semi-active control); held over each communication step" causality="input" variability="continuous">
      <Real unit="1" start="1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.force_1" valueReference="30" description="Active force between bogie 1 and the carbody at the secondary suspension; positive lifts the carbody" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.force_2" valueReference="31" description="Active force between bogie 2 and the carbody at the secondary suspension; positive lifts the carbody" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_C" valueReference="32" description="Vertical carbody acceleration at the carbody centre C" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_B1" valueReference="33" description="Vertical carbody acceleration above the front bogie pivot B1" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.acc_B2" valueReference="34" description="Vertical carbody acceleration above the rear bogie pivot B2" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.aw_C" valueReference="35" description="EN 12299 W_ab-weighted vertical acceleration at the carbody centre C (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.aw_B1" valueReference="36" description="EN 12299 W_ab-weighted vertical acceleration above the front bogie pivot B1 (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.aw_B2" valueReference="37" description="EN 12299 W_ab-weighted vertical acceleration above the rear bogie pivot B2 (its rms over 5 s blocks gives N_MV)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.z_c" valueReference="38" description="carbody bounce (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.th_c" valueReference="39" description="carbody pitch, nose up (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.T_c" valueReference="40" description="carbody first bending modal coordinate (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.z_b1" valueReference="41" description="front bogie bounce (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.th_b1" valueReference="42" description="front bogie pitch (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.z_b2" valueReference="43" description="rear bogie bounce (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="coordinates.th_b2" valueReference="44" description="rear bogie pitch (from static equilibrium)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rates.z_c" valueReference="45" description="Rate of the carbody bounce" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.th_c" valueReference="46" description="Rate of the carbody pitch, nose up" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.T_c" valueReference="47" description="Rate of the carbody first bending modal coordinate" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.z_b1" valueReference="48" description="Rate of the front bogie bounce" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.th_b1" valueReference="49" description="Rate of the front bogie pitch" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.z_b2" valueReference="50" description="Rate of the rear bogie bounce" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rates.th_b2" valueReference="51" description="Rate of the rear bogie pitch" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stroke_1" valueReference="52" description="Vertical secondary suspension stroke of bogie 1: carbody above the pivot minus bogie, extension positive" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stroke_2" valueReference="53" description="Vertical secondary suspension stroke of bogie 2: carbody above the pivot minus bogie, extension positive" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stroke_rate_1" valueReference="54" description="Rate of suspension.stroke_1 (what a damper of bogie 1 sees)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stroke_rate_2" valueReference="55" description="Rate of suspension.stroke_2 (what a damper of bogie 2 sees)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.vel_B1" valueReference="56" description="Vertical carbody velocity above bogie pivot B1 (skyhook control)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="carbody.vel_B2" valueReference="57" description="Vertical carbody velocity above bogie pivot B2 (skyhook control)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="track.source" valueReference="58" description="Which source feeds the axles: axles = the four inputs track.eta_1..4; profile = the input track.eta at the leading axle, delayed to axles 2-4 by distance; harmonic = internal rail track.harmonic.amplitude cos(2 pi s / track.harmonic.wavelength); random = internal ORE B176 rail of roughness track.A and seed track.seed" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta" valueReference="59" description="Vertical irregularity under the leading axle (profile source; ignored by the others), up positive; recorded against distance and replayed to axles 2-4, held over a step or ramped with its derivative (fmi2SetRealInputDerivatives)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.harmonic.amplitude" valueReference="60" description="Amplitude eta_0 of the harmonic rail eta(s) = eta_0 cos(2 pi s / Lambda), s the distance of the rail point (harmonic source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.harmonic.wavelength" valueReference="61" description="Wavelength Lambda of the harmonic rail (harmonic source)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20" min="0.1" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="track.A" valueReference="62" description="Roughness A of the ORE B176 spectrum of the random rail: low-quality track 1.08e-6 (default), high-quality track 4.032e-7 rad m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.m" start="0.00000108"/>
    </ScalarVariable>
    <ScalarVariable name="track.seed" valueReference="63" description="Seed of the random rail: the same seed gives the same rail, bit for bit, on every run, for every step size and across FMU states" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="track.distance" valueReference="64" description="Distance travelled by the carbody centre since the start (integral of vehicle.speed)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_applied_1" valueReference="65" description="Irregularity applied under axle 1 at the current time, from whichever source feeds the axles" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_applied_2" valueReference="66" description="Irregularity applied under axle 2 at the current time, from whichever source feeds the axles" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_applied_3" valueReference="67" description="Irregularity applied under axle 3 at the current time, from whichever source feeds the axles" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="track.eta_applied_4" valueReference="68" description="Irregularity applied under axle 4 at the current time, from whichever source feeds the axles" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.rms5_C" valueReference="69" description="rms of comfort.aw_C (at the carbody centre C) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_MV_C" valueReference="70" description="EN 12299 standard method, vertical part, at the carbody centre C: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_C so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_gauss_C" valueReference="71" description="Gaussian estimate of N_MV at the carbody centre C, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_C over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.rms5_B1" valueReference="72" description="rms of comfort.aw_B1 (above the front bogie pivot B1) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_MV_B1" valueReference="73" description="EN 12299 standard method, vertical part, above the front bogie pivot B1: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_B1 so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_gauss_B1" valueReference="74" description="Gaussian estimate of N_MV above the front bogie pivot B1, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_B1 over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.rms5_B2" valueReference="75" description="rms of comfort.aw_B2 (above the rear bogie pivot B2) over the last completed 5 s block (blocks [5k, 5k + 5) s from the first step); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_MV_B2" valueReference="76" description="EN 12299 standard method, vertical part, above the rear bogie pivot B2: 6 times the 95th percentile (linear interpolation, type 7) of all completed 5 s block rms values of comfort.aw_B2 so far (the standard takes 60 blocks, 5 min); 0 until the first block completes" causality="output" variability="discrete">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.N_gauss_B2" valueReference="77" description="Gaussian estimate of N_MV above the rear bogie pivot B2, as in the frequency-domain study: 6 * 1.6449 * rms of comfort.aw_B2 over the run so far (over every step in Co-Simulation, from the integrals of aw^2 in Model Exchange); 0 before the first step" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="states.z_c" valueReference="78" description="Continuous state: carbody bounce (equals coordinates.z_c)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.th_c" valueReference="79" description="Continuous state: carbody pitch (equals coordinates.th_c)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.T_c" valueReference="80" description="Continuous state: carbody first bending modal coordinate (equals coordinates.T_c)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="states.z_b1" valueReference="81" description="Continuous state: front bogie bounce (equals coordinates.z_b1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.th_b1" valueReference="82" description="Continuous state: front bogie pitch (equals coordinates.th_b1)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.z_b2" valueReference="83" description="Continuous state: rear bogie bounce (equals coordinates.z_b2)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.th_b2" valueReference="84" description="Continuous state: rear bogie pitch (equals coordinates.th_b2)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_z_c" valueReference="85" description="Continuous state: generalised momentum of the carbody bounce, (M p' - P eta)_z_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s" nominal="1000"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_th_c" valueReference="86" description="Continuous state: generalised momentum of the carbody pitch, (M p' - P eta)_th_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s" nominal="10000"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_T_c" valueReference="87" description="Continuous state: generalised momentum of the carbody first bending modal coordinate, (M p' - P eta)_T_c: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_z_b1" valueReference="88" description="Continuous state: generalised momentum of the front bogie bounce, (M p' - P eta)_z_b1: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_th_b1" valueReference="89" description="Continuous state: generalised momentum of the front bogie pitch, (M p' - P eta)_th_b1: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_z_b2" valueReference="90" description="Continuous state: generalised momentum of the rear bogie bounce, (M p' - P eta)_z_b2: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="states.momentum_th_b2" valueReference="91" description="Continuous state: generalised momentum of the rear bogie pitch, (M p' - P eta)_th_b2: mass times rate minus the primary dampers' share of the track input" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_1" valueReference="92" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_2" valueReference="93" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_3" valueReference="94" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_4" valueReference="95" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.00001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_5" valueReference="96" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_6" valueReference="97" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_7" valueReference="98" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_C_8" valueReference="99" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_C (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_1" valueReference="100" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_2" valueReference="101" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_3" valueReference="102" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_4" valueReference="103" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.00001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_5" valueReference="104" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_6" valueReference="105" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_7" valueReference="106" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B1_8" valueReference="107" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_B1 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_1" valueReference="108" description="Continuous state 1 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_2" valueReference="109" description="Continuous state 2 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_3" valueReference="110" description="Continuous state 3 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_4" valueReference="111" description="Continuous state 4 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.00001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_5" valueReference="112" description="Continuous state 5 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_6" valueReference="113" description="Continuous state 6 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_7" valueReference="114" description="Continuous state 7 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="states.filter_B2_8" valueReference="115" description="Continuous state 8 of the EN 12299 W_ab filter of comfort.aw_B2 (two states per second-order section, z1 = w x and z2 = x' of its controllable form)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="states.distance" valueReference="116" description="Continuous state: distance travelled by the carbody centre, d/dt = vehicle.speed (equals track.distance); the internal rails are functions of it" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="states.aw2_integral_C" valueReference="117" description="Continuous state: integral of comfort.aw_C^2 over the current 5 s block, d/dt = comfort.aw_C^2; reset to 0 at each block end (a time event), where comfort.rms5_C = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="states.aw2_integral_B1" valueReference="118" description="Continuous state: integral of comfort.aw_B1^2 over the current 5 s block, d/dt = comfort.aw_B1^2; reset to 0 at each block end (a time event), where comfort.rms5_B1 = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="states.aw2_integral_B2" valueReference="119" description="Continuous state: integral of comfort.aw_B2^2 over the current 5 s block, d/dt = comfort.aw_B2^2; reset to 0 at each block end (a time event), where comfort.rms5_B2 = sqrt(integral / 5 s)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.z_c)" valueReference="120" description="Time derivative of states.z_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="79"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.th_c)" valueReference="121" description="Time derivative of states.th_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="80"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.T_c)" valueReference="122" description="Time derivative of states.T_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.z_b1)" valueReference="123" description="Time derivative of states.z_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="82"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.th_b1)" valueReference="124" description="Time derivative of states.th_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.z_b2)" valueReference="125" description="Time derivative of states.z_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.th_b2)" valueReference="126" description="Time derivative of states.th_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_z_c)" valueReference="127" description="Time derivative of states.momentum_z_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_th_c)" valueReference="128" description="Time derivative of states.momentum_th_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_T_c)" valueReference="129" description="Time derivative of states.momentum_T_c (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_z_b1)" valueReference="130" description="Time derivative of states.momentum_z_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_th_b1)" valueReference="131" description="Time derivative of states.momentum_th_b1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_z_b2)" valueReference="132" description="Time derivative of states.momentum_z_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.momentum_th_b2)" valueReference="133" description="Time derivative of states.momentum_th_b2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_1)" valueReference="134" description="Time derivative of states.filter_C_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_2)" valueReference="135" description="Time derivative of states.filter_C_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_3)" valueReference="136" description="Time derivative of states.filter_C_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_4)" valueReference="137" description="Time derivative of states.filter_C_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_5)" valueReference="138" description="Time derivative of states.filter_C_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_6)" valueReference="139" description="Time derivative of states.filter_C_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="98"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_7)" valueReference="140" description="Time derivative of states.filter_C_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="99"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_C_8)" valueReference="141" description="Time derivative of states.filter_C_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_1)" valueReference="142" description="Time derivative of states.filter_B1_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_2)" valueReference="143" description="Time derivative of states.filter_B1_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_3)" valueReference="144" description="Time derivative of states.filter_B1_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_4)" valueReference="145" description="Time derivative of states.filter_B1_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_5)" valueReference="146" description="Time derivative of states.filter_B1_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_6)" valueReference="147" description="Time derivative of states.filter_B1_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_7)" valueReference="148" description="Time derivative of states.filter_B1_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B1_8)" valueReference="149" description="Time derivative of states.filter_B1_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_1)" valueReference="150" description="Time derivative of states.filter_B2_1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_2)" valueReference="151" description="Time derivative of states.filter_B2_2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_3)" valueReference="152" description="Time derivative of states.filter_B2_3 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_4)" valueReference="153" description="Time derivative of states.filter_B2_4 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_5)" valueReference="154" description="Time derivative of states.filter_B2_5 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_6)" valueReference="155" description="Time derivative of states.filter_B2_6 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_7)" valueReference="156" description="Time derivative of states.filter_B2_7 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.filter_B2_8)" valueReference="157" description="Time derivative of states.filter_B2_8 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.distance)" valueReference="158" description="Time derivative of states.distance (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.aw2_integral_C)" valueReference="159" description="Time derivative of states.aw2_integral_C (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.aw2_integral_B1)" valueReference="160" description="Time derivative of states.aw2_integral_B1 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(states.aw2_integral_B2)" valueReference="161" description="Time derivative of states.aw2_integral_B2 (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="120"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
      <Unknown index="34" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
      <Unknown index="35" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
      <Unknown index="36" dependencies="99 100"/>
      <Unknown index="37" dependencies="107 108"/>
      <Unknown index="38" dependencies="115 116"/>
      <Unknown index="39" dependencies="79"/>
      <Unknown index="40" dependencies="80"/>
      <Unknown index="41" dependencies="81"/>
      <Unknown index="42" dependencies="82"/>
      <Unknown index="43" dependencies="83"/>
      <Unknown index="44" dependencies="84"/>
      <Unknown index="45" dependencies="85"/>
      <Unknown index="46" dependencies="86"/>
      <Unknown index="47" dependencies="87"/>
      <Unknown index="48" dependencies="88"/>
      <Unknown index="49" dependencies="25 26 60 89 117"/>
      <Unknown index="50" dependencies="25 26 60 90 117"/>
      <Unknown index="51" dependencies="27 28 91 117"/>
      <Unknown index="52" dependencies="27 28 92 117"/>
      <Unknown index="53" dependencies="79 80 81 82"/>
      <Unknown index="54" dependencies="79 80 81 84"/>
      <Unknown index="55" dependencies="25 26 60 86 87 88 89 117"/>
      <Unknown index="56" dependencies="27 28 86 87 88 91 117"/>
      <Unknown index="57" dependencies="86 87 88"/>
      <Unknown index="58" dependencies="86 87 88"/>
      <Unknown index="65" dependencies="117"/>
      <Unknown index="66" dependencies="25 60 117"/>
      <Unknown index="67" dependencies="26 117"/>
      <Unknown index="68" dependencies="27 117"/>
      <Unknown index="69" dependencies="28 117"/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies="118"/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies="119"/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies="120"/>
    </Outputs>
    <Derivatives>
      <Unknown index="121" dependencies="86"/>
      <Unknown index="122" dependencies="87"/>
      <Unknown index="123" dependencies="88"/>
      <Unknown index="124" dependencies="25 26 60 89 117"/>
      <Unknown index="125" dependencies="25 26 60 90 117"/>
      <Unknown index="126" dependencies="27 28 60 91 117"/>
      <Unknown index="127" dependencies="27 28 60 92 117"/>
      <Unknown index="128" dependencies="25 26 27 28 29 30 31 32 60 79 81 82 84 86 87 88 89 91 117"/>
      <Unknown index="129" dependencies="25 26 27 28 29 30 31 32 60 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
      <Unknown index="130" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 117"/>
      <Unknown index="131" dependencies="25 26 29 31 60 79 80 81 82 86 87 88 89 117"/>
      <Unknown index="132" dependencies="25 26 60 80 81 83 87 88 90 117"/>
      <Unknown index="133" dependencies="27 28 30 32 60 79 80 81 84 86 87 88 91 117"/>
      <Unknown index="134" dependencies="27 28 60 80 81 85 87 88 92 117"/>
      <Unknown index="135" dependencies="94"/>
      <Unknown index="136" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 117"/>
      <Unknown index="137" dependencies="96"/>
      <Unknown index="138" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 117"/>
      <Unknown index="139" dependencies="98"/>
      <Unknown index="140" dependencies="95 97 98"/>
      <Unknown index="141" dependencies="100"/>
      <Unknown index="142" dependencies="95 97 98 99 100"/>
      <Unknown index="143" dependencies="102"/>
      <Unknown index="144" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 101 102 117"/>
      <Unknown index="145" dependencies="104"/>
      <Unknown index="146" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 101 102 103 104 117"/>
      <Unknown index="147" dependencies="106"/>
      <Unknown index="148" dependencies="103 105 106"/>
      <Unknown index="149" dependencies="108"/>
      <Unknown index="150" dependencies="103 105 106 107 108"/>
      <Unknown index="151" dependencies="110"/>
      <Unknown index="152" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 109 110 117"/>
      <Unknown index="153" dependencies="112"/>
      <Unknown index="154" dependencies="25 26 27 28 29 30 31 32 60 79 80 81 82 83 84 85 86 87 88 89 90 91 92 109 110 111 112 117"/>
      <Unknown index="155" dependencies="114"/>
      <Unknown index="156" dependencies="111 113 114"/>
      <Unknown index="157" dependencies="116"/>
      <Unknown index="158" dependencies="111 113 114 115 116"/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies="99 100"/>
      <Unknown index="161" dependencies="107 108"/>
      <Unknown index="162" dependencies="115 116"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
