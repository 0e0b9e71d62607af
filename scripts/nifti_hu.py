"""NIfTI-1 output for CT volumes in Hounsfield units stored as uint16 or int16 with a rescale
(scl_slope 1, scl_inter): the readers' rescale path gives HU, as a scanner's DICOM series does
through RescaleIntercept. Used by make-body-phantom.py (a .nii output) and cthead-hu.py."""
import struct


def header(dims, mm, datatype, inter, axes="LPS"):
    """The 348-byte header plus the 4-byte extension flag of a single-file NIfTI-1 (little
    endian). `dims` (x, y, z), `mm` the voxel size (x, y, z), `datatype` 512 (uint16) or 4 (int16),
    `inter` the value added to a stored value to give HU. The sform maps i, j, k onto the
    patient directions `axes` (three of L/R, P/A, S/I) through NIfTI's RAS."""
    bitpix = 16
    ras = {"L": (0, -1), "R": (0, 1), "P": (1, -1), "A": (1, 1), "I": (2, -1), "S": (2, 1)}
    srow = [[0.0] * 4 for _ in range(3)]
    for i, letter in enumerate(axes):
        row, sign = ras[letter]
        srow[row][i] = sign * mm[i]
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1.0, mm[0], mm[1], mm[2], 1, 0, 0, 0)
    struct.pack_into("<fff", h, 108, 352.0, 1.0, float(inter))  # vox_offset, scl_slope, scl_inter
    h[123] = 2  # xyzt_units: mm
    struct.pack_into("<80s", h, 148, b"CT in HU: stored value + scl_inter")
    struct.pack_into("<hh", h, 252, 0, 2)  # qform_code, sform_code (aligned)
    for r in range(3):
        struct.pack_into("<4f", h, 280 + 16 * r, *srow[r])
    h[344:348] = b"n+1\0"
    return bytes(h)
