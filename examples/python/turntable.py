"""A turntable: the camera of a scene file orbits its LookAt point about the vertical axis, one
PNG per frame, each rendered with the raycast Python module (docs/python.md).

    python3 examples/python/turntable.py scenes/enterotoxin.scene frames/ --frames 36
    ffmpeg -i frames/frame-%03d.png turntable.mp4      # if you have ffmpeg
"""
import argparse
import math
import pathlib
import re

import raycast

parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
parser.add_argument("scene", type=pathlib.Path)
parser.add_argument("out", type=pathlib.Path, help="folder for frame-000.png, frame-001.png, ...")
parser.add_argument("--frames", type=int, default=36)
parser.add_argument("--width", type=int)
parser.add_argument("--height", type=int)
parser.add_argument("--spp", type=int)
args = parser.parse_args()

text = args.scene.read_text()
camera = re.search(r"Camera\s*\{[^}]*\}", text)
if not camera:
    raise SystemExit(f"{args.scene}: no Camera block to move")


def vector(key, default):
    found = re.search(key + r"\s*=\s*([^;]+);", camera.group(0))
    return [float(v) for v in found.group(1).split(",")] if found else default


position = vector("Position", [0.0, 0.0, 0.0])
look_at = vector("LookAt", [position[0], position[1], position[2] - 1])
up = vector("Up", [0.0, 1.0, 0.0])
# The orbit turns about the Up direction through LookAt (Rodrigues' rotation formula).
norm = math.sqrt(sum(u * u for u in up))
axis = [u / norm for u in up]
offset = [p - c for p, c in zip(position, look_at)]

args.out.mkdir(parents=True, exist_ok=True)
for frame in range(args.frames):
    angle = 2 * math.pi * frame / args.frames
    c, s = math.cos(angle), math.sin(angle)
    dot = sum(a * o for a, o in zip(axis, offset))
    cross = [axis[1] * offset[2] - axis[2] * offset[1], axis[2] * offset[0] - axis[0] * offset[2],
             axis[0] * offset[1] - axis[1] * offset[0]]
    turned = [o * c + x * s + a * dot * (1 - c) for o, x, a in zip(offset, cross, axis)]
    eye = ", ".join(f"{l + t:.6f}" for l, t in zip(look_at, turned))
    moved = re.sub(r"Position\s*=[^;]+;", f"Position = {eye};", camera.group(0))
    scene = text[:camera.start()] + moved + text[camera.end():]
    image = raycast.render_text(scene, width=args.width, height=args.height, spp=args.spp, name=str(args.scene),
                                base_dir=str(args.scene.parent))
    raycast.write_image(image, str(args.out / f"frame-{frame:03d}.png"))
    print(f"{args.out / f'frame-{frame:03d}.png'}")
