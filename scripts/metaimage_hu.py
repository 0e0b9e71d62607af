"""MetaImage output for CT volumes in Hounsfield units: a single-file .mha with `Modality =
MET_MOD_CT` and the values stored as HU in MET_SHORT (MetaImage has no rescale field). NIfTI
carries no modality, so a reader cannot tell its HU from any other values; this header says CT,
and the studio's transfer function dock shows its axis in HU. Used by make-body-phantom.py (a
.mha output) and cthead-hu.py."""

# MetaImage's directions are ITK's LPS: a row of TransformMatrix is an axis's direction in it.
_LPS = {"L": (0, 1), "R": (0, -1), "P": (1, 1), "A": (1, -1), "S": (2, 1), "I": (2, -1)}


def header(dims, mm, axes="LPS"):
    """The text header of an .mha whose little-endian int16 HU follow it (ElementDataFile =
    LOCAL). `dims` (x, y, z), `mm` the voxel size (x, y, z), `axes` the patient directions of
    i, j, k (three of L/R, P/A, S/I)."""
    rows = []
    for letter in axes:
        row = [0, 0, 0]
        axis, sign = _LPS[letter]
        row[axis] = sign
        rows += row
    lines = [
        "ObjectType = Image",
        "NDims = 3",
        "BinaryData = True",
        "BinaryDataByteOrderMSB = False",
        "CompressedData = False",
        "TransformMatrix = " + " ".join(str(v) for v in rows),
        "Offset = 0 0 0",
        "ElementSpacing = " + " ".join(repr(float(v)) for v in mm),
        "DimSize = " + " ".join(str(int(v)) for v in dims),
        "Modality = MET_MOD_CT",
        "ElementType = MET_SHORT",
        "ElementDataFile = LOCAL",
    ]
    return ("\n".join(lines) + "\n").encode("ascii")
