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
# The window tests need an X server: start one Xvfb for the whole ctest run (xvfb-run -a races
# when ctest runs tests in parallel), unless a display is already there.
start_xvfb() {
  [[ -n "${DISPLAY:-}" ]] && return 0
  command -v Xvfb >/dev/null || { echo "test.sh: Xvfb missing (install-deps installs xvfb)" >&2; return 1; }
  local n
  for n in $(seq 90 130); do
    [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] && continue
    # -noreset: the server must not reset (and refuse connections for a moment) when the last
    # window test disconnects and the next one connects.
    Xvfb ":$n" -screen 0 1920x1200x24 -nolisten tcp -noreset >/dev/null 2>&1 &
    _xvfb_pid=$!
    trap 'kill $_xvfb_pid 2>/dev/null || true' EXIT
    for _ in $(seq 100); do [[ -e /tmp/.X11-unix/X$n ]] && break; sleep 0.05; done
    [[ -e /tmp/.X11-unix/X$n ]] || { echo "test.sh: Xvfb :$n did not start" >&2; return 1; }
    export DISPLAY=":$n"
    echo "test.sh: started Xvfb on $DISPLAY for the window tests"
    return 0
  done
  echo "test.sh: no free X display number" >&2; return 1
}
start_xvfb
stage "ctest (release)" ctest --test-dir "$here/build/release" --output-on-failure -j "$jobs" --timeout 600
if ((sanitize)); then
  stage "build (asan+ubsan unit tests)" env CAVERN_BUILD_TARGETS="$(bash "$here/scripts/unit-targets.sh")" \
    bash "$here/scripts/build.sh" asan
  stage "ctest (asan+ubsan, unit)" env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$here/build/asan" --output-on-failure -j "$jobs" -L unit --timeout 900
fi
# Parser fuzz targets with clang's libFuzzer: built, then a fixed, seeded number of inputs each
# (deterministic; longer runs: scripts/fuzz.sh SECONDS).
stage "fuzz targets (clang libFuzzer, 20000 inputs each)" bash "$here/scripts/fuzz.sh" --runs 20000
stage_summary
