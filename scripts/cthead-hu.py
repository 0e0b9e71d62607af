#!/usr/bin/env python3
"""The UNC CT head (../shared/data/cthead_unc: 113 slices of 256 x 256 big-endian int16, values
0..3272, no rescale stored) as a NIfTI-1 file in assumed Hounsfield units: the stored values with
scl_inter -1024, spacing 1 1 2 mm, sform LPI (the slices run head to toe, as --orient LPI says).

    python3 scripts/cthead-hu.py ../shared/data/cthead_unc /tmp/cthead-hu.nii
    python3 scripts/cthead-hu.py ../shared/data/cthead_unc /tmp/cthead-hu.mha

A .mha name writes MetaImage instead (scripts/metaimage_hu.py): the HU themselves as int16 with
Modality = MET_MOD_CT and TransformMatrix LPI, so readers know it for a CT (the studio's transfer
function dock then shows HU; a NIfTI carries no modality).

The offset is an ASSUMPTION, not a fact of the file: the common 12-bit CT storage (HU + 1024)
fits the histogram, whose air peak lies at 25 (-999 HU), its soft-tissue peak at 1076 (+52 HU,
brain and scalp) and its skull's at 2090 (+1066 HU). tests/test_hu_phantom.cpp checks those peaks
before rendering Slicer's CT presets on it."""
import array
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import metaimage_hu  # noqa: E402
import nifti_hu  # noqa: E402

NX, NY, NZ = 256, 256, 113


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: cthead-hu.py CTHEAD_FOLDER OUT.nii|OUT.mha")
    folder, out = sys.argv[1], sys.argv[2]
    mha = out.endswith(".mha")
    with open(out, "wb") as f:
        if mha:
            f.write(metaimage_hu.header((NX, NY, NZ), (1.0, 1.0, 2.0), axes="LPI"))
        else:
            f.write(nifti_hu.header((NX, NY, NZ), (1.0, 1.0, 2.0), 4, -1024, axes="LPI"))
        for z in range(1, NZ + 1):
            path = os.path.join(folder, f"CThead.{z}")
            sl = array.array("h")
            with open(path, "rb") as s:
                sl.frombytes(s.read())
            if len(sl) != NX * NY:
                sys.exit(f"cthead-hu: {path}: {len(sl)} values, expected {NX * NY}")
            if sys.byteorder == "little":
                sl.byteswap()  # the slices are big-endian: now native values
            if mha:  # no rescale field: the HU themselves (stored 0..3272 fit int16 after -1024)
                sl = array.array("h", (v - 1024 for v in sl))
            if sys.byteorder != "little":
                sl.byteswap()  # both outputs are little-endian
            sl.tofile(f)


if __name__ == "__main__":
    main()
