// spiral1 as a pigment (several arms, turned, default grey map and triangle wave) and as a normal
// with its arms and bump size. Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { spiral1 5 color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0, 0.3, 1>] } rotate 90*x scale 2 } }
sphere { <-1.6, 1, 0>, 1 pigment { spiral1 2 rotate <20, 30, 0> } }
sphere { <1.6, 1, 0>, 1 pigment { rgb 0.8 } normal { spiral1 3, 0.6 scale 0.5 } }
