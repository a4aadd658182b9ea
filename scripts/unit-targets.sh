#!/usr/bin/env bash
# Prints the unit-test targets (test_<module>) that the sanitizer configuration builds and runs.
here=$(cd "$(dirname "$0")/.." && pwd)
targets=()
for d in "$here"/tests/unit/*/; do
  m=$(basename "$d")
  compgen -G "$d*_test.cpp" >/dev/null && targets+=("test_$m")
done
targets+=(fuzz_corpora)  # the fuzz regression corpora run under the sanitizers too
echo "${targets[*]}"
