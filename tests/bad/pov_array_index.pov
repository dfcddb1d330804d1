#declare A = array[3] { 1, 2, 3 };
sphere { 0, A[3] }
