#version 3.7;
sphere { 0, 1 pigment { rgb 1 } }
blob { threshold 0.5 sphere { 0, 1, 1 } }
