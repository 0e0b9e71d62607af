#!/usr/bin/env bash
# The print figure of docs/print-figure.png: the Colin27 MRI with the AAL atlas from ../shared/data
# as a two-panel sheet (a) without halos, (b) with the hippocampus halo, each with callouts on the
# two hippocampi, a 20 mm scale bar and the patient directions, 170 mm wide at 300 dpi (2008 px)
# with the sRGB profile, as PNG and TIFF. Usage: scripts/print-figure.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-build/print-figure}
data=../shared/data/nifti_ch2
mkdir -p "$out"
render="$build/app/halo-render"
# The base scene: the anchors of the callouts are found once and kept in it.
"$render" --volume "$data/ch2.nii.gz" --labels "$data/aal.nii.gz" --preset hippocampus-halo \
  --callouts Hippocampus_L,Hippocampus_R --scale-bar 20 --orientation-letters --size 990x990 \
  --quiet --save-scene "$out/scene.json" --out "$out/panel.png"
cat > "$out/sheet.json" <<'JSON'
{
  "format": "halo-studio-sheet", "version": 1,
  "panelSize": [990, 990], "gutter": 24,
  "print": {"widthMm": 170, "dpi": 300},
  "panels": [
    {"noHalos": true, "caption": "without halos"},
    {"caption": "hippocampus halo"}
  ]
}
JSON
for ext in png tif; do
  "$render" --sheet "$out/sheet.json" --scene "$out/scene.json" --quiet --out "$out/figure.$ext"
done
echo "wrote $out/figure.png and $out/figure.tif"
