<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TwoRoverDrivePlant" instantiationToken="{7e638e01-a5d8-3e58-7c9a-2738198e2d41}" description="Two planar rovers, holonomic (rigid bodies, A_i = diag(m_i, m_i, I_i)) or differential-drive (steered by a control point ahead of the axle), with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables of the two-rover cluster" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TwoRoverDrivePlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="I1" valueReference="3" description="yaw inertia of rover 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I2" valueReference="4" description="yaw inertia of rover 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="b" valueReference="5" description="viscous friction on translation (both rovers)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0"/>
    <Float64 name="b_theta" valueReference="6" description="viscous friction on rotation (both rovers)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0"/>
    <Float64 name="K" valueReference="7" description="inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="20"/>
    <Boolean name="friction_compensation" valueReference="8" description="the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="c0.xc" valueReference="9" description="initial cluster centre x = (x1 + x2)/2, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
    <Float64 name="c0.yc" valueReference="10" description="initial cluster centre y = (y1 + y2)/2, within 100 km of the origin" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100000" max="100000" start="0"/>
    <Float64 name="c0.theta_c" valueReference="11" description="initial cluster heading atan2(y1 - y2, x1 - x2), within one turn either way (|theta_c| &lt;= 2 pi)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="c0.d" valueReference="12" description="initial HALF the rover-to-rover distance, from 1e-9 m to 100 km" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.000000001" max="100000" start="1"/>
    <Float64 name="c0.phi1" valueReference="13" description="initial rover 1 heading relative to the cluster, theta1 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="c0.phi2" valueReference="14" description="initial rover 2 heading relative to the cluster, theta2 - theta_c, within one turn either way" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Boolean name="inner_loop_nominal" valueReference="15" description="if true, the inner loop is tuned for the nominal body m1_nom, m2_nom, I1_nom, I2_nom, b_nom, b_theta_nom instead of the true one (false: the paper's law, which knows m, I and b)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="m1_nom" valueReference="16" description="mass of rover 1 the inner loop is tuned for (the true one is m1)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="m2_nom" valueReference="17" description="mass of rover 2 the inner loop is tuned for (the true one is m2)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1"/>
    <Float64 name="I1_nom" valueReference="18" description="yaw inertia of rover 1 the inner loop is tuned for (the true one is I1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="I2_nom" valueReference="19" description="yaw inertia of rover 2 the inner loop is tuned for (the true one is I2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.1"/>
    <Float64 name="b_nom" valueReference="20" description="translational friction the inner loop compensates (the true one is b)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0"/>
    <Float64 name="b_theta_nom" valueReference="21" description="rotational friction the inner loop compensates (the true one is b_theta)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0"/>
    <Float64 name="v_max_translation" valueReference="22" description="limit of the commanded x and y velocities of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0"/>
    <Float64 name="v_max_rotation" valueReference="23" description="limit of the commanded heading rate of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Float64 name="a_max_translation" valueReference="24" description="limit of the x and y accelerations of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="0"/>
    <Float64 name="a_max_rotation" valueReference="25" description="limit of the angular acceleration of each rover (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" start="0"/>
    <Float64 name="noise_position" valueReference="26" description="standard deviation of the Gaussian noise on each measured position x, y (r.* and c.*; 0: none)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="noise_heading" valueReference="27" description="standard deviation of the Gaussian noise on each measured heading (0: none)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0"/>
    <Int32 name="noise_seed" valueReference="28" description="seed of the measurement noise: the same seed gives the same noise" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="delay_steps" valueReference="29" description="the measured outputs (r.*, v.*, c.*) are those of this many communication steps ago (0: none)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Boolean name="differential_drive" valueReference="30" description="if true, every rover is differential-drive (a unicycle): the point control_point_offset ahead of its axle is commanded (v_cmd.x_i, v_cmd.y_i; r.x_i, r.y_i are its position) and the heading follows, theta_i' = (-sin theta_i vx_i + cos theta_i vy_i)/control_point_offset (v_cmd.theta_i unused, no rotation limit); false: holonomic rovers, the paper's plant" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="control_point_offset" valueReference="31" description="differential drive: distance l &gt; 0 of the commanded point ahead of the axle centre (unused by holonomic rovers)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1"/>
    <Float64 name="v_cmd.x1" valueReference="32" description="commanded velocity: rover 1 x position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.y1" valueReference="33" description="commanded velocity: rover 1 y position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.theta1" valueReference="34" description="commanded velocity: rover 1 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="v_cmd.x2" valueReference="35" description="commanded velocity: rover 2 x position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.y2" valueReference="36" description="commanded velocity: rover 2 y position (of its control point with differential drive) rate" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_cmd.theta2" valueReference="37" description="commanded velocity: rover 2 heading rate (unused with differential drive: the heading follows)" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="r.x1" valueReference="38" description="rover 1 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.y1" valueReference="39" description="rover 1 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.theta1" valueReference="40" description="rover 1 heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="r.x2" valueReference="41" description="rover 2 x position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.y2" valueReference="42" description="rover 2 y position (of its control point with differential drive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="r.theta2" valueReference="43" description="rover 2 heading" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="v.x1" valueReference="44" description="rover 1 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.y1" valueReference="45" description="rover 1 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.theta1" valueReference="46" description="rover 1 heading rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="v.x2" valueReference="47" description="rover 2 x position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.y2" valueReference="48" description="rover 2 y position (of its control point with differential drive) rate" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v.theta2" valueReference="49" description="rover 2 heading rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="c.xc" valueReference="50" description="cluster centre x = (x1 + x2)/2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.yc" valueReference="51" description="cluster centre y = (y1 + y2)/2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.theta_c" valueReference="52" description="cluster heading atan2(y1 - y2, x1 - x2), in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.d" valueReference="53" description="HALF the rover-to-rover distance" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="c.phi1" valueReference="54" description="rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="c.phi2" valueReference="55" description="rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <InitialUnknown valueReference="38" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="39" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="40" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="41" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="42" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="43" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
    <InitialUnknown valueReference="48" dependencies=""/>
    <InitialUnknown valueReference="49" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="51" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="52" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="53" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="54" dependencies="9 10 11 12 13 14"/>
    <InitialUnknown valueReference="55" dependencies="9 10 11 12 13 14"/>
  </ModelStructure>
</fmiModelDescription>
