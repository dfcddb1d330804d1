#declare I = 0;
#while (I < 10)
  #declare J1e308
#end
