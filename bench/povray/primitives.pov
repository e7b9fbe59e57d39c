// POV-Ray 3.7 twin of scenes/primitives.scene, for bench/compare_povray.sh (see csg.pov). POV-Ray's
// torus lies in its x-z plane about y, as raycast's default Axis; its disc takes the inner radius
// as hole radius.
// POV-Ray's checker shows its first colour where floor(x) + floor(y) + floor(z) is odd, the
// contract's Diffuse where it is even, so the floor's two colours are listed Diffuse2 first.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light 0 }
background { rgb <0.6, 0.7, 0.85> }
camera {
  perspective
  location <0, 4, -10>
  look_at <0, 1, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(20)) * image_width / image_height))
}
light_source { <-5, 9, -7> color rgb 0.85 }
light_source { <-600, 1000, -500> color rgb 0.3 parallel point_at <0, 0, 0> }

#declare Floor = texture { pigment { checker rgb <0.2, 0.2, 0.25> rgb 0.9 } finish { ambient 0 diffuse 1 } }
#declare Red   = texture { pigment { rgb <0.85, 0.3, 0.25> } finish { ambient 0 diffuse 1 phong 0.4 phong_size 40 } }
#declare Gold  = texture { pigment { rgb <0.95, 0.75, 0.3> } finish { ambient 0 diffuse 1 phong 0.6 phong_size 80 reflection { 0.25 } } }
#declare Green = texture { pigment { rgb <0.3, 0.7, 0.45> } finish { ambient 0 diffuse 1 phong 0.3 phong_size 32 } }
#declare Blue  = texture { pigment { rgb <0.35, 0.5, 0.9> } finish { ambient 0 diffuse 1 phong 0.5 phong_size 60 } }

plane { <0, 1, 0>, -0.5 translate <0, 0.5, 0> texture { Floor } }
box   { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8> rotate <0, 30, 0> translate <-3.2, 0, 0.5> texture { Red } }
torus { 1, 0.35 rotate <60, 0, 0> translate <0, 1.3, 0.8> texture { Gold } }
cone  { <0, 0, 0>, 0.8, <0, 2, 0>, 0 translate <2.6, 0, 1.2> texture { Green } }
cone  { <0, 0, 0>, 0.6, <0, 0.9, 0>, 0.3 scale <1, 1, 0.6> translate <1.8, 0, -1.6> texture { Blue } }
disc  { <0, 0.01, 0>, <0, 1, 0>, 1.1, 0.7 translate <-1.2, 0, -2> texture { Blue } }
