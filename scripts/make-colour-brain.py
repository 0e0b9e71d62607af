#!/usr/bin/env python3
"""Writes an RGB NRRD colour volume made from the shared Colin27 MRI and its AAL atlas (each AAL
region tinted with its MRIcron colour, the rest a warm grey, all shaded by the MRI's intensity),
to try colour volumes without cryosection data. The file stays outside the project:

    python3 scripts/make-colour-brain.py /tmp/brain_rgb.nrrd
    build/app/halo-render --volume /tmp/brain_rgb.nrrd --view superior --crop 0,0,0,1,1,0.6 \\
        --preset cyan-glow --size 384x384 --out colour.png
"""
import gzip
import struct
import sys
from pathlib import Path

DATA = Path(__file__).resolve().parent.parent.parent / "shared" / "data" / "nifti_ch2"


def read_nifti(path):
    raw = gzip.open(path).read()
    dims = struct.unpack("<8h", raw[40:56])
    datatype = struct.unpack("<h", raw[70:72])[0]
    offset = int(struct.unpack("<f", raw[108:112])[0])
    if datatype != 2:
        sys.exit(f"{path}: expected uint8 voxels (NIfTI datatype 2), found {datatype}")
    return dims[1:4], raw[offset:]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    dims, mri = read_nifti(DATA / "ch2.nii.gz")
    adims, aal = read_nifti(DATA / "aal.nii.gz")
    if dims != adims:
        sys.exit("the atlas is not on the MRI's grid")
    lut = (DATA / "aal.nii.lut").read_bytes()
    n = dims[0] * dims[1] * dims[2]
    out = bytearray(3 * n)
    for i in range(n):
        v, label = mri[i], aal[i]
        if label:
            rgb = (96 + lut[label] * 2 // 3, 96 + lut[256 + label] * 2 // 3, 96 + lut[512 + label] * 2 // 3)
        else:
            rgb = (255, 226, 200)
        out[3 * i:3 * i + 3] = bytes(v * c // 255 for c in rgb)
    header = ("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 3 %d %d %d\nkinds: RGB-color domain domain domain\n"
              "space: right-anterior-superior\nspace directions: none (-1,0,0) (0,-1,0) (0,0,1)\n"
              "encoding: raw\n\n" % dims)
    Path(sys.argv[1]).write_bytes(header.encode() + bytes(out))


if __name__ == "__main__":
    main()
