// isosurface: a sphere of a function cut by its container box (the box's faces show where the
// solid reaches them), an open one (no faces), a torus in a container sphere with a threshold, a
// declared function, and an isosurface in a difference (with all_intersections: under POV-Ray's
// default max_trace 1 its shadow rays miss the hole and darken it, where glint finds every
// crossing). Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -8> look_at <0, 0.6, 0> angle 50 }
light_source { <5, 10, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -0.5 pigment { checker rgb 0.3, rgb 0.8 } }
#declare Torus = function { pow(sqrt(x * x + z * z) - 0.8, 2) + y * y }
isosurface { function { sqrt(x * x + y * y + z * z) - 1 } contained_by { box { <-1, -1, -0.7>, <1, 0.6, 1> } }
  max_gradient 1.2 pigment { rgb <1, 0.5, 0.2> } rotate 30 * y translate <-2.2, 0.5, 0> }
isosurface { function { sqrt(x * x + y * y + z * z) - 1 } contained_by { box { <-1, -1, -0.5>, <1, 1, 1> } } open
  pigment { rgb <0.3, 0.9, 0.4> } translate <0, 0.5, 1.5> }
isosurface { function { Torus(x, y, z) } threshold 0.09 contained_by { sphere { 0, 1.3 } } max_gradient 3
  pigment { rgb <0.4, 0.5, 1> } finish { phong 0.6 } rotate <60, 0, 20> translate <2.2, 0.6, 0> }
difference {
  box { <-0.6, -0.5, -0.6>, <0.6, 0.5, 0.6> }
  isosurface { function { x * x + z * z - 0.16 - 0.2 * y } contained_by { box { -1, 1 } } max_gradient 3 all_intersections }
  pigment { rgb <0.9, 0.9, 0.3> } translate <0, 0, -1.6>
}
