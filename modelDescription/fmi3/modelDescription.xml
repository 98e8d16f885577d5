<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TimberTruck" instantiationToken="{a1f267f2-0443-787d-ed05-e068f805ee04}" description="Dynamic tyre contact forces of a timber truck + drawbar + trailer (half vehicle, 20-state linear model of the TME180 2025 report) for bridge studies" version="0.1.0" generationTool="TimberTruck 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="TimberTruck" needsExecutionTool="false" needsCompletedIntegratorStep="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="TimberTruck" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="2" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N in kN" unit="N" displayUnit="kN"/>
    <Float64Type name="m, nominal 0.01" unit="m" nominal="0.01"/>
    <Float64Type name="rad in deg, nominal 0.001" unit="rad" displayUnit="deg" nominal="0.001"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="kg in t" unit="kg" displayUnit="t"/>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="m/s in km/h" unit="m/s" displayUnit="km/h"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="m/s in km/h, nominal 0.1" unit="m/s" displayUnit="km/h" nominal="0.1"/>
    <Float64Type name="rad/s, nominal 0.01" unit="rad/s" nominal="0.01"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, contact (state) events and time events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error, with the reason (always reported)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="z1" valueReference="0" description="Road height under the truck front axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous" declaredType="m" min="-1000" max="1000" start="0"/>
    <Float64 name="z2" valueReference="1" description="Road height under the truck rear axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous" declaredType="m" min="-1000" max="1000" start="0"/>
    <Float64 name="z3" valueReference="2" description="Road height under the trailer front axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous" declaredType="m" min="-1000" max="1000" start="0"/>
    <Float64 name="z4" valueReference="3" description="Road height under the trailer rear axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)" causality="input" variability="continuous" declaredType="m" min="-1000" max="1000" start="0"/>
    <Float64 name="F1" valueReference="4" description="Tyre contact force of the truck front axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2" valueReference="5" description="Tyre contact force of the truck rear axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3" valueReference="6" description="Tyre contact force of the trailer front axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4" valueReference="7" description="Tyre contact force of the trailer rear axle group on the road, positive in compression (static + dynamic)" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F_total" valueReference="8" description="Sum of the four contact forces, positive in compression" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="x1" valueReference="9" description="Road coordinate of the truck front axle group: x_start + Vx·(t − t_start) − s1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x2" valueReference="10" description="Road coordinate of the truck rear axle group: x_start + Vx·(t − t_start) − s2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x3" valueReference="11" description="Road coordinate of the trailer front axle group: x_start + Vx·(t − t_start) − s3" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x4" valueReference="12" description="Road coordinate of the trailer rear axle group: x_start + Vx·(t − t_start) − s4" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y" valueReference="13" description="Truck body heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="phi1" valueReference="14" description="Truck body pitch, positive nose down (front end lowered), from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg, nominal 0.001"/>
    <Float64 name="Y" valueReference="15" description="Trailer body heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="phi2" valueReference="16" description="Trailer body pitch, positive nose down, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg, nominal 0.001"/>
    <Float64 name="w" valueReference="17" description="Drawbar heave at its CoG, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="phi3" valueReference="18" description="Drawbar pitch, positive nose down, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg, nominal 0.001"/>
    <Float64 name="y1" valueReference="19" description="Truck front axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="y2" valueReference="20" description="Truck rear axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="y3" valueReference="21" description="Trailer front axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="y4" valueReference="22" description="Trailer rear axle group heave, upward positive, from static equilibrium on a flat road" causality="output" variability="continuous" initial="calculated" declaredType="m, nominal 0.01"/>
    <Float64 name="road1" valueReference="23" description="Road height under the truck front axle group as its tyre sees it (built-in road, averaged over contact_length) plus z1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="road2" valueReference="24" description="Road height under the truck rear axle group as its tyre sees it (built-in road, averaged over contact_length) plus z2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="road3" valueReference="25" description="Road height under the trailer front axle group as its tyre sees it (built-in road, averaged over contact_length) plus z3" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="road4" valueReference="26" description="Road height under the trailer rear axle group as its tyre sees it (built-in road, averaged over contact_length) plus z4" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Boolean name="contact1" valueReference="27" description="Whether the truck front axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="contact2" valueReference="28" description="Whether the truck rear axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="contact3" valueReference="29" description="Whether the trailer front axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="contact4" valueReference="30" description="Whether the trailer rear axle group&apos;s tyres touch the road (false while it flies after a lift-off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="Csf" valueReference="31" description="Truck front suspension stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="200000"/>
    <Float64 name="Dsf" valueReference="32" description="Truck front suspension damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="12000"/>
    <Float64 name="Csr" valueReference="33" description="Truck rear suspension stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="600000"/>
    <Float64 name="Dsr" valueReference="34" description="Truck rear suspension damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="36000"/>
    <Float64 name="Csft" valueReference="35" description="Trailer front suspension stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="500000"/>
    <Float64 name="Dsft" valueReference="36" description="Trailer front suspension damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="26000"/>
    <Float64 name="Csrt" valueReference="37" description="Trailer rear suspension stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="750000"/>
    <Float64 name="Dsrt" valueReference="38" description="Trailer rear suspension damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="39000"/>
    <Float64 name="Csd" valueReference="39" description="Drawbar joint stiffness (each of the two joints)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="6000000"/>
    <Float64 name="Dsd" valueReference="40" description="Drawbar joint damping (each of the two joints)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="50000"/>
    <Float64 name="Cwf" valueReference="41" description="Truck front axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="850000"/>
    <Float64 name="Dwf" valueReference="42" description="Truck front axle group tyre damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="0"/>
    <Float64 name="Cwr" valueReference="43" description="Truck rear axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="2550000"/>
    <Float64 name="Dwr" valueReference="44" description="Truck rear axle group tyre damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="0"/>
    <Float64 name="Cwtf" valueReference="45" description="Trailer front axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="1700000"/>
    <Float64 name="Dwtf" valueReference="46" description="Trailer front axle group tyre damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="0"/>
    <Float64 name="Cwtr" valueReference="47" description="Trailer rear axle group tyre radial stiffness" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="2550000"/>
    <Float64 name="Dwtr" valueReference="48" description="Trailer rear axle group tyre damping" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="0"/>
    <Float64 name="m_uf" valueReference="49" description="Truck front axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="250"/>
    <Float64 name="m_ur" valueReference="50" description="Truck rear axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="750"/>
    <Float64 name="m_uft" valueReference="51" description="Trailer front axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="500"/>
    <Float64 name="m_urt" valueReference="52" description="Trailer rear axle group unsprung mass (half vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="500"/>
    <Float64 name="m_d" valueReference="53" description="Drawbar mass (half vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="125"/>
    <Float64 name="lf" valueReference="54" description="Truck CoG to front axle group" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="4.528"/>
    <Float64 name="lr" valueReference="55" description="Truck CoG to rear axle group" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0.942"/>
    <Float64 name="lft" valueReference="56" description="Trailer CoG to front axle group" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="3.965"/>
    <Float64 name="lrt" valueReference="57" description="Trailer CoG to rear axle group" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="2.985"/>
    <Float64 name="a1" valueReference="58" description="Truck CoG to drawbar front joint (behind the CoG)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="3.867"/>
    <Float64 name="a2" valueReference="59" description="Trailer CoG to drawbar rear joint (ahead of the CoG)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="5.565"/>
    <Float64 name="lfd" valueReference="60" description="Drawbar CoG to its front joint" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="1.1025"/>
    <Float64 name="lrd" valueReference="61" description="Drawbar CoG to its rear joint" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0.8525"/>
    <Float64 name="kerb_truck" valueReference="62" description="Truck sprung kerb mass (whole vehicle; the model takes half)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="12000"/>
    <Float64 name="payload_truck" valueReference="63" description="Truck payload at full load (whole vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="20000"/>
    <Float64 name="kerb_trailer" valueReference="64" description="Trailer sprung kerb mass (whole vehicle; the model takes half)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="11000"/>
    <Float64 name="payload_trailer" valueReference="65" description="Trailer payload at full load (whole vehicle)" causality="parameter" variability="fixed" initial="exact" declaredType="kg in t" min="0" start="31000"/>
    <Float64 name="load_fraction" valueReference="66" description="Share of the payload carried: 1 full load, 0.5 half load (Table 2 masses), 0 no load" causality="parameter" variability="fixed" initial="exact" declaredType="1" min="0" max="1" start="1"/>
    <Float64 name="Vx" valueReference="67" description="Constant forward speed" causality="parameter" variability="fixed" initial="exact" declaredType="m/s in km/h" min="0" start="20"/>
    <Float64 name="s1" valueReference="68" description="Truck front axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="1.365"/>
    <Float64 name="s2" valueReference="69" description="Truck rear axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="6.835"/>
    <Float64 name="s3" valueReference="70" description="Trailer front axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="13.315"/>
    <Float64 name="s4" valueReference="71" description="Trailer rear axle group behind the vehicle front" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="20.265"/>
    <Float64 name="x_start" valueReference="72" description="Road coordinate of the vehicle front at the start time" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="g" valueReference="73" description="Gravitational acceleration (the report&apos;s script uses 9.81)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" start="9.81"/>
    <Float64 name="bump_x" valueReference="74" description="Road coordinate where the half-sine speed bump starts (road_profile 1)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="8.635"/>
    <Float64 name="bump_width" valueReference="75" description="Length of the speed bump along the road" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0.5"/>
    <Float64 name="bump_height" valueReference="76" description="Height of the speed bump" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.1"/>
    <Float64 name="step_x" valueReference="77" description="Road coordinate of the expansion-joint step (road_profile 2)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="18.635"/>
    <Float64 name="step_height" valueReference="78" description="Height of the step (up for positive values)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.03"/>
    <Float64 name="plank_x" valueReference="79" description="Road coordinate where the plank starts (road_profile 3)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="8.635"/>
    <Float64 name="plank_width" valueReference="80" description="Length of the plank along the road" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0.3"/>
    <Float64 name="plank_height" valueReference="81" description="Thickness of the plank (Eurocode: 30 mm)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.03"/>
    <Float64 name="sine_wavelength" valueReference="82" description="Wavelength of the sinusoidal road (road_profile 4; the report&apos;s lambda)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="10"/>
    <Float64 name="sine_amplitude" valueReference="83" description="Amplitude of the sinusoidal road" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.01"/>
    <Float64 name="contact_length" valueReference="84" description="Tyre contact length for enveloping: the tyre sees the road averaged over it (0: point contact, as the report)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0"/>
    <Int32 name="road_profile" valueReference="85" description="Built-in road: 0 flat, 1 speed bump, 2 expansion-joint step, 3 plank, 4 sine, 5 ISO 8608 random road, 6 profile file" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="iso_class" valueReference="86" description="ISO 8608 road class of road_profile 5: 1 = A, 2 = B, ... 8 = H (Gd(0.1 cycles/m) = 16·4^(class-1) × 1e-6 m³)" causality="parameter" variability="fixed" initial="exact" start="3"/>
    <Int32 name="road_seed" valueReference="87" description="Seed of the random phases of the ISO 8608 road: with iso_class it alone defines the height at each road coordinate (not the speed, start, stop time or run length)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Boolean name="tyre_liftoff" valueReference="88" description="Unilateral tyre contact: a tyre whose contact force would turn tensile leaves the road and lands again (false: the report&apos;s linear tyre)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <String name="profile_file" valueReference="89" description="Road profile file of road_profile 6: CSV of road coordinate (m) and height (m); an absolute path or a name in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="m_c" valueReference="90" description="Truck sprung half-mass (kerb_truck + load_fraction·payload_truck)/2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg in t"/>
    <Float64 name="m_ct" valueReference="91" description="Trailer sprung half-mass (kerb_trailer + load_fraction·payload_trailer)/2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg in t"/>
    <Float64 name="Iy" valueReference="92" description="Truck pitch inertia m_c(lf² + lr²)/2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="Iyt" valueReference="93" description="Trailer pitch inertia m_ct(lft² + lrt²)/2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="Iyd" valueReference="94" description="Drawbar pitch inertia m_d(lfd² + lrd²)/2" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="F1_static" valueReference="95" description="Static contact force of the truck front axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_static" valueReference="96" description="Static contact force of the truck rear axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_static" valueReference="97" description="Static contact force of the trailer front axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_static" valueReference="98" description="Static contact force of the trailer rear axle group on a flat road, from the equilibrium K·q0 = f_g" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F1_static_script" valueReference="99" description="Static load of the truck front axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_static_script" valueReference="100" description="Static load of the truck rear axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_static_script" valueReference="101" description="Static load of the trailer front axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_static_script" valueReference="102" description="Static load of the trailer rear axle group by the report script&apos;s formula (ignores the drawbar&apos;s load sharing; for comparison)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="N in kN"/>
    <Float64 name="f_n1" valueReference="103" description="Undamped natural frequency 1 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n2" valueReference="104" description="Undamped natural frequency 2 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n3" valueReference="105" description="Undamped natural frequency 3 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n4" valueReference="106" description="Undamped natural frequency 4 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n5" valueReference="107" description="Undamped natural frequency 5 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n6" valueReference="108" description="Undamped natural frequency 6 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n7" valueReference="109" description="Undamped natural frequency 7 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n8" valueReference="110" description="Undamped natural frequency 8 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n9" valueReference="111" description="Undamped natural frequency 9 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_n10" valueReference="112" description="Undamped natural frequency 10 of 10 (ascending), all tyres in contact" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="Hz"/>
    <Float64 name="eig_re01" valueReference="113" description="Real part of eigenvalue 1 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im01" valueReference="114" description="Imaginary part of eigenvalue 1 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re02" valueReference="115" description="Real part of eigenvalue 2 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im02" valueReference="116" description="Imaginary part of eigenvalue 2 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re03" valueReference="117" description="Real part of eigenvalue 3 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im03" valueReference="118" description="Imaginary part of eigenvalue 3 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re04" valueReference="119" description="Real part of eigenvalue 4 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im04" valueReference="120" description="Imaginary part of eigenvalue 4 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re05" valueReference="121" description="Real part of eigenvalue 5 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im05" valueReference="122" description="Imaginary part of eigenvalue 5 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re06" valueReference="123" description="Real part of eigenvalue 6 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im06" valueReference="124" description="Imaginary part of eigenvalue 6 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re07" valueReference="125" description="Real part of eigenvalue 7 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im07" valueReference="126" description="Imaginary part of eigenvalue 7 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re08" valueReference="127" description="Real part of eigenvalue 8 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im08" valueReference="128" description="Imaginary part of eigenvalue 8 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re09" valueReference="129" description="Real part of eigenvalue 9 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im09" valueReference="130" description="Imaginary part of eigenvalue 9 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re10" valueReference="131" description="Real part of eigenvalue 10 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im10" valueReference="132" description="Imaginary part of eigenvalue 10 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re11" valueReference="133" description="Real part of eigenvalue 11 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im11" valueReference="134" description="Imaginary part of eigenvalue 11 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re12" valueReference="135" description="Real part of eigenvalue 12 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im12" valueReference="136" description="Imaginary part of eigenvalue 12 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re13" valueReference="137" description="Real part of eigenvalue 13 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im13" valueReference="138" description="Imaginary part of eigenvalue 13 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re14" valueReference="139" description="Real part of eigenvalue 14 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im14" valueReference="140" description="Imaginary part of eigenvalue 14 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re15" valueReference="141" description="Real part of eigenvalue 15 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im15" valueReference="142" description="Imaginary part of eigenvalue 15 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re16" valueReference="143" description="Real part of eigenvalue 16 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im16" valueReference="144" description="Imaginary part of eigenvalue 16 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re17" valueReference="145" description="Real part of eigenvalue 17 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im17" valueReference="146" description="Imaginary part of eigenvalue 17 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re18" valueReference="147" description="Real part of eigenvalue 18 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im18" valueReference="148" description="Imaginary part of eigenvalue 18 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re19" valueReference="149" description="Real part of eigenvalue 19 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im19" valueReference="150" description="Imaginary part of eigenvalue 19 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_re20" valueReference="151" description="Real part of eigenvalue 20 of 20 of the state matrix A (sorted by modulus, then imaginary part)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="eig_im20" valueReference="152" description="Imaginary part of eigenvalue 20 of 20 of the state matrix A" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="1/s"/>
    <Float64 name="dz1" valueReference="153" description="Rate of z1 for the truck front tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous" declaredType="m/s in km/h" min="-10000" max="10000" start="0"/>
    <Float64 name="dz2" valueReference="154" description="Rate of z2 for the truck rear tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous" declaredType="m/s in km/h" min="-10000" max="10000" start="0"/>
    <Float64 name="dz3" valueReference="155" description="Rate of z3 for the trailer front tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous" declaredType="m/s in km/h" min="-10000" max="10000" start="0"/>
    <Float64 name="dz4" valueReference="156" description="Rate of z4 for the trailer rear tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives" causality="input" variability="continuous" declaredType="m/s in km/h" min="-10000" max="10000" start="0"/>
    <Float64 name="y_dot" valueReference="157" description="Rate of y (Truck body heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="y1_dot" valueReference="158" description="Rate of y1 (Truck front axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="y2_dot" valueReference="159" description="Rate of y2 (Truck rear axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="phi1_dot" valueReference="160" description="Rate of phi1 (Truck body pitch, positive nose down (front end lowered))" causality="local" variability="continuous" initial="calculated" declaredType="rad/s, nominal 0.01"/>
    <Float64 name="Y_dot" valueReference="161" description="Rate of Y (Trailer body heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="y3_dot" valueReference="162" description="Rate of y3 (Trailer front axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="y4_dot" valueReference="163" description="Rate of y4 (Trailer rear axle group heave, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="phi2_dot" valueReference="164" description="Rate of phi2 (Trailer body pitch, positive nose down)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s, nominal 0.01"/>
    <Float64 name="w_dot" valueReference="165" description="Rate of w (Drawbar heave at its CoG, upward positive)" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h, nominal 0.1"/>
    <Float64 name="phi3_dot" valueReference="166" description="Rate of phi3 (Drawbar pitch, positive nose down)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s, nominal 0.01"/>
    <Float64 name="der(y)" valueReference="167" description="Time derivative of y" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="13"/>
    <Float64 name="der(y1)" valueReference="168" description="Time derivative of y1" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="19"/>
    <Float64 name="der(y2)" valueReference="169" description="Time derivative of y2" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="20"/>
    <Float64 name="der(phi1)" valueReference="170" description="Time derivative of phi1" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="14"/>
    <Float64 name="der(Y)" valueReference="171" description="Time derivative of Y" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="15"/>
    <Float64 name="der(y3)" valueReference="172" description="Time derivative of y3" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="21"/>
    <Float64 name="der(y4)" valueReference="173" description="Time derivative of y4" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="22"/>
    <Float64 name="der(phi2)" valueReference="174" description="Time derivative of phi2" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="16"/>
    <Float64 name="der(w)" valueReference="175" description="Time derivative of w" causality="local" variability="continuous" initial="calculated" declaredType="m/s in km/h" derivative="17"/>
    <Float64 name="der(phi3)" valueReference="176" description="Time derivative of phi3" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="18"/>
    <Float64 name="der(y_dot)" valueReference="177" description="Time derivative of y_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="157"/>
    <Float64 name="der(y1_dot)" valueReference="178" description="Time derivative of y1_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="158"/>
    <Float64 name="der(y2_dot)" valueReference="179" description="Time derivative of y2_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="159"/>
    <Float64 name="der(phi1_dot)" valueReference="180" description="Time derivative of phi1_dot" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="160"/>
    <Float64 name="der(Y_dot)" valueReference="181" description="Time derivative of Y_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="161"/>
    <Float64 name="der(y3_dot)" valueReference="182" description="Time derivative of y3_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="162"/>
    <Float64 name="der(y4_dot)" valueReference="183" description="Time derivative of y4_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="163"/>
    <Float64 name="der(phi2_dot)" valueReference="184" description="Time derivative of phi2_dot" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="164"/>
    <Float64 name="der(w_dot)" valueReference="185" description="Time derivative of w_dot" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="165"/>
    <Float64 name="der(phi3_dot)" valueReference="186" description="Time derivative of phi3_dot" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="166"/>
    <Float64 name="stats_start" valueReference="187" description="Time from which the force statistics (F1_max ... t_off4, stats_time) accumulate, s; before it they hold the current force" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0"/>
    <Float64 name="F1_max" valueReference="188" description="Largest contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_max" valueReference="189" description="Largest contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_max" valueReference="190" description="Largest contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_max" valueReference="191" description="Largest contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F1_min" valueReference="192" description="Smallest contact force of the truck front axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_min" valueReference="193" description="Smallest contact force of the truck rear axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_min" valueReference="194" description="Smallest contact force of the trailer front axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_min" valueReference="195" description="Smallest contact force of the trailer rear axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension). Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F1_mean" valueReference="196" description="Time-weighted mean contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_mean" valueReference="197" description="Time-weighted mean contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_mean" valueReference="198" description="Time-weighted mean contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_mean" valueReference="199" description="Time-weighted mean contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F1_std" valueReference="200" description="Time-weighted standard deviation of the contact force of the truck front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F2_std" valueReference="201" description="Time-weighted standard deviation of the contact force of the truck rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F3_std" valueReference="202" description="Time-weighted standard deviation of the contact force of the trailer front axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="F4_std" valueReference="203" description="Time-weighted standard deviation of the contact force of the trailer rear axle group since stats_start, N. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="N in kN"/>
    <Float64 name="DLC1" valueReference="204" description="Dynamic load coefficient of the truck front axle group since stats_start: F1_std / F1_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="DLC2" valueReference="205" description="Dynamic load coefficient of the truck rear axle group since stats_start: F2_std / F2_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="DLC3" valueReference="206" description="Dynamic load coefficient of the trailer front axle group since stats_start: F3_std / F3_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="DLC4" valueReference="207" description="Dynamic load coefficient of the trailer rear axle group since stats_start: F4_std / F4_static. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="t_off1" valueReference="208" description="Time since stats_start without contact of the truck front axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="t_off2" valueReference="209" description="Time since stats_start without contact of the truck rear axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="t_off3" valueReference="210" description="Time since stats_start without contact of the trailer front axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="t_off4" valueReference="211" description="Time since stats_start without contact of the trailer rear axle group (lifted off, or a linear tyre in tension), s. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="stats_time" valueReference="212" description="Time covered by the force statistics, s: max(0, t − max(stats_start, start time))" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="iso_dx" valueReference="213" description="Node spacing of the ISO 8608 road (road_profile 5), m: its heights are linear between nodes, so a communication step of whole node intervals (iso_dx/Vx) is the cheapest" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m"/>
    <Float64 name="time" valueReference="214" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="contact_event1" valueReference="215" description="State event of the truck front axle group&apos;s tyre: in contact, its force over the static force (lift-off where it turns negative); in flight, the smaller of its compression and its would-be force (landing where both turn positive); constant 1 with the linear tyre" causality="local" variability="continuous"/>
    <Float64 name="contact_event2" valueReference="216" description="State event of the truck rear axle group&apos;s tyre: in contact, its force over the static force (lift-off where it turns negative); in flight, the smaller of its compression and its would-be force (landing where both turn positive); constant 1 with the linear tyre" causality="local" variability="continuous"/>
    <Float64 name="contact_event3" valueReference="217" description="State event of the trailer front axle group&apos;s tyre: in contact, its force over the static force (lift-off where it turns negative); in flight, the smaller of its compression and its would-be force (landing where both turn positive); constant 1 with the linear tyre" causality="local" variability="continuous"/>
    <Float64 name="contact_event4" valueReference="218" description="State event of the trailer rear axle group&apos;s tyre: in contact, its force over the static force (lift-off where it turns negative); in flight, the smaller of its compression and its would-be force (landing where both turn positive); constant 1 with the linear tyre" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="0 19 153 158" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="5" dependencies="1 20 154 159" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="2 21 155 162" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="3 22 156 163" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="0 1 2 3 19 20 21 22 153 154 155 156 158 159 162 163" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies="13" dependenciesKind="constant"/>
    <Output valueReference="14" dependencies="14" dependenciesKind="constant"/>
    <Output valueReference="15" dependencies="15" dependenciesKind="constant"/>
    <Output valueReference="16" dependencies="16" dependenciesKind="constant"/>
    <Output valueReference="17" dependencies="17" dependenciesKind="constant"/>
    <Output valueReference="18" dependencies="18" dependenciesKind="constant"/>
    <Output valueReference="19" dependencies="19" dependenciesKind="constant"/>
    <Output valueReference="20" dependencies="20" dependenciesKind="constant"/>
    <Output valueReference="21" dependencies="21" dependenciesKind="constant"/>
    <Output valueReference="22" dependencies="22" dependenciesKind="constant"/>
    <Output valueReference="23" dependencies="0" dependenciesKind="constant"/>
    <Output valueReference="24" dependencies="1" dependenciesKind="constant"/>
    <Output valueReference="25" dependencies="2" dependenciesKind="constant"/>
    <Output valueReference="26" dependencies="3" dependenciesKind="constant"/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="188" dependencies=""/>
    <Output valueReference="189" dependencies=""/>
    <Output valueReference="190" dependencies=""/>
    <Output valueReference="191" dependencies=""/>
    <Output valueReference="192" dependencies=""/>
    <Output valueReference="193" dependencies=""/>
    <Output valueReference="194" dependencies=""/>
    <Output valueReference="195" dependencies=""/>
    <Output valueReference="196" dependencies=""/>
    <Output valueReference="197" dependencies=""/>
    <Output valueReference="198" dependencies=""/>
    <Output valueReference="199" dependencies=""/>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <ContinuousStateDerivative valueReference="167" dependencies="157" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="168" dependencies="158" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="169" dependencies="159" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="170" dependencies="160" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="171" dependencies="161" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="172" dependencies="162" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="173" dependencies="163" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="174" dependencies="164" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="175" dependencies="165" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="176" dependencies="166" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="177" dependencies="13 14 17 18 19 20 157 158 159 160 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="178" dependencies="0 13 14 19 153 157 158 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="179" dependencies="1 13 14 20 154 157 159 160" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="180" dependencies="13 14 17 18 19 20 157 158 159 160 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="181" dependencies="15 16 17 18 21 22 161 162 163 164 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="182" dependencies="2 15 16 21 155 161 162 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="183" dependencies="3 15 16 22 156 161 163 164" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="184" dependencies="15 16 17 18 21 22 161 162 163 164 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="185" dependencies="13 14 15 16 17 18 157 160 161 164 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="186" dependencies="13 14 15 16 17 18 157 160 161 164 165 166" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <EventIndicator valueReference="215"/>
    <EventIndicator valueReference="216"/>
    <EventIndicator valueReference="217"/>
    <EventIndicator valueReference="218"/>
  </ModelStructure>
</fmiModelDescription>
