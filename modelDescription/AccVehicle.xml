<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AccVehicle" guid="{2a449e92-8328-fa90-2a2a-db2788697c61}" description="Adaptive cruise control closed loop: AccController driving the Powertrain vehicle behind a leader" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="AccVehicle" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="AccVehicle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="s2/m">
      <BaseUnit m="-1" s="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="LeaderScenario">
      <Enumeration>
        <Item name="external" value="1" description="leader speed and presence from the leader_speed and leader_present inputs alone"/>
        <Item name="cut_out" value="2" description="the leader drives at leader_scenario_speed (plus leader_speed) and leaves the lane at cut_out_time"/>
      </Enumeration>
    </SimpleType>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="set_speed" valueReference="0" description="Set speed of the cruise control (the book's 70 km/h)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="19.444444444444443" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_gap" valueReference="1" description="Time gap h of the constant-time-gap spacing policy: desired gap = standstill_distance + h v" causality="input" variability="continuous">
      <Real unit="s" start="1.5" min="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="leader_scenario" valueReference="2" description="Built-in leader scenario (cut_out: the book's Fig 10.28), or external to drive the leader from the inputs alone" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="LeaderScenario" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="initial_gap" valueReference="3" description="Gap between the ego vehicle's front and the leader's rear at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="leader_scenario_speed" valueReference="4" description="Speed of the scenario's leader (below the set speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="13.88888888888889" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cut_out_time" valueReference="5" description="Time at which the scenario's leader leaves the lane" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="leader_speed" valueReference="6" description="Leader speed; added to leader_scenario_speed unless leader_scenario = external" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="leader_present" valueReference="7" description="The leader is in the lane (and the cut_out scenario has not yet taken it out)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="leader_speed_total" valueReference="8" description="Speed of the leader: the scenario's plus leader_speed, at least 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="speed_gain" valueReference="9" description="PID proportional gain Kp: command per m/s of speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="integral_gain" valueReference="10" description="PID integral gain Ki: command per metre of integrated speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="derivative_gain" valueReference="11" description="PID derivative gain Kd on the measured speed: command per m/s2 of acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_throttle" valueReference="12" description="Upper output limit: largest throttle command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_brake" valueReference="13" description="Lower output limit: largest brake command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gap_gain" valueReference="14" description="Spacing gain lambda: the gap speed is leader speed + lambda (gap - desired gap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.4" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="standstill_distance" valueReference="15" description="Standstill distance l0 of the spacing policy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="controller_rate" valueReference="16" description="Samples per second; commands computed from a sample are published one period later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="50.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="17" description="Throttle command, 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="18" description="Brake command, 0..1; never above 0 together with the throttle" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="19" description="Speed control (no leader, or the leader is faster) or gap control" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="AccMode"/>
    </ScalarVariable>
    <ScalarVariable name="speed_reference" valueReference="20" description="Speed the PID regulates to: the set speed, or the gap speed in gap control" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="desired_gap" valueReference="21" description="Desired gap standstill_distance + time_gap * vehicle speed at the sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="last_sample" valueReference="22" description="Number of the last sample taken; sample k is taken at k / controller_rate" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="pending_throttle" valueReference="23" description="Throttle command computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pending_brake" valueReference="24" description="Brake command computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pending_mode" valueReference="25" description="Mode computed at the last sample, published at the next" causality="local" variability="discrete" initial="calculated">
      <Enumeration declaredType="AccMode"/>
    </ScalarVariable>
    <ScalarVariable name="pending_speed_reference" valueReference="26" description="Speed reference computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pending_desired_gap" valueReference="27" description="Desired gap computed at the last sample, published at the next" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pid_integral" valueReference="28" description="PID state: integral term Ki * sum(error * T), within the output limits" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pid_previous_speed" valueReference="29" description="PID state: measurement at the previous sample (derivative on measurement)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pid_primed" valueReference="30" description="PID state: a previous sample exists (no derivative term at the first sample)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_mass" valueReference="31" description="Equivalent vehicle mass: the benchmark's vehicle inertia at the wheel radius, including wheels and driveline; also used for weight and grade force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1685.4586771727922" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_radius" valueReference="32" description="Rolling radius of the driven wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3048" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="final_drive_ratio" valueReference="33" description="Final drive (differential) ratio: gearbox output speed / wheel speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.23" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_1" valueReference="34" description="Gearbox ratio in 1st gear: turbine speed / output shaft speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.393" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_2" valueReference="35" description="Gearbox ratio in 2nd gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.45" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_3" valueReference="36" description="Gearbox ratio in 3rd gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_4" valueReference="37" description="Gearbox ratio in 4th gear (0.677; 0.667 is a circulating transcription error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.677" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine_inertia" valueReference="38" description="Moment of inertia of engine and torque-converter impeller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.2847261673911911" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="min_engine_speed" valueReference="39" description="Lower limit of the engine speed (the engine speed integrator saturates here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="62.83185307179586" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_engine_speed" valueReference="40" description="Upper limit of the engine speed (the engine speed integrator saturates here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="628.3185307179587" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_engine_speed" valueReference="41" description="Engine speed at the start; raised to the turbine speed if the car starts rolling faster, and held within the limits" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="104.71975511965977" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_speed" valueReference="42" description="Vehicle speed at the start; the starting gear follows from the upshift schedule" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="19.444444444444443" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="shift_delay" valueReference="43" description="The schedule must ask for a shift this long without interruption before the gearbox shifts (debounce)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.08" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="44" description="Constant rolling-resistance coefficient f_r: F_roll = f_r m g cos(grade)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.010764841076041356" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="low_speed_threshold" valueReference="45" description="Speed scale v_thr of tanh(4 v / v_thr), the smooth sign with which rolling resistance and brake oppose the motion (so they never push the car backwards)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="46" description="Air density rho" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_coefficient" valueReference="47" description="Aerodynamic drag coefficient c_d: F_aero = 1/2 rho c_d A v|v|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3634022017397727" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frontal_area" valueReference="48" description="Frontal area A the drag coefficient refers to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="2.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_brake_torque" valueReference="49" description="Brake torque at all wheels together at brake = 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine_torque_table" valueReference="50" description="CSV file with the engine torque map; empty: resources/engine_torque.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="torque_converter_table" valueReference="51" description="CSV file with the torque converter tables; empty: resources/torque_converter.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="upshift_table" valueReference="52" description="CSV file with the upshift schedule; empty: resources/upshift_schedule.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="downshift_table" valueReference="53" description="CSV file with the downshift schedule; empty: resources/downshift_schedule.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="road_grade" valueReference="54" description="Road grade angle, uphill positive" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="engine_speed" valueReference="55" description="Engine (and impeller) speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine_torque" valueReference="56" description="Engine torque from the map at the throttle and engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="impeller_torque" valueReference="57" description="Torque the torque converter takes from the engine: (engine speed / K)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="turbine_torque" valueReference="58" description="Torque converter output (turbine) torque: torque ratio times impeller torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft_torque" valueReference="59" description="Gearbox output shaft torque: gear ratio times turbine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque" valueReference="60" description="Drive torque at the wheels: final drive ratio times output shaft torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="applied_brake_torque" valueReference="61" description="Brake torque acting against the motion: brake * max_brake_torque * tanh(4 v / v_thr)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="speed_ratio" valueReference="62" description="Torque converter speed ratio: turbine speed / engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="63" description="Engaged gear, 1 to 4" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="64" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_acceleration" valueReference="65" description="Vehicle acceleration v', forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="66" description="Distance travelled since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="shift_request" valueReference="67" description="Shift the schedule asks for and the gearbox waits out: +1 up, -1 down, 0 none" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="shift_requested_at" valueReference="68" description="Time at which shift_request was first asked for" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="engine_speed_limit" valueReference="69" description="Engine speed held at a limit (discrete state): 1 at max_engine_speed, -1 at min_engine_speed, 0 free" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gap" valueReference="70" description="Distance from the ego vehicle's front to the leader's rear while leader_in_lane; without a leader in the lane it holds the gap at the instant the leader left (initial_gap if there never was one)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leader_in_lane" valueReference="71" description="A leader is in the ego's lane (the leader_present input, and the cut_out scenario has not yet taken it out): gap, leader_speed_total and gap control refer to it only then" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="held_gap" valueReference="72" description="Gap when the leader left the lane (at cut_out_time, or at the last discrete instant with leader_present: a controller sample, a shift), reported as gap while there is no leader (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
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
    <ScalarVariable name="leader_position" valueReference="76" description="Position of the leader along the lane, measured like distance from the ego's front at the start time: initial_gap at the start, gap = leader_position - distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(engine_speed)" valueReference="77" description="Time derivative of engine_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(vehicle_speed)" valueReference="78" description="Time derivative of vehicle_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="79" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="67"/>
    </ScalarVariable>
    <ScalarVariable name="der(leader_position)" valueReference="80" description="Time derivative of leader_position" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="77"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="7 56 65 67 77"/>
      <Unknown index="18" dependencies="56 65 67 77"/>
      <Unknown index="19" dependencies="56 65 67 77"/>
      <Unknown index="20" dependencies="56 65 67 77"/>
      <Unknown index="21" dependencies="56 65 67 77"/>
      <Unknown index="22" dependencies="56 65 67 77"/>
      <Unknown index="56" dependencies="56 65 67 77"/>
      <Unknown index="57" dependencies="56 65 67 77"/>
      <Unknown index="58" dependencies="56 65 67 77"/>
      <Unknown index="59" dependencies="56 65 67 77"/>
      <Unknown index="60" dependencies="56 65 67 77"/>
      <Unknown index="61" dependencies="56 65 67 77"/>
      <Unknown index="62" dependencies="56 65 67 77"/>
      <Unknown index="63" dependencies="56 65 67 77"/>
      <Unknown index="64" dependencies="56 65 67 77"/>
      <Unknown index="65" dependencies="56 65 67 77"/>
      <Unknown index="66" dependencies="55 56 65 67 77"/>
      <Unknown index="67" dependencies="56 65 67 77"/>
      <Unknown index="71" dependencies="56 65 67 77"/>
      <Unknown index="72" dependencies="8 56 65 67 77"/>
    </Outputs>
    <Derivatives>
      <Unknown index="78" dependencies="56 65"/>
      <Unknown index="79" dependencies="55 56 65"/>
      <Unknown index="80" dependencies="65"/>
      <Unknown index="81" dependencies="7"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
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
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
