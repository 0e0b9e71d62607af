#!/usr/bin/env bash
# Renders every built-in template on the demo and the shared real scans at default settings, with
# the no-halo render first in each row, and assembles the contact sheet with oiiotool:
#   bash scripts/contact-sheet.sh [BUILD_DIR] [OUT.png] [SIZE]
# Rows: scans; columns: no halos, then the templates in --list-presets order. Needs ../shared/data
# for the real scans (rows whose scan is missing are left out).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-docs/contact-sheet.png}
SIZE=${3:-192}
DATA=../shared/data
R="$BUILD/app/halo-render"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# Templates for a label map (hippocampus-halo: docs/labels-hippocampus.png) show nothing on a scan
# without one, so they are left out of the sheet.
templates=$("$R" --list-presets | awk '{print $1}' | while read -r t; do
  grep -q labelInfluence "resources/presets/$t.json" 2>/dev/null || echo "$t"; done)
# name | halo-render volume options
scans=(
  "demo|"
  "cthead|--volume $DATA/cthead_unc/CThead.nhdr --orient LPI"
  "quarter|--volume $DATA/headsq_quarter/quarter.nhdr"
  "mri-ch2|--volume $DATA/nifti_ch2/ch2.nii.gz"
  "tooth|--volume $DATA/tooth_ct/tooth_103x94x161_uint8.raw --view left"
)
rows=0
files=()
for s in "${scans[@]}"; do
  name=${s%%|*}; opts=${s#*|}
  if [ "$name" != demo ] && ! [ -e "$(echo "$opts" | awk '{print $2}')" ]; then echo "skipping $name (no data)"; continue; fi
  base=()
  [ "$name" = demo ] && base=(--scene resources/scenes/demo.json)
  echo "$name: no halos"
  # shellcheck disable=SC2086
  "$R" "${base[@]}" $opts --no-halos --size ${SIZE}x${SIZE} -q --out "$TMP/$name-0none.png"
  files+=("$TMP/$name-0none.png")
  i=1
  for t in $templates; do
    echo "$name: $t"
    # shellcheck disable=SC2086
    "$R" "${base[@]}" $opts --preset "$t" --size ${SIZE}x${SIZE} -q --out "$TMP/$name-$i$t.png"
    files+=("$TMP/$name-$i$t.png")
    i=$((i + 1))
  done
  rows=$((rows + 1))
done
cols=$(( ${#files[@]} / rows ))
oiiotool "${files[@]}" --mosaic:pad=4 ${cols}x${rows} -o "$OUT"
echo "wrote $OUT (${rows} scans x ${cols}: no halos, $(echo $templates | tr ' ' ','))"
