// POV-Ray 3.7 twin of scenes/gallery.scene, for bench/compare_povray.sh (see notes-example.pov
// for how the shading is matched). raycast's absolute Ambient becomes POV-Ray's ambient divided
// by the pigment, which POV-Ray multiplies back; quadric coefficients map from raycast's
// Ax^2 + 2Bxy + ... form to POV-Ray's <A,E,H>, <2B,2C,2F>, <2D,2G,2I>, J.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 adc_bailout 0 ambient_light 1 }
background { rgb <0.55, 0.65, 0.8> }
camera {
  perspective
  location <0, 5, -16>
  look_at <0, 1.2, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(20)) * image_width / image_height))
}
light_source { <-8, 14, -10> color rgb 0.8 }
light_source { <-400, 1000, -600> color rgb <0.35, 0.35, 0.3> parallel point_at <0, 0, 0> }

#declare Floor  = finish { ambient 0.05 / 0.6 diffuse 1 reflection { 0.25 } }
#declare Red    = finish { ambient <0.05 / 0.9, 0.01 / 0.2, 0.01 / 0.15> diffuse 1 phong 0.6 phong_size 60 }
#declare Mirror = finish { ambient 0 diffuse 1 phong 0.3 phong_size 32 reflection { 0.8 } }
#declare Blue   = finish { ambient <0.02 / 0.2, 0.05 / 0.6, 0.08 / 0.9> diffuse 1 phong 0.4 phong_size 20 }
#declare Yellow = finish { ambient <0.08, 0.06 / 0.8, 0> diffuse 1 }
#declare Green  = finish { ambient <0.02 / 0.3, 0.06 / 0.8, 0.02 / 0.3> diffuse 1 phong 0.5 phong_size 80 }

plane    { <0, 1, 0>, 0 pigment { rgb 0.6 } finish { Floor } }
sphere   { <-4.5, 1.5, 0>, 1.5 pigment { rgb <0.9, 0.2, 0.15> } finish { Red } }
sphere   { <0, 2, 3>, 2 pigment { rgb 0.1 } finish { Mirror } }
cylinder { <4.2, 0, -1>, <4.2, 3, -1>, 0.8 pigment { rgb <0.2, 0.6, 0.9> } finish { Blue } }
cylinder { <-1.5, 0.4, -3.5>, <1.5, 0.4, -3.0>, 0.4 open pigment { rgb <1, 0.8, 0.1> } finish { Yellow } }
triangle { <5, 0, 3>, <8, 0, 5>, <6.5, 4, 4> pigment { rgb <1, 0.8, 0.1> } finish { Yellow } }
quadric  { <0.69444, 1.5625, 2.77778>, <0, 0, 0>, <2.5, -2.5, 5.55556>, 5.02778
           bounded_by { box { <-3.1, -0.1, -1.7>, <-0.5, 1.7, -0.3> } }
           pigment { rgb <0.3, 0.8, 0.3> } finish { Green } }
quadric  { <1, 0, 1>, <0, 0, 0>, <13, -1, -8>, 58.25
           clipped_by { box { <-9, 0, 1.5>, <-4, 3, 6.5> } } bounded_by { clipped_by }
           pigment { rgb <0.2, 0.6, 0.9> } finish { Blue } }
quadric  { <1, 0, -1>, <0, 0, 0>, <-6, -1, -9>, -9.75
           clipped_by { box { <2.2, 0.5, -5.3>, <3.8, 2.5, -3.7> } } bounded_by { clipped_by }
           pigment { rgb <0.9, 0.2, 0.15> } finish { Red } }
