<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="spindle_ode" description="Spindle drive, RK4 ODE form with the envelope-A motor" guid="{cadmus-plant-spindle_ode-spindle_ode-74e730315272b2a4}" generationTool="Cadmus" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="spindle_ode"/>
  <CoSimulation modelIdentifier="spindle_ode"/>
  <UnitDefinitions>
    <Unit name="N m"/>
    <Unit name="N m s/rad"/>
    <Unit name="kg m^2"/>
    <Unit name="rad"/>
    <Unit name="rad/s"/>
    <Unit name="rpm"/>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="1" causality="local" variability="discrete" description="spindle angle" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="2" causality="local" variability="discrete" description="spindle speed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_command" valueReference="3" causality="input" variability="continuous" description="T*, from the controller">
      <Real unit="N m" min="-35" max="35" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_torque" valueReference="4" causality="input" variability="continuous" description="cutting torque T_d on the spindle">
      <Real unit="N m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="5" causality="local" variability="constant" description="equivalent inertia J_eq" initial="exact">
      <Real unit="kg m^2" start="0.070000000000000007"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="6" causality="local" variability="constant" description="equivalent viscous friction b_eq" initial="exact">
      <Real unit="N m s/rad" start="0.0080000000000000002"/>
    </ScalarVariable>
    <ScalarVariable name="motor_torque" valueReference="7" causality="local" variability="discrete" description="T_m, held over the step" initial="exact">
      <Real unit="N m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_rpm" valueReference="8" causality="output" variability="discrete" initial="exact">
      <Real unit="rpm" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
