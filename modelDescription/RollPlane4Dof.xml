<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RollPlane4Dof" guid="{b4b113e6-222b-1d68-f329-2298e1e23998}" description="Half car in the roll plane, 4 DOF: body bounce and roll, left and right wheel masses, anti-roll bar" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="RollPlane4Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="RollPlane4Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="N.m/deg" factor="0.017453292519943295"/>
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
    <SimpleType name="TestRoadTracks">
      <Enumeration>
        <Item name="both" value="1" description="the test road under the left and the right wheels alike (no roll input)"/>
        <Item name="left" value="2" description="the test road under the left wheels only (bounce, pitch and roll input)"/>
        <Item name="twist" value="3" description="chassis twist: the test road under the left wheels and its negative under the right wheels (pure roll input)"/>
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
  <DefaultExperiment startTime="0.0" stopTime="4.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="sprung_mass" valueReference="0" description="Sprung (body) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="965.7108" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_inertia" valueReference="1" description="Roll moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="207.265" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_stiffness" valueReference="2" description="Suspension spring rate at each wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="44088.64" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_damping" valueReference="3" description="Suspension damper rate at each wheel; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="3435.32" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="unsprung_mass" valueReference="4" description="Unsprung mass of each wheel: wheel, tire, brake and part of the suspension links" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="63.7922" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_stiffness" valueReference="5" description="Vertical stiffness of each tire" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="316588.28" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_damping" valueReference="6" description="Vertical damping of each tire (often neglected: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="track_width" valueReference="7" description="Track width of the axle: lateral distance between its wheel centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.37541" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="anti_roll_bar_stiffness" valueReference="8" description="Torsional stiffness of the anti-roll bar: roll moment per radian of the axle's suspension roll angle (left minus right suspension travel, over the track width)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="9558.48" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road" valueReference="9" description="Built-in test road added to every road_height_* input; set to external when a road model drives them" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoad" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_height" valueReference="10" description="Height of the test step or bump, amplitude of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_length" valueReference="11" description="Length of the test bump, wavelength of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.0" min="0.001" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="12" description="Speed at which the wheels roll over the test road; wheels behind the front axle reach it (distance behind)/speed later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_start" valueReference="13" description="Time at which the front wheels reach the start of the test road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_tracks" valueReference="14" description="Which wheels see the test road: both tracks alike, the left track only, or chassis twist (left up, right down)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoadTracks" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_left" valueReference="15" description="Road height under the left tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_left" valueReference="16" description="Rate of road_height_left (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_right" valueReference="17" description="Road height under the right tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_right" valueReference="18" description="Rate of road_height_right (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_moment" valueReference="19" description="External roll moment on the body, positive lifting the left side (for example m a_y h in a steady turn)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_displacement" valueReference="20" description="Body vertical displacement at the centre of gravity from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity" valueReference="21" description="Body vertical velocity at the centre of gravity, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration" valueReference="22" description="Body vertical acceleration at the centre of gravity, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_angle" valueReference="23" description="Body roll angle from static equilibrium, positive lifting the left side (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="24" description="Body roll rate, positive lifting the left side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acceleration" valueReference="25" description="Body roll acceleration, positive lifting the left side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_left" valueReference="26" description="Suspension travel at the left wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_left" valueReference="27" description="Body vertical acceleration above the left wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_left" valueReference="28" description="Vertical displacement of the left wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_left" valueReference="29" description="Vertical velocity of the left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_left" valueReference="30" description="Vertical acceleration of the left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_left" valueReference="31" description="Wheel minus road height at the left wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_left" valueReference="32" description="Vertical load of the left tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_left" valueReference="33" description="Vertical load of the left tire: static load plus dynamic_tire_load_left; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_right" valueReference="34" description="Suspension travel at the right wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_right" valueReference="35" description="Body vertical acceleration above the right wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_right" valueReference="36" description="Vertical displacement of the right wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_right" valueReference="37" description="Vertical velocity of the right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_right" valueReference="38" description="Vertical acceleration of the right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_right" valueReference="39" description="Wheel minus road height at the right wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_right" valueReference="40" description="Vertical load of the right tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_right" valueReference="41" description="Vertical load of the right tire: static load plus dynamic_tire_load_right; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_left" valueReference="42" description="Road height under the left tire: road_height_left plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_right" valueReference="43" description="Road height under the right tire: road_height_right plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="44" description="Natural frequency |lambda|/(2 pi) of mode 1 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_1" valueReference="45" description="Damping ratio -Re(lambda)/|lambda| of mode 1; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="46" description="Natural frequency |lambda|/(2 pi) of mode 2 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_2" valueReference="47" description="Damping ratio -Re(lambda)/|lambda| of mode 2; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_3" valueReference="48" description="Natural frequency |lambda|/(2 pi) of mode 3 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_3" valueReference="49" description="Damping ratio -Re(lambda)/|lambda| of mode 3; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_4" valueReference="50" description="Natural frequency |lambda|/(2 pi) of mode 4 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_4" valueReference="51" description="Damping ratio -Re(lambda)/|lambda| of mode 4; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="52" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="53" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="54" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_displacement)" valueReference="55" description="Time derivative of body_displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_angle)" valueReference="56" description="Time derivative of roll_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="24"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_left)" valueReference="57" description="Time derivative of wheel_displacement_left" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_right)" valueReference="58" description="Time derivative of wheel_displacement_right" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_velocity)" valueReference="59" description="Time derivative of body_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_rate)" valueReference="60" description="Time derivative of roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_left)" valueReference="61" description="Time derivative of wheel_velocity_left" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_right)" valueReference="62" description="Time derivative of wheel_velocity_right" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="38"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="21"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="21 22 29 30 37 38"/>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="20 24 25 29 30 37 38"/>
      <Unknown index="27" dependencies="21 24 29"/>
      <Unknown index="28" dependencies="20 21 22 24 25 29 30 37 38"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
      <Unknown index="31" dependencies="16 17 21 22 24 25 29 30 37"/>
      <Unknown index="32" dependencies="16 29"/>
      <Unknown index="33" dependencies="16 17 29 30"/>
      <Unknown index="34" dependencies="16 17 29 30"/>
      <Unknown index="35" dependencies="21 24 37"/>
      <Unknown index="36" dependencies="20 21 22 24 25 29 30 37 38"/>
      <Unknown index="37" dependencies="37"/>
      <Unknown index="38" dependencies="38"/>
      <Unknown index="39" dependencies="18 19 21 22 24 25 29 37 38"/>
      <Unknown index="40" dependencies="18 37"/>
      <Unknown index="41" dependencies="18 19 37 38"/>
      <Unknown index="42" dependencies="18 19 37 38"/>
      <Unknown index="43" dependencies="16"/>
      <Unknown index="44" dependencies="18"/>
    </Outputs>
    <Derivatives>
      <Unknown index="56" dependencies="22"/>
      <Unknown index="57" dependencies="25"/>
      <Unknown index="58" dependencies="30"/>
      <Unknown index="59" dependencies="38"/>
      <Unknown index="60" dependencies="21 22 29 30 37 38"/>
      <Unknown index="61" dependencies="20 24 25 29 30 37 38"/>
      <Unknown index="62" dependencies="16 17 21 22 24 25 29 30 37"/>
      <Unknown index="63" dependencies="18 19 21 22 24 25 29 37 38"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
