// average of pigments with and without weights (each moved by the average's own transform too),
// leopard under a colour map, agate's built-in colour map without its turbulence (bands only),
// and a box of no thickness, which POV-Ray shows as its face. Checked against POV-Ray by
// pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { average pigment_map { [1 checker rgb 0, rgb 1] [3 gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }] } scale 0.7 } }
sphere { <-1.6, 1, 0>, 1 pigment { leopard color_map { [0 rgb <1, 0.9, 0.2>] [0.4 rgb <0.3, 0.1, 0>] } scale 0.15 } }
sphere { <1.6, 1, 0>, 1 pigment { average pigment_map { [1 rgb <0, 1, 0>] [1 onion color_map { [0 rgb 1] [1 rgb 0] } scale 0.3] } } }
box { <-1, 0, 1.5>, <1, 2, 1.5> pigment { agate agate_turb 0 scale 0.4 } finish { ambient 0.3 } }
