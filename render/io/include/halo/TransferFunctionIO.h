#pragma once
// Transfer functions from and for 3D Slicer and ParaView (docs/transfer-functions.md): Slicer's
// MRML presets.xml (VolumeProperty nodes), its .vp text file and Slicer 5's .vp.json, and
// ParaView's colour map JSON. Their curves are in the scan's data units (HU for a CT through its
// rescale); ours is a ColorRamp over the normalised value [0,1] of the volume's range, so a
// preset is kept in data units as read and mapped through a volume's min/max when applied.
#include "halo/Curves.h"
#include "halo/Scene.h"

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

class Volume;

/// A point of an opacity curve in data units.
struct DataOpacityPoint {
    double x = 0, opacity = 0;
    bool operator==(const DataOpacityPoint&) const = default;
};
/// A point of a colour curve in data units; components in [0,1].
struct DataColorPoint {
    double x = 0;
    glm::dvec3 rgb{0, 0, 0};
    bool operator==(const DataColorPoint&) const = default;
};

/// One transfer function as the other tool stores it: separate opacity and colour curves in data
/// units, the shading terms where the format has them, and what we cannot represent as notes.
struct TransferFunctionPreset {
    std::string name;
    std::vector<DataOpacityPoint> opacity;  ///< sorted by x
    std::vector<DataColorPoint> color;      ///< sorted by x
    std::optional<bool> shade;              ///< Slicer's formats only
    std::optional<Lighting> lighting;       ///< ambient, diffuse, specular, specularPower
    /// What the file holds that we do not render (gradient opacity, non-linear midpoints, a colour
    /// space other than RGB, NaN colour, nearest interpolation), one sentence each.
    std::vector<std::string> notes;
    bool operator==(const TransferFunctionPreset&) const = default;
};

/// The formats; chosen by the file's name (presets.xml or .xml, .vp, .vp.json, other .json:
/// ParaView) and, for .json, by its content ("volumeProperties" is Slicer's).
enum class TransferFunctionFormat { SlicerPresetsXml, SlicerVp, SlicerVpJson, ParaViewJson };

/// Reads every preset of a file, in the file's order. Throws InputError naming the file, the
/// preset and the field ("presets.xml: VolumeProperty 'CT-Bone': scalarOpacity: 7 numbers after
/// the count 8").
std::vector<TransferFunctionPreset> readTransferFunctionFile(const std::string& path);
/// The same from text, `origin` naming it in errors.
std::vector<TransferFunctionPreset> parseTransferFunctions(const std::string& text, TransferFunctionFormat f,
                                                           const std::string& origin);
/// The format a path is read as (by name only; .json is ParaView's unless it holds
/// "volumeProperties", which parseTransferFunctions decides).
TransferFunctionFormat transferFunctionFormatOf(const std::string& path);

/// The preset called `name`, or the only one when `name` is empty. Throws InputError listing the
/// names when there is no such preset, or when there are several and none was named.
const TransferFunctionPreset& pickTransferFunction(const std::vector<TransferFunctionPreset>& presets,
                                                   const std::string& name, const std::string& origin);

/// The preset as our transfer function over a volume's value range [lo, hi]: colour and opacity
/// evaluated at the union of their points (exact: both are linear between consecutive points of
/// the union). Points of a curve at one x (a step, as an export of our ramp's step writes it) stay
/// as many ramp points at that position. Points outside [lo, hi] are cut off at the
/// range's ends (the curves' values there kept), with a note in `notes`.
ColorRamp rampFromPreset(const TransferFunctionPreset& p, double lo, double hi, std::vector<std::string>* notes = nullptr);
/// Applies a preset to a scene shown with volume `v`: its transfer function (through the
/// volume's range), and its shading terms where it has them; the scene records the import (its
/// name, `file`'s name and shading: Scene::transferFunctionImport), which halo templates keep. Notes say
/// what was left out.
void applyTransferFunction(const TransferFunctionPreset& p, const Volume& v, Scene& scene,
                           std::vector<std::string>* notes = nullptr, const std::string& file = "");

/// Window/level on a transfer function, as a radiology viewer drags it: the points' positions
/// moved by `levelShift` (normalised units) and spread by `widthFactor` about the middle of the
/// first and last point, then kept in [0, 1] (colours and opacities unchanged).
ColorRamp windowLevel(const ColorRamp& r, double levelShift, double widthFactor);

/// Our transfer function (and shading) as a preset in the data units of [lo, hi]: an opacity and
/// a colour point at each of the ramp's points.
TransferFunctionPreset presetFromScene(const Scene& scene, double lo, double hi, const std::string& name);

/// Slicer 5's .vp.json text (one volume property) and ParaView's colour map JSON (one map,
/// RGB interpolation). Numbers are written in the shortest form that reads back to the same double.
std::string writeSlicerVpJson(const TransferFunctionPreset& p);
std::string writeParaViewJson(const TransferFunctionPreset& p);
/// Writes by extension: .vp.json Slicer's, another .json ParaView's. Throws InputError when the
/// file cannot be written or the extension is neither.
void writeTransferFunctionFile(const std::string& path, const TransferFunctionPreset& p);

} // namespace halo
