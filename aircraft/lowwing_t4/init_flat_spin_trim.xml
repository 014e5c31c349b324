<?xml version="1.0"?>
<!-- flat-spin trim; NOT a converged trim: best iterate of the 6-DOF trim, residual 8.35e-03; spinjsb.simulate.write_flat_spin_ic_files -->
<initialize name="flat_spin_trim" version="2.0">
  <planet_rotation_rate unit="RAD"> 0.0 </planet_rotation_rate>
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 0.0 </latitude>
    <longitude unit="DEG"> 0.0 </longitude>
    <altitudeMSL unit="FT"> 6000.0 </altitudeMSL>
  </position>
  <orientation unit="RAD" frame="LOCAL">
    <roll> -0.10458042842871179 </roll>
    <pitch> -0.411027339879544 </pitch>
    <yaw> 0.24054894150761214 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="BODY">
    <x> 40.10547550508666 </x>
    <y> -13.102871721916731 </y>
    <z> 93.18556996670532 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">
    <roll> 1.668312954515032 </roll>
    <pitch> -0.3995726926232199 </pitch>
    <yaw> 3.8067821839231315 </yaw>
  </attitude_rate>
</initialize>
