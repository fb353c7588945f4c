<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RoadProfile" guid="{22a8cd45-cc6f-29a3-fd5b-6d5089132874}" description="Road height and rate under the four wheels of a car at a given speed: step, bump, sine, ISO 8608 random road, chassis twist" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RoadProfile" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="RoadProfile" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="RoadProfileShape">
      <Enumeration>
        <Item name="flat" value="1" description="flat road: every height 0"/>
        <Item name="step" value="2" description="step of profile_height on both tracks"/>
        <Item name="bump" value="3" description="half-sine bump of profile_height over profile_length on both tracks"/>
        <Item name="sine" value="4" description="sine of amplitude profile_height and wavelength profile_length on both tracks"/>
        <Item name="iso8608" value="5" description="ISO 8608 random road of class road_class, phases from seed"/>
        <Item name="chassis_twist" value="6" description="chassis twist: sine of amplitude profile_height and wavelength profile_length on the left track, its negative on the right"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Iso8608Class">
      <Enumeration>
        <Item name="A" value="1" description="G_d(n0) = 16e-6 m^3 (very good)"/>
        <Item name="B" value="2" description="G_d(n0) = 64e-6 m^3 (good)"/>
        <Item name="C" value="3" description="G_d(n0) = 256e-6 m^3 (average)"/>
        <Item name="D" value="4" description="G_d(n0) = 1024e-6 m^3 (poor)"/>
        <Item name="E" value="5" description="G_d(n0) = 4096e-6 m^3 (very poor)"/>
        <Item name="F" value="6" description="G_d(n0) = 16384e-6 m^3"/>
        <Item name="G" value="7" description="G_d(n0) = 65536e-6 m^3"/>
        <Item name="H" value="8" description="G_d(n0) = 262144e-6 m^3"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.002"/>
  <ModelVariables>
    <ScalarVariable name="profile" valueReference="0" description="Road profile under the wheels" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadProfileShape" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="1" description="Distance from front to rear axle: the rear wheels see the front wheels' road this far behind" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.578913" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="profile_start" valueReference="2" description="Distance ahead of the front axle, at the start time, where the profile begins (flat before)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="profile_height" valueReference="3" description="Height of the step or bump, amplitude of the sine and the chassis twist" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="profile_length" valueReference="4" description="Length of the bump, wavelength of the sine and the chassis twist" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_class" valueReference="5" description="ISO 8608 class of the random road (A very good .. H)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Iso8608Class" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="6" description="Seed of the random road's phases: the same seed gives the same road" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track_correlation" valueReference="7" description="Correlation coefficient of left and right random-road heights (1: identical tracks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="random_road_length" valueReference="8" description="Length of the ISO 8608 random road before it repeats (harmonics 1/random_road_length apart); its nodes take 640 bytes per metre (6.4 MB at 10 km)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="km" start="10000.0" min="100.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="9" description="Vehicle speed over the road, held over each communication step" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="10" description="Distance travelled by the front axle since the start time" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_fl" valueReference="11" description="Road height under the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_fr" valueReference="12" description="Road height under the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rl" valueReference="13" description="Road height under the rear left wheel: the front left road, wheelbase behind" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rr" valueReference="14" description="Road height under the rear right wheel: the front right road, wheelbase behind" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_fl" valueReference="15" description="Rate of road_height_fl: profile slope times vehicle_speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_fr" valueReference="16" description="Rate of road_height_fr: profile slope times vehicle_speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_rl" valueReference="17" description="Rate of road_height_rl: profile slope times vehicle_speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_rr" valueReference="18" description="Rate of road_height_rr: profile slope times vehicle_speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road_roughness_rms" valueReference="19" description="Standard deviation of the ISO 8608 random road's height over random_road_length, sqrt(sum A_k^2 / 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="20" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="21" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="22" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="23" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="11"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="11"/>
      <Unknown index="13" dependencies="11"/>
      <Unknown index="14" dependencies="11"/>
      <Unknown index="15" dependencies="11"/>
      <Unknown index="16" dependencies="10 11"/>
      <Unknown index="17" dependencies="10 11"/>
      <Unknown index="18" dependencies="10 11"/>
      <Unknown index="19" dependencies="10 11"/>
    </Outputs>
    <Derivatives>
      <Unknown index="24" dependencies="10"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
