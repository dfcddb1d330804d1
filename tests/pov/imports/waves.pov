// POV-Ray's waves as a pigment: the ripples' wave sources, each with its measured frequency,
// phase, which POV-Ray applies inside the pattern and again on its value.
#version 3.7;
global_settings { assumed_gamma 1 number_of_waves 4 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <3, 8, -6> rgb 1 }
plane { y, 0 pigment { waves color_map { [0 rgb <0.1, 0.1, 0.4>] [1 rgb <0.9, 0.9, 1>] } scale 0.8 } }
sphere { <-1.3, 1, 0>, 1 pigment { waves frequency 2 phase 0.15 color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.2>] } scale 0.5 } }
box { <0.3, 0, -0.7>, <2, 1.6, 0.7> pigment { waves triangle_wave color_map { [0 rgb 0.1] [1 rgb <0.4, 1, 0.5>] } scale 0.3 } }
