#macro Forever(N)
  Forever(N + 1)
#end
#declare X = Forever(1);
