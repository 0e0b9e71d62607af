#!/usr/bin/env bash
# Smoke test of halo-bench: every mode at tiny settings (64x64 viewport, 48^3 demo), checking the
# CSV columns and that every row holds numbers. The VTK peer is skipped (and said so) where
# VTK's Python module or xvfb-run is missing.
# Usage: smoke_test.sh HALO_BENCH [OUT_DIR]
set -euo pipefail
bench=${1:?usage: smoke_test.sh HALO_BENCH [OUT_DIR]}
out=${2:-$(mktemp -d)}
rm -rf "$out"
mkdir -p "$out"
here=$(cd "$(dirname "$0")" && pwd)
common=(--dataset demo --demo-size 48 --size 64 --quiet)
passed=0
failed=0

ok() { echo "ok: $*"; passed=$((passed + 1)); }
bad() { echo "FAILED: $*"; failed=$((failed + 1)); }

# check_csv FILE HEADER ROWS NUMERIC_COLUMNS...: exact header, ROWS data rows, every row with as
# many fields as the header, the named columns (1-based) numbers > 0.
check_csv() {
  local file=$1 header=$2 rows=$3
  shift 3
  if [ ! -s "$file" ]; then bad "$file missing or empty"; return; fi
  if [ "$(head -n 1 "$file")" != "$header" ]; then
    bad "$file header is '$(head -n 1 "$file")', want '$header'"
    return
  fi
  local n
  n=$(($(wc -l < "$file") - 1))
  if [ "$n" -ne "$rows" ]; then bad "$file has $n rows, want $rows"; return; fi
  local cols="$*"
  if ! awk -F, -v nf="$(echo "$header" | awk -F, '{print NF}')" -v cols="$cols" '
      NR == 1 { next }
      NF != nf { print "row " NR ": " NF " fields"; bad = 1 }
      { n = split(cols, c, " "); for (i = 1; i <= n; ++i)
          if ($c[i] !~ /^[0-9.eE+-]+$/ || $c[i] + 0 <= 0) { print "row " NR " column " c[i] ": " $c[i]; bad = 1 } }
      END { exit bad }' "$file"; then
    bad "$file has malformed rows"
    return
  fi
  ok "$file: header and $rows rows"
}

# Table 1: reference, reference without early termination, M = 1,2,4,8 x {1, 4} halos, M = 4
# with whole-field generation x {1, 4} halos, and the studio's preview frame with 0 and 4 halos.
if "$bench" table1 "${common[@]}" --steps 2 --csv "$out/table1.csv" > "$out/table1.txt" 2>&1; then
  check_csv "$out/table1.csv" "dataset,config,M,halos,median_ms,fps,percent_of_reference" 14 5 6 7
  grep -q "paper fps" "$out/table1.txt" && ok "table1 prints the paper's figures" || bad "table1 output lacks the paper's figures"
  grep -q "preview_halo" "$out/table1.csv" && grep -q "whole-field generation" "$out/table1.txt" \
    && ok "table1 measures the preview and whole-field generation" || bad "table1 lacks the preview or whole-field rows"
else
  bad "halo-bench table1 exited $?"; cat "$out/table1.txt"
fi

# Edit replay through the studio's preview: four edits, each with steps, a median, a worst and a
# count of programs compiled, none at all (the programs one edit and one template away are warmed); a
# depth-paced Table 1 row beside M = 4.
if "$bench" edit --dataset demo --demo-size 48 --view 64x64 --quiet --csv "$out/edit.csv" --steps-csv "$out/edit-steps.csv" > "$out/edit.txt" 2>&1; then
  check_csv "$out/edit.csv" "dataset,edit,steps,median_ms,worst_ms,programs_compiled,rounds,worst_max_ms,cpu_median_ms,worst_cpu_ms" 4 3 4 5 7 8 9 10
  if awk -F, 'NR > 1 && $6 != 0 { f = 1 } END { exit f }' "$out/edit.csv"; then
    ok "edit: no program compiled during the drags, the switch or the template change"
  else
    bad "edit: an edit compiled a program: $(cat "$out/edit.csv")"
  fi
  # Two rounds of 64 + 32 + 2 + 4 steps.
  [ "$(($(wc -l < "$out/edit-steps.csv") - 1))" -eq 204 ] && ok "edit: every step in --steps-csv" || bad "edit: --steps-csv has $(wc -l < "$out/edit-steps.csv") lines"
else
  bad "halo-bench edit exited $?"; cat "$out/edit.txt"
fi
if "$bench" table1 "${common[@]}" --steps 1 --M 4,depth --halos 1 --rows halo --csv "$out/paced.csv" > "$out/paced.txt" 2>&1; then
  check_csv "$out/paced.csv" "dataset,config,M,halos,median_ms,fps,percent_of_reference" 4 5 6 7
  grep -q "^demo48,halo_paced,,1," "$out/paced.csv" && ok "table1 --M depth: a halo_paced row" || bad "table1 --M depth: no halo_paced row"
else
  bad "halo-bench table1 --M 4,depth exited $?"; cat "$out/paced.txt"
fi
# Scaling: two rows, two cadences, two rounds (a CSV row a round, row and cadence), the medians.
if "$bench" scaling --cases 32x48,48x64 --M 4,depth --steps 1 --rounds 2 --quiet --csv "$out/scaling.csv" > "$out/scaling.txt" 2>&1; then
  check_csv "$out/scaling.csv" "round,demo,size,cadence,slices,generations,reference_ms,halo_ms,share_percent" 8 1 2 3 5 6 7 8 9
  grep -q "^medians over the 2 rounds" "$out/scaling.txt" && ok "scaling prints the medians over the rounds" || bad "scaling: no medians"
