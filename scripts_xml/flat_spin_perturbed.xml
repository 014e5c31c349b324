<?xml version="1.0"?>
<!--
  The study's 6-DOF time history (METHOD.md section 8): the steady-spin trim with an
  angle-of-attack perturbation of 5 deg, pro-spin controls held, 10 s.  The start
  (init_flat_spin_perturbed.xml) is written from the 6-DOF trim of the bundled data base by
  spinjsb.simulate.write_flat_spin_ic_files.  With the bundled strip-theory estimate that trim
  is a STEEP spin (alpha 46.9 deg, lambda 0.375, Omega 3.86 rad/s, V 125.6 ft/s at 6000 ft):
  the flat point of the equilibrium technique is not an equilibrium of the full model with
  these data.  The script and file names keep the study's scenario name ("flat spin").
-->
<runscript name="flat_spin_perturbed">
  <description>Steady spin from the 6-DOF trim (steep with the bundled estimate) with an alpha perturbation, pro-spin controls, 10 s</description>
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
