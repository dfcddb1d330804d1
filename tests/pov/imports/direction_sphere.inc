// Shared by the camera_*.pov scenes: a sphere about the eye whose colour is the direction from the
// centre (red x, green y, blue z), so that any wrong ray direction shows, and a box and a plane
// to see the projection bend them.
#declare Centre = <1, 2, -3>;  // the functions below spell it out: POV-Ray reads no vectors there
sphere { Centre, 50
  pigment { average pigment_map {
    [1 function { (x - 1) / 100 + 0.5 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { (y - 2) / 100 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 function { (z + 3) / 100 + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } }
  finish { ambient 1 diffuse 0 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } finish { ambient 0.2 diffuse 0.8 } }
box { <-1, 0, -1>, <1, 1.5, 1> rotate 30 * y pigment { rgb <1, 0.6, 0.2> } finish { phong 0.5 } }
light_source { <5, 10, -8> rgb 1 }
