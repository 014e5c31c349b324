<?xml version="1.0"?>
<!--
  Spin entry of the lowwing_t4 (spinjsb).  Start: power-off 1-g glide at 8000 ft, 150 ft/s,
  alpha 6 deg, flight path about -7 deg (init_spin_entry.xml, written by
  spinjsb.simulate.write_spin_entry_ic).  The elevator is eased back at a steady rate (a 1-g
  deceleration towards the stall); at the stall (alpha 16 deg, the wing's estimated stall in
  geometry.xml, or at 12 s at the latest) the pro-spin controls of the study are applied:
  ailerons neutral, elevator full up, rudder full right; then 35 s into the spin (end 50 s).
  The aerodynamics are the Python rotary-balance model (spinjsb run-script spin_entry); the
  log is written from Python (or with scripts_xml/output_spin.xml as JSBSim's own output).
-->
<runscript name="spin_entry">
  <description>1-g deceleration to the stall, pro-spin controls (right spin), 35 s of spin</description>
  <use aircraft="lowwing_t4" initialize="init_spin_entry"/>
  <run start="0.0" end="50.0" dt="0.008333333333333333">
    <event name="glide">
      <description>Controls neutral in the glide</description>
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="fcs/aileron-cmd-norm" value="0.0"/>
      <set name="fcs/elevator-cmd-norm" value="0.0"/>
      <set name="fcs/rudder-cmd-norm" value="0.0"/>
    </event>
    <event name="ease back">
      <description>Elevator eased back to 60 % up over 8 s: a slow deceleration to the stall</description>
      <condition> simulation/sim-time-sec ge 1.0 </condition>
      <set name="fcs/elevator-cmd-norm" value="-0.6" action="FG_RAMP" tc="8.0"/>
    </event>
    <event name="pro-spin">
      <description>At the stall: ailerons neutral, elevator full up, rudder full right</description>
      <condition logic="OR">
        aero/alpha-deg ge 16.0
        simulation/sim-time-sec ge 12.0
      </condition>
      <set name="fcs/aileron-cmd-norm" value="0.0"/>
      <set name="fcs/elevator-cmd-norm" value="-1.0" action="FG_RAMP" tc="0.5"/>
      <set name="fcs/rudder-cmd-norm" value="1.0" action="FG_RAMP" tc="0.5"/>
    </event>
  </run>
</runscript>
