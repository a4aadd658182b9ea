#!/usr/bin/env bash
# Runs every test: installs what is missing, builds, runs ctest on the release build, then
# builds the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs them.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
source "$here/scripts/stages.sh"
sanitize=1
for a in "$@"; do
  case "$a" in
    --no-sanitize) sanitize=0 ;;
    *) echo "test.sh: unknown option $a (only --no-sanitize)" >&2; exit 2 ;;
  esac
done
jobs=$(nproc 2>/dev/null || echo 2)
stage "install dependencies" bash "$here/scripts/install-deps.sh"
stage "build (release)" bash "$here/scripts/build.sh" release
stage "ctest (release)" ctest --test-dir "$here/build/release" --output-on-failure -j "$jobs" --timeout 600
if ((sanitize)); then
  stage "build (asan+ubsan unit tests)" env CAVERN_BUILD_TARGETS="$(bash "$here/scripts/unit-targets.sh")" \
    bash "$here/scripts/build.sh" asan
  stage "ctest (asan+ubsan, unit)" env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$here/build/asan" --output-on-failure -j "$jobs" -L unit --timeout 900
fi
stage_summary
