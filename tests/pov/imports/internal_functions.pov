// functions.inc's internal functions glint has, as isosurfaces with thresholds that tell their
// scale apart: f_sphere, f_torus, f_rounded_box, f_ellipsoid (threshold 1.5, where a squared form
// would differ) and f_r. Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "functions.inc"
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <5, 10, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { checker rgb 0.3, rgb 0.8 } }
isosurface { function { f_sphere(x, y, z, 0.8) } threshold 0.1 contained_by { box { -1, 1 } }
  pigment { rgb <1, 0.5, 0.2> } translate <-2.5, 0, 0> }
isosurface { function { f_torus(x, y, z, 0.8, 0.25) } threshold 0.05 contained_by { box { -1.2, 1.2 } }
  pigment { rgb <0.3, 0.9, 0.4> } rotate -40 * x translate <0, 0, 0> }
isosurface { function { f_rounded_box(x, y, z, 0.15, 0.5, 0.7, 0.6) } threshold 0.05 contained_by { box { -1, 1 } }
  pigment { rgb <0.4, 0.5, 1> } rotate <20, 30, 0> translate <2.5, 0, 0> }
isosurface { function { f_ellipsoid(x, y, z, 1.5, 2, 1) } threshold 1.5 contained_by { box { -1.6, 1.6 } } max_gradient 3
  pigment { rgb <0.9, 0.9, 0.3> } translate <-1.2, 0, -2.5> }
isosurface { function { f_r(x, y, z) - 0.3 * y } threshold 0.6 contained_by { box { -1, 1 } } max_gradient 1.5
  pigment { rgb <0.9, 0.4, 0.9> } translate <1.3, 0, -2.5> }
