<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VtolGuidance" instantiationToken="{0baf747e-e5dc-1c87-8b78-9e94fadfeb1c}" description="Ducted-fan VTOL flight-path and velocity controller: flies a mission (takeoff, waypoints at a speed, hover, yaw, land, open attitude schedules) known beforehand, commanding pitch, roll, yaw and altitude" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="VtolGuidance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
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
    <Float64 name="time" valueReference="49" description="Simulation time" causality="independent" variability="continuous"/>
    <String name="mission" valueReference="0" description="The mission as text (takeoff, goto, hover, yaw, land, attitude and speed items; see the documentation). Empty: the file mission_file, else the FMU's resources/scenario.mission, else the paper's attitude scenario" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="mission_file" valueReference="1" description="A file holding the mission as text, read when mission is empty: an absolute path, or a name in the FMU's resources folder" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="speed" valueReference="2" description="Horizontal speed of a goto that gives none (and of no speed item before it); also the speed limit of position holds" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0.001" start="2"/>
    <Float64 name="climb_rate" valueReference="3" description="Vertical speed of altitude changes and of a takeoff that gives no rate; a landing's descent down to flare_height" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0.001" start="1"/>
    <Float64 name="vertical_accel" valueReference="4" description="Largest rate of change of the altitude profile's climb rate, and its braking" causality="parameter" variability="fixed" unit="m/s2" min="0.001" start="1"/>
    <Float64 name="vertical_gain" valueReference="5" description="Climb rate of the altitude profile per m still to go, near its end" causality="parameter" variability="fixed" unit="1/s" min="0.001" max="100" start="2"/>
    <Float64 name="land_rate" valueReference="6" description="Descent rate of a landing below flare_height when land gives no rate" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0.001" start="0.3"/>
    <Float64 name="flare_height" valueReference="7" description="Height above the altitude at initialization (the ground, when starting on it) below which a landing descends at its land rate" causality="parameter" variability="fixed" unit="m" min="0" start="1"/>
    <Float64 name="yaw_rate" valueReference="8" description="Rate at which the heading command turns to a new heading" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="0.000001" start="0.5235987755982988"/>
    <Float64 name="position_gain" valueReference="9" description="Velocity command per m of position error (along and across the leg)" causality="parameter" variability="fixed" unit="1/s" min="0" max="100" start="0.8"/>
    <Float64 name="max_accel" valueReference="10" description="Largest rate of change of the velocity command, and the braking of the approach to a waypoint" causality="parameter" variability="fixed" unit="m/s2" min="0.001" start="1.5"/>
    <Float64 name="velocity_smoothing" valueReference="11" description="Time constant with which the velocity command follows the position loop (0: at once); keeps position noise out of the acceleration feed-forward" causality="parameter" variability="fixed" unit="s" min="0" max="60" start="0.3"/>
    <Float64 name="velocity_gain" valueReference="12" description="Horizontal acceleration command per m/s of velocity error" causality="parameter" variability="fixed" unit="1/s" min="0" max="100" start="2"/>
    <Float64 name="velocity_integral_gain" valueReference="13" description="Horizontal acceleration per m of integrated velocity error (takes out wind and drag)" causality="parameter" variability="fixed" unit="1/s2" min="0" max="100" start="0.5"/>
    <Float64 name="velocity_integral_limit" valueReference="14" description="Largest acceleration the velocity integrator may hold" causality="parameter" variability="fixed" unit="m/s2" min="0" start="4"/>
    <Float64 name="drag_feedforward" valueReference="15" description="Horizontal acceleration feed-forward per m/s of velocity command (the momentum drag's m_dot/m, about 0.54 1/s in hover)" causality="parameter" variability="fixed" unit="1/s" min="0" max="100" start="0.5"/>
    <Float64 name="max_tilt" valueReference="16" description="Largest tilt the acceleration command may ask for" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="1.3962634015954636" start="0.5235987755982988"/>
    <Float64 name="arrival_radius" valueReference="17" description="A goto is done within this horizontal distance of its waypoint ..." causality="parameter" variability="fixed" unit="m" min="0" start="0.3"/>
    <Float64 name="arrival_height" valueReference="18" description="... within this distance of its altitude (also a takeoff) ..." causality="parameter" variability="fixed" unit="m" min="0" start="0.3"/>
    <Float64 name="arrival_speed" valueReference="19" description="... and below this ground speed" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0.3"/>
    <Float64 name="arrival_timeout" valueReference="20" description="A goto that has lasted this long beyond the time its leg takes at its speed is done within twice arrival_radius at any speed (in turbulence the vehicle may never be within the radius and the speed at once; the next item holds the waypoint on)" causality="parameter" variability="fixed" unit="s" min="0" start="3"/>
    <Float64 name="yaw_tolerance" valueReference="21" description="A yaw item is done within this heading error" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0" max="3.141592653589793" start="0.03490658503988659"/>
    <Float64 name="liftoff_height" valueReference="22" description="A takeoff commands no tilt until this far above where it began (the legs are on the ground)" causality="parameter" variability="fixed" unit="m" min="0" start="0.1"/>
    <Float64 name="touchdown_height" valueReference="23" description="Touchdown: the altitude is less than this above the altitude at initialization (the ground the flight started from, on which the legs stand at that altitude) ..." causality="parameter" variability="fixed" unit="m" min="0" start="0.15"/>
    <Float64 name="touchdown_margin" valueReference="24" description="... or, elsewhere, stays this far above the descending altitude command (more than a gust that stalls the descent in the air leaves) ..." causality="parameter" variability="fixed" unit="m" min="0" start="0.3"/>
    <Float64 name="touchdown_speed" valueReference="25" description="... with a vertical speed below this (the legs' bounce and the sensor's noise stay below it) ..." causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0.15"/>
    <Float64 name="touchdown_time" valueReference="26" description="... for this long; a land followed by more items ends this long after the touchdown" causality="parameter" variability="fixed" unit="s" min="0" start="0.05"/>
    <Float64 name="landed_depth" valueReference="27" description="Landed, the altitude command is this far below the vehicle, so the altitude controller takes the rotor down" causality="parameter" variability="fixed" unit="m" min="0" start="5"/>
    <Float64 name="gravity" valueReference="28" description="Gravity, for the tilt that gives an acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0.001" max="100" start="9.80665"/>
    <Float64 name="pos_n" valueReference="29" description="Position north" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pos_e" valueReference="30" description="Position east" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="h" valueReference="31" description="Altitude (positive up)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="vel_n" valueReference="32" description="Ground velocity north" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_e" valueReference="33" description="Ground velocity east" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="vel_d" valueReference="34" description="Ground velocity down" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="psi" valueReference="35" description="Heading" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="phi_cmd" valueReference="36" description="Roll command (+ right side down: moves right)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="theta_cmd" valueReference="37" description="Pitch command (+ nose up: moves backwards)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="psi_cmd" valueReference="38" description="Heading command, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="h_cmd" valueReference="39" description="Altitude command (positive up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="climb_rate_cmd" valueReference="40" description="Climb rate of the altitude command (feed-forward for the altitude controller)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Int32 name="phase" valueReference="41" description="Mission item being flown: 1 for the first, ...; the number of items + 1 once the mission is complete (then the position is held)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="landed" valueReference="42" description="true after a landing's touchdown, until the next item (connect to the attitude controller's landed: it takes the rotor down); false otherwise" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target_n" valueReference="43" description="Position being flown to or held, north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target_e" valueReference="44" description="Position being flown to or held, east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target_h" valueReference="45" description="Altitude the altitude command moves to" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="distance_to_target" valueReference="46" description="Horizontal distance to the target position" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vel_n_cmd" valueReference="47" description="Ground velocity command, north (0 in attitude items and on the ground)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="vel_e_cmd" valueReference="48" description="Ground velocity command, east" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="47" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
    <InitialUnknown valueReference="48" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35"/>
  </ModelStructure>
</fmiModelDescription>
