<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="first_order" guid="{cadmus-test-first-order-1}" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="first_order"/>
  <DefaultExperiment startTime="0" stepSize="0.050000000000000003"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau" valueReference="3" causality="parameter" variability="tunable">
      <Real unit="s" min="0.001" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="5"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
