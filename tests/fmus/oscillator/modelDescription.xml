<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{0b7e4c52-3f1a-4d6e-9a8b-5c2d1e0f3a47}" description="A mass on a spring and a damper released from rest (a model-agnostic test FMU)" generationTool="hand-written" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Oscillator" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="mass" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Mass"><Real unit="kg" start="2" min="0"/></ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Spring stiffness"><Real unit="N/m" start="800" min="0"/></ScalarVariable>
    <ScalarVariable name="damping" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Damping coefficient"><Real unit="N.s/m" start="8" min="0"/></ScalarVariable>
    <ScalarVariable name="position0" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Initial position"><Real unit="m" start="0.05"/></ScalarVariable>
    <ScalarVariable name="max_step" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Largest internal RK4 step"><Real unit="s" start="0.001" min="0"/></ScalarVariable>
    <ScalarVariable name="position" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Position x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="velocity" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Velocity x'"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Acceleration x''"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="9" causality="output" variability="discrete" initial="calculated" description="RK4 steps taken"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
