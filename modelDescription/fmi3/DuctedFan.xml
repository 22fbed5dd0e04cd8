<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="DuctedFan" instantiationToken="{3a3f4a30-e582-3984-0cb3-1f607725c6bd}" description="Ducted-fan VTOL plant of Yoshitani et al. (propeller at the top, fixed anti-torque vanes, four control vanes): vane lift and drag, body drag ~ V^1.3, momentum drag, rotor gyroscopics, motor and servo dynamics, ground contact, hover trim at initialization" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="DuctedFan" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="DuctedFan" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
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
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="118" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="air_density" valueReference="0" description="rho: air density (constant)" causality="parameter" variability="fixed" unit="kg/m3" min="0.000001" start="1.225"/>
    <Float64 name="gravity" valueReference="1" description="g: gravity" causality="parameter" variability="fixed" unit="m/s2" min="0" start="9.80665"/>
    <Float64 name="mass" valueReference="2" description="m: mass" causality="parameter" variability="fixed" unit="kg" min="0.001" start="2.5"/>
    <Float64 name="inertia_x" valueReference="3" description="I_x: roll moment of inertia about the c.g." causality="parameter" variability="fixed" unit="kg.m2" min="0.000000001" start="0.0309"/>
    <Float64 name="inertia_y" valueReference="4" description="I_y: pitch moment of inertia about the c.g." causality="parameter" variability="fixed" unit="kg.m2" min="0.000000001" start="0.0309"/>
    <Float64 name="inertia_z" valueReference="5" description="I_z: yaw moment of inertia about the c.g., the rotor's included" causality="parameter" variability="fixed" unit="kg.m2" min="0.000000001" start="0.0185"/>
    <Float64 name="thrust_coefficient" valueReference="6" description="k_T: thrust Th = k_T omega_th^2" causality="parameter" variability="fixed" unit="N.s2/rad2" min="0.000000000001" start="0.000023"/>
    <Float64 name="duct_area" valueReference="7" description="S_d: duct (fan disk) area" causality="parameter" variability="fixed" unit="m2" min="0.000001" start="0.06158"/>
    <Float64 name="duct_exit_area_ratio" valueReference="8" description="sigma: exit-to-fan area ratio; duct velocity v_ad = k_v omega_th with k_v = sqrt(k_T/(rho sigma S_d))" causality="parameter" variability="fixed" unit="1" min="0.001" start="1"/>
    <Float64 name="rotor_inertia" valueReference="9" description="I_th: rotor (propeller and motor bell) inertia about its axis" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.00012"/>
    <Float64 name="rotor_speed_max" valueReference="10" description="Largest rotor speed; rotor_speed_cmd is saturated to 0..rotor_speed_max" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="1400"/>
    <Float64 name="motor_time_constant" valueReference="11" description="Time constant of the first-order rotor speed response" causality="parameter" variability="fixed" unit="s" min="0.0001" start="0.035"/>
    <Float64 name="inlet_z" valueReference="12" description="z_m: z of the duct inlet, where the momentum drag acts (negative: above the c.g.)" causality="parameter" variability="fixed" unit="m" start="-0.0662"/>
    <Float64 name="vane_z" valueReference="13" description="z_v: z of the control vanes' centre of pressure (positive: below the c.g.)" causality="parameter" variability="fixed" unit="m" start="0.179"/>
    <Float64 name="vane_arm" valueReference="14" description="d_v: distance of each control vane's centre of pressure from the duct axis" causality="parameter" variability="fixed" unit="m" min="0" start="0.087"/>
    <Float64 name="drag_z" valueReference="15" description="z_d: z where the side body drag F_dx, F_dy acts" causality="parameter" variability="fixed" unit="m" start="0.0242"/>
    <Float64 name="vane_area" valueReference="16" description="S_v: area of one control vane" causality="parameter" variability="fixed" unit="m2" min="0" start="0.007"/>
    <Float64 name="vane_lift_slope" valueReference="17" description="c_Lvdelta: vane lift F_Lvi = 0.5 rho c_Lvdelta delta_i v_ad^2 S_v" causality="parameter" variability="fixed" unit="1/rad" min="0" start="2.8"/>
    <Float64 name="vane_drag_slope" valueReference="18" description="c_dvdelta: vane drag F_dvi = 0.5 rho (c_dv0 + c_dvdelta |delta_i|) v_ad^2 S_v" causality="parameter" variability="fixed" unit="1/rad" min="0" start="0.52"/>
    <Float64 name="vane_profile_drag" valueReference="19" description="c_dv0: zero-deflection drag coefficient of a vane (not in the paper's formula; about 0.02 would be plausible)" causality="parameter" variability="fixed" unit="1" min="0" start="0"/>
    <Float64 name="vane_limit" valueReference="20" description="Control-vane deflection limit, +-; commands beyond it are saturated" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.4363"/>
    <Float64 name="vane_rate_limit" valueReference="21" description="Control-vane rate limit, +-" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0.000001" start="6.11"/>
    <Float64 name="vane_time_constant" valueReference="22" description="Time constant of the first-order vane servos" causality="parameter" variability="fixed" unit="s" min="0.0001" start="0.03"/>
    <Float64 name="drag_area_x" valueReference="23" description="S_x: body area projected on the yz plane" causality="parameter" variability="fixed" unit="m2" min="0" start="0.075"/>
    <Float64 name="drag_area_y" valueReference="24" description="S_y: body area projected on the zx plane" causality="parameter" variability="fixed" unit="m2" min="0" start="0.075"/>
    <Float64 name="drag_area_z" valueReference="25" description="S_z: body area projected on the xy plane" causality="parameter" variability="fixed" unit="m2" min="0" start="0.0707"/>
    <Float64 name="drag_coefficient_x" valueReference="26" description="c_dx: body drag F_dx = -rho c_dx sign(U) |U|^1.3 S_x, U air-relative [m^0.7 s^-0.7]" causality="parameter" variability="fixed" min="0" start="1.54"/>
    <Float64 name="drag_coefficient_y" valueReference="27" description="c_dy: body drag F_dy = -rho c_dy sign(V) |V|^1.3 S_y [m^0.7 s^-0.7]" causality="parameter" variability="fixed" min="0" start="1.54"/>
    <Float64 name="drag_coefficient_z" valueReference="28" description="c_dz: body drag F_dz = -rho c_dz sign(W) |W|^1.3 S_z [m^0.7 s^-0.7]" causality="parameter" variability="fixed" min="0" start="0.771"/>
    <Boolean name="ground" valueReference="29" description="true: ground contact at the four leg tips; false: no ground" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="ground_height" valueReference="30" description="Altitude of the ground surface (positive up)" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="ground_stiffness" valueReference="31" description="Normal stiffness of each leg" causality="parameter" variability="fixed" unit="N/m" min="0" start="1000"/>
    <Float64 name="ground_damping" valueReference="32" description="Normal damping of each leg per metre of its depth d: normal force d (ground_stiffness + ground_damping d_dot), never pulling" causality="parameter" variability="fixed" unit="N.s/m2" min="0" start="5000"/>
    <Float64 name="ground_friction" valueReference="33" description="Coulomb friction coefficient of the leg tips (regularized: mu N v/sqrt(v^2 + v_s^2))" causality="parameter" variability="fixed" unit="1" min="0" start="0.5"/>
    <Float64 name="ground_slip_velocity" valueReference="34" description="v_s: slip speed of the friction regularization (below it friction is viscous)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0.000001" start="0.05"/>
    <Float64 name="leg_radius" valueReference="35" description="Radius of the four leg tips from the duct axis (at 45, 135, 225, 315 deg azimuth)" causality="parameter" variability="fixed" unit="m" min="0" start="0.16"/>
    <Float64 name="leg_depth" valueReference="36" description="Distance of the leg tips below the c.g." causality="parameter" variability="fixed" unit="m" min="0" start="0.25"/>
    <Float64 name="duct_radius" valueReference="37" description="Outer radius of the duct, where a vehicle that tips over touches the ground: 12 contact points on each of the duct's two edges, with the legs' stiffness, damping and friction" causality="parameter" variability="fixed" unit="m" min="0" start="0.145"/>
    <Float64 name="duct_top" valueReference="38" description="Height of the duct's lip (its top edge) above the c.g." causality="parameter" variability="fixed" unit="m" start="0.106"/>
    <Float64 name="duct_bottom" valueReference="39" description="Depth of the duct's bottom edge (its exit) below the c.g." causality="parameter" variability="fixed" unit="m" start="0.114"/>
    <Int32 name="trim_mode" valueReference="40" description="Initialization: 0 start from the _0 state; 1 hover (level, at rest over the ground, rotor at the hover speed) at pos_n_0, pos_e_0, h_0, psi_0, or at rest on the legs if they reach the ground there" causality="parameter" variability="fixed" min="0" max="1" start="1"/>
    <Float64 name="pos_n_0" valueReference="41" description="Initial position north" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="pos_e_0" valueReference="42" description="Initial position east" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="h_0" valueReference="43" description="Initial altitude of the c.g. (positive up); with trim_mode 1 and the legs at or below the ground, the rest height on the legs is used instead" causality="parameter" variability="fixed" unit="m" start="0"/>
    <Float64 name="phi_0" valueReference="44" description="Initial roll angle (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="theta_0" valueReference="45" description="Initial pitch angle (trim_mode 0)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="psi_0" valueReference="46" description="Initial heading (kept by trim_mode 1)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="u_0" valueReference="47" description="Initial body-x velocity relative to the air (trim_mode 0)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="v_0" valueReference="48" description="Initial body-y velocity relative to the air (trim_mode 0)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="w_0" valueReference="49" description="Initial body-z velocity relative to the air (trim_mode 0)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="p_0" valueReference="50" description="Initial roll rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="q_0" valueReference="51" description="Initial pitch rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="r_0" valueReference="52" description="Initial yaw rate (trim_mode 0)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="rotor_speed_0" valueReference="53" description="Initial rotor speed (trim_mode 0, and trim_mode 1 on the ground); at most rotor_speed_max" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="solver_step" valueReference="54" description="Largest internal RK4 step; each communication step is split into equal steps no longer than this (the ground contact needs about 1 ms)" causality="parameter" variability="fixed" unit="s" min="0.00001" max="0.01" start="0.001"/>
    <Float64 name="vane1_cmd" valueReference="55" description="Command of control vane 1 (at +y, lift +x), saturated by its servo" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="vane2_cmd" valueReference="56" description="Command of control vane 2 (at +x, lift -y), saturated by its servo" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="vane3_cmd" valueReference="57" description="Command of control vane 3 (at -y, lift -x), saturated by its servo" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="vane4_cmd" valueReference="58" description="Command of control vane 4 (at -x, lift +y), saturated by its servo" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="rotor_speed_cmd" valueReference="59" description="Rotor speed command, saturated to 0..rotor_speed_max" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="wind_n" valueReference="60" description="Velocity of the air mass over the ground, north (a wind from the north is negative)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="wind_e" valueReference="61" description="Velocity of the air mass over the ground, east" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="wind_d" valueReference="62" description="Velocity of the air mass over the ground, down" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vt" valueReference="63" description="True airspeed (magnitude of the velocity relative to the air)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="alpha" valueReference="64" description="Angle of attack atan2(w, u) (-90 deg climbing vertically; 0 at zero airspeed)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="beta" valueReference="65" description="Sideslip angle atan2(v, sqrt(u^2 + w^2)) (0 at zero airspeed)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="phi" valueReference="66" description="Roll angle (3-2-1 Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta" valueReference="67" description="Pitch angle (3-2-1 Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="psi" valueReference="68" description="Heading (3-2-1 Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="p" valueReference="69" description="Roll rate, body x" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="q" valueReference="70" description="Pitch rate, body y" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="r" valueReference="71" description="Yaw rate, body z" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pos_n" valueReference="72" description="Position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pos_e" valueReference="73" description="Position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h" valueReference="74" description="Altitude of the c.g. (positive up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vel_n" valueReference="75" description="Ground velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_e" valueReference="76" description="Ground velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_d" valueReference="77" description="Ground velocity down" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="u" valueReference="78" description="Body-x velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="v" valueReference="79" description="Body-y velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="w" valueReference="80" description="Body-z velocity relative to the air" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="ax" valueReference="81" description="Specific force at the c.g., body x (accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ay" valueReference="82" description="Specific force at the c.g., body y (accelerometer)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="az" valueReference="83" description="Specific force at the c.g., body z (accelerometer; -g in steady level flight, in hover and at rest on the ground)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vane1" valueReference="84" description="Deflection of control vane 1" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane2" valueReference="85" description="Deflection of control vane 2" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane3" valueReference="86" description="Deflection of control vane 3" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vane4" valueReference="87" description="Deflection of control vane 4" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="rotor_speed" valueReference="88" description="Rotor speed" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="duct_velocity" valueReference="89" description="Air velocity in the duct, v_ad = k_v rotor_speed" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="thrust" valueReference="90" description="Rotor thrust k_T rotor_speed^2, along body -z" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="ground_force" valueReference="91" description="Total normal force of the ground on the legs and the duct (0 in the air)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="trim_rotor_speed" valueReference="92" description="Hover rotor speed at the initial point (trim_mode 1, also when starting on the ground); with trim_mode 0 the rotor_speed_cmd start value" causality="output" variability="discrete" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="u_ground" valueReference="93" description="Velocity over the ground, body x (continuous state; u is relative to the air)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="v_ground" valueReference="94" description="Velocity over the ground, body y (continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="w_ground" valueReference="95" description="Velocity over the ground, body z (continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="q0" valueReference="96" description="Attitude quaternion body to NED, scalar part (continuous state; unit norm up to the integrator's error, restored by the model)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q1" valueReference="97" description="Attitude quaternion body to NED, x part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q2" valueReference="98" description="Attitude quaternion body to NED, y part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="q3" valueReference="99" description="Attitude quaternion body to NED, z part (continuous state)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="der(pos_n)" valueReference="100" description="Rate of pos_n (ground velocity north)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="72"/>
    <Float64 name="der(pos_e)" valueReference="101" description="Rate of pos_e (ground velocity east)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="73"/>
    <Float64 name="der(h)" valueReference="102" description="Rate of h (climb rate)" causality="local" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h" derivative="74"/>
    <Float64 name="der(u_ground)" valueReference="103" description="Rate of u_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="93"/>
    <Float64 name="der(v_ground)" valueReference="104" description="Rate of v_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="94"/>
    <Float64 name="der(w_ground)" valueReference="105" description="Rate of w_ground" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="95"/>
    <Float64 name="der(q0)" valueReference="106" description="Rate of q0" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="96"/>
    <Float64 name="der(q1)" valueReference="107" description="Rate of q1" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="97"/>
    <Float64 name="der(q2)" valueReference="108" description="Rate of q2" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="98"/>
    <Float64 name="der(q3)" valueReference="109" description="Rate of q3" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="99"/>
    <Float64 name="der(p)" valueReference="110" description="Rate of p (roll acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="69"/>
    <Float64 name="der(q)" valueReference="111" description="Rate of q (pitch acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="70"/>
    <Float64 name="der(r)" valueReference="112" description="Rate of r (yaw acceleration)" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="71"/>
    <Float64 name="der(rotor_speed)" valueReference="113" description="Rate of the rotor speed" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="88"/>
    <Float64 name="der(vane1)" valueReference="114" description="Rate of vane 1" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="84"/>
    <Float64 name="der(vane2)" valueReference="115" description="Rate of vane 2" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="85"/>
    <Float64 name="der(vane3)" valueReference="116" description="Rate of vane 3" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="86"/>
    <Float64 name="der(vane4)" valueReference="117" description="Rate of vane 4" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="87"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="63" dependencies="60 61 62 93 94 95 96 97 98 99"/>
    <Output valueReference="64" dependencies="60 61 62 93 95 96 97 98 99"/>
    <Output valueReference="65" dependencies="60 61 62 93 94 95 96 97 98 99"/>
    <Output valueReference="66" dependencies="96 97 98 99"/>
    <Output valueReference="67" dependencies="96 97 98 99"/>
    <Output valueReference="68" dependencies="96 97 98 99"/>
    <Output valueReference="69" dependencies="69"/>
    <Output valueReference="70" dependencies="70"/>
    <Output valueReference="71" dependencies="71"/>
    <Output valueReference="72" dependencies="72"/>
    <Output valueReference="73" dependencies="73"/>
    <Output valueReference="74" dependencies="74"/>
    <Output valueReference="75" dependencies="93 94 95 96 97 98 99"/>
    <Output valueReference="76" dependencies="93 94 95 96 97 98 99"/>
    <Output valueReference="77" dependencies="93 94 95 96 97 98 99"/>
    <Output valueReference="78" dependencies="60 61 62 93 96 97 98 99"/>
    <Output valueReference="79" dependencies="60 61 62 94 96 97 98 99"/>
    <Output valueReference="80" dependencies="60 61 62 95 96 97 98 99"/>
    <Output valueReference="81" dependencies="60 61 62 69 70 71 74 84 86 88 93 94 95 96 97 98 99"/>
    <Output valueReference="82" dependencies="60 61 62 69 70 71 74 85 87 88 93 94 95 96 97 98 99"/>
    <Output valueReference="83" dependencies="60 61 62 69 70 71 74 84 85 86 87 88 93 94 95 96 97 98 99"/>
    <Output valueReference="84" dependencies="84"/>
    <Output valueReference="85" dependencies="85"/>
    <Output valueReference="86" dependencies="86"/>
    <Output valueReference="87" dependencies="87"/>
    <Output valueReference="88" dependencies="88"/>
    <Output valueReference="89" dependencies="88"/>
    <Output valueReference="90" dependencies="88"/>
    <Output valueReference="91" dependencies="69 70 71 74 93 94 95 96 97 98 99"/>
    <Output valueReference="92" dependencies=""/>
    <ContinuousStateDerivative valueReference="100" dependencies="93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="101" dependencies="93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="102" dependencies="93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="103" dependencies="60 61 62 69 70 71 74 84 86 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="104" dependencies="60 61 62 69 70 71 74 85 87 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="105" dependencies="60 61 62 69 70 71 74 84 85 86 87 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="106" dependencies="69 70 71 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="107" dependencies="69 70 71 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="108" dependencies="69 70 71 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="109" dependencies="69 70 71 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="110" dependencies="60 61 62 69 70 71 74 84 85 86 87 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="111" dependencies="60 61 62 69 70 71 74 84 85 86 87 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="112" dependencies="59 69 70 71 74 84 85 86 87 88 93 94 95 96 97 98 99"/>
    <ContinuousStateDerivative valueReference="113" dependencies="59 88"/>
    <ContinuousStateDerivative valueReference="114" dependencies="55 84"/>
    <ContinuousStateDerivative valueReference="115" dependencies="56 85"/>
    <ContinuousStateDerivative valueReference="116" dependencies="57 86"/>
    <ContinuousStateDerivative valueReference="117" dependencies="58 87"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="70" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="71" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="72" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="73" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="74" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="75" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="76" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="77" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="78" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="79" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="80" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="81" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="82" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="83" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="84" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="85" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="86" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="91" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="92" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="98" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="100" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="101" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="103" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="104" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="105" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="107" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="108" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="109" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="110" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="111" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="112" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="113" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="114" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="115" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="116" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
    <InitialUnknown valueReference="117" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62"/>
  </ModelStructure>
</fmiModelDescription>
