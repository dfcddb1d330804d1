// A sky_sphere of several pigments: each lies over the ones before it, seen through its filter
// and transmit, the lowest over the background.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 2, 0> angle 90 }
light_source { <3, 8, -6> rgb 1 }
background { rgb <0.3, 0, 0> }
sky_sphere {
  pigment { gradient y color_map { [0 rgbt <0.9, 0.9, 1, 0.4>] [1 rgb <0.1, 0.2, 0.7>] } }
  pigment { checker rgbt <1, 1, 1, 1>, rgbf <1, 0.6, 0.2, 0.5> scale 0.2 }
  pigment { radial frequency 8 color_map { [0 rgbt <0, 0, 0, 1>] [0.7 rgbt <0, 0, 0, 1>] [0.7 rgbft <0.2, 1, 0.2, 0.3, 0.3>] [1 rgbt <0.2, 1, 0.2, 0.6>] } }
  rotate 20 * x
}
plane { y, 0 pigment { rgb 0.5 } }
