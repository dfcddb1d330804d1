#declare A = "text";
sphere { 0, A + 1 }
