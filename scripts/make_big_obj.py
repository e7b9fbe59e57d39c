#!/usr/bin/python3
"""Writes a large scan-like OBJ mesh for the mesh-loading benchmarks (docs/speed.md).

A torus whose surface is displaced by a sum of waves, tessellated as a grid of
`--around` x `--tube` vertices and two triangles per grid cell: 4,800,000 triangles and
about 200 MB of text at the default size, with six decimals per coordinate as scanners
and exporters write them. No normals (`v` and `f` statements only). Needs NumPy (Debian: python3-numpy).

    scripts/make_big_obj.py out.obj [--around 2000] [--tube 1200]
"""
import argparse
import sys

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--around", type=int, default=2000, help="vertices along the torus (default 2000)")
    parser.add_argument("--tube", type=int, default=1200, help="vertices around the tube (default 1200)")
    args = parser.parse_args()
    nu, nv = args.around, args.tube
    if nu < 3 or nv < 3:
        sys.exit("--around and --tube must be at least 3")

    u = np.linspace(0, 2 * np.pi, nu, endpoint=False)[:, None]
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False)[None, :]
    bumps = 0.04 * np.sin(17 * u + 3 * v) * np.cos(11 * v - 5 * u) + 0.01 * np.sin(97 * u) * np.sin(61 * v)
    r = 0.6 + bumps
    x = (2 + r * np.cos(v)) * np.cos(u)
    y = (2 + r * np.cos(v)) * np.sin(u)
    z = r * np.sin(v)
    positions = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)

    i = np.arange(nu)[:, None]
    j = np.arange(nv)[None, :]
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    faces = np.stack([np.stack([a, b, c], axis=-1), np.stack([a, c, d], axis=-1)], axis=2).reshape(-1, 3) + 1

    with open(args.output, "w") as out:
        out.write(f"# make_big_obj.py: {nu} x {nv} torus grid, {len(faces)} triangles\n")
        np.savetxt(out, positions, fmt="v %.6f %.6f %.6f")
        np.savetxt(out, faces, fmt="f %d %d %d")


if __name__ == "__main__":
    main()
