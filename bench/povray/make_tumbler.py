#!/usr/bin/env python3
"""Writes the drinking glass of scenes/glass.scene for both renderers:

  scenes/meshes/tumbler.obj   raycast: a closed lathe mesh with per-corner normals (`vn`)
  bench/povray/tumbler.inc    POV-Ray 3.7: the same triangles as `smooth_triangle`s

The profile is a closed loop in (r, y), counter-clockwise, revolved about the y axis: the
outer wall, the rim, the inner wall and the thick bottom. Each profile edge keeps its own normal
(sharp corners between edges), smooth around the axis; every triangle faces out of the glass,
so a ray meets the side its geometric normal points to when it enters the glass.

usage: bench/povray/make_tumbler.py     (writes both files; they are committed)
"""
import math
import os

R, WALL, HEIGHT, BOTTOM, SEGMENTS = 0.9, 0.07, 2.2, 0.18, 96
PROFILE = [(0.0, 0.0), (R, 0.0), (R, HEIGHT), (R - WALL, HEIGHT), (R - WALL, BOTTOM), (0.0, BOTTOM)]


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    triangles = []  # ((p0, n0), (p1, n1), (p2, n2))
    for (r0, y0), (r1, y1) in zip(PROFILE, PROFILE[1:]):
        dr, dy = r1 - r0, y1 - y0
        length = math.hypot(dr, dy)
        nr, ny = dy / length, -dr / length  # right of a counter-clockwise loop: outward
        for j in range(SEGMENTS):
            a0, a1 = 2 * math.pi * j / SEGMENTS, 2 * math.pi * (j + 1) / SEGMENTS

            def corner(r, y, a):
                return ((r * math.cos(a), y, r * math.sin(a)), (nr * math.cos(a), ny, nr * math.sin(a)))

            p00, p10, p11, p01 = corner(r0, y0, a0), corner(r1, y1, a0), corner(r1, y1, a1), corner(r0, y0, a1)
            quad = [(p00, p10, p11), (p00, p11, p01)]
            if r0 == 0:
                quad = [(p00, p10, p11)]
            if r1 == 0:
                quad = [(p00, p10, p01)]
            for tri in quad:
                (q0, _), (q1, _), (q2, _) = tri
                e1 = [q1[i] - q0[i] for i in range(3)]
                e2 = [q2[i] - q0[i] for i in range(3)]
                g = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
                mid = (nr * math.cos(0.5 * (a0 + a1)), ny, nr * math.sin(0.5 * (a0 + a1)))
                if sum(g[i] * mid[i] for i in range(3)) < 0:
                    tri = (tri[0], tri[2], tri[1])
                triangles.append(tri)

    def fmt(v):
        return " ".join(f"{c:.9g}" for c in v)

    with open(os.path.join(root, "scenes", "meshes", "tumbler.obj"), "w") as obj:
        obj.write("# A drinking glass, written by bench/povray/make_tumbler.py\n")
        for tri in triangles:
            for p, _ in tri:
                obj.write(f"v {fmt(p)}\n")
            for _, n in tri:
                obj.write(f"vn {fmt(n)}\n")
        for i in range(len(triangles)):
            a, b, c = 3 * i + 1, 3 * i + 2, 3 * i + 3
            obj.write(f"f {a}//{a} {b}//{b} {c}//{c}\n")
    with open(os.path.join(root, "bench", "povray", "tumbler.inc"), "w") as inc:
        inc.write("// The drinking glass of scenes/meshes/tumbler.obj, written by make_tumbler.py\n")
        inc.write("#declare Tumbler = mesh {\n")
        for tri in triangles:
            # The same coordinates: the twins' cameras negate POV-Ray's right vector instead.
            inc.write("  smooth_triangle { " + ", ".join(f"<{fmt(p).replace(' ', ', ')}>, <{fmt(n).replace(' ', ', ')}>"
                                                      for p, n in tri) + " }\n")
        inc.write("  inside_vector <0, 0, 1>\n}\n")


if __name__ == "__main__":
    main()
