<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Powertrain" guid="{15e5c408-48be-cc20-e38d-1d90c888205f}" description="Vehicle with engine map, torque converter, 4-speed automatic gearbox with shift schedule, final drive, road load and brake" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="Powertrain" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Powertrain" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="throttle" valueReference="0" description="Accelerator pedal, 0 to 1 (added to the built-in test_throttle step)" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="1" description="Brake pedal, 0 to 1 of max_brake_torque" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_throttle" valueReference="2" description="Built-in throttle step added to the throttle input from test_throttle_start on; set 0 when a master drives the throttle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" start="0.6" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_throttle_start" valueReference="3" description="Time of the built-in throttle step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="throttle_total" valueReference="4" description="Throttle acting on the engine: throttle input plus test step, limited to 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_mass" valueReference="5" description="Equivalent vehicle mass: the benchmark's vehicle inertia at the wheel radius, including wheels and driveline; also used for weight and grade force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1685.4586771727922" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_radius" valueReference="6" description="Rolling radius of the driven wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3048" min="0.001" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="final_drive_ratio" valueReference="7" description="Final drive (differential) ratio: gearbox output speed / wheel speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.23" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_1" valueReference="8" description="Gearbox ratio in 1st gear: turbine speed / output shaft speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.393" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_2" valueReference="9" description="Gearbox ratio in 2nd gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.45" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_3" valueReference="10" description="Gearbox ratio in 3rd gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gear_ratio_4" valueReference="11" description="Gearbox ratio in 4th gear (0.677; 0.667 is a circulating transcription error)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.677" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine_inertia" valueReference="12" description="Moment of inertia of engine and torque-converter impeller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.2847261673911911" min="0.001" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="min_engine_speed" valueReference="13" description="Lower limit of the engine speed (the engine speed integrator saturates here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="62.83185307179586" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_engine_speed" valueReference="14" description="Upper limit of the engine speed (the engine speed integrator saturates here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="628.3185307179587" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_engine_speed" valueReference="15" description="Engine speed at the start; raised to the turbine speed if the car starts rolling faster, and held within the limits" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="104.71975511965977" min="1.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_speed" valueReference="16" description="Vehicle speed at the start; the starting gear follows from the upshift schedule" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="shift_delay" valueReference="17" description="The schedule must ask for a shift this long without interruption before the gearbox shifts (debounce)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.08" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="18" description="Constant rolling-resistance coefficient f_r: F_roll = f_r m g cos(grade)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.010764841076041356" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="low_speed_threshold" valueReference="19" description="Speed scale v_thr of tanh(4 v / v_thr), the smooth sign with which rolling resistance and brake oppose the motion (so they never push the car backwards)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="20" description="Air density rho" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_coefficient" valueReference="21" description="Aerodynamic drag coefficient c_d: F_aero = 1/2 rho c_d A v|v|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3634022017397727" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frontal_area" valueReference="22" description="Frontal area A the drag coefficient refers to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="2.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_brake_torque" valueReference="23" description="Brake torque at all wheels together at brake = 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="engine_torque_table" valueReference="24" description="CSV file with the engine torque map; empty: resources/engine_torque.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="torque_converter_table" valueReference="25" description="CSV file with the torque converter tables; empty: resources/torque_converter.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="upshift_table" valueReference="26" description="CSV file with the upshift schedule; empty: resources/upshift_schedule.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="downshift_table" valueReference="27" description="CSV file with the downshift schedule; empty: resources/downshift_schedule.csv" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="road_grade" valueReference="28" description="Road grade angle, uphill positive" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="engine_speed" valueReference="29" description="Engine (and impeller) speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine_torque" valueReference="30" description="Engine torque from the map at the throttle and engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="impeller_torque" valueReference="31" description="Torque the torque converter takes from the engine: (engine speed / K)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="turbine_torque" valueReference="32" description="Torque converter output (turbine) torque: torque ratio times impeller torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="output_shaft_torque" valueReference="33" description="Gearbox output shaft torque: gear ratio times turbine torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque" valueReference="34" description="Drive torque at the wheels: final drive ratio times output shaft torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="applied_brake_torque" valueReference="35" description="Brake torque acting against the motion: brake * max_brake_torque * tanh(4 v / v_thr)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="speed_ratio" valueReference="36" description="Torque converter speed ratio: turbine speed / engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="37" description="Engaged gear, 1 to 4" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="38" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_acceleration" valueReference="39" description="Vehicle acceleration v', forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="40" description="Distance travelled since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="shift_request" valueReference="41" description="Shift the schedule asks for and the gearbox waits out: +1 up, -1 down, 0 none" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="shift_requested_at" valueReference="42" description="Time at which shift_request was first asked for" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="engine_speed_limit" valueReference="43" description="Engine speed held at a limit (discrete state): 1 at max_engine_speed, -1 at min_engine_speed, 0 free" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="44" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="45" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="46" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(engine_speed)" valueReference="47" description="Time derivative of engine_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(vehicle_speed)" valueReference="48" description="Time derivative of vehicle_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="49" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="41"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1 30 39 41"/>
      <Unknown index="30" dependencies="30 39 41"/>
      <Unknown index="31" dependencies="1 30 39 41"/>
      <Unknown index="32" dependencies="30 39 41"/>
      <Unknown index="33" dependencies="30 39 41"/>
      <Unknown index="34" dependencies="30 39 41"/>
      <Unknown index="35" dependencies="30 39 41"/>
      <Unknown index="36" dependencies="2 30 39 41"/>
      <Unknown index="37" dependencies="30 39 41"/>
      <Unknown index="38" dependencies="30 39 41"/>
      <Unknown index="39" dependencies="30 39 41"/>
      <Unknown index="40" dependencies="2 29 30 39 41"/>
      <Unknown index="41" dependencies="30 39 41"/>
    </Outputs>
    <Derivatives>
      <Unknown index="48" dependencies="1 30 39"/>
      <Unknown index="49" dependencies="2 29 30 39"/>
      <Unknown index="50" dependencies="39"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5"/>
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
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
