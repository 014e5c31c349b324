<?xml version="1.0"?>
<!-- spin entry: 1-g glide at 8000 ft, 150 ft/s, alpha 6 deg, flight path -7 deg; spinjsb.simulate.write_spin_entry_ic -->
<initialize name="spin_entry" version="2.0">
  <planet_rotation_rate unit="RAD"> 0.0 </planet_rotation_rate>
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 0.0 </latitude>
    <longitude unit="DEG"> 0.0 </longitude>
    <altitudeMSL unit="FT"> 8000.0 </altitudeMSL>
  </position>
  <orientation unit="RAD" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> -0.017453292519943292 </pitch>
    <yaw> 0.0 </yaw>
  </orientation>
  <velocity unit="FT/SEC" frame="BODY">
    <x> 149.178284305241 </x>
    <y> 0.0 </y>
    <z> 15.679269490148021 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">
    <roll> 0.0 </roll>
    <pitch> 0.0 </pitch>
    <yaw> 0.0 </yaw>
  </attitude_rate>
</initialize>
