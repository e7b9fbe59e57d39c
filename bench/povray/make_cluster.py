#!/usr/bin/env python3
"""Writes the n-atom carbon cluster of bench/implicit_bench.cpp for both renderers:

  scenes/molecules/cluster-N.xyz   the atoms
  scenes/cluster-N.scene           raycast: Blob { File = ...; Threshold = 0.1; Colour = ByElement; }
  bench/povray/cluster-N.pov       POV-Ray 3.7: the same atoms as its polynomial `blob`

The cluster is a cubic lattice of spacing 1.5 A with a hashed jitter of up to 0.25 A per axis
(the hash mirrors implicit_bench.cpp, so the atoms are the same to the last bit), keeping the n
points nearest the centre. raycast's Gaussian for carbon has sigma = 1.7 / sqrt(2 ln(1/T)), so an
atom alone is its van der Waals sphere (r = 1.7). POV-Ray's component, strength
* (1 - (r / radius)^2)^2, gets radius r_s = sigma sqrt(2 ln(1000 / T)), where the Gaussian falls
to 1e-3 T (raycast's support until its cut-off became 1e-9 T, so that both renderers summed the
same number of terms), and strength 1 with threshold (1 - (1.7 / r_s)^2)^2, so that an atom alone
is the same sphere there too.

usage: bench/povray/make_cluster.py [N ...]      (default 10000)
       bench/povray/make_cluster.py --pov-radius R --pov-out FILE [N]
       bench/povray/make_cluster.py --dense SIGMA_LO SIGMA_HI T SCALE --out FILE [N]
The second form writes only a POV-Ray twin, its components of radius R (> 1.7) instead of r_s,
the threshold again chosen so that an atom alone is its van der Waals sphere: a smaller radius
sums fewer components per point, so POV-Ray renders it faster (docs/implicit-surfaces.md uses
R = 1.9 and 2.4 beside the default).
The third writes a raycast scene of the same lattice as `Atom` blocks, each with its own sigma
(hashed, uniform in [SIGMA_LO, SIGMA_HI]), threshold T, every length times SCALE: the dense
clusters of the no-holes checks (docs/implicit-surfaces.md uses 0.6 1.0 0.6 and scales 1e-4 to
1e5).
"""
import math
import os
import sys

SPACING, JITTER, THRESHOLD, CUTOFF, RADIUS = 1.5, 0.25, 0.1, 1e-3, 1.7
M32 = 0xFFFFFFFF


def mix(h):
    h ^= h >> 16
    h = (h * 0x45D9F3B) & M32
    h ^= h >> 16
    h = (h * 0x45D9F3B) & M32
    h ^= h >> 16
    return h


def jitter(i, j, k, axis):
    h = mix(((i * 73856093) & M32) ^ ((j * 19349663) & M32) ^ ((k * 83492791) & M32) ^ ((axis * 2654435761) & M32))
    return JITTER * (h / 4294967296.0 * 2 - 1)


def cluster(n):
    m = int(math.ceil(math.pow(3.0 * n / (4 * math.pi), 1 / 3))) + 2
    points = []
    for i in range(-m, m + 1):
        for j in range(-m, m + 1):
            for k in range(-m, m + 1):
                p = (SPACING * i + jitter(i, j, k, 0), SPACING * j + jitter(i, j, k, 1), SPACING * k + jitter(i, j, k, 2))
                points.append((p[0] * p[0] + p[1] * p[1] + p[2] * p[2], i, j, k, p))
    points.sort(key=lambda e: e[:4])
    return [e[4] for e in points[:n]]


def camera(n):
    radius = SPACING * math.pow(3.0 * n / (4 * math.pi), 1 / 3) + RADIUS
    d = radius / math.tan(math.radians(20)) / 0.9
    return (0.3 * d, 0.4 * d, -d * math.sqrt(1 - 0.25))


def write_pov(path, name, n, atoms, radius):
    eye = camera(n)
    pov_threshold = (1 - (RADIUS / radius) ** 2) ** 2
    # POV-Ray is left-handed: z is negated to see the same picture. Its `angle` is the
    # horizontal field of view: 2 atan(tan(40 / 2) * 16 / 9).
    angle = math.degrees(2 * math.atan(math.tan(math.radians(20)) * 16 / 9))
    with open(path, "w") as f:
        f.write(f"// Twin of scenes/{name}.scene (written by make_cluster.py): {n} carbon atoms as a blob.\n"
                "#version 3.7;\n"
                "global_settings { assumed_gamma 1.0 }\n"
                "background { rgb <0.05, 0.07, 0.15> }\n"
                f"camera {{ location <{eye[0]:.9g}, {eye[1]:.9g}, {-eye[2]:.9g}> look_at <0, 0, 0> "
                f"right x * image_width / image_height angle {angle:.9g} }}\n"
                "light_source { <1000000, 1000000, 1000000> rgb 1 parallel point_at <0, 0, 0> }\n"
                f"blob {{\n  threshold {pov_threshold:.9g}\n")
        for p in atoms:
            f.write(f"  sphere {{ <{p[0]:.6f}, {p[1]:.6f}, {-p[2]:.6f}>, {radius:.9g}, 1 }}\n")
        f.write("  pigment { rgb <0.216, 0.216, 0.216> }\n  finish { ambient 0 diffuse 1 }\n}\n")


