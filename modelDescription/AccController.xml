<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AccController" guid="{af388837-da26-25af-b875-888a3fc15d5b}" description="Adaptive cruise control: constant-time-gap spacing policy and sampled speed PID, throttle and brake commands" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="AccController" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="AccController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="s2/m">
      <BaseUnit m="-1" s="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="AccMode">
      <Enumeration>
        <Item name="speed_control" value="1" description="cruise: hold the set speed"/>
        <Item name="gap_control" value="2" description="follow the leader at the desired gap"/>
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
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="vehicle_speed" valueReference="0" description="Ego vehicle speed" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="18.88888888888889"/>
    </ScalarVariable>
    <ScalarVariable name="gap" valueReference="1" description="Distance from the ego vehicle's front to the leader's rear; ignored while leader_present is false (any value, e.g. a sensor's no-target reading, may be given then)" causality="input" variability="continuous">
      <Real unit="m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="leader_speed" valueReference="2" description="Speed of the leader" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="13.88888888888889"/>
    </ScalarVariable>
    <ScalarVariable name="leader_present" valueReference="3" description="A leader is detected in the lane ahead (gap and leader_speed are valid)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="set_speed" valueReference="4" description="Set speed of the cruise control (the book's 70 km/h)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="19.444444444444443" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_gap" valueReference="5" description="Time gap h of the constant-time-gap spacing policy: desired gap = standstill_distance + h v" causality="input" variability="continuous">
      <Real unit="s" start="1.5" min="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="speed_gain" valueReference="6" description="PID proportional gain Kp: command per m/s of speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="integral_gain" valueReference="7" description="PID integral gain Ki: command per metre of integrated speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="derivative_gain" valueReference="8" description="PID derivative gain Kd on the measured speed: command per m/s2 of acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_throttle" valueReference="9" description="Upper output limit: largest throttle command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_brake" valueReference="10" description="Lower output limit: largest brake command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gap_gain" valueReference="11" description="Spacing gain lambda: the gap speed is leader speed + lambda (gap - desired gap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.4" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="standstill_distance" valueReference="12" description="Standstill distance l0 of the spacing policy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="controller_rate" valueReference="13" description="Samples per second; commands computed from a sample are published one period later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="50.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="14" description="Throttle command, 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="15" description="Brake command, 0..1; never above 0 together with the throttle" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="16" description="Speed control (no leader, or the leader is faster) or gap control" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="AccMode"/>
    </ScalarVariable>
    <ScalarVariable name="speed_reference" valueReference="17" description="Speed the PID regulates to: the set speed, or the gap speed in gap control" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="desired_gap" valueReference="18" description="Desired gap standstill_distance + time_gap * vehicle speed at the sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="last_sample" valueReference="19" description="Number of the last sample taken; sample k is taken at k / controller_rate" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="pending_throttle" valueReference="20" description="Throttle command computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pending_brake" valueReference="21" description="Brake command computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pending_mode" valueReference="22" description="Mode computed at the last sample, published at the next" causality="local" variability="discrete" initial="calculated">
      <Enumeration declaredType="AccMode"/>
    </ScalarVariable>
    <ScalarVariable name="pending_speed_reference" valueReference="23" description="Speed reference computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pending_desired_gap" valueReference="24" description="Desired gap computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pid_integral" valueReference="25" description="PID state: integral term Ki * sum(error * T), within the output limits" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pid_previous_speed" valueReference="26" description="PID state: measurement at the previous sample (derivative on measurement)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pid_primed" valueReference="27" description="PID state: a previous sample exists (no derivative term at the first sample)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="28" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="29" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="30" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
