<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="YawRoll3Dof" guid="{74d5c42a-a479-4a20-68da-428989b24f9d}" description="3DOF yaw-roll handling model: lateral velocity, yaw rate and sprung-mass roll, lateral load transfer per axle, path" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="YawRoll3Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="YawRoll3Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
      <DisplayUnit name="1/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="N.m/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
      <DisplayUnit name="N/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/(s2.rad)">
      <BaseUnit m="1" s="-2" rad="-1"/>
      <DisplayUnit name="g/deg" factor="0.001779740535243258"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/(m/s2)">
      <BaseUnit m="-1" s="2" rad="1"/>
      <DisplayUnit name="deg/g" factor="561.8796561619687"/>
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
    <SimpleType name="AxleTireModel">
      <Enumeration>
        <Item name="linear" value="1" description="linear tires: F_y = -C alpha per axle with the small-angle slip angle (the textbook model)"/>
        <Item name="dugoff" value="2" description="Dugoff tire of the tire library, cornering stiffness C/2 per tire, saturating at friction_coefficient times the tire load"/>
        <Item name="magic_formula" value="3" description="Magic Formula tire of the tire library (Pacejka Table A3.1, made symmetric), cornering stiffness C/2 per tire at the static load"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SpeedSource">
      <Enumeration>
        <Item name="parameter" value="1" description="the tunable parameter vehicle_speed"/>
        <Item name="input" value="2" description="the input longitudinal_speed, held over each communication step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SteerCharacteristic">
      <Enumeration>
        <Item name="understeer" value="1" description="K &gt; 0: a characteristic speed sqrt(L/K), no critical speed (stable at every speed)"/>
        <Item name="neutral" value="2" description="K = 0 (or so small that sqrt(L/|K|) overflows): neither speed exists"/>
        <Item name="oversteer" value="3" description="K &lt; 0: a critical speed sqrt(-L/K) above which the car is unstable, no characteristic speed"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TestSteer">
      <Enumeration>
        <Item name="external" value="1" description="no built-in manoeuvre: the road-wheel angle comes from the steer inputs alone"/>
        <Item name="step" value="2" description="ideal step of test_steer_angle (road-wheel angle) at test_steer_start"/>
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
  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="vehicle_mass" valueReference="0" description="Total vehicle mass m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1093.2952" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_inertia" valueReference="1" description="Yaw moment of inertia I_z of the whole vehicle about the vertical axis through the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1791.6" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_front_axle" valueReference="2" description="Distance l_f from the CG forward to the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.156196" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_rear_axle" valueReference="3" description="Distance l_r from the CG back to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.422717" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_cornering_stiffness" valueReference="4" description="Cornering stiffness C_f of the front AXLE (both tires): side force per radian of slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="160000.0" min="1.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_cornering_stiffness" valueReference="5" description="Cornering stiffness C_r of the rear AXLE (both tires): side force per radian of slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="160000.0" min="1.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_model" valueReference="6" description="Lateral tire model of both axles: the linear tires of the textbook model, or a nonlinear tire of the tire library" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="AxleTireModel" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="7" description="Road friction coefficient mu of the nonlinear tire models (the linear tires do not saturate)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="8" description="Constant forward speed V when speed_source = parameter; the steady-state characteristics are computed at this speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="20.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_source" valueReference="9" description="Forward speed from the parameter vehicle_speed or from the input longitudinal_speed" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SpeedSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_speed" valueReference="10" description="Forward speed V from a longitudinal model when speed_source = input; held constant over each communication step" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="minimum_speed" valueReference="11" description="Regularisation: slip angles divide by max(V, minimum_speed), so the model stays finite at standstill (it is meant for V well above this)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="side_force" valueReference="12" description="Side-force disturbance Y acting side_force_distance ahead of the CG, to the left positive" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="side_force_distance" valueReference="13" description="Distance l_s of the side-force disturbance ahead of the CG (negative: behind)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="side_wind_speed" valueReference="14" description="Side-wind velocity across the car, positive blowing towards the left (a wind from the right)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="15" description="Air density rho of the aerodynamic side force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.29" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aerodynamic_reference_area" valueReference="16" description="Reference area S of the side-force coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="1.5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="side_force_coefficient_slope" valueReference="17" description="Side-force coefficient per radian of aerodynamic yaw angle atan2(side_wind_speed, V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="1.7185842761184893" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="side_wind_distance" valueReference="18" description="Distance l_w of the aerodynamic centre of pressure ahead of the CG (negative: behind)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="19" description="Yaw rate r, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_velocity" valueReference="20" description="Lateral velocity v_y of the CG in body axes, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip_angle" valueReference="21" description="Vehicle sideslip angle beta = atan2(v_y, V) at the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_acceleration" valueReference="22" description="Lateral acceleration a_y = v_y' + V r of the CG (of the roll axis below it in YawRoll3Dof), left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="front_slip_angle" valueReference="23" description="ISO slip angle of the front axle: positive when it moves to the left of where it points (then its side force is negative)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rear_slip_angle" valueReference="24" description="ISO slip angle of the rear axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="front_lateral_force" valueReference="25" description="Side force of the front axle (both tires), to the left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="rear_lateral_force" valueReference="26" description="Side force of the rear axle (both tires), to the left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="aerodynamic_side_force" valueReference="27" description="Side force Y_w of the side wind, to the left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="understeer_gradient" valueReference="28" description="Understeer gradient K = (m/L)(l_r/C_f - l_f/C_r): steer angle per lateral acceleration beyond Ackermann; &gt; 0 understeer, &lt; 0 oversteer" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/(m/s2)" displayUnit="deg/g"/>
    </ScalarVariable>
    <ScalarVariable name="characteristic_speed" valueReference="29" description="Characteristic speed sqrt(L/K) of an understeering car (yaw-rate gain at its maximum, steer twice Ackermann); 0 when there is none (steer_characteristic neutral or oversteer)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="critical_speed" valueReference="30" description="Critical speed sqrt(-L/K) of an oversteering car, above which it is unstable; 0 when there is none (steer_characteristic understeer or neutral: stable at every speed)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="steer_characteristic" valueReference="31" description="Understeer (K &gt; 0: characteristic speed defined), neutral (K = 0: neither speed) or oversteer (K &lt; 0: critical speed defined), from the sign of the understeer gradient" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="SteerCharacteristic"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_gain" valueReference="32" description="Steady-state yaw-rate gain r/delta = V/(L + K V^2) at vehicle_speed (meaningless when not directionally_stable; 0 at the critical speed itself, where it is unbounded)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip_gain" valueReference="33" description="Steady-state sideslip gain beta/delta = (l_r/L - m l_f V^2/(C_r L^2))/(1 + K V^2/L) at vehicle_speed, beta = v_y/V (dimensionless; 0 at the critical speed itself, where it is unbounded)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_acceleration_gain" valueReference="34" description="Steady-state lateral-acceleration gain a_y/delta = V^2/(L + K V^2) at vehicle_speed (0 at the critical speed itself, where it is unbounded)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m/(s2.rad)"/>
    </ScalarVariable>
    <ScalarVariable name="static_margin" valueReference="35" description="Static margin (l_r C_r - l_f C_f)/(L (C_f + C_r)): neutral steer point behind the CG per wheelbase; &gt; 0 understeer (dimensionless)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="neutral_steer_point" valueReference="36" description="Distance of the neutral steer point (where a side force causes no yaw) behind the CG: (l_r C_r - l_f C_f)/(C_f + C_r)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="directionally_stable" valueReference="37" description="True if the linear model is stable at vehicle_speed (below the critical speed); false: the motion diverges" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="steer_angle" valueReference="38" description="Front road-wheel steer angle from a driver or controller, left positive; the test step and handwheel_angle/steering_ratio are added" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="handwheel_angle" valueReference="39" description="Steering-wheel angle, left positive, for masters that drive the handwheel: adds handwheel_angle/steering_ratio to the road-wheel angle" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering_ratio" valueReference="40" description="Overall steering ratio: handwheel angle per road-wheel angle (only scales handwheel_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="16.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer" valueReference="41" description="Built-in manoeuvre added to the steer inputs; set to external when a driver, a controller or a scenario file steers" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestSteer" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_angle" valueReference="42" description="Road-wheel angle of the built-in step steer, left positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.03490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_start" valueReference="43" description="Time of the built-in step steer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road_wheel_angle" valueReference="44" description="Front road-wheel steer angle acting on the tires: steer_angle + handwheel_angle/steering_ratio + test step" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="position_x" valueReference="45" description="Earth-fixed X position of the vehicle reference point (CG); X points along the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_y" valueReference="46" description="Earth-fixed Y position of the vehicle reference point (CG); Y points to the left of the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_angle" valueReference="47" description="Heading: yaw angle from the earth-fixed X axis to the vehicle x axis, left positive (not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="front_unsprung_mass" valueReference="48" description="Unsprung mass of the axle (both wheels, brakes, part of the links); part of vehicle_mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="63.7922" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_roll_center_height" valueReference="49" description="Height of the axle's roll centre above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_roll_stiffness" valueReference="50" description="Roll stiffness of the axle's suspension (springs and anti-roll bar)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="23515.670014501393" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_roll_damping" valueReference="51" description="Roll damping of the axle's suspension" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1717.760189763072" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_track" valueReference="52" description="Track width of the axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.38684" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_load_transfer" valueReference="53" description="Lateral load transfer of the axle: load moved to its left tire (negative in a left turn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_left_tire_load" valueReference="54" description="Vertical load of the axle's left tire: half the static axle load plus the load transfer, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_right_tire_load" valueReference="55" description="Vertical load of the axle's right tire: half the static axle load minus the load transfer, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_unsprung_mass" valueReference="56" description="Unsprung mass of the axle (both wheels, brakes, part of the links); part of vehicle_mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="63.7922" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_roll_center_height" valueReference="57" description="Height of the axle's roll centre above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_roll_stiffness" valueReference="58" description="Roll stiffness of the axle's suspension (springs and anti-roll bar)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="18265.3489514871" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_roll_damping" valueReference="59" description="Roll damping of the axle's suspension" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="1534.0083852674156" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_track" valueReference="60" description="Track width of the axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.36398" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_load_transfer" valueReference="61" description="Lateral load transfer of the axle: load moved to its left tire (negative in a left turn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_left_tire_load" valueReference="62" description="Vertical load of the axle's left tire: half the static axle load plus the load transfer, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_right_tire_load" valueReference="63" description="Vertical load of the axle's right tire: half the static axle load minus the load transfer, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roll_inertia" valueReference="64" description="Roll moment of inertia I_xs of the sprung mass about the longitudinal axis through its own CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="207.265" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass_height" valueReference="65" description="Height h_s of the sprung-mass CG above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.61373" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="unsprung_mass_height" valueReference="66" description="Height h_u of the unsprung-mass CGs (wheel centres) above the ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.344" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_angle" valueReference="67" description="Roll angle phi of the sprung mass about the roll axis; &gt; 0 lifts the left side (body leaning right, as in a left turn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="68" description="Roll rate p = phi'" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acceleration" valueReference="69" description="Roll acceleration phi''" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="70" description="Sprung mass m_s = vehicle_mass - front_unsprung_mass - rear_unsprung_mass" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="roll_arm" valueReference="71" description="Height h of the sprung CG above the roll axis: h_s - (h_rf l_r + h_rr l_f)/L" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roll_gradient" valueReference="72" description="Steady-state roll angle per lateral acceleration m_s h/(k_phi - m_s g h)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/(m/s2)" displayUnit="deg/g"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="73" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="74" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="75" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(lateral_velocity)" valueReference="76" description="Time derivative of lateral_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(yaw_rate)" valueReference="77" description="Time derivative of yaw_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_angle)" valueReference="78" description="Time derivative of roll_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="68"/>
    </ScalarVariable>
    <ScalarVariable name="der(roll_rate)" valueReference="79" description="Time derivative of roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_x)" valueReference="80" description="Time derivative of position_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_y)" valueReference="81" description="Time derivative of position_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(yaw_angle)" valueReference="82" description="Time derivative of yaw_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="48"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="21" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="22" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="23" dependencies="11 13 15 20 21 39 40 46 47 48 68 69"/>
      <Unknown index="24" dependencies="11 20 21 39 40 46 47 48 68 69"/>
      <Unknown index="25" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="26" dependencies="11 20 21 39 40 46 47 48 68 69"/>
      <Unknown index="27" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="28" dependencies="11 15 20 21 46 47 48 68 69"/>
      <Unknown index="45" dependencies="20 21 39 40 46 47 48 68 69"/>
      <Unknown index="46" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="47" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="48" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="54" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="55" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="56" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="62" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="63" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="64" dependencies="11 20 21 46 47 48 68 69"/>
      <Unknown index="68" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="69" dependencies="20 21 46 47 48 68 69"/>
      <Unknown index="70" dependencies="11 13 15 20 21 39 40 46 47 48 68 69"/>
    </Outputs>
    <Derivatives>
      <Unknown index="77" dependencies="11 13 15 20 21 39 40 68 69"/>
      <Unknown index="78" dependencies="11 13 15 20 21 39 40 68 69"/>
      <Unknown index="79" dependencies="69"/>
      <Unknown index="80" dependencies="11 13 15 20 21 39 40 68 69"/>
      <Unknown index="81" dependencies="11 21 48"/>
      <Unknown index="82" dependencies="11 21 48"/>
      <Unknown index="83" dependencies="20"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
