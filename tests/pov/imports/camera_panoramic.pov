// The panoramic camera from POV-Ray's documentation and its measured mapping, with a tilted view
// and frame lengths of its own (docs/povray_model.md section 1).
global_settings { assumed_gamma 1 }
#include "direction_sphere.inc"
camera { panoramic right 1.5*x up 0.8*y direction 1.2*z location Centre look_at <0, 0.5, 0> }
