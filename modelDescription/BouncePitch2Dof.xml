<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BouncePitch2Dof" guid="{956c89ba-0090-69b2-38db-db43fbfb4e94}" description="Bounce and pitch, 2 DOF: rigid body on front and rear suspensions standing on the road (no wheel masses)" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="BouncePitch2Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="BouncePitch2Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TestRoad">
      <Enumeration>
        <Item name="external" value="1" description="no built-in road: the road is the road_height input alone"/>
        <Item name="step" value="2" description="step of test_road_height when the wheel reaches it"/>
        <Item name="bump" value="3" description="half-sine bump of test_road_height over test_road_length"/>
        <Item name="sine" value="4" description="sine of amplitude test_road_height and wavelength test_road_length"/>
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
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="sprung_mass" valueReference="0" description="Sprung (body) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="965.7108" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_inertia" valueReference="1" description="Pitch moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1565.818" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_front_axle" valueReference="2" description="Longitudinal distance from the sprung mass's centre of gravity to the front axle, l_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.156196" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_rear_axle" valueReference="3" description="Longitudinal distance from the sprung mass's centre of gravity to the rear axle, l_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.422717" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="4" description="Wheelbase l_f + l_r; the rear wheels see the front wheels' road wheelbase/speed later" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_stiffness" valueReference="5" description="Suspension spring rate at each front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="21181.1" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_damping" valueReference="6" description="Suspension damper rate at each front wheel; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1786.24" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_stiffness" valueReference="7" description="Suspension spring rate at each rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="17468.62" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_damping" valueReference="8" description="Suspension damper rate at each rear wheel; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1649.08" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road" valueReference="9" description="Built-in test road added to every road_height_* input; set to external when a road model drives them" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoad" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_height" valueReference="10" description="Height of the test step or bump, amplitude of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_length" valueReference="11" description="Length of the test bump, wavelength of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.001" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="12" description="Speed at which the wheels roll over the test road; wheels behind the front axle reach it (distance behind)/speed later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_start" valueReference="13" description="Time at which the front wheels reach the start of the test road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_front" valueReference="14" description="Road height under the front tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_front" valueReference="15" description="Rate of road_height_front (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rear" valueReference="16" description="Road height under the rear tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_rear" valueReference="17" description="Rate of road_height_rear (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_displacement" valueReference="18" description="Body vertical displacement at the centre of gravity from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity" valueReference="19" description="Body vertical velocity at the centre of gravity, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration" valueReference="20" description="Body vertical acceleration at the centre of gravity, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_angle" valueReference="21" description="Body pitch angle from static equilibrium, positive nose down (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="22" description="Body pitch rate, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acceleration" valueReference="23" description="Body pitch acceleration, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_front" valueReference="24" description="Suspension travel at the front wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_front" valueReference="25" description="Body vertical acceleration above the front wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_front" valueReference="26" description="Vertical load of the front tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_front" valueReference="27" description="Vertical load of the front tire: static load plus dynamic_tire_load_front; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_rear" valueReference="28" description="Suspension travel at the rear wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_rear" valueReference="29" description="Body vertical acceleration above the rear wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_rear" valueReference="30" description="Vertical load of the rear tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_rear" valueReference="31" description="Vertical load of the rear tire: static load plus dynamic_tire_load_rear; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_front" valueReference="32" description="Road height under the front tire: road_height_front plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_rear" valueReference="33" description="Road height under the rear tire: road_height_rear plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="34" description="Natural frequency |lambda|/(2 pi) of mode 1 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_1" valueReference="35" description="Damping ratio -Re(lambda)/|lambda| of mode 1; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="36" description="Natural frequency |lambda|/(2 pi) of mode 2 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_2" valueReference="37" description="Damping ratio -Re(lambda)/|lambda| of mode 2; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="38" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="39" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="40" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_displacement)" valueReference="41" description="Time derivative of body_displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(pitch_angle)" valueReference="42" description="Time derivative of pitch_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_velocity)" valueReference="43" description="Time derivative of body_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(pitch_rate)" valueReference="44" description="Time derivative of pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="23"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="19"/>
      <Unknown index="20" dependencies="20"/>
      <Unknown index="21" dependencies="15 16 17 18 19 20 22 23"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="23"/>
      <Unknown index="24" dependencies="15 16 17 18 19 20 22 23"/>
      <Unknown index="25" dependencies="15 19 22"/>
      <Unknown index="26" dependencies="15 16 17 18 19 20 22 23"/>
      <Unknown index="27" dependencies="15 16 19 20 22 23"/>
      <Unknown index="28" dependencies="15 16 19 20 22 23"/>
      <Unknown index="29" dependencies="17 19 22"/>
      <Unknown index="30" dependencies="15 16 17 18 19 20 22 23"/>
      <Unknown index="31" dependencies="17 18 19 20 22 23"/>
      <Unknown index="32" dependencies="17 18 19 20 22 23"/>
      <Unknown index="33" dependencies="15"/>
      <Unknown index="34" dependencies="17"/>
    </Outputs>
    <Derivatives>
      <Unknown index="42" dependencies="20"/>
      <Unknown index="43" dependencies="23"/>
      <Unknown index="44" dependencies="15 16 17 18 19 20 22 23"/>
      <Unknown index="45" dependencies="15 16 17 18 19 20 22 23"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
