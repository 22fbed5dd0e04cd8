<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FixedWingGuidance" instantiationToken="{5c7422e6-9951-f795-ede3-13f877cecafc}" description="Fixed-wing flight-path guidance by required acceleration (L1 look-ahead plus path curvature): load factor, bank error and airspeed commands" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="FixedWingGuidance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, trim results, resets"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error: wrong calls, bad values, failed steps"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal: internal errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="37" description="Simulation time" causality="independent" variability="continuous"/>
    <String name="path" valueReference="0" description="The desired path as text (start, line and arc items; see the documentation). Empty: the file path_file, else the FMU's resources/scenario.path, else the paper's path" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="path_file" valueReference="1" description="A file holding the path as text, read when path is empty: an absolute path, or a name in the FMU's resources folder" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="lookahead_time" valueReference="2" description="Look-ahead distance along the path, as time at the ground speed" causality="parameter" variability="fixed" unit="s" min="0.05" max="60" start="2"/>
    <Float64 name="lookahead_min" valueReference="3" description="Shortest look-ahead distance" causality="parameter" variability="fixed" unit="m" min="1" start="50"/>
    <Float64 name="l1_gain" valueReference="4" description="K of the required acceleration K V^2/L (2: L1 guidance)" causality="parameter" variability="fixed" unit="1" min="0" max="20" start="2"/>
    <Float64 name="speed_gain" valueReference="5" description="Along-path acceleration per m/s of airspeed error" causality="parameter" variability="fixed" unit="1/s" min="0" max="20" start="0.5"/>
    <Float64 name="nz_max" valueReference="6" description="Largest load-factor command" causality="parameter" variability="fixed" unit="1" min="0" max="50" start="9"/>
    <Float64 name="nz_min" valueReference="7" description="Smallest (most negative) load-factor command" causality="parameter" variability="fixed" unit="1" min="-50" max="0" start="-2"/>
    <Float64 name="push_limit" valueReference="8" description="Lift demands below this (in g) are met by pushing (negative g) rather than by rolling over" causality="parameter" variability="fixed" unit="1" min="0" max="50" start="0.5"/>
    <Float64 name="bank_fade" valueReference="9" description="Lift (in g) below which the bank error fades out to zero" causality="parameter" variability="fixed" unit="1" min="0.001" max="10" start="0.5"/>
    <Float64 name="gravity" valueReference="10" description="Gravity used for the specific force" causality="parameter" variability="fixed" unit="m/s2" min="0" max="100" start="9.80665"/>
    <Float64 name="pos_n" valueReference="11" description="Position north" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pos_e" valueReference="12" description="Position east" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="h" valueReference="13" description="Altitude (positive up)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="vel_n" valueReference="14" description="Ground velocity north" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_e" valueReference="15" description="Ground velocity east" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_d" valueReference="16" description="Ground velocity down" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vt" valueReference="17" description="True airspeed" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="alpha" valueReference="18" description="Angle of attack" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta" valueReference="19" description="Sideslip angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="phi" valueReference="20" description="Roll angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta" valueReference="21" description="Pitch angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi" valueReference="22" description="Heading" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="nz_cmd" valueReference="23" description="Load factor the wings must make" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="bank_error" valueReference="24" description="Roll from the present attitude that points the lift where the required specific force is (+ right wing down)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vt_cmd" valueReference="25" description="Airspeed command: the path's speed" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="path_error" valueReference="26" description="Distance from the aircraft to the nearest point of the path" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="path_s" valueReference="27" description="Distance along the path of the nearest point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="path_n" valueReference="28" description="Nearest point of the path, north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="path_e" valueReference="29" description="Nearest point of the path, east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="path_h" valueReference="30" description="Nearest point of the path, altitude" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="lookahead_n" valueReference="31" description="Look-ahead point, north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="lookahead_e" valueReference="32" description="Look-ahead point, east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="lookahead_h" valueReference="33" description="Look-ahead point, altitude" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="accel_n" valueReference="34" description="Required acceleration, north" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_e" valueReference="35" description="Required acceleration, east" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_d" valueReference="36" description="Required acceleration, down" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
  </ModelStructure>
</fmiModelDescription>
