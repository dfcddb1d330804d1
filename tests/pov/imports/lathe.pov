// lathe: a linear thick-walled cup (a closed curve), a quadratic, a cubic and a Bezier vase, and a
// clear cubic one that must refract (its faces look out of the solid). Checked against POV-Ray by
// pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <5, 10, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.3, rgb 0.8 } }
lathe { linear_spline 5, <0.6, 0>, <0.9, 0>, <0.9, 1.5>, <0.6, 1.5>, <0.6, 0> pigment { rgb <1, 0.5, 0.2> } translate <-3, 0, 0> }
lathe { quadratic_spline 6, <0.5, -1>, <1, 0>, <0.5, 1>, <1.2, 2>, <0.6, 3>, <1, 4> pigment { rgb <0.3, 0.9, 0.4> } scale 0.6 translate <-1, 0, 1> }
lathe { cubic_spline 6, <0.5, -1>, <1, 0>, <0.5, 1>, <1.2, 2>, <0.6, 3>, <1, 4> pigment { rgb <0.4, 0.5, 1> } finish { phong 0.6 } scale 0.6 translate <1, 0, 1> }
lathe { bezier_spline 8, <0, 0>, <1.2, 0>, <0.2, 1>, <0.5, 1.5>, <0.5, 1.5>, <0.8, 2>, <0.6, 2.5>, <0, 2.5> pigment { rgb <0.9, 0.9, 0.3> } translate <3, 0, 0> }
lathe { cubic_spline 7, <0, -0.5>, <0, 0>, <0.8, 0.2>, <0.6, 1>, <0.3, 1.4>, <0, 1.5>, <0, 2>
  pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0 } interior { ior 1.5 } translate <0, 0, -2> }
