// POV-Ray's image_map: planar (tiled and once), spherical and cylindrical projections, texel by
// texel and interpolated, an alpha channel and filter all (docs/povray_model.md section 5).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 0.6, 0> }
light_source { <4, 8, -8> rgb 1 }
plane { y, -1 pigment { image_map { png "image_map_texels.png" } rotate 90 * x scale 3 } }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_texels.png" once } }
  finish { ambient 0.3 } scale 1.6 translate <-3.8, 0.2, 0> }
sphere { 0, 1 pigment { image_map { png "image_map_texels.png" map_type 1 interpolate 2 } rotate 30 * y }
  translate <-0.9, 0.5, 0> }
cylinder { 0, y, 0.8 pigment { image_map { png "image_map_texels.png" map_type 2 interpolate 4 } scale <1, 1.2, 1> }
  translate <1.3, 0, 0> }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "image_map_alpha.png" filter all 0.3 } }
  finish { ambient 0.4 } scale 1.4 translate <2.4, 0.3, -1.5> }
