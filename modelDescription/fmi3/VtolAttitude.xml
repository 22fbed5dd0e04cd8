<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VtolAttitude" instantiationToken="{0c62e8e0-141a-8a05-4ac4-96066e20c89c}" description="Ducted-fan VTOL attitude and altitude controller (PID): angle errors through body-rate loops to elevator, aileron and rudder equivalents, mixed into four vane commands (eqs. 23-24, pitch and roll first); altitude through climb rate to the rotor speed around hover" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="VtolAttitude" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="VtolAttitude" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="s2">
      <BaseUnit s="2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit rad="1" s="1" m="-1"/>
      <DisplayUnit name="deg.s/m" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, trim results, resets"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error: wrong calls, bad values, failed steps"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal: internal errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="70" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="roll_gain" valueReference="0" description="Roll-rate command (Euler rate) per rad of roll error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="6"/>
    <Float64 name="pitch_gain" valueReference="1" description="Pitch-rate command (Euler rate) per rad of pitch error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="6"/>
    <Float64 name="yaw_gain" valueReference="2" description="Yaw-rate command (Euler rate) per rad of heading error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="4"/>
    <Float64 name="tilt_rate_limit" valueReference="3" description="Largest roll- and pitch-rate command" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" max="100" start="3"/>
    <Float64 name="yaw_rate_limit" valueReference="4" description="Largest yaw-rate command" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" max="100" start="1.5"/>
    <Float64 name="roll_rate_gain" valueReference="5" description="Aileron-equivalent per rad/s of roll-rate error (roll damper)" causality="parameter" variability="fixed" unit="s" min="0" max="100" start="0.4"/>
    <Float64 name="pitch_rate_gain" valueReference="6" description="Elevator-equivalent per rad/s of pitch-rate error (pitch damper)" causality="parameter" variability="fixed" unit="s" min="0" max="100" start="0.4"/>
    <Float64 name="yaw_rate_gain" valueReference="7" description="Rudder-equivalent per rad/s of yaw-rate error (yaw damper)" causality="parameter" variability="fixed" unit="s" min="0" max="100" start="0.2"/>
    <Float64 name="roll_integral_gain" valueReference="8" description="Aileron-equivalent per rad s of integrated roll error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="1"/>
    <Float64 name="pitch_integral_gain" valueReference="9" description="Elevator-equivalent per rad s of integrated pitch error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="1"/>
    <Float64 name="yaw_integral_gain" valueReference="10" description="Rudder-equivalent per rad s of integrated heading error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="0.5"/>
    <Float64 name="attitude_integral_limit" valueReference="11" description="Largest deflection each attitude integrator may hold" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.3490658503988659"/>
    <Float64 name="momentum_drag_compensation" valueReference="12" description="Elevator-equivalent per m/s of body-x airspeed, minus aileron-equivalent per m/s of body-y airspeed, cancelling the inlet momentum drag's moment; 0.065 for the default DuctedFan in hover, 0: off" causality="parameter" variability="fixed" unit="rad.s/m" displayUnit="deg.s/m" min="0" max="10" start="0.065"/>
    <Float64 name="gyro_decoupling" valueReference="13" description="Elevator-equivalent per rad/s of roll rate, minus aileron-equivalent per rad/s of pitch rate, cancelling the rotor's gyroscopic couple (I_th omega_th over the vane pair's moment per rad); 0.089 for the default DuctedFan in hover, 0: off" causality="parameter" variability="fixed" unit="s" min="0" max="10" start="0.089"/>
    <Float64 name="spin_up_compensation" valueReference="14" description="Minus rudder-equivalent per rad/s2 of rotor acceleration, cancelling the spin-up's reaction torque (I_th over the four vanes' yaw moment per rad); 8.9e-5 for the default DuctedFan in hover, 0: off" causality="parameter" variability="fixed" unit="s2" min="0" max="1" start="0.000089"/>
    <Float64 name="motor_time_constant" valueReference="15" description="Time constant of the first-order motor model that estimates the rotor acceleration (the plant's motor_time_constant)" causality="parameter" variability="fixed" unit="s" min="0.0001" max="10" start="0.035"/>
    <Float64 name="altitude_gain" valueReference="16" description="Climb-rate command per m of altitude error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="1.5"/>
    <Float64 name="climb_rate_max" valueReference="17" description="Largest climb-rate command" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="3"/>
    <Float64 name="descent_rate_max" valueReference="18" description="Largest descent-rate command (positive)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="2"/>
    <Float64 name="climb_rate_gain" valueReference="19" description="Vertical acceleration command per m/s of climb-rate error" causality="parameter" variability="fixed" unit="1/s" min="0" max="1000" start="3"/>
    <Float64 name="altitude_integral_gain" valueReference="20" description="Vertical acceleration per m s of integrated altitude error" causality="parameter" variability="fixed" unit="1/s3" min="0" max="1000" start="0.5"/>
    <Float64 name="altitude_integral_limit" valueReference="21" description="Largest vertical acceleration the altitude integrator may hold" causality="parameter" variability="fixed" unit="m/s2" min="0" start="3"/>
    <Float64 name="vertical_accel_limit" valueReference="22" description="Largest vertical acceleration command, +- (at -g and below the rotor command is zero)" causality="parameter" variability="fixed" unit="m/s2" min="0" max="1000" start="10"/>
    <Float64 name="vane_limit" valueReference="23" description="Control-vane command limit, +-: the mixing keeps every vane within it, pitch and roll first" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.4363323129985824"/>
    <Float64 name="rotor_speed_min" valueReference="24" description="Smallest rotor speed command" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="rotor_speed_max" valueReference="25" description="Largest rotor speed command (the plant's rotor_speed_max)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="1400"/>
    <Float64 name="rotor_acceleration_limit" valueReference="26" description="Largest rate of change of the rotor speed command: the spin-up's reaction torque yaws the body" causality="parameter" variability="fixed" unit="rad/s2" displayUnit="deg/s2" min="0.000001" start="2000"/>
    <Float64 name="thrust_tilt_limit" valueReference="27" description="Tilt up to which the rotor speed is raised by 1/sqrt(cos phi cos theta) to hold altitude" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.4835298641951802" start="0.7853981633974483"/>
    <Float64 name="gravity" valueReference="28" description="Gravity, for the thrust feed-forward" causality="parameter" variability="fixed" unit="m/s2" min="0.001" max="100" start="9.80665"/>
    <Float64 name="phi_cmd" valueReference="29" description="Roll command (+ right side down)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_cmd" valueReference="30" description="Pitch command (+ nose up; a ducted fan pitched nose up moves backwards)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi_cmd" valueReference="31" description="Heading command (the error is taken the short way round)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="h_cmd" valueReference="32" description="Altitude command (positive up)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="climb_rate_cmd" valueReference="33" description="Climb rate of the altitude command (feed-forward; 0 if not connected)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="phi" valueReference="34" description="Roll angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta" valueReference="35" description="Pitch angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi" valueReference="36" description="Heading" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="p" valueReference="37" description="Roll rate, body x" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q" valueReference="38" description="Pitch rate, body y" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r" valueReference="39" description="Yaw rate, body z" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="h" valueReference="40" description="Altitude (positive up)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="vel_d" valueReference="41" description="Ground velocity down" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vt" valueReference="42" description="Airspeed (for the momentum-drag feed-forward; 0 if not connected: none)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="alpha" valueReference="43" description="Angle of attack atan2(w, u)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta" valueReference="44" description="Sideslip angle" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="trim_rotor_speed" valueReference="45" description="Rotor speed that hovers (feed-forward; connect the plant's trim_rotor_speed); must be positive" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="1032"/>
    <Boolean name="landed" valueReference="46" description="On the ground after a landing (connect the guidance's landed): the rotor command goes down to rotor_speed_min at the rate limit and the integrators are cleared" causality="input" variability="discrete" start="false"/>
    <Float64 name="rotor_speed" valueReference="47" description="Rotor speed at the start (connect the plant's rotor_speed): the rotor command's rate limit starts from it" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="vane1_cmd" valueReference="48" description="Command of control vane 1: rudder - elevator" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane2_cmd" valueReference="49" description="Command of control vane 2: rudder - aileron" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane3_cmd" valueReference="50" description="Command of control vane 3: rudder + elevator" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane4_cmd" valueReference="51" description="Command of control vane 4: rudder + aileron" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rotor_speed_cmd" valueReference="52" description="Rotor speed command" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="elevator_cmd" valueReference="53" description="Elevator-equivalent command delta_e as mixed (+ nose down)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="aileron_cmd" valueReference="54" description="Aileron-equivalent command delta_a as mixed (+ roll left)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rudder_cmd" valueReference="55" description="Rudder-equivalent command delta_r as mixed (+ yaw left)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="roll_rate_cmd" valueReference="56" description="Body roll-rate command P of the angle loops" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pitch_rate_cmd" valueReference="57" description="Body pitch-rate command Q of the angle loops" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="yaw_rate_cmd" valueReference="58" description="Body yaw-rate command R of the angle loops" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="vertical_accel_cmd" valueReference="59" description="Vertical acceleration command (up) of the altitude loop" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="roll_integral" valueReference="60" description="Integral of the roll error times roll_integral_gain (enters the aileron-equivalent with a minus)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch_integral" valueReference="61" description="Integral of the pitch error times pitch_integral_gain (enters the elevator-equivalent with a minus)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw_integral" valueReference="62" description="Integral of the heading error times yaw_integral_gain (enters the rudder-equivalent with a minus)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="altitude_integral" valueReference="63" description="Integral of the altitude error times altitude_integral_gain (enters the vertical acceleration command)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="rotor_speed_estimate" valueReference="64" description="The motor model's rotor speed (first-order lag of motor_time_constant behind the rotor command)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(roll_integral)" valueReference="65" description="Rate of roll_integral" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="60"/>
    <Float64 name="der(pitch_integral)" valueReference="66" description="Rate of pitch_integral" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="61"/>
    <Float64 name="der(yaw_integral)" valueReference="67" description="Rate of yaw_integral" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="62"/>
    <Float64 name="der(altitude_integral)" valueReference="68" description="Rate of altitude_integral" causality="local" variability="continuous" initial="calculated" unit="m/s3" derivative="63"/>
    <Float64 name="der(rotor_speed_estimate)" valueReference="69" description="Rate of rotor_speed_estimate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="64"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="48" dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 61 62 63 64"/>
    <Output valueReference="49" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 60 61 62 63 64"/>
    <Output valueReference="50" dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 61 62 63 64"/>
    <Output valueReference="51" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 60 61 62 63 64"/>
    <Output valueReference="52" dependencies="32 33 34 35 40 41 45 63"/>
    <Output valueReference="53" dependencies="30 31 34 35 36 37 38 42 43 44 61"/>
    <Output valueReference="54" dependencies="29 31 34 35 36 37 38 42 44 60"/>
    <Output valueReference="55" dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 61 62 63 64"/>
    <Output valueReference="56" dependencies="29 31 34 35 36"/>
    <Output valueReference="57" dependencies="30 31 34 35 36"/>
    <Output valueReference="58" dependencies="30 31 34 35 36"/>
    <Output valueReference="59" dependencies="32 33 40 41 63"/>
    <ContinuousStateDerivative valueReference="65" dependencies="29 34"/>
    <ContinuousStateDerivative valueReference="66" dependencies="30 35"/>
    <ContinuousStateDerivative valueReference="67" dependencies="31 36"/>
    <ContinuousStateDerivative valueReference="68" dependencies="32 40"/>
    <ContinuousStateDerivative valueReference="69" dependencies="32 33 34 35 40 41 45 63 64"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="50" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="51" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="52" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="53" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="55" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="56" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
  </ModelStructure>
</fmiModelDescription>
