<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Longitudinal2Dof" guid="{ecf30603-3d14-6fc0-bf13-8b31e1d32ab1}" description="Longitudinal quarter vehicle, 2 DOF (speed, wheel spin) with brake hydraulics and ABS" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="Longitudinal2Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Longitudinal2Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/Pa">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="kPa" factor="0.001"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="bar/s" factor="1e-5"/>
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
    <Unit name="s2/m2">
      <BaseUnit m="-2" s="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="VehicleTire">
      <Enumeration>
        <Item name="mu_slip_curve" value="1" description="Fx = mu(slip) Fz from the mu-slip table of the MathWorks ABS example (sldemo_absdata); no side force"/>
        <Item name="magic_formula" value="2" description="Magic Formula with Pacejka's Table A3.1 coefficients (205/60R15)"/>
        <Item name="magic_formula_commonroad" value="3" description="Magic Formula with the CommonRoad tire set"/>
        <Item name="dugoff" value="4" description="Dugoff tire with the tire library's default stiffnesses"/>
        <Item name="calspan" value="5" description="Calspan (STI) tire with the Szostak 1988 data set"/>
        <Item name="linear" value="6" description="Linear tire with the tire library's default stiffnesses (no saturation)"/>
        <Item name="lookup_table" value="7" description="Look-up table shipped with the tire library (the odd part of Table A3.1 at pure slip)"/>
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
    <ScalarVariable name="vehicle_mass" valueReference="0" description="Mass m that the wheel's force decelerates: a quarter of the vehicle (with wheel_load_share = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="182.42378671507953" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load_share" valueReference="1" description="Share f of the weight m g that the wheel carries, Fz = f m g cos(grade): 1 for a quarter vehicle; 0.25 for the MathWorks ABS example (book Fig 10.24-10.27), one wheel of four braking the whole vehicle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_radius" valueReference="2" description="Effective rolling radius r of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.381" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_inertia" valueReference="3" description="Spin inertia I_w of wheel, tire, brake disc and the driveline share" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="6.779089741657002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_speed" valueReference="4" description="Vehicle speed at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="26.822400000000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_wheel_slip" valueReference="5" description="Braking slip of the wheel at the start: 0 rolling freely, 1 locked (wheel speed (1 - slip) v/r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_model" valueReference="6" description="Tire model from the tire library, each with its published parameter set" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VehicleTire" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="7" description="Road friction coefficient f of the surface relative to the tire data's reference road (1: as measured), times the friction_scale input. Look-up-table tires (mu_slip_curve, lookup_table) apply it by Pacejka's similarity method, one rule for every f: F(kappa) = f F_table(kappa/f), so the peak force scales with f while the slip stiffness stays. The table is held beyond its last slip node (|kappa| = 1), hence f &lt; 1 gives f mu(1) Fz from |kappa| = f on, and f &gt; 1 stretches the curve so a locked wheel reads f mu(1/f) Fz. The other tire models use it as their road friction mu" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="low_speed_threshold" valueReference="8" description="Slip regularisation: below this speed the slips divide by it instead of the wheel speed, and rolling resistance fades as tanh(4 v / threshold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="0.5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="9" description="Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_coefficient" valueReference="10" description="Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_squared_coefficient" valueReference="11" description="Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_coefficient" valueReference="12" description="Aerodynamic drag coefficient c_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frontal_area" valueReference="13" description="Frontal area A the drag coefficient refers to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="14" description="Air density rho (ISA sea level, 15 degC: 1.225 kg/m3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="abs_enabled" valueReference="15" description="Anti-lock braking on; false: the pressure builds to the driver's command and the wheel may lock" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="abs_target_slip" valueReference="16" description="Braking slip 1 - r omega / v that the ABS holds: it releases pressure above, builds below" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.2" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_time_constant" valueReference="17" description="Hydraulic lag T_B: first-order lag between the valve signal and the pressure rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" start="0.01" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_pressure_rate" valueReference="18" description="Rate at which the modulator builds or releases brake pressure at full valve signal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/s" displayUnit="bar/s" start="200000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="abs_sample_time" valueReference="19" description="Period of the ABS valve decision; substeps end on its sample instants, so results do not depend on the communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" start="0.001" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="abs_minimum_speed" valueReference="20" description="Below this vehicle speed the ABS stops regulating and the brake may lock the wheel (as production ABS does near standstill)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="2.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_gain" valueReference="21" description="Brake torque per brake pressure K_f (piston area times effective disc radius times pad friction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/Pa" start="0.00019664476800000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="abs_releasing" valueReference="22" description="ABS valve in release position since the last sample (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="brake_pressure_limit" valueReference="23" description="Brake pressure held at a limit (discrete state): 1 at the driver's pressure, -1 at 0, 0 free" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="brake_pressure_held_command" valueReference="24" description="Driver's pressure at the last update of the pressure limits (discrete state): the pressure is held at it while brake_pressure_limit = 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="abs_active" valueReference="25" description="ABS regulating: it has released pressure in this brake application and the vehicle is faster than abs_minimum_speed" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="test_brake" valueReference="26" description="Built-in brake manoeuvre added to the brake inputs; set to false when a driver or controller brakes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="test_brake_pressure" valueReference="27" description="Driver brake pressure of the built-in full brake (the example's PBmax)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10342135.939752541" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_brake_start" valueReference="28" description="Time at which the built-in brake manoeuvre applies the brake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque" valueReference="29" description="Drive torque on the wheel from the powertrain, forward positive" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque" valueReference="30" description="Brake torque applied directly (from a brake model outside this FMU), not modulated by the ABS" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_pressure" valueReference="31" description="Driver's brake pressure; the hydraulics and the ABS apply at most this pressure (brake torque brake_gain times the applied pressure)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_grade" valueReference="32" description="Road grade angle, uphill positive" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.5" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="head_wind" valueReference="33" description="Wind speed against the direction of travel (negative: tail wind)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_scale" valueReference="34" description="Factor on friction_coefficient for a changing surface (1: the surface of friction_coefficient)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="35" description="Vehicle speed v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed" valueReference="36" description="Wheel angular speed omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip" valueReference="37" description="ISO longitudinal slip (r omega - v)/max(|v|, low_speed_threshold): 0 rolling freely, -1 locked; the ABS's braking slip is its negative" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_tire_force" valueReference="38" description="Longitudinal tire force Fx from slip, forward positive (braking negative); 0 at rest, where static friction holds" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load" valueReference="39" description="Vertical load on the tire, wheel_load_share m g cos(grade)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_force" valueReference="40" description="Rolling-resistance force F_rr, negative when rolling forward; acts as the moment r F_rr on the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aerodynamic_drag" valueReference="41" description="Aerodynamic drag force, positive against the direction of travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_acceleration" valueReference="42" description="Vehicle acceleration v', forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="deceleration" valueReference="43" description="Vehicle deceleration -v', positive when braking" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="applied_brake_torque" valueReference="44" description="Brake torque actually applied: brake_gain times the applied pressure plus brake_torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="applied_brake_pressure" valueReference="45" description="Brake pressure after hydraulics and ABS" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_locked" valueReference="46" description="Wheel held at rest by its brake (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheel_spin_direction" valueReference="47" description="Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="48" description="Distance travelled since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stopping_distance" valueReference="49" description="Distance travelled since the brake was applied; constant once the vehicle is at rest, 0 while not braking" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stopping_time" valueReference="50" description="Time from the brake application until the vehicle came to rest (counting while it moves); 0 while not braking" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_stopped" valueReference="51" description="The vehicle is at rest: it came to rest and its brakes hold it, or it sits at exactly zero velocity" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="standstill" valueReference="52" description="Vehicle held at rest (discrete state; vehicle_stopped reports it)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="53" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="54" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0005" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="55" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lagged_valve_signal" valueReference="56" description="Valve signal after the hydraulic lag brake_time_constant, q: tends to +1 while the valve builds pressure, to -1 while the ABS releases; the pressure changes at brake_pressure_rate times q" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modulated_brake_pressure" valueReference="57" description="Brake pressure p integrated by the modulator, limited to [0, driver pressure] after every integration step; applied_brake_pressure reports it, never below 0" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(vehicle_speed)" valueReference="58" description="Time derivative of vehicle_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_speed)" valueReference="59" description="Time derivative of wheel_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(lagged_valve_signal)" valueReference="60" description="Time derivative of lagged_valve_signal" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(modulated_brake_pressure)" valueReference="61" description="Time derivative of modulated_brake_pressure" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="62" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(stopping_time)" valueReference="63" description="Time derivative of stopping_time" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(stopping_distance)" valueReference="64" description="Time derivative of stopping_distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="50"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="36" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="37" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="38" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="39" dependencies="33 35 36 37 49 50 51 57 58"/>
      <Unknown index="40" dependencies="33 36 37 49 50 51 57 58"/>
      <Unknown index="41" dependencies="33 36 37 49 50 51 57 58"/>
      <Unknown index="42" dependencies="34 36 37 49 50 51 57 58"/>
      <Unknown index="43" dependencies="33 34 35 36 37 49 50 51 57 58"/>
      <Unknown index="44" dependencies="33 34 35 36 37 49 50 51 57 58"/>
      <Unknown index="45" dependencies="31 36 37 49 50 51 57 58"/>
      <Unknown index="46" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="49" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="50" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="51" dependencies="36 37 49 50 51 57 58"/>
      <Unknown index="52" dependencies="36 37 49 50 51 57 58"/>
    </Outputs>
    <Derivatives>
      <Unknown index="59" dependencies="30 31 33 34 35 36 37 58"/>
      <Unknown index="60" dependencies="30 31 33 34 35 36 37 58"/>
      <Unknown index="61" dependencies="57"/>
      <Unknown index="62" dependencies="57"/>
      <Unknown index="63" dependencies="36"/>
      <Unknown index="64" dependencies="30 31 32 33 34 35 36 37 58"/>
      <Unknown index="65" dependencies="30 31 32 33 34 35 36 37 58"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="26"/>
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
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
