<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ClusterLpv_PI3" instantiationToken="{35b00ff8-596c-7238-8a0a-7063c82ffcb9}" description="The PI preset's gains on each of the nine three-rover cluster channels (cluster-space PI, three rovers)" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ClusterLpv_PI3" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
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
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Boolean name="strict_scheduling" valueReference="1" description="if true, a measured formation at which the three-rover chart is singular (robot 2 or 3 on robot 1, or robot 1 on the centroid: the collinear triangle with robot 1 midway) makes fmi3DoStep return fmi3Error; if false (default) the PI applies J^-1 of the last regular formation it measured, out_of_design is raised and one warning is logged per excursion" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="out_of_design_status" valueReference="2" description="what a step returns when out_of_design becomes true (the event is always logged as a warning): 0 (default) OK, for masters that stop on any other status (OMSimulator); 1 Warning; 2 Discard (the step is not taken; for masters that want to stop there)" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="x0" valueReference="3" description="initial integrator states int e of the 9 three-rover cluster channels (0 = at rest)" causality="parameter" variability="fixed" initial="exact" start="0 0 0 0 0 0 0 0 0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="c_ref.xc" valueReference="4" description="reference of cluster variable xc" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="c_ref.yc" valueReference="5" description="reference of cluster variable yc" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="c_ref.theta_c" valueReference="6" description="reference of cluster variable theta_c" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c_ref.p" valueReference="7" description="reference of cluster variable p" causality="input" variability="continuous" unit="m" start="2"/>
    <Float64 name="c_ref.q" valueReference="8" description="reference of cluster variable q" causality="input" variability="continuous" unit="m" start="2"/>
    <Float64 name="c_ref.beta" valueReference="9" description="reference of cluster variable beta" causality="input" variability="continuous" unit="rad" start="1.0471975511965976"/>
    <Float64 name="c_ref.phi1" valueReference="10" description="reference of cluster variable phi1" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c_ref.phi2" valueReference="11" description="reference of cluster variable phi2" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c_ref.phi3" valueReference="12" description="reference of cluster variable phi3" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c.xc" valueReference="13" description="measured cluster variable xc (the plant's c.xc)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="c.yc" valueReference="14" description="measured cluster variable yc (the plant's c.yc)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="c.theta_c" valueReference="15" description="measured cluster variable theta_c (the plant's c.theta_c)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c.p" valueReference="16" description="measured cluster variable p (the plant's c.p)" causality="input" variability="continuous" unit="m" start="2"/>
    <Float64 name="c.q" valueReference="17" description="measured cluster variable q (the plant's c.q)" causality="input" variability="continuous" unit="m" start="2"/>
    <Float64 name="c.beta" valueReference="18" description="measured cluster variable beta (the plant's c.beta)" causality="input" variability="continuous" unit="rad" start="1.0471975511965976"/>
    <Float64 name="c.phi1" valueReference="19" description="measured cluster variable phi1 (the plant's c.phi1)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c.phi2" valueReference="20" description="measured cluster variable phi2 (the plant's c.phi2)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="c.phi3" valueReference="21" description="measured cluster variable phi3 (the plant's c.phi3)" causality="input" variability="continuous" unit="rad" start="0"/>
    <Float64 name="v_cmd.x1" valueReference="22" description="robot-space velocity command x1 (to the plant's v_cmd.x1)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.y1" valueReference="23" description="robot-space velocity command y1 (to the plant's v_cmd.y1)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.theta1" valueReference="24" description="robot-space velocity command theta1 (to the plant's v_cmd.theta1)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd.x2" valueReference="25" description="robot-space velocity command x2 (to the plant's v_cmd.x2)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.y2" valueReference="26" description="robot-space velocity command y2 (to the plant's v_cmd.y2)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.theta2" valueReference="27" description="robot-space velocity command theta2 (to the plant's v_cmd.theta2)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd.x3" valueReference="28" description="robot-space velocity command x3 (to the plant's v_cmd.x3)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.y3" valueReference="29" description="robot-space velocity command y3 (to the plant's v_cmd.y3)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd.theta3" valueReference="30" description="robot-space velocity command theta3 (to the plant's v_cmd.theta3)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd_cluster.xc" valueReference="31" description="cluster-space control action J v_cmd = Kp e + Ki q, channel xc" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd_cluster.yc" valueReference="32" description="cluster-space control action J v_cmd = Kp e + Ki q, channel yc" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd_cluster.theta_c" valueReference="33" description="cluster-space control action J v_cmd = Kp e + Ki q, channel theta_c" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd_cluster.p" valueReference="34" description="cluster-space control action J v_cmd = Kp e + Ki q, channel p" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd_cluster.q" valueReference="35" description="cluster-space control action J v_cmd = Kp e + Ki q, channel q" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v_cmd_cluster.beta" valueReference="36" description="cluster-space control action J v_cmd = Kp e + Ki q, channel beta" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd_cluster.phi1" valueReference="37" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi1" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd_cluster.phi2" valueReference="38" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi2" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v_cmd_cluster.phi3" valueReference="39" description="cluster-space control action J v_cmd = Kp e + Ki q, channel phi3" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="e.xc" valueReference="40" description="tracking error c_ref.xc - c.xc" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="e.yc" valueReference="41" description="tracking error c_ref.yc - c.yc" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="e.theta_c" valueReference="42" description="tracking error c_ref.theta_c - c.theta_c, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e.p" valueReference="43" description="tracking error c_ref.p - c.p" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="e.q" valueReference="44" description="tracking error c_ref.q - c.q" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="e.beta" valueReference="45" description="tracking error c_ref.beta - c.beta, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e.phi1" valueReference="46" description="tracking error c_ref.phi1 - c.phi1, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e.phi2" valueReference="47" description="tracking error c_ref.phi2 - c.phi2, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="e.phi3" valueReference="48" description="tracking error c_ref.phi3 - c.phi3, wrapped to (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Boolean name="out_of_design" valueReference="49" description="true while the measured formation is a singular configuration of the three-rover chart (J^-1 undefined); the PI has no design range beyond that" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="22" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="23" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="24" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="25" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="26" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="27" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="28" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="29" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="30" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="31" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="32" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="33" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="34" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="35" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="36" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="37" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="38" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="39" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <Output valueReference="40" dependencies="4 13"/>
    <Output valueReference="41" dependencies="5 14"/>
    <Output valueReference="42" dependencies="6 15"/>
    <Output valueReference="43" dependencies="7 16"/>
    <Output valueReference="44" dependencies="8 17"/>
    <Output valueReference="45" dependencies="9 18"/>
    <Output valueReference="46" dependencies="10 19"/>
    <Output valueReference="47" dependencies="11 20"/>
    <Output valueReference="48" dependencies="12 21"/>
    <Output valueReference="49" dependencies="16 17 18"/>
    <InitialUnknown valueReference="22" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="23" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="24" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="25" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="26" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="27" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="28" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="29" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="30" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="31" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="32" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="33" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="34" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="35" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="36" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="37" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="38" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="39" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    <InitialUnknown valueReference="40" dependencies="4 13"/>
    <InitialUnknown valueReference="41" dependencies="5 14"/>
    <InitialUnknown valueReference="42" dependencies="6 15"/>
    <InitialUnknown valueReference="43" dependencies="7 16"/>
    <InitialUnknown valueReference="44" dependencies="8 17"/>
    <InitialUnknown valueReference="45" dependencies="9 18"/>
    <InitialUnknown valueReference="46" dependencies="10 19"/>
    <InitialUnknown valueReference="47" dependencies="11 20"/>
    <InitialUnknown valueReference="48" dependencies="12 21"/>
    <InitialUnknown valueReference="49" dependencies="16 17 18"/>
  </ModelStructure>
</fmiModelDescription>
