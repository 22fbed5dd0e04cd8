<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="F16" instantiationToken="{35ffa9c7-8dad-41c5-8b15-432637ad06d2}" description="Stevens &amp; Lewis F-16 6-DOF nonlinear plant (NASA TP-1538 data) with servos, engine power lag, standard atmosphere, wind input and trim at initialization" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="F16" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="F16" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="%">
      <BaseUnit factor="0.01"/>
    </Unit>
    <Unit name="%/s">
      <BaseUnit s="-1" factor="0.01"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Float64 name="time" valueReference="98" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="xcg" valueReference="0" description="Centre-of-gravity position, fraction of the mean aerodynamic chord (the book's data: trims at 0.30, 0.35, 0.38)" causality="parameter" variability="fixed" unit="1" min="0.1" max="0.6" start="0.35"/>
    <Int32 name="trim_mode" valueReference="1" description="Initialization: 0 start from the _0 state; 1 wings-level steady flight at trim_gamma; 2 coordinated turn at trim_turn_rate; 3 pull-up at trim_pitch_rate" causality="parameter" variability="fixed" min="0" max="3" start="1"/>
    <Float64 name="trim_gamma" valueReference="2" description="Flight-path angle of the trim (modes 1-3)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="trim_turn_rate" valueReference="3" description="Turn rate (heading rate) of the coordinated-turn trim (mode 2)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="trim_pitch_rate" valueReference="4" description="Pitch rate of the pull-up trim (mode 3)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="vt_0" valueReference="5" description="Initial true airspeed (kept by every trim mode)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="1" max="1000" start="153.0096"/>
    <Float64 name="alpha_0" valueReference="6" description="Initial angle of attack (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="beta_0" valueReference="7" description="Initial sideslip angle (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="phi_0" valueReference="8" description="Initial roll angle (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="theta_0" valueReference="9" description="Initial pitch angle (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="psi_0" valueReference="10" description="Initial heading (kept by every trim mode)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="p_0" valueReference="11" description="Initial roll rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q_0" valueReference="12" description="Initial pitch rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r_0" valueReference="13" description="Initial yaw rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="pos_n_0" valueReference="14" description="Initial position north" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="pos_e_0" valueReference="15" description="Initial position east" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="h_0" valueReference="16" description="Initial altitude above sea level (positive up)" causality="parameter" variability="fixed" unit="m" min="-1000" max="43000" start="0"/>
    <Float64 name="power_0" valueReference="17" description="Initial engine power, percent (trim_mode 0)" causality="parameter" variability="fixed" unit="%" min="0" max="100" start="0"/>
    <Boolean name="actuators" valueReference="18" description="true: first-order servos with position and rate limits; false: the commands are the deflections" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="elevator_bandwidth" valueReference="19" description="Elevator servo reciprocal time constant" causality="parameter" variability="fixed" unit="1/s" min="0.001" start="20.2"/>
    <Float64 name="elevator_limit" valueReference="20" description="Elevator deflection limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.4363323129985824"/>
    <Float64 name="elevator_rate_limit" valueReference="21" description="Elevator rate limit, +-" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0.000001" start="1.0471975511965976"/>
    <Float64 name="aileron_bandwidth" valueReference="22" description="Aileron servo reciprocal time constant" causality="parameter" variability="fixed" unit="1/s" min="0.001" start="20.2"/>
    <Float64 name="aileron_limit" valueReference="23" description="Aileron deflection limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.3752457891787809"/>
    <Float64 name="aileron_rate_limit" valueReference="24" description="Aileron rate limit, +-" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0.000001" start="1.3962634015954636"/>
    <Float64 name="rudder_bandwidth" valueReference="25" description="Rudder servo reciprocal time constant" causality="parameter" variability="fixed" unit="1/s" min="0.001" start="20.2"/>
    <Float64 name="rudder_limit" valueReference="26" description="Rudder deflection limit, +-" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.5235987755982988"/>
    <Float64 name="rudder_rate_limit" valueReference="27" description="Rudder rate limit, +-" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0.000001" start="2.0943951023931953"/>
    <Float64 name="nz_limit_max" valueReference="28" description="Structural limit, largest normal load factor (a warning when the flight goes beyond)" causality="parameter" variability="fixed" unit="1" min="0" max="100" start="9"/>
    <Float64 name="nz_limit_min" valueReference="29" description="Structural limit, smallest (most negative) normal load factor (a warning when the flight goes below)" causality="parameter" variability="fixed" unit="1" min="-100" max="0" start="-3"/>
    <Float64 name="solver_step" valueReference="30" description="Largest internal RK4 step; each communication step is split into equal steps no longer than this" causality="parameter" variability="fixed" unit="s" min="0.00001" max="0.05" start="0.005"/>
    <Float64 name="throttle_cmd" valueReference="31" description="Throttle command, 0..1 (saturated to 0..1); starts at the default trim's, so that unconnected the F-16 flies straight and level: with other parameters connect trim_throttle" causality="input" variability="continuous" unit="1" start="0.13853496381349098"/>
    <Float64 name="elevator_cmd" valueReference="32" description="Elevator command, + nose down (saturated by the servo); starts at the default trim's: with other parameters connect trim_elevator" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="-0.01324320687114805"/>
    <Float64 name="aileron_cmd" valueReference="33" description="Aileron command, + roll left (saturated by the servo); starts at the default trim's: with other parameters connect trim_aileron" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="rudder_cmd" valueReference="34" description="Rudder command, + yaw left (saturated by the servo); starts at the default trim's: with other parameters connect trim_rudder" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="wind_n" valueReference="35" description="Velocity of the air mass over the ground, north (a wind from the north is negative)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="wind_e" valueReference="36" description="Velocity of the air mass over the ground, east" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="wind_d" valueReference="37" description="Velocity of the air mass over the ground, down" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vt" valueReference="38" description="True airspeed (magnitude of the velocity relative to the air)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="alpha" valueReference="39" description="Angle of attack atan2(w, u) (-90 deg climbing vertically; 0 at zero airspeed)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="beta" valueReference="40" description="Sideslip angle atan2(v, sqrt(u^2 + w^2)) (0 at zero airspeed)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="phi" valueReference="41" description="Roll angle (3-2-1 Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta" valueReference="42" description="Pitch angle (3-2-1 Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="psi" valueReference="43" description="Heading (3-2-1 Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="p" valueReference="44" description="Roll rate, body x" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="q" valueReference="45" description="Pitch rate, body y" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="r" valueReference="46" description="Yaw rate, body z" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pos_n" valueReference="47" description="Position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pos_e" valueReference="48" description="Position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h" valueReference="49" description="Altitude of the c.g. (positive up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vel_n" valueReference="50" description="Ground velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_e" valueReference="51" description="Ground velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_d" valueReference="52" description="Ground velocity down" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="u" valueReference="53" description="Body-x velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="v" valueReference="54" description="Body-y velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="w" valueReference="55" description="Body-z velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="ax" valueReference="56" description="Specific force at the c.g., body x (accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ay" valueReference="57" description="Specific force at the c.g., body y (accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="az" valueReference="58" description="Specific force at the c.g., body z (accelerometer; -g in steady level flight, in hover and at rest on the ground)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="mach" valueReference="59" description="Mach number" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="qbar" valueReference="60" description="Dynamic pressure" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="nz" valueReference="61" description="Normal load factor -az/g (1 in level flight)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="power" valueReference="62" description="Engine power, percent (a continuous state, nominal 100 %)" causality="output" variability="continuous" initial="calculated" unit="%" nominal="100"/>
    <Float64 name="thrust" valueReference="63" description="Engine thrust along body x" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="elevator" valueReference="64" description="Elevator deflection" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="aileron" valueReference="65" description="Aileron deflection" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rudder" valueReference="66" description="Rudder deflection" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="trim_throttle" valueReference="67" description="Trim throttle (with trim_mode 0: the throttle_cmd start value); may exceed 1 where the trim needs more than full throttle" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="trim_elevator" valueReference="68" description="Trim elevator (with trim_mode 0: the elevator_cmd start value)" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="trim_aileron" valueReference="69" description="Trim aileron (with trim_mode 0: the aileron_cmd start value)" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="trim_rudder" valueReference="70" description="Trim rudder (with trim_mode 0: the rudder_cmd start value)" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="u_ground" valueReference="71" description="Velocity over the ground, body x (continuous state; u is relative to the air)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="v_ground" valueReference="72" description="Velocity over the ground, body y (continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="w_ground" valueReference="73" description="Velocity over the ground, body z (continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="q0" valueReference="74" description="Attitude quaternion body to NED, scalar part (continuous state; unit norm up to the integrator's error, restored by the model)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q1" valueReference="75" description="Attitude quaternion body to NED, x part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q2" valueReference="76" description="Attitude quaternion body to NED, y part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q3" valueReference="77" description="Attitude quaternion body to NED, z part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="elevator_servo" valueReference="78" description="Elevator servo position (continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="aileron_servo" valueReference="79" description="Aileron servo position (continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rudder_servo" valueReference="80" description="Rudder servo position (continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="der(pos_n)" valueReference="81" description="Rate of pos_n (ground velocity north)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="47"/>
    <Float64 name="der(pos_e)" valueReference="82" description="Rate of pos_e (ground velocity east)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="48"/>
    <Float64 name="der(h)" valueReference="83" description="Rate of h (climb rate)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="49"/>
    <Float64 name="der(u_ground)" valueReference="84" description="Rate of u_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="71"/>
    <Float64 name="der(v_ground)" valueReference="85" description="Rate of v_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="72"/>
    <Float64 name="der(w_ground)" valueReference="86" description="Rate of w_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="73"/>
    <Float64 name="der(q0)" valueReference="87" description="Rate of q0" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="74"/>
    <Float64 name="der(q1)" valueReference="88" description="Rate of q1" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="75"/>
    <Float64 name="der(q2)" valueReference="89" description="Rate of q2" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="76"/>
    <Float64 name="der(q3)" valueReference="90" description="Rate of q3" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="77"/>
    <Float64 name="der(p)" valueReference="91" description="Rate of p (roll acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="44"/>
    <Float64 name="der(q)" valueReference="92" description="Rate of q (pitch acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="45"/>
    <Float64 name="der(r)" valueReference="93" description="Rate of r (yaw acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="46"/>
    <Float64 name="der(power)" valueReference="94" description="Rate of the engine power" causality="local" variability="continuous" initial="calculated" unit="%/s" derivative="62"/>
    <Float64 name="der(elevator_servo)" valueReference="95" description="Rate of the elevator servo" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="78"/>
    <Float64 name="der(aileron_servo)" valueReference="96" description="Rate of the aileron servo" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="79"/>
    <Float64 name="der(rudder_servo)" valueReference="97" description="Rate of the rudder servo" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="80"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="38" dependencies="35 36 37 71 72 73 74 75 76 77"/>
    <Output valueReference="39" dependencies="35 36 37 71 73 74 75 76 77"/>
    <Output valueReference="40" dependencies="35 36 37 71 72 73 74 75 76 77"/>
    <Output valueReference="41" dependencies="74 75 76 77"/>
    <Output valueReference="42" dependencies="74 75 76 77"/>
    <Output valueReference="43" dependencies="74 75 76 77"/>
    <Output valueReference="44" dependencies="44"/>
    <Output valueReference="45" dependencies="45"/>
    <Output valueReference="46" dependencies="46"/>
    <Output valueReference="47" dependencies="47"/>
    <Output valueReference="48" dependencies="48"/>
    <Output valueReference="49" dependencies="49"/>
    <Output valueReference="50" dependencies="71 72 73 74 75 76 77"/>
    <Output valueReference="51" dependencies="71 72 73 74 75 76 77"/>
    <Output valueReference="52" dependencies="71 72 73 74 75 76 77"/>
    <Output valueReference="53" dependencies="35 36 37 71 74 75 76 77"/>
    <Output valueReference="54" dependencies="35 36 37 72 74 75 76 77"/>
    <Output valueReference="55" dependencies="35 36 37 73 74 75 76 77"/>
    <Output valueReference="56" dependencies="35 36 37 45 49 62 71 72 73 74 75 76 77 78"/>
    <Output valueReference="57" dependencies="35 36 37 44 46 49 71 72 73 74 75 76 77 79 80"/>
    <Output valueReference="58" dependencies="35 36 37 45 49 71 72 73 74 75 76 77 78"/>
    <Output valueReference="59" dependencies="35 36 37 49 71 72 73 74 75 76 77"/>
    <Output valueReference="60" dependencies="35 36 37 49 71 72 73 74 75 76 77"/>
    <Output valueReference="61" dependencies="35 36 37 45 49 71 72 73 74 75 76 77 78"/>
    <Output valueReference="62" dependencies="62"/>
    <Output valueReference="63" dependencies="35 36 37 49 62 71 72 73 74 75 76 77"/>
    <Output valueReference="64" dependencies="78"/>
    <Output valueReference="65" dependencies="79"/>
    <Output valueReference="66" dependencies="80"/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <ContinuousStateDerivative valueReference="81" dependencies="71 72 73 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="82" dependencies="71 72 73 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="83" dependencies="71 72 73 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="84" dependencies="32 35 36 37 45 46 49 62 71 72 73 74 75 76 77 78"/>
    <ContinuousStateDerivative valueReference="85" dependencies="33 34 35 36 37 44 46 49 71 72 73 74 75 76 77 79 80"/>
    <ContinuousStateDerivative valueReference="86" dependencies="32 35 36 37 44 45 49 71 72 73 74 75 76 77 78"/>
    <ContinuousStateDerivative valueReference="87" dependencies="44 45 46 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="88" dependencies="44 45 46 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="89" dependencies="44 45 46 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="90" dependencies="44 45 46 74 75 76 77"/>
    <ContinuousStateDerivative valueReference="91" dependencies="33 34 35 36 37 44 45 46 49 71 72 73 74 75 76 77 79 80"/>
    <ContinuousStateDerivative valueReference="92" dependencies="32 35 36 37 44 45 46 49 71 72 73 74 75 76 77 78"/>
    <ContinuousStateDerivative valueReference="93" dependencies="33 34 35 36 37 44 45 46 49 71 72 73 74 75 76 77 79 80"/>
    <ContinuousStateDerivative valueReference="94" dependencies="31 62"/>
    <ContinuousStateDerivative valueReference="95" dependencies="32 78"/>
    <ContinuousStateDerivative valueReference="96" dependencies="33 79"/>
    <ContinuousStateDerivative valueReference="97" dependencies="34 80"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="49" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="50" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="51" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="52" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="53" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="55" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="56" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="70" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="71" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="72" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="73" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="74" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="75" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="76" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="77" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="78" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="79" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="80" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="81" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="82" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="83" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="84" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="85" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="86" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="91" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="92" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
  </ModelStructure>
</fmiModelDescription>
