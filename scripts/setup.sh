#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine.
#
#   scripts/setup.sh run    install what is missing, build, run the default scene
#   scripts/setup.sh test   install what is missing, build, run the test suite (CTest)
#   scripts/setup.sh build  install what is missing and build only
#
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release),
# CMAKE_ARGS (extra configure arguments), JOBS (default: all cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mode="${1:-build}"
case "$mode" in run|test|build) ;; *)
  echo "usage: scripts/setup.sh run|test|build" >&2; exit 2 ;;
esac

# Debian packages the build needs. Only missing ones are installed.
packages=(cmake ninja-build g++ pkg-config
  libeigen3-dev libsuitesparse-dev libvtk9-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev)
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
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
    ;;
esac
