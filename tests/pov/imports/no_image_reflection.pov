// no_image hides an object from the camera but not from its mirror or its shadow; no_reflection
// hides it from the mirror only; both hold for the parts of a union.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -8> look_at <0, 0.8, 0> }
light_source { <-4, 9, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
box { <-4, 0, 2>, <4, 4, 2.1> pigment { rgb 0.05 } finish { reflection 0.9 ambient 0 diffuse 0.1 } }
sphere { <-1.8, 1, 0>, 0.9 pigment { rgb <1, 0.3, 0.2> } no_image }
union {
  sphere { <1.8, 1, 0>, 0.9 }
  cylinder { <1.8, 0, -1.2>, <1.8, 2, -1.2>, 0.25 }
  pigment { rgb <0.2, 0.5, 1> }
  no_reflection
}
box { <-0.5, 0, -1>, <0.5, 1, 0> pigment { rgb <0.3, 1, 0.3> } }
