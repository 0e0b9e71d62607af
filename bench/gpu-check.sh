#!/usr/bin/env bash
# GPU readiness: Table 1's configurations on EGL (the GPU where there is one, no display needed),
# at 512^2 on the 256^3 demo phantom and the CT head, then the GPU's name and the frame rates of
# the reference renderer and of four halos at M = 4. Meant to finish in well under 5 minutes on
# a GPU (on llvmpipe it takes far longer: use --steps 1).
#   bash bench/gpu-check.sh [BUILD_DIR] [extra halo-bench options]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
shift || true
BENCH="$BUILD/bench/halo-bench"
[ -x "$BENCH" ] || { echo "gpu-check: $BENCH not built (cmake --build $BUILD --target halo-bench)" >&2; exit 2; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
datasets=demo
[ -e ../shared/data/cthead_unc/CThead.nhdr ] && datasets=demo,cthead
SIZE=${GPU_CHECK_SIZE:-512}
"$BENCH" table1 --context egl --dataset "$datasets" --demo-size "${GPU_CHECK_DEMO:-256}" --size "$SIZE" --steps 2 \
    --csv "$OUT/table1.csv" "$@" 2>&1 | tee "$OUT/log.txt"
echo
grep -m1 '^renderer:' "$OUT/log.txt" | sed 's/^renderer:/GPU:/'
echo "frames per second at ${SIZE}x${SIZE} (medians over the poses):"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         $col["config"] == "reference" || ($col["config"] == "halo" && $col["M"] == 4 && $col["halos"] == 4) {
             printf "  %-12s %-10s %s halo(s)  %8.1f fps  (%.1f ms)\n", $col["dataset"], $col["config"], $col["halos"],
                    1000 / $col["median_ms"], $col["median_ms"] }' "$OUT/table1.csv"
