// blob: sphere components that merge, a negative one that dents them, a cylinder component
// (hemispherical caps), a stretched and turned component, the old component syntax and a
// threshold. Checked against POV-Ray by pov.imports.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 50 }
light_source { <5, 10, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { checker rgb 0.3, rgb 0.8 } }
blob { threshold 0.6
  sphere { <-0.5, 0, 0>, 1, 1 }
  sphere { <0.5, 0, 0>, 1, strength 1 }
  sphere { <0, 0.6, -0.6>, 0.7, -1.5 }
  pigment { rgb <1, 0.5, 0.2> } finish { phong 0.5 } translate <-2.5, 0, 0> }
blob {
  cylinder { <-0.8, 0, 0>, <0.8, 0.3, 0>, 0.6, 2 }
  sphere { 0, 1, 1 scale <0.5, 1.4, 0.5> rotate 30 * z translate <0, 0, -0.3> }
  pigment { rgb <0.3, 0.9, 0.4> } rotate -20 * y }
blob { threshold 0.3 component 1, 1, <0, 0, 0> component 1, 0.8, <0.6, 0.5, 0>
  pigment { rgb <0.4, 0.5, 1> } translate <2.5, 0, 0> }
