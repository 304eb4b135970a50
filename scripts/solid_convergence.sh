#!/usr/bin/env bash
# Resolution ladder of the solid cases (issue 3): error against particles and against
# wall time for cases/cantilever and cases/tensile_plate, as a CSV table and log-log
# SVG plots (no gnuplot needed).
# Usage: scripts/solid_convergence.sh [BUILD_DIR] [OUT_DIR] [--quick]
# (options may come anywhere; the first two other arguments are BUILD_DIR and OUT_DIR)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
usage="usage: scripts/solid_convergence.sh [BUILD_DIR] [OUT_DIR] [--quick]"
build="" out=""
opts=()
for a in "$@"; do
  case "$a" in
    --quick) opts+=("$a") ;;
    -h|--help) echo "$usage"; exit 0 ;;
    -*) echo "solid_convergence.sh: unknown option '$a'" >&2; echo "$usage" >&2; exit 2 ;;
    *)
      if [ -z "$build" ]; then build="$a"
      elif [ -z "$out" ]; then out="$a"
      else echo "solid_convergence.sh: too many arguments ('$a')" >&2; echo "$usage" >&2; exit 2
      fi ;;
  esac
done
build="${build:-$root/build}"
out="${out:-$root/runs/solid_convergence}"
cmake -S "$root" -B "$build" -G Ninja >/dev/null
cmake --build "$build" --target bench_solid_convergence -j2
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" "$build/bench/bench_solid_convergence" "$out" ${opts[@]+"${opts[@]}"}
echo "table: $out/solid_convergence.csv"
ls "$out"/*.svg
