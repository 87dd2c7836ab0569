<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Reference_triangle" guid="{80c73c6c-06a8-4c6f-892e-1881d261d2b7}" description="the signals of scenario 'triangle': three rovers: translate (4, 2) m 1-9 s, quarter turn 5-13 s, beta 60 -&gt; 150 deg 14-22 s" generationTool="cluster-lpv 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Reference_triangle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: recoverable problems, e.g. a scheduling value outside the design box"/>
    <Category name="logStatusError" description="Errors: a call refused, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance cannot go on"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="32" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="c_ref.beta.t0" valueReference="0" description="the ramp's start time (s) of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact">
      <Real start="14"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.beta.t1" valueReference="1" description="the ramp's end time (s, after t0) of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact">
      <Real start="22"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.beta.from" valueReference="2" description="the value up to t0 of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.beta.to" valueReference="3" description="the value from t1 on of the signal c_ref.beta" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.6179938779914944"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.p.value" valueReference="4" description="the value of the signal c_ref.p" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi1.value" valueReference="5" description="the value of the signal c_ref.phi1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi2.value" valueReference="6" description="the value of the signal c_ref.phi2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi3.value" valueReference="7" description="the value of the signal c_ref.phi3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.q.value" valueReference="8" description="the value of the signal c_ref.q" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c.t0" valueReference="9" description="the ramp's start time (s) of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact">
      <Real start="5"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c.t1" valueReference="10" description="the ramp's end time (s, after t0) of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact">
      <Real start="13"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c.from" valueReference="11" description="the value up to t0 of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c.to" valueReference="12" description="the value from t1 on of the signal c_ref.theta_c" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc.t0" valueReference="13" description="the ramp's start time (s) of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc.t1" valueReference="14" description="the ramp's end time (s, after t0) of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact">
      <Real start="9"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc.from" valueReference="15" description="the value up to t0 of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc.to" valueReference="16" description="the value from t1 on of the signal c_ref.xc" causality="parameter" variability="fixed" initial="exact">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc.t0" valueReference="17" description="the ramp's start time (s) of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc.t1" valueReference="18" description="the ramp's end time (s, after t0) of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact">
      <Real start="9"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc.from" valueReference="19" description="the value up to t0 of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc.to" valueReference="20" description="the value from t1 on of the signal c_ref.yc" causality="parameter" variability="fixed" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.beta" valueReference="21" description="the scenario's signal c_ref.beta (ramp)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.p" valueReference="22" description="the scenario's signal c_ref.p (constant)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi1" valueReference="23" description="the scenario's signal c_ref.phi1 (constant)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi2" valueReference="24" description="the scenario's signal c_ref.phi2 (constant)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.phi3" valueReference="25" description="the scenario's signal c_ref.phi3 (constant)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.q" valueReference="26" description="the scenario's signal c_ref.q (constant)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.theta_c" valueReference="27" description="the scenario's signal c_ref.theta_c (ramp)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.xc" valueReference="28" description="the scenario's signal c_ref.xc (ramp)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="c_ref.yc" valueReference="29" description="the scenario's signal c_ref.yc (ramp)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
