#!/usr/bin/env python3
"""A body-like CT phantom as a raw uint16 volume (name_NXxNYxNZ_uint16.raw), for the
partitioned-volume and memory checks of a whole-body CT or CT angiography of the legs (issue 36):
legs with femur and tibia, the pelvis, the abdomen and thorax with lungs, ribs and vertebrae,
the neck and the skull, and contrast-filled arteries (aorta, iliac and femoral arteries, carotids).
Values are HU + 1024 (air 24, fat 924, soft tissue 1064, contrast 1324, bone 1824, cortex 2524).
Index z runs from the feet (0) to the head; 1 mm voxels as the raw reader assumes.

    python3 scripts/make-body-phantom.py /tmp/body_512x512x2100_uint16.raw [NX NY NZ]
    python3 scripts/make-body-phantom.py /tmp/trunk-hu.nii 128 128 525 --slices 210 420

A .nii name writes NIfTI-1 instead, the same values with scl_inter -1024 (readers give HU: air
-1000, fat -100, soft tissue 40, contrast 300, bone 800, cortex 1500), the sform LPS (i to the
patient's left, j posterior, k superior) and voxels of 512 / NX by 2100 / NZ mm, so the body
keeps its size. A .mha name writes MetaImage (scripts/metaimage_hu.py) with the same geometry:
the HU themselves as int16 and Modality = MET_MOD_CT, so readers know it for a CT (the studio's
transfer function dock then shows HU; a NIfTI carries no modality). --slices Z0 Z1 writes only slices Z0..Z1-1 of the NZ (above: the trunk, from the
top of the thighs to the top of the thorax). Slicer's CT presets are tested on that trunk
(tests/test_hu_phantom.cpp, which the build makes it for).

Pure Python (no numpy): every shape is an ellipse, so a row of a slice is a few runs. Never
commit the output (1.1 GB)."""
import array
import math
import os
import sys

AIR, LUNG, FAT, SOFT, CONTRAST, BONE, CORTEX = 24, 224, 924, 1064, 1324, 1824, 2524


