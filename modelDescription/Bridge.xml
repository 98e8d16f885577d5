<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Bridge" guid="{f311060b-4f29-b776-b500-e6551f5e0bb9}" description="Simply supported Euler-Bernoulli beam, or a bridge given by the modes and load effects of its finite-element model, by modal superposition under up to 32 moving loads (8 trucks), for coupling with TimberTruck" version="0.1.0" generationTool="TimberTruck 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Bridge" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Bridge" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, contact (state) events and time events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error, with the reason (always reported)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="F1" valueReference="0" description="Load 1 on the deck, N, pressing down (truck 1, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="1" description="Load 2 on the deck, N, pressing down (truck 1, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F3" valueReference="2" description="Load 3 on the deck, N, pressing down (truck 1, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F4" valueReference="3" description="Load 4 on the deck, N, pressing down (truck 1, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F5" valueReference="4" description="Load 5 on the deck, N, pressing down (truck 2, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F6" valueReference="5" description="Load 6 on the deck, N, pressing down (truck 2, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F7" valueReference="6" description="Load 7 on the deck, N, pressing down (truck 2, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F8" valueReference="7" description="Load 8 on the deck, N, pressing down (truck 2, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F9" valueReference="8" description="Load 9 on the deck, N, pressing down (truck 3, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F10" valueReference="9" description="Load 10 on the deck, N, pressing down (truck 3, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F11" valueReference="10" description="Load 11 on the deck, N, pressing down (truck 3, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F12" valueReference="11" description="Load 12 on the deck, N, pressing down (truck 3, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F13" valueReference="12" description="Load 13 on the deck, N, pressing down (truck 4, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F14" valueReference="13" description="Load 14 on the deck, N, pressing down (truck 4, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F15" valueReference="14" description="Load 15 on the deck, N, pressing down (truck 4, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F16" valueReference="15" description="Load 16 on the deck, N, pressing down (truck 4, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F17" valueReference="16" description="Load 17 on the deck, N, pressing down (truck 5, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F18" valueReference="17" description="Load 18 on the deck, N, pressing down (truck 5, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F19" valueReference="18" description="Load 19 on the deck, N, pressing down (truck 5, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F20" valueReference="19" description="Load 20 on the deck, N, pressing down (truck 5, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F21" valueReference="20" description="Load 21 on the deck, N, pressing down (truck 6, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F22" valueReference="21" description="Load 22 on the deck, N, pressing down (truck 6, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F23" valueReference="22" description="Load 23 on the deck, N, pressing down (truck 6, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F24" valueReference="23" description="Load 24 on the deck, N, pressing down (truck 6, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F25" valueReference="24" description="Load 25 on the deck, N, pressing down (truck 7, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F26" valueReference="25" description="Load 26 on the deck, N, pressing down (truck 7, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F27" valueReference="26" description="Load 27 on the deck, N, pressing down (truck 7, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F28" valueReference="27" description="Load 28 on the deck, N, pressing down (truck 7, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F29" valueReference="28" description="Load 29 on the deck, N, pressing down (truck 8, axle group 1: its F1)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F30" valueReference="29" description="Load 30 on the deck, N, pressing down (truck 8, axle group 2: its F2)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F31" valueReference="30" description="Load 31 on the deck, N, pressing down (truck 8, axle group 3: its F3)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F32" valueReference="31" description="Load 32 on the deck, N, pressing down (truck 8, axle group 4: its F4)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="32" description="Road coordinate of load 1, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="33" description="Road coordinate of load 2, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="34" description="Road coordinate of load 3, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x4" valueReference="35" description="Road coordinate of load 4, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x5" valueReference="36" description="Road coordinate of load 5, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x6" valueReference="37" description="Road coordinate of load 6, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x7" valueReference="38" description="Road coordinate of load 7, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x8" valueReference="39" description="Road coordinate of load 8, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x9" valueReference="40" description="Road coordinate of load 9, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x10" valueReference="41" description="Road coordinate of load 10, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x11" valueReference="42" description="Road coordinate of load 11, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x12" valueReference="43" description="Road coordinate of load 12, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x13" valueReference="44" description="Road coordinate of load 13, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x14" valueReference="45" description="Road coordinate of load 14, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x15" valueReference="46" description="Road coordinate of load 15, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x16" valueReference="47" description="Road coordinate of load 16, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x17" valueReference="48" description="Road coordinate of load 17, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x18" valueReference="49" description="Road coordinate of load 18, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x19" valueReference="50" description="Road coordinate of load 19, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x20" valueReference="51" description="Road coordinate of load 20, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x21" valueReference="52" description="Road coordinate of load 21, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x22" valueReference="53" description="Road coordinate of load 22, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x23" valueReference="54" description="Road coordinate of load 23, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x24" valueReference="55" description="Road coordinate of load 24, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x25" valueReference="56" description="Road coordinate of load 25, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x26" valueReference="57" description="Road coordinate of load 26, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x27" valueReference="58" description="Road coordinate of load 27, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x28" valueReference="59" description="Road coordinate of load 28, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x29" valueReference="60" description="Road coordinate of load 29, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x30" valueReference="61" description="Road coordinate of load 30, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x31" valueReference="62" description="Road coordinate of load 31, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="x32" valueReference="63" description="Road coordinate of load 32, m (off the span: no effect)" causality="input" variability="continuous">
      <Real unit="m" start="-1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="w1" valueReference="64" description="Deck displacement under load 1, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w2" valueReference="65" description="Deck displacement under load 2, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w3" valueReference="66" description="Deck displacement under load 3, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w4" valueReference="67" description="Deck displacement under load 4, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w5" valueReference="68" description="Deck displacement under load 5, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w6" valueReference="69" description="Deck displacement under load 6, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w7" valueReference="70" description="Deck displacement under load 7, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w8" valueReference="71" description="Deck displacement under load 8, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w9" valueReference="72" description="Deck displacement under load 9, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w10" valueReference="73" description="Deck displacement under load 10, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w11" valueReference="74" description="Deck displacement under load 11, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w12" valueReference="75" description="Deck displacement under load 12, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w13" valueReference="76" description="Deck displacement under load 13, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w14" valueReference="77" description="Deck displacement under load 14, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w15" valueReference="78" description="Deck displacement under load 15, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w16" valueReference="79" description="Deck displacement under load 16, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w17" valueReference="80" description="Deck displacement under load 17, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w18" valueReference="81" description="Deck displacement under load 18, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w19" valueReference="82" description="Deck displacement under load 19, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w20" valueReference="83" description="Deck displacement under load 20, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w21" valueReference="84" description="Deck displacement under load 21, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w22" valueReference="85" description="Deck displacement under load 22, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w23" valueReference="86" description="Deck displacement under load 23, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w24" valueReference="87" description="Deck displacement under load 24, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w25" valueReference="88" description="Deck displacement under load 25, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w26" valueReference="89" description="Deck displacement under load 26, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w27" valueReference="90" description="Deck displacement under load 27, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w28" valueReference="91" description="Deck displacement under load 28, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w29" valueReference="92" description="Deck displacement under load 29, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w30" valueReference="93" description="Deck displacement under load 30, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w31" valueReference="94" description="Deck displacement under load 31, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w32" valueReference="95" description="Deck displacement under load 32, m, upward positive (for the truck&apos;s z; 0 off the span)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_mid" valueReference="96" description="Deflection at the middle of the bridge (the beam&apos;s midspan, a modes file&apos;s middle of x_m), m, downward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="M_mid" valueReference="97" description="Midspan bending moment, N·m, sagging positive: the exact static moment of the current loads plus the modal dynamic part (mode-acceleration method); the beam only (0 for a bridge by modes, whose file gives no curvature)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="98" description="Span, m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="EI" valueReference="99" description="Bending stiffness of the beam that carries one wheel line, N·m²" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" start="2200000000"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="100" description="Mass per length of that beam, kg/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="5250"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="101" description="Modal damping ratio of every mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="0.022"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="102" description="Road coordinate of the left support, m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="103" description="Number of modes, 1 to 100" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10"/>
    </ScalarVariable>
    <ScalarVariable name="f1" valueReference="104" description="First natural frequency, Hz" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="modes_file" valueReference="105" description="The bridge given by its modes instead of the beam: a JSON file of positions x_m along the wheel path and per mode f_hz, zeta and a mass-normalised vertical shape (upward) there, optionally two wheel lines (lines) and up to 8 load effects (effects: name, kind, unit, influence line; per mode its value) (see the documentation); an absolute path or a name in the FMU&apos;s resources; x0 is the road coordinate of x_m[0]. Empty: the beam of L, EI, mu, zeta, n_modes" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="x_out" valueReference="106" description="Where w_out is read: distance along the bridge from its start (the beam&apos;s left support, a modes file&apos;s x_m[0]), m; negative: the middle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="w_out" valueReference="107" description="Deflection at x_out, m, downward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q1" valueReference="108" description="Modal coordinate 1 (midspan-scaled deflection of mode 1), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q2" valueReference="109" description="Modal coordinate 2 (midspan-scaled deflection of mode 2), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q3" valueReference="110" description="Modal coordinate 3 (midspan-scaled deflection of mode 3), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q4" valueReference="111" description="Modal coordinate 4 (midspan-scaled deflection of mode 4), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q5" valueReference="112" description="Modal coordinate 5 (midspan-scaled deflection of mode 5), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q6" valueReference="113" description="Modal coordinate 6 (midspan-scaled deflection of mode 6), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q7" valueReference="114" description="Modal coordinate 7 (midspan-scaled deflection of mode 7), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q8" valueReference="115" description="Modal coordinate 8 (midspan-scaled deflection of mode 8), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q9" valueReference="116" description="Modal coordinate 9 (midspan-scaled deflection of mode 9), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q10" valueReference="117" description="Modal coordinate 10 (midspan-scaled deflection of mode 10), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q11" valueReference="118" description="Modal coordinate 11 (midspan-scaled deflection of mode 11), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q12" valueReference="119" description="Modal coordinate 12 (midspan-scaled deflection of mode 12), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q13" valueReference="120" description="Modal coordinate 13 (midspan-scaled deflection of mode 13), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q14" valueReference="121" description="Modal coordinate 14 (midspan-scaled deflection of mode 14), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q15" valueReference="122" description="Modal coordinate 15 (midspan-scaled deflection of mode 15), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q16" valueReference="123" description="Modal coordinate 16 (midspan-scaled deflection of mode 16), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q17" valueReference="124" description="Modal coordinate 17 (midspan-scaled deflection of mode 17), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q18" valueReference="125" description="Modal coordinate 18 (midspan-scaled deflection of mode 18), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q19" valueReference="126" description="Modal coordinate 19 (midspan-scaled deflection of mode 19), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q20" valueReference="127" description="Modal coordinate 20 (midspan-scaled deflection of mode 20), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q21" valueReference="128" description="Modal coordinate 21 (midspan-scaled deflection of mode 21), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q22" valueReference="129" description="Modal coordinate 22 (midspan-scaled deflection of mode 22), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q23" valueReference="130" description="Modal coordinate 23 (midspan-scaled deflection of mode 23), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q24" valueReference="131" description="Modal coordinate 24 (midspan-scaled deflection of mode 24), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q25" valueReference="132" description="Modal coordinate 25 (midspan-scaled deflection of mode 25), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q26" valueReference="133" description="Modal coordinate 26 (midspan-scaled deflection of mode 26), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q27" valueReference="134" description="Modal coordinate 27 (midspan-scaled deflection of mode 27), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q28" valueReference="135" description="Modal coordinate 28 (midspan-scaled deflection of mode 28), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q29" valueReference="136" description="Modal coordinate 29 (midspan-scaled deflection of mode 29), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q30" valueReference="137" description="Modal coordinate 30 (midspan-scaled deflection of mode 30), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q31" valueReference="138" description="Modal coordinate 31 (midspan-scaled deflection of mode 31), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q32" valueReference="139" description="Modal coordinate 32 (midspan-scaled deflection of mode 32), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q33" valueReference="140" description="Modal coordinate 33 (midspan-scaled deflection of mode 33), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q34" valueReference="141" description="Modal coordinate 34 (midspan-scaled deflection of mode 34), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q35" valueReference="142" description="Modal coordinate 35 (midspan-scaled deflection of mode 35), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q36" valueReference="143" description="Modal coordinate 36 (midspan-scaled deflection of mode 36), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q37" valueReference="144" description="Modal coordinate 37 (midspan-scaled deflection of mode 37), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q38" valueReference="145" description="Modal coordinate 38 (midspan-scaled deflection of mode 38), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q39" valueReference="146" description="Modal coordinate 39 (midspan-scaled deflection of mode 39), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q40" valueReference="147" description="Modal coordinate 40 (midspan-scaled deflection of mode 40), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q41" valueReference="148" description="Modal coordinate 41 (midspan-scaled deflection of mode 41), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q42" valueReference="149" description="Modal coordinate 42 (midspan-scaled deflection of mode 42), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q43" valueReference="150" description="Modal coordinate 43 (midspan-scaled deflection of mode 43), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q44" valueReference="151" description="Modal coordinate 44 (midspan-scaled deflection of mode 44), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q45" valueReference="152" description="Modal coordinate 45 (midspan-scaled deflection of mode 45), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q46" valueReference="153" description="Modal coordinate 46 (midspan-scaled deflection of mode 46), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q47" valueReference="154" description="Modal coordinate 47 (midspan-scaled deflection of mode 47), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q48" valueReference="155" description="Modal coordinate 48 (midspan-scaled deflection of mode 48), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q49" valueReference="156" description="Modal coordinate 49 (midspan-scaled deflection of mode 49), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q50" valueReference="157" description="Modal coordinate 50 (midspan-scaled deflection of mode 50), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q51" valueReference="158" description="Modal coordinate 51 (midspan-scaled deflection of mode 51), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q52" valueReference="159" description="Modal coordinate 52 (midspan-scaled deflection of mode 52), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q53" valueReference="160" description="Modal coordinate 53 (midspan-scaled deflection of mode 53), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q54" valueReference="161" description="Modal coordinate 54 (midspan-scaled deflection of mode 54), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q55" valueReference="162" description="Modal coordinate 55 (midspan-scaled deflection of mode 55), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q56" valueReference="163" description="Modal coordinate 56 (midspan-scaled deflection of mode 56), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q57" valueReference="164" description="Modal coordinate 57 (midspan-scaled deflection of mode 57), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q58" valueReference="165" description="Modal coordinate 58 (midspan-scaled deflection of mode 58), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q59" valueReference="166" description="Modal coordinate 59 (midspan-scaled deflection of mode 59), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q60" valueReference="167" description="Modal coordinate 60 (midspan-scaled deflection of mode 60), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q61" valueReference="168" description="Modal coordinate 61 (midspan-scaled deflection of mode 61), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q62" valueReference="169" description="Modal coordinate 62 (midspan-scaled deflection of mode 62), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q63" valueReference="170" description="Modal coordinate 63 (midspan-scaled deflection of mode 63), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q64" valueReference="171" description="Modal coordinate 64 (midspan-scaled deflection of mode 64), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q65" valueReference="172" description="Modal coordinate 65 (midspan-scaled deflection of mode 65), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q66" valueReference="173" description="Modal coordinate 66 (midspan-scaled deflection of mode 66), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q67" valueReference="174" description="Modal coordinate 67 (midspan-scaled deflection of mode 67), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q68" valueReference="175" description="Modal coordinate 68 (midspan-scaled deflection of mode 68), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q69" valueReference="176" description="Modal coordinate 69 (midspan-scaled deflection of mode 69), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q70" valueReference="177" description="Modal coordinate 70 (midspan-scaled deflection of mode 70), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q71" valueReference="178" description="Modal coordinate 71 (midspan-scaled deflection of mode 71), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q72" valueReference="179" description="Modal coordinate 72 (midspan-scaled deflection of mode 72), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q73" valueReference="180" description="Modal coordinate 73 (midspan-scaled deflection of mode 73), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q74" valueReference="181" description="Modal coordinate 74 (midspan-scaled deflection of mode 74), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q75" valueReference="182" description="Modal coordinate 75 (midspan-scaled deflection of mode 75), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q76" valueReference="183" description="Modal coordinate 76 (midspan-scaled deflection of mode 76), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q77" valueReference="184" description="Modal coordinate 77 (midspan-scaled deflection of mode 77), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q78" valueReference="185" description="Modal coordinate 78 (midspan-scaled deflection of mode 78), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q79" valueReference="186" description="Modal coordinate 79 (midspan-scaled deflection of mode 79), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q80" valueReference="187" description="Modal coordinate 80 (midspan-scaled deflection of mode 80), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q81" valueReference="188" description="Modal coordinate 81 (midspan-scaled deflection of mode 81), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q82" valueReference="189" description="Modal coordinate 82 (midspan-scaled deflection of mode 82), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q83" valueReference="190" description="Modal coordinate 83 (midspan-scaled deflection of mode 83), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q84" valueReference="191" description="Modal coordinate 84 (midspan-scaled deflection of mode 84), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q85" valueReference="192" description="Modal coordinate 85 (midspan-scaled deflection of mode 85), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q86" valueReference="193" description="Modal coordinate 86 (midspan-scaled deflection of mode 86), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q87" valueReference="194" description="Modal coordinate 87 (midspan-scaled deflection of mode 87), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q88" valueReference="195" description="Modal coordinate 88 (midspan-scaled deflection of mode 88), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q89" valueReference="196" description="Modal coordinate 89 (midspan-scaled deflection of mode 89), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q90" valueReference="197" description="Modal coordinate 90 (midspan-scaled deflection of mode 90), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q91" valueReference="198" description="Modal coordinate 91 (midspan-scaled deflection of mode 91), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q92" valueReference="199" description="Modal coordinate 92 (midspan-scaled deflection of mode 92), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q93" valueReference="200" description="Modal coordinate 93 (midspan-scaled deflection of mode 93), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q94" valueReference="201" description="Modal coordinate 94 (midspan-scaled deflection of mode 94), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q95" valueReference="202" description="Modal coordinate 95 (midspan-scaled deflection of mode 95), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q96" valueReference="203" description="Modal coordinate 96 (midspan-scaled deflection of mode 96), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q97" valueReference="204" description="Modal coordinate 97 (midspan-scaled deflection of mode 97), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q98" valueReference="205" description="Modal coordinate 98 (midspan-scaled deflection of mode 98), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q99" valueReference="206" description="Modal coordinate 99 (midspan-scaled deflection of mode 99), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q100" valueReference="207" description="Modal coordinate 100 (midspan-scaled deflection of mode 100), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q1_dot" valueReference="208" description="Rate of modal coordinate 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q2_dot" valueReference="209" description="Rate of modal coordinate 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q3_dot" valueReference="210" description="Rate of modal coordinate 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q4_dot" valueReference="211" description="Rate of modal coordinate 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q5_dot" valueReference="212" description="Rate of modal coordinate 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q6_dot" valueReference="213" description="Rate of modal coordinate 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q7_dot" valueReference="214" description="Rate of modal coordinate 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q8_dot" valueReference="215" description="Rate of modal coordinate 8" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q9_dot" valueReference="216" description="Rate of modal coordinate 9" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q10_dot" valueReference="217" description="Rate of modal coordinate 10" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q11_dot" valueReference="218" description="Rate of modal coordinate 11" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q12_dot" valueReference="219" description="Rate of modal coordinate 12" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q13_dot" valueReference="220" description="Rate of modal coordinate 13" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q14_dot" valueReference="221" description="Rate of modal coordinate 14" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q15_dot" valueReference="222" description="Rate of modal coordinate 15" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q16_dot" valueReference="223" description="Rate of modal coordinate 16" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q17_dot" valueReference="224" description="Rate of modal coordinate 17" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q18_dot" valueReference="225" description="Rate of modal coordinate 18" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q19_dot" valueReference="226" description="Rate of modal coordinate 19" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q20_dot" valueReference="227" description="Rate of modal coordinate 20" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q21_dot" valueReference="228" description="Rate of modal coordinate 21" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q22_dot" valueReference="229" description="Rate of modal coordinate 22" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q23_dot" valueReference="230" description="Rate of modal coordinate 23" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q24_dot" valueReference="231" description="Rate of modal coordinate 24" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q25_dot" valueReference="232" description="Rate of modal coordinate 25" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q26_dot" valueReference="233" description="Rate of modal coordinate 26" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q27_dot" valueReference="234" description="Rate of modal coordinate 27" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q28_dot" valueReference="235" description="Rate of modal coordinate 28" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q29_dot" valueReference="236" description="Rate of modal coordinate 29" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q30_dot" valueReference="237" description="Rate of modal coordinate 30" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q31_dot" valueReference="238" description="Rate of modal coordinate 31" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q32_dot" valueReference="239" description="Rate of modal coordinate 32" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q33_dot" valueReference="240" description="Rate of modal coordinate 33" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q34_dot" valueReference="241" description="Rate of modal coordinate 34" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q35_dot" valueReference="242" description="Rate of modal coordinate 35" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q36_dot" valueReference="243" description="Rate of modal coordinate 36" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q37_dot" valueReference="244" description="Rate of modal coordinate 37" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q38_dot" valueReference="245" description="Rate of modal coordinate 38" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q39_dot" valueReference="246" description="Rate of modal coordinate 39" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q40_dot" valueReference="247" description="Rate of modal coordinate 40" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q41_dot" valueReference="248" description="Rate of modal coordinate 41" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q42_dot" valueReference="249" description="Rate of modal coordinate 42" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q43_dot" valueReference="250" description="Rate of modal coordinate 43" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q44_dot" valueReference="251" description="Rate of modal coordinate 44" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q45_dot" valueReference="252" description="Rate of modal coordinate 45" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q46_dot" valueReference="253" description="Rate of modal coordinate 46" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q47_dot" valueReference="254" description="Rate of modal coordinate 47" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q48_dot" valueReference="255" description="Rate of modal coordinate 48" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q49_dot" valueReference="256" description="Rate of modal coordinate 49" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q50_dot" valueReference="257" description="Rate of modal coordinate 50" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q51_dot" valueReference="258" description="Rate of modal coordinate 51" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q52_dot" valueReference="259" description="Rate of modal coordinate 52" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q53_dot" valueReference="260" description="Rate of modal coordinate 53" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q54_dot" valueReference="261" description="Rate of modal coordinate 54" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q55_dot" valueReference="262" description="Rate of modal coordinate 55" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q56_dot" valueReference="263" description="Rate of modal coordinate 56" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q57_dot" valueReference="264" description="Rate of modal coordinate 57" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q58_dot" valueReference="265" description="Rate of modal coordinate 58" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q59_dot" valueReference="266" description="Rate of modal coordinate 59" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q60_dot" valueReference="267" description="Rate of modal coordinate 60" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q61_dot" valueReference="268" description="Rate of modal coordinate 61" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q62_dot" valueReference="269" description="Rate of modal coordinate 62" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q63_dot" valueReference="270" description="Rate of modal coordinate 63" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q64_dot" valueReference="271" description="Rate of modal coordinate 64" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q65_dot" valueReference="272" description="Rate of modal coordinate 65" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q66_dot" valueReference="273" description="Rate of modal coordinate 66" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q67_dot" valueReference="274" description="Rate of modal coordinate 67" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q68_dot" valueReference="275" description="Rate of modal coordinate 68" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q69_dot" valueReference="276" description="Rate of modal coordinate 69" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q70_dot" valueReference="277" description="Rate of modal coordinate 70" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q71_dot" valueReference="278" description="Rate of modal coordinate 71" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q72_dot" valueReference="279" description="Rate of modal coordinate 72" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q73_dot" valueReference="280" description="Rate of modal coordinate 73" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q74_dot" valueReference="281" description="Rate of modal coordinate 74" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q75_dot" valueReference="282" description="Rate of modal coordinate 75" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q76_dot" valueReference="283" description="Rate of modal coordinate 76" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q77_dot" valueReference="284" description="Rate of modal coordinate 77" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q78_dot" valueReference="285" description="Rate of modal coordinate 78" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q79_dot" valueReference="286" description="Rate of modal coordinate 79" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q80_dot" valueReference="287" description="Rate of modal coordinate 80" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q81_dot" valueReference="288" description="Rate of modal coordinate 81" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q82_dot" valueReference="289" description="Rate of modal coordinate 82" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q83_dot" valueReference="290" description="Rate of modal coordinate 83" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q84_dot" valueReference="291" description="Rate of modal coordinate 84" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q85_dot" valueReference="292" description="Rate of modal coordinate 85" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q86_dot" valueReference="293" description="Rate of modal coordinate 86" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q87_dot" valueReference="294" description="Rate of modal coordinate 87" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q88_dot" valueReference="295" description="Rate of modal coordinate 88" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q89_dot" valueReference="296" description="Rate of modal coordinate 89" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q90_dot" valueReference="297" description="Rate of modal coordinate 90" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q91_dot" valueReference="298" description="Rate of modal coordinate 91" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q92_dot" valueReference="299" description="Rate of modal coordinate 92" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q93_dot" valueReference="300" description="Rate of modal coordinate 93" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q94_dot" valueReference="301" description="Rate of modal coordinate 94" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q95_dot" valueReference="302" description="Rate of modal coordinate 95" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q96_dot" valueReference="303" description="Rate of modal coordinate 96" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q97_dot" valueReference="304" description="Rate of modal coordinate 97" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q98_dot" valueReference="305" description="Rate of modal coordinate 98" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q99_dot" valueReference="306" description="Rate of modal coordinate 99" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q100_dot" valueReference="307" description="Rate of modal coordinate 100" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="der(q1)" valueReference="308" description="Time derivative of q1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q2)" valueReference="309" description="Time derivative of q2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q3)" valueReference="310" description="Time derivative of q3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q4)" valueReference="311" description="Time derivative of q4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="112" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q5)" valueReference="312" description="Time derivative of q5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="113" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q6)" valueReference="313" description="Time derivative of q6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="114" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q7)" valueReference="314" description="Time derivative of q7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="115" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q8)" valueReference="315" description="Time derivative of q8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="116" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q9)" valueReference="316" description="Time derivative of q9" causality="local" variability="continuous" initial="calculated">
      <Real derivative="117" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q10)" valueReference="317" description="Time derivative of q10" causality="local" variability="continuous" initial="calculated">
      <Real derivative="118" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q11)" valueReference="318" description="Time derivative of q11" causality="local" variability="continuous" initial="calculated">
      <Real derivative="119" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q12)" valueReference="319" description="Time derivative of q12" causality="local" variability="continuous" initial="calculated">
      <Real derivative="120" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q13)" valueReference="320" description="Time derivative of q13" causality="local" variability="continuous" initial="calculated">
      <Real derivative="121" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q14)" valueReference="321" description="Time derivative of q14" causality="local" variability="continuous" initial="calculated">
      <Real derivative="122" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q15)" valueReference="322" description="Time derivative of q15" causality="local" variability="continuous" initial="calculated">
      <Real derivative="123" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q16)" valueReference="323" description="Time derivative of q16" causality="local" variability="continuous" initial="calculated">
      <Real derivative="124" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q17)" valueReference="324" description="Time derivative of q17" causality="local" variability="continuous" initial="calculated">
      <Real derivative="125" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q18)" valueReference="325" description="Time derivative of q18" causality="local" variability="continuous" initial="calculated">
      <Real derivative="126" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q19)" valueReference="326" description="Time derivative of q19" causality="local" variability="continuous" initial="calculated">
      <Real derivative="127" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q20)" valueReference="327" description="Time derivative of q20" causality="local" variability="continuous" initial="calculated">
      <Real derivative="128" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q21)" valueReference="328" description="Time derivative of q21" causality="local" variability="continuous" initial="calculated">
      <Real derivative="129" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q22)" valueReference="329" description="Time derivative of q22" causality="local" variability="continuous" initial="calculated">
      <Real derivative="130" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q23)" valueReference="330" description="Time derivative of q23" causality="local" variability="continuous" initial="calculated">
      <Real derivative="131" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q24)" valueReference="331" description="Time derivative of q24" causality="local" variability="continuous" initial="calculated">
      <Real derivative="132" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q25)" valueReference="332" description="Time derivative of q25" causality="local" variability="continuous" initial="calculated">
      <Real derivative="133" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q26)" valueReference="333" description="Time derivative of q26" causality="local" variability="continuous" initial="calculated">
      <Real derivative="134" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q27)" valueReference="334" description="Time derivative of q27" causality="local" variability="continuous" initial="calculated">
      <Real derivative="135" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q28)" valueReference="335" description="Time derivative of q28" causality="local" variability="continuous" initial="calculated">
      <Real derivative="136" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q29)" valueReference="336" description="Time derivative of q29" causality="local" variability="continuous" initial="calculated">
      <Real derivative="137" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q30)" valueReference="337" description="Time derivative of q30" causality="local" variability="continuous" initial="calculated">
      <Real derivative="138" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q31)" valueReference="338" description="Time derivative of q31" causality="local" variability="continuous" initial="calculated">
      <Real derivative="139" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q32)" valueReference="339" description="Time derivative of q32" causality="local" variability="continuous" initial="calculated">
      <Real derivative="140" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q33)" valueReference="340" description="Time derivative of q33" causality="local" variability="continuous" initial="calculated">
      <Real derivative="141" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q34)" valueReference="341" description="Time derivative of q34" causality="local" variability="continuous" initial="calculated">
      <Real derivative="142" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q35)" valueReference="342" description="Time derivative of q35" causality="local" variability="continuous" initial="calculated">
      <Real derivative="143" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q36)" valueReference="343" description="Time derivative of q36" causality="local" variability="continuous" initial="calculated">
      <Real derivative="144" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q37)" valueReference="344" description="Time derivative of q37" causality="local" variability="continuous" initial="calculated">
      <Real derivative="145" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q38)" valueReference="345" description="Time derivative of q38" causality="local" variability="continuous" initial="calculated">
      <Real derivative="146" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q39)" valueReference="346" description="Time derivative of q39" causality="local" variability="continuous" initial="calculated">
      <Real derivative="147" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q40)" valueReference="347" description="Time derivative of q40" causality="local" variability="continuous" initial="calculated">
      <Real derivative="148" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q41)" valueReference="348" description="Time derivative of q41" causality="local" variability="continuous" initial="calculated">
      <Real derivative="149" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q42)" valueReference="349" description="Time derivative of q42" causality="local" variability="continuous" initial="calculated">
      <Real derivative="150" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q43)" valueReference="350" description="Time derivative of q43" causality="local" variability="continuous" initial="calculated">
      <Real derivative="151" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q44)" valueReference="351" description="Time derivative of q44" causality="local" variability="continuous" initial="calculated">
      <Real derivative="152" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q45)" valueReference="352" description="Time derivative of q45" causality="local" variability="continuous" initial="calculated">
      <Real derivative="153" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q46)" valueReference="353" description="Time derivative of q46" causality="local" variability="continuous" initial="calculated">
      <Real derivative="154" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q47)" valueReference="354" description="Time derivative of q47" causality="local" variability="continuous" initial="calculated">
      <Real derivative="155" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q48)" valueReference="355" description="Time derivative of q48" causality="local" variability="continuous" initial="calculated">
      <Real derivative="156" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q49)" valueReference="356" description="Time derivative of q49" causality="local" variability="continuous" initial="calculated">
      <Real derivative="157" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q50)" valueReference="357" description="Time derivative of q50" causality="local" variability="continuous" initial="calculated">
      <Real derivative="158" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q51)" valueReference="358" description="Time derivative of q51" causality="local" variability="continuous" initial="calculated">
      <Real derivative="159" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q52)" valueReference="359" description="Time derivative of q52" causality="local" variability="continuous" initial="calculated">
      <Real derivative="160" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q53)" valueReference="360" description="Time derivative of q53" causality="local" variability="continuous" initial="calculated">
      <Real derivative="161" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q54)" valueReference="361" description="Time derivative of q54" causality="local" variability="continuous" initial="calculated">
      <Real derivative="162" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q55)" valueReference="362" description="Time derivative of q55" causality="local" variability="continuous" initial="calculated">
      <Real derivative="163" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q56)" valueReference="363" description="Time derivative of q56" causality="local" variability="continuous" initial="calculated">
      <Real derivative="164" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q57)" valueReference="364" description="Time derivative of q57" causality="local" variability="continuous" initial="calculated">
      <Real derivative="165" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q58)" valueReference="365" description="Time derivative of q58" causality="local" variability="continuous" initial="calculated">
      <Real derivative="166" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q59)" valueReference="366" description="Time derivative of q59" causality="local" variability="continuous" initial="calculated">
      <Real derivative="167" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q60)" valueReference="367" description="Time derivative of q60" causality="local" variability="continuous" initial="calculated">
      <Real derivative="168" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q61)" valueReference="368" description="Time derivative of q61" causality="local" variability="continuous" initial="calculated">
      <Real derivative="169" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q62)" valueReference="369" description="Time derivative of q62" causality="local" variability="continuous" initial="calculated">
      <Real derivative="170" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q63)" valueReference="370" description="Time derivative of q63" causality="local" variability="continuous" initial="calculated">
      <Real derivative="171" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q64)" valueReference="371" description="Time derivative of q64" causality="local" variability="continuous" initial="calculated">
      <Real derivative="172" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q65)" valueReference="372" description="Time derivative of q65" causality="local" variability="continuous" initial="calculated">
      <Real derivative="173" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q66)" valueReference="373" description="Time derivative of q66" causality="local" variability="continuous" initial="calculated">
      <Real derivative="174" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q67)" valueReference="374" description="Time derivative of q67" causality="local" variability="continuous" initial="calculated">
      <Real derivative="175" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q68)" valueReference="375" description="Time derivative of q68" causality="local" variability="continuous" initial="calculated">
      <Real derivative="176" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q69)" valueReference="376" description="Time derivative of q69" causality="local" variability="continuous" initial="calculated">
      <Real derivative="177" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q70)" valueReference="377" description="Time derivative of q70" causality="local" variability="continuous" initial="calculated">
      <Real derivative="178" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q71)" valueReference="378" description="Time derivative of q71" causality="local" variability="continuous" initial="calculated">
      <Real derivative="179" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q72)" valueReference="379" description="Time derivative of q72" causality="local" variability="continuous" initial="calculated">
      <Real derivative="180" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q73)" valueReference="380" description="Time derivative of q73" causality="local" variability="continuous" initial="calculated">
      <Real derivative="181" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q74)" valueReference="381" description="Time derivative of q74" causality="local" variability="continuous" initial="calculated">
      <Real derivative="182" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q75)" valueReference="382" description="Time derivative of q75" causality="local" variability="continuous" initial="calculated">
      <Real derivative="183" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q76)" valueReference="383" description="Time derivative of q76" causality="local" variability="continuous" initial="calculated">
      <Real derivative="184" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q77)" valueReference="384" description="Time derivative of q77" causality="local" variability="continuous" initial="calculated">
      <Real derivative="185" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q78)" valueReference="385" description="Time derivative of q78" causality="local" variability="continuous" initial="calculated">
      <Real derivative="186" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q79)" valueReference="386" description="Time derivative of q79" causality="local" variability="continuous" initial="calculated">
      <Real derivative="187" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q80)" valueReference="387" description="Time derivative of q80" causality="local" variability="continuous" initial="calculated">
      <Real derivative="188" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q81)" valueReference="388" description="Time derivative of q81" causality="local" variability="continuous" initial="calculated">
      <Real derivative="189" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q82)" valueReference="389" description="Time derivative of q82" causality="local" variability="continuous" initial="calculated">
      <Real derivative="190" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q83)" valueReference="390" description="Time derivative of q83" causality="local" variability="continuous" initial="calculated">
      <Real derivative="191" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q84)" valueReference="391" description="Time derivative of q84" causality="local" variability="continuous" initial="calculated">
      <Real derivative="192" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q85)" valueReference="392" description="Time derivative of q85" causality="local" variability="continuous" initial="calculated">
      <Real derivative="193" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q86)" valueReference="393" description="Time derivative of q86" causality="local" variability="continuous" initial="calculated">
      <Real derivative="194" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q87)" valueReference="394" description="Time derivative of q87" causality="local" variability="continuous" initial="calculated">
      <Real derivative="195" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q88)" valueReference="395" description="Time derivative of q88" causality="local" variability="continuous" initial="calculated">
      <Real derivative="196" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q89)" valueReference="396" description="Time derivative of q89" causality="local" variability="continuous" initial="calculated">
      <Real derivative="197" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q90)" valueReference="397" description="Time derivative of q90" causality="local" variability="continuous" initial="calculated">
      <Real derivative="198" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q91)" valueReference="398" description="Time derivative of q91" causality="local" variability="continuous" initial="calculated">
      <Real derivative="199" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q92)" valueReference="399" description="Time derivative of q92" causality="local" variability="continuous" initial="calculated">
      <Real derivative="200" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q93)" valueReference="400" description="Time derivative of q93" causality="local" variability="continuous" initial="calculated">
      <Real derivative="201" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q94)" valueReference="401" description="Time derivative of q94" causality="local" variability="continuous" initial="calculated">
      <Real derivative="202" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q95)" valueReference="402" description="Time derivative of q95" causality="local" variability="continuous" initial="calculated">
      <Real derivative="203" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q96)" valueReference="403" description="Time derivative of q96" causality="local" variability="continuous" initial="calculated">
      <Real derivative="204" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q97)" valueReference="404" description="Time derivative of q97" causality="local" variability="continuous" initial="calculated">
      <Real derivative="205" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q98)" valueReference="405" description="Time derivative of q98" causality="local" variability="continuous" initial="calculated">
      <Real derivative="206" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q99)" valueReference="406" description="Time derivative of q99" causality="local" variability="continuous" initial="calculated">
      <Real derivative="207" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q100)" valueReference="407" description="Time derivative of q100" causality="local" variability="continuous" initial="calculated">
      <Real derivative="208" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q1_dot)" valueReference="408" description="Time derivative of q1_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="209" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q2_dot)" valueReference="409" description="Time derivative of q2_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="210" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q3_dot)" valueReference="410" description="Time derivative of q3_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="211" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q4_dot)" valueReference="411" description="Time derivative of q4_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="212" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q5_dot)" valueReference="412" description="Time derivative of q5_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="213" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q6_dot)" valueReference="413" description="Time derivative of q6_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="214" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q7_dot)" valueReference="414" description="Time derivative of q7_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="215" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q8_dot)" valueReference="415" description="Time derivative of q8_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="216" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q9_dot)" valueReference="416" description="Time derivative of q9_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="217" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q10_dot)" valueReference="417" description="Time derivative of q10_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="218" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q11_dot)" valueReference="418" description="Time derivative of q11_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="219" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q12_dot)" valueReference="419" description="Time derivative of q12_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="220" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q13_dot)" valueReference="420" description="Time derivative of q13_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="221" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q14_dot)" valueReference="421" description="Time derivative of q14_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="222" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q15_dot)" valueReference="422" description="Time derivative of q15_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="223" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q16_dot)" valueReference="423" description="Time derivative of q16_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="224" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q17_dot)" valueReference="424" description="Time derivative of q17_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="225" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q18_dot)" valueReference="425" description="Time derivative of q18_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="226" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q19_dot)" valueReference="426" description="Time derivative of q19_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="227" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q20_dot)" valueReference="427" description="Time derivative of q20_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="228" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q21_dot)" valueReference="428" description="Time derivative of q21_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="229" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q22_dot)" valueReference="429" description="Time derivative of q22_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="230" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q23_dot)" valueReference="430" description="Time derivative of q23_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="231" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q24_dot)" valueReference="431" description="Time derivative of q24_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="232" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q25_dot)" valueReference="432" description="Time derivative of q25_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="233" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q26_dot)" valueReference="433" description="Time derivative of q26_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="234" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q27_dot)" valueReference="434" description="Time derivative of q27_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="235" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q28_dot)" valueReference="435" description="Time derivative of q28_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="236" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q29_dot)" valueReference="436" description="Time derivative of q29_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="237" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q30_dot)" valueReference="437" description="Time derivative of q30_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="238" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q31_dot)" valueReference="438" description="Time derivative of q31_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="239" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q32_dot)" valueReference="439" description="Time derivative of q32_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="240" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q33_dot)" valueReference="440" description="Time derivative of q33_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="241" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q34_dot)" valueReference="441" description="Time derivative of q34_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="242" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q35_dot)" valueReference="442" description="Time derivative of q35_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="243" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q36_dot)" valueReference="443" description="Time derivative of q36_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="244" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q37_dot)" valueReference="444" description="Time derivative of q37_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="245" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q38_dot)" valueReference="445" description="Time derivative of q38_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="246" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q39_dot)" valueReference="446" description="Time derivative of q39_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="247" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q40_dot)" valueReference="447" description="Time derivative of q40_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="248" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q41_dot)" valueReference="448" description="Time derivative of q41_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="249" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q42_dot)" valueReference="449" description="Time derivative of q42_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="250" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q43_dot)" valueReference="450" description="Time derivative of q43_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="251" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q44_dot)" valueReference="451" description="Time derivative of q44_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="252" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q45_dot)" valueReference="452" description="Time derivative of q45_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="253" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q46_dot)" valueReference="453" description="Time derivative of q46_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="254" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q47_dot)" valueReference="454" description="Time derivative of q47_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="255" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q48_dot)" valueReference="455" description="Time derivative of q48_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="256" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q49_dot)" valueReference="456" description="Time derivative of q49_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="257" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q50_dot)" valueReference="457" description="Time derivative of q50_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="258" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q51_dot)" valueReference="458" description="Time derivative of q51_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="259" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q52_dot)" valueReference="459" description="Time derivative of q52_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="260" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q53_dot)" valueReference="460" description="Time derivative of q53_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="261" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q54_dot)" valueReference="461" description="Time derivative of q54_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="262" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q55_dot)" valueReference="462" description="Time derivative of q55_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="263" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q56_dot)" valueReference="463" description="Time derivative of q56_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="264" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q57_dot)" valueReference="464" description="Time derivative of q57_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="265" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q58_dot)" valueReference="465" description="Time derivative of q58_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="266" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q59_dot)" valueReference="466" description="Time derivative of q59_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="267" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q60_dot)" valueReference="467" description="Time derivative of q60_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="268" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q61_dot)" valueReference="468" description="Time derivative of q61_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="269" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q62_dot)" valueReference="469" description="Time derivative of q62_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="270" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q63_dot)" valueReference="470" description="Time derivative of q63_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="271" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q64_dot)" valueReference="471" description="Time derivative of q64_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="272" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q65_dot)" valueReference="472" description="Time derivative of q65_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="273" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q66_dot)" valueReference="473" description="Time derivative of q66_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="274" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q67_dot)" valueReference="474" description="Time derivative of q67_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="275" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q68_dot)" valueReference="475" description="Time derivative of q68_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="276" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q69_dot)" valueReference="476" description="Time derivative of q69_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="277" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q70_dot)" valueReference="477" description="Time derivative of q70_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="278" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q71_dot)" valueReference="478" description="Time derivative of q71_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="279" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q72_dot)" valueReference="479" description="Time derivative of q72_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="280" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q73_dot)" valueReference="480" description="Time derivative of q73_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="281" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q74_dot)" valueReference="481" description="Time derivative of q74_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="282" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q75_dot)" valueReference="482" description="Time derivative of q75_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="283" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q76_dot)" valueReference="483" description="Time derivative of q76_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="284" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q77_dot)" valueReference="484" description="Time derivative of q77_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="285" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q78_dot)" valueReference="485" description="Time derivative of q78_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="286" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q79_dot)" valueReference="486" description="Time derivative of q79_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="287" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q80_dot)" valueReference="487" description="Time derivative of q80_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="288" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q81_dot)" valueReference="488" description="Time derivative of q81_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="289" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q82_dot)" valueReference="489" description="Time derivative of q82_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="290" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q83_dot)" valueReference="490" description="Time derivative of q83_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="291" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q84_dot)" valueReference="491" description="Time derivative of q84_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="292" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q85_dot)" valueReference="492" description="Time derivative of q85_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="293" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q86_dot)" valueReference="493" description="Time derivative of q86_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="294" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q87_dot)" valueReference="494" description="Time derivative of q87_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="295" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q88_dot)" valueReference="495" description="Time derivative of q88_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="296" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q89_dot)" valueReference="496" description="Time derivative of q89_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="297" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q90_dot)" valueReference="497" description="Time derivative of q90_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="298" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q91_dot)" valueReference="498" description="Time derivative of q91_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="299" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q92_dot)" valueReference="499" description="Time derivative of q92_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="300" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q93_dot)" valueReference="500" description="Time derivative of q93_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="301" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q94_dot)" valueReference="501" description="Time derivative of q94_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="302" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q95_dot)" valueReference="502" description="Time derivative of q95_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="303" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q96_dot)" valueReference="503" description="Time derivative of q96_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="304" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q97_dot)" valueReference="504" description="Time derivative of q97_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="305" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q98_dot)" valueReference="505" description="Time derivative of q98_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="306" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q99_dot)" valueReference="506" description="Time derivative of q99_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="307" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q100_dot)" valueReference="507" description="Time derivative of q100_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="308" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="effect1" valueReference="508" description="Load effect 1 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[0] in its unit and sign convention (0 if it has fewer); the beam&apos;s M_out: bending moment at x_out, N·m, sagging positive (sections = N: the moment at the first of N sections); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect2" valueReference="509" description="Load effect 2 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[1] in its unit and sign convention (0 if it has fewer); the beam&apos;s V_out: shear force at x_out, N, V = dM/dx (sections = N: the moment at the second section); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect3" valueReference="510" description="Load effect 3 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[2] in its unit and sign convention (0 if it has fewer); the beam&apos;s R_left: left support reaction, N, upward (sections = N: the moment at the third section); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect4" valueReference="511" description="Load effect 4 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[3] in its unit and sign convention (0 if it has fewer); the beam&apos;s R_right: right support reaction, N, upward (sections = N: the moment at the fourth section); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect5" valueReference="512" description="Load effect 5 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[4] in its unit and sign convention (0 if it has fewer); the beam&apos;s 0 (sections = N: the moment at a further section, N·m); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect6" valueReference="513" description="Load effect 6 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[5] in its unit and sign convention (0 if it has fewer); the beam&apos;s 0 (sections = N: the moment at a further section, N·m); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect7" valueReference="514" description="Load effect 7 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[6] in its unit and sign convention (0 if it has fewer); the beam&apos;s 0 (sections = N: the moment at a further section, N·m); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="effect8" valueReference="515" description="Load effect 8 by the mode-acceleration method (exact in statics: Σ influence·F plus the modes&apos; dynamic part): a modes file&apos;s effects[7] in its unit and sign convention (0 if it has fewer); the beam&apos;s 0 (sections = N: the moment at a further section, N·m); see the documentation" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sections" valueReference="516" description="The beam&apos;s effects: 0, M_out and V_out at x_out, R_left and R_right (effect1..effect4); 1 to 8, the sagging moment at that many sections k·L/(N+1) of the span (effect1..effectN, an envelope). A modes file gives its own effects" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="65" dependencies="33 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="34 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="35 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="36 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="37 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="38 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="39 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="40 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="41 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="42 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="43 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="44 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="45 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="46 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="47 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="48 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="49 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="50 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="51 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="52 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="53 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="54 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="55 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="56 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="57 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="58 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="59 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="60 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="61 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="62 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="63 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="509" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="511" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="513" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="515" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="516" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="309" dependencies="209" dependenciesKind="dependent"/>
      <Unknown index="310" dependencies="210" dependenciesKind="dependent"/>
      <Unknown index="311" dependencies="211" dependenciesKind="dependent"/>
      <Unknown index="312" dependencies="212" dependenciesKind="dependent"/>
      <Unknown index="313" dependencies="213" dependenciesKind="dependent"/>
      <Unknown index="314" dependencies="214" dependenciesKind="dependent"/>
      <Unknown index="315" dependencies="215" dependenciesKind="dependent"/>
      <Unknown index="316" dependencies="216" dependenciesKind="dependent"/>
      <Unknown index="317" dependencies="217" dependenciesKind="dependent"/>
      <Unknown index="318" dependencies="218" dependenciesKind="dependent"/>
      <Unknown index="319" dependencies="219" dependenciesKind="dependent"/>
      <Unknown index="320" dependencies="220" dependenciesKind="dependent"/>
      <Unknown index="321" dependencies="221" dependenciesKind="dependent"/>
      <Unknown index="322" dependencies="222" dependenciesKind="dependent"/>
      <Unknown index="323" dependencies="223" dependenciesKind="dependent"/>
      <Unknown index="324" dependencies="224" dependenciesKind="dependent"/>
      <Unknown index="325" dependencies="225" dependenciesKind="dependent"/>
      <Unknown index="326" dependencies="226" dependenciesKind="dependent"/>
      <Unknown index="327" dependencies="227" dependenciesKind="dependent"/>
      <Unknown index="328" dependencies="228" dependenciesKind="dependent"/>
      <Unknown index="329" dependencies="229" dependenciesKind="dependent"/>
      <Unknown index="330" dependencies="230" dependenciesKind="dependent"/>
      <Unknown index="331" dependencies="231" dependenciesKind="dependent"/>
      <Unknown index="332" dependencies="232" dependenciesKind="dependent"/>
      <Unknown index="333" dependencies="233" dependenciesKind="dependent"/>
      <Unknown index="334" dependencies="234" dependenciesKind="dependent"/>
      <Unknown index="335" dependencies="235" dependenciesKind="dependent"/>
      <Unknown index="336" dependencies="236" dependenciesKind="dependent"/>
      <Unknown index="337" dependencies="237" dependenciesKind="dependent"/>
      <Unknown index="338" dependencies="238" dependenciesKind="dependent"/>
      <Unknown index="339" dependencies="239" dependenciesKind="dependent"/>
      <Unknown index="340" dependencies="240" dependenciesKind="dependent"/>
      <Unknown index="341" dependencies="241" dependenciesKind="dependent"/>
      <Unknown index="342" dependencies="242" dependenciesKind="dependent"/>
      <Unknown index="343" dependencies="243" dependenciesKind="dependent"/>
      <Unknown index="344" dependencies="244" dependenciesKind="dependent"/>
      <Unknown index="345" dependencies="245" dependenciesKind="dependent"/>
      <Unknown index="346" dependencies="246" dependenciesKind="dependent"/>
      <Unknown index="347" dependencies="247" dependenciesKind="dependent"/>
      <Unknown index="348" dependencies="248" dependenciesKind="dependent"/>
      <Unknown index="349" dependencies="249" dependenciesKind="dependent"/>
      <Unknown index="350" dependencies="250" dependenciesKind="dependent"/>
      <Unknown index="351" dependencies="251" dependenciesKind="dependent"/>
      <Unknown index="352" dependencies="252" dependenciesKind="dependent"/>
      <Unknown index="353" dependencies="253" dependenciesKind="dependent"/>
      <Unknown index="354" dependencies="254" dependenciesKind="dependent"/>
      <Unknown index="355" dependencies="255" dependenciesKind="dependent"/>
      <Unknown index="356" dependencies="256" dependenciesKind="dependent"/>
      <Unknown index="357" dependencies="257" dependenciesKind="dependent"/>
      <Unknown index="358" dependencies="258" dependenciesKind="dependent"/>
      <Unknown index="359" dependencies="259" dependenciesKind="dependent"/>
      <Unknown index="360" dependencies="260" dependenciesKind="dependent"/>
      <Unknown index="361" dependencies="261" dependenciesKind="dependent"/>
      <Unknown index="362" dependencies="262" dependenciesKind="dependent"/>
      <Unknown index="363" dependencies="263" dependenciesKind="dependent"/>
      <Unknown index="364" dependencies="264" dependenciesKind="dependent"/>
      <Unknown index="365" dependencies="265" dependenciesKind="dependent"/>
      <Unknown index="366" dependencies="266" dependenciesKind="dependent"/>
      <Unknown index="367" dependencies="267" dependenciesKind="dependent"/>
      <Unknown index="368" dependencies="268" dependenciesKind="dependent"/>
      <Unknown index="369" dependencies="269" dependenciesKind="dependent"/>
      <Unknown index="370" dependencies="270" dependenciesKind="dependent"/>
      <Unknown index="371" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="372" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="373" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="374" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="375" dependencies="275" dependenciesKind="dependent"/>
      <Unknown index="376" dependencies="276" dependenciesKind="dependent"/>
      <Unknown index="377" dependencies="277" dependenciesKind="dependent"/>
      <Unknown index="378" dependencies="278" dependenciesKind="dependent"/>
      <Unknown index="379" dependencies="279" dependenciesKind="dependent"/>
      <Unknown index="380" dependencies="280" dependenciesKind="dependent"/>
      <Unknown index="381" dependencies="281" dependenciesKind="dependent"/>
      <Unknown index="382" dependencies="282" dependenciesKind="dependent"/>
      <Unknown index="383" dependencies="283" dependenciesKind="dependent"/>
      <Unknown index="384" dependencies="284" dependenciesKind="dependent"/>
      <Unknown index="385" dependencies="285" dependenciesKind="dependent"/>
      <Unknown index="386" dependencies="286" dependenciesKind="dependent"/>
      <Unknown index="387" dependencies="287" dependenciesKind="dependent"/>
      <Unknown index="388" dependencies="288" dependenciesKind="dependent"/>
      <Unknown index="389" dependencies="289" dependenciesKind="dependent"/>
      <Unknown index="390" dependencies="290" dependenciesKind="dependent"/>
      <Unknown index="391" dependencies="291" dependenciesKind="dependent"/>
      <Unknown index="392" dependencies="292" dependenciesKind="dependent"/>
      <Unknown index="393" dependencies="293" dependenciesKind="dependent"/>
      <Unknown index="394" dependencies="294" dependenciesKind="dependent"/>
      <Unknown index="395" dependencies="295" dependenciesKind="dependent"/>
      <Unknown index="396" dependencies="296" dependenciesKind="dependent"/>
      <Unknown index="397" dependencies="297" dependenciesKind="dependent"/>
      <Unknown index="398" dependencies="298" dependenciesKind="dependent"/>
      <Unknown index="399" dependencies="299" dependenciesKind="dependent"/>
      <Unknown index="400" dependencies="300" dependenciesKind="dependent"/>
      <Unknown index="401" dependencies="301" dependenciesKind="dependent"/>
      <Unknown index="402" dependencies="302" dependenciesKind="dependent"/>
      <Unknown index="403" dependencies="303" dependenciesKind="dependent"/>
      <Unknown index="404" dependencies="304" dependenciesKind="dependent"/>
      <Unknown index="405" dependencies="305" dependenciesKind="dependent"/>
      <Unknown index="406" dependencies="306" dependenciesKind="dependent"/>
      <Unknown index="407" dependencies="307" dependenciesKind="dependent"/>
      <Unknown index="408" dependencies="308" dependenciesKind="dependent"/>
      <Unknown index="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 209" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 110 210" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 111 211" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 112 212" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 113 213" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 114 214" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="415" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 115 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 116 216" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 117 217" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 118 218" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 119 219" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 120 220" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 121 221" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 122 222" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 123 223" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 124 224" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 125 225" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 126 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 127 227" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 128 228" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 129 229" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 130 230" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="431" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 131 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 132 232" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 133 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 134 234" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 135 235" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 136 236" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 137 237" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 138 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 139 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 140 240" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 141 241" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 142 242" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 143 243" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 144 244" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 145 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 146 246" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="447" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 147 247" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 148 248" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="449" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 149 249" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 150 250" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 151 251" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 152 252" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="453" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 153 253" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 154 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="455" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 155 255" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 156 256" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 157 257" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 158 258" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 159 259" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 160 260" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 161 261" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 162 262" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 163 263" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 164 264" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 165 265" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 166 266" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 167 267" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 168 268" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 169 269" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 170 270" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 171 271" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 172 272" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 173 273" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 174 274" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 175 275" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 176 276" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 177 277" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 178 278" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 179 279" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 180 280" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 181 281" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 182 282" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 183 283" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 184 284" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 185 285" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 186 286" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 187 287" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 188 288" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 189 289" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 190 290" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 191 291" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 192 292" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 193 293" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 194 294" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 195 295" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 196 296" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 197 297" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 198 298" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 199 299" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 200 300" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 201 301" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 202 302" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="503" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 203 303" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 204 304" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="505" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 205 305" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 206 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="507" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 207 307" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 208 308" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="105"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
