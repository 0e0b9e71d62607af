#!/usr/bin/env bash
# fuzz/run.sh SECONDS — builds the libFuzzer harnesses with clang (ASan + UBSan) in their own
# build folder and runs each for SECONDS seconds on a seed corpus of small valid files.
# Exits non-zero when any fuzzer finds a crash, leak, timeout or sanitizer report.
# Env: HALO_FUZZ_BUILD (build folder, default build-fuzz), HALO_FUZZ_JOBS (parallel fuzzers, 2).
set -uo pipefail
SECS=${1:-60}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${HALO_FUZZ_BUILD:-$ROOT/build-fuzz}
JOBS=${HALO_FUZZ_JOBS:-2}
FUZZERS=(nrrd nifti metaimage voreen raw dicom transfer_function)

mkdir -p "$BUILD"
cmake -S "$ROOT/fuzz" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >"$BUILD/configure.log" 2>&1 \
  || { cat "$BUILD/configure.log"; echo "fuzz: configure failed"; exit 2; }
cmake --build "$BUILD" -j2 || { echo "fuzz: build failed"; exit 2; }
rm -rf "$BUILD/seeds"
"$BUILD/halo_fuzz_seeds" "$BUILD/seeds" || { echo "fuzz: seed generation failed"; exit 2; }

run_one() {
  local f=$1
  mkdir -p "$BUILD/corpus/$f" "$BUILD/artifacts/$f"
  "$BUILD/fuzz_$f" -max_total_time="$SECS" -max_len=65536 -timeout=20 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$f/" \
      "$BUILD/corpus/$f" "$BUILD/seeds/$f" >"$BUILD/fuzz_$f.log" 2>&1
  echo $? >"$BUILD/fuzz_$f.rc"
}

running=0
for f in "${FUZZERS[@]}"; do
  run_one "$f" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait

fail=0
for f in "${FUZZERS[@]}"; do
  rc=$(cat "$BUILD/fuzz_$f.rc" 2>/dev/null || echo 1)
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$BUILD/fuzz_$f.log" | awk '{print $2}')
  rss=$(grep 'stat::peak_rss_mb' "$BUILD/fuzz_$f.log" | awk '{print $2}')
  cov=$(grep -o 'cov: [0-9]*' "$BUILD/fuzz_$f.log" | tail -1 | awk '{print $2}')
  artifacts=$(find "$BUILD/artifacts/$f" -type f | wc -l)
  if [ "$rc" != 0 ] || [ "$artifacts" != 0 ]; then
    echo "fuzz_$f: FAILED (exit $rc, $artifacts artifact(s) in $BUILD/artifacts/$f; log $BUILD/fuzz_$f.log)"
    grep -m5 -E 'ERROR|runtime error|SUMMARY' "$BUILD/fuzz_$f.log"
    fail=1
  else
    echo "fuzz_$f: ok, ${execs:-?} executions in ${SECS}s, coverage ${cov:-?}, peak RSS ${rss:-?} MB"
  fi
done
exit $fail