def shapes(z, nx, ny, nz):
    """The ellipses (cx, cy, rx, ry, value) of slice z, drawn in order (later ones on top)."""
    t = z / nz  # 0 at the feet, 1 at the top of the head
    cx, cy = nx / 2, ny / 2
    s = nx / 512.0
    out = []
    if t < 0.43:  # the legs: thigh above, calf below the knee at 0.22
        leg = 0.22 < t
        r = s * (52 + 30 * (t - 0.22) / 0.21 if leg else 30 + 20 * t / 0.22)
        for side in (-1, 1):
            x = cx + side * s * (48 + 45 * t / 0.43)
            out += [(x, cy, r, r * 1.05, FAT), (x, cy, r * 0.88, r * 0.92, SOFT)]
            rb = s * (13 if leg else 11)
            out += [(x + side * s * 4, cy + s * 4, rb, rb, CORTEX), (x + side * s * 4, cy + s * 4, rb * 0.6, rb * 0.6, BONE)]
            out.append((x - side * s * 10, cy - s * 12, s * 4.5, s * 4.5, CONTRAST))  # femoral / popliteal artery
    elif t < 0.78:  # pelvis, abdomen, thorax
        u = (t - 0.43) / 0.35
        rx = s * (150 + 30 * math.sin(math.pi * min(1.0, u * 1.3)))
        ry = s * (105 + 15 * u)
        out += [(cx, cy, rx, ry, FAT), (cx, cy, rx - 18 * s, ry - 14 * s, SOFT)]
        if u < 0.22:  # the iliac wings
            for side in (-1, 1):
                out += [(cx + side * s * 85, cy + 25 * s, 45 * s, 30 * s, BONE), (cx + side * s * 85, cy + 25 * s, 35 * s, 20 * s, SOFT)]
        if u > 0.55:  # the thorax: lungs and ribs
            for side in (-1, 1):
                out.append((cx + side * s * 70, cy, 60 * s, 75 * s, LUNG))
            if (z // max(1, int(22 * s))) % 2 == 0:
                out += [(cx, cy, rx - 20 * s, ry - 16 * s, BONE), (cx, cy, rx - 27 * s, ry - 23 * s, SOFT)]
                for side in (-1, 1):
                    out.append((cx + side * s * 70, cy, 60 * s, 75 * s, LUNG))
        # the aorta, and the iliac arteries branching towards the legs below u = 0.15
        if u > 0.15:
            out.append((cx + 12 * s, cy - 30 * s, 11 * s, 11 * s, CONTRAST))
        else:
            for side in (-1, 1):
                out.append((cx + side * s * (12 + 80 * (0.15 - u) / 0.15), cy - 30 * s, 6 * s, 6 * s, CONTRAST))
    elif t < 0.83:  # the neck
        out += [(cx, cy, 62 * s, 58 * s, FAT), (cx, cy, 55 * s, 52 * s, SOFT)]
        for side in (-1, 1):
            out.append((cx + side * 25 * s, cy - 15 * s, 5 * s, 5 * s, CONTRAST))  # carotids
    else:  # the head: scalp, skull, brain
        u = (t - 0.83) / 0.17
        f = math.sqrt(max(0.0, 1 - (2 * u - 0.8) ** 2 / 1.44))
        rx, ry = 80 * s * f, 95 * s * f
        if rx > 2:
            out += [(cx, cy, rx, ry, SOFT), (cx, cy, rx - 5 * s, ry - 5 * s, CORTEX), (cx, cy, rx - 12 * s, ry - 12 * s, SOFT)]
    if 0.22 < t < 0.83:  # vertebrae with discs between them
        if (z % max(2, int(30 * s))) < int(24 * s):
            out += [(cx, cy + 55 * s if t < 0.78 else cy + 25 * s, 19 * s, 16 * s, BONE)]
    return out


def main():
    args = sys.argv[1:]
    z0 = z1 = None
    if "--slices" in args:
        i = args.index("--slices")
        z0, z1 = int(args[i + 1]), int(args[i + 2])
        del args[i:i + 3]
    path = args[0] if args else "/tmp/body_512x512x2100_uint16.raw"
    nx, ny, nz = (int(a) for a in args[1:4]) if len(args) >= 4 else (512, 512, 2100)
    z0, z1 = (0, nz) if z0 is None else (z0, z1)
    if not 0 <= z0 < z1 <= nz:
        sys.exit(f"make-body-phantom: --slices {z0} {z1} is not within 0..{nz}")
    nifti, mha = path.endswith(".nii"), path.endswith(".mha")
    # MetaImage has no rescale: its int16 values are the HU, the others' uint16 are HU + 1024.
    code, shift = ("h", -1024) if mha else ("H", 0)
    with open(path, "wb") as f:
        if nifti or mha:
            sys.dont_write_bytecode = True  # no __pycache__ in the source tree
            sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
            import metaimage_hu
            import nifti_hu
            mm = (512.0 / nx, 512.0 / nx, 2100.0 / nz)  # the body's 512 mm by 2.1 m at any grid
            if nifti:
                f.write(nifti_hu.header((nx, ny, z1 - z0), mm, 512, -1024))
            else:
                f.write(metaimage_hu.header((nx, ny, z1 - z0), mm))
        for z in range(z0, z1):
            sl = array.array(code, [AIR + shift]) * (nx * ny)
            shp = shapes(z, nx, ny, nz)
            for y in range(ny):
                base = y * nx
                for (ex, ey, rx, ry, v) in shp:
                    dy = (y + 0.5 - ey) / ry
                    if dy * dy >= 1:
                        continue
                    h = rx * math.sqrt(1 - dy * dy)
                    x0, x1 = max(0, int(round(ex - h))), min(nx, int(round(ex + h)))
                    if x1 > x0:
                        sl[base + x0:base + x1] = array.array(code, [v + shift]) * (x1 - x0)
            if sys.byteorder != "little":
                sl.byteswap()
            sl.tofile(f)
            if z % 300 == 0 and not (nifti or mha):
                print(f"slice {z}/{nz}", file=sys.stderr)


if __name__ == "__main__":
    main()
