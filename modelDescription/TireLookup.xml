<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TireLookup" guid="{b0e290b8-5d81-8d58-cbab-981087a5bfac}" description="Look-up-table tire: Fx(kappa, Fz), Fy(alpha, Fz), Mz(alpha, Fz) interpolated bilinearly from a CSV table" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TireLookup" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="TireLookup" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="s2/m2">
      <BaseUnit m="-2" s="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TireSweep">
      <Enumeration>
        <Item name="off" value="1" description="no sweep: the slips are the inputs alone (use this when another FMU drives them)"/>
        <Item name="slip_angle" value="2" description="the slip angle ramps from -sweep_slip_angle to +sweep_slip_angle"/>
        <Item name="longitudinal_slip" value="3" description="the longitudinal slip ramps from -sweep_longitudinal_slip to +sweep_longitudinal_slip"/>
        <Item name="combined" value="4" description="both ramps at once: from braking at negative slip angle through free rolling to driving at positive slip angle"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="rk4" value="1" description="classic Runge-Kutta, one substep between consecutive multiples of solver_max_step, breakpoints and communication points, split into equal parts where the model's dynamics are stiff (Vehicle7Dof's wheel spin at low speed)"/>
        <Item name="dopri5" value="2" description="Dormand-Prince 5(4) with error control to solver_tolerance inside each of those substeps"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, parameter updates and discrete events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: rejected calls and values, failed steps"/>
    <Category name="logStatusFatal" description="Fatal errors: a panic caught at the C boundary"/>
    <Category name="logAll" description="Every call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="reference_friction" valueReference="0" description="Friction coefficient of the road the table was measured on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pneumatic_trail" valueReference="1" description="Pneumatic trail t_p: the lateral force acts this far behind the contact centre, Mz = -t_p Fy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0313" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="table_file" valueReference="2" description="CSV table file in the FMU's resources folder (or an absolute path); read at initialization" causality="parameter" variability="fixed" initial="exact">
      <String start="tire_table.csv"/>
    </ScalarVariable>
    <ScalarVariable name="sweep" valueReference="3" description="Built-in slip ramps added to the slip inputs (default: combined, so the default experiment draws a tire curve); set to off when another FMU drives the slips" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TireSweep" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_duration" valueReference="4" description="Time over which the sweep ramps from -amplitude (t = 0) to +amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_slip_angle" valueReference="5" description="Amplitude of the slip-angle ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_longitudinal_slip" valueReference="6" description="Amplitude of the longitudinal-slip ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="7" description="Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_coefficient" valueReference="8" description="Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.00022500000000000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_squared_coefficient" valueReference="9" description="Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_threshold_speed" valueReference="10" description="Speed scale v_thr of the smooth sign change tanh(4 V/v_thr) at standstill; 0 for a sharp sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vertical_load" valueReference="11" description="Vertical load Fz on the tire (0: wheel off the ground, no force)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip" valueReference="12" description="Longitudinal slip kappa = (omega r_e - v_cx)/|v_cx|: 0 free rolling, &gt; 0 driving, -1 locked" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle" valueReference="13" description="ISO slip angle alpha = atan(v_cy/|v_cx|); positive gives a negative lateral force" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="camber" valueReference="14" description="Inclination (camber) angle, ISO: positive tilts the wheel top towards -y" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="15" description="Road friction coefficient mu (about 1 dry asphalt, 0.5 wet, 0.1 ice)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="16" description="Forward speed v_cx of the wheel centre (negative when reversing)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_force" valueReference="17" description="Longitudinal force Fx from slip, positive forward (rolling resistance not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_force" valueReference="18" description="Lateral force Fy, positive to the left (negative for a positive slip angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment" valueReference="19" description="Aligning moment Mz about the vertical axis, positive turning the wheel to the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_force" valueReference="20" description="Rolling-resistance force along x, opposing the speed (negative when rolling forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_total" valueReference="21" description="Slip angle the forces are computed for: slip_angle plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_total" valueReference="22" description="Longitudinal slip the forces are computed for: longitudinal_slip plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="23" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="24" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="25" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="12 13 16"/>
      <Unknown index="19" dependencies="12 14 16"/>
      <Unknown index="20" dependencies="12 14 16"/>
      <Unknown index="21" dependencies="12 17"/>
      <Unknown index="22" dependencies="14"/>
      <Unknown index="23" dependencies="13"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
