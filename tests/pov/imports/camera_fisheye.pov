// The fisheye camera from POV-Ray's documentation and its measured mapping, with a tilted view
// and frame lengths of its own (docs/povray_model.md section 1).
global_settings { assumed_gamma 1 }
#include "direction_sphere.inc"
camera { fisheye angle 200 right 1.6*x up 1.2*y location Centre look_at <0, 0.5, 0> }
