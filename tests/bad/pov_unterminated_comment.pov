sphere { 0, 1 }
/* a comment /* nested */ never closed
