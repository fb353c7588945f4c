<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="KinematicBicycle" guid="{fec25db8-2174-69e0-4b9d-5ddaecf8a52f}" description="Kinematic bicycle (lateral vehicle kinematic model): path from speed and front/rear steer angles, no tire slip" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="KinematicBicycle" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="KinematicBicycle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="cg_to_front_axle" valueReference="0" description="Distance l_f from the CG forward to the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cg_to_rear_axle" valueReference="1" description="Distance l_r from the CG back to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.58" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="2" description="Speed V of the CG along its path (negative: reversing)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="rear_steer_angle" valueReference="3" description="Rear road-wheel steer angle, left positive (0 for a front-steered car)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="turn_radius_limit" valueReference="4" description="Largest turn_radius reported: the value for straight driving, where the radius is infinite" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip_angle" valueReference="5" description="Sideslip angle beta at the CG: angle from the vehicle x axis to the velocity of the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="6" description="Yaw rate psi' = V cos(beta)(tan delta_f - tan delta_r)/L, left positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="path_curvature" valueReference="7" description="Curvature of the CG path cos(beta)(tan delta_f - tan delta_r)/L, positive turning left" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="turn_radius" valueReference="8" description="Radius of the CG path 1/path_curvature, positive turning left, limited to +-turn_radius_limit (driving straight: the limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="steer_angle" valueReference="9" description="Front road-wheel steer angle from a driver or controller, left positive; the test step and handwheel_angle/steering_ratio are added" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="handwheel_angle" valueReference="10" description="Steering-wheel angle, left positive, for masters that drive the handwheel: adds handwheel_angle/steering_ratio to the road-wheel angle" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering_ratio" valueReference="11" description="Overall steering ratio: handwheel angle per road-wheel angle (only scales handwheel_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="16.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer" valueReference="12" description="Built-in manoeuvre added to the steer inputs; set to external when a driver, a controller or a scenario file steers" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestSteer" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_angle" valueReference="13" description="Road-wheel angle of the built-in step steer, left positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="test_steer_start" valueReference="14" description="Time of the built-in step steer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road_wheel_angle" valueReference="15" description="Front road-wheel steer angle acting on the tires: steer_angle + handwheel_angle/steering_ratio + test step" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="position_x" valueReference="16" description="Earth-fixed X position of the vehicle reference point (CG); X points along the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_y" valueReference="17" description="Earth-fixed Y position of the vehicle reference point (CG); Y points to the left of the initial heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_angle" valueReference="18" description="Heading: yaw angle from the earth-fixed X axis to the vehicle x axis, left positive (not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="19" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="20" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="21" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_x)" valueReference="22" description="Time derivative of position_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(position_y)" valueReference="23" description="Time derivative of position_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(yaw_angle)" valueReference="24" description="Time derivative of yaw_angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="19"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="4 10 11 17 18 19"/>
      <Unknown index="7" dependencies="3 4 10 11 17 18 19"/>
      <Unknown index="8" dependencies="4 10 11 17 18 19"/>
      <Unknown index="9" dependencies="4 10 11 17 18 19"/>
      <Unknown index="16" dependencies="10 11 17 18 19"/>
      <Unknown index="17" dependencies="17 18 19"/>
      <Unknown index="18" dependencies="17 18 19"/>
      <Unknown index="19" dependencies="17 18 19"/>
    </Outputs>
    <Derivatives>
      <Unknown index="23" dependencies="3 4 10 11 19"/>
      <Unknown index="24" dependencies="3 4 10 11 19"/>
      <Unknown index="25" dependencies="3 4 10 11"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
