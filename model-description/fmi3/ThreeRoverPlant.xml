<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ThreeRoverPlant" instantiationToken="{18a1f48d-bb76-e750-89d9-49ef20825abc}" description="Three planar rovers, holonomic (rigid bodies, A_i = diag(m_i, m_i, I_i)) or differential-drive (steered by a control point ahead of the axle), with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables of the three-rover cluster (Kitts and Mas 2009)" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ThreeRoverPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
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
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="m1" valueReference="1" description="mass of rover 1" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="m2" valueReference="2" description="mass of rover 2" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="m3" valueReference="3" description="mass of rover 3" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="I1" valueReference="4" description="yaw inertia of rover 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I2" valueReference="5" description="yaw inertia of rover 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I3" valueReference="6" description="yaw inertia of rover 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="b" valueReference="7" description="viscous friction on translation (every rover)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0"/>
    <Float64 name="b_theta" valueReference="8" description="viscous friction on rotation (every rover)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0"/>
    <Float64 name="K" valueReference="9" description="inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="20"/>
    <Boolean name="friction_compensation" valueReference="10" description="the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="c0.xc" valueReference="11" description="initial cluster centroid x = (x1 + x2 + x3)/3, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
    <Float64 name="c0.yc" valueReference="12" description="initial cluster centroid y = (y1 + y2 + y3)/3, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
    <Float64 name="c0.theta_c" valueReference="13" description="initial cluster orientation (centroid to rover 1), within one turn either way (|theta_c| &lt;= 2 pi)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="c0.p" valueReference="14" description="initial distance from rover 1 to rover 2, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.000000001" max="100000" start="2"/>
    <Float64 name="c0.q" valueReference="15" description="initial distance from rover 1 to rover 3, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.000000001" max="100000" start="2"/>
    <Float64 name="c0.beta" valueReference="16" description="initial angle at rover 1 from side 1-2 to side 1-3 (counter-clockwise), within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.0471975511965979"/>
    <Float64 name="c0.phi1" valueReference="17" description="initial rover 1 heading relative to the cluster, theta1 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="c0.phi2" valueReference="18" description="initial rover 2 heading relative to the cluster, theta2 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="c0.phi3" valueReference="19" description="initial rover 3 heading relative to the cluster, theta3 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Boolean name="inner_loop_nominal" valueReference="20" description="if true, the inner loop is tuned for the nominal body m1_nom, m2_nom, m3_nom, I1_nom, I2_nom, I3_nom, b_nom, b_theta_nom instead of the true one (false: the paper's law, which knows m, I and b)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="m1_nom" valueReference="21" description="mass of rover 1 the inner loop is tuned for (the true one is m1)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="m2_nom" valueReference="22" description="mass of rover 2 the inner loop is tuned for (the true one is m2)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="m3_nom" valueReference="23" description="mass of rover 3 the inner loop is tuned for (the true one is m3)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="I1_nom" valueReference="24" description="yaw inertia of rover 1 the inner loop is tuned for (the true one is I1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I2_nom" valueReference="25" description="yaw inertia of rover 2 the inner loop is tuned for (the true one is I2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I3_nom" valueReference="26" description="yaw inertia of rover 3 the inner loop is tuned for (the true one is I3)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="b_nom" valueReference="27" description="translational friction the inner loop compensates (the true one is b)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0"/>
    <Float64 name="b_theta_nom" valueReference="28" description="rotational friction the inner loop compensates (the true one is b_theta)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0"/>
    <Float64 name="v_max_translation" valueReference="29" description="limit of the commanded x and y velocities of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="v_max_rotation" valueReference="30" description="limit of the commanded heading rate of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="a_max_translation" valueReference="31" description="limit of the x and y accelerations of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="0"/>
    <Float64 name="a_max_rotation" valueReference="32" description="limit of the angular acceleration of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" start="0"/>
    <Float64 name="noise_position" valueReference="33" description="standard deviation of the Gaussian noise on each measured position x, y (r.* and c.*; 0: none)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="noise_heading" valueReference="34" description="standard deviation of the Gaussian noise on each measured heading (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Int32 name="noise_seed" valueReference="35" description="seed of the measurement noise: the same seed gives the same noise" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="delay_steps" valueReference="36" description="the measured outputs (r.*, v.*, c.*) are those of this many communication steps ago (0: none)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Boolean name="differential_drive" valueReference="37" description="if true, every rover is differential-drive (a unicycle): the point control_point_offset ahead of its axle is commanded (v_cmd.x_i, v_cmd.y_i; r.x_i, r.y_i are its position) and the heading follows, theta_i' = (-sin theta_i vx_i + cos theta_i vy_i)/control_point_offset (v_cmd.theta_i unused, no rotation limit); false: holonomic rovers, the paper's plant" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="control_point_offset" valueReference="38" description="differential drive: distance l &gt; 0 of the commanded point ahead of the axle centre (unused by holonomic rovers)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1"/>
    <Float64 name="v_cmd.x1" valueReference="39" description="commanded velocity: rover 1 x position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.y1" valueReference="40" description="commanded velocity: rover 1 y position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.theta1" valueReference="41" description="commanded velocity: rover 1 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="v_cmd.x2" valueReference="42" description="commanded velocity: rover 2 x position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.y2" valueReference="43" description="commanded velocity: rover 2 y position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.theta2" valueReference="44" description="commanded velocity: rover 2 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="v_cmd.x3" valueReference="45" description="commanded velocity: rover 3 x position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.y3" valueReference="46" description="commanded velocity: rover 3 y position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.theta3" valueReference="47" description="commanded velocity: rover 3 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="r.x1" valueReference="48" description="rover 1 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.y1" valueReference="49" description="rover 1 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.theta1" valueReference="50" description="rover 1 heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="r.x2" valueReference="51" description="rover 2 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.y2" valueReference="52" description="rover 2 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.theta2" valueReference="53" description="rover 2 heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="r.x3" valueReference="54" description="rover 3 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.y3" valueReference="55" description="rover 3 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.theta3" valueReference="56" description="rover 3 heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="v.x1" valueReference="57" description="rover 1 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.y1" valueReference="58" description="rover 1 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.theta1" valueReference="59" description="rover 1 heading rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v.x2" valueReference="60" description="rover 2 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.y2" valueReference="61" description="rover 2 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.theta2" valueReference="62" description="rover 2 heading rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v.x3" valueReference="63" description="rover 3 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.y3" valueReference="64" description="rover 3 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.theta3" valueReference="65" description="rover 3 heading rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="c.xc" valueReference="66" description="cluster centroid x = (x1 + x2 + x3)/3" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.yc" valueReference="67" description="cluster centroid y = (y1 + y2 + y3)/3" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.theta_c" valueReference="68" description="cluster orientation: the direction from the centroid to rover 1, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.p" valueReference="69" description="distance from rover 1 to rover 2 (the full distance)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.q" valueReference="70" description="distance from rover 1 to rover 3 (the full distance)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.beta" valueReference="71" description="angle at rover 1 from side 1-2 to side 1-3, counter-clockwise, in (-pi, pi] (positive: rovers 1, 2, 3 counter-clockwise)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.phi1" valueReference="72" description="rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.phi2" valueReference="73" description="rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.phi3" valueReference="74" description="rover 3 heading relative to the cluster, theta3 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <InitialUnknown valueReference="48" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="49" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="50" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="51" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="52" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="53" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="54" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="55" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="56" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="57" dependencies=""/>
    <InitialUnknown valueReference="58" dependencies=""/>
    <InitialUnknown valueReference="59" dependencies=""/>
    <InitialUnknown valueReference="60" dependencies=""/>
    <InitialUnknown valueReference="61" dependencies=""/>
    <InitialUnknown valueReference="62" dependencies=""/>
    <InitialUnknown valueReference="63" dependencies=""/>
    <InitialUnknown valueReference="64" dependencies=""/>
    <InitialUnknown valueReference="65" dependencies=""/>
    <InitialUnknown valueReference="66" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="67" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="68" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="69" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="70" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="71" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="72" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="73" dependencies="11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="74" dependencies="11 12 13 14 15 16 17 18 19"/>
  </ModelStructure>
</fmiModelDescription>
