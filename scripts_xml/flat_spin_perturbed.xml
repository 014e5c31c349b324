<?xml version="1.0"?>
<!--
  The study's 6-DOF time history (METHOD.md section 8): the flat-spin trim with an
  angle-of-attack perturbation (init_flat_spin_perturbed.xml, written from the 6-DOF trim by
  spinjsb.simulate.write_flat_spin_ic_files), pro-spin controls held, 10 s.
-->
<runscript name="flat_spin_perturbed">
  <description>Flat spin from the trim with an alpha perturbation, pro-spin controls, 10 s</description>
  <use aircraft="lowwing_t4" initialize="init_flat_spin_perturbed"/>
  <run start="0.0" end="10.0" dt="0.008333333333333333">
    <event name="pro-spin">
      <description>Ailerons neutral, elevator full up, rudder full right (held)</description>
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="fcs/aileron-cmd-norm" value="0.0"/>
      <set name="fcs/elevator-cmd-norm" value="-1.0"/>
      <set name="fcs/rudder-cmd-norm" value="1.0"/>
    </event>
  </run>
</runscript>