def write_dense(path, n, sigma_lo, sigma_hi, threshold, scale):
    eye = camera(n)
    with open(path, "w") as f:
        f.write(f"// {n} atoms on a jittered 1.5 A lattice, sigma {sigma_lo} to {sigma_hi}, T = {threshold}, lengths x {scale:g}\n"
                "// (written by bench/povray/make_cluster.py --dense).\n"
                "Image  { Width = 1920; Height = 1080; Background = 0.05, 0.07, 0.15; }\n"
                f"Camera {{ Position = {scale * eye[0]:.17g}, {scale * eye[1]:.17g}, {scale * eye[2]:.17g}; "
                "LookAt = 0, 0, 0; FieldOfView = 40; }\n"
                "Light  { Direction = -1, -1, 1; Intensity = 0.8, 0.8, 0.8; }\n"
                f"Light  {{ Position = {-scale * eye[2]:.17g}, {scale * eye[1]:.17g}, {scale * eye[0]:.17g}; "
                "Intensity = 0.5, 0.5, 0.5; }\n"
                "Material { Id = 1; Diffuse = 0.8, 0.7, 0.5; }\n"
                f"Blob {{ Threshold = {threshold}; Material.Id = 1;\n")
        for index, p in enumerate(cluster(n)):
            sigma = sigma_lo + (sigma_hi - sigma_lo) * (mix(index * 2654435761 & M32) / 4294967296.0)
            f.write(f"  Atom {{ Center = {scale * p[0]:.17g}, {scale * p[1]:.17g}, {scale * p[2]:.17g}; "
                    f"Sigma = {scale * sigma:.17g}; }}\n")
        f.write("}\n")


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    args = sys.argv[1:]
    if args[:1] in (["-h"], ["--help"]):
        print(__doc__)
        return
    if args[:1] == ["--dense"]:
        lo, hi, threshold, scale, out, rest = float(args[1]), float(args[2]), float(args[3]), float(args[4]), args[6], args[7:]
        write_dense(out, int(rest[0]) if rest else 10000, lo, hi, threshold, scale)
        return
    if args[:1] == ["--pov-radius"]:
        radius, out, rest = float(args[1]), args[3], args[4:]
        n = int(rest[0]) if rest else 10000
        write_pov(out, f"cluster-{n}", n, cluster(n), radius)
        return
    for n in [int(a) for a in args] or [10000]:
        atoms = cluster(n)
        name = f"cluster-{n}"
        with open(os.path.join(root, "scenes", "molecules", name + ".xyz"), "w") as f:
            f.write(f"{n}\n{name}: carbon atoms on a jittered 1.5 A lattice (bench/povray/make_cluster.py)\n")
            for p in atoms:
                f.write("C %.17g %.17g %.17g\n" % p)
        eye = camera(n)
        with open(os.path.join(root, "scenes", name + ".scene"), "w") as f:
            f.write(f"// {n} carbon atoms as a Gaussian blob, the benchmark of bench/implicit_bench.cpp.\n"
                    f"// Written by bench/povray/make_cluster.py; twin of bench/povray/{name}.pov.\n"
                    "Image  { Width = 1920; Height = 1080; Background = 0.05, 0.07, 0.15; }\n"
                    f"Camera {{ Position = {eye[0]:.17g}, {eye[1]:.17g}, {eye[2]:.17g}; LookAt = 0, 0, 0; FieldOfView = 40; }}\n"
                    "Light  { Direction = -1, -1, 1; Intensity = 1, 1, 1; }\n"
                    f"Blob {{ File = \"molecules/{name}.xyz\"; Threshold = {THRESHOLD}; Colour = ByElement; }}\n")
        sigma = RADIUS / math.sqrt(2 * math.log(1 / THRESHOLD))
        support = sigma * math.sqrt(2 * math.log(1 / (CUTOFF * THRESHOLD)))
        write_pov(os.path.join(root, "bench", "povray", name + ".pov"), name, n, atoms, support)

if __name__ == "__main__":
    main()
