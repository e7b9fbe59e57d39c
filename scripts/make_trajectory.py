#!/usr/bin/python3
"""Writes a molecular trajectory and a scene that plays it (docs/animation.md, "Trajectories").

A rock-salt crystal of `--cells`^3 sodium and chloride ions (2,744 at the default 14, the
nearest-neighbour distance of NaCl, 2.82 angstrom) through which a compression wave runs along
x, one wavelength over the crystal and one period over the `--frames` frames (default 100), with
a small thermal jitter of every ion in every frame (a fixed seed: the same file every time). The
trajectory is a multi-frame .xyz file, each frame its atom count, a comment and its atoms, as
VMD reads and writes them; the scene's Blob names it, so `Frames` is the number of frames.

    scripts/make_trajectory.py OUTDIR [--cells 14] [--frames 100]
    raycast render OUTDIR/crystal-wave.scene -o frames/wave-%03d.png
"""
import argparse
import math
import os
import random
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("outdir")
    parser.add_argument("--cells", type=int, default=14, help="ions along each edge (default 14)")
    parser.add_argument("--frames", type=int, default=100, help="frames (models) of the trajectory (default 100)")
    args = parser.parse_args()
    if args.cells < 2 or args.frames < 1:
        sys.exit("--cells must be at least 2 and --frames at least 1")
    n, frames, spacing = args.cells, args.frames, 2.82
    size = (n - 1) * spacing
    amplitude, jitter = 0.7, 0.06
    rng = random.Random(17)
    ions = [("Na" if (i + j + k) % 2 == 0 else "Cl", i * spacing - size / 2, j * spacing - size / 2, k * spacing - size / 2)
            for i in range(n) for j in range(n) for k in range(n)]

    os.makedirs(args.outdir, exist_ok=True)
    with open(os.path.join(args.outdir, "crystal-wave.xyz"), "w") as out:
        for frame in range(frames):
            phase = 2 * math.pi * frame / frames
            out.write(f"{len(ions)}\nrock salt, compression wave along x, frame {frame + 1} of {frames}\n")
            for element, x, y, z in ions:
                dx = amplitude * math.sin(2 * math.pi * (x + size / 2) / size - phase)
                out.write(f"{element} {x + dx + rng.gauss(0, jitter):.4f} {y + rng.gauss(0, jitter):.4f} "
                          f"{z + rng.gauss(0, jitter):.4f}\n")
    eye = 1.9 * size
    with open(os.path.join(args.outdir, "crystal-wave.scene"), "w") as out:
        out.write(f"""// A compression wave through a rock-salt crystal of {len(ions)} ions, {frames} frames: one model of
// crystal-wave.xyz per frame. Written by scripts/make_trajectory.py.
Image  {{ Width = 640; Height = 480; Samples = 4; Background = 0.05, 0.07, 0.15; }}
Camera {{ Position = {eye:.3f}, {0.8 * eye:.3f}, {-1.4 * eye:.3f}; LookAt = 0, 0, 0; FieldOfView = 35; }}
Light  {{ Direction = -1, -1.5, 1; Intensity = 0.9, 0.9, 0.9; }}
Light  {{ Position = {-2 * eye:.3f}, {eye:.3f}, {-2 * eye:.3f}; Intensity = 0.3, 0.3, 0.35; }}
Material {{ Id = 1; Specular = 0.4, 0.4, 0.4; Shininess = 40; Ambient = 0.08, 0.08, 0.08; }}
Blob {{ File = "crystal-wave.xyz"; Threshold = 0.3; Colour = ByElement; Material.Id = 1; }}
""")


if __name__ == "__main__":
    main()
