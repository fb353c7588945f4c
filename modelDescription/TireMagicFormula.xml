<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TireMagicFormula" guid="{1fc8814f-a17b-e59d-27ee-1a76d6eaf3b6}" description="Magic Formula tire (Pacejka): pure and combined slip, load and camber dependence, aligning moment" author="vdfmu developers" version="0.1.0" license="MIT" generationTool="vdfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TireMagicFormula" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="TireMagicFormula" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="MagicFormulaCoefficientSet">
      <Enumeration>
        <Item name="parameters" value="1" description="the coefficient parameters of this FMU (start values: Pacejka's Table A3.1)"/>
        <Item name="commonroad" value="2" description="the CommonRoad tire set with K_y = pKy1 Fz; the coefficient parameters must keep their start values"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="CorneringStiffnessForm">
      <Enumeration>
        <Item name="sine_arctan" value="1" description="Kya = pKy1 Fz0 sin(pKy4 atan(Fz/((pKy2 + pKy5 gamma^2) Fz0))) (1 - pKy3 |gamma|): Pacejka"/>
        <Item name="proportional_to_load" value="2" description="Kya = pKy1 Fz (1 - pKy3 |gamma|): the CommonRoad simplification"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TireSweep">
      <Enumeration>
        <Item name="off" value="1" description="no sweep: the slips are the inputs alone (use this when another FMU drives them)"/>
        <Item name="slip_angle" value="2" description="the slip angle ramps from -sweep_slip_angle to +sweep_slip_angle"/>
        <Item name="longitudinal_slip" value="3" description="the longitudinal slip ramps from -sweep_longitudinal_slip to +sweep_longitudinal_slip"/>
        <Item name="combined" value="4" description="both ramps at once: from braking at negative slip angle through free rolling to driving at positive slip angle"/>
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
    <ScalarVariable name="nominal_load" valueReference="0" description="Nominal load Fz0 of the coefficient set: dfz = (Fz - Fz0)/Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="unloaded_radius" valueReference="1" description="Unloaded radius R0 of the coefficient set: scales trail, residual moment and the arm of Fx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.313" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="reference_friction" valueReference="2" description="Friction coefficient of the road the coefficients were fitted on; forces scale with friction_coefficient/reference_friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_set" valueReference="3" description="parameters: use the coefficient parameters below (Table A3.1 by default); commonroad: the CommonRoad set" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MagicFormulaCoefficientSet" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cornering_stiffness_form" valueReference="4" description="Load dependence of the cornering stiffness: sine_arctan (Pacejka) or proportional_to_load (CommonRoad)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CorneringStiffnessForm" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pCx1" valueReference="5" description="Shape factor Cx of the longitudinal force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.685"/>
    </ScalarVariable>
    <ScalarVariable name="pDx1" valueReference="6" description="Longitudinal friction mu_x at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.21"/>
    </ScalarVariable>
    <ScalarVariable name="pDx2" valueReference="7" description="Variation of mu_x with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.037"/>
    </ScalarVariable>
    <ScalarVariable name="pEx1" valueReference="8" description="Longitudinal curvature Ex at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.344"/>
    </ScalarVariable>
    <ScalarVariable name="pEx2" valueReference="9" description="Variation of Ex with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.095"/>
    </ScalarVariable>
    <ScalarVariable name="pEx3" valueReference="10" description="Variation of Ex with load squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.02"/>
    </ScalarVariable>
    <ScalarVariable name="pEx4" valueReference="11" description="Factor of Ex while driving (times sgn of the shifted slip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pKx1" valueReference="12" description="Longitudinal slip stiffness Kx/Fz at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="21.51"/>
    </ScalarVariable>
    <ScalarVariable name="pKx2" valueReference="13" description="Variation of Kx/Fz with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.163"/>
    </ScalarVariable>
    <ScalarVariable name="pKx3" valueReference="14" description="Exponent of the variation of Kx/Fz with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.245"/>
    </ScalarVariable>
    <ScalarVariable name="pHx1" valueReference="15" description="Horizontal shift SHx at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.002"/>
    </ScalarVariable>
    <ScalarVariable name="pHx2" valueReference="16" description="Variation of SHx with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="pVx1" valueReference="17" description="Vertical shift SVx/Fz at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pVx2" valueReference="18" description="Variation of SVx/Fz with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pCy1" valueReference="19" description="Shape factor Cy of the lateral force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.193"/>
    </ScalarVariable>
    <ScalarVariable name="pDy1" valueReference="20" description="Lateral friction mu_y at Fz0 (negative in ISO-sign sets)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.99"/>
    </ScalarVariable>
    <ScalarVariable name="pDy2" valueReference="21" description="Variation of mu_y with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.145"/>
    </ScalarVariable>
    <ScalarVariable name="pDy3" valueReference="22" description="Variation of mu_y with camber squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-11.23"/>
    </ScalarVariable>
    <ScalarVariable name="pEy1" valueReference="23" description="Lateral curvature Ey at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.003"/>
    </ScalarVariable>
    <ScalarVariable name="pEy2" valueReference="24" description="Variation of Ey with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.537"/>
    </ScalarVariable>
    <ScalarVariable name="pEy3" valueReference="25" description="Zero-order camber dependency of Ey (times sgn of the shifted slip angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.083"/>
    </ScalarVariable>
    <ScalarVariable name="pEy4" valueReference="26" description="Variation of Ey with camber (times sgn of the shifted slip angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-4.787"/>
    </ScalarVariable>
    <ScalarVariable name="pEy5" valueReference="27" description="Variation of Ey with camber squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pKy1" valueReference="28" description="Maximum cornering stiffness Kya/Fz0 (negative in ISO-sign sets)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-14.95"/>
    </ScalarVariable>
    <ScalarVariable name="pKy2" valueReference="29" description="Load at which Kya reaches its maximum, per Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.13"/>
    </ScalarVariable>
    <ScalarVariable name="pKy3" valueReference="30" description="Variation of Kya with |camber|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.028"/>
    </ScalarVariable>
    <ScalarVariable name="pKy4" valueReference="31" description="Curvature of the Kya(Fz) characteristic" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="pKy5" valueReference="32" description="Variation of the Kya peak load with camber squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pKy6" valueReference="33" description="Camber stiffness Kyg0/Fz at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.92"/>
    </ScalarVariable>
    <ScalarVariable name="pKy7" valueReference="34" description="Variation of Kyg0/Fz with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.24"/>
    </ScalarVariable>
    <ScalarVariable name="pHy1" valueReference="35" description="Horizontal shift SHy at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="pHy2" valueReference="36" description="Variation of SHy with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pVy1" valueReference="37" description="Vertical shift SVy/Fz at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="pVy2" valueReference="38" description="Variation of SVy/Fz with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.024"/>
    </ScalarVariable>
    <ScalarVariable name="pVy3" valueReference="39" description="Variation of SVy/Fz with camber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.532"/>
    </ScalarVariable>
    <ScalarVariable name="pVy4" valueReference="40" description="Variation of SVy/Fz with camber and load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.039"/>
    </ScalarVariable>
    <ScalarVariable name="rBx1" valueReference="41" description="Slope factor of the combined-slip reduction of Fx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="12.35"/>
    </ScalarVariable>
    <ScalarVariable name="rBx2" valueReference="42" description="Variation of that slope with longitudinal slip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-10.77"/>
    </ScalarVariable>
    <ScalarVariable name="rCx1" valueReference="43" description="Shape factor of the combined-slip reduction of Fx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.092"/>
    </ScalarVariable>
    <ScalarVariable name="rEx1" valueReference="44" description="Curvature of the combined-slip reduction of Fx (not in the Table A3.1 list)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rEx2" valueReference="45" description="Variation of that curvature with load (not in the Table A3.1 list)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rHx1" valueReference="46" description="Shift of the combined-slip reduction of Fx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="rBy1" valueReference="47" description="Slope factor of the combined-slip reduction of Fy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="6.461"/>
    </ScalarVariable>
    <ScalarVariable name="rBy2" valueReference="48" description="Variation of that slope with slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="4.196"/>
    </ScalarVariable>
    <ScalarVariable name="rBy3" valueReference="49" description="Slip-angle shift in that slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.015"/>
    </ScalarVariable>
    <ScalarVariable name="rCy1" valueReference="50" description="Shape factor of the combined-slip reduction of Fy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.081"/>
    </ScalarVariable>
    <ScalarVariable name="rEy1" valueReference="51" description="Curvature of the combined-slip reduction of Fy (not in the Table A3.1 list)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rEy2" valueReference="52" description="Variation of that curvature with load (not in the Table A3.1 list)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rHy1" valueReference="53" description="Shift of the combined-slip reduction of Fy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.009"/>
    </ScalarVariable>
    <ScalarVariable name="rHy2" valueReference="54" description="Variation of that shift with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rVy1" valueReference="55" description="Longitudinal-slip-induced side force SVyk/(mu_y Fz) at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.053"/>
    </ScalarVariable>
    <ScalarVariable name="rVy2" valueReference="56" description="Variation of SVyk/(mu_y Fz) with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.073"/>
    </ScalarVariable>
    <ScalarVariable name="rVy3" valueReference="57" description="Variation of SVyk/(mu_y Fz) with camber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.517"/>
    </ScalarVariable>
    <ScalarVariable name="rVy4" valueReference="58" description="Variation of SVyk/(mu_y Fz) with slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="35.44"/>
    </ScalarVariable>
    <ScalarVariable name="rVy5" valueReference="59" description="Variation of SVyk/(mu_y Fz) with longitudinal slip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.9"/>
    </ScalarVariable>
    <ScalarVariable name="rVy6" valueReference="60" description="Variation of SVyk/(mu_y Fz) with atan(longitudinal slip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-10.71"/>
    </ScalarVariable>
    <ScalarVariable name="qBz1" valueReference="61" description="Trail slope factor Bt at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="8.964"/>
    </ScalarVariable>
    <ScalarVariable name="qBz2" valueReference="62" description="Variation of Bt with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.106"/>
    </ScalarVariable>
    <ScalarVariable name="qBz3" valueReference="63" description="Variation of Bt with load squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.842"/>
    </ScalarVariable>
    <ScalarVariable name="qBz5" valueReference="64" description="Variation of Bt with |camber|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.227"/>
    </ScalarVariable>
    <ScalarVariable name="qBz6" valueReference="65" description="Variation of Bt with camber squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qBz9" valueReference="66" description="Slope factor Br of the residual moment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="18.47"/>
    </ScalarVariable>
    <ScalarVariable name="qBz10" valueReference="67" description="Slope factor Br of the residual moment per By Cy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qCz1" valueReference="68" description="Shape factor Ct of the pneumatic trail" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.18"/>
    </ScalarVariable>
    <ScalarVariable name="qDz1" valueReference="69" description="Peak trail Dt/R0 at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="qDz2" valueReference="70" description="Variation of the peak trail with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="qDz3" valueReference="71" description="Variation of the peak trail with |camber|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="qDz4" valueReference="72" description="Variation of the peak trail with camber squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="13.05"/>
    </ScalarVariable>
    <ScalarVariable name="qDz6" valueReference="73" description="Peak residual moment Dr/(Fz R0) at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.008"/>
    </ScalarVariable>
    <ScalarVariable name="qDz7" valueReference="74" description="Variation of the peak residual moment with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qDz8" valueReference="75" description="Variation of the peak residual moment with camber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.296"/>
    </ScalarVariable>
    <ScalarVariable name="qDz9" valueReference="76" description="Variation of the peak residual moment with camber and load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.009"/>
    </ScalarVariable>
    <ScalarVariable name="qDz10" valueReference="77" description="Variation of the peak residual moment with camber and |camber|" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qDz11" valueReference="78" description="Variation of the peak residual moment with camber, |camber| and load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qEz1" valueReference="79" description="Trail curvature Et at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.609"/>
    </ScalarVariable>
    <ScalarVariable name="qEz2" valueReference="80" description="Variation of Et with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.359"/>
    </ScalarVariable>
    <ScalarVariable name="qEz3" valueReference="81" description="Variation of Et with load squared" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="qEz4" valueReference="82" description="Variation of Et with the sign of the trail slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.174"/>
    </ScalarVariable>
    <ScalarVariable name="qEz5" valueReference="83" description="Variation of Et with camber and the sign of the trail slip angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.896"/>
    </ScalarVariable>
    <ScalarVariable name="qHz1" valueReference="84" description="Trail horizontal shift SHt at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="qHz2" valueReference="85" description="Variation of SHt with load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.002"/>
    </ScalarVariable>
    <ScalarVariable name="qHz3" valueReference="86" description="Variation of SHt with camber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.147"/>
    </ScalarVariable>
    <ScalarVariable name="qHz4" valueReference="87" description="Variation of SHt with camber and load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="ssz1" valueReference="88" description="Moment arm s/R0 of Fx in Mz at Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.043"/>
    </ScalarVariable>
    <ScalarVariable name="ssz2" valueReference="89" description="Variation of s/R0 with Fy/Fz0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ssz3" valueReference="90" description="Variation of s/R0 with camber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.731"/>
    </ScalarVariable>
    <ScalarVariable name="ssz4" valueReference="91" description="Variation of s/R0 with camber and load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.238"/>
    </ScalarVariable>
    <ScalarVariable name="sweep" valueReference="92" description="Built-in slip ramps added to the slip inputs (default: combined, so the default experiment draws a tire curve); set to off when another FMU drives the slips" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TireSweep" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_duration" valueReference="93" description="Time over which the sweep ramps from -amplitude (t = 0) to +amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_slip_angle" valueReference="94" description="Amplitude of the slip-angle ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2617993877991494" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_longitudinal_slip" valueReference="95" description="Amplitude of the longitudinal-slip ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_coefficient" valueReference="96" description="Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_coefficient" valueReference="97" description="Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s/m" start="0.00022500000000000002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_speed_squared_coefficient" valueReference="98" description="Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_threshold_speed" valueReference="99" description="Speed scale v_thr of the smooth sign change tanh(4 V/v_thr) at standstill; 0 for a sharp sign" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vertical_load" valueReference="100" description="Vertical load Fz on the tire (0: wheel off the ground, no force)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="4000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip" valueReference="101" description="Longitudinal slip kappa = (omega r_e - v_cx)/|v_cx|: 0 free rolling, &gt; 0 driving, -1 locked" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle" valueReference="102" description="ISO slip angle alpha = atan(v_cy/|v_cx|); positive gives a negative lateral force" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="camber" valueReference="103" description="Inclination (camber) angle, ISO: positive tilts the wheel top towards -y" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="104" description="Road friction coefficient mu (about 1 dry asphalt, 0.5 wet, 0.1 ice)" causality="input" variability="continuous">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="105" description="Forward speed v_cx of the wheel centre (negative when reversing)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_force" valueReference="106" description="Longitudinal force Fx from slip, positive forward (rolling resistance not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lateral_force" valueReference="107" description="Lateral force Fy, positive to the left (negative for a positive slip angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aligning_moment" valueReference="108" description="Aligning moment Mz about the vertical axis, positive turning the wheel to the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_resistance_force" valueReference="109" description="Rolling-resistance force along x, opposing the speed (negative when rolling forward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="slip_angle_total" valueReference="110" description="Slip angle the forces are computed for: slip_angle plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="longitudinal_slip_total" valueReference="111" description="Longitudinal slip the forces are computed for: longitudinal_slip plus the sweep" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="112" description="Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver_max_step" valueReference="113" description="Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver_tolerance" valueReference="114" description="Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="107" dependencies="101 102 103 105"/>
      <Unknown index="108" dependencies="101 102 103 104 105"/>
      <Unknown index="109" dependencies="101 102 103 104 105"/>
      <Unknown index="110" dependencies="101 106"/>
      <Unknown index="111" dependencies="103"/>
      <Unknown index="112" dependencies="102"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
