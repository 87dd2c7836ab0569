<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ClusterLpv_PI3" guid="{35b00ff8-596c-7238-8a0a-7063c82ffcb9}" description="The PI preset's gains on each of the nine three-rover cluster channels (cluster-space PI, three rovers)" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ClusterLpv_PI3" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="strict_scheduling" valueReference="0" description="if true, a measured formation at which the three-rover chart is singular (robot 2 or 3 on robot 1, or robot 1 on the centroid: the collinear triangle with robot 1 midway) makes fmi2DoStep return fmi2Error; if false (default) the PI applies J^-1 of the last regular formation it measured, out_of_design is raised and one warning is logged per excursion" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="out_of_design_status" valueReference="0" description="what a step returns when out_of_design becomes true (the event is always logged as a warning): 0 (default) OK, for masters that stop on any other status (OMSimulator); 1 Warning; 2 Discard (the step is not taken; for masters that want to stop there)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[1]" valueReference="0" description="initial integrator state 1: int e of cluster channel xc (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[2]" valueReference="1" description="initial integrator state 2: int e of cluster channel yc (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[3]" valueReference="2" description="initial integrator state 3: int e of cluster channel theta_c (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[4]" valueReference="3" description="initial integrator state 4: int e of cluster channel p (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[5]" valueReference="4" description="initial integrator state 5: int e of cluster channel q (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[6]" valueReference="5" description="initial integrator state 6: int e of cluster channel beta (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[7]" valueReference="6" description="initial integrator state 7: int e of cluster channel phi1 (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[8]" valueReference="7" description="initial integrator state 8: int e of cluster channel phi2 (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[9]" valueReference="8" description="initial integrator state 9: int e of cluster channel phi3 (0 = at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc" valueReference="9" description="reference of cluster variable xc" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc" valueReference="10" description="reference of cluster variable yc" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c" valueReference="11" description="reference of cluster variable theta_c" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.p" valueReference="12" description="reference of cluster variable p" causality="input" variability="continuous">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.q" valueReference="13" description="reference of cluster variable q" causality="input" variability="continuous">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.beta" valueReference="14" description="reference of cluster variable beta" causality="input" variability="continuous">
      <Real unit="rad" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi1" valueReference="15" description="reference of cluster variable phi1" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi2" valueReference="16" description="reference of cluster variable phi2" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi3" valueReference="17" description="reference of cluster variable phi3" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.xc" valueReference="18" description="measured cluster variable xc (the plant's c.xc)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.yc" valueReference="19" description="measured cluster variable yc (the plant's c.yc)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.theta_c" valueReference="20" description="measured cluster variable theta_c (the plant's c.theta_c)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.p" valueReference="21" description="measured cluster variable p (the plant's c.p)" causality="input" variability="continuous">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c.q" valueReference="22" description="measured cluster variable q (the plant's c.q)" causality="input" variability="continuous">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c.beta" valueReference="23" description="measured cluster variable beta (the plant's c.beta)" causality="input" variability="continuous">
      <Real unit="rad" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi1" valueReference="24" description="measured cluster variable phi1 (the plant's c.phi1)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi2" valueReference="25" description="measured cluster variable phi2 (the plant's c.phi2)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi3" valueReference="26" description="measured cluster variable phi3 (the plant's c.phi3)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x1" valueReference="27" description="robot-space velocity command x1 (to the plant's v_cmd.x1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y1" valueReference="28" description="robot-space velocity command y1 (to the plant's v_cmd.y1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta1" valueReference="29" description="robot-space velocity command theta1 (to the plant's v_cmd.theta1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x2" valueReference="30" description="robot-space velocity command x2 (to the plant's v_cmd.x2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y2" valueReference="31" description="robot-space velocity command y2 (to the plant's v_cmd.y2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta2" valueReference="32" description="robot-space velocity command theta2 (to the plant's v_cmd.theta2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x3" valueReference="33" description="robot-space velocity command x3 (to the plant's v_cmd.x3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y3" valueReference="34" description="robot-space velocity command y3 (to the plant's v_cmd.y3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta3" valueReference="35" description="robot-space velocity command theta3 (to the plant's v_cmd.theta3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.xc" valueReference="36" description="cluster-space control action J v_cmd = Kp e + Ki q, channel xc" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.yc" valueReference="37" description="cluster-space control action J v_cmd = Kp e + Ki q, channel yc" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.theta_c" valueReference="38" description="cluster-space control action J v_cmd = Kp e + Ki q, channel theta_c" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.p" valueReference="39" description="cluster-space control action J v_cmd = Kp e + Ki q, channel p" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.q" valueReference="40" description="cluster-space control action J v_cmd = Kp e + Ki q, channel q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.beta" valueReference="41" description="cluster-space control action J v_cmd = Kp e + Ki q, channel beta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.phi1" valueReference="42" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.phi2" valueReference="43" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd_cluster.phi3" valueReference="44" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="e.xc" valueReference="45" description="tracking error c_ref.xc - c.xc" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e.yc" valueReference="46" description="tracking error c_ref.yc - c.yc" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e.theta_c" valueReference="47" description="tracking error c_ref.theta_c - c.theta_c, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e.p" valueReference="48" description="tracking error c_ref.p - c.p" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e.q" valueReference="49" description="tracking error c_ref.q - c.q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e.beta" valueReference="50" description="tracking error c_ref.beta - c.beta, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e.phi1" valueReference="51" description="tracking error c_ref.phi1 - c.phi1, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e.phi2" valueReference="52" description="tracking error c_ref.phi2 - c.phi2, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="e.phi3" valueReference="53" description="tracking error c_ref.phi3 - c.phi3, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="out_of_design" valueReference="1" description="true while the measured formation is a singular configuration of the three-rover chart (J^-1 undefined); the PI has no design range beyond that" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="31" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="32" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="33" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="34" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="35" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="36" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="37" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="38" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="39" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="40" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="41" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="42" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="45" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="46" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="47" dependencies="12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="48" dependencies="12 21"/>
      <Unknown index="49" dependencies="13 22"/>
      <Unknown index="50" dependencies="14 23"/>
      <Unknown index="51" dependencies="15 24"/>
      <Unknown index="52" dependencies="16 25"/>
      <Unknown index="53" dependencies="17 26"/>
      <Unknown index="54" dependencies="18 27"/>
      <Unknown index="55" dependencies="19 28"/>
      <Unknown index="56" dependencies="20 29"/>
      <Unknown index="57" dependencies="24 25 26"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="31" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="32" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="33" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="34" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="35" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="36" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="37" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="38" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="39" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="40" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="41" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="42" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="45" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="46" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="47" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="48" dependencies="12 21"/>
      <Unknown index="49" dependencies="13 22"/>
      <Unknown index="50" dependencies="14 23"/>
      <Unknown index="51" dependencies="15 24"/>
      <Unknown index="52" dependencies="16 25"/>
      <Unknown index="53" dependencies="17 26"/>
      <Unknown index="54" dependencies="18 27"/>
      <Unknown index="55" dependencies="19 28"/>
      <Unknown index="56" dependencies="20 29"/>
      <Unknown index="57" dependencies="24 25 26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
