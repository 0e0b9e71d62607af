#pragma once
// Small built-in shapes the docks offer: the paper's halo profile shapes (Figure 5, 7c), CT
// window transfer functions, and a sensible new halo.
#include <QString>
#include <QStringList>

#include "halo/Curves.h"
#include "halo/Halo.h"

namespace halo { class Volume; }

namespace studio {

enum class ProfileShape { ColorRamp, SharpBorder, ColorFade };

/// Colour ramp: constant colour, opacity = intensity. Sharp border: constant opacity.
/// Colour fade: `inner` near the structure (intensity 1) fading to `outer` at the halo's rim.
halo::ColorRamp profilePreset(ProfileShape shape, glm::dvec3 inner, glm::dvec3 outer);

/// "Skin", "Bone", "Vessels": CT windows in Hounsfield units mapped onto the volume's range.
QStringList ctWindowNames();
/// Raw values are read as HU when the volume holds negative values (air at -1000), else as
/// HU + 1000 (unsigned CT storage, and the demo phantom). Unknown names give the default ramp.
halo::ColorRamp ctWindow(const QString& name, const halo::Volume& v);

/// A new halo: enabled, linked to the transfer function, a dark colour-ramp profile.
halo::HaloParams newHalo(const QString& name);

/// Lossless conversions for the scalar editor (value kept in the alpha channel).
halo::ColorRamp curveToRamp(const halo::Curve& c);
halo::Curve rampToCurve(const halo::ColorRamp& r);

} // namespace studio
