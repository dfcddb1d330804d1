// A pigment, finish or normal given after a layered texture changes its top layer only, as
// POV-Ray renders it, in a texture block and on the object; a pigment so given starts from the
// one it changes (its pattern and transforms stay unless given again).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -8> look_at <0, 0.3, 0> }
light_source { <3, 8, -6> rgb 1 }
#declare L = texture { pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0.2, 0.2, 1>] } } finish { ambient 0.1 diffuse 0.7 } }
             texture { pigment { checker rgbt <0, 0.4, 1, 0.5>, rgbt <0, 1, 0, 1> scale 0.5 } finish { ambient 0.1 diffuse 0.6 } }
sphere { <-2.4, 0.3, 0>, 1 texture { L finish { ambient 0.5 diffuse 0.2 phong 0.8 } } }
sphere { <0, 0.3, 0>, 1 texture { L pigment { checker rgbt <1, 1, 0, 0.3>, rgbt <0, 0, 0, 1> scale 0.4 } } }
sphere { <2.4, 0.3, 0>, 1 texture { L } finish { ambient 0.3 diffuse 0.3 } pigment { scale 2 } }
plane { y, -0.7 pigment { rgb 0.6 } }
