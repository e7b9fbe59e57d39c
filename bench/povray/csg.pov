// POV-Ray 3.7 twin of scenes/csg.scene, for bench/compare_povray.sh (see notes-example.pov for
// how the shading is matched). The same numbers give the same shapes: POV-Ray's rotate matrices
// equal raycast's, and the negated right vector turns its left-handed picture right-handed. A
// texture on a CSG applies to the operands that have none, as raycast's Material.Id does.
// POV-Ray's checker shows its first colour where floor(x) + floor(y) + floor(z) is odd, the
// contract's Diffuse where it is even, so the floor's two colours are listed Diffuse2 first.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light 0 }
background { rgb <0.55, 0.65, 0.8> }
camera {
  perspective
  location <0, 4.5, -9>
  look_at <0, 0.6, 0>
  up <0, 1, 0>
  right <-image_width / image_height, 0, 0>
  angle degrees(2 * atan(tan(radians(20)) * image_width / image_height))
}
light_source { <-6, 10, -8> color rgb 0.85 }
light_source { <-500, 1000, -800> color rgb 0.3 parallel point_at <0, 0, 0> }

#declare Floor = texture { pigment { checker rgb <0.25, 0.3, 0.35> rgb <0.85, 0.85, 0.8> }
                           finish { ambient 0 diffuse 1 reflection { 0.15 } } }
#declare Ivory = texture { pigment { rgb <0.92, 0.9, 0.85> } finish { ambient 0 diffuse 1 phong 0.5 phong_size 60 } }
#declare Pip   = texture { pigment { rgb <0.08, 0.08, 0.1> } finish { ambient 0 diffuse 1 } }
#declare Glass = texture { pigment { rgb <0.3, 0.55, 0.9> } finish { ambient 0 diffuse 1 phong 0.8 phong_size 120 reflection { 0.2 } } }
#declare Rust  = texture { pigment { rgb <0.85, 0.35, 0.2> } finish { ambient 0 diffuse 1 phong 0.4 phong_size 40 } }
#declare Gold  = texture { pigment { rgb <0.95, 0.8, 0.3> } finish { ambient 0 diffuse 1 } }

plane { <0, 1, 0>, -0.5 translate <0, 0.5, 0> texture { Floor } }

intersection {
  difference {
    box { <-1, -1, -1>, <1, 1, 1> }
    sphere { <0, 0, -1.05>, 0.22 texture { Pip } }
    sphere { <1.05, 0.45, -0.45>, 0.2 texture { Pip } }
    sphere { <1.05, -0.45, 0.45>, 0.2 texture { Pip } }
    sphere { <-0.45, 1.05, -0.45>, 0.2 texture { Pip } }
    sphere { <0, 1.05, 0>, 0.2 texture { Pip } }
    sphere { <0.45, 1.05, 0.45>, 0.2 texture { Pip } }
  }
  sphere { <0, 0, 0>, 1.45 }
  texture { Ivory }
  rotate <0, -25, 0>
  translate <-2.6, 1, 0>
}

intersection {
  sphere { <0, 0, -1.1>, 1.4 }
  sphere { <0, 0, 1.1>, 1.4 }
  texture { Glass }
  rotate <0, 30, 0>
  translate <0, 0.95, 1.5>
}

difference {
  difference {
    box { <-0.9, -0.9, -0.9>, <0.9, 0.9, 0.9> }
    union {
      cylinder { <-1.2, 0, 0>, <1.2, 0, 0>, 0.45 }
      cylinder { <0, -1.2, 0>, <0, 1.2, 0>, 0.45 }
      cylinder { <0, 0, -1.2>, <0, 0, 1.2>, 0.45 }
    }
  }
  sphere { <0.9, 0.9, -0.9>, 0.6 texture { Gold } }
  texture { Rust }
  rotate <0, 35, 0>
  translate <2.6, 0.9, 0>
}
