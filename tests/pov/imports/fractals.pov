// POV-Ray's fractal patterns (mandel, julia, magnet) with their colourings, side by side on
// flat panels (docs/povray_model.md section 5). Few iterations keep the chaotic rims, where
// rounding decides a pixel, small.
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.3 rgb <0.2, 0.8, 0.3>] [0.7 rgb <1, 0.7, 0.1>] [1 rgb 1] }
#macro Panel(X, Y, P)
  box { <-1.9, -1.4, 0>, <1.9, 1.4, 0.1> pigment { P } finish { ambient 1 diffuse 0 } translate <X, Y, 0> }
#end
Panel(-2, 1.5, pigment { mandel 12 exponent 3 exterior 2, 0.4 interior 1, 1 color_map { Map } scale 0.7 })
Panel(2, 1.5, pigment { julia <0.353, 0.288>, 12 interior 6, 0.5 exterior 8, 3 color_map { Map } scale 0.7 })
Panel(-2, -1.5, pigment { magnet 1 mandel 10 interior 2, 0.8 color_map { Map } translate <-0.8, 0, 0> scale 0.7 })
Panel(2, -1.5, pigment { magnet 2 julia <0.4, 0.3>, 10 exterior 7, 4 color_map { Map } scale 0.7 })
