#pragma once
// Slicer's CT-Bone and CT-Muscle as published in Slicer's
// Modules/Loadable/VolumeRendering/Resources/presets.xml (read at Slicer's main branch): the
// numbers are the presets' stated values, written here in the file's format by the tests
// (test_transfer_functions.cpp, test_hu_phantom.cpp).
namespace halo::test {

inline constexpr const char* kSlicerPresetsXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<MRML version="Slicer4.4.0">
  <VolumeProperty name="CT-Bone" interpolation="1" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10"
    scalarOpacity="8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882"
    gradientOpacity="4 0 1 255 1"
    colorTransfer="16 -3024 0 0 0 -16.4458 0.729412 0.254902 0.301961 641.385 0.905882 0.815686 0.552941 3071 1 1 1"/>
  <VolumeProperty name="CT-Muscle" interpolation="1" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10"
    scalarOpacity="10 -3024 0 -155.407 0 217.641 0.676471 419.736 0.833333 3071 0.803922"
    gradientOpacity="4 0 1 255 1"
    colorTransfer="20 -3024 0 0 0 -155.407 0.54902 0.25098 0.14902 217.641 0.882353 0.603922 0.290196 419.736 1 0.937033 0.954531 3071 0.827451 0.658824 1"/>
</MRML>
)";

} // namespace halo::test
