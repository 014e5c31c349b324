<?xml version="1.0" encoding="utf-8"?>
<!--
  Geometry of the NASA low-wing general-aviation research airplane (modified Grumman American
  AA-1 Yankee), tail configuration four, for the strip-theory estimate of the rotary-balance
  and oscillatory data base (spinjsb.estimate).

  Frame: body axes with the origin AT THE C.G. (25.5 % m.a.c.): x forward, y right, z down, ft.
  Every number carries a note: either a cited source, or "estimated:" and how.

  Sources:
  [TM]   D. R. Riley, NASA TM-86309 (1985), Table I (read from a public
         transcription of the report): S = 98.11 ft^2, b = 24.46 ft,
         m.a.c. 4.00 ft, moment reference on the fuselage centre line.
  [TB]   Tischler and Barlow (study): c.g. at 25.5 % m.a.c.; tail configuration four =
         horizontal tail low on the fuselage, vertical tail and rudder entirely above it.
  [PUB]  Published AA-1 Yankee specification data (manufacturer's brochure figures repeated
         in Jane's All the World's Aircraft): overall length 19 ft 3 in, constant-chord
         (rectangular) wing of NACA 64-415 section.
  Anything else is ESTIMATED, from typical proportions of a two-seat light airplane of this
  size (three-view proportions), as each note says.  The tail geometry of configuration four
  is not published anywhere available here.
-->
<geometry name="lowwing_t4" frame="body axes at the c.g.: x fwd, y right, z down" unit="ft">
  <wing>
    <!-- Rectangular wing: the m.a.c. equals the chord, so the c.g. at 25.5 % m.a.c. puts the
         leading edge 0.255 * 4.00 = 1.02 ft ahead of the c.g. -->
    <span_ft note="[TM] 24.46 ft (the value consistent with S and AR 6.10)">24.46</span_ft>
    <root_chord_ft note="[TM] m.a.c. 4.00 ft; [PUB] constant-chord wing (S/b = 4.01 ft)">4.00</root_chord_ft>
    <tip_chord_ft note="[PUB] constant-chord wing: tip chord = root chord">4.00</tip_chord_ft>
    <le_x_ft note="[TB]+[TM]: c.g. at 25.5 % of the 4.00 ft chord: 0.255 * 4.00">1.02</le_x_ft>
    <z_ft note="estimated: low wing, chord plane about 1 ft below the c.g. (cabin floor, occupants and engine above the wing)">1.0</z_ft>
    <dihedral_deg note="estimated: typical low-wing light-airplane dihedral, 5 deg">5.0</dihedral_deg>
    <aileron_inner_eta note="estimated: ailerons on the outer 40 % of each semi-span (three-view proportion)">0.55</aileron_inner_eta>
    <aileron_outer_eta note="estimated: ailerons end just inboard of the tip">0.95</aileron_outer_eta>
    <aileron_chord_fraction note="estimated: typical plain-aileron chord ratio">0.25</aileron_chord_fraction>
    <stall_alpha_deg note="estimated: section stall of NACA 64-415 near 16 deg (Abbott and von Doenhoff, Theory of Wing Sections, 1959, at Re 6e6)">16.0</stall_alpha_deg>
  </wing>

  <fuselage>
    <!-- Stations from the spinner (x = +6.0 ft) to the tail cone end; overall length 19.25 ft
         [PUB] puts the tail end at 6.0 - 19.25 = -13.25 ft.  Nose position: estimated (engine
         and firewall about 5 ft ahead of the wing leading edge).  width = plan-view width,
         height = side-view height, zc = height of the section centroid (z down). -->
    <station x_ft="6.0"    width_ft="0.6" height_ft="0.6" zc_ft="0.2"  note="estimated: spinner"/>
    <station x_ft="5.4"    width_ft="2.6" height_ft="2.4" zc_ft="0.2"  note="estimated: cowling behind the spinner"/>
    <station x_ft="3.8"    width_ft="3.0" height_ft="2.8" zc_ft="0.1"  note="estimated: firewall"/>
    <station x_ft="2.0"    width_ft="3.3" height_ft="3.6" zc_ft="-0.2" note="estimated: windshield"/>
    <station x_ft="0.0"    width_ft="3.4" height_ft="4.0" zc_ft="-0.4" note="estimated: cabin (two seats side by side, about 40 in wide)"/>
    <station x_ft="-2.5"   width_ft="3.2" height_ft="3.6" zc_ft="-0.4" note="estimated: rear of canopy"/>
    <station x_ft="-5.0"   width_ft="2.4" height_ft="2.6" zc_ft="-0.2" note="estimated: tail cone"/>
    <station x_ft="-8.0"   width_ft="1.6" height_ft="1.9" zc_ft="-0.1" note="estimated: tail cone"/>
    <station x_ft="-11.0"  width_ft="0.9" height_ft="1.3" zc_ft="-0.1" note="estimated: tail cone at the tail surfaces"/>
    <station x_ft="-13.25" width_ft="0.4" height_ft="0.8" zc_ft="-0.1" note="[PUB] length 19.25 ft from the spinner; size estimated"/>
    <frontal_area_ft2 note="estimated: maximum cross-section, about 0.8 * 3.4 ft * 4.0 ft (rounded corners)">10.9</frontal_area_ft2>
  </fuselage>

  <horizontal_tail>
    <span_ft note="estimated: about one third of the wing span (three-view proportion of the AA-1)">8.0</span_ft>
    <root_chord_ft note="estimated: constant chord; area 20 ft^2 = 0.20 S, a typical light-airplane tail volume">2.5</root_chord_ft>
    <tip_chord_ft note="estimated: constant chord">2.5</tip_chord_ft>
    <le_x_ft note="estimated: leading edge 16.0 ft aft of the spinner (tail arm about 11 ft)">-10.0</le_x_ft>
    <z_ft note="[TB] configuration four: low on the fuselage; estimated 0.3 ft below the c.g. height (bottom of the tail cone)">0.3</z_ft>
    <elevator_chord_fraction note="estimated: typical elevator chord ratio">0.40</elevator_chord_fraction>
  </horizontal_tail>

  <vertical_tail>
    <!-- [TB] configuration four: the whole fin and rudder are above the horizontal tail. -->
    <root_z_ft note="estimated: fin root on top of the tail cone, 0.7 ft above the horizontal tail">-0.4</root_z_ft>
    <height_ft note="estimated: fin and rudder height 3.6 ft above the tail cone">3.6</height_ft>
    <root_chord_ft note="estimated: root chord including the rudder">3.2</root_chord_ft>
    <tip_chord_ft note="estimated: tip chord including the rudder">2.0</tip_chord_ft>
    <root_le_x_ft note="estimated: fin root leading edge just ahead of the horizontal tail leading edge">-9.8</root_le_x_ft>
    <tip_le_x_ft note="estimated: leading-edge sweep about 25 deg (1.7 ft over 3.6 ft)">-11.5</tip_le_x_ft>
    <rudder_chord_fraction note="estimated: typical rudder chord ratio of a light airplane">0.45</rudder_chord_fraction>
  </vertical_tail>
</geometry>
