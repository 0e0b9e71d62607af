#!/usr/bin/env bash
# Remakes the stored reference images tests/baselines/*.png (tests/test_baselines.cpp): the demo
# scene at 96x96 on a 64^3 phantom over mid grey, so dark and bright halos both show
# (tests/baselines/scene.json), without halos, with its own halos, and with each built-in
# template, rendered by halo-render on OSMesa (llvmpipe) with halo widths defined at 96 pixels.
# Each PNG carries the scene it was rendered from, which is what the test renders again. Run it
# after a deliberate change of the look, look at the images, and commit them with the change.
# Usage: bash scripts/make-baselines.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${1:-build}/app/halo-render"
dir=tests/baselines
[ -x "$exe" ] || { echo "make-baselines: $exe not found; build halo-render first" >&2; exit 2; }
# The label templates find no label map on the phantom, so their label halos show nothing; the
# warning saying so is left out (the images still hold their shading and other halos).
run() { "$exe" --scene "$dir/scene.json" --reference-size 96 --bits 16 --context osmesa --quiet "$@" 2>&1 |
        { grep -v "no label map is loaded" >&2 || true; }; }
rm -f "$dir"/*.png
run --no-halos --out "$dir/demo-no-halos.png"
run --out "$dir/demo.png"
for p in $("$exe" --list-presets | cut -f1); do run --preset "$p" --out "$dir/$p.png"; done
echo "make-baselines: $(ls "$dir"/*.png | wc -l) images in $dir, $(du -ch "$dir"/*.png | tail -1 | cut -f1)"
