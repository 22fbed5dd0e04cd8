<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Sensors" instantiationToken="{202cfc81-1215-561c-1ca7-edceb764c45b}" description="Sensor dynamics for the signals flight controllers use: first-order lag, sample-and-hold, bias and seeded white noise per channel" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="Sensors" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Sensors" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="135" description="Simulation time" causality="independent" variability="continuous"/>
    <Int32 name="seed" valueReference="0" description="Seed of the noise: the same seed gives the same noise; give each Sensors instance its own seed for independent noise" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="sample_period" valueReference="1" description="Sample-and-hold period, measured from the start time (0: a sample at every communication point)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="vt_true" valueReference="2" description="True airspeed, true value (connect from the plant's vt)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="alpha_true" valueReference="3" description="Angle of attack, true value (connect from the plant's alpha)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta_true" valueReference="4" description="Sideslip angle, true value (connect from the plant's beta)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="phi_true" valueReference="5" description="Roll angle, in (-pi, pi], true value (connect from the plant's phi)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_true" valueReference="6" description="Pitch angle, true value (connect from the plant's theta)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi_true" valueReference="7" description="Heading, in (-pi, pi], true value (connect from the plant's psi)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="p_true" valueReference="8" description="Roll rate, body x, true value (connect from the plant's p)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q_true" valueReference="9" description="Pitch rate, body y, true value (connect from the plant's q)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r_true" valueReference="10" description="Yaw rate, body z, true value (connect from the plant's r)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="pos_n_true" valueReference="11" description="Position north, true value (connect from the plant's pos_n)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pos_e_true" valueReference="12" description="Position east, true value (connect from the plant's pos_e)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="h_true" valueReference="13" description="Altitude (positive up), true value (connect from the plant's h)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="vel_n_true" valueReference="14" description="Ground velocity north, true value (connect from the plant's vel_n)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_e_true" valueReference="15" description="Ground velocity east, true value (connect from the plant's vel_e)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_d_true" valueReference="16" description="Ground velocity down, true value (connect from the plant's vel_d)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="ax_true" valueReference="17" description="Specific force, body x (accelerometer), true value (connect from the plant's ax)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="ay_true" valueReference="18" description="Specific force, body y (accelerometer), true value (connect from the plant's ay)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="az_true" valueReference="19" description="Specific force, body z (accelerometer), true value (connect from the plant's az)" causality="input" variability="continuous" unit="m/s2" start="0"/>
    <Float64 name="nz_true" valueReference="20" description="Normal load factor, true value (connect from the plant's nz)" causality="input" variability="continuous" unit="1" start="0"/>
    <Float64 name="vt" valueReference="21" description="True airspeed, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="alpha" valueReference="22" description="Angle of attack, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="beta" valueReference="23" description="Sideslip angle, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="phi" valueReference="24" description="Roll angle, in (-pi, pi], measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta" valueReference="25" description="Pitch angle, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="psi" valueReference="26" description="Heading, in (-pi, pi], measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="p" valueReference="27" description="Roll rate, body x, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="q" valueReference="28" description="Pitch rate, body y, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="r" valueReference="29" description="Yaw rate, body z, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pos_n" valueReference="30" description="Position north, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pos_e" valueReference="31" description="Position east, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h" valueReference="32" description="Altitude (positive up), measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vel_n" valueReference="33" description="Ground velocity north, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_e" valueReference="34" description="Ground velocity east, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_d" valueReference="35" description="Ground velocity down, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="ax" valueReference="36" description="Specific force, body x (accelerometer), measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ay" valueReference="37" description="Specific force, body y (accelerometer), measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="az" valueReference="38" description="Specific force, body z (accelerometer), measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="nz" valueReference="39" description="Normal load factor, measured (lagged, sampled, biased, noisy)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vt_lag" valueReference="40" description="Time constant of the first-order lag of vt (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="alpha_lag" valueReference="41" description="Time constant of the first-order lag of alpha (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="beta_lag" valueReference="42" description="Time constant of the first-order lag of beta (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="phi_lag" valueReference="43" description="Time constant of the first-order lag of phi (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="theta_lag" valueReference="44" description="Time constant of the first-order lag of theta (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="psi_lag" valueReference="45" description="Time constant of the first-order lag of psi (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="p_lag" valueReference="46" description="Time constant of the first-order lag of p (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="q_lag" valueReference="47" description="Time constant of the first-order lag of q (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="r_lag" valueReference="48" description="Time constant of the first-order lag of r (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="pos_n_lag" valueReference="49" description="Time constant of the first-order lag of pos_n (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="pos_e_lag" valueReference="50" description="Time constant of the first-order lag of pos_e (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="h_lag" valueReference="51" description="Time constant of the first-order lag of h (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="vel_n_lag" valueReference="52" description="Time constant of the first-order lag of vel_n (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="vel_e_lag" valueReference="53" description="Time constant of the first-order lag of vel_e (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="vel_d_lag" valueReference="54" description="Time constant of the first-order lag of vel_d (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="ax_lag" valueReference="55" description="Time constant of the first-order lag of ax (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="ay_lag" valueReference="56" description="Time constant of the first-order lag of ay (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="az_lag" valueReference="57" description="Time constant of the first-order lag of az (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="nz_lag" valueReference="58" description="Time constant of the first-order lag of nz (0: none)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="vt_bias" valueReference="59" description="Constant bias added to vt" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="alpha_bias" valueReference="60" description="Constant bias added to alpha" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta_bias" valueReference="61" description="Constant bias added to beta" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="phi_bias" valueReference="62" description="Constant bias added to phi" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_bias" valueReference="63" description="Constant bias added to theta" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi_bias" valueReference="64" description="Constant bias added to psi" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="p_bias" valueReference="65" description="Constant bias added to p" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q_bias" valueReference="66" description="Constant bias added to q" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r_bias" valueReference="67" description="Constant bias added to r" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="pos_n_bias" valueReference="68" description="Constant bias added to pos_n" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="pos_e_bias" valueReference="69" description="Constant bias added to pos_e" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="h_bias" valueReference="70" description="Constant bias added to h" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="vel_n_bias" valueReference="71" description="Constant bias added to vel_n" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_e_bias" valueReference="72" description="Constant bias added to vel_e" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_d_bias" valueReference="73" description="Constant bias added to vel_d" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="ax_bias" valueReference="74" description="Constant bias added to ax" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="ay_bias" valueReference="75" description="Constant bias added to ay" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="az_bias" valueReference="76" description="Constant bias added to az" causality="parameter" variability="fixed" unit="m/s2" start="0"/>
    <Float64 name="nz_bias" valueReference="77" description="Constant bias added to nz" causality="parameter" variability="fixed" unit="1" start="0"/>
    <Float64 name="vt_noise" valueReference="78" description="Standard deviation of the white noise added to each sample of vt (0: none)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="alpha_noise" valueReference="79" description="Standard deviation of the white noise added to each sample of alpha (0: none)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" start="0"/>
    <Float64 name="beta_noise" valueReference="80" description="Standard deviation of the white noise added to each sample of beta (0: none)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" start="0"/>
    <Float64 name="phi_noise" valueReference="81" description="Standard deviation of the white noise added to each sample of phi (0: none)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" start="0"/>
    <Float64 name="theta_noise" valueReference="82" description="Standard deviation of the white noise added to each sample of theta (0: none)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" start="0"/>
    <Float64 name="psi_noise" valueReference="83" description="Standard deviation of the white noise added to each sample of psi (0: none)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" start="0"/>
    <Float64 name="p_noise" valueReference="84" description="Standard deviation of the white noise added to each sample of p (0: none)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="q_noise" valueReference="85" description="Standard deviation of the white noise added to each sample of q (0: none)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="r_noise" valueReference="86" description="Standard deviation of the white noise added to each sample of r (0: none)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="pos_n_noise" valueReference="87" description="Standard deviation of the white noise added to each sample of pos_n (0: none)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Float64 name="pos_e_noise" valueReference="88" description="Standard deviation of the white noise added to each sample of pos_e (0: none)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Float64 name="h_noise" valueReference="89" description="Standard deviation of the white noise added to each sample of h (0: none)" causality="parameter" variability="fixed" unit="m" min="0" start="0"/>
    <Float64 name="vel_n_noise" valueReference="90" description="Standard deviation of the white noise added to each sample of vel_n (0: none)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="vel_e_noise" valueReference="91" description="Standard deviation of the white noise added to each sample of vel_e (0: none)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="vel_d_noise" valueReference="92" description="Standard deviation of the white noise added to each sample of vel_d (0: none)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="ax_noise" valueReference="93" description="Standard deviation of the white noise added to each sample of ax (0: none)" causality="parameter" variability="fixed" unit="m/s2" min="0" start="0"/>
    <Float64 name="ay_noise" valueReference="94" description="Standard deviation of the white noise added to each sample of ay (0: none)" causality="parameter" variability="fixed" unit="m/s2" min="0" start="0"/>
    <Float64 name="az_noise" valueReference="95" description="Standard deviation of the white noise added to each sample of az (0: none)" causality="parameter" variability="fixed" unit="m/s2" min="0" start="0"/>
    <Float64 name="nz_noise" valueReference="96" description="Standard deviation of the white noise added to each sample of nz (0: none)" causality="parameter" variability="fixed" unit="1" min="0" start="0"/>
    <Float64 name="vt_lagged" valueReference="97" description="True airspeed through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="alpha_lagged" valueReference="98" description="Angle of attack through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="beta_lagged" valueReference="99" description="Sideslip angle through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="phi_lagged" valueReference="100" description="Roll angle, in (-pi, pi] through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_lagged" valueReference="101" description="Pitch angle through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="psi_lagged" valueReference="102" description="Heading, in (-pi, pi] through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="p_lagged" valueReference="103" description="Roll rate, body x through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="q_lagged" valueReference="104" description="Pitch rate, body y through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="r_lagged" valueReference="105" description="Yaw rate, body z through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pos_n_lagged" valueReference="106" description="Position north through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pos_e_lagged" valueReference="107" description="Position east through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h_lagged" valueReference="108" description="Altitude (positive up) through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vel_n_lagged" valueReference="109" description="Ground velocity north through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_e_lagged" valueReference="110" description="Ground velocity east through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_d_lagged" valueReference="111" description="Ground velocity down through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="ax_lagged" valueReference="112" description="Specific force, body x (accelerometer) through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ay_lagged" valueReference="113" description="Specific force, body y (accelerometer) through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="az_lagged" valueReference="114" description="Specific force, body z (accelerometer) through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="nz_lagged" valueReference="115" description="Normal load factor through its lag (Model Exchange's continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="der(vt_lagged)" valueReference="116" description="Rate of vt_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="97"/>
    <Float64 name="der(alpha_lagged)" valueReference="117" description="Rate of alpha_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="98"/>
    <Float64 name="der(beta_lagged)" valueReference="118" description="Rate of beta_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="99"/>
    <Float64 name="der(phi_lagged)" valueReference="119" description="Rate of phi_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="100"/>
    <Float64 name="der(theta_lagged)" valueReference="120" description="Rate of theta_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="101"/>
    <Float64 name="der(psi_lagged)" valueReference="121" description="Rate of psi_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="102"/>
    <Float64 name="der(p_lagged)" valueReference="122" description="Rate of p_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="103"/>
    <Float64 name="der(q_lagged)" valueReference="123" description="Rate of q_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="104"/>
    <Float64 name="der(r_lagged)" valueReference="124" description="Rate of r_lagged" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="105"/>
    <Float64 name="der(pos_n_lagged)" valueReference="125" description="Rate of pos_n_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="106"/>
    <Float64 name="der(pos_e_lagged)" valueReference="126" description="Rate of pos_e_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="107"/>
    <Float64 name="der(h_lagged)" valueReference="127" description="Rate of h_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="108"/>
    <Float64 name="der(vel_n_lagged)" valueReference="128" description="Rate of vel_n_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="109"/>
    <Float64 name="der(vel_e_lagged)" valueReference="129" description="Rate of vel_e_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="110"/>
    <Float64 name="der(vel_d_lagged)" valueReference="130" description="Rate of vel_d_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="111"/>
    <Float64 name="der(ax_lagged)" valueReference="131" description="Rate of ax_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s3" derivative="112"/>
    <Float64 name="der(ay_lagged)" valueReference="132" description="Rate of ay_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s3" derivative="113"/>
    <Float64 name="der(az_lagged)" valueReference="133" description="Rate of az_lagged" causality="local" variability="continuous" initial="calculated" unit="m/s3" derivative="114"/>
    <Float64 name="der(nz_lagged)" valueReference="134" description="Rate of nz_lagged" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="115"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21" dependencies="2 97"/>
    <Output valueReference="22" dependencies="3 98"/>
    <Output valueReference="23" dependencies="4 99"/>
    <Output valueReference="24" dependencies="5 100"/>
    <Output valueReference="25" dependencies="6 101"/>
    <Output valueReference="26" dependencies="7 102"/>
    <Output valueReference="27" dependencies="8 103"/>
    <Output valueReference="28" dependencies="9 104"/>
    <Output valueReference="29" dependencies="10 105"/>
    <Output valueReference="30" dependencies="11 106"/>
    <Output valueReference="31" dependencies="12 107"/>
    <Output valueReference="32" dependencies="13 108"/>
    <Output valueReference="33" dependencies="14 109"/>
    <Output valueReference="34" dependencies="15 110"/>
    <Output valueReference="35" dependencies="16 111"/>
    <Output valueReference="36" dependencies="17 112"/>
    <Output valueReference="37" dependencies="18 113"/>
    <Output valueReference="38" dependencies="19 114"/>
    <Output valueReference="39" dependencies="20 115"/>
    <ContinuousStateDerivative valueReference="116" dependencies="2 97"/>
    <ContinuousStateDerivative valueReference="117" dependencies="3 98"/>
    <ContinuousStateDerivative valueReference="118" dependencies="4 99"/>
    <ContinuousStateDerivative valueReference="119" dependencies="5 100"/>
    <ContinuousStateDerivative valueReference="120" dependencies="6 101"/>
    <ContinuousStateDerivative valueReference="121" dependencies="7 102"/>
    <ContinuousStateDerivative valueReference="122" dependencies="8 103"/>
    <ContinuousStateDerivative valueReference="123" dependencies="9 104"/>
    <ContinuousStateDerivative valueReference="124" dependencies="10 105"/>
    <ContinuousStateDerivative valueReference="125" dependencies="11 106"/>
    <ContinuousStateDerivative valueReference="126" dependencies="12 107"/>
    <ContinuousStateDerivative valueReference="127" dependencies="13 108"/>
    <ContinuousStateDerivative valueReference="128" dependencies="14 109"/>
    <ContinuousStateDerivative valueReference="129" dependencies="15 110"/>
    <ContinuousStateDerivative valueReference="130" dependencies="16 111"/>
    <ContinuousStateDerivative valueReference="131" dependencies="17 112"/>
    <ContinuousStateDerivative valueReference="132" dependencies="18 113"/>
    <ContinuousStateDerivative valueReference="133" dependencies="19 114"/>
    <ContinuousStateDerivative valueReference="134" dependencies="20 115"/>
    <InitialUnknown valueReference="21" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="23" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="98" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="100" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="101" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="103" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="104" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="105" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="107" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="108" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="109" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="110" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="111" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="112" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="113" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="114" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="115" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="116" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="117" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="118" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="119" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="120" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="121" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="122" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="123" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="124" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="125" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="126" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="127" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="128" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="129" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="130" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="131" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="132" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="133" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
    <InitialUnknown valueReference="134" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96"/>
  </ModelStructure>
</fmiModelDescription>
