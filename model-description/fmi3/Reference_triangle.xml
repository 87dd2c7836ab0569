<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Reference_triangle" instantiationToken="{80c73c6c-06a8-4c6f-892e-1881d261d2b7}" description="the signals of scenario 'triangle': three rovers: translate (4, 2) m 1-9 s, quarter turn 5-13 s, beta 60 -&gt; 150 deg 14-22 s" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Reference_triangle" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: recoverable problems, e.g. a scheduling value outside the design box"/>
    <Category name="logStatusError" description="Errors: a call refused, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance cannot go on"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="32" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="c_ref.beta.t0" valueReference="1" description="the ramp's start time (s) of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact" start="14"/>
    <Float64 name="c_ref.beta.t1" valueReference="2" description="the ramp's end time (s, after t0) of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact" start="22"/>
    <Float64 name="c_ref.beta.from" valueReference="3" description="the value up to t0 of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact" start="1.0471975511965976"/>
    <Float64 name="c_ref.beta.to" valueReference="4" description="the value from t1 on of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact" start="2.6179938779914944"/>
    <Float64 name="c_ref.p.value" valueReference="5" description="the value of the signal c_ref.p" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Float64 name="c_ref.phi1.value" valueReference="6" description="the value of the signal c_ref.phi1" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.phi2.value" valueReference="7" description="the value of the signal c_ref.phi2" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.phi3.value" valueReference="8" description="the value of the signal c_ref.phi3" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.q.value" valueReference="9" description="the value of the signal c_ref.q" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Float64 name="c_ref.theta_c.t0" valueReference="10" description="the ramp's start time (s) of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact" start="5"/>
    <Float64 name="c_ref.theta_c.t1" valueReference="11" description="the ramp's end time (s, after t0) of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact" start="13"/>
    <Float64 name="c_ref.theta_c.from" valueReference="12" description="the value up to t0 of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.theta_c.to" valueReference="13" description="the value from t1 on of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact" start="1.5707963267948966"/>
    <Float64 name="c_ref.xc.t0" valueReference="14" description="the ramp's start time (s) of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="c_ref.xc.t1" valueReference="15" description="the ramp's end time (s, after t0) of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact" start="9"/>
    <Float64 name="c_ref.xc.from" valueReference="16" description="the value up to t0 of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.xc.to" valueReference="17" description="the value from t1 on of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact" start="4"/>
    <Float64 name="c_ref.yc.t0" valueReference="18" description="the ramp's start time (s) of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="c_ref.yc.t1" valueReference="19" description="the ramp's end time (s, after t0) of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact" start="9"/>
    <Float64 name="c_ref.yc.from" valueReference="20" description="the value up to t0 of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="c_ref.yc.to" valueReference="21" description="the value from t1 on of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Float64 name="c_ref.beta" valueReference="22" description="the scenario's signal c_ref.beta (ramp)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.p" valueReference="23" description="the scenario's signal c_ref.p (constant)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.phi1" valueReference="24" description="the scenario's signal c_ref.phi1 (constant)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.phi2" valueReference="25" description="the scenario's signal c_ref.phi2 (constant)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.phi3" valueReference="26" description="the scenario's signal c_ref.phi3 (constant)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.q" valueReference="27" description="the scenario's signal c_ref.q (constant)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.theta_c" valueReference="28" description="the scenario's signal c_ref.theta_c (ramp)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.xc" valueReference="29" description="the scenario's signal c_ref.xc (ramp)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="c_ref.yc" valueReference="30" description="the scenario's signal c_ref.yc (ramp)" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
