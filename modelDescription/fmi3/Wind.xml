<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Wind" instantiationToken="{676787e6-2803-7406-d90e-317eadddb30b}" description="Wind for the plants' wind inputs (NED velocity of the air mass): a constant mean wind, a step wind, a 1-cosine gust and MIL-F-8785C Dryden turbulence" version="0.2.0" generationTool="flightfmu 0.2.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Wind" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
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
    <Float64 name="time" valueReference="23" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="mean_speed" valueReference="0" description="Constant wind speed" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="mean_from" valueReference="1" description="Direction the constant wind blows from (0 north, pi/2 east)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="step_time" valueReference="2" description="Time of the step wind: on from this time" causality="parameter" variability="fixed" unit="s" start="0"/>
    <Float64 name="step_speed" valueReference="3" description="Speed of the step wind (0: no step)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="step_from" valueReference="4" description="Direction the step wind blows from (0 north, pi/2 east)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="gust_start" valueReference="5" description="Start time of the 1-cosine gust" causality="parameter" variability="fixed" unit="s" start="0"/>
    <Float64 name="gust_length" valueReference="6" description="Duration of the 1-cosine gust (0: no gust)" causality="parameter" variability="fixed" unit="s" min="0" start="0"/>
    <Float64 name="gust_amplitude" valueReference="7" description="Horizontal peak speed of the gust, reached at mid-gust" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="gust_from" valueReference="8" description="Direction the horizontal gust blows from (0 north, pi/2 east)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="gust_down" valueReference="9" description="Vertical peak speed of the gust, positive down (a downdraft)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="wind_n" valueReference="10" description="Velocity of the air mass over the ground, north (a wind from the north is negative)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="wind_e" valueReference="11" description="Velocity of the air mass over the ground, east (a wind from the east is negative)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="wind_d" valueReference="12" description="Velocity of the air mass over the ground, down" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="turbulence_w20" valueReference="13" description="Wind speed at 20 ft (6.1 m) that sets the turbulence's intensity: low altitude sigma_w = 0.1 turbulence_w20; above 2000 ft the intensity of MIL-F-8785C Fig. 7 for it (light 15 kt = 7.7 m/s, moderate 15.4, severe 23.2); 0: no turbulence" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Int32 name="turbulence_seed" valueReference="14" description="Seed of the turbulence's white noise: the same seed gives the same gusts" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="turbulence_sigma_high" valueReference="15" description="Intensity of every gust component above 2000 ft, in place of the one turbulence_w20 gives (0: from turbulence_w20)" causality="parameter" variability="fixed" unit="m/s" displayUnit="km/h" min="0" start="0"/>
    <Float64 name="turbulence_sample_period" valueReference="16" description="Sample period of the turbulence filters, on a grid from the start time of its own (the gusts are held between samples)" causality="parameter" variability="fixed" unit="s" min="0.0001" start="0.01"/>
    <Float64 name="airspeed" valueReference="17" description="True airspeed of the vehicle, the speed it flies through the frozen turbulence at (at least turbulence_w20 is used)" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" start="0"/>
    <Float64 name="altitude" valueReference="18" description="Altitude above the ground (the turbulence model's below 3 m, 10 ft, is the one at 3 m)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="heading" valueReference="19" description="Heading of the vehicle (0 north, pi/2 east): the direction of gust_u" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="gust_u" valueReference="20" description="Gust velocity of the air along the heading (longitudinal)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="gust_v" valueReference="21" description="Gust velocity of the air to the right of the heading (lateral)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="gust_w" valueReference="22" description="Gust velocity of the air down (vertical, positive down)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="11" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
