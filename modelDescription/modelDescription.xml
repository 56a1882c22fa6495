<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TowedSystem" guid="{cf0664ee-269d-06b3-495c-e656c13d12dc}" description="Ship-towed sonar system simulation (Calkins 1999) shipped as an FMI 2.0 Co-Simulation FMU" version="0.1.0" license="MIT" generationTool="towsim 0.1.0 (src/fmi/model_description.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TowedSystem" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="lbf" factor="0.2248089430997105"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degF" factor="1.8" offset="-459.67"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TowMode" description="How the towed system is computed">
      <Enumeration>
        <Item name="fast" value="1" description="QUICKTOW metamodel with the turn-rate filter"/>
        <Item name="accurate" value="2" description="steady-state solve each step"/>
        <Item name="dynamic" value="3" description="time-domain model"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TurnRateSource" description="Where the turn rate comes from">
      <Enumeration>
        <Item name="heading" value="1" description="differences of consecutive ship.heading samples"/>
        <Item name="yawRate" value="2" description="the ship.yawRate input"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FastHeadingDifference" description="Which metamodel gives the heading difference in fast mode">
      <Enumeration>
        <Item name="paperDegree2" value="1" description="the paper&apos;s form A + B log10 U with quadratics in scope"/>
        <Item name="paperDegree4" value="2" description="the paper&apos;s form with quartics in scope (QUICKTOW)"/>
        <Item name="table" value="3" description="tensor-product cubic table of the accurate solver (most accurate)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: inputs clamped, solver fallbacks"/>
    <Category name="logStatusError" description="Errors: bad inputs, calls out of sequence"/>
    <Category name="logStatusFatal" description="Fatal errors: a panic inside the model"/>
    <Category name="logEvents" description="Initialization, steps, state changes"/>
    <Category name="logSolver" description="Steady-solver iterations and warm starts"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.2"/>
  <ModelVariables>
    <ScalarVariable name="mode" valueReference="1" description="fast: QUICKTOW metamodel + filter; accurate: steady-state solve each step; dynamic: time-domain model" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TowMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="turnRateSource" valueReference="2" description="turn rate from consecutive ship.heading samples or from ship.yawRate" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TurnRateSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="systemFile" valueReference="3" description="path of a towed-system file (relative paths from the FMU&apos;s resources); &quot;&quot; = the built-in default system" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="metamodelFile" valueReference="4" description="path of a fitted metamodel (fast mode); &quot;&quot; = the coefficients for the default system" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="staticOffset" valueReference="5" description="Version B heading-difference offset; 0 gives Version A" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.08290313946973066"/>
    </ScalarVariable>
    <ScalarVariable name="currentCorrection" valueReference="6" description="apply the Version C ocean-current correction" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="turnFilter" valueReference="7" description="two-stage turn-rate filter on/off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="ship.length" valueReference="8" description="ship length used by the drift-angle model (overrides the system file&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="ft" start="126.3396"/>
    </ScalarVariable>
    <ScalarVariable name="waterTemperature" valueReference="9" description="seawater temperature (scales the water density)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degF" start="288.15"/>
    </ScalarVariable>
    <ScalarVariable name="fastHeadingDifference" valueReference="10" description="fast mode&apos;s heading difference: the paper&apos;s form of degree 2 or 4 in scope (QUICKTOW), or the cubic table of the accurate solver; every other output comes from the tables" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FastHeadingDifference" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="ship.speed" valueReference="100" description="speed through the water" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="kn" start="7.716666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="ship.heading" valueReference="101" description="heading, clockwise from north; may be unwrapped (continuous) or wrapped" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ship.yawRate" valueReference="102" description="yaw rate, positive to starboard; used when turnRateSource = yawRate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cablePayedOut" valueReference="103" description="cable payed out from the drum; immersed scope = this - the drum-to-water length" causality="input" variability="continuous">
      <Real unit="m" displayUnit="ft" start="158.496"/>
    </ScalarVariable>
    <ScalarVariable name="current.direction" valueReference="104" description="direction toward which the current sets" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="current.speedDifference" valueReference="105" description="current speed at the surface minus at the body&apos;s depth" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="kn" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="headingDifference" valueReference="200" description="ship heading minus body heading, with the corrections that are on" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="headingDifferenceSymmetric" valueReference="201" description="Version A heading difference (no offset, no current)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.heading" valueReference="202" description="ship.heading - headingDifference, in the same wrapping as the input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="turnRate" valueReference="203" description="the (filtered) turn rate the model used" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.depth" valueReference="204" description="depth of the body&apos;s tow point below the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <ScalarVariable name="body.trail" valueReference="205" description="distance aft of the ship&apos;s tow point, ship axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <ScalarVariable name="body.crossTrail" valueReference="206" description="distance to starboard of the ship&apos;s centreline, ship axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="207" description="body roll, starboard side down positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="208" description="body pitch, nose up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.yaw" valueReference="209" description="body yaw relative to its own velocity, bow to starboard positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.speed" valueReference="210" description="body speed through the water" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="kn"/>
    </ScalarVariable>
    <ScalarVariable name="cable.towpointTension" valueReference="211" description="tension at the ship&apos;s tow point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="lbf"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="212" description="0 ok; 1 an input is outside the model&apos;s valid range and was clamped; 2 the steady solve did not converge and the last good values are held" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies="11 12 13 14 15 16"/>
      <Unknown index="18" dependencies="11 12 13 14"/>
      <Unknown index="19" dependencies="11 12 13 14 15 16"/>
      <Unknown index="20" dependencies="11 12 13 14"/>
      <Unknown index="21" dependencies="11 12 13 14"/>
      <Unknown index="22" dependencies="11 12 13 14"/>
      <Unknown index="23" dependencies="11 12 13 14"/>
      <Unknown index="24" dependencies="11 12 13 14"/>
      <Unknown index="25" dependencies="11 12 13 14"/>
      <Unknown index="26" dependencies="11 12 13 14"/>
      <Unknown index="27" dependencies="11 12 13 14"/>
      <Unknown index="28" dependencies="11 12 13 14"/>
      <Unknown index="29" dependencies="11 12 13 14"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="18" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="20" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="21" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="22" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="23" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="24" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="25" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="26" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="27" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="28" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
      <Unknown index="29" dependencies="1 2 3 4 8 9 10 11 12 13 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
