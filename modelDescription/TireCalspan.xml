<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TireCalspan" guid="{127ef839-8ac4-794d-00c2-2d6bd2fa9af1}" description="Calspan (STI) tire of Szostak, Allen and Rosenthal: composite slip with a rational saturation function" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TireCalspan" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="TireCalspan" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
      <DisplayUnit name="1/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
      <DisplayUnit name="N/deg" factor="0.017453292519943295"/>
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
    <ScalarVariable name="A0" valueReference="0" description="A0 of C_alpha = A0 + A1 Fz - A1 Fz^2/A2 (published as 914.02 lb/rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="4065.763520780402"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="1" description="A1 of the cornering stiffness C_alpha(Fz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="12.9"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="2" description="A2 of the cornering stiffness C_alpha(Fz) (published as 2028.24 lb)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="9022.061008935956" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="CS_FZ" valueReference="3" description="Longitudinal stiffness per unit load CS/FZ: C_s = (CS/FZ) Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="18.7" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="C1" valueReference="4" description="C1 of the saturation function f(sigma): sigma^3 terms" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="C2" valueReference="5" description="C2 of the saturation function f(sigma): sigma^2 term of the numerator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.34"/>
    </ScalarVariable>
    <ScalarVariable name="C3" valueReference="6" description="C3 of the saturation function f(sigma): sigma^2 term of the denominator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.57"/>
    </ScalarVariable>
    <ScalarVariable name="C4" valueReference="7" description="C4 of the saturation function f(sigma): sigma term of the denominator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="K_a" valueReference="8" description="K_a: the contact length changes by the factor 1 - K_a Fx/Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="pneumatic_trail" valueReference="9" description="Pneumatic trail t_p: the lateral force acts this far behind the contact centre, Mz = -t_p Fy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0313" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep" valueReference="10" description="Built-in slip ramps added to the slip inputs (default: combined, so the default experiment draws a tire curve); set to off when another FMU drives the slips" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TireSweep" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_duration" valueReference="11" description="Time over which the sweep ramps from -amplitude (t = 0) to +amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_slip_angle" valueReference="12" description="Amplitude of the slip-angle ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_longitudinal_slip" valueReference="13" description="Amplitude of the longitudinal-slip ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="14" description="Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_coefficient" valueReference="15" description="Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.00022500000000000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_squared_coefficient" valueReference="16" description="Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_threshold_speed" valueReference="17" description="Speed scale v_thr of the smooth sign change tanh(4 V/v_thr) at standstill; 0 for a sharp sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vertical_load" valueReference="18" description="Vertical load Fz on the tire (0: wheel off the ground, no force)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip" valueReference="19" description="Longitudinal slip kappa = (omega r_e - v_cx)/|v_cx|: 0 free rolling, &gt; 0 driving, -1 locked" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle" valueReference="20" description="ISO slip angle alpha = atan(v_cy/|v_cx|); positive gives a negative lateral force" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="camber" valueReference="21" description="Inclination (camber) angle, ISO: positive tilts the wheel top towards -y" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="22" description="Road friction coefficient mu (about 1 dry asphalt, 0.5 wet, 0.1 ice)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="23" description="Forward speed v_cx of the wheel centre (negative when reversing)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_force" valueReference="24" description="Longitudinal force Fx from slip, positive forward (rolling resistance not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_force" valueReference="25" description="Lateral force Fy, positive to the left (negative for a positive slip angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment" valueReference="26" description="Aligning moment Mz about the vertical axis, positive turning the wheel to the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_force" valueReference="27" description="Rolling-resistance force along x, opposing the speed (negative when rolling forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_total" valueReference="28" description="Slip angle the forces are computed for: slip_angle plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_total" valueReference="29" description="Longitudinal slip the forces are computed for: longitudinal_slip plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="30" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="31" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="32" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="25" dependencies="19 20 21 23"/>
      <Unknown index="26" dependencies="19 20 21 23"/>
      <Unknown index="27" dependencies="19 20 21 23"/>
      <Unknown index="28" dependencies="19 24"/>
      <Unknown index="29" dependencies="21"/>
      <Unknown index="30" dependencies="20"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
