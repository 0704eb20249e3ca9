<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="first_order" instantiationToken="{cadmus-test-first-order-1}">
  <CoSimulation modelIdentifier="first_order"/>
  <DefaultExperiment startTime="0" stepSize="0.050000000000000003"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="y" valueReference="1" causality="output" variability="continuous" unit="V"/>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" unit="V" min="-100" max="100" start="0"/>
    <Float64 name="tau" valueReference="3" causality="parameter" variability="tunable" unit="s" min="0.001" max="100" start="0.5"/>
    <Int32 name="steps" valueReference="4" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
