#!/usr/bin/env bash
# Configures and builds cavern (release build in build/release, or ASan+UBSan in build/asan).
#   scripts/build.sh [release|asan] [extra cmake -D options...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
kind=${1:-release}
shift || true
case "$kind" in
  release) dir="$here/build/release"; opts=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan)    dir="$here/build/asan"; opts=(-DCMAKE_BUILD_TYPE=Debug -DCAVERN_SANITIZE=ON -DCAVERN_BUILD_BENCH=OFF) ;;
  *) echo "build.sh: unknown build kind '$kind' (release or asan)" >&2; exit 2 ;;
esac
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$here" -B "$dir" -G Ninja "${opts[@]}" "$@" >/dev/null
cmake --build "$dir" -j "$jobs" ${CAVERN_BUILD_TARGETS:+--target $CAVERN_BUILD_TARGETS}
