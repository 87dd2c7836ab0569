<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoRoverPlant" guid="{ca1419e4-740c-d66a-c6ac-388df6ceecb1}" description="Two planar rovers (rigid bodies, A_i = diag(m_i, m_i, I_i)) with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TwoRoverPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: recoverable problems, e.g. a scheduling value outside the design box"/>
    <Category name="logStatusError" description="Errors: a call refused, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance cannot go on"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="25" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="m1" valueReference="0" description="mass of rover 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="m2" valueReference="1" description="mass of rover 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="I1" valueReference="2" description="yaw inertia of rover 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I2" valueReference="3" description="yaw inertia of rover 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="4" description="viscous friction on translation (both rovers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b_theta" valueReference="5" description="viscous friction on rotation (both rovers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="K" valueReference="6" description="inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="friction_compensation" valueReference="0" description="the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c0.xc" valueReference="7" description="initial cluster centre x = (x1 + x2)/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.yc" valueReference="8" description="initial cluster centre y = (y1 + y2)/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.theta_c" valueReference="9" description="initial cluster heading atan2(y1 - y2, x1 - x2), in (-pi, pi]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.d" valueReference="10" description="initial HALF the rover-to-rover distance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.000000001" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi1" valueReference="11" description="initial rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi2" valueReference="12" description="initial rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x1" valueReference="13" description="commanded velocity: rover 1 x position rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y1" valueReference="14" description="commanded velocity: rover 1 y position rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta1" valueReference="15" description="commanded velocity: rover 1 heading rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x2" valueReference="16" description="commanded velocity: rover 2 x position rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y2" valueReference="17" description="commanded velocity: rover 2 y position rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta2" valueReference="18" description="commanded velocity: rover 2 heading rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r.x1" valueReference="19" description="rover 1 x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y1" valueReference="20" description="rover 1 y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta1" valueReference="21" description="rover 1 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r.x2" valueReference="22" description="rover 2 x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y2" valueReference="23" description="rover 2 y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta2" valueReference="24" description="rover 2 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="v.x1" valueReference="25" description="rover 1 x position rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y1" valueReference="26" description="rover 1 y position rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta1" valueReference="27" description="rover 1 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.x2" valueReference="28" description="rover 2 x position rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y2" valueReference="29" description="rover 2 y position rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta2" valueReference="30" description="rover 2 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="c.xc" valueReference="31" description="cluster centre x = (x1 + x2)/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.yc" valueReference="32" description="cluster centre y = (y1 + y2)/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.theta_c" valueReference="33" description="cluster heading atan2(y1 - y2, x1 - x2), in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.d" valueReference="34" description="HALF the rover-to-rover distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi1" valueReference="35" description="rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi2" valueReference="36" description="rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21" dependencies="9 10 11 12 13 14"/>
      <Unknown index="22" dependencies="9 10 11 12 13 14"/>
      <Unknown index="23" dependencies="9 10 11 12 13 14"/>
      <Unknown index="24" dependencies="9 10 11 12 13 14"/>
      <Unknown index="25" dependencies="9 10 11 12 13 14"/>
      <Unknown index="26" dependencies="9 10 11 12 13 14"/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="9 10 11 12 13 14"/>
      <Unknown index="34" dependencies="9 10 11 12 13 14"/>
      <Unknown index="35" dependencies="9 10 11 12 13 14"/>
      <Unknown index="36" dependencies="9 10 11 12 13 14"/>
      <Unknown index="37" dependencies="9 10 11 12 13 14"/>
      <Unknown index="38" dependencies="9 10 11 12 13 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
