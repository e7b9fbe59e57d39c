#!/usr/bin/env python3
"""Writes a cloud of n small spheres for both renderers, as a particle exporter would (one
Sphere block per line), with the sphere cloud of bench/scene_bench.cpp's layout: centres uniform
in a 20-unit cube, radius 3 / sqrt(n) so that the cloud covers about the same part of the picture
for every n, one point light, one material (no reflection: primary and shadow rays only).

  DIR/spheres-N.scene   raycast
  DIR/spheres-N.pov     POV-Ray 3.7, matched as bench/povray/notes-example.pov is

usage: bench/povray/make_spheres.py DIR N [N ...]
Then, e.g.: raycast render DIR/spheres-100000.scene -o a.png --width 1920 --height 1080 --threads 2 --stats
and povray +IDIR/spheres-100000.pov +Ob.png +W1920 +H1080 -D -GA +WT2 File_Gamma=1.0 -A
"""
import math
import os
import random
import sys


def write(directory, n):
    rng = random.Random(7)
    radius = 3.0 / math.sqrt(n)
    centres = [(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)) for _ in range(n)]
    with open(os.path.join(directory, f"spheres-{n}.scene"), "w") as f:
        f.write(f"// {n} spheres of radius {radius:.6g} (bench/povray/make_spheres.py)\n")
        f.write("Image { Background = 0.05, 0.07, 0.15; }\n")
        f.write("Camera { Position = 0, 0, -40; LookAt = 0, 0, 0; FieldOfView = 40; }\n")
        f.write("Light { Position = 30, 40, -50; Intensity = 1, 1, 1; }\n")
        f.write("Material { Id = 0; Diffuse = 0.9, 0.6, 0.3; }\n")
        for x, y, z in centres:
            f.write(f"Sphere {{ Center = {x:.6f}, {y:.6f}, {z:.6f}; Radius = {radius:.6g}; Material.Id = 0; }}\n")
    with open(os.path.join(directory, f"spheres-{n}.pov"), "w") as f:
        f.write(f"// {n} spheres, twin of spheres-{n}.scene (bench/povray/make_spheres.py)\n")
        f.write("#version 3.7;\n")
        f.write("global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light 0 }\n")
        f.write("background { rgb <0.05, 0.07, 0.15> }\n")
        f.write("camera { perspective location <0, 0, -40> look_at <0, 0, 0> up <0, 1, 0>\n")
        f.write("  right <-image_width / image_height, 0, 0>\n")
        f.write("  angle degrees(2 * atan(tan(radians(20)) * image_width / image_height)) }\n")
        f.write("light_source { <30, 40, -50> color rgb <1, 1, 1> }\n")
        f.write("#declare M = texture { pigment { rgb <0.9, 0.6, 0.3> }\n")
        f.write("  finish { ambient 0 emission 0 diffuse 1 specular 0 phong 0 } }\n")
        for x, y, z in centres:
            f.write(f"sphere {{ <{x:.6f}, {y:.6f}, {z:.6f}>, {radius:.6g} texture {{ M }} }}\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    for arg in sys.argv[2:]:
        write(sys.argv[1], int(arg))
