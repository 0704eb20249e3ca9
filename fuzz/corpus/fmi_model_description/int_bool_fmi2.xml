<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="int_bool" guid="{cadmus-test-int-bool-1}" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="int_bool"/>
  <CoSimulation modelIdentifier="int_bool"/>
  <DefaultExperiment startTime="0" stepSize="0.10000000000000001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="n_in" valueReference="1" causality="input" variability="discrete">
      <Integer min="-100" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="enable" valueReference="2" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="offset" valueReference="3" causality="parameter" variability="fixed">
      <Integer min="-1000" max="1000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="n_out" valueReference="4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="active" valueReference="5" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="6" causality="output" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="7" causality="local" variability="continuous">
      <Real derivative="7"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </Outputs>
    <Derivatives>
      <Unknown index="8"/>
    </Derivatives>
  </ModelStructure>
</fmiModelDescription>
