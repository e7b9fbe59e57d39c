// Twin of scenes/torus.scene: the same torus function as a POV-Ray 3.7 isosurface
// (z negated for POV-Ray's left-handed axes; angle = the horizontal field of view of a 40 degree
// vertical one at 16:9). |grad f| is at most about 4 on the surface (27 at the box's far corners,
// where f is far from zero), so max_gradient 12 is safe near the surface; accuracy is POV-Ray's
// default.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.05, 0.07, 0.15> }
camera { location <0, 2.2, 3.2> look_at <0, 0, 0> right x * image_width / image_height angle 65.810435 }
light_source { <3, 5, 4> rgb 1 }
isosurface {
    function { pow(x * x + y * y + z * z + 0.8775, 2) - 4 * (x * x + z * z) }
    contained_by { box { <-1.4, -0.4, -1.4>, <1.4, 0.4, 1.4> } }
    max_gradient 12
    accuracy 0.001
    pigment { rgb <0.9, 0.6, 0.2> }
    finish { ambient 0 diffuse 1 phong 0.4 phong_size 40 }
}
