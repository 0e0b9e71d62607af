#pragma once
// halo-render's animation options (CliAnimation.cpp).
#include <optional>
#include <string>
#include <vector>

#include "halo/Animation.h"

/// --sweep H:P:FROM:TO (FROM and TO x,y,z for focusPoint; H counts from 1): the sweep, or none
/// with `why` saying what is wrong.
std::optional<halo::HaloSweep> parseSweep(const std::string& v, std::string& why);

/// The animation a run renders: the turntable options, or the animation file when one is given,
/// with the command line's sweeps added, its keys' standard views resolved, checked against the
/// scene. Throws InputError naming the file, the sweep or the key.
halo::Turntable animationForRun(const halo::Turntable& options, const std::string& animationFile,
                                const std::vector<halo::HaloSweep>& sweeps, const halo::Scene& scene,
                                const halo::Volume& volume);
