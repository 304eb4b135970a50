#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine.
#
#   scripts/setup.sh run    install what is missing, build, run the default scene
#   scripts/setup.sh test   install what is missing, build, run the test suite (CTest)
#   scripts/setup.sh build  install what is missing and build only
#   scripts/setup.sh asan   build with AddressSanitizer + UBSan in build-asan (preset
#                           "asan") and run the unit tests under them (ASAN_TESTS: a
#                           ctest -R regex, default all but the long validations)
#
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release),
# CMAKE_ARGS (extra configure arguments), JOBS (default: all cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mode="${1:-build}"
case "$mode" in run|test|build|asan) ;; *)
  echo "usage: scripts/setup.sh run|test|build|asan" >&2; exit 2 ;;
esac

# Debian packages the build needs. Only missing ones are installed.
packages=(cmake ninja-build g++ pkg-config
  libeigen3-dev libsuitesparse-dev libvtk9-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liblapack-dev  # dgbtrf, dpbtrf: the solid's dense band factorisations (solid/band_factor.hpp)
  libopenblas0-pthread  # optimised BLAS under CHOLMOD: the solid's factorisation is 2.4x faster (docs/solid-speed.md)
  libhypre-dev libopenmpi-dev  # optional PPE solver amg_hypre (BoomerAMG, MPI); the build works without
  clang-14 libclang-rt-14-dev)  # clang: the libFuzzer target (scripts/fuzz.sh)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== installing missing packages: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "== all required packages present"
fi

if [ "$mode" = asan ]; then
  # The "asan" preset of CMakePresets.json, spelled out (any CMake >= 3.20).
  BUILD_DIR="${BUILD_DIR:-build-asan}"
  BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}"
  CMAKE_ARGS="-DMPSFSI_SANITIZE=ON -DMPSFSI_BUILD_BENCH=OFF ${CMAKE_ARGS:-}"
fi
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-$(nproc)}"
echo "== configuring ($build_dir, ${BUILD_TYPE:-Release})"
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-}
echo "== building with $jobs jobs"
cmake --build "$build_dir" -j "$jobs"

case "$mode" in
  run)
    scene="${SCENE:-cases/default/scene.yaml}"
    echo "== running $scene into runs/default"
    "$build_dir/app/mpsfsi" run "$scene" --out runs/default --overwrite
    echo "== done: open runs/default/*.pvd in ParaView; summary in runs/default/summary.json"
    ;;
  test)
    echo "== running the tests"
    # Idle OpenMP threads sleep instead of spinning: ctest runs tests in
    # parallel, and spinning threads steal the cores from each other (the whole
    # suite took about 300 s instead of about 60 s on 2 cores with the default policy).
    export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
    ;;
  asan)
    echo "== running the unit tests under ASan + UBSan"
    export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
    export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
    # Default: everything but the long physics validations (suites named *Case
    # and Cases: dam break, hydrostatic, wave tank, the solid cases, the CLI runs
    # of real cases), which run in the normal test mode.
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900 \
      ${ASAN_TESTS:+-R "$ASAN_TESTS"} -E "${ASAN_EXCLUDE:-Case\.|Cases[./]}"
    ;;
esac
