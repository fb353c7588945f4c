<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCar7Dof" guid="{3c263646-5924-f94e-9c8d-4d82e1c2abcd}" description="Full-car ride model, 7 DOF: body bounce, pitch and roll, four wheel masses, front and rear anti-roll bars" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FullCar7Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FullCar7Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="sprung_mass" valueReference="0" description="Sprung (body) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="965.7108" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_inertia" valueReference="1" description="Pitch moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1565.818" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_inertia" valueReference="2" description="Roll moment of inertia of the sprung mass about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="207.265" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_front_axle" valueReference="3" description="Longitudinal distance from the sprung mass's centre of gravity to the front axle, l_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.156196" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_rear_axle" valueReference="4" description="Longitudinal distance from the sprung mass's centre of gravity to the rear axle, l_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.422717" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="5" description="Wheelbase l_f + l_r; the rear wheels see the front wheels' road wheelbase/speed later" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_stiffness" valueReference="6" description="Suspension spring rate at each front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="24453.14" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_suspension_damping" valueReference="7" description="Suspension damper rate at each front wheel; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1786.24" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_mass" valueReference="8" description="Unsprung mass of each front wheel: wheel, tire, brake and part of the suspension links" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="31.8961" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_tire_stiffness" valueReference="9" description="Vertical stiffness of each front tire" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="158294.14" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_tire_damping" valueReference="10" description="Vertical damping of each front tire (often neglected: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_track_width" valueReference="11" description="Track width of the front axle: lateral distance between its wheel centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.38684" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_anti_roll_bar_stiffness" valueReference="12" description="Torsional stiffness of the front anti-roll bar: roll moment per radian of the axle's suspension roll angle (left minus right suspension travel, over the track width)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="6914.88" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_stiffness" valueReference="13" description="Suspension spring rate at each rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="19635.5" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_suspension_damping" valueReference="14" description="Suspension damper rate at each rear wheel; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1649.08" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_mass" valueReference="15" description="Unsprung mass of each rear wheel: wheel, tire, brake and part of the suspension links" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="31.8961" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_tire_stiffness" valueReference="16" description="Vertical stiffness of each rear tire" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="158294.14" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_tire_damping" valueReference="17" description="Vertical damping of each rear tire (often neglected: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_track_width" valueReference="18" description="Track width of the rear axle: lateral distance between its wheel centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.36398" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_anti_roll_bar_stiffness" valueReference="19" description="Torsional stiffness of the rear anti-roll bar: roll moment per radian of the axle's suspension roll angle (left minus right suspension travel, over the track width)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="2643.6" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road" valueReference="20" description="Built-in test road added to every road_height_* input; set to external when a road model drives them" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoad" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_height" valueReference="21" description="Height of the test step or bump, amplitude of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_length" valueReference="22" description="Length of the test bump, wavelength of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.001" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="23" description="Speed at which the wheels roll over the test road; wheels behind the front axle reach it (distance behind)/speed later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_start" valueReference="24" description="Time at which the front wheels reach the start of the test road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_tracks" valueReference="25" description="Which wheels see the test road: both tracks alike, the left track only, or chassis twist (left up, right down)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoadTracks" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_fl" valueReference="26" description="Road height under the front left tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_fl" valueReference="27" description="Rate of road_height_fl (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_fr" valueReference="28" description="Road height under the front right tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_fr" valueReference="29" description="Rate of road_height_fr (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rl" valueReference="30" description="Road height under the rear left tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_rl" valueReference="31" description="Rate of road_height_rl (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rr" valueReference="32" description="Road height under the rear right tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate_rr" valueReference="33" description="Rate of road_height_rr (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_moment" valueReference="34" description="External roll moment on the body, positive lifting the left side (for example m a_y h in a steady turn)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_displacement" valueReference="35" description="Body vertical displacement at the centre of gravity from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity" valueReference="36" description="Body vertical velocity at the centre of gravity, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration" valueReference="37" description="Body vertical acceleration at the centre of gravity, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_angle" valueReference="38" description="Body pitch angle from static equilibrium, positive nose down (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="39" description="Body pitch rate, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acceleration" valueReference="40" description="Body pitch acceleration, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_angle" valueReference="41" description="Body roll angle from static equilibrium, positive lifting the left side (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="42" description="Body roll rate, positive lifting the left side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acceleration" valueReference="43" description="Body roll acceleration, positive lifting the left side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_fl" valueReference="44" description="Suspension travel at the front left wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_fl" valueReference="45" description="Body vertical acceleration above the front left wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_fl" valueReference="46" description="Vertical displacement of the front left wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_fl" valueReference="47" description="Vertical velocity of the front left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_fl" valueReference="48" description="Vertical acceleration of the front left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_fl" valueReference="49" description="Wheel minus road height at the front left wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_fl" valueReference="50" description="Vertical load of the front left tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_fl" valueReference="51" description="Vertical load of the front left tire: static load plus dynamic_tire_load_fl; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_fr" valueReference="52" description="Suspension travel at the front right wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_fr" valueReference="53" description="Body vertical acceleration above the front right wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_fr" valueReference="54" description="Vertical displacement of the front right wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_fr" valueReference="55" description="Vertical velocity of the front right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_fr" valueReference="56" description="Vertical acceleration of the front right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_fr" valueReference="57" description="Wheel minus road height at the front right wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_fr" valueReference="58" description="Vertical load of the front right tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_fr" valueReference="59" description="Vertical load of the front right tire: static load plus dynamic_tire_load_fr; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_rl" valueReference="60" description="Suspension travel at the rear left wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_rl" valueReference="61" description="Body vertical acceleration above the rear left wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_rl" valueReference="62" description="Vertical displacement of the rear left wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_rl" valueReference="63" description="Vertical velocity of the rear left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_rl" valueReference="64" description="Vertical acceleration of the rear left wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_rl" valueReference="65" description="Wheel minus road height at the rear left wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_rl" valueReference="66" description="Vertical load of the rear left tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_rl" valueReference="67" description="Vertical load of the rear left tire: static load plus dynamic_tire_load_rl; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel_rr" valueReference="68" description="Suspension travel at the rear right wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration_rr" valueReference="69" description="Body vertical acceleration above the rear right wheel, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_displacement_rr" valueReference="70" description="Vertical displacement of the rear right wheel centre from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_velocity_rr" valueReference="71" description="Vertical velocity of the rear right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_acceleration_rr" valueReference="72" description="Vertical acceleration of the rear right wheel centre, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire_deflection_rr" valueReference="73" description="Wheel minus road height at the rear right wheel from static equilibrium: negative when the tire is compressed further" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_tire_load_rr" valueReference="74" description="Vertical load of the rear right tire minus its static value, positive for more load (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_load_rr" valueReference="75" description="Vertical load of the rear right tire: static load plus dynamic_tire_load_rr; below 0 the wheel would lift off (not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_fl" valueReference="76" description="Road height under the front left tire: road_height_fl plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_fr" valueReference="77" description="Road height under the front right tire: road_height_fr plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_rl" valueReference="78" description="Road height under the rear left tire: road_height_rl plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total_rr" valueReference="79" description="Road height under the rear right tire: road_height_rr plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="80" description="Natural frequency |lambda|/(2 pi) of mode 1 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_1" valueReference="81" description="Damping ratio -Re(lambda)/|lambda| of mode 1; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="82" description="Natural frequency |lambda|/(2 pi) of mode 2 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_2" valueReference="83" description="Damping ratio -Re(lambda)/|lambda| of mode 2; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_3" valueReference="84" description="Natural frequency |lambda|/(2 pi) of mode 3 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_3" valueReference="85" description="Damping ratio -Re(lambda)/|lambda| of mode 3; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_4" valueReference="86" description="Natural frequency |lambda|/(2 pi) of mode 4 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_4" valueReference="87" description="Damping ratio -Re(lambda)/|lambda| of mode 4; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_5" valueReference="88" description="Natural frequency |lambda|/(2 pi) of mode 5 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_5" valueReference="89" description="Damping ratio -Re(lambda)/|lambda| of mode 5; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_6" valueReference="90" description="Natural frequency |lambda|/(2 pi) of mode 6 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_6" valueReference="91" description="Damping ratio -Re(lambda)/|lambda| of mode 6; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_7" valueReference="92" description="Natural frequency |lambda|/(2 pi) of mode 7 (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio_7" valueReference="93" description="Damping ratio -Re(lambda)/|lambda| of mode 7; follows the tunable suspension damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="94" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="95" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="96" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_displacement)" valueReference="97" description="Time derivative of body_displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(pitch_angle)" valueReference="98" description="Time derivative of pitch_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_angle)" valueReference="99" description="Time derivative of roll_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="42"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_fl)" valueReference="100" description="Time derivative of wheel_displacement_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_fr)" valueReference="101" description="Time derivative of wheel_displacement_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_rl)" valueReference="102" description="Time derivative of wheel_displacement_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_displacement_rr)" valueReference="103" description="Time derivative of wheel_displacement_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_velocity)" valueReference="104" description="Time derivative of body_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(pitch_rate)" valueReference="105" description="Time derivative of pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="40"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_rate)" valueReference="106" description="Time derivative of roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_fl)" valueReference="107" description="Time derivative of wheel_velocity_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_fr)" valueReference="108" description="Time derivative of wheel_velocity_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_rl)" valueReference="109" description="Time derivative of wheel_velocity_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_velocity_rr)" valueReference="110" description="Time derivative of wheel_velocity_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="72"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="36"/>
      <Unknown index="37" dependencies="37"/>
      <Unknown index="38" dependencies="36 37 39 40 47 48 55 56 63 64 71 72"/>
      <Unknown index="39" dependencies="39"/>
      <Unknown index="40" dependencies="40"/>
      <Unknown index="41" dependencies="36 37 39 40 47 48 55 56 63 64 71 72"/>
      <Unknown index="42" dependencies="42"/>
      <Unknown index="43" dependencies="43"/>
      <Unknown index="44" dependencies="35 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="45" dependencies="36 39 42 47"/>
      <Unknown index="46" dependencies="35 36 37 39 40 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="47" dependencies="47"/>
      <Unknown index="48" dependencies="48"/>
      <Unknown index="49" dependencies="27 28 36 37 39 40 42 43 47 48 55"/>
      <Unknown index="50" dependencies="27 47"/>
      <Unknown index="51" dependencies="27 28 47 48"/>
      <Unknown index="52" dependencies="27 28 47 48"/>
      <Unknown index="53" dependencies="36 39 42 55"/>
      <Unknown index="54" dependencies="35 36 37 39 40 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="55" dependencies="55"/>
      <Unknown index="56" dependencies="56"/>
      <Unknown index="57" dependencies="29 30 36 37 39 40 42 43 47 55 56"/>
      <Unknown index="58" dependencies="29 55"/>
      <Unknown index="59" dependencies="29 30 55 56"/>
      <Unknown index="60" dependencies="29 30 55 56"/>
      <Unknown index="61" dependencies="36 39 42 63"/>
      <Unknown index="62" dependencies="35 36 37 39 40 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="63" dependencies="63"/>
      <Unknown index="64" dependencies="64"/>
      <Unknown index="65" dependencies="31 32 36 37 39 40 42 43 63 64 71"/>
      <Unknown index="66" dependencies="31 63"/>
      <Unknown index="67" dependencies="31 32 63 64"/>
      <Unknown index="68" dependencies="31 32 63 64"/>
      <Unknown index="69" dependencies="36 39 42 71"/>
      <Unknown index="70" dependencies="35 36 37 39 40 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="71" dependencies="71"/>
      <Unknown index="72" dependencies="72"/>
      <Unknown index="73" dependencies="33 34 36 37 39 40 42 43 63 71 72"/>
      <Unknown index="74" dependencies="33 71"/>
      <Unknown index="75" dependencies="33 34 71 72"/>
      <Unknown index="76" dependencies="33 34 71 72"/>
      <Unknown index="77" dependencies="27"/>
      <Unknown index="78" dependencies="29"/>
      <Unknown index="79" dependencies="31"/>
      <Unknown index="80" dependencies="33"/>
    </Outputs>
    <Derivatives>
      <Unknown index="98" dependencies="37"/>
      <Unknown index="99" dependencies="40"/>
      <Unknown index="100" dependencies="43"/>
      <Unknown index="101" dependencies="48"/>
      <Unknown index="102" dependencies="56"/>
      <Unknown index="103" dependencies="64"/>
      <Unknown index="104" dependencies="72"/>
      <Unknown index="105" dependencies="36 37 39 40 47 48 55 56 63 64 71 72"/>
      <Unknown index="106" dependencies="36 37 39 40 47 48 55 56 63 64 71 72"/>
      <Unknown index="107" dependencies="35 42 43 47 48 55 56 63 64 71 72"/>
      <Unknown index="108" dependencies="27 28 36 37 39 40 42 43 47 48 55"/>
      <Unknown index="109" dependencies="29 30 36 37 39 40 42 43 47 55 56"/>
      <Unknown index="110" dependencies="31 32 36 37 39 40 42 43 63 64 71"/>
      <Unknown index="111" dependencies="33 34 36 37 39 40 42 43 63 71 72"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6"/>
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
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
