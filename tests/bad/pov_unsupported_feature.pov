#version 3.7;
sphere { 0, 1 pigment { rgb 1 } }
julia_fractal { <-0.083, 0, -0.83, -0.025> }
