<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Gain3" instantiationToken="{gain3-1}"
    description="y = k u in each step (python/tests/fmi3_gain/Gain3.c)">
  <CoSimulation modelIdentifier="Gain3" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="u" valueReference="1" causality="input" variability="continuous" start="0"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="tunable" start="1"/>
    <Float64 name="y" valueReference="3" causality="output" variability="discrete"/>
    <Int32 name="steps" valueReference="4" causality="output" variability="discrete"/>
    <Boolean name="on" valueReference="5" causality="input" variability="discrete" start="true"/>
    <Boolean name="stepping" valueReference="6" causality="output" variability="discrete"/>
    <Float64 name="stop_time" valueReference="7" causality="parameter" variability="tunable" start="1e9"/>
    <String name="note" valueReference="8" causality="parameter" variability="tunable"><Start value=""/></String>
    <Float32 name="x32" valueReference="9" causality="parameter" variability="fixed" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
