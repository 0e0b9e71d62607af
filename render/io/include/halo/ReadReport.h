#pragma once
// What reading a file told beside its content: the warnings, and what the file set itself, so a
// caller can fill the rest. Every reader of our JSON files takes one (SceneIO.h, FigureSheet.h,
// the JSON walking in JsonFields.h), so it has a header of its own.
#include <string>
#include <vector>

namespace halo {

struct ReadReport {
    /// Unknown keys and other things that were accepted but worth telling ("$.camera.foo: unknown key").
    std::vector<std::string> warnings;
    /// What the file set, so a caller can fill the rest from the volume (fit the camera...).
    bool hasTransferFunction = false;
    bool hasCamera = false;
    bool hasRotation = false;
    bool hasCameraSize = false;
    std::string standardView;  ///< "$.camera.view" if given
};

} // namespace halo
