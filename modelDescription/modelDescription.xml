<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TimberTruck" guid="{a1f267f2-0443-787d-ed05-e068f805ee04}" description="Dynamic tyre contact forces of a timber truck + drawbar + trailer (half vehicle, 20-state linear model of the TME180 2025 report) for bridge studies" version="0.1.0" generationTool="TimberTruck 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="4">
  <ModelExchange modelIdentifier="TimberTruck" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TimberTruck" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="0.000001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="kN.s/m" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, contact (state) events and time events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error, with the reason (always reported)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="8" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="z1" valueReference="0" description="Road height under the truck front axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous">
      <Real unit="m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="1" description="Road height under the truck rear axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous">
      <Real unit="m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z3" valueReference="2" description="Road height under the trailer front axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous">
      <Real unit="m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z4" valueReference="3" description="Road height under the trailer rear axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous">
      <Real unit="m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F1" valueReference="4" description="Tyre contact force of the truck front axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="5" description="Tyre contact force of the truck rear axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3" valueReference="6" description="Tyre contact force of the trailer front axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4" valueReference="7" description="Tyre contact force of the trailer rear axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F_total" valueReference="8" description="Sum of the four contact forces, positive in compression" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="9" description="Road coordinate of the truck front axle group: x_start + Vx·(t − t_start) − s1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="10" description="Road coordinate of the truck rear axle group: x_start + Vx·(t − t_start) − s2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="11" description="Road coordinate of the trailer front axle group: x_start + Vx·(t − t_start) − s3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x4" valueReference="12" description="Road coordinate of the trailer rear axle group: x_start + Vx·(t − t_start) − s4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="13" description="Truck body heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="phi1" valueReference="14" description="Truck body pitch, positive nose down (front end lowered), from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Y" valueReference="15" description="Trailer body heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="phi2" valueReference="16" description="Trailer body pitch, positive nose down, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="17" description="Drawbar heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="phi3" valueReference="18" description="Drawbar pitch, positive nose down, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="y1" valueReference="19" description="Truck front axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="y2" valueReference="20" description="Truck rear axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="y3" valueReference="21" description="Trailer front axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="y4" valueReference="22" description="Trailer rear axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="road1" valueReference="23" description="Road height under the truck front axle group as its tyre sees it (built-in road, averaged over contact_length) plus z1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road2" valueReference="24" description="Road height under the truck rear axle group as its tyre sees it (built-in road, averaged over contact_length) plus z2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road3" valueReference="25" description="Road height under the trailer front axle group as its tyre sees it (built-in road, averaged over contact_length) plus z3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road4" valueReference="26" description="Road height under the trailer rear axle group as its tyre sees it (built-in road, averaged over contact_length) plus z4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact1" valueReference="27" description="Whether the truck front axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="contact2" valueReference="28" description="Whether the truck rear axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="contact3" valueReference="29" description="Whether the trailer front axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="contact4" valueReference="30" description="Whether the trailer rear axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Csf" valueReference="31" description="Truck front suspension stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="Dsf" valueReference="32" description="Truck front suspension damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="12000"/>
    </ScalarVariable>
    <ScalarVariable name="Csr" valueReference="33" description="Truck rear suspension stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="Dsr" valueReference="34" description="Truck rear suspension damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="36000"/>
    </ScalarVariable>
    <ScalarVariable name="Csft" valueReference="35" description="Trailer front suspension stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="Dsft" valueReference="36" description="Trailer front suspension damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="26000"/>
    </ScalarVariable>
    <ScalarVariable name="Csrt" valueReference="37" description="Trailer rear suspension stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="750000"/>
    </ScalarVariable>
    <ScalarVariable name="Dsrt" valueReference="38" description="Trailer rear suspension damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="39000"/>
    </ScalarVariable>
    <ScalarVariable name="Csd" valueReference="39" description="Drawbar joint stiffness (each of the two joints)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="6000000"/>
    </ScalarVariable>
    <ScalarVariable name="Dsd" valueReference="40" description="Drawbar joint damping (each of the two joints)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="Cwf" valueReference="41" description="Truck front axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="850000"/>
    </ScalarVariable>
    <ScalarVariable name="Dwf" valueReference="42" description="Truck front axle group tyre damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Cwr" valueReference="43" description="Truck rear axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="2550000"/>
    </ScalarVariable>
    <ScalarVariable name="Dwr" valueReference="44" description="Truck rear axle group tyre damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Cwtf" valueReference="45" description="Trailer front axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1700000"/>
    </ScalarVariable>
    <ScalarVariable name="Dwtf" valueReference="46" description="Trailer front axle group tyre damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Cwtr" valueReference="47" description="Trailer rear axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="2550000"/>
    </ScalarVariable>
    <ScalarVariable name="Dwtr" valueReference="48" description="Trailer rear axle group tyre damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_uf" valueReference="49" description="Truck front axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="m_ur" valueReference="50" description="Truck rear axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="750"/>
    </ScalarVariable>
    <ScalarVariable name="m_uft" valueReference="51" description="Trailer front axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="m_urt" valueReference="52" description="Trailer rear axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="m_d" valueReference="53" description="Drawbar mass (half vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="125"/>
    </ScalarVariable>
    <ScalarVariable name="lf" valueReference="54" description="Truck CoG to front axle group" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="4.528"/>
    </ScalarVariable>
    <ScalarVariable name="lr" valueReference="55" description="Truck CoG to rear axle group" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.942"/>
    </ScalarVariable>
    <ScalarVariable name="lft" valueReference="56" description="Trailer CoG to front axle group" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="3.965"/>
    </ScalarVariable>
    <ScalarVariable name="lrt" valueReference="57" description="Trailer CoG to rear axle group" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.985"/>
    </ScalarVariable>
    <ScalarVariable name="a1" valueReference="58" description="Truck CoG to drawbar front joint (behind the CoG)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="3.867"/>
    </ScalarVariable>
    <ScalarVariable name="a2" valueReference="59" description="Trailer CoG to drawbar rear joint (ahead of the CoG)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="5.565"/>
    </ScalarVariable>
    <ScalarVariable name="lfd" valueReference="60" description="Drawbar CoG to its front joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1.1025"/>
    </ScalarVariable>
    <ScalarVariable name="lrd" valueReference="61" description="Drawbar CoG to its rear joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.8525"/>
    </ScalarVariable>
    <ScalarVariable name="kerb_truck" valueReference="62" description="Truck sprung kerb mass (whole vehicle; the model takes half)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="12000"/>
    </ScalarVariable>
    <ScalarVariable name="payload_truck" valueReference="63" description="Truck payload at full load (whole vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="kerb_trailer" valueReference="64" description="Trailer sprung kerb mass (whole vehicle; the model takes half)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="11000"/>
    </ScalarVariable>
    <ScalarVariable name="payload_trailer" valueReference="65" description="Trailer payload at full load (whole vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="0" start="31000"/>
    </ScalarVariable>
    <ScalarVariable name="load_fraction" valueReference="66" description="Share of the payload carried: 1 full load, 0.5 half load (Table 2 masses), 0 no load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="Vx" valueReference="67" description="Constant forward speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="s1" valueReference="68" description="Truck front axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1.365"/>
    </ScalarVariable>
    <ScalarVariable name="s2" valueReference="69" description="Truck rear axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="6.835"/>
    </ScalarVariable>
    <ScalarVariable name="s3" valueReference="70" description="Trailer front axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="13.315"/>
    </ScalarVariable>
    <ScalarVariable name="s4" valueReference="71" description="Trailer rear axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="20.265"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="72" description="Road coordinate of the vehicle front at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="73" description="Gravitational acceleration (the report&apos;s script uses 9.81)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="bump_x" valueReference="74" description="Road coordinate where the half-sine speed bump starts (road_profile 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="8.635"/>
    </ScalarVariable>
    <ScalarVariable name="bump_width" valueReference="75" description="Length of the speed bump along the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="bump_height" valueReference="76" description="Height of the speed bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="step_x" valueReference="77" description="Road coordinate of the expansion-joint step (road_profile 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="18.635"/>
    </ScalarVariable>
    <ScalarVariable name="step_height" valueReference="78" description="Height of the step (up for positive values)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="plank_x" valueReference="79" description="Road coordinate where the plank starts (road_profile 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="8.635"/>
    </ScalarVariable>
    <ScalarVariable name="plank_width" valueReference="80" description="Length of the plank along the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="plank_height" valueReference="81" description="Thickness of the plank (Eurocode: 30 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="sine_wavelength" valueReference="82" description="Wavelength of the sinusoidal road (road_profile 4; the report&apos;s lambda)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="sine_amplitude" valueReference="83" description="Amplitude of the sinusoidal road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="contact_length" valueReference="84" description="Tyre contact length for enveloping: the tyre sees the road averaged over it (0: point contact, as the report)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road_profile" valueReference="85" description="Built-in road: 0 flat, 1 speed bump, 2 expansion-joint step, 3 plank, 4 sine, 5 ISO 8608 random road, 6 profile file" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="iso_class" valueReference="86" description="ISO 8608 road class of road_profile 5: 1 = A, 2 = B, ... 8 = H (Gd(0.1 cycles/m) = 16·4^(class-1) × 1e-6 m³)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road_seed" valueReference="87" description="Seed of the random phases of the ISO 8608 road: with iso_class it alone defines the height at each road coordinate (not the speed, start, stop time or run length)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_liftoff" valueReference="88" description="Unilateral tyre contact: a tyre whose contact force would turn tensile leaves the road and lands again (false: the report&apos;s linear tyre)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="profile_file" valueReference="89" description="Road profile file of road_profile 6: CSV of road coordinate (m) and height (m); an absolute path or a name in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="m_c" valueReference="90" description="Truck sprung half-mass (kerb_truck + load_fraction·payload_truck)/2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" displayUnit="t"/>
    </ScalarVariable>
    <ScalarVariable name="m_ct" valueReference="91" description="Trailer sprung half-mass (kerb_trailer + load_fraction·payload_trailer)/2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" displayUnit="t"/>
    </ScalarVariable>
    <ScalarVariable name="Iy" valueReference="92" description="Truck pitch inertia m_c(lf² + lr²)/2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Iyt" valueReference="93" description="Trailer pitch inertia m_ct(lft² + lrt²)/2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Iyd" valueReference="94" description="Drawbar pitch inertia m_d(lfd² + lrd²)/2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="F1_static" valueReference="95" description="Static contact force of the truck front axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_static" valueReference="96" description="Static contact force of the truck rear axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_static" valueReference="97" description="Static contact force of the trailer front axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_static" valueReference="98" description="Static contact force of the trailer rear axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F1_static_script" valueReference="99" description="Static load of the truck front axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_static_script" valueReference="100" description="Static load of the truck rear axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_static_script" valueReference="101" description="Static load of the trailer front axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_static_script" valueReference="102" description="Static load of the trailer rear axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="f_n1" valueReference="103" description="Undamped natural frequency 1 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n2" valueReference="104" description="Undamped natural frequency 2 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n3" valueReference="105" description="Undamped natural frequency 3 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n4" valueReference="106" description="Undamped natural frequency 4 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n5" valueReference="107" description="Undamped natural frequency 5 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n6" valueReference="108" description="Undamped natural frequency 6 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n7" valueReference="109" description="Undamped natural frequency 7 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n8" valueReference="110" description="Undamped natural frequency 8 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n9" valueReference="111" description="Undamped natural frequency 9 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_n10" valueReference="112" description="Undamped natural frequency 10 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re01" valueReference="113" description="Real part of eigenvalue 1 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im01" valueReference="114" description="Imaginary part of eigenvalue 1 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re02" valueReference="115" description="Real part of eigenvalue 2 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im02" valueReference="116" description="Imaginary part of eigenvalue 2 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re03" valueReference="117" description="Real part of eigenvalue 3 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im03" valueReference="118" description="Imaginary part of eigenvalue 3 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re04" valueReference="119" description="Real part of eigenvalue 4 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im04" valueReference="120" description="Imaginary part of eigenvalue 4 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re05" valueReference="121" description="Real part of eigenvalue 5 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im05" valueReference="122" description="Imaginary part of eigenvalue 5 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re06" valueReference="123" description="Real part of eigenvalue 6 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im06" valueReference="124" description="Imaginary part of eigenvalue 6 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re07" valueReference="125" description="Real part of eigenvalue 7 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im07" valueReference="126" description="Imaginary part of eigenvalue 7 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re08" valueReference="127" description="Real part of eigenvalue 8 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im08" valueReference="128" description="Imaginary part of eigenvalue 8 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re09" valueReference="129" description="Real part of eigenvalue 9 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im09" valueReference="130" description="Imaginary part of eigenvalue 9 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re10" valueReference="131" description="Real part of eigenvalue 10 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im10" valueReference="132" description="Imaginary part of eigenvalue 10 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re11" valueReference="133" description="Real part of eigenvalue 11 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im11" valueReference="134" description="Imaginary part of eigenvalue 11 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re12" valueReference="135" description="Real part of eigenvalue 12 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im12" valueReference="136" description="Imaginary part of eigenvalue 12 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re13" valueReference="137" description="Real part of eigenvalue 13 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im13" valueReference="138" description="Imaginary part of eigenvalue 13 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re14" valueReference="139" description="Real part of eigenvalue 14 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im14" valueReference="140" description="Imaginary part of eigenvalue 14 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re15" valueReference="141" description="Real part of eigenvalue 15 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im15" valueReference="142" description="Imaginary part of eigenvalue 15 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re16" valueReference="143" description="Real part of eigenvalue 16 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im16" valueReference="144" description="Imaginary part of eigenvalue 16 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re17" valueReference="145" description="Real part of eigenvalue 17 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im17" valueReference="146" description="Imaginary part of eigenvalue 17 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re18" valueReference="147" description="Real part of eigenvalue 18 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im18" valueReference="148" description="Imaginary part of eigenvalue 18 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re19" valueReference="149" description="Real part of eigenvalue 19 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im19" valueReference="150" description="Imaginary part of eigenvalue 19 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_re20" valueReference="151" description="Real part of eigenvalue 20 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="eig_im20" valueReference="152" description="Imaginary part of eigenvalue 20 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="dz1" valueReference="153" description="Rate of z1 for the truck front tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dz2" valueReference="154" description="Rate of z2 for the truck rear tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dz3" valueReference="155" description="Rate of z3 for the trailer front tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dz4" valueReference="156" description="Rate of z4 for the trailer rear tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_dot" valueReference="157" description="Rate of y (Truck body heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="y1_dot" valueReference="158" description="Rate of y1 (Truck front axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="y2_dot" valueReference="159" description="Rate of y2 (Truck rear axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="phi1_dot" valueReference="160" description="Rate of phi1 (Truck body pitch, positive nose down (front end lowered))" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Y_dot" valueReference="161" description="Rate of Y (Trailer body heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="y3_dot" valueReference="162" description="Rate of y3 (Trailer front axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="y4_dot" valueReference="163" description="Rate of y4 (Trailer rear axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="phi2_dot" valueReference="164" description="Rate of phi2 (Trailer body pitch, positive nose down)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="w_dot" valueReference="165" description="Rate of w (Drawbar heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="phi3_dot" valueReference="166" description="Rate of phi3 (Drawbar pitch, positive nose down)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="167" description="Time derivative of y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="14" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(y1)" valueReference="168" description="Time derivative of y1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="20" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(y2)" valueReference="169" description="Time derivative of y2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="21" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi1)" valueReference="170" description="Time derivative of phi1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="15" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(Y)" valueReference="171" description="Time derivative of Y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="16" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(y3)" valueReference="172" description="Time derivative of y3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="22" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(y4)" valueReference="173" description="Time derivative of y4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="23" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi2)" valueReference="174" description="Time derivative of phi2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="17" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(w)" valueReference="175" description="Time derivative of w" causality="local" variability="continuous" initial="calculated">
      <Real derivative="18" unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi3)" valueReference="176" description="Time derivative of phi3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="19" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(y_dot)" valueReference="177" description="Time derivative of y_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="158" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(y1_dot)" valueReference="178" description="Time derivative of y1_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="159" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(y2_dot)" valueReference="179" description="Time derivative of y2_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="160" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi1_dot)" valueReference="180" description="Time derivative of phi1_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="161" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(Y_dot)" valueReference="181" description="Time derivative of Y_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="162" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(y3_dot)" valueReference="182" description="Time derivative of y3_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="163" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(y4_dot)" valueReference="183" description="Time derivative of y4_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="164" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi2_dot)" valueReference="184" description="Time derivative of phi2_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="165" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_dot)" valueReference="185" description="Time derivative of w_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="166" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi3_dot)" valueReference="186" description="Time derivative of phi3_dot" causality="local" variability="continuous" initial="calculated">
      <Real derivative="167" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats_start" valueReference="187" description="Time from which the force statistics (F1_max ... t_off4, stats_time) accumulate, s; before it they hold the current force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F1_max" valueReference="188" description="Largest contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_max" valueReference="189" description="Largest contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_max" valueReference="190" description="Largest contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_max" valueReference="191" description="Largest contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F1_min" valueReference="192" description="Smallest contact force of the truck front axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_min" valueReference="193" description="Smallest contact force of the truck rear axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_min" valueReference="194" description="Smallest contact force of the trailer front axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_min" valueReference="195" description="Smallest contact force of the trailer rear axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F1_mean" valueReference="196" description="Time-weighted mean contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_mean" valueReference="197" description="Time-weighted mean contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_mean" valueReference="198" description="Time-weighted mean contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_mean" valueReference="199" description="Time-weighted mean contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F1_std" valueReference="200" description="Time-weighted standard deviation of the contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F2_std" valueReference="201" description="Time-weighted standard deviation of the contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F3_std" valueReference="202" description="Time-weighted standard deviation of the contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="F4_std" valueReference="203" description="Time-weighted standard deviation of the contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="DLC1" valueReference="204" description="Dynamic load coefficient of the truck front axle group since stats_start: F1_std / F1_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="DLC2" valueReference="205" description="Dynamic load coefficient of the truck rear axle group since stats_start: F2_std / F2_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="DLC3" valueReference="206" description="Dynamic load coefficient of the trailer front axle group since stats_start: F3_std / F3_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="DLC4" valueReference="207" description="Dynamic load coefficient of the trailer rear axle group since stats_start: F4_std / F4_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="t_off1" valueReference="208" description="Time since stats_start without contact of the truck front axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_off2" valueReference="209" description="Time since stats_start without contact of the truck rear axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_off3" valueReference="210" description="Time since stats_start without contact of the trailer front axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_off4" valueReference="211" description="Time since stats_start without contact of the trailer rear axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="stats_time" valueReference="212" description="Time covered by the force statistics, s: max(0, t − max(stats_start, start time))" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="iso_dx" valueReference="213" description="Node spacing of the ISO 8608 road (road_profile 5), m: its heights are linear between nodes, so a communication step of whole node intervals (iso_dx/Vx) is the cheapest" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1 20 154 159" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="2 21 155 160" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="3 22 156 163" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="4 23 157 164" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 20 21 22 23 154 155 156 157 159 160 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies="14" dependenciesKind="constant"/>
      <Unknown index="15" dependencies="15" dependenciesKind="constant"/>
      <Unknown index="16" dependencies="16" dependenciesKind="constant"/>
      <Unknown index="17" dependencies="17" dependenciesKind="constant"/>
      <Unknown index="18" dependencies="18" dependenciesKind="constant"/>
      <Unknown index="19" dependencies="19" dependenciesKind="constant"/>
      <Unknown index="20" dependencies="20" dependenciesKind="constant"/>
      <Unknown index="21" dependencies="21" dependenciesKind="constant"/>
      <Unknown index="22" dependencies="22" dependenciesKind="constant"/>
      <Unknown index="23" dependencies="23" dependenciesKind="constant"/>
      <Unknown index="24" dependencies="1" dependenciesKind="constant"/>
      <Unknown index="25" dependencies="2" dependenciesKind="constant"/>
      <Unknown index="26" dependencies="3" dependenciesKind="constant"/>
      <Unknown index="27" dependencies="4" dependenciesKind="constant"/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="168" dependencies="158" dependenciesKind="constant"/>
      <Unknown index="169" dependencies="159" dependenciesKind="constant"/>
      <Unknown index="170" dependencies="160" dependenciesKind="constant"/>
      <Unknown index="171" dependencies="161" dependenciesKind="constant"/>
      <Unknown index="172" dependencies="162" dependenciesKind="constant"/>
      <Unknown index="173" dependencies="163" dependenciesKind="constant"/>
      <Unknown index="174" dependencies="164" dependenciesKind="constant"/>
      <Unknown index="175" dependencies="165" dependenciesKind="constant"/>
      <Unknown index="176" dependencies="166" dependenciesKind="constant"/>
      <Unknown index="177" dependencies="167" dependenciesKind="constant"/>
      <Unknown index="178" dependencies="14 15 18 19 20 21 158 159 160 161 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 14 15 20 154 158 159 161" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="2 14 15 21 155 158 160 161" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="14 15 18 19 20 21 158 159 160 161 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="16 17 18 19 22 23 162 163 164 165 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="3 16 17 22 156 162 163 165" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="4 16 17 23 157 162 164 165" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="16 17 18 19 22 23 162 163 164 165 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="14 15 16 17 18 19 158 161 162 165 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="14 15 16 17 18 19 158 161 162 165 166 167" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
