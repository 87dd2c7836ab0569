<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ThreeRoverPlant" guid="{18a1f48d-bb76-e750-89d9-49ef20825abc}" description="Three planar rovers, holonomic (rigid bodies, A_i = diag(m_i, m_i, I_i)) or differential-drive (steered by a control point ahead of the axle), with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables of the three-rover cluster (Kitts and Mas 2009)" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ThreeRoverPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="m3" valueReference="2" description="mass of rover 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="I1" valueReference="3" description="yaw inertia of rover 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I2" valueReference="4" description="yaw inertia of rover 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I3" valueReference="5" description="yaw inertia of rover 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="6" description="viscous friction on translation (every rover)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b_theta" valueReference="7" description="viscous friction on rotation (every rover)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="K" valueReference="8" description="inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="friction_compensation" valueReference="0" description="the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="c0.xc" valueReference="9" description="initial cluster centroid x = (x1 + x2 + x3)/3, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.yc" valueReference="10" description="initial cluster centroid y = (y1 + y2 + y3)/3, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.theta_c" valueReference="11" description="initial cluster orientation (centroid to rover 1), within one turn either way (|theta_c| &lt;= 2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.p" valueReference="12" description="initial distance from rover 1 to rover 2, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.000000001" max="100000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c0.q" valueReference="13" description="initial distance from rover 1 to rover 3, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.000000001" max="100000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c0.beta" valueReference="14" description="initial angle at rover 1 from side 1-2 to side 1-3 (counter-clockwise), within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.0471975511965979"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi1" valueReference="15" description="initial rover 1 heading relative to the cluster, theta1 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi2" valueReference="16" description="initial rover 2 heading relative to the cluster, theta2 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c0.phi3" valueReference="17" description="initial rover 3 heading relative to the cluster, theta3 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop_nominal" valueReference="1" description="if true, the inner loop is tuned for the nominal body m1_nom, m2_nom, m3_nom, I1_nom, I2_nom, I3_nom, b_nom, b_theta_nom instead of the true one (false: the paper's law, which knows m, I and b)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="m1_nom" valueReference="18" description="mass of rover 1 the inner loop is tuned for (the true one is m1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="m2_nom" valueReference="19" description="mass of rover 2 the inner loop is tuned for (the true one is m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="m3_nom" valueReference="20" description="mass of rover 3 the inner loop is tuned for (the true one is m3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="I1_nom" valueReference="21" description="yaw inertia of rover 1 the inner loop is tuned for (the true one is I1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I2_nom" valueReference="22" description="yaw inertia of rover 2 the inner loop is tuned for (the true one is I2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I3_nom" valueReference="23" description="yaw inertia of rover 3 the inner loop is tuned for (the true one is I3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="b_nom" valueReference="24" description="translational friction the inner loop compensates (the true one is b)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b_theta_nom" valueReference="25" description="rotational friction the inner loop compensates (the true one is b_theta)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_max_translation" valueReference="26" description="limit of the commanded x and y velocities of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_max_rotation" valueReference="27" description="limit of the commanded heading rate of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_max_translation" valueReference="28" description="limit of the x and y accelerations of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_max_rotation" valueReference="29" description="limit of the angular acceleration of each rover (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_position" valueReference="30" description="standard deviation of the Gaussian noise on each measured position x, y (r.* and c.*; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_heading" valueReference="31" description="standard deviation of the Gaussian noise on each measured heading (0: none)" causality="parameter" variability="fixed" initial="exact">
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
    <ScalarVariable name="control_point_offset" valueReference="32" description="differential drive: distance l &gt; 0 of the commanded point ahead of the axle centre (unused by holonomic rovers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x1" valueReference="33" description="commanded velocity: rover 1 x position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y1" valueReference="34" description="commanded velocity: rover 1 y position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta1" valueReference="35" description="commanded velocity: rover 1 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x2" valueReference="36" description="commanded velocity: rover 2 x position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y2" valueReference="37" description="commanded velocity: rover 2 y position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta2" valueReference="38" description="commanded velocity: rover 2 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.x3" valueReference="39" description="commanded velocity: rover 3 x position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.y3" valueReference="40" description="commanded velocity: rover 3 y position (of its control point with differential drive) rate" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_cmd.theta3" valueReference="41" description="commanded velocity: rover 3 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r.x1" valueReference="42" description="rover 1 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y1" valueReference="43" description="rover 1 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta1" valueReference="44" description="rover 1 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r.x2" valueReference="45" description="rover 2 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y2" valueReference="46" description="rover 2 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta2" valueReference="47" description="rover 2 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="r.x3" valueReference="48" description="rover 3 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.y3" valueReference="49" description="rover 3 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r.theta3" valueReference="50" description="rover 3 heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="v.x1" valueReference="51" description="rover 1 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y1" valueReference="52" description="rover 1 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta1" valueReference="53" description="rover 1 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.x2" valueReference="54" description="rover 2 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y2" valueReference="55" description="rover 2 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta2" valueReference="56" description="rover 2 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.x3" valueReference="57" description="rover 3 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.y3" valueReference="58" description="rover 3 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v.theta3" valueReference="59" description="rover 3 heading rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="c.xc" valueReference="60" description="cluster centroid x = (x1 + x2 + x3)/3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.yc" valueReference="61" description="cluster centroid y = (y1 + y2 + y3)/3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.theta_c" valueReference="62" description="cluster orientation: the direction from the centroid to rover 1, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.p" valueReference="63" description="distance from rover 1 to rover 2 (the full distance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.q" valueReference="64" description="distance from rover 1 to rover 3 (the full distance)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="c.beta" valueReference="65" description="angle at rover 1 from side 1-2 to side 1-3, counter-clockwise, in (-pi, pi] (positive: rovers 1, 2, 3 counter-clockwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi1" valueReference="66" description="rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi2" valueReference="67" description="rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="c.phi3" valueReference="68" description="rover 3 heading relative to the cluster, theta3 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="49" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="50" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="51" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="52" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="53" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="54" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="55" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="56" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="67" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="68" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="69" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="70" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="71" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="72" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="73" dependencies="11 12 13 14 15 16 17 18 19"/>
      <Unknown index="74" dependencies="11 12 13 14 15 16 17 18 19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
