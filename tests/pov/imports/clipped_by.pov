// clipped_by: a sphere kept inside a plane and a box (the clip CSG keeps only the sphere's
// surface, so its inside shows), a torus clipped to its upper half after a rotation that does
// not move the clipper, and a quadric clipped by a box after a translation. Checked against
// POV-Ray by pov.imports (tests/pov/imports/thresholds.json).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at 0 angle 40 }
light_source { <5, 10, -8> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -1.5 pigment { checker rgb 0.2, rgb 0.8 } }
sphere { 0, 1 scale 1.2 clipped_by { plane { x, 0.3 } box { -2, <2, 0.6, 2> } } translate -1.2*x
  pigment { rgb <1, 0.4, 0.2> } finish { phong 0.5 } }
torus { 1, 0.4 rotate 90*x clipped_by { box { <-2, 0, -1>, <2, 2, 1> } } translate <1.4, 0, 0>
  pigment { rgb <0.3, 0.9, 0.4> } }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.16 translate <0, 0, -1.5>
  clipped_by { box { <-1, -1.5, -2>, <1, -0.4, 0> } } pigment { rgb <0.9, 0.9, 1> } }
