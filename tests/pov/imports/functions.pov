// User-defined functions: a function of its own parameters called inside another, a pattern
// function, a pigment function read at a moved point (.x, .blue), select(), comparisons and &, and
// a function called while parsing (the light's brightness). Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Sq = function(a) { a * a }
#declare Wave = function { 0.5 + 0.5 * sin(x * 3) * cos(z * 2) }
#declare Pig = function { pigment { checker rgb <1, 0.2, 0>, rgb <0, 0.3, 1> scale 0.5 } }
#declare Pat = function { pattern { leopard scale 0.2 } }
#declare K = Sq(3) - 8;
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <4, 8, -6> rgb K }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { function { select(x, Wave(x, y, z), min(1, Sq(z) / 4)) } color_map { [0 rgb <1, 1, 0.5>] [1 rgb <0.1, 0.2, 0.6>] } } }
sphere { <-1.6, 1, 0>, 1 pigment { function { pow(Pig(x, y, z).x, 2) * 0.5 + Pig(x * 2, y, z).blue * 0.5 } } }
sphere { <1.6, 1, 0>, 1 pigment { function { Pat(x, y, z) + (abs(y) < 0.5 & x > 0) * 0.3 } color_map { [0 rgb 0] [1 rgb <0, 1, 0>] } } }
