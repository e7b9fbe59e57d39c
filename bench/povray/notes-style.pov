// POV-Ray 3.7 twin of scenes/notes-style.scene, for bench/compare_povray.sh.
// Matched to raycast's shading as bench/povray/notes-example.pov is: linear light, no ambient,
// no light fading, constant reflection, the camera's right vector negated (POV-Ray is
// left-handed).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light 0 }
background { rgb <0.05, 0.07, 0.15> }
camera {
  perspective
  location <0, 2, -10>
  look_at <0, 1.6, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(20)) * image_width / image_height))
}
light_source { <-20, 30, -20> color rgb <0.6, 0.6, 0.6> }
light_source { <15, 20, -25> color rgb <0.5, 0.5, 0.5> }
#declare Matte = finish { ambient 0 emission 0 diffuse 1 specular 0 phong 0 }
plane { <0, 1, 0>, 0 pigment { rgb <0.8, 0.8, 0.8> } finish { Matte } }
sphere { <-2.5, 1, 0>, 1 pigment { rgb <0.9, 0.2, 0.1> } finish { Matte } }
sphere { <2.5, 1, 1>, 1 pigment { rgb <0.1, 0.7, 0.2> } finish { Matte } }
sphere { <0, 1.5, 2>, 1.5 pigment { rgb <0.2, 0.2, 0.3> } finish { Matte reflection { 0.6 } } }
