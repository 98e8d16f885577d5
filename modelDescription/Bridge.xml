<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Bridge" guid="{77590928-e942-177e-9e39-288ccd652107}" description="Simply supported Euler-Bernoulli beam by modal superposition under up to 32 moving loads (8 trucks), for coupling with TimberTruck" version="0.1.0" generationTool="TimberTruck cargo xtask" variableNamingConvention="flat" numberOfEventIndicators="0">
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
    <ScalarVariable name="w_mid" valueReference="96" description="Midspan deflection, m, downward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="M_mid" valueReference="97" description="Midspan bending moment, N·m, sagging positive: the exact static moment of the current loads plus the modal dynamic part (mode-acceleration method)" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="n_modes" valueReference="103" description="Number of modes, 1 to 20" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10"/>
    </ScalarVariable>
    <ScalarVariable name="f1" valueReference="104" description="First natural frequency, Hz" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="q1" valueReference="105" description="Modal coordinate 1 (midspan-scaled deflection of mode 1), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q2" valueReference="106" description="Modal coordinate 2 (midspan-scaled deflection of mode 2), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q3" valueReference="107" description="Modal coordinate 3 (midspan-scaled deflection of mode 3), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q4" valueReference="108" description="Modal coordinate 4 (midspan-scaled deflection of mode 4), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q5" valueReference="109" description="Modal coordinate 5 (midspan-scaled deflection of mode 5), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q6" valueReference="110" description="Modal coordinate 6 (midspan-scaled deflection of mode 6), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q7" valueReference="111" description="Modal coordinate 7 (midspan-scaled deflection of mode 7), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q8" valueReference="112" description="Modal coordinate 8 (midspan-scaled deflection of mode 8), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q9" valueReference="113" description="Modal coordinate 9 (midspan-scaled deflection of mode 9), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q10" valueReference="114" description="Modal coordinate 10 (midspan-scaled deflection of mode 10), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q11" valueReference="115" description="Modal coordinate 11 (midspan-scaled deflection of mode 11), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q12" valueReference="116" description="Modal coordinate 12 (midspan-scaled deflection of mode 12), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q13" valueReference="117" description="Modal coordinate 13 (midspan-scaled deflection of mode 13), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q14" valueReference="118" description="Modal coordinate 14 (midspan-scaled deflection of mode 14), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q15" valueReference="119" description="Modal coordinate 15 (midspan-scaled deflection of mode 15), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q16" valueReference="120" description="Modal coordinate 16 (midspan-scaled deflection of mode 16), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q17" valueReference="121" description="Modal coordinate 17 (midspan-scaled deflection of mode 17), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q18" valueReference="122" description="Modal coordinate 18 (midspan-scaled deflection of mode 18), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q19" valueReference="123" description="Modal coordinate 19 (midspan-scaled deflection of mode 19), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q20" valueReference="124" description="Modal coordinate 20 (midspan-scaled deflection of mode 20), m, downward" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q1_dot" valueReference="125" description="Rate of modal coordinate 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q2_dot" valueReference="126" description="Rate of modal coordinate 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q3_dot" valueReference="127" description="Rate of modal coordinate 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q4_dot" valueReference="128" description="Rate of modal coordinate 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q5_dot" valueReference="129" description="Rate of modal coordinate 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q6_dot" valueReference="130" description="Rate of modal coordinate 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q7_dot" valueReference="131" description="Rate of modal coordinate 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q8_dot" valueReference="132" description="Rate of modal coordinate 8" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q9_dot" valueReference="133" description="Rate of modal coordinate 9" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q10_dot" valueReference="134" description="Rate of modal coordinate 10" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q11_dot" valueReference="135" description="Rate of modal coordinate 11" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q12_dot" valueReference="136" description="Rate of modal coordinate 12" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q13_dot" valueReference="137" description="Rate of modal coordinate 13" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q14_dot" valueReference="138" description="Rate of modal coordinate 14" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q15_dot" valueReference="139" description="Rate of modal coordinate 15" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q16_dot" valueReference="140" description="Rate of modal coordinate 16" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q17_dot" valueReference="141" description="Rate of modal coordinate 17" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q18_dot" valueReference="142" description="Rate of modal coordinate 18" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q19_dot" valueReference="143" description="Rate of modal coordinate 19" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q20_dot" valueReference="144" description="Rate of modal coordinate 20" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="der(q1)" valueReference="145" description="Time derivative of q1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="106" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q2)" valueReference="146" description="Time derivative of q2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="107" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q3)" valueReference="147" description="Time derivative of q3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="108" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q4)" valueReference="148" description="Time derivative of q4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q5)" valueReference="149" description="Time derivative of q5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q6)" valueReference="150" description="Time derivative of q6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q7)" valueReference="151" description="Time derivative of q7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="112" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q8)" valueReference="152" description="Time derivative of q8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="113" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q9)" valueReference="153" description="Time derivative of q9" causality="local" variability="continuous" initial="calculated">
      <Real derivative="114" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q10)" valueReference="154" description="Time derivative of q10" causality="local" variability="continuous" initial="calculated">
      <Real derivative="115" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q11)" valueReference="155" description="Time derivative of q11" causality="local" variability="continuous" initial="calculated">
      <Real derivative="116" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q12)" valueReference="156" description="Time derivative of q12" causality="local" variability="continuous" initial="calculated">
      <Real derivative="117" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q13)" valueReference="157" description="Time derivative of q13" causality="local" variability="continuous" initial="calculated">
      <Real derivative="118" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q14)" valueReference="158" description="Time derivative of q14" causality="local" variability="continuous" initial="calculated">
      <Real derivative="119" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q15)" valueReference="159" description="Time derivative of q15" causality="local" variability="continuous" initial="calculated">
      <Real derivative="120" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q16)" valueReference="160" description="Time derivative of q16" causality="local" variability="continuous" initial="calculated">
      <Real derivative="121" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q17)" valueReference="161" description="Time derivative of q17" causality="local" variability="continuous" initial="calculated">
      <Real derivative="122" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q18)" valueReference="162" description="Time derivative of q18" causality="local" variability="continuous" initial="calculated">
      <Real derivative="123" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q19)" valueReference="163" description="Time derivative of q19" causality="local" variability="continuous" initial="calculated">
      <Real derivative="124" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q20)" valueReference="164" description="Time derivative of q20" causality="local" variability="continuous" initial="calculated">
      <Real derivative="125" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q1_dot)" valueReference="165" description="Time derivative of q1_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="126" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q2_dot)" valueReference="166" description="Time derivative of q2_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="127" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q3_dot)" valueReference="167" description="Time derivative of q3_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="128" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q4_dot)" valueReference="168" description="Time derivative of q4_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="129" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q5_dot)" valueReference="169" description="Time derivative of q5_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="130" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q6_dot)" valueReference="170" description="Time derivative of q6_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="131" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q7_dot)" valueReference="171" description="Time derivative of q7_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="132" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q8_dot)" valueReference="172" description="Time derivative of q8_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="133" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q9_dot)" valueReference="173" description="Time derivative of q9_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="134" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q10_dot)" valueReference="174" description="Time derivative of q10_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="135" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q11_dot)" valueReference="175" description="Time derivative of q11_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="136" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q12_dot)" valueReference="176" description="Time derivative of q12_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="137" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q13_dot)" valueReference="177" description="Time derivative of q13_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="138" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q14_dot)" valueReference="178" description="Time derivative of q14_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="139" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q15_dot)" valueReference="179" description="Time derivative of q15_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="140" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q16_dot)" valueReference="180" description="Time derivative of q16_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="141" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q17_dot)" valueReference="181" description="Time derivative of q17_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="142" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q18_dot)" valueReference="182" description="Time derivative of q18_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="143" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q19_dot)" valueReference="183" description="Time derivative of q19_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="144" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q20_dot)" valueReference="184" description="Time derivative of q20_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="145" unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="65" dependencies="33 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="34 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="35 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="36 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="37 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="38 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="39 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="40 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="41 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="42 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="43 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="44 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="45 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="46 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="47 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="48 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="49 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="50 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="51 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="52 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="53 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="54 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="55 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="56 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="57 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="58 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="59 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="60 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="61 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="62 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="63 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="64 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="146" dependencies="126" dependenciesKind="dependent"/>
      <Unknown index="147" dependencies="127" dependenciesKind="dependent"/>
      <Unknown index="148" dependencies="128" dependenciesKind="dependent"/>
      <Unknown index="149" dependencies="129" dependenciesKind="dependent"/>
      <Unknown index="150" dependencies="130" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="152" dependencies="132" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="133" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="134" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="135" dependenciesKind="dependent"/>
      <Unknown index="156" dependencies="136" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="137" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="138" dependenciesKind="dependent"/>
      <Unknown index="159" dependencies="139" dependenciesKind="dependent"/>
      <Unknown index="160" dependencies="140" dependenciesKind="dependent"/>
      <Unknown index="161" dependencies="141" dependenciesKind="dependent"/>
      <Unknown index="162" dependencies="142" dependenciesKind="dependent"/>
      <Unknown index="163" dependencies="143" dependenciesKind="dependent"/>
      <Unknown index="164" dependencies="144" dependenciesKind="dependent"/>
      <Unknown index="165" dependencies="145" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 106 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 107 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 108 128" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 109 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 110 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 111 131" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 112 132" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 113 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 114 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 115 135" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 116 136" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 117 137" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 118 138" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 119 139" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 120 140" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 121 141" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 122 142" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 123 143" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 124 144" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 125 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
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
      <Unknown index="106"/>
      <Unknown index="107"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
