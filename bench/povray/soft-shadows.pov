// POV-Ray 3.7 twin of scenes/soft-shadows.scene, for bench/compare_povray.sh (gallery.pov says
// how the camera, lights and finishes are matched). The disc light:
//   Light { Position = p; Radius = r; Samples = n; }  ->  light_source { p area_light <2r, 0, 0>, <0, 0, 2r>,
//                                                          k, k circular orient jitter }
// (a disc of diameter 2r facing the shaded point, k x k jittered samples; k = 8 here, about
// raycast's 36 stratified samples or more). Not exact: POV-Ray scales its light by the share of
// unshadowed samples and shades with L towards the disc's centre, raycast shades with L towards
// each sample; and the two sample patterns differ, so the penumbrae agree only as both converge.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 adc_bailout 0 ambient_light 1 }
background { rgb <0.5, 0.6, 0.75> }
camera {
  perspective
  location <0, 4.5, -9>
  look_at <0, 0.9, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(18)) * image_width / image_height))
}
light_source { <-3, 7, -2> color rgb <0.9, 0.88, 0.82>
               area_light <2.4, 0, 0>, <0, 0, 2.4>, 8, 8 circular orient jitter }
light_source { <-200, 1000, -400> color rgb <0.12, 0.13, 0.16> parallel point_at <0, 0, 0> }

#declare Table    = texture { pigment { rgb <0.8, 0.76, 0.7> } finish { ambient <0.05 / 0.8, 0.05 / 0.76, 0.06 / 0.7> diffuse 1 } }
#declare Carbon   = texture { pigment { rgb <0.25, 0.25, 0.27> } finish { ambient <0.02 / 0.25, 0.02 / 0.25, 0.02 / 0.27> diffuse 1 phong 0.5 phong_size 50 } }
#declare Hydrogen = texture { pigment { rgb 0.92 } finish { ambient 0.05 / 0.92 diffuse 1 phong 0.4 phong_size 40 } }
#declare Bond     = texture { pigment { rgb <0.7, 0.7, 0.72> } finish { ambient <0.03 / 0.7, 0.03 / 0.7, 0.03 / 0.72> diffuse 1 } }
#declare Post     = texture { pigment { rgb <0.85, 0.3, 0.2> } finish { ambient <0.05 / 0.85, 0.02 / 0.3, 0.01 / 0.2> diffuse 1 } }

plane    { <0, 1, 0>, 0 texture { Table } }
sphere   { <0, 1.3, 0>, 0.45 texture { Carbon } }
sphere   { <0.635, 1.935, 0.635>, 0.28 texture { Hydrogen } }
sphere   { <-0.635, 1.935, -0.635>, 0.28 texture { Hydrogen } }
sphere   { <0.635, 0.665, -0.635>, 0.28 texture { Hydrogen } }
sphere   { <-0.635, 0.665, 0.635>, 0.28 texture { Hydrogen } }
cylinder { <0, 1.3, 0>, <0.635, 1.935, 0.635>, 0.08 texture { Bond } }
cylinder { <0, 1.3, 0>, <-0.635, 1.935, -0.635>, 0.08 texture { Bond } }
cylinder { <0, 1.3, 0>, <0.635, 0.665, -0.635>, 0.08 texture { Bond } }
cylinder { <0, 1.3, 0>, <-0.635, 0.665, 0.635>, 0.08 texture { Bond } }
cylinder { <2.6, 0, 0.8>, <2.6, 2.4, 0.8>, 0.3 texture { Post } }
