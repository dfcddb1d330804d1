sphere { 0, Radius pigment { rgb 1 } }
