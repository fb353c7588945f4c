<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCar1Dof" guid="{d3c17ea7-5413-e5f8-4ba4-2b3b7b10420f}" description="Quarter car, 1 DOF: body on suspension spring and damper over a rigid tire" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuarterCar1Dof" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="QuarterCar1Dof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="sprung_mass" valueReference="0" description="Sprung (body) mass carried by the corner" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="250.0" min="0.1" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_stiffness" valueReference="1" description="Suspension spring rate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="20000.0" min="1.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_damping" valueReference="2" description="Suspension damper rate; tunable, so a semi-active controller may change it while stepping" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="body_displacement" valueReference="3" description="Body vertical displacement from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body_velocity" valueReference="4" description="Body vertical velocity, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body_acceleration" valueReference="5" description="Body vertical acceleration, up positive (ride comfort)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_travel" valueReference="6" description="Suspension deflection from static equilibrium: body minus wheel, positive in extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension_force" valueReference="7" description="Dynamic force of spring and damper on the body, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body_natural_frequency" valueReference="8" description="Natural frequency |lambda|/(2 pi) of the body (bounce) mode of the damped system" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="body_damping_ratio" valueReference="9" description="Damping ratio -Re(lambda)/|lambda| of the body mode; follows suspension_damping" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="road_height" valueReference="10" description="Road height under the tire from an external road model, added to the test road" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_rate" valueReference="11" description="Rate of road_height (used by dampers acting on the road); 0 if unknown" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road" valueReference="12" description="Built-in test road added to road_height; set to external when a road model drives road_height" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TestRoad" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_height" valueReference="13" description="Height of the test step or bump, amplitude of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_length" valueReference="14" description="Length of the test bump, wavelength of the test sine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.001" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="15" description="Speed at which the wheel rolls over the test road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="10.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="test_road_start" valueReference="16" description="Time at which the wheel reaches the start of the test road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road_height_total" valueReference="17" description="Road height under the tire: road_height plus the test road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="18" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="19" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="20" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_displacement)" valueReference="21" description="Time derivative of body_displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(body_velocity)" valueReference="22" description="Time derivative of body_velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="4"/>
      <Unknown index="5" dependencies="5"/>
      <Unknown index="6" dependencies="4 5 11 12"/>
      <Unknown index="7" dependencies="4 11"/>
      <Unknown index="8" dependencies="4 5 11 12"/>
      <Unknown index="18" dependencies="11"/>
    </Outputs>
    <Derivatives>
      <Unknown index="22" dependencies="5"/>
      <Unknown index="23" dependencies="4 5 11 12"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="18"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
