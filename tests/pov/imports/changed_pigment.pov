// A pigment given after a declared texture starts from the texture's own pigment: its pattern,
// colour map and transforms stay unless given again, and new transforms apply after the old.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -8> look_at <0, 0.3, 0> }
light_source { <3, 8, -6> rgb 1 }
#declare T = texture { pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0.2, 0.2, 1>] } scale 0.7 } finish { ambient 0.2 } }
sphere { <-2.4, 0.3, 0>, 1 texture { T pigment { checker rgb 1, rgb 0.1 scale 0.4 } } }
sphere { <0, 0.3, 0>, 1 texture { T rotate 30 * z pigment { scale 2 } } }
sphere { <2.4, 0.3, 0>, 1 texture { T } pigment { wood scale 0.3 } }
plane { y, -0.7 pigment { rgb 0.6 } }
