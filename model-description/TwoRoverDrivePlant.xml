<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoRoverDrivePlant" guid="{7e638e01-a5d8-3e58-7c9a-2738198e2d41}" description="Two planar rovers, holonomic (rigid bodies, A_i = diag(m_i, m_i, I_i)) or differential-drive (steered by a control point ahead of the axle), with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables of the two-rover cluster" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TwoRoverDrivePlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <ScalarVariable name="c0.xc" valueReference="7" description="initial cluster centre x = (x1 + x2)/2, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.yc" valueReference="8" description="initial cluster centre y = (y1 + y2)/2, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.theta_c" valueReference="9" description="initial cluster heading atan2(y1 - y2, x1 - x2), within one turn either way (|theta_c| &lt;= 2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.d" valueReference="10" description="initial HALF the rover-to-rover distance, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.000000001" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi1" valueReference="11" description="initial rover 1 heading relative to the cluster, theta1 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi2" valueReference="12" description="initial rover 2 heading relative to the cluster, theta2 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop_nominal" valueReference="1" description="if true, the inner loop is tuned for the nominal body m1_nom, m2_nom, I1_nom, I2_nom, b_nom, b_theta_nom instead of the true one (false: the paper's law, which knows m, I and b)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="m1_nom" valueReference="13" description="mass of rover 1 the inner loop is tuned for (the true one is m1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="m2_nom" valueReference="14" description="mass of rover 2 the inner loop is tuned for (the true one is m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="I1_nom" valueReference="15" description="yaw inertia of rover 1 the inner loop is tuned for (the true one is I1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I2_nom" valueReference="16" description="yaw inertia of rover 2 the inner loop is tuned for (the true one is I2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="b_nom" valueReference="17" description="translational friction the inner loop compensates (the true one is b)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b_theta_nom" valueReference="18" description="rotational friction the inner loop compensates (the true one is b_theta)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_max_translation" valueReference="19" description="limit of the commanded x and y velocities of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_max_rotation" valueReference="20" description="limit of the commanded heading rate of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_max_translation" valueReference="21" description="limit of the x and y accelerations of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_max_rotation" valueReference="22" description="limit of the angular acceleration of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_position" valueReference="23" description="standard deviation of the Gaussian noise on each measured position x, y (r.* and c.*; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_heading" valueReference="24" description="standard deviation of the Gaussian noise on each measured heading (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="0" description="seed of the measurement noise: the same seed gives the same noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="delay_steps" valueReference="1" description="the measured outputs (r.*, v.*, c.*) are those of this many communication steps ago (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="differential_drive" valueReference="2" description="if true, every rover is differential-drive (a unicycle): the point control_point_offset ahead of its axle is commanded (v_cmd.x_i, v_cmd.y_i; r.x_i, r.y_i are its position) and the heading follows, theta_i' = (-sin theta_i vx_i + cos theta_i vy_i)/control_point_offset (v_cmd.theta_i unused, no rotation limit); false: holonomic rovers, the paper's plant" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="control_point_offset" valueReference="25" description="differential drive: distance l &gt; 0 of the commanded point ahead of the axle centre (unused by holonomic rovers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x1" valueReference="26" description="commanded velocity: rover 1 x position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y1" valueReference="27" description="commanded velocity: rover 1 y position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta1" valueReference="28" description="commanded velocity: rover 1 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x2" valueReference="29" description="commanded velocity: rover 2 x position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y2" valueReference="30" description="commanded velocity: rover 2 y position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta2" valueReference="31" description="commanded velocity: rover 2 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r.x1" valueReference="32" description="rover 1 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y1" valueReference="33" description="rover 1 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta1" valueReference="34" description="rover 1 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r.x2" valueReference="35" description="rover 2 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y2" valueReference="36" description="rover 2 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta2" valueReference="37" description="rover 2 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="v.x1" valueReference="38" description="rover 1 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y1" valueReference="39" description="rover 1 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta1" valueReference="40" description="rover 1 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.x2" valueReference="41" description="rover 2 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y2" valueReference="42" description="rover 2 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta2" valueReference="43" description="rover 2 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="c.xc" valueReference="44" description="cluster centre x = (x1 + x2)/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.yc" valueReference="45" description="cluster centre y = (y1 + y2)/2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.theta_c" valueReference="46" description="cluster heading atan2(y1 - y2, x1 - x2), in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.d" valueReference="47" description="HALF the rover-to-rover distance" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi1" valueReference="48" description="rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi2" valueReference="49" description="rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="38" dependencies="9 10 11 12 13 14"/>
      <Unknown index="39" dependencies="9 10 11 12 13 14"/>
      <Unknown index="40" dependencies="9 10 11 12 13 14"/>
      <Unknown index="41" dependencies="9 10 11 12 13 14"/>
      <Unknown index="42" dependencies="9 10 11 12 13 14"/>
      <Unknown index="43" dependencies="9 10 11 12 13 14"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies="9 10 11 12 13 14"/>
      <Unknown index="51" dependencies="9 10 11 12 13 14"/>
      <Unknown index="52" dependencies="9 10 11 12 13 14"/>
      <Unknown index="53" dependencies="9 10 11 12 13 14"/>
      <Unknown index="54" dependencies="9 10 11 12 13 14"/>
      <Unknown index="55" dependencies="9 10 11 12 13 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
