<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="linear" instantiationToken="{cadmus-test-linear-1}">
  <ModelExchange modelIdentifier="linear"/>
  <CoSimulation modelIdentifier="linear"/>
  <DefaultExperiment startTime="0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="x" valueReference="1" causality="output" variability="continuous" initial="exact" unit="m" start="1"/>
    <Float64 name="v" valueReference="2" causality="local" variability="continuous" initial="exact" unit="m/s" start="0"/>
    <Float64 name="der(x)" valueReference="3" causality="local" variability="continuous" unit="m/s" derivative="1"/>
    <Float64 name="der(v)" valueReference="4" causality="local" variability="continuous" unit="m/s2" derivative="2"/>
    <Float64 name="k" valueReference="5" causality="parameter" variability="fixed" unit="1/s2" min="0.01" max="100" start="4"/>
    <Float64 name="u" valueReference="6" causality="input" variability="continuous" unit="m/s2" min="-10" max="10" start="0"/>
    <Float64 name="fail_at" valueReference="7" causality="parameter" variability="tunable" unit="s" start="1.0000000000000001e+300"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="15"/>
    <ContinuousStateDerivative valueReference="3"/>
    <ContinuousStateDerivative valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
