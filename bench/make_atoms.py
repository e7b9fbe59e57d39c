#!/usr/bin/env python3
"""Writes a large XYZ molecule and a scene that draws it as a Blob (issue 20: ten million atoms).

    bench/make_atoms.py N OUT_DIR

OUT_DIR/atoms-N.xyz holds N atoms spread uniformly through a cube at about a protein's density
(one atom per 11 cubic angstrom), a mix of C, N, O, H and S, one `El x y z` line each with the
coordinates in columns of ten (36 bytes a line: 10,000,000 atoms are 360 MB, as molecular
exporters write them); OUT_DIR/atoms-N.scene is a Blob of that file seen from outside the cube.
The positions come from a fixed seed, so a size always gives the same file.
"""
import random
import sys


def main():
    count = int(sys.argv[1])
    out = sys.argv[2].rstrip("/")
    side = (count * 11.0) ** (1.0 / 3.0)
    rng = random.Random(20)
    elements = ["C"] * 5 + ["H"] * 8 + ["N"] * 2 + ["O"] * 2 + ["S"]
    with open(f"{out}/atoms-{count}.xyz", "w") as f:
        f.write(f"{count}\nrandom atoms at a protein's density, bench/make_atoms.py\n")
        lines = []
        for _ in range(count):
            x, y, z = rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side)
            lines.append(f"{rng.choice(elements):<2} {x:10.4f} {y:10.4f} {z:10.4f}\n")
            if len(lines) == 100000:
                f.write("".join(lines))
                lines.clear()
        f.write("".join(lines))
    c = side / 2
    with open(f"{out}/atoms-{count}.scene", "w") as f:
        f.write(f"""// {count} random atoms (bench/make_atoms.py), one Gaussian each.
Image  {{ Width = 1920; Height = 1080; Background = 0.02, 0.02, 0.05; }}
Camera {{ Position = {c:.1f}, {c:.1f}, {-1.6 * side:.1f}; LookAt = {c:.1f}, {c:.1f}, {c:.1f}; FieldOfView = 40; }}
Light  {{ Position = {-side:.1f}, {2 * side:.1f}, {-2 * side:.1f}; Intensity = 0.9, 0.9, 0.9; }}
Material {{ Id = 1; Diffuse = 0.8, 0.8, 0.8; Ambient = 0.05, 0.05, 0.05; }}
Blob {{ File = "atoms-{count}.xyz"; Threshold = 0.2; Colour = ByElement; Material.Id = 1; }}
""")


if __name__ == "__main__":
    main()
