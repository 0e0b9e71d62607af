#!/usr/bin/env bash
# Screenshots of halo-studio with each dock in use, under Xvfb (no display needed).
# Usage: scripts/screenshots.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  where halo-studio was built (default: build-studio)
#   OUT_DIR    where the PNGs go (default: BUILD_DIR/screenshots)
# Environment: DEMO_SIZE (default 128), WINDOW (default 1400x900).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-studio}"
out="${2:-$build/screenshots}"
exe="$build/app/studio/halo-studio"
demo="${DEMO_SIZE:-128}"
window="${WINDOW:-1400x900}"
[ -x "$exe" ] || { echo "screenshots.sh: $exe not built (ninja -C $build halo-studio)" >&2; exit 2; }
command -v xvfb-run >/dev/null || { echo "screenshots.sh: xvfb-run not found (apt-get install xvfb)" >&2; exit 2; }
mkdir -p "$out"

# A private settings/data home, so saved layouts and autosaves of the user play no part.
home="$(mktemp -d)"
trap 'rm -rf "$home"' EXIT
export XDG_CONFIG_HOME="$home/config" XDG_DATA_HOME="$home/data" XDG_RUNTIME_DIR="$home/run"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"

# A preset whose value influence is a drawn curve (not linked), for the value-influence dock.
cat > "$home/value-band.json" <<'JSON'
{"format": "halo-studio-halo-preset", "version": 1, "name": "Bone band",
 "description": "A white contour seeded only on the bone values",
 "haloSettings": {"M": 4, "N": 4},
 "halos": [{"name": "Bone contour", "type": "emissive",
   "valueInfluence": {"linkToTransferFunction": false,
     "points": [{"pos": 0.0, "value": 0.0}, {"pos": 0.55, "value": 0.0}, {"pos": 0.65, "value": 1.0},
                {"pos": 0.9, "value": 1.0}, {"pos": 1.0, "value": 0.2}]},
   "alpha": 32, "beta": 0.125, "gradientScale": "auto", "spread": 0.8,
   "profile": [{"pos": 0.0, "rgba": [0.2, 0.4, 1.0, 0]}, {"pos": 1.0, "rgba": [1, 1, 1, 1]}],
   "opacityScale": 1.0}]}
JSON

shot() {
    local name="$1"; shift
    echo "screenshot $name"
    timeout 300 xvfb-run -a -s "-screen 0 1600x1000x24" "$exe" --demo-size "$demo" --window-size "$window" \
        --no-restore --screenshot "$out/$name.png" "$@"
}

shot 01-halos             --dock halos
shot 02-transfer-function --dock transfer-function --template white-contour
shot 03-value-influence   --dock value-influence --template "$home/value-band.json"
shot 04-direction         --dock direction --template directional-shadow
shot 05-profile           --dock profile --template cyan-glow
shot 06-focus             --dock focus --template focus-highlight --focus-at 0.5,0.3 --focus-tool
shot 07-render-settings   --dock render --template cartoon
shot 08-history           --dock history --template depth-and-contour --halo 1
echo "screenshots in $out"
