#pragma once
// halo-render --sheet: a figure sheet (FigureSheet.h) rendered to one image.
#include "halo/Image.h"

#include "CliOptions.h"

namespace cli {

/// Reads the sheet, its panels' scenes and presets and the base scene (--scene, --volume,
/// --preset and the other scene options, as a plain run builds its scene), loads each volume
/// once, renders the panels and writes the sheet with `write` (its print and profile options;
/// the alpha and the scene metadata are the sheet's). Returns the exit code.
int runSheet(const Args& a, halo::ImageWriteOptions write);

} // namespace cli
