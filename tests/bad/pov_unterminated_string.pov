#declare S = "never closed;
