<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SeatHarvester" guid="{1cf9469b-e69e-5fc2-b015-5d978d6919d5}" description="Seat vibration of a purple onion harvester: frame heave z1 and pitch theta1 (and roll phi1 in full_vehicle), suspended seat z2, sinusoidal terrain forces or an ISO 8608 road, fixed-step RK4" version="0.1.0" generationTool="seat-harvester-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SeatHarvester" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Model" description="Which equations of motion run">
      <Enumeration>
        <Item name="paper" value="1" description="The published model, eqs (4)-(11): frame on the seat, seat on the ground"/>
        <Item name="half_car" value="2" description="Frame on front and rear tyres over an ISO 8608 road, seat suspended on the frame"/>
        <Item name="full_vehicle" value="3" description="Frame heaving, pitching and rolling on four tyres over two wheel tracks of an ISO 8608 road, seat suspended on the frame"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Tracks" description="How the left and right wheel tracks relate (full_vehicle)">
      <Enumeration>
        <Item name="isotropic" value="1" description="The coherence of an isotropic road between tracks bf apart (Dodds and Robson, 1973)"/>
        <Item name="identical" value="2" description="Both tracks the same profile: coherence 1"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FrontAxle" description="How the front axle is carried (full_vehicle)">
      <Enumeration>
        <Item name="pivoting" value="1" description="Oscillating about a longitudinal pin: no roll moment, both front tyres carry the same force"/>
        <Item name="rigid" value="2" description="Fixed to the frame"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SeatAxes" description="What the seat&apos;s x and y outputs report">
      <Enumeration>
        <Item name="tilting" value="1" description="What a seat-pad accelerometer on the tilting frame senses: gravity&apos;s components g theta1 and g phi1 included"/>
        <Item name="inertial" value="2" description="The inertial acceleration alone"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadClass" description="ISO 8608 road class (half_car)">
      <Enumeration>
        <Item name="A" value="1" description="Gd(n0) = 16e-6 m3"/>
        <Item name="B" value="2" description="Gd(n0) = 64e-6 m3"/>
        <Item name="C" value="3" description="Gd(n0) = 256e-6 m3"/>
        <Item name="D" value="4" description="Gd(n0) = 1024e-6 m3"/>
        <Item name="E" value="5" description="Gd(n0) = 4096e-6 m3"/>
        <Item name="F" value="6" description="Gd(n0) = 16384e-6 m3"/>
        <Item name="G" value="7" description="Gd(n0) = 65536e-6 m3"/>
        <Item name="H" value="8" description="Gd(n0) = 262144e-6 m3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logCalls" description="Every call of an FMI function (when debug logging is on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.002"/>
  <VendorAnnotations>
    <Tool name="iso2631">
      <Ratings>
        <Rating variable="seat_acceleration" axis="z"/>
        <Rating variable="seat_acceleration_x" axis="x"/>
        <Rating variable="seat_acceleration_y" axis="y"/>
      </Ratings>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="m1" valueReference="1" description="Mass of the harvester body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="625" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="I1" valueReference="2" description="Pitch moment of inertia of the harvester body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k1" valueReference="3" description="Stiffness of the harvester frame suspension (paper model; not used by half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c1" valueReference="4" description="Damping coefficient of the harvester frame (paper model; not used by half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="800" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="5" description="Distance from the body centre to the front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.75" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="6" description="Distance from the body centre to the rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.75" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="m2" valueReference="7" description="Mass of the operator seat including the operator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="80" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k2" valueReference="8" description="Stiffness of the seat suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c2" valueReference="9" description="Damping coefficient of the seat suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="400" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="10" description="Harvester travelling speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="1.3888888888888888" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="As" valueReference="11" description="Amplitude of the periodic excitation force (paper model; not used by half_car)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="2036" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="Ar" valueReference="12" description="Amplitude of the random excitation force (paper model; not used by half_car)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="7.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="lambda" valueReference="13" description="Terrain wavelength: omega = 2 pi V / lambda (paper model; not used by half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau" valueReference="14" description="Delay between front and rear wheel: phase = omega tau (paper model; half_car uses (l1 + l2) / V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="dt" valueReference="15" description="Fixed internal RK4 step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="16" description="Seed of the random terrain force (ChaCha20)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat_acceleration" valueReference="17" description="Vertical seat acceleration z2&apos;&apos; from the equations of motion" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat_displacement" valueReference="18" description="Vertical seat displacement z2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="seat_velocity" valueReference="19" description="Vertical seat velocity z2&apos;" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame_displacement" valueReference="20" description="Vertical frame displacement z1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frame_velocity" valueReference="21" description="Vertical frame velocity z1&apos;" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="frame_acceleration" valueReference="22" description="Vertical frame acceleration z1&apos;&apos;" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_angle" valueReference="23" description="Frame pitch angle theta1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="24" description="Frame pitch rate theta1&apos;" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acceleration" valueReference="25" description="Frame pitch acceleration theta1&apos;&apos;" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front_wheel_force" valueReference="26" description="Front wheel excitation force Fr1 (half_car: the road term kt h + ct V h&apos;, not the tyre force)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_wheel_force" valueReference="27" description="Rear wheel excitation force Fr2 (half_car: the road term kt h + ct V h&apos;, not the tyre force)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="model" valueReference="28" description="Equations of motion: paper (published, default), half_car or full_vehicle" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Model" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road_class" valueReference="29" description="ISO 8608 road class of the half_car&apos;s road" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="kt1" valueReference="30" description="Front tyre vertical stiffness (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="kt2" valueReference="31" description="Rear tyre vertical stiffness (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="ct1" valueReference="32" description="Front tyre damping (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="ct2" valueReference="33" description="Rear tyre damping (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="ls" valueReference="34" description="Seat mounting position ahead of the frame centre of mass (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="35" description="Gravitational acceleration for the static equilibrium (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.80665" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_travel" valueReference="36" description="Seat displacement relative to its mounting on the frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front_road_height" valueReference="37" description="Road height under the front wheel (half_car)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_road_height" valueReference="38" description="Road height under the rear wheel (half_car)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front_tyre_static_deflection" valueReference="39" description="Static compression of the front tyre under gravity (half_car)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_tyre_static_deflection" valueReference="40" description="Static compression of the rear tyre under gravity (half_car)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="seat_static_deflection" valueReference="41" description="Static compression of the seat suspension under gravity (half_car)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps_per_call" valueReference="42" description="Most internal steps one fmi2DoStep may take: a longer step is refused with fmi2Error" causality="parameter" variability="tunable" initial="exact">
      <Integer start="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="front_tyre_force" valueReference="43" description="Front tyre force on the road, static load included, never negative (half_car)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_tyre_force" valueReference="44" description="Rear tyre force on the road, static load included, never negative (half_car)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_contact_loss_fraction" valueReference="45" description="Fraction of the run so far with the front tyre off the road (half_car)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rear_contact_loss_fraction" valueReference="46" description="Fraction of the run so far with the rear tyre off the road (half_car)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="front_longest_airborne_time" valueReference="47" description="Longest interval so far with the front tyre off the road (half_car)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="rear_longest_airborne_time" valueReference="48" description="Longest interval so far with the rear tyre off the road (half_car)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="Lc" valueReference="49" description="Tyre contact length: the road is averaged over it (enveloping; 0: none) (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hs" valueReference="50" description="Height of the seat above the frame&apos;s pitch axis, for the fore-aft axis (half_car)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat_acceleration_x" valueReference="51" description="Fore-aft seat acceleration from the frame&apos;s pitch, -hs theta1&apos;&apos;, plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="c2_min" valueReference="52" description="Lowest damping coefficient the seat damper can be set to, the lower bound of c2_command (default: the lowest c2 of the paper&apos;s study)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c2_max" valueReference="53" description="Highest damping coefficient the seat damper can be set to, the upper bound of c2_command (default: Table III&apos;s upper bound of c2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c2_command" valueReference="54" description="Damping coefficient commanded to the seat damper (a semi-active controller&apos;s output), held over each communication step and bounded to [c2_min, c2_max]; until it is first set the damper has c2" causality="input" variability="continuous">
      <Real unit="N.s/m" start="400" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_mount_velocity" valueReference="55" description="Velocity of the seat damper&apos;s lower end: the frame at the seat mounting, z1&apos; + ls theta1&apos; (half_car); the ground, 0 (paper model)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="seat_damper_force" valueReference="56" description="Force of the seat damper on the seat, -c (z2&apos; - seat_mount_velocity), with the coefficient in use" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="bf" valueReference="57" description="Front track width, between the front tyres&apos; centres (full_vehicle; assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="br" valueReference="58" description="Rear track width, between the rear tyres&apos; centres (full_vehicle; assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="I1_roll" valueReference="59" description="Roll moment of inertia of the harvester body (full_vehicle; assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="170" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="ys" valueReference="60" description="Seat mounting position left of the frame&apos;s centre line (full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tracks" valueReference="61" description="How the left and right wheel tracks relate: isotropic (default) or identical (full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Tracks" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="s_free" valueReference="62" description="Seat travel either side of its static position before the end-stops (half_car, full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="63" description="Initial stiffness of the seat&apos;s end-stops, progressive beyond (0: no end-stops) (half_car, full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_stop" valueReference="64" description="Damping of the seat&apos;s end-stops while compressed (half_car, full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seat_axes" valueReference="65" description="What the seat&apos;s x and y report: tilting (a seat-pad accelerometer on the tilting frame, gravity included; default) or inertial" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SeatAxes" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="seat_acceleration_y" valueReference="66" description="Lateral seat acceleration, to the left: -hs phi1&apos;&apos; from the frame&apos;s roll, plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_angle" valueReference="67" description="Frame roll angle phi1, the left side up positive (full_vehicle)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="68" description="Frame roll rate phi1&apos; (full_vehicle)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acceleration" valueReference="69" description="Frame roll acceleration phi1&apos;&apos; (full_vehicle)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front_left_tyre_force" valueReference="70" description="Front left tyre force on the road, static load included, zero off the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_right_tyre_force" valueReference="71" description="Front right tyre force on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_left_tyre_force" valueReference="72" description="Rear left tyre force on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear_right_tyre_force" valueReference="73" description="Rear right tyre force on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_left_contact" valueReference="74" description="1 while the front left tyre presses on the road, 0 while it is off it (full_vehicle)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="front_right_contact" valueReference="75" description="1 while the front right tyre presses on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rear_left_contact" valueReference="76" description="1 while the rear left tyre presses on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rear_right_contact" valueReference="77" description="1 while the rear right tyre presses on the road (full_vehicle)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="front_right_road_height" valueReference="78" description="Road height under the front right tyre, on the right track (full_vehicle; front_road_height is the left track&apos;s)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear_right_road_height" valueReference="79" description="Road height under the rear right tyre (full_vehicle)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="seat_end_stop_force" valueReference="80" description="Force of the seat&apos;s end-stops on the seat, up positive; zero inside the free stroke s_free (half_car, full_vehicle)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_axle" valueReference="81" description="How the front axle is carried: pivoting about a longitudinal pin (an oscillating axle; default) or rigid (full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FrontAxle" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="hf" valueReference="82" description="Height of the floor at the seat mounting above the frame&apos;s pitch axis, for the floor&apos;s fore-aft and lateral axes (half_car, full_vehicle; assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="xd" valueReference="83" description="Position of the second frame measurement point (the digging unit) ahead of the frame&apos;s centre of mass (assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="yd" valueReference="84" description="Position of the second frame measurement point left of the frame&apos;s centre line (full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hd" valueReference="85" description="Height of the second frame measurement point above the frame&apos;s pitch axis (half_car, full_vehicle; assumed, see docs/src/model/choices.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="Gd0" valueReference="86" description="Road roughness Gd(n0), the displacement PSD at n0 = 0.1 cycles/m; 0 (the default): the road class&apos;s value (half_car, full_vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="floor_acceleration_x" valueReference="87" description="Fore-aft acceleration of the floor at the seat mounting (ISO 10326-1&apos;s floor), -hf theta1&apos;&apos;, plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="floor_acceleration_y" valueReference="88" description="Lateral acceleration of the floor at the seat mounting, to the left: -hf phi1&apos;&apos;, plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="floor_acceleration_z" valueReference="89" description="Vertical acceleration of the frame at the seat mounting, z1&apos;&apos; + ls theta1&apos;&apos; + ys phi1&apos;&apos; (the paper model: z1&apos;&apos;)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="digging_unit_acceleration_x" valueReference="90" description="Fore-aft acceleration of the frame at the digging unit (xd, yd, hd), -hd theta1&apos;&apos;, plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="digging_unit_acceleration_y" valueReference="91" description="Lateral acceleration of the frame at the digging unit, -hd phi1&apos;&apos;, plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="digging_unit_acceleration_z" valueReference="92" description="Vertical acceleration of the frame at the digging unit, z1&apos;&apos; + xd theta1&apos;&apos; + yd phi1&apos;&apos;" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="55"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies="55"/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies="55"/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="52" dependencies="55"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies="55"/>
      <Unknown index="67" dependencies="55"/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies="55"/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="88" dependencies="55"/>
      <Unknown index="89" dependencies="55"/>
      <Unknown index="90" dependencies="55"/>
      <Unknown index="91" dependencies="55"/>
      <Unknown index="92" dependencies="55"/>
      <Unknown index="93" dependencies="55"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="52"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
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
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
