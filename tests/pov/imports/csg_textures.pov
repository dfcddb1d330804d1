// Textures on the parts of CSG objects, inherited and their own, on parts that are moved, turned
// and scaled, in a nested CSG: each pattern must stay where POV-Ray puts it, whichever frame glint
// reads the part's surface in.
global_settings { assumed_gamma 1 }
camera { location <0, 3, -10> look_at <0, 0.5, 0> }
light_source { <5, 10, -8> rgb 1 }
#declare Thing = intersection {
  sphere { 0, 1 }
  box { <-1, -1, -1>, <1, 1, 1> translate z * 0.4 rotate 45 * y }
  scale 1.5
}
object { Thing pigment { gradient x color_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } }
  rotate 20 * z translate <-2.2, 1, 0> }
difference {
  box { <-1, 0, -1>, <1, 2, 1> pigment { gradient z color_map { [0 rgb 0.1] [1 rgb <1, 0.9, 0.3>] } scale 0.5 }
    rotate 30 * y }
  union {
    sphere { <0, 2, 0>, 0.8 pigment { gradient y color_map { [0 rgb <0.2, 1, 0.4>] [1 rgb <1, 0.3, 0.8>] } scale 0.7 } rotate 10 * x }
    cylinder { <-2, 1, 0>, <2, 1, 0>, 0.3 pigment { onion scale 0.3 } translate -0.2 * z }
    rotate -15 * y
  }
  scale <1, 0.8, 1>
  translate <2, 0, 0>
}
plane { y, -1 pigment { checker rgb 0.8 rgb 0.3 } }
