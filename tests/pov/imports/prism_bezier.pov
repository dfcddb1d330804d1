// prism, Bezier splines: a circle of four segments swept straight, and an oval swept conically
// and turned upside down; the walls are cut into 32 pieces a segment with the curve's normals,
// so silhouettes differ from POV-Ray's exact curve by a fraction of a pixel. pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 45 }
light_source { <5, 10, -8> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.2, rgb 0.8 } }
#declare K = 0.5523;
prism { bezier_spline 0, 1, 16,
  <1,0>, <1,K>, <K,1>, <0,1>,  <0,1>, <-K,1>, <-1,K>, <-1,0>,
  <-1,0>, <-1,-K>, <-K,-1>, <0,-1>,  <0,-1>, <K,-1>, <1,-K>, <1,0>
  translate <-2, 0, 0> pigment { rgb <1, 0.4, 0.2> } finish { phong 0.8 phong_size 20 } }
prism { bezier_spline conic_sweep 0.3, 1, 8,
  <1,0>, <1,1.5>, <-1,1.5>, <-1,0>,  <-1,0>, <-1,-1.5>, <1,-1.5>, <1,0>
  rotate 180*x translate <1.5, 1.2, 0> pigment { rgb <0.3, 0.9, 0.4> } finish { phong 0.6 } }
