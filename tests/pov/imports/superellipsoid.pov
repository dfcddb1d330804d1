// superellipsoid: a rounded box, a rounded cylinder (along z), a sphere, an octahedron-like
// <2, 2>, a pinched star <3, 2.5>, turned and scaled. Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <5, 10, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { checker rgb 0.3, rgb 0.8 } }
superellipsoid { <0.1, 0.1> pigment { rgb <1, 0.5, 0.2> } rotate <10, 30, 0> translate <-2.6, 0, 0> }
superellipsoid { <1, 0.15> pigment { rgb <0.3, 0.9, 0.4> } scale <0.8, 0.8, 1.2> rotate <-30, 20, 0> }
superellipsoid { <1, 1> pigment { rgb <0.4, 0.5, 1> } finish { phong 0.7 } translate <2.6, 0, 0> }
superellipsoid { <2, 2> pigment { rgb <0.9, 0.9, 0.3> } rotate 20 * y translate <-1.3, 0, -2.5> }
superellipsoid { <3, 2.5> pigment { rgb <0.9, 0.4, 0.9> } rotate 30 * x translate <1.3, 0, -2.5> }
