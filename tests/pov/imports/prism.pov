// prism, linear splines: a frame (a sub-prism inside another leaves a hole), a conic sweep turned
// upside down, a wedge written without commas, and a clear prism whose faces must look out of
// the solid for it to refract. Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 45 }
light_source { <5, 10, -8> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.2, rgb 0.8 } }
prism { linear_spline 0, 1, 10, <0,0>, <3,0>, <3,2>, <0,2>, <0,0>, <0.5,0.5>, <2.5,0.5>, <2.5,1.5>, <0.5,1.5>, <0.5,0.5>
  translate <-3.5, 0, 0> pigment { rgb <1, 0.4, 0.2> } finish { phong 0.5 } }
prism { conic_sweep linear_spline 0.25, 1, 5, <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>
  rotate 180*x translate <2, 1.2, 0> scale 1.2 pigment { rgb <0.3, 0.9, 0.4> } }
prism { -0.5, 0.5, 4 <-1, -0.3>, <1, 0>, <-1, 0.3>, <-1, -0.3> translate <0, 0.5, -2> pigment { rgb <0.4, 0.5, 1> } }
prism { 0.05, 1.5, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> translate <0.2, 0, 1> rotate 30*y
  pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0 } interior { ior 1.5 } }
