<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Dahlquist3"
  instantiationToken="{0c6f3e52-8a1d-4e27-b5c9-3f4d2a1b7e60}"
  description="Dahlquist test equation x' = -k x, x(0) = x0, as FMI 3.0 Co-Simulation; a test fixture for the harness's FMI 3.0 import"
  version="1.0"
  generationTool="hand-written C (tests/fmus/dahlquist3/dahlquist3.c)"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="Dahlquist3"
    canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUState="false"
    canSerializeFMUState="false"
    hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Rate" unit="1/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Refused calls and values"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="x" valueReference="1" description="percent / 100 times the solution x(t), negated when negate is true" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="der_x" valueReference="2" description="Rate of the output x: -k x" causality="output" variability="continuous" initial="calculated" unit="1/s"/>
    <Float64 name="k" valueReference="3" description="Decay rate" causality="parameter" variability="fixed" initial="exact" declaredType="Rate" start="1" min="0"/>
    <Float64 name="x0" valueReference="4" description="Initial value of x" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="stop_after" valueReference="5" description="When greater than zero, the model ends the simulation at this time" causality="parameter" variability="fixed" initial="exact" unit="s" start="0" min="0"/>
    <Boolean name="negate" valueReference="6" description="Report -x instead of x" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="euler_substeps" valueReference="7" description="0: advance exactly; n &gt; 0: n explicit Euler steps per communication step" causality="parameter" variability="fixed" initial="exact" start="0" min="0"/>
    <Int32 name="step_count" valueReference="8" description="Communication steps completed" causality="output" variability="discrete" initial="calculated"/>
    <UInt8 name="percent" valueReference="9" description="Scale of the output x, in per cent" causality="parameter" variability="fixed" initial="exact" start="100"/>
    <Float32 name="x_single" valueReference="10" description="The output x in single precision" causality="output" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="2"/>
    <Output valueReference="8"/>
    <Output valueReference="10"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="10"/>
  </ModelStructure>
</fmiModelDescription>
