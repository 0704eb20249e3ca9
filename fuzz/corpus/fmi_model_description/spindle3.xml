<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="spindle_ode" description="Spindle drive, RK4 ODE form with the envelope-A motor" instantiationToken="{cadmus-plant-spindle_ode-spindle_ode-74e730315272b2a4}" generationTool="Cadmus" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="spindle_ode"/>
  <CoSimulation modelIdentifier="spindle_ode" fixedInternalStepSize="0.001"/>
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
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="theta" valueReference="1" causality="local" variability="discrete" description="spindle angle" initial="exact" unit="rad" start="0"/>
    <Float64 name="omega" valueReference="2" causality="local" variability="discrete" description="spindle speed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="torque_command" valueReference="3" causality="input" variability="continuous" description="T*, from the controller" unit="N m" min="-35" max="35" start="0"/>
    <Float64 name="load_torque" valueReference="4" causality="input" variability="continuous" description="cutting torque T_d on the spindle" unit="N m" start="0"/>
    <Float64 name="J" valueReference="5" causality="local" variability="constant" description="equivalent inertia J_eq" initial="exact" unit="kg m^2" start="0.070000000000000007"/>
    <Float64 name="b" valueReference="6" causality="local" variability="constant" description="equivalent viscous friction b_eq" initial="exact" unit="N m s/rad" start="0.0080000000000000002"/>
    <Float64 name="motor_torque" valueReference="7" causality="local" variability="discrete" description="T_m, held over the step" initial="exact" unit="N m" start="0"/>
    <Float64 name="speed_rpm" valueReference="8" causality="output" variability="discrete" initial="exact" unit="rpm" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8"/>
  </ModelStructure>
</fmiModelDescription>
