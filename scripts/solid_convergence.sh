#!/usr/bin/env bash
# Resolution ladder of the solid cases (issue 3): error against particles and against
# wall time for cases/cantilever and cases/tensile_plate, as a CSV table and log-log
# SVG plots (no gnuplot needed).
# Usage: scripts/solid_convergence.sh [BUILD_DIR] [OUT_DIR] [--quick]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/runs/solid_convergence}"
shift $(( $# > 2 ? 2 : $# )) || true
cmake -S "$root" -B "$build" -G Ninja >/dev/null
cmake --build "$build" --target bench_solid_convergence -j2
OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" "$build/bench/bench_solid_convergence" "$out" "$@"
echo "table: $out/solid_convergence.csv"
ls "$out"/*.svg
