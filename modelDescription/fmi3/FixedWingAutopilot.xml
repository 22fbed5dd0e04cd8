<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FixedWingAutopilot" instantiationToken="{af565f12-69f8-55f4-bbcb-87b4c2e683e1}" description="Fixed-wing attitude and velocity autopilot (PID): load factor with pitch damper, bank through a roll-rate loop, sideslip to zero with a washed-out yaw damper, airspeed PI with trim feed-forward" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FixedWingAutopilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="FixedWingAutopilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit s="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <Float64 name="time" valueReference="44" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="nz_kp" valueReference="0" description="Elevator per g of load-factor error" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="10" start="0.1"/>
    <Float64 name="nz_ki" valueReference="1" description="Elevator per g·s of integrated load-factor error" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" max="100" start="0.1"/>
    <Float64 name="pitch_damping" valueReference="2" description="Elevator per rad/s of pitch rate (pitch damper)" causality="parameter" variability="fixed" unit="s" min="0" max="10" start="0.4"/>
    <Float64 name="bank_gain" valueReference="3" description="Roll-rate command per rad of bank error" causality="parameter" variability="fixed" unit="1/s" min="0" max="100" start="3"/>
    <Float64 name="roll_rate_limit" valueReference="4" description="Largest roll-rate command" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" max="20" start="3"/>
    <Float64 name="roll_rate_kp" valueReference="5" description="Aileron per rad/s of roll-rate error (roll damper)" causality="parameter" variability="fixed" unit="s" min="0" max="10" start="0.3"/>
    <Float64 name="beta_kp" valueReference="6" description="Rudder per rad of sideslip" causality="parameter" variability="fixed" unit="1" min="0" max="100" start="1"/>
    <Float64 name="yaw_damping" valueReference="7" description="Rudder per rad/s of washed-out yaw rate (yaw damper)" causality="parameter" variability="fixed" unit="s" min="0" max="10" start="0.5"/>
    <Float64 name="yaw_washout" valueReference="8" description="Time constant of the yaw-rate washout" causality="parameter" variability="fixed" unit="s" min="0.001" max="1000" start="1"/>
    <Float64 name="speed_kp" valueReference="9" description="Throttle per m/s of airspeed error" causality="parameter" variability="fixed" unit="s/m" min="0" max="10" start="0.05"/>
    <Float64 name="speed_ki" valueReference="10" description="Throttle per m of integrated airspeed error" causality="parameter" variability="fixed" unit="1/m" min="0" max="10" start="0.01"/>
    <Float64 name="elevator_limit" valueReference="11" description="Elevator command limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.6" start="0.4363323129985824"/>
    <Float64 name="aileron_limit" valueReference="12" description="Aileron command limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.6" start="0.3752457891787809"/>
    <Float64 name="rudder_limit" valueReference="13" description="Rudder command limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.6" start="0.5235987755982988"/>
    <Float64 name="qbar_ref" valueReference="14" description="Dynamic pressure at which the surface gains are as given (at sea-level density)" causality="parameter" variability="fixed" unit="Pa" min="1" start="8000"/>
    <Float64 name="schedule_exponent" valueReference="15" description="Exponent n of the gain schedule's dynamic pressure: the surface gains times (qbar_ref/qbar)^n (0: none)" causality="parameter" variability="fixed" unit="1" min="0" max="4" start="1"/>
    <Float64 name="rho_ref" valueReference="16" description="Air density at which the surface gains are as given" causality="parameter" variability="fixed" unit="kg/m3" min="0.001" max="10" start="1.225"/>
    <Float64 name="density_exponent" valueReference="17" description="Exponent m of the gain schedule's air density (2 qbar/vt^2): the surface gains also times (rho_ref/rho)^m (0: none)" causality="parameter" variability="fixed" unit="1" min="0" max="4" start="0.5"/>
    <Float64 name="schedule_min" valueReference="18" description="Smallest factor of the gain schedule" causality="parameter" variability="fixed" unit="1" min="0.001" max="1" start="0.25"/>
    <Float64 name="schedule_max" valueReference="19" description="Largest factor of the gain schedule" causality="parameter" variability="fixed" unit="1" min="1" max="1000" start="4"/>
    <Float64 name="nz_cmd" valueReference="20" description="Load-factor command" causality="input" variability="continuous" unit="1" start="1"/>
    <Float64 name="bank_error" valueReference="21" description="Roll still to make (+ right wing down)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="vt_cmd" valueReference="22" description="Airspeed command" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="nz" valueReference="23" description="Normal load factor" causality="input" variability="continuous" unit="1" start="1"/>
    <Float64 name="vt" valueReference="24" description="True airspeed" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="beta" valueReference="25" description="Sideslip angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="p" valueReference="26" description="Roll rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q" valueReference="27" description="Pitch rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r" valueReference="28" description="Yaw rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="trim_throttle" valueReference="29" description="Trim throttle (feed-forward; from the plant's trim output)" causality="input" variability="continuous" unit="1" start="0"/>
    <Float64 name="trim_elevator" valueReference="30" description="Trim elevator (feed-forward; from the plant's trim output)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="qbar" valueReference="31" description="Dynamic pressure (from the plant's air data), the flight condition of the gain schedule" causality="input" variability="continuous" unit="Pa" start="8000"/>
    <Float64 name="throttle_cmd" valueReference="32" description="Throttle command, 0..1" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="elevator_cmd" valueReference="33" description="Elevator command (+ nose down)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="aileron_cmd" valueReference="34" description="Aileron command (+ roll left)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rudder_cmd" valueReference="35" description="Rudder command (+ yaw left)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="roll_rate_cmd" valueReference="36" description="Roll-rate command of the bank loop" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="gain_schedule" valueReference="37" description="The gain schedule's factor on the surface gains at this qbar" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="nz_integral" valueReference="38" description="Integral of the load-factor error times nz_ki (enters the elevator with a minus)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="speed_integral" valueReference="39" description="Integral of the airspeed error times speed_ki (enters the throttle)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="yaw_rate_lowpass" valueReference="40" description="Low-passed yaw rate (time constant yaw_washout); r minus it is the washed-out yaw rate" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(nz_integral)" valueReference="41" description="Rate of nz_integral" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="38"/>
    <Float64 name="der(speed_integral)" valueReference="42" description="Rate of speed_integral" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="39"/>
    <Float64 name="der(yaw_rate_lowpass)" valueReference="43" description="Rate of yaw_rate_lowpass" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="40"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies="22 24 29 39"/>
    <Output valueReference="33" dependencies="20 23 24 27 30 31 38"/>
    <Output valueReference="34" dependencies="21 24 26 31"/>
    <Output valueReference="35" dependencies="24 25 28 31 40"/>
    <Output valueReference="36" dependencies="21"/>
    <Output valueReference="37" dependencies="24 31"/>
    <ContinuousStateDerivative valueReference="41" dependencies="20 23 24 31"/>
    <ContinuousStateDerivative valueReference="42" dependencies="22 24"/>
    <ContinuousStateDerivative valueReference="43" dependencies="28 40"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
  </ModelStructure>
</fmiModelDescription>
