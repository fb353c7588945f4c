<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Vehicle7Dof" guid="{900ece6d-1e86-85e9-ee84-9a71188a9247}" description="Planar vehicle, 7 DOF (vx, vy, yaw rate, four wheel spins) with quasi-static load transfer" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="14">
  <ModelExchange modelIdentifier="Vehicle7Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Vehicle7Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="8.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="vehicle_mass" valueReference="0" description="Total vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1093.2952" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_inertia" valueReference="1" description="Yaw moment of inertia Iz about the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1791.6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_front_axle" valueReference="2" description="Distance lf from the CG to the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.156196" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_rear_axle" valueReference="3" description="Distance lr from the CG to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.422717" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_height" valueReference="4" description="Height h of the CG above the ground (0: no load transfer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.574869" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="front_track_width" valueReference="5" description="Front track width t_f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.38684" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_track_width" valueReference="6" description="Rear track width t_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.36398" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_radius" valueReference="7" description="Effective rolling radius r of every wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.344" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_inertia" valueReference="8" description="Spin inertia I_w of each wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.7" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque_front_share" valueReference="9" description="Share of drive_torque on the front axle (0 rear-wheel drive, 1 front-wheel drive); each axle's share is split equally by an open differential" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_front_share" valueReference="10" description="Share of brake_torque on the front axle, half per wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.66" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_speed" valueReference="11" description="Forward speed at the start time, wheels rolling freely" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_model" valueReference="12" description="Tire model from the tire library, each with its published parameter set" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VehicleTire" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="13" description="Road friction coefficient f of the surface relative to the tire data's reference road (1: as measured), times the friction_scale input. Look-up-table tires (mu_slip_curve, lookup_table) apply it by Pacejka's similarity method, one rule for every f: F(kappa) = f F_table(kappa/f), so the peak force scales with f while the slip stiffness stays. The table is held beyond its last slip node (|kappa| = 1), hence f &lt; 1 gives f mu(1) Fz from |kappa| = f on, and f &gt; 1 stretches the curve so a locked wheel reads f mu(1/f) Fz. The other tire models use it as their road friction mu" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="low_speed_threshold" valueReference="14" description="Slip regularisation: below this speed the slips divide by it instead of the wheel speed, and rolling resistance fades as tanh(4 v / threshold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="15" description="Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_coefficient" valueReference="16" description="Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.00022500000000000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_squared_coefficient" valueReference="17" description="Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_coefficient" valueReference="18" description="Aerodynamic drag coefficient c_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frontal_area" valueReference="19" description="Frontal area A the drag coefficient refers to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="air_density" valueReference="20" description="Air density rho (ISA sea level, 15 degC: 1.225 kg/m3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="steer_angle" valueReference="21" description="Front road-wheel steer angle from a driver or controller, left positive; the test step and handwheel_angle/steering_ratio are added" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="handwheel_angle" valueReference="22" description="Steering-wheel angle, left positive, for masters that drive the handwheel: adds handwheel_angle/steering_ratio to the road-wheel angle" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering_ratio" valueReference="23" description="Overall steering ratio: handwheel angle per road-wheel angle (only scales handwheel_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="16.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer" valueReference="24" description="Built-in manoeuvre added to the steer inputs; set to external when a driver, a controller or a scenario file steers" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestSteer" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_angle" valueReference="25" description="Road-wheel angle of the built-in step steer, left positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_start" valueReference="26" description="Time of the built-in step steer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road_wheel_angle" valueReference="27" description="Front road-wheel steer angle acting on the tires: steer_angle + handwheel_angle/steering_ratio + test step" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="test_brake" valueReference="28" description="Built-in brake manoeuvre added to the brake inputs; set to false when a driver or controller brakes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="test_brake_torque" valueReference="29" description="Total brake torque of the built-in brake application (split as brake_torque; about 0.5 g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1850.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_brake_start" valueReference="30" description="Time at which the built-in brake manoeuvre applies the brake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque" valueReference="31" description="Drive torque from the powertrain, split to the axles by drive_torque_front_share and by open differentials to the wheels" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque" valueReference="32" description="Total brake torque, split by brake_torque_front_share, half per wheel of an axle" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque_fl" valueReference="33" description="Drive torque on this wheel, added to its share of drive_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_fl" valueReference="34" description="Brake torque on this wheel, added to its share of brake_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_scale_fl" valueReference="35" description="Factor on friction_coefficient under this wheel (split or changing surfaces)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fl" valueReference="36" description="Wheel angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_fl" valueReference="37" description="ISO longitudinal slip (r omega - v_cx)/max(|v_cx|, low_speed_threshold) in wheel axes: 0 rolling, -1 locked" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_fl" valueReference="38" description="ISO slip angle atan(v_cy/max(|v_cx|, low_speed_threshold)) in wheel axes; positive gives a negative side force" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_tire_force_fl" valueReference="39" description="Tire force along the wheel heading, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_tire_force_fl" valueReference="40" description="Tire force across the wheel heading, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment_fl" valueReference="41" description="Tire aligning moment about the vertical axis, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load_fl" valueReference="42" description="Vertical tire load: static share plus quasi-static longitudinal and lateral load transfer (0 if the wheel lifts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_locked_fl" valueReference="43" description="Wheel held at rest by its brake (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheel_spin_direction_fl" valueReference="44" description="Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque_fr" valueReference="45" description="Drive torque on this wheel, added to its share of drive_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_fr" valueReference="46" description="Brake torque on this wheel, added to its share of brake_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_scale_fr" valueReference="47" description="Factor on friction_coefficient under this wheel (split or changing surfaces)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fr" valueReference="48" description="Wheel angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_fr" valueReference="49" description="ISO longitudinal slip (r omega - v_cx)/max(|v_cx|, low_speed_threshold) in wheel axes: 0 rolling, -1 locked" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_fr" valueReference="50" description="ISO slip angle atan(v_cy/max(|v_cx|, low_speed_threshold)) in wheel axes; positive gives a negative side force" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_tire_force_fr" valueReference="51" description="Tire force along the wheel heading, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_tire_force_fr" valueReference="52" description="Tire force across the wheel heading, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment_fr" valueReference="53" description="Tire aligning moment about the vertical axis, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load_fr" valueReference="54" description="Vertical tire load: static share plus quasi-static longitudinal and lateral load transfer (0 if the wheel lifts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_locked_fr" valueReference="55" description="Wheel held at rest by its brake (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheel_spin_direction_fr" valueReference="56" description="Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque_rl" valueReference="57" description="Drive torque on this wheel, added to its share of drive_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rl" valueReference="58" description="Brake torque on this wheel, added to its share of brake_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_scale_rl" valueReference="59" description="Factor on friction_coefficient under this wheel (split or changing surfaces)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rl" valueReference="60" description="Wheel angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_rl" valueReference="61" description="ISO longitudinal slip (r omega - v_cx)/max(|v_cx|, low_speed_threshold) in wheel axes: 0 rolling, -1 locked" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_rl" valueReference="62" description="ISO slip angle atan(v_cy/max(|v_cx|, low_speed_threshold)) in wheel axes; positive gives a negative side force" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_tire_force_rl" valueReference="63" description="Tire force along the wheel heading, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_tire_force_rl" valueReference="64" description="Tire force across the wheel heading, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment_rl" valueReference="65" description="Tire aligning moment about the vertical axis, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load_rl" valueReference="66" description="Vertical tire load: static share plus quasi-static longitudinal and lateral load transfer (0 if the wheel lifts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_locked_rl" valueReference="67" description="Wheel held at rest by its brake (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheel_spin_direction_rl" valueReference="68" description="Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="drive_torque_rr" valueReference="69" description="Drive torque on this wheel, added to its share of drive_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rr" valueReference="70" description="Brake torque on this wheel, added to its share of brake_torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_scale_rr" valueReference="71" description="Factor on friction_coefficient under this wheel (split or changing surfaces)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rr" valueReference="72" description="Wheel angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_rr" valueReference="73" description="ISO longitudinal slip (r omega - v_cx)/max(|v_cx|, low_speed_threshold) in wheel axes: 0 rolling, -1 locked" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_rr" valueReference="74" description="ISO slip angle atan(v_cy/max(|v_cx|, low_speed_threshold)) in wheel axes; positive gives a negative side force" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_tire_force_rr" valueReference="75" description="Tire force along the wheel heading, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_tire_force_rr" valueReference="76" description="Tire force across the wheel heading, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment_rr" valueReference="77" description="Tire aligning moment about the vertical axis, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_load_rr" valueReference="78" description="Vertical tire load: static share plus quasi-static longitudinal and lateral load transfer (0 if the wheel lifts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_locked_rr" valueReference="79" description="Wheel held at rest by its brake (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="wheel_spin_direction_rr" valueReference="80" description="Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="position_x" valueReference="81" description="Earth-fixed X position of the vehicle reference point (CG); X points along the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_y" valueReference="82" description="Earth-fixed Y position of the vehicle reference point (CG); Y points to the left of the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_angle" valueReference="83" description="Heading: yaw angle from the earth-fixed X axis to the vehicle x axis, left positive (not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_speed" valueReference="84" description="Longitudinal velocity vx of the CG in body axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_velocity" valueReference="85" description="Lateral velocity vy of the CG in body axes, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="86" description="Speed of the CG, sqrt(vx^2 + vy^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="87" description="Yaw rate r, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip_angle" valueReference="88" description="Vehicle sideslip angle atan(vy/max(|vx|, low_speed_threshold)) at the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_acceleration" valueReference="89" description="Longitudinal acceleration a_x = vx' - vy r of the CG in body axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_acceleration" valueReference="90" description="Lateral acceleration a_y = vy' + vx r of the CG in body axes, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_acceleration" valueReference="91" description="Yaw acceleration r'" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="aerodynamic_drag" valueReference="92" description="Aerodynamic drag force along -x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="load_transfer_start_longitudinal" valueReference="93" description="Longitudinal acceleration of the previous substep, where the load-transfer iteration starts (discrete state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="load_transfer_start_lateral" valueReference="94" description="Lateral acceleration of the previous substep, where the load-transfer iteration starts (discrete state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="95" description="Distance travelled since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stopping_distance" valueReference="96" description="Distance travelled since the brake was applied; constant once the vehicle is at rest, 0 while not braking" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stopping_time" valueReference="97" description="Time from the brake application until the vehicle came to rest (counting while it moves); 0 while not braking" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_stopped" valueReference="98" description="The vehicle is at rest: it came to rest and its brakes hold it, or it sits at exactly zero velocity" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="standstill" valueReference="99" description="Vehicle held at rest (discrete state; vehicle_stopped reports it)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="100" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="101" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="102" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-11" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(longitudinal_speed)" valueReference="103" description="Time derivative of longitudinal_speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(lateral_velocity)" valueReference="104" description="Time derivative of lateral_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(yaw_rate)" valueReference="105" description="Time derivative of yaw_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_speed_fl)" valueReference="106" description="Time derivative of wheel_speed_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_speed_fr)" valueReference="107" description="Time derivative of wheel_speed_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_speed_rl)" valueReference="108" description="Time derivative of wheel_speed_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel_speed_rr)" valueReference="109" description="Time derivative of wheel_speed_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_x)" valueReference="110" description="Time derivative of position_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="82"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_y)" valueReference="111" description="Time derivative of position_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(yaw_angle)" valueReference="112" description="Time derivative of yaw_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="113" description="Time derivative of distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(stopping_time)" valueReference="114" description="Time derivative of stopping_time" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" derivative="98"/>
    </ScalarVariable>
    <ScalarVariable name="der(stopping_distance)" valueReference="115" description="Time derivative of stopping_distance" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="97"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="28" dependencies="22 23 37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="37" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="38" dependencies="22 23 37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="39" dependencies="22 23 37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="40" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="41" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="42" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="43" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="49" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="50" dependencies="22 23 37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="51" dependencies="22 23 37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="52" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="53" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="54" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="55" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="61" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="62" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="63" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="64" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="65" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="66" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="67" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="73" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="74" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="75" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="76" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="77" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="78" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="79" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="82" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="83" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="84" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="85" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="86" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="87" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="88" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="89" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="90" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="91" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="92" dependencies="22 23 36 37 48 49 60 61 72 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="93" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="96" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="97" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="98" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
      <Unknown index="99" dependencies="37 49 61 73 82 83 84 85 86 88 96 97 98"/>
    </Outputs>
    <Derivatives>
      <Unknown index="104" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="105" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="106" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="107" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="108" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="109" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="110" dependencies="22 23 32 33 34 35 36 37 46 47 48 49 58 59 60 61 70 71 72 73 85 86 88"/>
      <Unknown index="111" dependencies="84 85 86"/>
      <Unknown index="112" dependencies="84 85 86"/>
      <Unknown index="113" dependencies="88"/>
      <Unknown index="114" dependencies="85 86"/>
      <Unknown index="115" dependencies="32 33 34 35 37 46 47 49 58 59 61 70 71 73 85 86 88"/>
      <Unknown index="116" dependencies="32 33 34 35 37 46 47 49 58 59 61 70 71 73 85 86 88"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="28"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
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
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
