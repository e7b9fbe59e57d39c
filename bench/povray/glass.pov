// POV-Ray 3.7 twin of scenes/glass.scene, for bench/compare_povray.sh (notes-example.pov and
// gallery.pov say how the camera, the lights and the opaque finishes are matched). The glass:
//   Transmission = 1, Diffuse = 0  ->  pigment { rgbt <0, 0, 0, 1> } finish { diffuse 0 }
//   IOR = n                        ->  interior { ior n }
//   Fresnel = true                 ->  reflection { 0, 1 fresnel on } conserve_energy (kr = F, kt = 1 - F)
//   Absorption = a (per unit)      ->  interior { fade_distance 1 fade_power 1001 fade_color 1 - a }
//                                      (fade_power >= 1000 is POV-Ray's exp(-(1 - fade_color) depth / fade_distance))
//   MaxDepth = 8                   ->  max_trace_level 9 (POV-Ray counts the camera ray)
// Not exact: POV-Ray applies the fading of a way inside only to the light refracted out at its
// end, not to what is reflected back inside there (raycast applies Beer's law to all of it).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 9 adc_bailout 0 ambient_light 1 }
background { rgb <0.55, 0.65, 0.8> }
camera {
  perspective
  location <0, 3.2, -8.5>
  look_at <0, 1.1, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(19)) * image_width / image_height))
}
light_source { <-5, 9, -6> color rgb 0.85 }
light_source { <-300, 1000, -500> color rgb <0.25, 0.25, 0.22> parallel point_at <0, 0, 0> }

#declare Floor = texture { pigment { rgb <0.75, 0.72, 0.66> }
                           finish { ambient <0.06 / 0.75, 0.06 / 0.72, 0.06 / 0.66> diffuse 1 } }
#declare Red    = texture { pigment { rgb <0.85, 0.2, 0.15> } finish { ambient <0.08 / 0.85, 0.02 / 0.2, 0.02 / 0.15> diffuse 1 } }
#declare Yellow = texture { pigment { rgb <0.95, 0.75, 0.1> } finish { ambient <0.09 / 0.95, 0.07 / 0.75, 0.01 / 0.1> diffuse 1 } }
#declare Blue   = texture { pigment { rgb <0.15, 0.45, 0.9> } finish { ambient <0.02 / 0.15, 0.04 / 0.45, 0.09 / 0.9> diffuse 1 } }
#declare Green  = texture { pigment { rgb <0.2, 0.7, 0.3> } finish { ambient <0.02 / 0.2, 0.07 / 0.7, 0.03 / 0.3> diffuse 1 } }
#declare Glass  = texture { pigment { rgbt <0, 0, 0, 1> }
                            finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy } }
#macro Absorbing(A) fade_distance 1 fade_power 1001 fade_color <1, 1, 1> - A #end

plane    { <0, 1, 0>, 0 texture { Floor } }
cylinder { <-3.6, 0, 3>, <-3.6, 3.2, 3>, 0.25 texture { Red } }
cylinder { <-1.8, 0, 3>, <-1.8, 3.2, 3>, 0.25 texture { Yellow } }
cylinder { <0, 0, 3>, <0, 3.2, 3>, 0.25 texture { Blue } }
cylinder { <1.8, 0, 3>, <1.8, 3.2, 3>, 0.25 texture { Green } }
cylinder { <3.6, 0, 3>, <3.6, 3.2, 3>, 0.25 texture { Red } }
cylinder { <-4.5, 0.2, 2.2>, <4.5, 0.2, 2.2>, 0.2 texture { Yellow } }

#include "tumbler.inc"
sphere   { <2.5, 1.1, 0>, 1.1 texture { Glass } interior { ior 1.5 } }
object   { Tumbler translate <0.2, 0.002, 0.4> texture { Glass } interior { ior 1.5 } }
cylinder { <0.2, 0.187, 0.4>, <0.2, 1.5, 0.4>, 0.825 texture { Glass }
           interior { ior 1.33 Absorbing(<0.12, 0.05, 0.03>) } }
sphere   { <-2.6, 0.9, -0.5>, 0.9 texture { Glass } interior { ior 1.5 Absorbing(<0.1, 1.4, 1.8>) } }
