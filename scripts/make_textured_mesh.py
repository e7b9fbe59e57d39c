#!/usr/bin/env python3
"""Writes the textured mesh scene's files (scenes/textured-mesh.scene): a die as an OBJ whose
faces' texture coordinates (vt) pick the cells of a 3 x 2 atlas (scenes/textures/die.png), a
globe as an ASCII PLY with `u v` per vertex and a latitude-longitude map
(scenes/textures/globe.ppm), and floor tiles (scenes/textures/tiles.tga). Standard library only.
    scripts/make_textured_mesh.py [SCENES_DIR]"""
import math
import os
import struct
import sys
import zlib

scenes = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "scenes")


def write_png(path, width, height, pixel):
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def write_ppm(path, width, height, pixel):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (width, height))
        f.write(bytes(c for y in range(height) for x in range(width) for c in pixel(x, y)))


def write_tga(path, width, height, pixel):  # uncompressed true colour, top-left origin, BGR
    with open(path, "wb") as f:
        f.write(struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, width, height, 24, 0x20))
        f.write(bytes(c for y in range(height) for x in range(width) for c in reversed(pixel(x, y))))


# The die's atlas: cell k (0..5, row-major, 64 x 64 pixels) shows k + 1 pips on its own colour.
cell = 64
colours = [(235, 225, 200), (200, 60, 50), (60, 120, 200), (240, 190, 60), (90, 170, 90), (150, 90, 180)]
pips = {1: [(1, 1)], 2: [(0, 0), (2, 2)], 3: [(0, 0), (1, 1), (2, 2)], 4: [(0, 0), (0, 2), (2, 0), (2, 2)],
        5: [(0, 0), (0, 2), (1, 1), (2, 0), (2, 2)], 6: [(0, 0), (0, 1), (0, 2), (2, 0), (2, 1), (2, 2)]}


def die_pixel(x, y):
    k = (y // cell) * 3 + x // cell
    cx, cy = x % cell + 0.5, y % cell + 0.5
    if min(cx, cy, cell - cx, cell - cy) < 3:
        return (40, 35, 30)
    for px, py in pips[k + 1]:
        if math.hypot(cx - (14 + 18 * px), cy - (14 + 18 * py)) < 6.5:
            return (25, 25, 30)
    return colours[k]


def globe_pixel(x, y):  # 128 x 64: latitude bands, a meridian every 30 degrees, an equator
    lon, lat = x / 128 * 360, 90 - y / 64 * 180
    if abs(lat) < 1.5:
        return (220, 40, 40)
    if min(lon % 30, 30 - lon % 30) < 1.3 or min(lat % 30, 30 - lat % 30) < 1.3:
        return (245, 245, 235)
    return (40, 90 + int(60 * math.cos(math.radians(lat))), 170) if (int(lon // 30) + int((lat + 90) // 30)) % 2 else (60, 150, 80)


def tiles_pixel(x, y):  # 32 x 32: four tiles with grout
    if x % 16 < 1 or y % 16 < 1:
        return (90, 85, 80)
    return (205, 195, 175) if (x // 16 + y // 16) % 2 else (170, 160, 140)


def die_obj(path):
    # Faces (outward normal, then the corners counter-clockwise seen from outside) and their cells.
    faces = [((0, 0, -1), [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)], 0),
             ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)], 1),
             ((0, 1, 0), [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)], 2),
             ((0, -1, 0), [(-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1)], 3),
             ((-1, 0, 0), [(-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1)], 4),
             ((0, 0, 1), [(1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1)], 5)]
    corners = sorted({c for _, cs, _ in faces for c in cs})
    with open(path, "w") as f:
        f.write("# A die: a cube whose faces' texture coordinates pick the cells of die.png "
                "(scripts/make_textured_mesh.py).\n")
        for c in corners:
            f.write("v %d %d %d\n" % c)
        for _, _, k in faces:  # the cell's corners, bottom-left first, counter-clockwise in the image
            u0, v1 = (k % 3) / 3, 1 - (k // 3) / 2
            u1, v0 = u0 + 1 / 3, v1 - 1 / 2
            for u, v in [(u0, v0), (u0, v1), (u1, v1), (u1, v0)]:
                f.write("vt %.6f %.6f\n" % (u, v))
        for n, _, _ in faces:
            f.write("vn %d %d %d\n" % n)
        for i, (_, cs, _) in enumerate(faces):
            f.write("f " + " ".join("%d/%d/%d" % (corners.index(c) + 1, 4 * i + j + 1, i + 1)
                                    for j, c in enumerate(cs)) + "\n")


def globe_ply(path, segments=32, rings=16):
    vertices, faces = [], []
    for r in range(rings + 1):  # the seam's column twice (u = 0 and 1), the poles once per column
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            p = (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))
            vertices.append(p + p + (s / segments, 1 - r / rings))
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b, c, d = a + 1, a + segments + 2, a + segments + 1
            faces.append((a, d, c, b))
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment a UV sphere (scripts/make_textured_mesh.py)\n"
                "element vertex %d\n" % len(vertices))
        for name in ("x", "y", "z", "nx", "ny", "nz", "u", "v"):
            f.write("property float %s\n" % name)
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces))
        for v in vertices:
            f.write(" ".join("%.6g" % c for c in v) + "\n")
        for face in faces:
            f.write("4 %d %d %d %d\n" % face)


write_png(os.path.join(scenes, "textures", "die.png"), 3 * cell, 2 * cell, die_pixel)
write_ppm(os.path.join(scenes, "textures", "globe.ppm"), 128, 64, globe_pixel)
write_tga(os.path.join(scenes, "textures", "tiles.tga"), 32, 32, tiles_pixel)
die_obj(os.path.join(scenes, "meshes", "die.obj"))
globe_ply(os.path.join(scenes, "meshes", "globe.ply"))
