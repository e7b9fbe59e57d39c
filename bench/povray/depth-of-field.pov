// POV-Ray 3.7 twin of scenes/depth-of-field.scene, for bench/compare_povray.sh (gallery.pov says
// how the camera, lights and finishes are matched). The thin lens:
//   Aperture = A; FocalDistance = f  ->  aperture A focal_point o + f l blur_samples n variance 0
// (POV-Ray's aperture is the lens diameter too; variance 0 takes all n samples). Not exact:
// POV-Ray places a sample's point in focus at distance f along its ray, not on the plane at f
// along l, and draws its own lens pattern (with sub-pixel jitter), so the two agree as both
// converge; raycast's 36 samples per pixel meet POV-Ray's 36 blur samples.
// raycast-spp: 36
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 adc_bailout 0 ambient_light 1 }
background { rgb <0.55, 0.65, 0.8> }
#declare Eye = <2.5, 2.2, -9>;
#declare Target = <0, 0.7, 0.5>;
camera {
  perspective
  location Eye
  look_at Target
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(17)) * image_width / image_height))
  aperture 0.2
  focal_point Eye + 8.65 * vnormalize(Target - Eye)
  blur_samples 36
  variance 0
}
light_source { <-4, 8, -6> color rgb 0.85 }
light_source { <-300, 1000, -500> color rgb 0.2 parallel point_at <0, 0, 0> }

#declare Floor  = texture { pigment { rgb <0.7, 0.68, 0.64> } finish { ambient <0.05 / 0.7, 0.05 / 0.68, 0.05 / 0.64> diffuse 1 reflection { 0.15 } } }
#declare Red    = texture { pigment { rgb <0.9, 0.25, 0.15> } finish { ambient <0.04 / 0.9, 0.01 / 0.25, 0.01 / 0.15> diffuse 1 phong 0.5 phong_size 60 } }
#declare Yellow = texture { pigment { rgb <0.95, 0.75, 0.1> } finish { ambient <0.05 / 0.95, 0.04 / 0.75, 0> diffuse 1 phong 0.5 phong_size 60 } }
#declare Green  = texture { pigment { rgb <0.2, 0.7, 0.3> } finish { ambient <0.01 / 0.2, 0.04 / 0.7, 0.02 / 0.3> diffuse 1 phong 0.5 phong_size 60 } }
#declare Blue   = texture { pigment { rgb <0.15, 0.45, 0.9> } finish { ambient <0.01 / 0.15, 0.02 / 0.45, 0.05 / 0.9> diffuse 1 phong 0.5 phong_size 60 } }

plane  { <0, 1, 0>, 0 texture { Floor } }
sphere { <1.2, 0.7, -5>, 0.7 texture { Red } }
sphere { <-0.6, 0.7, -2.5>, 0.7 texture { Yellow } }
sphere { <0.6, 0.7, 0>, 0.7 texture { Green } }
sphere { <-1.2, 0.7, 2.5>, 0.7 texture { Blue } }
sphere { <0, 0.7, 5>, 0.7 texture { Red } }
sphere { <-2.4, 0.7, 7.5>, 0.7 texture { Yellow } }
