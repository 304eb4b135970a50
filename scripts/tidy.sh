#!/usr/bin/env bash
# clang-tidy (the checks in .clang-tidy) on the sources of common/ and app/.
#
#   scripts/tidy.sh [BUILD_DIR]   uses BUILD_DIR/compile_commands.json (default
#                                 build-rel, configured if missing); exit 1 on
#                                 any finding. Files: TIDY_FILES (a regex) narrows them.
# Not in CI: about 2-4 minutes on 2 cores (each file is parsed with all headers).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build-rel}"
tidy="$(command -v clang-tidy-14 || command -v clang-tidy || true)"
if [ -z "$tidy" ]; then echo "tidy.sh: clang-tidy not found (apt-get install clang-tidy-14)" >&2; exit 2; fi
if [ ! -f "$build/compile_commands.json" ]; then
  cmake -S . -B "$build" -G Ninja -DMPSFSI_BUILD_BENCH=OFF >/dev/null
fi
mapfile -t files < <(find common app -name '*.cpp' | sort | grep -E "${TIDY_FILES:-.}")
echo "== clang-tidy on ${#files[@]} files"
status=0
for f in "${files[@]}"; do
  if ! "$tidy" -p "$build" --quiet "$f" 2>/dev/null; then
    echo "tidy.sh: findings in $f" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "== clang-tidy: no findings"
exit "$status"
