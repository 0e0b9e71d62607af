#!/usr/bin/env bash
# The paper's figures 5 to 10 as a gallery: for each, the closest open scan of ../shared/data and
# our rendering of the figure's idea, without halos first, each panel lettered with what it shows;
# the exact command of every panel goes to docs/paper-figures.md. Remake both with
#   bash scripts/paper-figures.sh [BUILD_DIR] [OUT.png] [SIZE]
# Needs ../shared/data and oiiotool. Data sets the paper used and ../shared/data lacks (the engine
# block, the CT angiography, the colon) have stand-ins, named in the sheet and in the README.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-docs/paper-figures.png}
SIZE=${3:-192}
DATA=../shared/data
MD=docs/paper-figures.md
R="$BUILD/app/halo-render"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
[ -d "$DATA" ] || { echo "paper-figures: $DATA is missing (the shared scans)" >&2; exit 3; }

CT="--volume $DATA/cthead_unc/CThead.nhdr --orient LPI"
TOOTH="--volume $DATA/tooth_ct/tooth_103x94x161_uint8.raw --orient LPI --view left"
QUARTER="--volume $DATA/headsq_quarter/quarter.nhdr"
MRI="--volume $DATA/nifti_ch2/ch2.nii.gz"
ATLAS="$MRI --labels $DATA/nifti_ch2/aal.nii.gz --view inferior"
# Rows: the figure, the scan standing in (written under its first panel), then four panels
# "letter what|halo-render options".
rows=(
  "5|Fig. 5: tooth (simple data set)|a no halos|$TOOTH --no-halos|b sharp border|$TOOTH --preset white-contour|c smooth|$TOOTH --preset dark-depth-halo|d colour fades|$TOOTH --preset cyan-glow"
  "6|Fig. 6: CT head (for angiography)|a no halos|$CT --no-halos|b emissive|$CT --preset dark-depth-halo|c occlusive + contour|$CT --preset depth-and-contour|d directional|$CT --preset directional-shadow"
  "7|Fig. 7: CT head, skin and bone|a no halos|$CT --view left --no-halos|b white contour|$CT --view left --preset white-contour|c dark smooth on bone|$CT --view left --preset dark-depth-halo|d contour + depth|$CT --view left --preset depth-and-contour"
  "8|Fig. 8: CT head (for the pelvis)|a no halos|$CT --no-halos|b focus at the centre|$CT --preset focus-highlight|c no halos, left|$CT --view left --no-halos|d focus, left|$CT --view left --preset focus-highlight"
  "9|Fig. 9: quarter head (engine block)|a no halos|$QUARTER --no-halos|b dark + contour|$QUARTER --preset depth-and-contour|c cyan glow|$QUARTER --preset cyan-glow|d white contour|$QUARTER --preset white-contour"
  "10|Fig. 10: MRI + AAL (for the colon)|a no halos|$MRI --no-halos|b smooth shadow-like|$MRI --preset dark-depth-halo|c bright regional|$ATLAS --preset hippocampus-halo|d cartoon (CT head)|$CT --view left --preset cartoon"
)
{
  echo "# The paper's figures 5 to 10 as a gallery"
  echo
  echo "\`docs/paper-figures.png\`, made by \`bash scripts/paper-figures.sh\` (${SIZE}² panels, one row a"
  echo "figure, each row's first panel without halos). The commands of the panels, from the project's"
  echo "root with \`../shared/data\` beside it (\`--size ${SIZE}x${SIZE} --out FILE\` added to each):"
  echo
} > "$MD"
files=()
for row in "${rows[@]}"; do
  IFS='|' read -r fig title rest <<<"$row"
  echo "Fig. $fig: $title"
  echo "## $title" >> "$MD"
  echo >> "$MD"
  IFS='|' read -r -a cells <<<"$rest"
  for ((i = 0; i < ${#cells[@]}; i += 2)); do
    label=${cells[i]}; opts=${cells[i+1]}
    out="$TMP/f$fig-$i.png"
    # shellcheck disable=SC2086
    "$R" $opts --size ${SIZE}x${SIZE} -q --out "$out" 2> >(grep -v "stores no orientation" >&2)
    oiiotool "$out" --text:x=4:y=12:size=10:color=0,0,0:font=DejaVuSans "$fig $label" -o "$out"
    [ "$i" = 0 ] && oiiotool "$out" --text:x=4:y=$((SIZE - 6)):size=10:color=0,0,0:font=DejaVuSans "$title" -o "$out"
    files+=("$out")
    echo "- $fig $label: \`halo-render ${opts//$DATA/../shared/data}\`" >> "$MD"
  done
  echo >> "$MD"
done
oiiotool "${files[@]}" --mosaic:pad=4 4x${#rows[@]} -o "$OUT"
echo "wrote $OUT and $MD"
