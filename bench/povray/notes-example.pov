// POV-Ray 3.7 twin of scenes/notes-example.scene, for bench/compare_povray.sh.
// Matched to raycast's shading: linear light (assumed_gamma 1), diffuse 1, no ambient, no light
// fading, constant reflection, no adaptive depth cut-off; POV-Ray is left-handed, so the camera's
// right vector is negated to give raycast's right-handed picture.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light 0 }
background { rgb <0.05, 0.07, 0.15> }
camera {
  perspective
  location <20, 20, -60>
  look_at <20, 20, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(15)) * image_width / image_height))
}
light_source { <0, 240, -100> color rgb <1, 1, 1> }
sphere {
  <20, 20, 0>, 9
  pigment { rgb <1, 1, 0> }
  finish { ambient 0 emission 0 diffuse 1 specular 0 phong 0 reflection { 0.5 } }
}