else
  bad "halo-bench scaling exited $?"; cat "$out/scaling.txt"
fi

# Error against run time, reduced grid (both reconstructions on OSMesa), with both plots and the
# recommendation; then the same on EGL.
header="dataset,preset,size,M,sample_distance,N,half_resolution,reconstruction,surface_subsamples,median_ms,cpu_ms,fps,slices,generations,rmse,max_abs,ssim,stripe,nohalo_rmse,nohalo_stripe,pareto_rmse,pareto_stripe,scene_default,time_fraction_of_converged,ranked_by"
for ctx in osmesa egl; do
  # the grid, and the scene default (paced by depth: "Mdepth") added as it is not on it
  if [ $ctx = osmesa ]; then recon=linear,cubic-slices; rows=33; else recon=linear; rows=17; fi
  if "$bench" error "${common[@]}" --context $ctx --M 1,4 --ds 0.5,2 --N 2,4 --reconstruction $recon --repeat 1 \
      --recommend --recommend-json "$out/error_$ctx.json" \
      --csv "$out/error_$ctx.csv" --plot "$out/error_$ctx.png" > "$out/error_$ctx.txt" 2>&1; then
    # (M, column 4, is a number or "depth")
    check_csv "$out/error_$ctx.csv" "$header" $rows 3 5 6 10 11 12 13 17 24
    if awk -F, 'NR > 1 && $21 == 1 { r = 1 } NR > 1 && $22 == 1 { s = 1 } NR > 1 && $23 == 1 { d++ }
        END { exit !(r && s && d == 1) }' "$out/error_$ctx.csv"; then
      ok "error ($ctx): both Pareto fronts and one scene default are marked"
    else
      bad "error ($ctx): a Pareto front or the scene default is missing"
    fi
    for png in "$out/error_$ctx.png" "$out/error_${ctx}_stripe.png"; do
      if [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
        ok "error ($ctx): $(basename "$png") is a PNG"
      else
        bad "error ($ctx): no PNG $png"
      fi
    done
    grep -q "^recommend demo48 depth-and-contour final" "$out/error_$ctx.txt" && grep -q '"format": "halo-bench-recommendation"' \
      "$out/error_$ctx.json" && ok "error ($ctx): the recommendation printed and written" || bad "error ($ctx): no recommendation"
  else
    bad "halo-bench error --context $ctx exited $?"; cat "$out/error_$ctx.txt"
  fi
done
if "$bench" error --from-csv "$out/error_osmesa.csv" --plot "$out/replot.png" --recommend > "$out/replot.txt" 2>&1 \
    && [ -s "$out/replot_demo48_depth-and-contour_stripe.png" ]; then
  ok "error --from-csv redraws both plots"
else
  bad "error --from-csv failed"; cat "$out/replot.txt"
fi

# Peer: needs VTK's Python module and Xvfb.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
if command -v xvfb-run > /dev/null && "$py" -c "import vtkmodules.vtkRenderingVolumeOpenGL2" 2> /dev/null; then
  if "$bench" peer "${common[@]}" --steps 1 --rounds 1 --python "$py" --peer-script "$here/vtk_peer.py" \
      --csv "$out/peer.csv" > "$out/peer.txt" 2>&1; then
    check_csv "$out/peer.csv" "dataset,renderer,median_ms,fps,frames,vtk_over_ours" 2 3 4 5 6
    grep -q "^ratio: " "$out/peer.txt" && ok "peer prints the ratio" || bad "peer output lacks the ratio"
  else
    bad "halo-bench peer exited $?"; cat "$out/peer.txt"
  fi
else
  echo "peer: skipped (needs xvfb-run and python3-vtk9, see .ci/packages-bench.txt)"
fi

# bench/ab.py: the same binary as A and B, one round; its summary names every row with a change
# twice (wall ms, then CPU ms a frame), and a binary that cannot run exits 4.
if command -v python3 > /dev/null; then
  if python3 "$here/ab.py" --rounds 1 "$bench" "$bench" -- --dataset demo --demo-size 48 --size 64 --steps 1 \
      --M 4 --halos 1 --rows halo > "$out/ab.txt" 2> "$out/ab.err"; then
    [ "$(grep -cE '^demo[0-9]* +(reference|halo)[a-z_]* .*%$' "$out/ab.txt")" -eq 6 ] && ok "ab.py compares the reference and halo rows" \
      || { bad "ab.py's summary lacks rows"; cat "$out/ab.txt"; }
  else
    bad "ab.py exited $?"; cat "$out/ab.txt" "$out/ab.err"
  fi
  set +e
  python3 "$here/ab.py" --rounds 1 "$out/no-such-binary" "$bench" -- --size 64 > /dev/null 2>&1; rc=$?
  set -e
  [ "$rc" -eq 4 ] && ok "ab.py exits 4 for a binary it cannot run" || bad "ab.py exits $rc for a missing binary, want 4"
else
  echo "ab.py: skipped (no python3)"
fi

# Usage errors exit 2.
set +e
"$bench" nonsense > /dev/null 2>&1; rc=$?
set -e
[ "$rc" -eq 2 ] && ok "an unknown mode exits 2" || bad "an unknown mode exits $rc, want 2"

echo "bench smoke: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
