#!/usr/bin/env python3
"""The peer of `halo-bench peer`: renders the frames halo-bench describes with VTK's GPU ray-cast
volume mapper (vtkGPUVolumeRayCastMapper, the OpenGL2 implementation that ParaView and 3D Slicer
use) and times each frame.

Usage: vtk_peer.py SPEC.json RESULT.json [--no-image] [--quiet]

SPEC (written by halo-bench) holds the volume (a raw little-endian uint16 file, normalised over
the volume's value range exactly as our renderer uploads it), the transfer function (control
points over that uint16 range, straight RGBA), the shading coefficients, the sample distance and
the opacity unit distance in mm, the viewport, the background and the camera poses (orthographic:
position, focal point, view up, parallel scale). RESULT receives the frame times in ms and the GL
strings; the first pose's image is written to SPEC["image"] unless --no-image.

How the settings are made equal (see bench/README.md):
- geometry: voxel centres at (i + 0.5) * spacing - extent / 2, as in our renderer, whose volume
  box is centred at the origin;
- transfer function: the same piecewise-linear RGBA points; colour interpolated in RGB, opacity
  piecewise linear; opacity corrected for the sample distance against one voxel of the smallest
  spacing (VTK: ScalarOpacityUnitDistance, ours: FrameSetup unitLength);
- sampling: fixed sample distance (no automatic adjustment, no jitter), full image resolution,
  trilinear interpolation;
- shading: headlight, two-sided, ambient * c + diffuse * |n.l| * c + specular * |n.h|^shininess,
  which is our slab.frag's formula (for a headlight h = l);
- early termination: VTK stops at alpha > 1 - 1/255; halo-bench sets ours to the same.
"""
import json
import sys
import time


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    flags = {a for a in argv[1:] if a.startswith("--")}
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    quiet = "--quiet" in flags
    with open(args[0]) as f:
        spec = json.load(f)

    # Import late so a usage error needs no VTK.
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL2 factories)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkIOImage import vtkImageReader2, vtkPNGWriter
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                             vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                             vtkWindowToImageFilter)
    from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

    vol = spec["volume"]
    dims, spacing = vol["dims"], vol["spacing"]
    reader = vtkImageReader2()
    reader.SetFileName(vol["path"])
    reader.SetFileDimensionality(3)
    reader.SetDataScalarTypeToUnsignedShort()
    reader.SetDataByteOrderToLittleEndian()
    reader.SetNumberOfScalarComponents(1)
    reader.SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    reader.SetDataSpacing(*spacing)
    reader.SetDataOrigin(*[-0.5 * dims[a] * spacing[a] + 0.5 * spacing[a] for a in range(3)])
    reader.FileLowerLeftOn()  # row 0 first, as stored
    reader.Update()

    color = vtkColorTransferFunction()
    color.SetColorSpaceToRGB()
    opacity = vtkPiecewiseFunction()
    for p in spec["transfer_function"]:
        r, g, b, a = p["rgba"]
        color.AddRGBPoint(p["value"], r, g, b)
        opacity.AddPoint(p["value"], a)
    # Ours is constant beyond the first and last points; VTK clamps the same way by default.
    color.ClampingOn()
    opacity.ClampingOn()

    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(spec["opacity_unit_distance_mm"])
    prop.SetInterpolationTypeToLinear()
    sh = spec["shading"]
    if sh["enabled"]:
        prop.ShadeOn()
        prop.SetAmbient(sh["ambient"])
        prop.SetDiffuse(sh["diffuse"])
        prop.SetSpecular(sh["specular"])
        prop.SetSpecularPower(sh["shininess"])
    else:
        prop.ShadeOff()

    mapper = vtkGPUVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetBlendModeToComposite()
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(spec["sample_distance_mm"])
    mapper.SetImageSampleDistance(1.0)
    mapper.SetUseJittering(0)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    ren = vtkRenderer()
    ren.SetBackground(*spec["background"])
    ren.AddVolume(volume)
    ren.SetTwoSidedLighting(1)
    ren.SetAutomaticLightCreation(1)  # the headlight
    win = vtkRenderWindow()
    win.SetSize(*spec["size"])
    win.SetMultiSamples(0)
    win.AddRenderer(ren)
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()

    def pose(p):
        cam.SetPosition(*p["position"])
        cam.SetFocalPoint(*p["focal_point"])
        cam.SetViewUp(*p["view_up"])
        cam.SetParallelScale(p["parallel_scale"])
        ren.ResetCameraClippingRange()

    def frame():
        t0 = time.perf_counter()
        win.Render()
        win.WaitForCompletion()  # glFinish, as our FrameStats include
        return (time.perf_counter() - t0) * 1000.0

    poses = spec["poses"]
    pose(poses[0])
    for _ in range(int(spec.get("warmup", 1))):
        frame()
    times = []
    for i, p in enumerate(poses):
        pose(p)
        times.append(frame())
        if not quiet:
            print(f"\r  vtk frame {i + 1}/{len(poses)}  {times[-1]:8.1f} ms", end="", file=sys.stderr,
                  flush=True)
    if not quiet:
        print(file=sys.stderr)

    caps = win.ReportCapabilities() or ""
    gl = {"gl_renderer": "?", "gl_version": "?"}
    for line in caps.splitlines():
        if line.startswith("OpenGL renderer string:"):
            gl["gl_renderer"] = line.split(":", 1)[1].strip()
        elif line.startswith("OpenGL version string:"):
            gl["gl_version"] = line.split(":", 1)[1].strip()

    if "--no-image" not in flags and spec.get("image"):
        pose(poses[0])
        win.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(win)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(spec["image"])
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()

    with open(args[1], "w") as f:
        json.dump({"frame_ms": times, "vtk_version": __import__("vtkmodules.vtkCommonCore", fromlist=["x"])
                  .vtkVersion.GetVTKVersion(), **gl}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
